// AnimSegBenchmark report, run by `animseg benchmark`: its options, help and messages are those
// of `animseg benchmark`.
#include "BenchmarkCommands.h"

#include "BenchmarkReport.h"

#include "CliSupport.h"
#include "CommandLine.h"

#include <iostream>
#include <stdexcept>

namespace animseg_benchmark
{
namespace
{
using animseg_cli::CommandLine;
using animseg_cli::UsageError;

void DeclareReportOptions(CommandLine& commandLine)
{
  commandLine.AddOption("data", "DIR",
    "folder holding the animations: horse-gallop/ and elephant-gallop/, or those named by "
    "--animations (required)");
  commandLine.AddOption("animations", "NAME",
    "animation folders (or .pvd files) under DIR to report instead of the shared ones, e.g. "
    "ones written by `animseg synth` to score the methods on animations with known parts "
    "(the paper's and the prototype's reference figures exist only for the shared ones)",
    "", true);
  commandLine.AddOption("counts", "N", "segment counts of the quality table", "10 14 18 24 30 40",
    true);
  commandLine.AddOption("output", "REPORT_DIR",
    "folder of the report (checked before any work; replaced atomically, and only when absent, "
    "empty or written by AnimSeg: its .animseg-manifest lists everything in it; never an "
    "input; required)");
  commandLine.AddOption("no-plots", "", "write no PNG plots");
  animseg_cli::AddCommonOptions(commandLine);
}

BenchmarkReportOptions ReportOptions(const CommandLine& commandLine)
{
  if (!commandLine.Has("data"))
  {
    throw UsageError("benchmark: --data DIR is required (the folder holding the animations)");
  }
  if (!commandLine.Has("output"))
  {
    throw UsageError("benchmark: --output REPORT_DIR is required");
  }
  BenchmarkReportOptions options;
  options.DataDirectory = commandLine.Get("data");
  options.OutputDirectory = commandLine.Get("output");
  if (commandLine.Has("animations"))
  {
    options.Animations = commandLine.GetAll("animations");
  }
  options.Counts = commandLine.GetInts("counts");
  for (int count : options.Counts)
  {
    if (count < 1)
    {
      throw UsageError("benchmark: --counts must be positive, got " + std::to_string(count));
    }
  }
  options.NumberOfThreads = commandLine.GetInt("threads");
  options.Plots = !commandLine.Has("no-plots");
  options.Log = [](const std::string& text) { animseg_cli::Progress("benchmark: " + text); };
  return options;
}
} // namespace

int RunReportCommand(const Arguments& arguments)
{
  CommandLine commandLine("benchmark",
    "Runs the benchmark report on the shared animations of DIR (horse-gallop, elephant-gallop; "
    "a missing one is skipped), or on any others given by --animations: per-stage times of the "
    "paper's Table 1 configurations beside the paper's figures, and the quality table "
    "(scale-free and raw E_RMS, connectivity, exact count, time) of ours (Default and Faithful) "
    "against k-means, spectral and bottom-up, each made connected, and the fair baselines "
    "(connected + the same boundary refinement) at every count, then the ground-truth recovery "
    "on the synthetic animation. Writes REPORT_DIR/report.md, report.json and PNG plots (the "
    "plots need an X display: run under `xvfb-run -a`; without one they are skipped with a "
    "message). Progress, with an estimate of the time left, goes to stderr. The report is "
    "written by the benchmark program AnimSegBenchmark (`AnimSegBenchmark report` takes the "
    "same options), which `animseg benchmark` runs from animseg's folder.");
  DeclareReportOptions(commandLine);
  if (!commandLine.Parse(arguments))
  {
    return 0;
  }
  animseg_cli::ApplyCommonOptions(commandLine);
  const BenchmarkReportOptions options = ReportOptions(commandLine);
  try
  {
    const int animations = WriteBenchmarkReport(options);
    std::cout << "report of " << animations << " animation(s): " << options.OutputDirectory
              << "/report.md\n";
  }
  catch (const std::runtime_error& error)
  {
    throw UsageError(std::string("benchmark: ") + error.what());
  }
  return 0;
}
} // namespace animseg_benchmark
