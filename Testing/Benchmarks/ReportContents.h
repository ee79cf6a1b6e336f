/**
 * Everything the report's files (report.md, report.json, the plots) show, gathered before they
 * are written.
 */
#ifndef AnimSegBenchmark_ReportContents_h
#define AnimSegBenchmark_ReportContents_h

#include "AnimationReport.h"
#include "SyntheticRecovery.h"

#include <string>
#include <vector>

namespace animseg_benchmark
{
struct ReportContents
{
  std::vector<AnimationReport> Animations;
  SyntheticResult Synthetic;
  std::vector<int> Counts;         ///< the segment counts of the quality table
  int Threads = 0;                 ///< the thread count used (resolved)
  bool NamedAnimations = false;    ///< the animations were given by --animations
  std::string LoadAtStart;         ///< load average (1, 5, 15 min) at the start
  std::string LoadAtEnd;           ///< and at the end
  std::vector<std::string> Plots;  ///< the PNG files written, relative to the report's folder
};
} // namespace animseg_benchmark

#endif
