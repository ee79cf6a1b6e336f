/**
 * The temporaries of the writes in progress (the staged folders and files that AnimSeg's
 * writers make beside their targets), so that an interrupted program can remove them: the
 * command line's signal thread calls RemoveRegisteredTemporaries() on SIGINT or SIGTERM before
 * it exits. A writer holds LockTemporaries() while it creates a temporary and registers it, and
 * while it moves its output into place, so that the removal never runs half-way through a swap.
 * Thread-safe.
 */
#ifndef AnimSegTemporaryRegistry_h
#define AnimSegTemporaryRegistry_h

#include "AnimSegIOModule.h"

#include <mutex>
#include <string>

namespace AnimSegOutput
{
enum class TemporaryKind
{
  Staged,     ///< made by this process from scratch: removed whole
  OwnedFolder ///< an earlier output moved aside: removed by its manifest (RemoveOwnedFolder)
};

/// Registers `path` for removal on interruption.
ANIMSEGIO_EXPORT void RegisterTemporary(
  const std::string& path, TemporaryKind kind = TemporaryKind::Staged);

/// Forgets `path` (it was moved into place or removed).
ANIMSEGIO_EXPORT void UnregisterTemporary(const std::string& path);

/// The registry's lock (recursive: the holder may register and unregister).
ANIMSEGIO_EXPORT std::unique_lock<std::recursive_mutex> LockTemporaries();

/// Removes every registered temporary and forgets them; returns how many were removed.
ANIMSEGIO_EXPORT int RemoveRegisteredTemporaries();
} // namespace AnimSegOutput

#endif
