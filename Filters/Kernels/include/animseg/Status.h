#ifndef animseg_Status_h
#define animseg_Status_h

#include <string>
#include <utility>

namespace animseg
{
/// The outcome of a kernel call: success, or failure with one message that names what is wrong.
/// Kernels never throw or abort on bad input; they return a Status and leave outputs unspecified
/// on failure.
class Status
{
public:
  static Status Ok() { return Status(); }
  static Status Error(std::string message) { return Status(std::move(message)); }

  bool IsOk() const { return this->Failed == false; }
  explicit operator bool() const { return this->IsOk(); }
  const std::string& Message() const { return this->Text; }

private:
  Status() = default;
  explicit Status(std::string message)
    : Failed(true)
    , Text(std::move(message))
  {
  }
  bool Failed = false;
  std::string Text;
};
} // namespace animseg

#endif
