/**
 * Outputs may not touch inputs: the one check, shared by the writers (vtkAnimSegSeriesWriter,
 * vtkAnimSegGLTFRigWriter) and the command line, that refuses an output path that is an input
 * file, is or lies inside an input folder, or contains an input. Paths are compared absolute and
 * weakly canonical (symbolic links of the existing part resolved), so that "a/../b", "./b" and a
 * link to b are all b.
 */
#ifndef AnimSegOutputSafety_h
#define AnimSegOutputSafety_h

#include "AnimSegIOModule.h"

#include <string>
#include <vector>

namespace AnimSegOutput
{
/// What a run reads: files (frames, rest pose, .pvd) and folders (a folder of frames, the folder
/// of a .pvd, the folder a pose was read from).
struct ANIMSEGIO_EXPORT InputPaths
{
  std::vector<std::string> Files;
  std::vector<std::string> Folders;

  /// Adds `file` (ignored when empty).
  void AddFile(const std::string& file);
  /// Adds `folder` (ignored when empty or already there).
  void AddFolder(const std::string& folder);
  /// Adds `file` and its folder: the inputs of a pose read from `file`.
  void AddFileAndFolder(const std::string& file);
  bool Empty() const { return this->Files.empty() && this->Folders.empty(); }
};

/// "" when writing `output` (a file or a folder) cannot touch `inputs`; else the reason, e.g.
/// "it is the input file 'x'", "it lies inside the input folder 'd'", "it contains the input
/// 'd/x'".
ANIMSEGIO_EXPORT std::string CheckOutputAvoidsInputs(
  const std::string& output, const InputPaths& inputs);

/// `path` absolute, weakly canonical, without a trailing separator (for comparisons).
ANIMSEGIO_EXPORT std::string ComparablePath(const std::string& path);

/// Whether `inner` is `outer` or lies inside it (comparable paths, component by component).
ANIMSEGIO_EXPORT bool PathIsWithin(const std::string& inner, const std::string& outer);
} // namespace AnimSegOutput

#endif
