/**
 * Private helpers of the IO classes (not wrapped, not installed, not a class: the module globs
 * only vtkAnimSeg*.cxx): quoting a name in a message, reading a whole file, and collecting the
 * error messages a VTK reader or writer emits so that its failure is reported with the file name.
 */
#ifndef AnimSegIOUtilities_h
#define AnimSegIOUtilities_h

#include "vtkCommand.h"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

namespace AnimSegIOUtilities
{
/// `s` in single quotes, for messages.
inline std::string Quote(const std::string& s)
{
  return "'" + s + "'";
}

/// Parses a non-negative integer (surrounding white space allowed); false when `text` is not one.
inline bool ParseCount(const std::string& text, uint64_t& value)
{
  const char* begin = text.data();
  const char* end = begin + text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(*begin)))
  {
    ++begin;
  }
  while (end > begin && std::isspace(static_cast<unsigned char>(end[-1])))
  {
    --end;
  }
  const auto result = std::from_chars(begin, end, value);
  return begin < end && result.ec == std::errc() && result.ptr == end;
}

/// Reads a whole file into memory; false when it cannot be opened or read.
inline bool ReadWholeFile(const std::string& fileName, std::string& contents)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0)
  {
    return false;
  }
  contents.resize(static_cast<size_t>(size));
  in.seekg(0, std::ios::beg);
  return size == 0 || static_cast<bool>(in.read(&contents[0], size));
}

/// Collects the first error message an object emits (and that there was one), without VTK's
/// "ERROR: In file, line N\nclass (0x..): " prefix and trailing white space; an executive's
/// "returned failure for request" counts as an error but is not kept as the message.
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    // The executive's "returned failure for request" only follows the algorithm's own failure.
    if (this->Message.empty() && callData &&
      !std::strstr(static_cast<const char*>(callData), "returned failure for request"))
    {
      this->Message = static_cast<const char*>(callData);
      // Drop VTK's "ERROR: In file, line N\nclass (0x..): " prefix where present.
      const size_t colon = this->Message.find("): ");
      if (colon != std::string::npos)
      {
        this->Message = this->Message.substr(colon + 3);
      }
      while (!this->Message.empty() &&
        std::isspace(static_cast<unsigned char>(this->Message.back())))
      {
        this->Message.pop_back();
      }
    }
    this->HasError = true;
  }
  bool HasError = false;
  std::string Message;
};
} // namespace AnimSegIOUtilities

#endif
