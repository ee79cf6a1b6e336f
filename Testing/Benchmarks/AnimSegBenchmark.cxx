// AnimSegBenchmark: the benchmark program of AnimSeg, a lab tool kept apart from the tests (it
// never fails because a machine is slow).
//
//   AnimSegBenchmark --data DIR [--json FILE] [--report DIR] ...   the speed table
//   AnimSegBenchmark report --data DIR --output REPORT_DIR ...      the report
//
// The report mode is what `animseg benchmark` runs, with its options, messages and exit codes
// (0 done, 2 bad usage, input or output, or a failing stage). `--help` after either describes
// its options. The speed table exits with 1 when a stage fails. Ctrl-C (130) or SIGTERM (143)
// removes an unfinished report.
#include "BenchmarkCommands.h"

#include "CliInterrupts.h"
#include "CommandLine.h"

#include <exception>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  const animseg_benchmark::Arguments arguments(argv + 1, argv + argc);
  const bool report = !arguments.empty() && arguments[0] == "report";
  // The report mode is `animseg benchmark`: its messages are animseg's.
  const std::string program = report ? "animseg" : "AnimSegBenchmark";
  animseg_cli::HandleInterrupts(program); // before any thread starts
  try
  {
    return report ? animseg_benchmark::RunReportCommand(
                      animseg_benchmark::Arguments(arguments.begin() + 1, arguments.end()))
                  : animseg_benchmark::RunSpeedCommand(arguments);
  }
  catch (const animseg_cli::UsageError& error)
  {
    std::cerr << program << ": " << error.what() << "\n";
    return 2;
  }
  catch (const std::exception& error)
  {
    std::cerr << program << ": " << error.what() << "\n";
    return 1;
  }
}
