#include "SpeedStages.h"

#include "BenchmarkErrors.h"
#include "CliProcess.h"
#include "PaperStageTimes.h"
#include "SpeedViewer.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegMotionMerge.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include "animseg/BoundaryRefinement.h"
#include "animseg/ColorPropagation.h"
#include "animseg/MeshTopology.h"
#include "animseg/MotionMerge.h"
#include "animseg/OverSegmentation.h"
#include "animseg/P2PCleaning.h"
#include "animseg/PoseClustering.h"
#include "animseg/PoseFeatures.h"
#include "animseg/RealTimeSegmentation.h"
#include "animseg/SegmentGraph.h"
#include "animseg/SkinningError.h"

#include <algorithm>
#include <sstream>

namespace animseg_benchmark
{
namespace
{
std::string ThreadsLabel(int threads)
{
  return std::to_string(threads) + (threads == 1 ? " thread" : " threads");
}

std::string ClusteringName(animseg::PoseClusteringMethod method)
{
  return method == animseg::PoseClusteringMethod::TopDown ? "TopDown" : "RegionGrowing";
}

/// One animation's measurements and what the later ones reuse (features, clusterings, the
/// Default method's over-segmentation and its cut at 18 segments).
struct SpeedRun
{
  const BenchmarkAnimation& A;
  SpeedTable& Table;
  const SpeedTargets Target;
  const int K; ///< frames
  animseg::PoseFeatureRest FeatureRest;
  animseg::PoseClusteringTopology Topology;
  std::vector<Eigen::MatrixXd> AngleFeatures, VectorFeatures;
  std::vector<Eigen::VectorXd> Weights;
  std::vector<animseg::Labels> AngleClusters10, VectorClusters10; ///< top-down, 10 clusters
  animseg::Labels DefaultOver;                                   ///< of VectorClusters10
  animseg::Labels Labels18;                                      ///< its merge-tree cut at 18

  SpeedRun(const BenchmarkAnimation& a, SpeedTable& table)
    : A(a)
    , Table(table)
    , Target(a.Name)
    , K(static_cast<int>(a.Frames.size()))
  {
    Check(this->FeatureRest.Build(a.Rest, a.Triangles), "feature rest");
    Check(this->Topology.Build(a.NumberOfVertices(), a.Triangles), "clustering topology");
  }
  const animseg::VertexAdjacency& Adjacency() const { return this->Topology.GetAdjacency(); }
};

/// Reading: three fresh readers (the first read of the program warmed the file cache).
void MeasureReading(const BenchmarkAnimation& a, const std::string& path, SpeedTable& table)
{
  std::vector<double> times;
  for (int repeat = 0; repeat < 3; ++repeat)
  {
    BenchmarkAnimation again;
    ThrowIfError(LoadBenchmarkAnimation(a.Name, path, 0, again));
    times.push_back(again.ReadSeconds * 1000.0);
  }
  const std::string frames = std::to_string(a.Frames.size()) + " frames + rest";
  table.Add("read (vtkAnimSegSequenceReader)", frames + ", best of 3",
    *std::min_element(times.begin(), times.end()), "ms", SpeedTargets(a.Name)(1000), false, "#2");
  table.Add("read (vtkAnimSegSequenceReader)", frames + ", median of 3", Median(times), "ms");
}

/// Per-pose features (rotation angle and rotation vector), 1 and 2 threads.
void MeasureFeatures(SpeedRun& run)
{
  for (bool vector : { false, true })
  {
    std::vector<animseg::PoseFeatureValues> values;
    for (int threads : { 1, 2 })
    {
      animseg::PoseFeatureSelection selection;
      selection.RotationAngle = !vector;
      selection.RotationVector = vector;
      Clock clock;
      Check(animseg::ComputePoseFeaturesForPoses(run.FeatureRest, run.A.Frames, selection, values,
              threads),
        "features");
      run.Table.Add(std::string("feature ") + (vector ? "RotationVector" : "RotationAngle"),
        std::to_string(run.K) + " poses, " + ThreadsLabel(threads),
        run.Table.Timed(clock) / run.K, "ms/pose", threads == 2 ? run.Target(5) : NoTarget,
        false, "#3");
    }
    for (const animseg::PoseFeatureValues& v : values)
    {
      (vector ? run.VectorFeatures : run.AngleFeatures)
        .push_back(vector ? Eigen::MatrixXd(v.RotationVector) : Eigen::MatrixXd(v.RotationAngle));
    }
  }
}

void MeasureWeights(SpeedRun& run)
{
  run.Weights.resize(static_cast<size_t>(run.K));
  Clock clock;
  for (int p = 0; p < run.K; ++p)
  {
    run.Weights[static_cast<size_t>(p)] =
      animseg::VertexAreas(run.A.Frames[static_cast<size_t>(p)], run.A.Triangles);
  }
  run.Table.Add("vertex-area weights", std::to_string(run.K) + " poses, 1 thread",
    run.Table.Timed(clock) / run.K, "ms/pose");
}

/// One per-pose clustering configuration; keeps the top-down ones at 10 clusters.
void MeasureClustering(
  SpeedRun& run, animseg::PoseClusteringMethod method, bool vector, int clusters, int threads)
{
  animseg::PoseClusteringParameters parameters;
  parameters.Method = method;
  parameters.NumberOfClusters = clusters;
  std::vector<animseg::Labels> labels;
  std::vector<int> counts;
  Clock clock;
  Check(animseg::ClusterPoses(run.Topology, vector ? run.VectorFeatures : run.AngleFeatures,
          run.Weights, parameters, labels, counts, threads),
    "clustering");
  run.Table.Add("clustering " + ClusteringName(method),
    std::string(vector ? "vector" : "angle") + ", K=" + std::to_string(clusters) + ", " +
      ThreadsLabel(threads),
    run.Table.Timed(clock) / run.K, "ms/pose",
    (threads == 2 && clusters == 10) ? run.Target(25) : NoTarget, false, "#3");
  if (method == animseg::PoseClusteringMethod::TopDown && clusters == 10)
  {
    (vector ? run.VectorClusters10 : run.AngleClusters10) = labels;
  }
}

void MeasureClusterings(SpeedRun& run)
{
  for (auto method : { animseg::PoseClusteringMethod::TopDown,
         animseg::PoseClusteringMethod::RegionGrowing })
  {
    for (bool vector : { false, true })
    {
      for (int clusters : { 10, 5 })
      {
        for (int threads : { 1, 2 })
        {
          MeasureClustering(run, method, vector, clusters, threads);
        }
      }
    }
  }
}

/// The paper's Table 1 configurations (angle, TopDown, offline, cleaning to 18).
void MeasurePaperConfigurations(SpeedRun& run)
{
  for (const auto& configuration : PaperConfigurations(run.K))
  {
    const PaperStageTimes t =
      MeasurePaperStages(run.A, configuration.first, configuration.second, 0);
    const std::string config = std::to_string(configuration.first) + " poses, K=" +
      std::to_string(configuration.second);
    const bool main = configuration.first == 48 && configuration.second == 10;
    run.Table.Add("over-segmentation (offline)", config, t.OverSegmentationMs, "ms",
      main ? run.Target(10) : NoTarget, false, "#4");
    run.Table.Add("over-segmentation segments", config, t.OverSegments, "segments");
    run.Table.Add("segment graph (for cleaning)", config, t.SegmentGraphMs, "ms");
    run.Table.Add("p2p-cleaning, one run", config + ", -> " + std::to_string(t.CleanedSegments),
      t.CleaningMs, "ms", main ? run.Target(5) : NoTarget, false, "#4");
  }
}

/// Solving target counts (48 poses, 10 clusters, the paper's method).
void MeasureTargetSolving(SpeedRun& run)
{
  animseg::Labels overSegmentation;
  int overSegments = 0;
  Check(animseg::ComputeOverSegmentation(
          run.Adjacency(), run.AngleClusters10, overSegmentation, overSegments),
    "over-segmentation");
  animseg::SegmentGraph graph;
  Check(animseg::BuildSegmentGraph(run.Adjacency(), run.AngleClusters10, overSegmentation,
          animseg::VertexAreas(run.A.Rest, run.A.Triangles), graph),
    "segment graph");
  for (int count : { 10, 18, 30 })
  {
    animseg::TargetSolution solution;
    Clock clock;
    Check(animseg::SolveTargetNumberOfSegments(graph, count, solution), "solve target");
    const double ms = run.Table.Timed(clock);
    std::ostringstream config;
    config << "48 poses, K=10, target " << count << " -> " << solution.Reached << " ("
           << solution.NumberOfRuns << " runs)";
    run.Table.Add(
      "solve target count (p2p)", config.str(), ms, "ms", run.Target(50), false, "#4");
  }
}

/// The real-time mode end to end (animseg::RealTimeSegmentation: feature + clustering +
/// incremental update, the current over-segmentation after every arrival), `inFlight` poses at
/// a time (1: all threads on that pose; 2: one per thread, a latency of two poses).
void MeasureRealTime(
  SpeedRun& run, animseg::PoseClusteringMethod method, bool vector, size_t inFlight)
{
  animseg::PoseClusteringParameters parameters;
  parameters.Method = method;
  parameters.NumberOfClusters = 10;
  animseg::RealTimeSegmentation stream;
  Check(stream.Initialize(run.A.Rest, run.A.Triangles,
          vector ? animseg::RealTimeFeature::RotationVector
                 : animseg::RealTimeFeature::RotationAngle,
          parameters),
    "real-time setup");
  const animseg::PoseList& frames = run.A.Frames;
  int segments = 0;
  Clock clock;
  for (size_t p = 0; p < frames.size(); p += inFlight)
  {
    const size_t end = std::min(frames.size(), p + inFlight);
    Check(inFlight == 1 ? stream.AddPose(frames[p])
                        : stream.AddPoses(animseg::PoseList(
                            frames.begin() + static_cast<std::ptrdiff_t>(p),
                            frames.begin() + static_cast<std::ptrdiff_t>(end))),
      "real-time update");
    segments = stream.NumberOfSegments();
  }
  const double seconds = run.Table.Timed(clock) / 1000.0;
  run.Table.Add(inFlight == 1 ? "real-time mode end to end" : "real-time mode, 2 poses in flight",
    ClusteringName(method) + ", " + (vector ? "vector" : "angle") + ", K=10, " +
      std::to_string(segments) + " segs",
    run.K / seconds, "poses/s", run.Target(30), true, "#4");
}

void MeasureRealTimeModes(SpeedRun& run)
{
  for (auto method : { animseg::PoseClusteringMethod::RegionGrowing,
         animseg::PoseClusteringMethod::TopDown })
  {
    for (bool vector : { false, true })
    {
      for (const size_t inFlight : { size_t(1), size_t(2) })
      {
        MeasureRealTime(run, method, vector, inFlight);
      }
    }
  }
}

/// The Default method's kernels: over-segmentation of the rotation-vector clustering, merge
/// tree, re-targeting (keeps the cut at 18), refinement.
void MeasureDefaultKernels(SpeedRun& run)
{
  int overCount = 0;
  Check(animseg::ComputeOverSegmentation(
          run.Adjacency(), run.VectorClusters10, run.DefaultOver, overCount),
    "over-segmentation");
  animseg::MotionMergeTree tree;
  Clock clock;
  Check(animseg::BuildMotionMergeTree(
          run.A.Rest, run.A.Frames, run.A.Triangles, run.DefaultOver, tree, 0),
    "motion merge");
  run.Table.Add("motion merge: build tree (kernel)",
    "from " + std::to_string(overCount) + " segments", run.Table.Timed(clock), "ms");
  for (int count : { 10, 18, 30 })
  {
    animseg::Labels cut;
    clock.Reset();
    Check(tree.Cut(count, cut), "cut");
    run.Table.Add("motion merge: re-target (Cut)", "-> " + std::to_string(count) + " segments",
      run.Table.Timed(clock), "ms", run.Target(50), false, "#7");
    if (count == 18)
    {
      run.Labels18 = cut;
    }
  }
  animseg::Labels refined;
  animseg::BoundaryRefinementResult result;
  clock.Reset();
  Check(animseg::RefineBoundaries(
          run.A.Rest, run.A.Frames, run.A.Triangles, run.Labels18, 10, refined, result, 0),
    "refinement");
  run.Table.Add("boundary refinement (kernel)",
    "18 segs, " + std::to_string(result.Iterations) + " rounds, " +
      std::to_string(result.MovedVertices) + " moves",
    run.Table.Timed(clock), "ms");
}

/// vtkAnimSegMotionMerge on the Default over-segmentation: build, then re-target.
void MeasureMotionMergeFilter(SpeedRun& run)
{
  vtkSmartPointer<vtkMultiBlockDataSet> series;
  series.TakeReference(vtkAnimSegPoseSeries::CopySeries(run.A.Series));
  vtkSmartPointer<vtkIntArray> ids = vtkAnimSegEigen::ToIntArray(run.DefaultOver, "SegmentId");
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(series))
  {
    pose->GetPointData()->AddArray(ids);
  }
  vtkNew<vtkAnimSegMotionMerge> merge;
  merge->SetInputData(series);
  merge->SetRestPoseData(run.A.RestPose);
  merge->SetNumberOfSegments(18);
  Clock clock;
  merge->Update();
  run.Table.Add("vtkAnimSegMotionMerge: first run", "build + cut at 18", run.Table.Timed(clock),
    "ms");
  merge->SetNumberOfSegments(10);
  clock.Reset();
  merge->Update();
  const double ms = run.Table.Timed(clock);
  run.Table.Add("vtkAnimSegMotionMerge: re-target",
    "18 -> 10 (tree builds: " + std::to_string(merge->GetTreeBuildCount()) + ")", ms, "ms",
    run.Target(50), false, "#7");
}

/// The whole Default pipeline (vtkAnimSegSegmentation) at 18 segments, its stages, a
/// re-targeting to 10 and the peak memory so far.
void MeasureDefaultPipeline(SpeedRun& run)
{
  vtkNew<vtkAnimSegSegmentation> pipeline;
  pipeline->SetInputData(run.A.Series);
  pipeline->SetRestPoseData(run.A.RestPose);
  pipeline->SetNumberOfSegments(18);
  Clock clock;
  pipeline->Update();
  const double seconds = run.Table.Timed(clock) / 1000.0;
  run.Table.Add("whole Default pipeline (filter)",
    std::to_string(run.K) + " poses, K=" + std::to_string(pipeline->GetUsedNumberOfClusters()) +
      ", 18 segments, after reading",
    seconds, "s", run.Target(1.0), false, "#7");
  for (int s = 0; s < pipeline->GetNumberOfStages(); ++s)
  {
    run.Table.Add(std::string("  stage ") + pipeline->GetStageName(s), "in that run",
      pipeline->GetStageSeconds(s) * 1000.0, "ms");
  }
  pipeline->SetNumberOfSegments(10);
  clock.Reset();
  pipeline->Update();
  run.Table.Add("Default pipeline re-target 18->10", "motion merge cut + refinement + copies",
    run.Table.Timed(clock), "ms");
  run.Table.Add(
    "peak memory (VmHWM)", "whole process so far", animseg_cli::PeakMemoryMiB(), "MiB");
}

/// One E_RMS evaluation (rigid assignment, affine fit) of the cut at 18, 1 and 2 threads.
void MeasureEvaluation(SpeedRun& run)
{
  for (int threads : { 1, 2 })
  {
    animseg::SkinningErrorOptions options;
    options.NumberOfThreads = threads;
    std::vector<double> times;
    animseg::SkinningErrorResult result;
    for (int repeat = 0; repeat < 3; ++repeat)
    {
      Clock clock;
      Check(animseg::ComputeSkinningError(run.A.Rest, run.A.Frames, run.Labels18, options, result),
        "E_RMS");
      times.push_back(run.Table.Timed(clock));
    }
    std::ostringstream config;
    config << "18 segs, " << ThreadsLabel(threads) << ", best of 3";
    run.Table.Add("E_RMS evaluation (affine)", config.str(),
      *std::min_element(times.begin(), times.end()), "ms",
      threads == 2 ? run.Target(100) : NoTarget, false, "#6");
  }
}

/// Colour propagation: pose to pose (the per-pose clusterings) and one segmentation.
void MeasureColours(SpeedRun& run)
{
  std::vector<animseg::SegmentColoring> colorings;
  Clock clock;
  Check(animseg::ColorSegmentationSequence(run.A.Triangles, run.AngleClusters10, colorings),
    "colours");
  run.Table.Add("colour propagation (pose clusters)", "48 poses, K=10",
    run.Table.Timed(clock) / run.K, "ms/pose");
  animseg::SegmentColoring coloring;
  clock.Reset();
  Check(animseg::ColorSegments(run.A.Triangles, run.Labels18, coloring), "colouring");
  run.Table.Add("colouring one segmentation", "18 segments", run.Table.Timed(clock), "ms");
}
} // namespace

void MeasureSpeed(const BenchmarkAnimation& animation, const std::string& path, SpeedTable& table)
{
  table.BeginAnimation(animation);
  MeasureReading(animation, path, table);
  SpeedRun run(animation, table);
  MeasureFeatures(run);
  MeasureWeights(run);
  MeasureClusterings(run);
  MeasurePaperConfigurations(run);
  MeasureTargetSolving(run);
  MeasureRealTimeModes(run);
  MeasureDefaultKernels(run);
  MeasureMotionMergeFilter(run);
  MeasureDefaultPipeline(run);
  MeasureViewer(animation, table);
  MeasureEvaluation(run);
  MeasureColours(run);
}
} // namespace animseg_benchmark
