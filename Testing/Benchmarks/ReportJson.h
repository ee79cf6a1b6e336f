/**
 * report.json: the figures of the report for programs (Testing/Benchmarks/update_results_page.py
 * and the comparison of runs): the machine's load, and per animation its description, the
 * Table 1 stage times, the Default run at 18 segments and every quality row; the synthetic
 * recovery; the plots.
 */
#ifndef AnimSegBenchmark_ReportJson_h
#define AnimSegBenchmark_ReportJson_h

#include "ReportContents.h"

#include <string>

namespace animseg_benchmark
{
/// Writes report.json at `path`; throws std::runtime_error when it cannot.
void WriteReportJson(const ReportContents& contents, const std::string& path);
} // namespace animseg_benchmark

#endif
