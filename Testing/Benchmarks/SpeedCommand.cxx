// AnimSegBenchmark without a mode word: the speed table of the shared animations of --data, and
// optionally the report (--report DIR).
#include "BenchmarkCommands.h"

#include "BenchmarkAnimation.h"
#include "BenchmarkReport.h"
#include "SpeedStages.h"
#include "SpeedTable.h"

#include "CliProcess.h"
#include "CommandLine.h"

#include "animseg/Threads.h"

#include <iostream>
#include <sys/stat.h>

namespace animseg_benchmark
{
namespace
{
using animseg_cli::CommandLine;
using animseg_cli::UsageError;

void DeclareSpeedOptions(CommandLine& commandLine)
{
  commandLine.AddOption("data", "DIR", "folder with horse-gallop/ and elephant-gallop/ (required)");
  commandLine.AddOption("json", "FILE", "also write the measured figures as JSON");
  commandLine.AddOption("report", "DIR",
    "also write the report of `AnimSegBenchmark report` (report.md, report.json, PNGs; the "
    "plots need X: run under xvfb-run -a)");
  commandLine.AddOption("no-plots", "", "report without PNGs");
  commandLine.AddOption(
    "counts", "N", "segment counts of the report", "10 14 18 24 30 40", true);
  commandLine.AddOption("skip-stages", "", "only the report (no speed table)");
}

void PrintIntroduction(const std::string& data)
{
  std::cout << "AnimSeg benchmark: data " << data << ", " << animseg::ResolveThreadCount(0)
            << " threads by default; load average at start " << animseg_cli::LoadAverage()
            << " (other jobs on the machine inflate every time)\n"
            << "value = wall-clock time; cpu = the process CPU time of the same figure (all "
               "threads; for a rate, poses per CPU second): on a busy machine the better estimate "
               "of the work, and for 1 thread of the unloaded time\n";
}

/// The speed table of every shared animation found in `data` (a missing or unreadable one is
/// skipped with a message), and its JSON at `json` unless empty.
void WriteSpeedTable(const std::string& data, const std::string& json)
{
  SpeedTable table;
  int found = 0;
  for (const std::string& name : SharedAnimationNames())
  {
    const std::string path = data + "/" + name;
    struct stat info;
    if (stat(path.c_str(), &info) != 0)
    {
      std::cout << "\nskipping " << name << ": '" << path << "' not found\n";
      continue;
    }
    BenchmarkAnimation animation;
    const std::string error = LoadBenchmarkAnimation(name, path, 0, animation);
    if (!error.empty())
    {
      std::cout << "\nskipping " << name << ": " << error << "\n";
      continue;
    }
    ++found;
    MeasureSpeed(animation, path, table);
  }
  if (found == 0)
  {
    std::cout << "no shared animation found in '" << data << "': nothing to benchmark\n";
  }
  if (!json.empty())
  {
    table.WriteJson(json);
    std::cout << "\nwrote " << json << "\n";
  }
}

void WriteReport(const CommandLine& commandLine)
{
  BenchmarkReportOptions options;
  options.DataDirectory = commandLine.Get("data");
  options.OutputDirectory = commandLine.Get("report");
  options.Plots = !commandLine.Has("no-plots");
  options.Counts = commandLine.GetInts("counts");
  for (int count : options.Counts)
  {
    if (count < 1)
    {
      throw UsageError("--counts takes positive integers, got " + std::to_string(count));
    }
  }
  options.Log = [](const std::string& text) { std::cerr << "report: " << text << "\n"; };
  WriteBenchmarkReport(options);
  std::cout << "wrote the report into " << options.OutputDirectory << "\n";
}
} // namespace

int RunSpeedCommand(const Arguments& arguments)
{
  CommandLine commandLine = CommandLine::ForProgram("AnimSegBenchmark",
    "Per-stage times of the AnimSeg pipeline on the shared animations of DIR (horse-gallop and "
    "elephant-gallop; a missing one is skipped with a message): one table per animation (value, "
    "unit, the process CPU time, the issue's target where there is one, and whether this run "
    "met it). A program, not a test: it never fails because the machine is slow (exit code 0 "
    "unless a stage fails or the arguments are wrong). The viewer's figures need an X display "
    "(run under xvfb-run -a). `AnimSegBenchmark report --help` describes the report mode, which "
    "`animseg benchmark` runs.");
  DeclareSpeedOptions(commandLine);
  if (!commandLine.Parse(arguments))
  {
    return 0;
  }
  if (!commandLine.Has("data"))
  {
    throw UsageError("--data DIR is required (the folder with horse-gallop/ and elephant-gallop/)");
  }
  const std::string data = commandLine.Get("data");
  PrintIntroduction(data);
  if (!commandLine.Has("skip-stages"))
  {
    WriteSpeedTable(data, commandLine.Get("json"));
  }
  if (commandLine.Has("report"))
  {
    WriteReport(commandLine);
  }
  return 0;
}
} // namespace animseg_benchmark
