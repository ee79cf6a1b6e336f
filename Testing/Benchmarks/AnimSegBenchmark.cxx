// AnimSegBenchmark: per-stage times of the AnimSeg pipeline on the shared animations.
//
//   AnimSegBenchmark [--data DIR] [--json FILE] [--report DIR] [--no-plots] [--counts 10 14 ...]
//
// DIR defaults to $ANIMSEG_SHARED_DATA, else ../shared/data; horse-gallop and elephant-gallop
// are benchmarked when present (a missing one is skipped with a message). Prints one table per
// animation (value, unit, the issue's target where there is one, and whether this run met it);
// --json writes the same records; --report DIR also writes the quality report (report.md,
// report.json, PNG plots; the plots need an X display: run under `xvfb-run -a`).
// This is a program, not a test: it never fails because the machine is slow (exit code 0 unless
// a stage fails or the arguments are wrong).
#include "CliBenchmarkReport.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegMotionMerge.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkAnimSegViewer.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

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
#include "animseg/Threads.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <time.h>

namespace
{
using animseg_cli::BenchmarkAnimation;

/// Process CPU time (all threads) in ms.
double ProcessCpuMs()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1000.0 + t.tv_nsec / 1.0e6;
}

/// CPU time / wall time of the last Clock::Ms() call (NaN when not applicable): the next Add()
/// prints value × ratio as the process CPU time of the figure, which on a machine shared with
/// other jobs is the better estimate of the work done (for one thread, of the unloaded time).
double CpuRatio = std::numeric_limits<double>::quiet_NaN();

class Clock
{
public:
  Clock() { this->Reset(); }
  void Reset()
  {
    this->Start = std::chrono::steady_clock::now();
    this->CpuStart = ProcessCpuMs();
  }
  double Ms() const
  {
    const double wall =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - this->Start)
        .count();
    CpuRatio = wall > 0 ? (ProcessCpuMs() - this->CpuStart) / wall : 0.0;
    return wall;
  }

private:
  std::chrono::steady_clock::time_point Start;
  double CpuStart = 0.0;
};

void Check(const animseg::Status& status, const std::string& what)
{
  if (!status.IsOk())
  {
    throw std::runtime_error(what + ": " + status.Message());
  }
}

const double NoTarget = std::numeric_limits<double>::quiet_NaN();

/// One measured figure.
struct Record
{
  std::string Animation;
  std::string Stage;
  std::string Config;
  double Value = 0.0;
  std::string Unit;
  double Target = NoTarget; ///< the issue's target (NaN: none)
  bool AtLeast = false;     ///< the target is a minimum (poses/s) instead of a maximum
  std::string Issue;        ///< where the target comes from
  double Cpu = NoTarget;    ///< process CPU time of the figure, same unit (NaN: not measured)
};

std::vector<Record> Records;

void Add(const std::string& animation, const std::string& stage, const std::string& config,
  double value, const std::string& unit, double target = NoTarget, bool atLeast = false,
  const std::string& issue = std::string())
{
  // A rate (poses/s) per CPU second is value / ratio; a time is value * ratio.
  const double cpu = !(std::isfinite(CpuRatio) && CpuRatio > 0) ? NoTarget
    : (unit == "poses/s" ? value / CpuRatio : value * CpuRatio);
  CpuRatio = NoTarget;
  Records.push_back({ animation, stage, config, value, unit, target, atLeast, issue, cpu });
  const Record& r = Records.back();
  std::ostringstream line;
  const bool integral = unit == "segments" || value >= 1000;
  line << std::left << std::setw(36) << stage << std::setw(50) << config << std::right
       << std::setw(10) << std::fixed
       << std::setprecision(integral ? 0 : (value >= 10 ? 2 : 3)) << value << " "
       << std::left << std::setw(9) << unit;
  {
    std::ostringstream c;
    if (std::isfinite(cpu))
    {
      c << std::fixed << std::setprecision(cpu >= 1000 ? 0 : (cpu >= 10 ? 2 : 3)) << cpu;
    }
    line << std::right << std::setw(10) << c.str() << "  " << std::left;
  }
  if (std::isfinite(target))
  {
    const bool met = atLeast ? value >= target : value <= target;
    std::ostringstream t;
    t << (atLeast ? ">= " : "<= ") << target << " " << unit << " (" << issue << ")";
    line << std::setw(30) << t.str() << (met ? "met" : "MISSED");
  }
  (void)r;
  std::cout << line.str() << "\n" << std::flush;
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

std::string ThreadsLabel(int threads)
{
  return std::to_string(threads) + (threads == 1 ? " thread" : " threads");
}

Eigen::MatrixXd FeatureMatrix(const animseg::PoseFeatureValues& values, bool vector)
{
  if (vector)
  {
    return Eigen::MatrixXd(values.RotationVector);
  }
  return Eigen::MatrixXd(values.RotationAngle);
}

/// The interactive viewer (off-screen, the window size of `animseg view`): what one change of
/// the resolution slider or of the pose costs, pipeline update, colouring and render included.
/// Needs an X display (run under xvfb-run); skipped with a message without one.
template <typename Target>
void BenchmarkViewer(const BenchmarkAnimation& a, Target target)
{
  const std::string& name = a.Name;
  if (!std::getenv("DISPLAY"))
  {
    std::cout << "viewer: skipped (no X display; run under xvfb-run -a)\n";
    return;
  }
  const int changes = 6;
  for (const bool faithful : { true, false })
  {
    vtkNew<vtkAnimSegSegmentation> pipeline;
    pipeline->SetInputData(a.Series);
    pipeline->SetRestPoseData(a.RestPose);
    if (faithful)
    {
      pipeline->SetMethodToFaithful();
    }
    pipeline->SetNumberOfSegments(18);
    pipeline->Update();
    vtkNew<vtkAnimSegViewer> viewer;
    viewer->SetInputConnection(pipeline->GetOutputPort());
    viewer->SetResolutionAlgorithm(pipeline);
    viewer->SetResolutionParameterToNumberOfSegments();
    viewer->SetResolutionRange(1, 60);
    viewer->SetResolution(18);
    viewer->OffScreenOn();
    if (!viewer->Initialize())
    {
      std::cout << "viewer: skipped (the render window could not start)\n";
      return;
    }
    // Slider steps as a user makes them: one count at a time, down from 18.
    std::vector<double> total, upstream, colour, render;
    for (int c = 0; c < changes; ++c)
    {
      const int count = 17 - c;
      const int ok = faithful ? viewer->SetResolution(count) : viewer->PreviewResolution(count);
      Check(ok ? animseg::Status::Ok() : animseg::Status::Error("the viewer update failed"),
        "viewer");
      total.push_back(viewer->GetLastChangeSeconds() * 1000.0);
      upstream.push_back(viewer->GetLastUpstreamSeconds() * 1000.0);
      colour.push_back(viewer->GetLastColorSeconds() * 1000.0);
      render.push_back(viewer->GetLastRenderSeconds() * 1000.0);
    }
    const std::string what = faithful ? "viewer: slider step (faithful)"
                                      : "viewer: slider drag step (default)";
    const std::string how = faithful ? "re-cleaning" : "preview: merge-tree cut";
    Add(name, what, how + ", median of " + std::to_string(changes), Median(total), "ms",
      target(50), false, "#5");
    Add(name, "  pipeline update", "median, in those steps", Median(upstream), "ms");
    Add(name, "  colouring", "median, in those steps", Median(colour), "ms");
    Add(name, "  render", "median, in those steps", Median(render), "ms");
    if (!faithful)
    {
      Clock clock;
      viewer->SetResolution(17 - changes + 1);
      Add(name, "viewer: slider release (default)", "refinement of the previewed count",
        clock.Ms(), "ms");
      clock.Reset();
      viewer->SetResolution(18); // refined when the viewer opened
      Add(name, "viewer: back to a refined count", "remembered result (18)", clock.Ms(), "ms");
    }
    if (faithful)
    {
      std::vector<double> poses;
      for (int p = 1; p <= changes; ++p)
      {
        viewer->SetPose(p);
        poses.push_back(viewer->GetLastChangeSeconds() * 1000.0);
      }
      Add(name, "viewer: pose step", "median of " + std::to_string(changes), Median(poses), "ms");
    }
  }
}

void BenchmarkAnimationStages(const BenchmarkAnimation& a, const std::string& path)
{
  const std::string& name = a.Name;
  const int n = a.NumberOfVertices();
  const int k = static_cast<int>(a.Frames.size());
  const bool elephant = name == "elephant-gallop";
  auto target = [elephant](double value) { return elephant ? value : NoTarget; };

  std::cout << "\n=== " << name << ": " << k << " frames, " << n << " vertices, "
            << a.Triangles.rows() << " triangles, rest pose " << a.RestSource << "\n";
  std::cout << std::left << std::setw(36) << "stage" << std::setw(50) << "configuration"
            << std::right << std::setw(10) << "value" << " " << std::left << std::setw(9)
            << "unit" << std::right << std::setw(10) << "cpu" << "  " << std::left << std::setw(30)
            << "target (issue)" << "verdict\n";

  // Reading: three fresh readers (the first read of the program warmed the file cache).
  {
    std::vector<double> times;
    for (int repeat = 0; repeat < 3; ++repeat)
    {
      BenchmarkAnimation again;
      const std::string error = animseg_cli::LoadBenchmarkAnimation(name, path, 0, again);
      if (!error.empty())
      {
        throw std::runtime_error(error);
      }
      times.push_back(again.ReadSeconds * 1000.0);
    }
    Add(name, "read (vtkAnimSegSequenceReader)", std::to_string(k) + " frames + rest, best of 3",
      *std::min_element(times.begin(), times.end()), "ms", target(1000), false, "#2");
    Add(name, "read (vtkAnimSegSequenceReader)", std::to_string(k) + " frames + rest, median of 3",
      Median(times), "ms");
  }

  animseg::PoseFeatureRest featureRest;
  Check(featureRest.Build(a.Rest, a.Triangles), "feature rest");
  animseg::PoseClusteringTopology topology;
  Check(topology.Build(n, a.Triangles), "clustering topology");
  const animseg::VertexAdjacency& adjacency = topology.GetAdjacency();

  // Per-pose features, 1 and 2 threads.
  std::vector<animseg::PoseFeatureValues> angleValues, vectorValues;
  for (bool vector : { false, true })
  {
    for (int threads : { 1, 2 })
    {
      animseg::PoseFeatureSelection selection;
      selection.RotationAngle = !vector;
      selection.RotationVector = vector;
      std::vector<animseg::PoseFeatureValues>& values = vector ? vectorValues : angleValues;
      Clock clock;
      Check(animseg::ComputePoseFeaturesForPoses(featureRest, a.Frames, selection, values, threads),
        "features");
      Add(name, std::string("feature ") + (vector ? "RotationVector" : "RotationAngle"),
        std::to_string(k) + " poses, " + ThreadsLabel(threads), clock.Ms() / k, "ms/pose",
        threads == 2 ? target(5) : NoTarget, false, "#3");
    }
  }
  std::vector<Eigen::MatrixXd> angleFeatures, vectorFeatures;
  for (int p = 0; p < k; ++p)
  {
    angleFeatures.push_back(FeatureMatrix(angleValues[static_cast<size_t>(p)], false));
    vectorFeatures.push_back(FeatureMatrix(vectorValues[static_cast<size_t>(p)], true));
  }
  std::vector<Eigen::VectorXd> weights(static_cast<size_t>(k));
  {
    Clock clock;
    for (int p = 0; p < k; ++p)
    {
      weights[static_cast<size_t>(p)] = animseg::VertexAreas(a.Frames[static_cast<size_t>(p)], a.Triangles);
    }
    Add(name, "vertex-area weights", std::to_string(k) + " poses, 1 thread", clock.Ms() / k,
      "ms/pose");
  }

  // Per-pose clustering.
  std::vector<animseg::Labels> angleClusters10, vectorClusters10;
  for (auto method : { animseg::PoseClusteringMethod::TopDown,
         animseg::PoseClusteringMethod::RegionGrowing })
  {
    for (bool vector : { false, true })
    {
      for (int clusters : { 10, 5 })
      {
        for (int threads : { 1, 2 })
        {
          animseg::PoseClusteringParameters parameters;
          parameters.Method = method;
          parameters.NumberOfClusters = clusters;
          std::vector<animseg::Labels> labels;
          std::vector<int> counts;
          Clock clock;
          Check(animseg::ClusterPoses(topology, vector ? vectorFeatures : angleFeatures, weights,
                  parameters, labels, counts, threads),
            "clustering");
          const std::string methodName =
            method == animseg::PoseClusteringMethod::TopDown ? "TopDown" : "RegionGrowing";
          Add(name, "clustering " + methodName,
            std::string(vector ? "vector" : "angle") + ", K=" + std::to_string(clusters) + ", " +
              ThreadsLabel(threads),
            clock.Ms() / k, "ms/pose",
            (threads == 2 && clusters == 10) ? target(25) : NoTarget, false, "#3");
          if (method == animseg::PoseClusteringMethod::TopDown && clusters == 10)
          {
            (vector ? vectorClusters10 : angleClusters10) = labels;
          }
        }
      }
    }
  }

  // The paper's Table 1 configurations (angle, TopDown, offline, cleaning to 18).
  for (int poses : { 24, 48 })
  {
    for (int clusters : { 5, 10 })
    {
      const animseg_cli::PaperStageTimes t =
        animseg_cli::MeasurePaperStages(a, poses, clusters, 0);
      const std::string config = std::to_string(poses) + " poses, K=" + std::to_string(clusters);
      const bool main = poses == 48 && clusters == 10;
      Add(name, "over-segmentation (offline)", config, t.OverSegmentationMs, "ms",
        main ? target(10) : NoTarget, false, "#4");
      Add(name, "over-segmentation segments", config, t.OverSegments, "segments");
      Add(name, "segment graph (for cleaning)", config, t.SegmentGraphMs, "ms");
      Add(name, "p2p-cleaning, one run", config + ", -> " + std::to_string(t.CleanedSegments),
        t.CleaningMs, "ms", main ? target(5) : NoTarget, false, "#4");
    }
  }

  // Solving target counts (48 poses, 10 clusters, the paper's method).
  animseg::Labels overSegmentation;
  int overSegments = 0;
  Check(animseg::ComputeOverSegmentation(adjacency, angleClusters10, overSegmentation, overSegments),
    "over-segmentation");
  animseg::SegmentGraph graph;
  Check(animseg::BuildSegmentGraph(adjacency, angleClusters10, overSegmentation,
          animseg::VertexAreas(a.Rest, a.Triangles), graph),
    "segment graph");
  for (int count : { 10, 18, 30 })
  {
    animseg::TargetSolution solution;
    Clock clock;
    Check(animseg::SolveTargetNumberOfSegments(graph, count, solution), "solve target");
    const double ms = clock.Ms();
    std::ostringstream config;
    config << "48 poses, K=10, target " << count << " -> " << solution.Reached << " ("
           << solution.NumberOfRuns << " runs)";
    Add(name, "solve target count (p2p)", config.str(), ms, "ms", target(50), false, "#4");
  }
  // Real-time mode end to end (animseg::RealTimeSegmentation): feature + clustering +
  // incremental update, the current over-segmentation after every arrival. One pose at a time
  // (all threads on that pose), and two poses in flight (one per thread, a latency of two poses).
  for (auto method : { animseg::PoseClusteringMethod::RegionGrowing,
         animseg::PoseClusteringMethod::TopDown })
  {
    for (bool vector : { false, true })
    {
      for (const size_t inFlight : { size_t(1), size_t(2) })
      {
        animseg::PoseClusteringParameters parameters;
        parameters.Method = method;
        parameters.NumberOfClusters = 10;
        animseg::RealTimeSegmentation stream;
        Check(stream.Initialize(a.Rest, a.Triangles,
                vector ? animseg::RealTimeFeature::RotationVector
                       : animseg::RealTimeFeature::RotationAngle,
                parameters),
          "real-time setup");
        int segments = 0;
        Clock clock;
        for (size_t p = 0; p < a.Frames.size(); p += inFlight)
        {
          const size_t end = std::min(a.Frames.size(), p + inFlight);
          Check(inFlight == 1 ? stream.AddPose(a.Frames[p])
                              : stream.AddPoses(animseg::PoseList(
                                  a.Frames.begin() + static_cast<std::ptrdiff_t>(p),
                                  a.Frames.begin() + static_cast<std::ptrdiff_t>(end))),
            "real-time update");
          segments = stream.NumberOfSegments();
        }
        const double seconds = clock.Ms() / 1000.0;
        const std::string methodName =
          method == animseg::PoseClusteringMethod::TopDown ? "TopDown" : "RegionGrowing";
        Add(name, inFlight == 1 ? "real-time mode end to end" : "real-time mode, 2 poses in flight",
          methodName + ", " + (vector ? "vector" : "angle") + ", K=10, " +
            std::to_string(segments) + " segs",
          k / seconds, "poses/s", target(30), true, "#4");
      }
    }
  }

  // Default method, kernels: over-segmentation of the rotation-vector clustering, merge tree,
  // re-targeting, refinement.
  animseg::Labels defaultOver;
  int defaultOverCount = 0;
  Check(animseg::ComputeOverSegmentation(adjacency, vectorClusters10, defaultOver, defaultOverCount),
    "over-segmentation");
  animseg::MotionMergeTree tree;
  {
    Clock clock;
    Check(animseg::BuildMotionMergeTree(a.Rest, a.Frames, a.Triangles, defaultOver, tree, 0),
      "motion merge");
    Add(name, "motion merge: build tree (kernel)",
      "from " + std::to_string(defaultOverCount) + " segments", clock.Ms(), "ms");
  }
  animseg::Labels labels18;
  for (int count : { 10, 18, 30 })
  {
    animseg::Labels cut;
    Clock clock;
    Check(tree.Cut(count, cut), "cut");
    Add(name, "motion merge: re-target (Cut)", "-> " + std::to_string(count) + " segments",
      clock.Ms(), "ms", target(50), false, "#7");
    if (count == 18)
    {
      labels18 = cut;
    }
  }
  {
    animseg::Labels refined;
    animseg::BoundaryRefinementResult result;
    Clock clock;
    Check(animseg::RefineBoundaries(a.Rest, a.Frames, a.Triangles, labels18, 10, refined, result, 0),
      "refinement");
    Add(name, "boundary refinement (kernel)",
      "18 segs, " + std::to_string(result.Iterations) + " rounds, " +
        std::to_string(result.MovedVertices) + " moves",
      clock.Ms(), "ms");
  }

  // The filters: vtkAnimSegMotionMerge (build, then re-target) and the whole default pipeline.
  {
    vtkSmartPointer<vtkMultiBlockDataSet> series;
    series.TakeReference(vtkAnimSegPoseSeries::CopySeries(a.Series));
    vtkSmartPointer<vtkIntArray> ids = vtkAnimSegEigen::ToIntArray(defaultOver, "SegmentId");
    for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(series))
    {
      pose->GetPointData()->AddArray(ids);
    }
    vtkNew<vtkAnimSegMotionMerge> merge;
    merge->SetInputData(series);
    merge->SetRestPoseData(a.RestPose);
    merge->SetNumberOfSegments(18);
    Clock clock;
    merge->Update();
    Add(name, "vtkAnimSegMotionMerge: first run", "build + cut at 18", clock.Ms(), "ms");
    merge->SetNumberOfSegments(10);
    clock.Reset();
    merge->Update();
    const double ms = clock.Ms();
    Add(name, "vtkAnimSegMotionMerge: re-target",
      "18 -> 10 (tree builds: " + std::to_string(merge->GetTreeBuildCount()) + ")", ms, "ms",
      target(50), false, "#7");
  }
  {
    vtkNew<vtkAnimSegSegmentation> pipeline;
    pipeline->SetInputData(a.Series);
    pipeline->SetRestPoseData(a.RestPose);
    pipeline->SetNumberOfSegments(18);
    Clock clock;
    pipeline->Update();
    const double seconds = clock.Ms() / 1000.0;
    Add(name, "whole Default pipeline (filter)",
      std::to_string(k) + " poses, K=" + std::to_string(pipeline->GetUsedNumberOfClusters()) +
        ", 18 segments, after reading",
      seconds, "s", target(1.0), false, "#7");
    for (int s = 0; s < pipeline->GetNumberOfStages(); ++s)
    {
      Add(name, std::string("  stage ") + pipeline->GetStageName(s), "in that run",
        pipeline->GetStageSeconds(s) * 1000.0, "ms");
    }
    pipeline->SetNumberOfSegments(10);
    clock.Reset();
    pipeline->Update();
    Add(name, "Default pipeline re-target 18->10", "motion merge cut + refinement + copies",
      clock.Ms(), "ms");
    Add(name, "peak memory (VmHWM)", "whole process so far", animseg_cli::PeakMemoryMiB(), "MiB");
  }

  BenchmarkViewer(a, target);

  // Evaluation: one E_RMS evaluation (rigid assignment, affine fit), 1 and 2 threads.
  for (int threads : { 1, 2 })
  {
    animseg::SkinningErrorOptions options;
    options.NumberOfThreads = threads;
    std::vector<double> times;
    animseg::SkinningErrorResult result;
    for (int repeat = 0; repeat < 3; ++repeat)
    {
      Clock clock;
      Check(animseg::ComputeSkinningError(a.Rest, a.Frames, labels18, options, result), "E_RMS");
      times.push_back(clock.Ms());
    }
    std::ostringstream config;
    config << "18 segs, " << ThreadsLabel(threads) << ", best of 3";
    Add(name, "E_RMS evaluation (affine)", config.str(),
      *std::min_element(times.begin(), times.end()), "ms",
      threads == 2 ? target(100) : NoTarget, false, "#6");
  }

  // Colour propagation: pose to pose (the per-pose clusterings) and one segmentation.
  {
    std::vector<animseg::SegmentColoring> colorings;
    Clock clock;
    Check(animseg::ColorSegmentationSequence(a.Triangles, angleClusters10, colorings), "colours");
    Add(name, "colour propagation (pose clusters)", "48 poses, K=10", clock.Ms() / k, "ms/pose");
    animseg::SegmentColoring coloring;
    clock.Reset();
    Check(animseg::ColorSegments(a.Triangles, labels18, coloring), "colouring");
    Add(name, "colouring one segmentation", "18 segments", clock.Ms(), "ms");
  }
}

void WriteJson(const std::string& path)
{
  std::ofstream out(path);
  if (!out)
  {
    throw std::runtime_error("cannot write '" + path + "'");
  }
  out << "{\n  \"threads\": " << animseg::ResolveThreadCount(0) << ",\n  \"load_average_at_end\": \""
      << animseg_cli::LoadAverage() << "\",\n  \"records\": [";
  for (size_t i = 0; i < Records.size(); ++i)
  {
    const Record& r = Records[i];
    out << (i ? "," : "") << "\n    {\"animation\": \"" << r.Animation << "\", \"stage\": \""
        << r.Stage << "\", \"configuration\": \"" << r.Config << "\", \"value\": "
        << std::setprecision(8) << r.Value << ", \"unit\": \"" << r.Unit << "\"";
    if (std::isfinite(r.Cpu))
    {
      out << ", \"process_cpu\": " << r.Cpu;
    }
    if (std::isfinite(r.Target))
    {
      const bool met = r.AtLeast ? r.Value >= r.Target : r.Value <= r.Target;
      out << ", \"target\": " << r.Target << ", \"target_is_minimum\": "
          << (r.AtLeast ? "true" : "false") << ", \"issue\": \"" << r.Issue
          << "\", \"met\": " << (met ? "true" : "false");
    }
    out << "}";
  }
  out << "\n  ]\n}\n";
}

void Usage(std::ostream& out)
{
  out << "usage: AnimSegBenchmark [--data DIR] [--json FILE] [--report DIR] [--no-plots]\n"
         "                        [--counts N ...] [--skip-stages]\n"
         "  --data DIR     folder with horse-gallop/ and elephant-gallop/ (default:\n"
         "                 $ANIMSEG_SHARED_DATA, else ../shared/data)\n"
         "  --json FILE    also write the measured figures as JSON\n"
         "  --report DIR   also write the quality report (report.md, report.json, PNGs;\n"
         "                 the plots need X: run under xvfb-run -a)\n"
         "  --no-plots     report without PNGs\n"
         "  --counts N ... segment counts of the report (default 10 14 18 24 30 40)\n"
         "  --skip-stages  only the report (no speed table)\n";
}
} // namespace

int main(int argc, char* argv[])
{
  std::string data, json, report;
  bool plots = true, stages = true;
  std::vector<int> counts;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&](const char* option) -> std::string {
      if (i + 1 >= argc)
      {
        std::cerr << "AnimSegBenchmark: " << option << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h")
    {
      Usage(std::cout);
      return 0;
    }
    else if (arg == "--data")
    {
      data = value("--data");
    }
    else if (arg == "--json")
    {
      json = value("--json");
    }
    else if (arg == "--report")
    {
      report = value("--report");
    }
    else if (arg == "--no-plots")
    {
      plots = false;
    }
    else if (arg == "--skip-stages")
    {
      stages = false;
    }
    else if (arg == "--counts")
    {
      while (i + 1 < argc && argv[i + 1][0] != '-')
      {
        char* end = nullptr;
        const long c = std::strtol(argv[++i], &end, 10);
        if (!end || *end || c < 1)
        {
          std::cerr << "AnimSegBenchmark: --counts takes positive integers, got '" << argv[i]
                    << "'\n";
          return 2;
        }
        counts.push_back(static_cast<int>(c));
      }
    }
    else
    {
      std::cerr << "AnimSegBenchmark: unknown argument '" << arg << "'\n";
      Usage(std::cerr);
      return 2;
    }
  }
  data = animseg_cli::FindSharedDataDirectory(data);
  std::cout << "AnimSeg benchmark: data " << data << ", " << animseg::ResolveThreadCount(0)
            << " threads by default; load average at start " << animseg_cli::LoadAverage()
            << " (other jobs on the machine inflate every time)\n"
            << "value = wall-clock time; cpu = the process CPU time of the same figure (all threads;"
               " for a rate, poses per CPU second): on a busy machine the better estimate of the"
               " work, and for 1 thread of the unloaded time\n";
  try
  {
    int found = 0;
    if (stages)
    {
      for (const std::string& name : animseg_cli::SharedAnimationNames())
      {
        const std::string path = data + "/" + name;
        struct stat info;
        if (stat(path.c_str(), &info) != 0)
        {
          std::cout << "\nskipping " << name << ": '" << path << "' not found\n";
          continue;
        }
        BenchmarkAnimation animation;
        const std::string error = animseg_cli::LoadBenchmarkAnimation(name, path, 0, animation);
        if (!error.empty())
        {
          std::cout << "\nskipping " << name << ": " << error << "\n";
          continue;
        }
        ++found;
        BenchmarkAnimationStages(animation, path);
      }
      if (found == 0)
      {
        std::cout << "no shared animation found in '" << data << "': nothing to benchmark\n";
      }
      if (!json.empty())
      {
        WriteJson(json);
        std::cout << "\nwrote " << json << "\n";
      }
    }
    if (!report.empty())
    {
      animseg_cli::BenchmarkReportOptions options;
      options.DataDirectory = data;
      options.OutputDirectory = report;
      options.Plots = plots;
      if (!counts.empty())
      {
        options.Counts = counts;
      }
      options.Log = [](const std::string& text) { std::cerr << "report: " << text << "\n"; };
      animseg_cli::WriteBenchmarkReport(options);
      std::cout << "wrote the report into " << report << "\n";
    }
  }
  catch (const std::exception& error)
  {
    std::cerr << "AnimSegBenchmark: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
