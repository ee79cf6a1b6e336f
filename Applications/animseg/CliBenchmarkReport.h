/**
 * The AnimSeg benchmark report (the evaluation issue's report): per-stage times of the paper's
 * Table 1 configurations and the quality table of every method at every segment count, written
 * as report.md, report.json and PNG plots (VTK charts, off-screen; rendering needs an X display,
 * e.g. `xvfb-run -a`, and is skipped with a message without one).
 *
 * Used by `animseg benchmark` (CommandBenchmark.cxx) and by the benchmark program
 * Testing/Benchmarks/AnimSegBenchmark.cxx (which compiles this file and CliProcess.cxx into
 * itself). No other dependency on the CLI: errors are thrown as std::runtime_error.
 *
 * Timing conventions: wall-clock time (std::chrono::steady_clock) of each call, after reading;
 * "ms/pose" is the time of a stage over all poses divided by the number of poses. Nothing here
 * ever fails because a machine is slow: targets are reported as met or missed, never asserted.
 */
#ifndef animseg_CliBenchmarkReport_h
#define animseg_CliBenchmarkReport_h

#include "CliProcess.h"

#include "vtkSmartPointer.h"

#include "animseg/Types.h"

#include <functional>
#include <string>
#include <vector>

class vtkMultiBlockDataSet;
class vtkPolyData;

namespace animseg_cli
{
/// The shared animations the benchmark and the report run on, in order.
const std::vector<std::string>& SharedAnimationNames();

/// The data folder: `requested` when not empty, else $ANIMSEG_SHARED_DATA, else "../shared/data".
std::string FindSharedDataDirectory(const std::string& requested);

/// An animation read with vtkAnimSegSequenceReader, and its kernel-side copies.
struct BenchmarkAnimation
{
  std::string Name;
  std::string Path;
  std::string RestSource;
  vtkSmartPointer<vtkMultiBlockDataSet> Series; ///< the frames (rest pose not included)
  vtkSmartPointer<vtkPolyData> RestPose;
  animseg::Points Rest;
  animseg::PoseList Frames;
  animseg::Triangles Triangles;
  double ReadSeconds = 0.0;
  double BoundingBoxDiagonal = 0.0;
  int NumberOfVertices() const { return static_cast<int>(this->Rest.rows()); }
};

/// Reads `path` (a folder of frames or a .pvd) with the reader's rest-pose convention.
/// @return "" on success, else the reader's error message.
std::string LoadBenchmarkAnimation(const std::string& name, const std::string& path,
  int numberOfThreads, BenchmarkAnimation& animation);

/// The first `poses` frames of an animation as a new series (the leaves are shared).
vtkSmartPointer<vtkMultiBlockDataSet> FirstFrames(vtkMultiBlockDataSet* series, int poses);

/// Per-stage times of one configuration of the paper's Table 1 (the paper's method: rotation
/// angle, top-down clustering, offline over-segmentation, p2p-cleaning to 18 segments), measured
/// on the kernels (no VTK copies), all in milliseconds.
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

/// Measures one Table 1 configuration on the first `poses` frames.
PaperStageTimes MeasurePaperStages(const BenchmarkAnimation& animation, int poses, int clusters,
  int numberOfThreads);

/// Options of the report.
struct BenchmarkReportOptions
{
  std::string DataDirectory;   ///< "" = FindSharedDataDirectory("")
  /// The animations to report, folders (or .pvd files) under DataDirectory; empty = the shared
  /// ones (SharedAnimationNames). Any animation can be named, e.g. one written by
  /// `animseg synth`, to score the methods beyond the shared data; the paper's and the
  /// prototype's reference figures exist only for the shared ones.
  std::vector<std::string> Animations;
  /// The report's folder, written atomically with a manifest (AnimSegStagedFolder.h): replaced
  /// only when absent, empty or written by AnimSeg, never an input; its parent must exist.
  std::string OutputDirectory;
  std::vector<int> Counts = { 10, 14, 18, 24, 30, 40 };
  int NumberOfThreads = 0;     ///< 0 = library default
  bool Plots = true;           ///< PNG plots (skipped with a message when there is no display)
  /// Progress lines (may be empty).
  std::function<void(const std::string&)> Log;
};

/// Checks OutputDirectory first, runs the report on every animation of options.Animations found
/// (missing ones are skipped with a message) and writes report.md, report.json and the PNGs into
/// OutputDirectory.
/// @return the number of animations reported; throws std::runtime_error on a failure (no data
///   found, an unwritable folder, a failing stage).
int WriteBenchmarkReport(const BenchmarkReportOptions& options);
} // namespace animseg_cli

#endif
