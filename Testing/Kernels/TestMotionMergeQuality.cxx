/**
 * Quality of motion merge + boundary refinement on the shared horse-gallop animation (skips when
 * the data is absent): scale-free E_RMS (rigid assignment, per-segment affine fit over all 48
 * frames) at several counts, printed, and checked against the k-means reference figures of
 * issue 6 (horse 21.4 / 11.5 / 7.3 at 10 / 18 / 30). Timings are printed, never asserted.
 */
#include "animseg/BoundaryRefinement.h"
#include "animseg/MotionMerge.h"

#include "KernelTestUtilities.h"
#include "MotionMergeTestUtilities.h"

#include <chrono>
#include <cstdio>
#include <map>

using namespace animseg;

namespace
{
double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}
} // namespace

TEST(MotionMergeQuality, HorseGallopFromSingleVertices)
{
  Points rest;
  PoseList frames;
  Triangles faces;
  if (!animseg_test::ReadHorseGallop(rest, faces, frames))
  {
    GTEST_SKIP() << "horse-gallop not found in ANIMSEG_SHARED_DATA";
  }
  const int n = static_cast<int>(rest.rows());
  const int k = static_cast<int>(frames.size());
  const double diagonal = (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm();
  EXPECT_NEAR(diagonal, 2.338, 0.001);

  auto start = std::chrono::steady_clock::now();
  MotionMergeTree tree;
  ASSERT_TRUE(BuildMotionMergeTree(rest, frames, faces, SingleVertexLabels(n), tree));
  const double mergeTime = Seconds(start);
  std::printf("horse: %d vertices, %d frames; merge tree from single vertices %.3f s\n", n, k,
    mergeTime);

  const std::map<int, double> kmeans = { { 10, 21.4 }, { 18, 11.5 }, { 30, 7.3 } };
  for (int count : { 10, 14, 18, 24, 30, 40 })
  {
    start = std::chrono::steady_clock::now();
    Labels merged;
    ASSERT_TRUE(tree.Cut(count, merged));
    const double cutTime = Seconds(start);
    const double mergedError = animseg_test::ScaleFreeERMS(tree.TotalResidual(count), n, k, diagonal);
    start = std::chrono::steady_clock::now();
    Labels refined;
    BoundaryRefinementResult result;
    ASSERT_TRUE(RefineBoundaries(rest, frames, faces, merged, 10, refined, result));
    const double refineTime = Seconds(start);
    const double direct = animseg_test::DirectSegmentationError(rest, frames, refined);
    const double refinedError = animseg_test::ScaleFreeERMS(direct, n, k, diagonal);
    std::printf("  %2d segments: E_RMS merged %6.3f, refined %6.3f (%d rounds, %d moves); "
                "cut %.2f ms, refine %.3f s\n",
      count, mergedError, refinedError, result.Iterations, result.MovedVertices, 1000 * cutTime,
      refineTime);
    EXPECT_EQ(animseg_test::CountLabels(refined), count);
    EXPECT_EQ(animseg_test::CountDisconnected(refined, faces), 0);
    EXPECT_LE(refinedError, mergedError + 1e-9);
    auto reference = kmeans.find(count);
    if (reference != kmeans.end())
    {
      EXPECT_LT(refinedError, reference->second) << "k-means reference at " << count;
    }
  }
}

#include "animseg/OverSegmentation.h"
#include "animseg/PoseClustering.h"
#include "animseg/PoseFeatures.h"

// Rotation vector -> per-pose top-down clustering (K clusters per pose) -> over-segmentation ->
// motion merge -> CutAndRefine (one-stage and two-stage, the better kept), K = 20 clusters per pose.
TEST(MotionMergeQuality, HorseGallopDefaultPipeline)
{
  Points rest;
  PoseList frames;
  Triangles faces;
  if (!animseg_test::ReadHorseGallop(rest, faces, frames))
  {
    GTEST_SKIP() << "horse-gallop not found in ANIMSEG_SHARED_DATA";
  }
  const int n = static_cast<int>(rest.rows());
  const int k = static_cast<int>(frames.size());
  const double diagonal = (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm();
  const std::vector<int> targetCounts = { 10, 14, 18, 24, 30, 40 };
  std::map<int, double> best;
  for (int clusters : { 20 })
  {
    auto start = std::chrono::steady_clock::now();
    PoseFeatureRest featureRest;
    ASSERT_TRUE(featureRest.Build(rest, faces));
    PoseFeatureSelection selection;
    selection.RotationAngle = false;
    selection.RotationVector = true;
    std::vector<PoseFeatureValues> values;
    ASSERT_TRUE(ComputePoseFeaturesForPoses(featureRest, frames, selection, values));
    std::vector<Eigen::MatrixXd> features;
    for (const auto& v : values)
    {
      features.emplace_back(v.RotationVector);
    }
    PoseClusteringTopology topology;
    ASSERT_TRUE(topology.Build(n, faces));
    PoseClusteringParameters parameters;
    parameters.NumberOfClusters = clusters;
    std::vector<Labels> labelings;
    std::vector<int> counts;
    const Eigen::VectorXd weights = VertexAreas(rest, faces);
    ASSERT_TRUE(
      ClusterPoses(topology, features, { weights }, parameters, labelings, counts));
    Labels overSegmentation;
    int segments = 0;
    ASSERT_TRUE(ComputeOverSegmentation(
      topology.GetAdjacency(), labelings, overSegmentation, segments));
    const double perPoseTime = Seconds(start);
    start = std::chrono::steady_clock::now();
    MotionMergeTree tree;
    ASSERT_TRUE(BuildMotionMergeTree(rest, frames, faces, overSegmentation, tree));
    const double mergeTime = Seconds(start);
    std::printf("horse default pipeline, %d clusters per pose: %d over-segments; per-pose stage "
                "%.3f s, merge tree %.3f s\n",
      clusters, segments, perPoseTime, mergeTime);
    for (int count : targetCounts)
    {
      Labels refined;
      start = std::chrono::steady_clock::now();
      MotionMergeRefineResult result;
      ASSERT_TRUE(CutAndRefine(
        tree, rest, frames, faces, count, MotionMergeRefineParameters(), refined, result));
      const double refineTime = Seconds(start);
      const double e = animseg_test::ScaleFreeERMS(result.Error, n, k, diagonal);
      std::printf("  %2d segments: E_RMS merged %6.3f, one-stage %6.3f, two-stage %6.3f -> %6.3f; "
                  "cut and refine %.3f s\n",
        count, animseg_test::ScaleFreeERMS(tree.TotalResidual(count), n, k, diagonal),
        animseg_test::ScaleFreeERMS(result.OneStageError, n, k, diagonal),
        animseg_test::ScaleFreeERMS(result.TwoStageError, n, k, diagonal), e, refineTime);
      EXPECT_EQ(animseg_test::DirectSegmentationError(rest, frames, refined) > 0.0, true);
      EXPECT_EQ(animseg_test::CountDisconnected(refined, faces), 0);
      EXPECT_EQ(animseg_test::CountLabels(refined), count);
      best[count] = best.count(count) ? std::min(best[count], e) : e;
    }
  }
  const std::map<int, double> kmeans = { { 10, 21.4 }, { 18, 11.5 }, { 30, 7.3 } };
  const std::map<int, double> prototype = { { 10, 11.63 }, { 18, 6.01 }, { 30, 3.55 } };
  std::printf("horse default (K = 20, CutAndRefine):");
  for (int count : targetCounts)
  {
    std::printf("  %d: %.3f", count, best[count]);
    if (kmeans.count(count))
    {
      EXPECT_LT(best[count], kmeans.at(count)) << "k-means reference at " << count;
      std::printf(" (prototype %.2f)", prototype.at(count));
    }
  }
  std::printf("\n");
}
