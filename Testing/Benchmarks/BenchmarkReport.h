/**
 * The benchmark report (`animseg benchmark`, `AnimSegBenchmark report`): per-stage times of
 * the paper's Table 1 configurations and the quality table of every method at every segment
 * count, on the shared animations or on any others, written as report.md, report.json and PNG
 * plots into one folder.
 *
 * The folder is checked before any work (absent, empty or AnimSeg's own by its manifest; never
 * an input; its parent must exist) and written as a staged folder with a manifest, put in place
 * at the end (AnimSegStagedFolder.h). Times are wall-clock (std::chrono::steady_clock) after
 * reading; nothing here fails because a machine is slow: targets are reported as met or missed.
 */
#ifndef AnimSegBenchmark_BenchmarkReport_h
#define AnimSegBenchmark_BenchmarkReport_h

#include <functional>
#include <string>
#include <vector>

namespace animseg_benchmark
{
struct BenchmarkReportOptions
{
  std::string DataDirectory; ///< the folder of the animations (required)
  /// The animations to report, folders (or .pvd files) under DataDirectory; empty = the shared
  /// ones (SharedAnimationNames). Any animation can be named, e.g. one written by
  /// `animseg synth`; the paper's and the prototype's reference figures exist only for the
  /// shared ones.
  std::vector<std::string> Animations;
  std::string OutputDirectory; ///< the report's folder
  std::vector<int> Counts = { 10, 14, 18, 24, 30, 40 };
  int NumberOfThreads = 0; ///< 0 = library default
  bool Plots = true;       ///< PNG plots (skipped with a message when there is no display)
  /// Prints a progress line (may be empty: nothing is printed).
  std::function<void(const std::string&)> Log;
};

/// Checks OutputDirectory, runs the report on every animation of options.Animations found
/// (missing ones are skipped with a message) and the synthetic recovery, and writes the report.
/// @return the number of animations reported; throws std::runtime_error on a failure (no
///   animation found, an unusable folder, a failing stage).
int WriteBenchmarkReport(const BenchmarkReportOptions& options);
} // namespace animseg_benchmark

#endif
