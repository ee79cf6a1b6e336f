#include "BenchmarkReport.h"

#include "AnimationReport.h"
#include "BenchmarkErrors.h"
#include "CliProcess.h"
#include "ReportContents.h"
#include "ReportJson.h"
#include "ReportMarkdown.h"
#include "ReportPlots.h"
#include "SyntheticRecovery.h"

#include "AnimSegStagedFolder.h"

#include "vtkAnimSegSequenceReader.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include "animseg/Threads.h"

#include <stdexcept>
#include <sys/stat.h>

namespace animseg_benchmark
{
namespace
{
const char* const SyntheticName = "synthetic animation";
const char* const SyntheticStep = "ground-truth recovery";

bool PathExists(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0;
}

/// The animations the report reads: each one's folder (or .pvd) and what it lists.
AnimSegOutput::InputPaths ReportInputs(
  const std::string& data, const std::vector<std::string>& names)
{
  AnimSegOutput::InputPaths inputs;
  for (const std::string& name : names)
  {
    const std::string path = data + "/" + name;
    inputs.AddFolder(path);
    std::vector<std::string> frames;
    if (vtkAnimSegSequenceReader::ListFrameFiles(path, frames).empty())
    {
      for (const std::string& frame : frames)
      {
        inputs.AddFileAndFolder(frame);
      }
    }
  }
  return inputs;
}

/// Plans the steps of the animation at `path` from its frame list and first frame (nothing
/// when they cannot be read: reading it reports why).
void PlanAnimationAt(const std::string& name, const std::string& path,
  const std::vector<int>& counts, ReportProgress& progress)
{
  std::vector<std::string> frames;
  vtkNew<vtkPolyData> first;
  if (!vtkAnimSegSequenceReader::ListFrameFiles(path, frames).empty() || frames.empty() ||
    !vtkAnimSegSequenceReader::ReadMeshFile(frames.front(), first).empty())
  {
    return;
  }
  PlanAnimation(name, static_cast<int>(frames.size()),
    static_cast<int>(first->GetNumberOfPoints()), counts, progress);
}

/// Reads and measures every animation found; throws when none is.
std::vector<AnimationReport> MeasureAnimations(const BenchmarkReportOptions& options,
  const std::vector<std::string>& names, ReportProgress& progress)
{
  std::vector<AnimationReport> reports;
  for (const std::string& name : names)
  {
    const std::string path = options.DataDirectory + "/" + name;
    if (!PathExists(path))
    {
      progress.Log("skipping " + name + ": '" + path + "' not found");
      progress.Drop(name);
      continue;
    }
    progress.Log("reading " + path);
    BenchmarkAnimation animation;
    ThrowIfError(LoadBenchmarkAnimation(name, path, options.NumberOfThreads, animation));
    reports.push_back(RunAnimation(animation, options.Counts, options.NumberOfThreads, progress));
  }
  if (reports.empty())
  {
    std::string expected;
    for (const std::string& name : names)
    {
      expected += (expected.empty() ? "" : " and ") + name + "/";
    }
    throw std::runtime_error("no animation found in '" + options.DataDirectory + "' (expected " +
      expected + "; set --data or --animations)");
  }
  return reports;
}

/// Everything the report shows: the animations measured, then the synthetic recovery.
ReportContents MeasureReport(const BenchmarkReportOptions& options,
  const std::vector<std::string>& names, ReportProgress& progress)
{
  ReportContents contents;
  contents.LoadAtStart = animseg_cli::LoadAverage();
  contents.Counts = options.Counts;
  contents.Threads = animseg::ResolveThreadCount(options.NumberOfThreads);
  contents.NamedAnimations = !options.Animations.empty();
  for (const std::string& name : names)
  {
    PlanAnimationAt(name, options.DataDirectory + "/" + name, options.Counts, progress);
  }
  progress.Plan(SyntheticName, SyntheticStep, 0, 0.0);
  contents.Animations = MeasureAnimations(options, names, progress);
  progress.Step(SyntheticName, SyntheticStep, 0, SyntheticStep);
  contents.Synthetic = RunSyntheticRecovery(options.NumberOfThreads);
  return contents;
}

/// The plots (none without a display or when not asked for), report.md and report.json, each
/// listed in the manifest before it is written into the staged folder.
void WriteReportFiles(const BenchmarkReportOptions& options, ReportContents& contents,
  AnimSegStagedFolder& folder, const ReportProgress& progress)
{
  auto output = [&folder](const std::string& name) {
    ThrowIfError(folder.Declare({ name }));
    return folder.StagedPath(name);
  };
  if (options.Plots && !HaveDisplay())
  {
    progress.Log("no X display: the PNG plots are skipped (run under `xvfb-run -a`)");
  }
  else if (options.Plots)
  {
    contents.Plots = WritePlots(contents.Animations, output);
  }
  contents.LoadAtEnd = animseg_cli::LoadAverage();
  WriteMarkdown(contents, output("report.md"));
  WriteReportJson(contents, output("report.json"));
}
} // namespace

int WriteBenchmarkReport(const BenchmarkReportOptions& options)
{
  if (options.DataDirectory.empty() || options.OutputDirectory.empty())
  {
    throw std::runtime_error("the report needs a data folder and an output folder");
  }
  const std::vector<std::string>& names =
    options.Animations.empty() ? SharedAnimationNames() : options.Animations;
  AnimSegStagedFolder folder("report");
  ThrowIfError(
    folder.CheckTarget(options.OutputDirectory, ReportInputs(options.DataDirectory, names)));
  ReportProgress progress(options.Log);
  ReportContents contents = MeasureReport(options, names, progress);
  ThrowIfError(folder.Create());
  WriteReportFiles(options, contents, folder, progress);
  std::string warning;
  ThrowIfError(folder.Commit(warning));
  if (!warning.empty())
  {
    progress.Log(warning);
  }
  progress.Log("wrote " + options.OutputDirectory + "/report.md, report.json and " +
    std::to_string(contents.Plots.size()) + " plots");
  return static_cast<int>(contents.Animations.size());
}
} // namespace animseg_benchmark
