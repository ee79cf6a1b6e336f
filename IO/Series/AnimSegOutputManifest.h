/**
 * The manifest of an output folder: the file `.animseg-manifest` that AnimSeg writes first into
 * every folder it makes. Its first line identifies AnimSeg ("# AnimSeg output manifest ...");
 * every other line is the path of a file AnimSeg writes there, relative to the folder,
 * '/'-separated, listed before the file is written.
 *
 * A folder is AnimSeg's own when it holds a manifest and nothing, at any depth, that the manifest
 * does not list (a sub-folder counts as listed when a listed file lies in it; a symbolic link
 * never does). Only an absent, empty or own folder is ever replaced or removed, and removing it
 * removes only the files the manifest lists (then the emptied folders, the manifest last).
 */
#ifndef AnimSegOutputManifest_h
#define AnimSegOutputManifest_h

#include "AnimSegIOModule.h"

#include <string>
#include <vector>

namespace AnimSegOutput
{
/// ".animseg-manifest".
ANIMSEGIO_EXPORT const char* ManifestFileName();

/// Writes a new manifest into `folder`: the first line only. "" or the error.
ANIMSEGIO_EXPORT std::string StartManifest(const std::string& folder);

/// Adds the relative paths `files` to the manifest of `folder`; "" or the error.
ANIMSEGIO_EXPORT std::string AppendToManifest(
  const std::string& folder, const std::vector<std::string>& files);

/// "" when `folder` may be replaced: it is absent, empty, or AnimSeg's own. Otherwise the reason,
/// a clause about the folder ("it holds 'DIR/frames/notes.tex', which AnimSeg did not write ...")
/// naming the first file (in sorted order, at any depth) that AnimSeg did not write.
ANIMSEGIO_EXPORT std::string CheckFolderIsOwned(const std::string& folder);

/// Removes an own or empty folder as described above; "" on success, else what was left (a
/// foreign file that appeared since, or a file that could not be removed).
ANIMSEGIO_EXPORT std::string RemoveOwnedFolder(const std::string& folder);
} // namespace AnimSegOutput

#endif
