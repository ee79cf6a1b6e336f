/**
 * The methods of the report's quality table, in the order of its rows: ours (Default and
 * Faithful), the baselines made connected, the fair baselines (connected + the Default method's
 * boundary refinement) and raw k-means (the reference check). Each has a key (report.json), a
 * label (report.md) and a plot colour.
 */
#ifndef AnimSegBenchmark_QualityMethods_h
#define AnimSegBenchmark_QualityMethods_h

#include <string>
#include <vector>

namespace animseg_benchmark
{
struct MethodInfo
{
  std::string Key;
  std::string Label;
  double Color[3];
};

/// Every method of the table, in order.
const std::vector<MethodInfo>& Methods();

/// The label of the method `key` (the key itself when unknown).
std::string MethodLabel(const std::string& key);
} // namespace animseg_benchmark

#endif
