/**
 * The two modes of the benchmark program AnimSegBenchmark, each on the arguments after the
 * program's name (and after "report"): the speed table (the default) and the report (what
 * `animseg benchmark` runs). Each returns the exit code; usage errors and bad input are thrown
 * as animseg_cli::UsageError (exit code 2).
 */
#ifndef AnimSegBenchmark_BenchmarkCommands_h
#define AnimSegBenchmark_BenchmarkCommands_h

#include <string>
#include <vector>

namespace animseg_benchmark
{
using Arguments = std::vector<std::string>;

/// `AnimSegBenchmark [options]`: the speed table of the shared animations, and optionally the
/// report.
int RunSpeedCommand(const Arguments& arguments);

/// `AnimSegBenchmark report [options]`, which is `animseg benchmark [options]`: the report.
int RunReportCommand(const Arguments& arguments);
} // namespace animseg_benchmark

#endif
