/**
 * Private helpers of the IO classes (not wrapped, not installed, not a class: the module globs
 * only vtkAnimSeg*.cxx): quoting a name in a message, and collecting the error messages a VTK
 * reader or writer emits so that its failure is reported with the file name.
 */
#ifndef AnimSegIOUtilities_h
#define AnimSegIOUtilities_h

#include "vtkCommand.h"

#include <cctype>
#include <string>

namespace AnimSegIOUtilities
{
/// `s` in single quotes, for messages.
inline std::string Quote(const std::string& s)
{
  return "'" + s + "'";
}

/// Collects the first error message an object emits (and that there was one), without VTK's
/// "ERROR: In file, line N\nclass (0x..): " prefix and trailing white space.
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    if (this->Message.empty() && callData)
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
