#include "AnimSegStagedFile.h"

#include "AnimSegIOUtilities.h"
#include "AnimSegOutputMarks.h"
#include "AnimSegStagedNames.h"
#include "AnimSegTemporaryRegistry.h"

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace fs = std::filesystem;

using AnimSegIOUtilities::Quote;

AnimSegStagedFile::AnimSegStagedFile(std::string what)
  : What(std::move(what))
{
}

AnimSegStagedFile::~AnimSegStagedFile()
{
  this->Abort();
}

std::string AnimSegStagedFile::Fail(const std::string& reason) const
{
  return "cannot write " + this->What + " " + Quote(this->Given) + ": " + reason;
}

std::string AnimSegStagedFile::CheckReplaceable() const
{
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(this->Target, ec);
  if (!fs::exists(status))
  {
    return std::string();
  }
  if (fs::is_directory(status))
  {
    return Quote(this->Given) + " is a folder; not replacing it";
  }
  if (!fs::is_regular_file(status) || !AnimSegOutput::CarriesGeneratorMark(this->Target))
  {
    return Quote(this->Given) + " exists and AnimSeg did not write it (it carries no AnimSeg "
      "generator mark): not replacing it; remove it or choose another file";
  }
  return std::string();
}

std::string AnimSegStagedFile::CheckTarget(
  const std::string& file, const AnimSegOutput::InputPaths& inputs)
{
  this->Given = file;
  this->Target.clear();
  std::error_code ec;
  const fs::path target = fs::absolute(fs::path(file), ec).lexically_normal();
  if (file.empty() || target.filename().empty() || target.filename() == "." ||
    target.filename() == "..")
  {
    return this->Fail("not a usable file name");
  }
  const fs::path parent = target.parent_path();
  if (!fs::is_directory(parent, ec))
  {
    return this->Fail("the folder " + Quote(parent.string()) +
      (fs::exists(parent, ec) ? " is not a folder" : " does not exist"));
  }
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
  {
    return this->Fail("the folder " + Quote(parent.string()) + " is not writable");
  }
  const std::string touches = AnimSegOutput::CheckOutputAvoidsInputs(target.string(), inputs);
  if (!touches.empty())
  {
    return this->Fail(touches + "; choose another file");
  }
  this->Target = target.string();
  const std::string notReplaceable = this->CheckReplaceable();
  if (!notReplaceable.empty())
  {
    this->Target.clear();
    return this->Fail(notReplaceable);
  }
  return std::string();
}

std::string AnimSegStagedFile::Create()
{
  this->Abort();
  if (this->Target.empty())
  {
    return this->Fail("the target was not checked");
  }
  const fs::path target(this->Target);
  for (const fs::path& leftover : AnimSegOutput::SiblingsOfDeadRuns(target))
  {
    std::error_code ec;
    if (fs::is_regular_file(fs::symlink_status(leftover, ec)) &&
      AnimSegOutput::CarriesGeneratorMark(leftover.string()))
    {
      fs::remove(leftover, ec);
    }
  }
  auto lock = AnimSegOutput::LockTemporaries();
  this->Staged = AnimSegOutput::StagedSibling(target, "tmp").string();
  AnimSegOutput::RegisterTemporary(this->Staged);
  return std::string();
}

std::string AnimSegStagedFile::Commit()
{
  auto lock = AnimSegOutput::LockTemporaries();
  if (this->Staged.empty())
  {
    return this->Fail("nothing staged to commit");
  }
  std::error_code ec;
  if (!fs::is_regular_file(this->Staged, ec))
  {
    return this->Fail("the file was not written");
  }
  const std::string notReplaceable = this->CheckReplaceable(); // it may have changed meanwhile
  if (!notReplaceable.empty())
  {
    return this->Fail(notReplaceable);
  }
  fs::rename(this->Staged, this->Target, ec);
  if (ec)
  {
    return this->Fail(ec.message());
  }
  AnimSegOutput::UnregisterTemporary(this->Staged);
  this->Staged.clear();
  return std::string();
}

void AnimSegStagedFile::Abort()
{
  if (this->Staged.empty())
  {
    return;
  }
  auto lock = AnimSegOutput::LockTemporaries();
  std::error_code ignored;
  fs::remove(this->Staged, ignored);
  AnimSegOutput::UnregisterTemporary(this->Staged);
  this->Staged.clear();
}

namespace AnimSegOutput
{
std::string WriteFileAtomically(const std::string& what, const std::string& file,
  const std::function<std::string(const std::string& stagedFile)>& write,
  const InputPaths& inputs)
{
  AnimSegStagedFile staged(what);
  std::string error = staged.CheckTarget(file, inputs);
  if (error.empty())
  {
    error = staged.Create();
  }
  if (!error.empty())
  {
    return error;
  }
  const std::string failed = write(staged.GetStagedFile());
  if (!failed.empty())
  {
    return "cannot write " + what + " " + Quote(file) + ": " + failed;
  }
  return staged.Commit();
}
} // namespace AnimSegOutput
