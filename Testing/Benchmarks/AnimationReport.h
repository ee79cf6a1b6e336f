/**
 * The report of one animation: what it is, the per-stage times of the paper's Table 1
 * configurations, the quality table (every step of QualityRuns.h at every segment count) and
 * the Default method's run at 18 segments.
 */
#ifndef AnimSegBenchmark_AnimationReport_h
#define AnimSegBenchmark_AnimationReport_h

#include "BenchmarkAnimation.h"
#include "PaperStageTimes.h"
#include "QualityRuns.h"
#include "ReportProgress.h"

#include <string>
#include <vector>

namespace animseg_benchmark
{
struct AnimationReport
{
  std::string Name;
  int Vertices = 0, Triangles = 0, Frames = 0;
  double Diagonal = 0.0;
  std::string RestSource; ///< relative to the animation's folder when inside it
  double ReadSeconds = 0.0;
  std::vector<PaperStageTimes> Stages;
  std::vector<QualityRow> Quality;
  PipelineRun Default18;
  double PeakMiB = -1.0; ///< the process's peak memory after this animation
};

/// The segment counts of `counts` that an animation of `vertices` vertices has (1..vertices).
std::vector<int> QualityCounts(const std::vector<int>& counts, int vertices);

/// Plans the progress steps of RunAnimation for the animation `name` of `frames` frames and
/// `vertices` vertices, each of weight vertices times frames.
void PlanAnimation(const std::string& name, int frames, int vertices,
  const std::vector<int>& counts, ReportProgress& progress);

/// Measures the animation: the Table 1 configurations, then the quality table at `counts`,
/// with `threads` threads (0: the library default), one progress step each.
AnimationReport RunAnimation(const BenchmarkAnimation& animation, const std::vector<int>& counts,
  int threads, ReportProgress& progress);

/// The row of `method` at `target` segments, or nullptr.
const QualityRow* FindRow(const AnimationReport& report, const std::string& method, int target);
} // namespace animseg_benchmark

#endif
