/**
 * Running the methods and the baselines on an animation, and scoring each result: the skinning
 * error (E_RMS and its scale-free variant, rigid assignment, affine fit), the reached count and
 * the connectivity of every segment.
 *
 * Ours run the whole vtkAnimSegSegmentation pipeline from the read series (a fresh filter per
 * count); the baselines time ComputeGlobalSegmentation (connected option), the fair baselines
 * add RefineBoundaries (10 rounds, the Default method's setting), and raw k-means uses the usual
 * library settings (k-means++ seeding, best of 10 restarts) of the reference figures.
 */
#ifndef AnimSegBenchmark_QualityRuns_h
#define AnimSegBenchmark_QualityRuns_h

#include "BenchmarkAnimation.h"

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace animseg_benchmark
{
/// One scored segmentation.
struct QualityRow
{
  std::string Method; ///< a key of Methods() (QualityMethods.h)
  int Target = 0;
  int Reached = 0;
  bool Exact = false;
  int Disconnected = 0; ///< segments that are not connected
  double ERMS = std::numeric_limits<double>::quiet_NaN();
  double ScaleFree = std::numeric_limits<double>::quiet_NaN();
  double Seconds = 0.0;
  std::string Note;
};

/// One run of vtkAnimSegSegmentation (a fresh filter: the time is from scratch, after reading).
struct PipelineRun
{
  animseg::Labels Labels;
  double Seconds = 0.0;
  double CpuSeconds = 0.0; ///< process CPU time of all threads
  int Reached = 0;
  double UsedH = -1.0;
  int OverSegments = -1;
  std::vector<std::pair<std::string, double>> Stages; ///< the filter's stage names and seconds
};

/// Runs vtkAnimSegSegmentation with `method` (vtkAnimSegSegmentation::DEFAULT or FAITHFUL) at
/// `count` segments.
PipelineRun RunPipeline(const BenchmarkAnimation& animation, int method, int count, int threads);

/// The number of distinct labels (segments).
int CountLabels(const animseg::Labels& labels);

/// Scores `labels` into `row` (whose Method and Target are set).
void Score(const BenchmarkAnimation& animation, const animseg::Labels& labels, int threads,
  QualityRow& row);

/// The steps of the quality table at one count, in the order of its rows.
enum class QualityStep
{
  Default,  ///< ours (Default)
  Faithful, ///< ours (Faithful)
  KMeans,   ///< connected, fair and raw k-means
  Spectral, ///< connected and fair spectral
  BottomUp  ///< connected and fair bottom-up
};

/// Every step, in order.
const std::vector<QualityStep>& QualitySteps();

/// The step's name in progress lines ("ours (Default)", "k-means", ...).
std::string QualityStepName(QualityStep step);

/// Runs `step` at `count` segments and appends its rows to `rows`.
/// @return the pipeline run of ours (an empty run for a baseline).
PipelineRun RunQualityStep(const BenchmarkAnimation& animation, QualityStep step, int count,
  int threads, std::vector<QualityRow>& rows);
} // namespace animseg_benchmark

#endif
