/**
 * The speed table of one animation: reading, the per-pose features and clusterings at 1 and 2
 * threads, the paper's Table 1 configurations, solving target counts, the real-time mode end to
 * end, the Default method's kernels (merge tree, re-targeting, refinement) and filters
 * (vtkAnimSegMotionMerge, the whole pipeline), the viewer, the E_RMS evaluation and the colour
 * propagation. Each figure is a line of the SpeedTable, with the target where there is
 * one (on the elephant gallop).
 */
#ifndef AnimSegBenchmark_SpeedStages_h
#define AnimSegBenchmark_SpeedStages_h

#include "BenchmarkAnimation.h"
#include "SpeedTable.h"

#include <string>

namespace animseg_benchmark
{
/// Measures `animation`, read from `path` (read again for the reading figures).
void MeasureSpeed(const BenchmarkAnimation& animation, const std::string& path, SpeedTable& table);
} // namespace animseg_benchmark

#endif
