#include "AnimSegOutputManifest.h"

#include "AnimSegIOUtilities.h"
#include "AnimSegOutputMarks.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

namespace fs = std::filesystem;

namespace AnimSegOutput
{
namespace
{
using AnimSegIOUtilities::Quote;

const std::string FirstLinePrefix = "# AnimSeg output manifest";

/// A manifest line names a file inside the folder: relative, no "." or ".." component.
bool IsInsideRelativePath(const std::string& line)
{
  if (line.empty() || line.front() == '/' || line.find('\0') != std::string::npos)
  {
    return false;
  }
  for (const fs::path& part : fs::path(line))
  {
    if (part == "." || part == ".." || part.empty())
    {
      return false;
    }
  }
  return true;
}

/// The manifest's files; "" or why `folder`'s manifest is not AnimSeg's (or unreadable).
std::string ReadManifest(const fs::path& folder, std::set<std::string>& files)
{
  const fs::path manifest = folder / ManifestFileName();
  std::ifstream in(manifest);
  std::string line;
  if (!in || !std::getline(in, line) || line.compare(0, FirstLinePrefix.size(), FirstLinePrefix))
  {
    return Quote(manifest.string()) + " is not an AnimSeg manifest";
  }
  while (std::getline(in, line))
  {
    if (line.empty())
    {
      continue;
    }
    if (!IsInsideRelativePath(line))
    {
      return Quote(manifest.string()) + " lists " + Quote(line) + ", not a file inside the folder";
    }
    files.insert(line);
  }
  return std::string();
}

/// Entries of `dir`, sorted by name (directory order is arbitrary); empty if unreadable.
std::vector<fs::directory_entry> SortedEntries(const fs::path& dir, std::error_code& ec)
{
  std::vector<fs::directory_entry> entries;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
  {
    entries.push_back(*it);
  }
  std::sort(entries.begin(), entries.end(),
    [](const fs::directory_entry& a, const fs::directory_entry& b) { return a.path() < b.path(); });
  return entries;
}

/// The first file (in sorted order, at any depth) under `dir`, relative with `prefix`; the first
/// sub-folder when there are only empty ones; "" when `dir` is empty. What a message names.
std::string FirstEntryWithin(const fs::path& dir, const std::string& prefix)
{
  std::error_code ec;
  std::string firstFolder;
  for (const fs::directory_entry& entry : SortedEntries(dir, ec))
  {
    const std::string relative = prefix + entry.path().filename().string();
    if (!fs::is_directory(entry.symlink_status(ec)))
    {
      return relative;
    }
    const std::string inside = FirstEntryWithin(entry.path(), relative + "/");
    if (!inside.empty() && inside.back() != '/')
    {
      return inside;
    }
    firstFolder = firstFolder.empty() ? relative + "/" : firstFolder;
  }
  return firstFolder;
}

/// The first entry under `dir` (relative path `prefix`) that `files` does not account for; ""
/// when none. A listed name must be a regular file; a folder must hold a listed file.
std::string FirstForeignEntry(const fs::path& dir, const std::string& prefix,
  const std::set<std::string>& files, std::error_code& ec)
{
  for (const fs::directory_entry& entry : SortedEntries(dir, ec))
  {
    const std::string name = entry.path().filename().string();
    const std::string relative = prefix + name;
    const fs::file_status status = entry.symlink_status(ec);
    if (ec)
    {
      return relative;
    }
    if (prefix.empty() && name == ManifestFileName() && fs::is_regular_file(status))
    {
      continue;
    }
    if (fs::is_directory(status))
    {
      const auto inside = files.lower_bound(relative + "/");
      if (inside == files.end() || inside->compare(0, relative.size() + 1, relative + "/") != 0)
      {
        const std::string first = FirstEntryWithin(entry.path(), relative + "/");
        return first.empty() ? relative + "/" : first;
      }
      const std::string foreign = FirstForeignEntry(entry.path(), relative + "/", files, ec);
      if (!foreign.empty() || ec)
      {
        return foreign.empty() ? relative : foreign;
      }
      continue;
    }
    if (!fs::is_regular_file(status) || !files.count(relative))
    {
      return relative;
    }
  }
  return ec ? prefix : std::string();
}
} // namespace

const char* ManifestFileName()
{
  return ".animseg-manifest";
}

std::string StartManifest(const std::string& folder)
{
  const fs::path manifest = fs::path(folder) / ManifestFileName();
  std::ofstream out(manifest, std::ios::trunc);
  out << FirstLinePrefix << " (" << GeneratorName()
      << "): the files AnimSeg wrote into this folder, one per line; AnimSeg replaces or removes "
         "the folder only while it holds nothing else\n";
  out.close();
  return out ? std::string() : "cannot write " + Quote(manifest.string());
}

std::string AppendToManifest(const std::string& folder, const std::vector<std::string>& files)
{
  const fs::path manifest = fs::path(folder) / ManifestFileName();
  std::ofstream out(manifest, std::ios::app);
  for (const std::string& file : files)
  {
    if (!IsInsideRelativePath(file) || file.find('\n') != std::string::npos)
    {
      return "cannot list " + Quote(file) + " in " + Quote(manifest.string()) +
        ": not a relative path inside the folder";
    }
    out << file << "\n";
  }
  out.close();
  return out ? std::string() : "cannot write " + Quote(manifest.string());
}

std::string CheckFolderIsOwned(const std::string& folder)
{
  const fs::path dir(folder);
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(dir, ec);
  if (!fs::exists(status))
  {
    return std::string();
  }
  if (fs::is_symlink(status))
  {
    return "it is a symbolic link: not replacing it; remove it or choose another folder";
  }
  if (!fs::is_directory(status))
  {
    return "it exists and is not a folder: not replacing it";
  }
  std::vector<fs::directory_entry> entries = SortedEntries(dir, ec);
  if (ec)
  {
    return "cannot list the existing folder " + Quote(folder) + ": " + ec.message();
  }
  if (entries.empty())
  {
    return std::string();
  }
  if (!fs::exists(fs::symlink_status(dir / ManifestFileName(), ec)))
  {
    return "it holds " + Quote((dir / FirstEntryWithin(dir, std::string())).string()) +
      " and no AnimSeg manifest (" + ManifestFileName() +
      "), so AnimSeg did not write it: not replacing it; remove the folder or choose another";
  }
  std::set<std::string> files;
  const std::string unreadable = ReadManifest(dir, files);
  if (!unreadable.empty())
  {
    return unreadable + ": not replacing the folder; remove it or choose another";
  }
  const std::string foreign = FirstForeignEntry(dir, std::string(), files, ec);
  if (!foreign.empty())
  {
    return "it holds " + Quote((dir / foreign).string()) + ", which AnimSeg did not write (its " +
      ManifestFileName() + " does not list it): not replacing it; remove that or choose another " +
      "folder";
  }
  return std::string();
}

std::string RemoveOwnedFolder(const std::string& folder)
{
  const std::string notOwned = CheckFolderIsOwned(folder);
  if (!notOwned.empty())
  {
    return notOwned;
  }
  const fs::path dir(folder);
  std::set<std::string> files;
  ReadManifest(dir, files); // absent for an empty folder: nothing listed
  std::error_code ec;
  std::set<fs::path> folders;
  for (const std::string& file : files)
  {
    const fs::path path = dir / file;
    if (fs::is_regular_file(fs::symlink_status(path, ec)))
    {
      fs::remove(path, ec);
    }
    for (fs::path parent = fs::path(file).parent_path(); !parent.empty();
         parent = parent.parent_path())
    {
      folders.insert(parent);
    }
  }
  // Deepest first; a folder that is not empty (something foreign) stays.
  std::vector<fs::path> byDepth(folders.begin(), folders.end());
  std::sort(byDepth.begin(), byDepth.end(), [](const fs::path& a, const fs::path& b) {
    return std::distance(a.begin(), a.end()) > std::distance(b.begin(), b.end());
  });
  for (const fs::path& sub : byDepth)
  {
    fs::remove(dir / sub, ec);
  }
  fs::remove(dir / ManifestFileName(), ec);
  fs::remove(dir, ec);
  if (fs::exists(fs::symlink_status(dir, ec)))
  {
    return "could not remove everything in " + Quote(folder) + " (something else is in it now)";
  }
  return std::string();
}
} // namespace AnimSegOutput
