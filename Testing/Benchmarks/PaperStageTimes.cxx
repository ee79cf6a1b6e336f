#include "PaperStageTimes.h"

#include "BenchmarkClock.h"
#include "BenchmarkErrors.h"

#include "animseg/ColorPropagation.h"
#include "animseg/MeshTopology.h"
#include "animseg/OverSegmentation.h"
#include "animseg/P2PCleaning.h"
#include "animseg/PoseClustering.h"
#include "animseg/PoseFeatures.h"
#include "animseg/SegmentGraph.h"
#include "animseg/Threads.h"

namespace animseg_benchmark
{
namespace
{
/// What every stage of one configuration reads: the first poses, the mesh's structures, the
/// resolved thread count.
struct StageInputs
{
  const BenchmarkAnimation& Animation;
  const animseg::PoseList Frames;
  const int Threads;
  animseg::PoseFeatureRest FeatureRest;
  animseg::PoseClusteringTopology Topology;

  StageInputs(const BenchmarkAnimation& animation, int poses, int numberOfThreads)
    : Animation(animation)
    , Frames(animation.Frames.begin(), animation.Frames.begin() + poses)
    , Threads(animseg::ResolveThreadCount(numberOfThreads))
  {
    Check(this->FeatureRest.Build(animation.Rest, animation.Triangles), "feature rest");
    Check(this->Topology.Build(animation.NumberOfVertices(), animation.Triangles),
      "clustering topology");
  }
  int Poses() const { return static_cast<int>(this->Frames.size()); }
};

/// The rotation-angle feature of every pose, timed (wall and CPU) into `t`.
std::vector<Eigen::MatrixXd> MeasureFeatures(const StageInputs& in, PaperStageTimes& t)
{
  animseg::PoseFeatureSelection selection;
  std::vector<animseg::PoseFeatureValues> values;
  Clock clock;
  Check(animseg::ComputePoseFeaturesForPoses(in.FeatureRest, in.Frames, selection, values,
          in.Threads),
    "features");
  t.FeatureMsPerPose = clock.Ms() / in.Poses();
  t.FeatureCpuMsPerPose = clock.CpuMs() / in.Poses();
  std::vector<Eigen::MatrixXd> features(values.size());
  for (size_t p = 0; p < values.size(); ++p)
  {
    features[p] = values[p].RotationAngle;
  }
  return features;
}

/// The top-down clustering of every pose with its vertex-area weights, timed into `t`.
std::vector<animseg::Labels> MeasureClustering(
  const StageInputs& in, const std::vector<Eigen::MatrixXd>& features, PaperStageTimes& t)
{
  animseg::PoseClusteringParameters parameters;
  parameters.Method = animseg::PoseClusteringMethod::TopDown;
  parameters.NumberOfClusters = t.Clusters;
  std::vector<animseg::Labels> labels;
  std::vector<int> counts;
  Clock clock;
  const int poses = in.Poses();
  std::vector<Eigen::VectorXd> weights(static_cast<size_t>(poses));
#pragma omp parallel for num_threads(in.Threads) schedule(dynamic)
  for (int p = 0; p < poses; ++p)
  {
    weights[static_cast<size_t>(p)] =
      animseg::VertexAreas(in.Frames[static_cast<size_t>(p)], in.Animation.Triangles);
  }
  Check(animseg::ClusterPoses(in.Topology, features, weights, parameters, labels, counts,
          in.Threads),
    "clustering");
  t.ClusteringMsPerPose = clock.Ms() / poses;
  t.ClusteringCpuMsPerPose = clock.CpuMs() / poses;
  return labels;
}

/// The real-time stages after the clustering: colours of the pose clusterings, the variable
/// segmentation and its colours, into `t`.
void MeasureRealTimeStages(
  const StageInputs& in, const std::vector<animseg::Labels>& labels, PaperStageTimes& t)
{
  const animseg::Triangles& triangles = in.Animation.Triangles;
  std::vector<animseg::SegmentColoring> colorings;
  t.PropagateColorsMsPerPose = BestOf(3, [&]() {
    Check(animseg::ColorSegmentationSequence(triangles, labels, colorings,
            animseg::ColoringOptions(), in.Threads),
      "colour propagation");
  }) / in.Poses();
  std::vector<animseg::Labels> variable;
  std::vector<int> variableCounts;
  t.VariableMsPerPose = BestOf(3, [&]() {
    Check(animseg::ComputeVariableSegmentation(
            in.Topology.GetAdjacency(), labels, variable, variableCounts, in.Threads),
      "variable segmentation");
  }) / in.Poses();
  t.VariableColorsMsPerPose = BestOf(3, [&]() {
    Check(animseg::ColorSegmentationSequence(triangles, variable, colorings,
            animseg::ColoringOptions(), in.Threads),
      "variable colours");
  }) / in.Poses();
}

/// The offline stages: over-segmentation, the cleaning's segment graph, solving the target
/// count and one cleaning at the solved h, into `t`.
void MeasureOfflineStages(
  const StageInputs& in, const std::vector<animseg::Labels>& labels, PaperStageTimes& t)
{
  const animseg::VertexAdjacency& adjacency = in.Topology.GetAdjacency();
  animseg::Labels segments;
  t.OverSegmentationMs = BestOf(3, [&]() {
    Check(animseg::ComputeOverSegmentation(adjacency, labels, segments, t.OverSegments,
            in.Threads),
      "over-segmentation");
  });
  animseg::SegmentGraph graph;
  t.SegmentGraphMs = BestOf(3, [&]() {
    const Eigen::VectorXd restAreas =
      animseg::VertexAreas(in.Animation.Rest, in.Animation.Triangles);
    Check(animseg::BuildSegmentGraph(adjacency, labels, segments, restAreas, graph, in.Threads),
      "segment graph");
  });
  animseg::TargetSolution solution;
  t.SolveTargetMs = BestOf(3, [&]() {
    Check(animseg::SolveTargetNumberOfSegments(graph, t.CleaningTarget, solution), "solve target");
  });
  animseg::CleaningResult cleaned;
  t.CleaningMs = BestOf(3, [&]() {
    Check(animseg::CleanSegmentGraph(graph, solution.H, cleaned), "cleaning");
  });
  t.CleanedSegments = cleaned.NumberOfSegments;
}

/// The paper's real-time and off-line totals of the measured stages.
void AddTotals(PaperStageTimes& t)
{
  t.RealTimeMsPerPose = t.FeatureMsPerPose + t.ClusteringMsPerPose + t.PropagateColorsMsPerPose +
    t.VariableMsPerPose + t.VariableColorsMsPerPose;
  t.OfflineMs = t.Poses * (t.FeatureMsPerPose + t.ClusteringMsPerPose) + t.OverSegmentationMs +
    t.SegmentGraphMs + t.CleaningMs;
}
} // namespace

std::vector<std::pair<int, int>> PaperConfigurations(int frames)
{
  std::vector<std::pair<int, int>> configurations;
  for (int poses : { 24, 48 })
  {
    if (poses > frames)
    {
      continue;
    }
    for (int clusters : { 5, 10 })
    {
      configurations.emplace_back(poses, clusters);
    }
  }
  return configurations;
}

PaperStageTimes MeasurePaperStages(
  const BenchmarkAnimation& animation, int poses, int clusters, int numberOfThreads)
{
  PaperStageTimes t;
  t.Poses = std::min(poses, static_cast<int>(animation.Frames.size()));
  t.Clusters = clusters;
  const StageInputs in(animation, t.Poses, numberOfThreads);
  const std::vector<animseg::Labels> labels = MeasureClustering(in, MeasureFeatures(in, t), t);
  MeasureRealTimeStages(in, labels, t);
  MeasureOfflineStages(in, labels, t);
  AddTotals(t);
  return t;
}
} // namespace animseg_benchmark
