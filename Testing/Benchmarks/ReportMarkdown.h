/**
 * report.md: the report for people. Sections: the animations, the per-stage times beside the
 * paper's Table 1, the Default method's stages at 18 segments, the quality grid (scale-free
 * E_RMS by method and count), every run, the targets met or missed, the plots.
 */
#ifndef AnimSegBenchmark_ReportMarkdown_h
#define AnimSegBenchmark_ReportMarkdown_h

#include "ReportContents.h"

#include <string>

namespace animseg_benchmark
{
/// Writes report.md at `path`; throws std::runtime_error when it cannot.
void WriteMarkdown(const ReportContents& contents, const std::string& path);
} // namespace animseg_benchmark

#endif
