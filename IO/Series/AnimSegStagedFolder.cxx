#include "AnimSegStagedFolder.h"

#include "AnimSegIOUtilities.h"
#include "AnimSegOutputManifest.h"
#include "AnimSegStagedNames.h"
#include "AnimSegTemporaryRegistry.h"

#include <filesystem>

#include <unistd.h>

namespace fs = std::filesystem;

using AnimSegIOUtilities::Quote;

namespace
{
/// "" when `parent` is an existing folder this process may create entries in, else why not.
std::string CheckParentFolder(const fs::path& parent)
{
  std::error_code ec;
  if (!fs::exists(parent, ec))
  {
    return "the parent folder " + Quote(parent.string()) + " does not exist";
  }
  if (!fs::is_directory(parent, ec))
  {
    return Quote(parent.string()) + " is not a folder";
  }
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
  {
    return "the folder " + Quote(parent.string()) + " is not writable";
  }
  return std::string();
}

/// Removes the own folders that killed runs left beside `target` (see the class description).
void RemoveLeftoversOfKilledRuns(const fs::path& target)
{
  for (const fs::path& leftover : AnimSegOutput::SiblingsOfDeadRuns(target))
  {
    std::error_code ec;
    if (fs::is_directory(fs::symlink_status(leftover, ec)))
    {
      AnimSegOutput::RemoveOwnedFolder(leftover.string()); // refuses what is not AnimSeg's
    }
  }
}
} // namespace

AnimSegStagedFolder::AnimSegStagedFolder(std::string what)
  : What(std::move(what))
{
}

AnimSegStagedFolder::~AnimSegStagedFolder()
{
  this->Abort();
}

std::string AnimSegStagedFolder::Fail(const std::string& reason) const
{
  return "cannot write " + this->What + " " + Quote(this->Given) + ": " + reason;
}

std::string AnimSegStagedFolder::CheckTarget(
  const std::string& folder, const AnimSegOutput::InputPaths& inputs)
{
  this->Given = folder;
  this->Target.clear();
  std::error_code ec;
  fs::path target = fs::absolute(fs::path(folder), ec).lexically_normal();
  if (target.filename().empty())
  {
    target = target.parent_path(); // "out/" -> "out"
  }
  if (folder.empty() || target.filename().empty() || target.filename() == "." ||
    target.filename() == ".." || target.parent_path().empty() || target == target.root_path())
  {
    return this->Fail("not a usable folder name");
  }
  std::string error = CheckParentFolder(target.parent_path());
  if (error.empty())
  {
    const std::string touches = AnimSegOutput::CheckOutputAvoidsInputs(target.string(), inputs);
    error = touches.empty() ? AnimSegOutput::CheckFolderIsOwned(target.string())
                            : touches + "; choose another folder";
  }
  if (!error.empty())
  {
    return this->Fail(error);
  }
  this->Target = target.string();
  return std::string();
}

std::string AnimSegStagedFolder::Create()
{
  this->Abort();
  if (this->Target.empty())
  {
    return this->Fail("the target was not checked");
  }
  const fs::path target(this->Target);
  RemoveLeftoversOfKilledRuns(target);
  {
    // Created and registered at once: an interruption in between would leave it behind.
    auto lock = AnimSegOutput::LockTemporaries();
    const fs::path staged = AnimSegOutput::StagedSibling(target, "tmp");
    std::error_code ec;
    if (!fs::create_directory(staged, ec) || ec)
    {
      return this->Fail("cannot create a folder in " + Quote(target.parent_path().string()) +
        (ec ? ": " + ec.message() : std::string()));
    }
    this->Staged = staged.string();
    AnimSegOutput::RegisterTemporary(this->Staged);
  }
  const std::string error = AnimSegOutput::StartManifest(this->Staged);
  if (!error.empty())
  {
    this->Abort();
    return this->Fail(error);
  }
  return std::string();
}

std::string AnimSegStagedFolder::Declare(const std::vector<std::string>& files)
{
  std::lock_guard<std::mutex> lock(this->DeclareMutex);
  if (this->Staged.empty())
  {
    return this->Fail("no staged folder (Create() first)");
  }
  std::string error = AnimSegOutput::AppendToManifest(this->Staged, files);
  for (size_t i = 0; i < files.size() && error.empty(); ++i)
  {
    const fs::path parent = (fs::path(this->Staged) / files[i]).parent_path();
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec)
    {
      error = "cannot create " + Quote(parent.string()) + ": " + ec.message();
    }
  }
  return error.empty() ? error : this->Fail(error);
}

std::string AnimSegStagedFolder::StagedPath(const std::string& relative) const
{
  return (fs::path(this->Staged) / relative).string();
}

std::string AnimSegStagedFolder::Commit(std::string& warning)
{
  auto lock = AnimSegOutput::LockTemporaries(); // no interruption half-way through the swap
  if (this->Staged.empty())
  {
    return this->Fail("nothing staged to commit");
  }
  const fs::path target(this->Target), staged(this->Staged);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target, ec)))
  {
    fs::rename(staged, target, ec);
    if (ec)
    {
      return this->Fail("cannot move the new folder into place: " + ec.message());
    }
    AnimSegOutput::UnregisterTemporary(this->Staged);
    this->Staged.clear();
    return std::string();
  }
  const std::string notOwned = AnimSegOutput::CheckFolderIsOwned(this->Target);
  if (!notOwned.empty())
  {
    return this->Fail(notOwned);
  }
  const fs::path old = AnimSegOutput::StagedSibling(target, "old");
  fs::rename(target, old, ec);
  if (ec)
  {
    return this->Fail("renaming the earlier folder aside failed: " + ec.message());
  }
  AnimSegOutput::RegisterTemporary(old.string(), AnimSegOutput::TemporaryKind::OwnedFolder);
  fs::rename(staged, target, ec);
  if (ec)
  {
    std::error_code back;
    fs::rename(old, target, back);
    AnimSegOutput::UnregisterTemporary(old.string());
    return this->Fail("cannot move the new folder into place: " + ec.message() +
      (back ? "; the earlier folder is kept as " + Quote(old.string()) : std::string()));
  }
  AnimSegOutput::UnregisterTemporary(this->Staged);
  this->Staged.clear();
  const std::string left = AnimSegOutput::RemoveOwnedFolder(old.string());
  AnimSegOutput::UnregisterTemporary(old.string());
  if (!left.empty())
  {
    warning = "wrote " + Quote(this->Target) + " but did not remove the earlier folder moved to " +
      Quote(old.string()) + ": " + left;
  }
  return std::string();
}

void AnimSegStagedFolder::Abort()
{
  if (this->Staged.empty())
  {
    return;
  }
  auto lock = AnimSegOutput::LockTemporaries();
  std::error_code ignored;
  fs::remove_all(this->Staged, ignored);
  AnimSegOutput::UnregisterTemporary(this->Staged);
  this->Staged.clear();
}
