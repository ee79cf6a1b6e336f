/**
 * Every output of a subcommand is checked before any work: none may touch an input (be an input
 * file, be or lie inside an input folder, contain an input; AnimSegOutputSafety.h), a folder is
 * replaced only when absent, empty or AnimSeg's own by its manifest (AnimSegStagedFolder.h), a
 * file only when AnimSeg wrote it (AnimSegStagedFile.h), its folder must exist and be writable,
 * and no two outputs may overlap. The first refusal is a UsageError: one line, exit code 2.
 */
#ifndef animseg_CliOutputs_h
#define animseg_CliOutputs_h

#include "AnimSegOutputSafety.h"

#include <string>
#include <utility>
#include <vector>

namespace animseg_cli
{
class CommandLine;

/// Adds what reading `path` reads: `path` itself (a folder of frames, a .pvd and its folder, a
/// mesh or label file), the frames it lists with their folders, and its rest.<ext> file.
void AddAnimationInputs(const std::string& path, AnimSegOutput::InputPaths& inputs);

/// The inputs of a subcommand's animation: INPUT (AddAnimationInputs) and the --rest file.
AnimSegOutput::InputPaths AnimationInputs(const CommandLine& commandLine);

/// The outputs of one run, checked one by one against the inputs and each other.
class OutputPlan
{
public:
  explicit OutputPlan(AnimSegOutput::InputPaths inputs);

  /// Checks the folder `path` of option `option`; `what` names it in messages ("series").
  void Folder(const std::string& option, const std::string& what, const std::string& path);
  /// Checks the single file `path` of option `option`; `what` names it in messages ("report").
  void File(const std::string& option, const std::string& what, const std::string& path);

  const AnimSegOutput::InputPaths& GetInputs() const { return this->Inputs; }

private:
  void CheckApart(const std::string& option, const std::string& what, const std::string& path);

  AnimSegOutput::InputPaths Inputs;
  std::vector<std::pair<std::string, std::string>> Outputs; ///< option, path
};
} // namespace animseg_cli

#endif
