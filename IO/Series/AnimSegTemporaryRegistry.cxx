#include "AnimSegTemporaryRegistry.h"

#include "AnimSegOutputManifest.h"

#include <filesystem>
#include <map>

namespace fs = std::filesystem;

namespace AnimSegOutput
{
namespace
{
std::recursive_mutex& Mutex()
{
  static std::recursive_mutex mutex;
  return mutex;
}

std::map<std::string, TemporaryKind>& Registry()
{
  static std::map<std::string, TemporaryKind> registry;
  return registry;
}

/// Removes a staged temporary whole. A writer thread may still be adding a file to it, so that
/// one pass can meet a folder that is not empty yet: a few passes.
bool RemoveStaged(const std::string& path)
{
  std::error_code ec;
  for (int pass = 0; pass < 20; ++pass)
  {
    fs::remove_all(path, ec);
    if (!fs::exists(fs::symlink_status(path, ec)))
    {
      return true;
    }
  }
  return false;
}
} // namespace

void RegisterTemporary(const std::string& path, TemporaryKind kind)
{
  auto lock = LockTemporaries();
  Registry()[path] = kind;
}

void UnregisterTemporary(const std::string& path)
{
  auto lock = LockTemporaries();
  Registry().erase(path);
}

std::unique_lock<std::recursive_mutex> LockTemporaries()
{
  return std::unique_lock<std::recursive_mutex>(Mutex());
}

int RemoveRegisteredTemporaries()
{
  auto lock = LockTemporaries();
  int removed = 0;
  for (const auto& entry : Registry())
  {
    const bool done = entry.second == TemporaryKind::Staged
      ? RemoveStaged(entry.first)
      : RemoveOwnedFolder(entry.first).empty();
    removed += done ? 1 : 0;
  }
  Registry().clear();
  return removed;
}
} // namespace AnimSegOutput
