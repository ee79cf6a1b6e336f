/**
 * The per-stage timing table: the times of one configuration of the paper's Table 1 (the
 * paper's method: rotation angle, top-down clustering, offline over-segmentation, p2p-cleaning
 * to 18 segments), measured on the kernels (no VTK copies), after reading.
 *
 * Feature and clustering are timed once (all poses), with the process CPU time of all threads
 * beside the wall time; the shorter stages are the best of 3 runs. "ms/pose" is the time of a
 * stage over all poses divided by the number of poses.
 */
#ifndef AnimSegBenchmark_PaperStageTimes_h
#define AnimSegBenchmark_PaperStageTimes_h

#include "BenchmarkAnimation.h"

namespace animseg_benchmark
{
/// The figures of one configuration, all in milliseconds.
struct PaperStageTimes
{
  int Poses = 0;
  int Clusters = 0;
  double FeatureMsPerPose = 0.0;           ///< rotation angle, all poses in parallel
  double FeatureCpuMsPerPose = 0.0;        ///< process CPU time (all threads) of the same
  double ClusteringMsPerPose = 0.0;        ///< top-down, vertex-area weights included
  double ClusteringCpuMsPerPose = 0.0;     ///< process CPU time (all threads) of the same
  double PropagateColorsMsPerPose = 0.0;   ///< colour propagation between consecutive pose clusterings
  double VariableMsPerPose = 0.0;          ///< variable segmentation (pairs of poses)
  double VariableColorsMsPerPose = 0.0;    ///< colour propagation between consecutive variable segmentations
  double OverSegmentationMs = 0.0;         ///< offline over-segmentation
  int OverSegments = 0;
  double SegmentGraphMs = 0.0;             ///< segment graph for the cleaning (built once)
  double CleaningMs = 0.0;                 ///< one p2p-cleaning run at the h that gives the target
  double SolveTargetMs = 0.0;              ///< solving the target count (critical h)
  int CleaningTarget = 18;
  int CleanedSegments = 0;
  double RealTimeMsPerPose = 0.0;          ///< the paper's "real-time total": the per-pose columns
  double OfflineMs = 0.0;                  ///< the paper's "off-line total": poses x per-pose + mesh stages
};

/// The configurations of the paper's Table 1 that an animation of `frames` frames has: (poses,
/// clusters) for 24 and 48 poses (those not above `frames`), each with 5 and 10 clusters.
std::vector<std::pair<int, int>> PaperConfigurations(int frames);

/// Measures one Table 1 configuration on the first `poses` frames with `numberOfThreads` threads
/// (0: the library default).
PaperStageTimes MeasurePaperStages(const BenchmarkAnimation& animation, int poses, int clusters,
  int numberOfThreads);
} // namespace animseg_benchmark

#endif
