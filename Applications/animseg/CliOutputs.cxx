#include "CliOutputs.h"

#include "CommandLine.h"

#include "AnimSegStagedFile.h"
#include "AnimSegStagedFolder.h"
#include "vtkAnimSegSequenceReader.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace animseg_cli
{
void AddAnimationInputs(const std::string& path, AnimSegOutput::InputPaths& inputs)
{
  std::error_code ec;
  if (fs::is_directory(path, ec))
  {
    inputs.AddFolder(path);
  }
  else if (fs::path(path).extension() == ".pvd")
  {
    inputs.AddFileAndFolder(path); // its frames are named relative to its folder
  }
  else
  {
    inputs.AddFile(path);
  }
  std::vector<std::string> frames;
  std::string rest;
  // A path that does not list is reported by the reader, after the outputs are checked.
  if (vtkAnimSegSequenceReader::ListFrameFiles(path, frames, nullptr, &rest).empty())
  {
    for (const std::string& frame : frames)
    {
      inputs.AddFileAndFolder(frame);
    }
    inputs.AddFile(rest);
  }
}

AnimSegOutput::InputPaths AnimationInputs(const CommandLine& commandLine)
{
  AnimSegOutput::InputPaths inputs;
  AddAnimationInputs(commandLine.Positional("INPUT"), inputs);
  if (commandLine.Has("rest"))
  {
    inputs.AddFile(commandLine.Get("rest"));
  }
  return inputs;
}

OutputPlan::OutputPlan(AnimSegOutput::InputPaths inputs)
  : Inputs(std::move(inputs))
{
}

void OutputPlan::CheckApart(
  const std::string& option, const std::string& what, const std::string& path)
{
  for (const auto& earlier : this->Outputs)
  {
    if (AnimSegOutput::PathIsWithin(path, earlier.second) ||
      AnimSegOutput::PathIsWithin(earlier.second, path))
    {
      throw UsageError("cannot write " + what + " '" + path + "': it overlaps the output of " +
        earlier.first + " '" + earlier.second + "'; give " + option + " another path");
    }
  }
  this->Outputs.emplace_back(option, path);
}

void OutputPlan::Folder(const std::string& option, const std::string& what, const std::string& path)
{
  this->CheckApart(option, what, path);
  AnimSegStagedFolder folder(what);
  const std::string refused = folder.CheckTarget(path, this->Inputs);
  if (!refused.empty())
  {
    throw UsageError(refused);
  }
}

void OutputPlan::File(const std::string& option, const std::string& what, const std::string& path)
{
  this->CheckApart(option, what, path);
  AnimSegStagedFile file(what);
  const std::string refused = file.CheckTarget(path, this->Inputs);
  if (!refused.empty())
  {
    throw UsageError(refused);
  }
}
} // namespace animseg_cli
