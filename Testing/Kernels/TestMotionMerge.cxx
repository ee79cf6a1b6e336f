#include "animseg/MotionMerge.h"

#include "animseg/AffineFit.h"
#include "animseg/BoundaryRefinement.h"
#include "animseg/SpectralGrouping.h"
#include "animseg/Trajectories.h"

#include "KernelTestUtilities.h"
#include "MotionMergeTestUtilities.h"

#include <cmath>
#include <limits>
#include <set>

using namespace animseg;
using animseg_test::ArticulatedTube;
using animseg_test::MakeArticulatedTube;

namespace
{
/// Patches of 2 rings x 4 positions: an over-segmentation whose boundaries include the parts'.
Labels Patches(const ArticulatedTube& tube, int around)
{
  Labels labels(tube.Rest.rows());
  for (Eigen::Index v = 0; v < labels.size(); ++v)
  {
    const int ring = static_cast<int>(v) / around, j = static_cast<int>(v) % around;
    labels[v] = (ring / 2) * (around / 4) + j / 4;
  }
  return labels;
}

/// The affine- and the rigid-cost tree of a 5-part tube from its Patches (12 around).
struct TubeTrees
{
  ArticulatedTube Tube = MakeArticulatedTube(5, 4, 12, 8, 0.05);
  MotionMergeTree Affine, Rigid;
  TubeTrees()
  {
    const Labels initial = Patches(this->Tube, 12);
    EXPECT_TRUE(BuildMotionMergeTree(
      this->Tube.Rest, this->Tube.Frames, this->Tube.Faces, initial, this->Affine));
    EXPECT_TRUE(BuildMotionMergeTree(this->Tube.Rest, this->Tube.Frames, this->Tube.Faces,
      initial, MotionMergeCost::Rigid, this->Rigid));
  }
};

double SumOfResiduals(const ArticulatedTube& tube, const Labels& labels)
{
  std::vector<AffineFitStatistics> stats;
  EXPECT_TRUE(AffineFitStatistics::ComputeSegments(
    tube.Rest, tube.Frames, labels, labels.maxCoeff() + 1, stats, 1));
  double total = 0.0;
  for (const auto& s : stats)
  {
    total += s.Residual();
  }
  return total;
}

/// A fresh merge tree of `initial`, cut at `count`.
Status CutOfNewTree(const Points& rest, const PoseList& frames, const Triangles& faces,
  const Labels& initial, int count, Labels& labels, int threads = 0)
{
  MotionMergeTree tree;
  const Status status = BuildMotionMergeTree(rest, frames, faces, initial, tree, threads);
  return status ? tree.Cut(count, labels) : status;
}
} // namespace

TEST(MotionMerge, RecoversRigidPartsFromAnOverSegmentation)
{
  const ArticulatedTube tube = MakeArticulatedTube(3, 6, 16, 12);
  const Labels initial = Patches(tube, 16);
  Labels labels;
  ASSERT_TRUE(CutOfNewTree(tube.Rest, tube.Frames, tube.Faces, initial, 3, labels));
  EXPECT_TRUE(animseg_test::SamePartition(labels, tube.Parts));
  EXPECT_LT(SumOfResiduals(tube, labels), 1e-12);
}

TEST(MotionMerge, FromSingleVerticesRecoversPartsAfterRefinement)
{
  const ArticulatedTube tube = MakeArticulatedTube(3, 6, 12, 12);
  const int n = static_cast<int>(tube.Rest.rows());
  Labels merged;
  ASSERT_TRUE(
    CutOfNewTree(tube.Rest, tube.Frames, tube.Faces, SingleVertexLabels(n), 3, merged));
  EXPECT_EQ(animseg_test::CountLabels(merged), 3);
  EXPECT_EQ(animseg_test::CountDisconnected(merged, tube.Faces), 0);
  const double agreement = animseg_test::MajorityAgreement(merged, tube.Parts);
  EXPECT_GT(agreement, 0.9);
  Labels refined;
  BoundaryRefinementResult result;
  ASSERT_TRUE(RefineBoundaries(tube.Rest, tube.Frames, tube.Faces, merged, 10, refined, result));
  const double refinedAgreement = animseg_test::MajorityAgreement(refined, tube.Parts);
  EXPECT_GE(refinedAgreement, agreement);
  EXPECT_GT(refinedAgreement, 0.97);
  std::cout << "single vertices -> 3: agreement " << agreement << ", after refinement "
            << refinedAgreement << " (" << result.Iterations << " rounds)\n";
}

TEST(MotionMerge, EveryCountIsExactAndConnected)
{
  const ArticulatedTube tube = MakeArticulatedTube(4, 4, 12, 8, 0.01);
  const Labels initial = Patches(tube, 12);
  MotionMergeTree tree;
  ASSERT_TRUE(BuildMotionMergeTree(tube.Rest, tube.Frames, tube.Faces, initial, tree));
  const int leaves = animseg_test::CountLabels(initial);
  EXPECT_EQ(tree.MaximumNumberOfSegments(), leaves);
  EXPECT_EQ(tree.MinimumNumberOfSegments(), 1);
  double previous = -1.0;
  for (int count = leaves; count >= 1; --count)
  {
    Labels labels;
    ASSERT_TRUE(tree.Cut(count, labels)) << count;
    EXPECT_EQ(labels.minCoeff(), 0);
    EXPECT_EQ(labels.maxCoeff(), count - 1);
    EXPECT_EQ(animseg_test::CountLabels(labels), count);
    EXPECT_EQ(animseg_test::CountDisconnected(labels, tube.Faces), 0) << count;
    // The tree's bookkeeping equals a fresh evaluation and grows as segments merge.
    const double total = SumOfResiduals(tube, labels);
    EXPECT_NEAR(tree.TotalResidual(count), total, 1e-9 * (1.0 + total)) << count;
    EXPECT_GE(total, previous - 1e-12);
    previous = total;
  }
  Labels labels;
  EXPECT_FALSE(tree.Cut(leaves + 1, labels));
  EXPECT_FALSE(tree.Cut(0, labels));
}

TEST(MotionMerge, CuttingTheTreeEqualsRerunning)
{
  const ArticulatedTube tube = MakeArticulatedTube(4, 4, 12, 8, 0.02);
  const Labels initial = Patches(tube, 12);
  MotionMergeTree tree;
  ASSERT_TRUE(BuildMotionMergeTree(tube.Rest, tube.Frames, tube.Faces, initial, tree));
  for (int count : { 1, 2, 3, 4, 7, 12, 20 })
  {
    Labels cut, rerun;
    ASSERT_TRUE(tree.Cut(count, cut));
    ASSERT_TRUE(CutOfNewTree(tube.Rest, tube.Frames, tube.Faces, initial, count, rerun, 2));
    EXPECT_EQ(cut, rerun) << count;
  }
}

TEST(MotionMerge, EachStepMergesTheCheapestAdjacentPair)
{
  // Brute force on a small noisy grid animation: replay the tree and check at each step that no
  // adjacent pair of live segments was cheaper (the queue's lazy invalidation is correct).
  Points rest;
  Triangles faces;
  animseg_test::MakeGrid(6, 5, rest, faces);
  const int n = 30;
  PoseList frames(5, Points(n, 3));
  unsigned state = 7u;
  for (int f = 0; f < 5; ++f)
  {
    for (int v = 0; v < n; ++v)
    {
      for (int c = 0; c < 3; ++c)
      {
        state = state * 1664525u + 1013904223u;
        frames[f](v, c) = rest(v, c) * (1.0 + 0.1 * f) + 0.3 * ((state >> 8) / double(1u << 24));
      }
    }
  }
  MotionMergeTree tree;
  ASSERT_TRUE(BuildMotionMergeTree(rest, frames, faces, SingleVertexLabels(n), tree, 1));
  ASSERT_EQ(tree.Steps.size(), static_cast<size_t>(n - 1));
  const VertexAdjacency adjacency = BuildVertexAdjacency(n, faces);
  for (int step = 0; step < n - 1; ++step)
  {
    Labels labels;
    ASSERT_TRUE(tree.Cut(n - step, labels));
    const int segments = n - step;
    std::vector<AffineFitStatistics> stats;
    ASSERT_TRUE(AffineFitStatistics::ComputeSegments(rest, frames, labels, segments, stats, 1));
    double best = std::numeric_limits<double>::max();
    for (int u = 0; u < n; ++u)
    {
      for (const int* it = adjacency.Begin(u); it != adjacency.End(u); ++it)
      {
        const int a = labels[u], b = labels[*it];
        if (a != b)
        {
          best = std::min(best, AffineFitStatistics::MergedResidual(stats[a], stats[b]) -
              stats[a].Residual() - stats[b].Residual());
        }
      }
    }
    EXPECT_LE(tree.Steps[step].Cost, best + 1e-9 * (1.0 + std::abs(best))) << "step " << step;
  }
}

TEST(MotionMerge, IdenticalForOneAndTwoThreads)
{
  const ArticulatedTube tube = MakeArticulatedTube(4, 4, 16, 10, 0.02);
  MotionMergeTree one, two;
  const Labels initial = SingleVertexLabels(static_cast<int>(tube.Rest.rows()));
  ASSERT_TRUE(BuildMotionMergeTree(tube.Rest, tube.Frames, tube.Faces, initial, one, 1));
  ASSERT_TRUE(BuildMotionMergeTree(tube.Rest, tube.Frames, tube.Faces, initial, two, 2));
  ASSERT_EQ(one.Steps.size(), two.Steps.size());
  for (size_t i = 0; i < one.Steps.size(); ++i)
  {
    ASSERT_EQ(one.Steps[i].First, two.Steps[i].First) << i;
    ASSERT_EQ(one.Steps[i].Second, two.Steps[i].Second) << i;
    ASSERT_EQ(one.Steps[i].Cost, two.Steps[i].Cost) << i;
  }
}

TEST(MotionMerge, ComponentsAreNeverMerged)
{
  const ArticulatedTube tube = MakeArticulatedTube(2, 4, 8, 6, 0.0, true);
  MotionMergeTree tree;
  ASSERT_TRUE(BuildMotionMergeTree(tube.Rest, tube.Frames, tube.Faces, Patches(tube, 8), tree));
  EXPECT_EQ(tree.MinimumNumberOfSegments(), 2);
  Labels labels;
  const Status s = tree.Cut(1, labels);
  EXPECT_FALSE(s);
  EXPECT_NE(s.Message().find("components"), std::string::npos) << s.Message();
  ASSERT_TRUE(tree.Cut(2, labels));
  const int half = static_cast<int>(tube.Rest.rows()) / 2;
  for (int v = 0; v < 2 * half; ++v)
  {
    EXPECT_EQ(labels[v], v < half ? 0 : 1);
  }
  ASSERT_TRUE(tree.Cut(4, labels));
  EXPECT_TRUE(animseg_test::SamePartition(labels, tube.Parts));
}

TEST(MotionMerge, RejectsBadInput)
{
  const ArticulatedTube tube = MakeArticulatedTube(2, 3, 8, 4);
  const Labels initial = Patches(tube, 8);
  const int segments = animseg_test::CountLabels(initial);
  Labels labels;
  Status s = CutOfNewTree(tube.Rest, tube.Frames, tube.Faces, initial, segments + 1, labels);
  EXPECT_FALSE(s);
  EXPECT_NE(s.Message().find("initial segmentation of"), std::string::npos) << s.Message();
  EXPECT_FALSE(CutOfNewTree(tube.Rest, tube.Frames, tube.Faces, initial, 0, labels));
  s = CutOfNewTree(tube.Rest, tube.Frames, tube.Faces, initial.head(10), 2, labels);
  EXPECT_FALSE(s);
  EXPECT_NE(s.Message().find("labels"), std::string::npos) << s.Message();
  Labels negative = initial;
  negative[5] = -2;
  s = CutOfNewTree(tube.Rest, tube.Frames, tube.Faces, negative, 2, labels);
  EXPECT_FALSE(s);
  EXPECT_NE(s.Message().find("negative"), std::string::npos) << s.Message();
  Triangles bad = tube.Faces;
  bad(3, 1) = static_cast<int>(tube.Rest.rows());
  EXPECT_FALSE(CutOfNewTree(tube.Rest, tube.Frames, bad, initial, 2, labels));
  EXPECT_FALSE(CutOfNewTree(tube.Rest, PoseList(), tube.Faces, initial, 2, labels));
  // Arbitrary (non-compact) ids are accepted.
  Labels sparse = initial * 10 + Labels::Constant(initial.size(), 3);
  ASSERT_TRUE(CutOfNewTree(tube.Rest, tube.Frames, tube.Faces, sparse, 2, labels));
  Labels reference;
  ASSERT_TRUE(CutOfNewTree(tube.Rest, tube.Frames, tube.Faces, initial, 2, reference));
  EXPECT_EQ(labels, reference);
}

TEST(MotionMerge, CutAndRefineKeepsTheBetterVariant)
{
  const ArticulatedTube tube = MakeArticulatedTube(4, 5, 12, 8, 0.05);
  MotionMergeTree tree;
  ASSERT_TRUE(BuildMotionMergeTree(tube.Rest, tube.Frames, tube.Faces,
    SingleVertexLabels(static_cast<int>(tube.Rest.rows())), tree));
  for (int count : { 1, 3, 4, 7, 15 })
  {
    MotionMergeRefineParameters parameters;
    Labels best, best2, oneStage, reference;
    MotionMergeRefineResult result, result2, oneResult;
    ASSERT_TRUE(CutAndRefine(
      tree, tube.Rest, tube.Frames, tube.Faces, count, parameters, best, result, 1));
    ASSERT_TRUE(CutAndRefine(
      tree, tube.Rest, tube.Frames, tube.Faces, count, parameters, best2, result2, 2));
    EXPECT_EQ(best, best2) << "thread independent";
    EXPECT_EQ(animseg_test::CountLabels(best), count);
    EXPECT_EQ(best.maxCoeff(), count - 1);
    EXPECT_EQ(animseg_test::CountDisconnected(best, tube.Faces), 0);
    EXPECT_LE(result.Error, result.OneStageError);
    EXPECT_NEAR(result.Error, animseg_test::DirectSegmentationError(tube.Rest, tube.Frames, best),
      1e-9 * (1.0 + result.Error));
    // Factor <= 1: exactly cut + refinement.
    parameters.TwoStageFactor = 1.0;
    ASSERT_TRUE(CutAndRefine(
      tree, tube.Rest, tube.Frames, tube.Faces, count, parameters, oneStage, oneResult, 1));
    Labels cut, refined;
    ASSERT_TRUE(tree.Cut(count, cut));
    BoundaryRefinementResult r;
    ASSERT_TRUE(RefineBoundaries(tube.Rest, tube.Frames, tube.Faces, cut, 10, refined, r, 1));
    CompactLabels(refined);
    EXPECT_EQ(oneStage, refined);
    EXPECT_FALSE(oneResult.UsedTwoStage);
    EXPECT_DOUBLE_EQ(oneResult.OneStageError, result.OneStageError);
  }
  Labels labels;
  MotionMergeRefineResult result;
  EXPECT_FALSE(CutAndRefine(tree, tube.Rest, tube.Frames, tube.Faces, 0,
    MotionMergeRefineParameters(), labels, result));
}

#include "animseg/SkinningError.h"

namespace
{
/// Total squared error of the per-segment RIGID fits (Kabsch, det R = +1), by SkinningError.h.
double RigidError(const ArticulatedTube& tube, const Labels& labels)
{
  SkinningErrorOptions options;
  options.Fit = SkinningFit::Rigid;
  options.NumberOfThreads = 1;
  SkinningErrorResult result;
  EXPECT_TRUE(ComputeSkinningError(tube.Rest, tube.Frames, labels, options, result));
  const double n = static_cast<double>(tube.Rest.rows());
  const double k = static_cast<double>(tube.Frames.size());
  const double rms = result.ERMS / 1000.0;
  return rms * rms * 3.0 * n * k;
}
} // namespace

// MotionMergeCost::Rigid: every step's cost is the increase of the summed rigid-fit residual
// (checked against an independent Kabsch fit of the cuts), the first merge is the cheapest
// adjacent pair under that cost, TotalResidual stays the affine residual, and the tree is the
// same for 1 and 2 threads.
TEST(MotionMerge, RigidCostOrdersTheMergesByTheRigidResidual)
{
  const ArticulatedTube tube = MakeArticulatedTube(3, 4, 8, 6, 0.02);
  const Labels initial = Patches(tube, 8);
  MotionMergeTree tree, tree2, affine;
  ASSERT_TRUE(BuildMotionMergeTree(
    tube.Rest, tube.Frames, tube.Faces, initial, MotionMergeCost::Rigid, tree, 1));
  ASSERT_TRUE(BuildMotionMergeTree(
    tube.Rest, tube.Frames, tube.Faces, initial, MotionMergeCost::Rigid, tree2, 2));
  ASSERT_TRUE(BuildMotionMergeTree(tube.Rest, tube.Frames, tube.Faces, initial, affine, 1));
  EXPECT_EQ(tree.Cost, MotionMergeCost::Rigid);
  EXPECT_EQ(affine.Cost, MotionMergeCost::Affine);
  ASSERT_EQ(tree.Steps.size(), tree2.Steps.size());
  for (size_t i = 0; i < tree.Steps.size(); ++i)
  {
    EXPECT_EQ(tree.Steps[i].First, tree2.Steps[i].First);
    EXPECT_EQ(tree.Steps[i].Second, tree2.Steps[i].Second);
    EXPECT_EQ(tree.Steps[i].Cost, tree2.Steps[i].Cost);
  }
  const int leaves = tree.NumberOfLeaves();
  EXPECT_EQ(tree.MinimumNumberOfSegments(), 1);
  bool orderDiffers = false;
  for (int count = leaves; count >= 1; --count)
  {
    Labels cut;
    ASSERT_TRUE(tree.Cut(count, cut));
    EXPECT_EQ(animseg_test::CountDisconnected(cut, tube.Faces), 0);
    EXPECT_NEAR(tree.TotalResidual(count), SumOfResiduals(tube, cut),
      1e-8 * (1.0 + tree.TotalResidual(count)))
      << "TotalResidual is the affine residual";
    if (count < leaves)
    {
      Labels before;
      ASSERT_TRUE(tree.Cut(count + 1, before));
      const double increase = RigidError(tube, cut) - RigidError(tube, before);
      EXPECT_NEAR(tree.Steps[leaves - count - 1].Cost, increase, 1e-7 * (1.0 + std::abs(increase)))
        << "step " << leaves - count - 1;
      const MotionMergeStep& a = affine.Steps[leaves - count - 1];
      const MotionMergeStep& r = tree.Steps[leaves - count - 1];
      orderDiffers = orderDiffers || a.First != r.First || a.Second != r.Second;
    }
  }
  EXPECT_TRUE(orderDiffers) << "the two costs should order some merges differently here";
  // The first merge is the cheapest adjacent pair of leaves under the rigid cost.
  Labels leaf;
  ASSERT_TRUE(tree.Cut(leaves, leaf));
  const double base = RigidError(tube, leaf);
  double cheapest = std::numeric_limits<double>::infinity();
  for (Eigen::Index f = 0; f < tube.Faces.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = leaf[tube.Faces(f, c)], b = leaf[tube.Faces(f, (c + 1) % 3)];
      if (a != b)
      {
        Labels merged = leaf;
        for (Eigen::Index v = 0; v < merged.size(); ++v)
        {
          if (merged[v] == b)
          {
            merged[v] = a;
          }
        }
        cheapest = std::min(cheapest, RigidError(tube, merged) - base);
      }
    }
  }
  EXPECT_NEAR(tree.Steps[0].Cost, cheapest, 1e-7 * (1.0 + cheapest));
}

// The multi-level variant and the choice over several trees: exact count, connected, the error
// is the true affine error of the labels, never above any variant or any single tree's result,
// the tie rule picks the earlier tree, and 1 vs 2 threads agree.
TEST(MotionMerge, CutAndRefineOverTreesAndLevelsKeepsTheLowest)
{
  const TubeTrees trees;
  const ArticulatedTube& tube = trees.Tube;
  const MotionMergeTree &affine = trees.Affine, &rigid = trees.Rigid;
  MotionMergeRefineParameters parameters;
  parameters.MultiLevelFactor = 8.0;
  for (int count : { 2, 3, 5, 8 })
  {
    Labels each[2];
    MotionMergeRefineResult eachResult[2];
    const MotionMergeTree* trees[2] = { &affine, &rigid };
    for (int t = 0; t < 2; ++t)
    {
      ASSERT_TRUE(CutAndRefine(*trees[t], tube.Rest, tube.Frames, tube.Faces, count, parameters,
        each[t], eachResult[t], 1));
      const MotionMergeRefineResult& r = eachResult[t];
      EXPECT_GE(r.MultiLevelError, 0.0) << "the multi-level variant ran (8N > 2N leaves here)";
      EXPECT_LE(r.Error, r.OneStageError);
      EXPECT_LE(r.Error, r.TwoStageError);
      EXPECT_LE(r.Error, r.MultiLevelError);
      EXPECT_EQ(r.UsedMultiLevel, r.Error == r.MultiLevelError && r.Error < r.OneStageError &&
          r.Error < r.TwoStageError);
      EXPECT_EQ(animseg_test::CountLabels(each[t]), count);
      EXPECT_EQ(each[t].maxCoeff(), count - 1);
      EXPECT_EQ(animseg_test::CountDisconnected(each[t], tube.Faces), 0);
      EXPECT_NEAR(r.Error, animseg_test::DirectSegmentationError(tube.Rest, tube.Frames, each[t]),
        1e-9 * (1.0 + r.Error));
    }
    Labels best, best2;
    MotionMergeRefineResult result, result2;
    ASSERT_TRUE(CutAndRefine({ &affine, &rigid }, tube.Rest, tube.Frames, tube.Faces, count,
      parameters, best, result, 1));
    ASSERT_TRUE(CutAndRefine({ &affine, &rigid }, tube.Rest, tube.Frames, tube.Faces, count,
      parameters, best2, result2, 2));
    EXPECT_EQ(best, best2) << "thread independent";
    const int expected = eachResult[1].Error < eachResult[0].Error ? 1 : 0;
    EXPECT_EQ(result.UsedTree, expected);
    EXPECT_EQ(result.Error, eachResult[expected].Error);
    EXPECT_EQ(best, each[expected]);
    // The same tree twice: the tie goes to the first.
    Labels same;
    MotionMergeRefineResult sameResult;
    ASSERT_TRUE(CutAndRefine({ &rigid, &rigid }, tube.Rest, tube.Frames, tube.Faces, count,
      parameters, same, sameResult, 1));
    EXPECT_EQ(sameResult.UsedTree, 0);
    EXPECT_EQ(same, each[1]);
  }
  // Multi-level off (the default): exactly the two-variant result.
  Labels a;
  MotionMergeRefineResult ra;
  MotionMergeRefineParameters off;
  ASSERT_TRUE(CutAndRefine(affine, tube.Rest, tube.Frames, tube.Faces, 3, off, a, ra, 1));
  EXPECT_EQ(ra.MultiLevelError, -1.0);
  EXPECT_FALSE(ra.UsedMultiLevel);
  Labels none;
  MotionMergeRefineResult noneResult;
  EXPECT_FALSE(CutAndRefine(std::vector<const MotionMergeTree*>(), tube.Rest, tube.Frames,
    tube.Faces, 3, off, none, noneResult));
  EXPECT_FALSE(CutAndRefine({ &affine, nullptr }, tube.Rest, tube.Frames, tube.Faces, 3, off,
    none, noneResult));
}

// MultiLevelRigidTreesOnly: an affine-cost tree gets the one- and two-stage variants only
// (the same result as without the multi-level variant), a rigid-cost tree all three (the same
// result as without the option), also when both trees are cut together.
TEST(MotionMerge, MultiLevelForRigidTreesOnly)
{
  const TubeTrees trees;
  const ArticulatedTube& tube = trees.Tube;
  const MotionMergeTree &affine = trees.Affine, &rigid = trees.Rigid;
  MotionMergeRefineParameters every, rigidOnly, none;
  every.MultiLevelFactor = rigidOnly.MultiLevelFactor = 8.0;
  rigidOnly.MultiLevelRigidTreesOnly = true;
  for (int count : { 2, 5 })
  {
    Labels a, b;
    MotionMergeRefineResult ra, rb;
    ASSERT_TRUE(
      CutAndRefine(affine, tube.Rest, tube.Frames, tube.Faces, count, rigidOnly, a, ra, 1));
    ASSERT_TRUE(CutAndRefine(affine, tube.Rest, tube.Frames, tube.Faces, count, none, b, rb, 1));
    EXPECT_EQ(ra.MultiLevelError, -1.0) << "no multi-level chain for the affine tree";
    EXPECT_EQ(a, b);
    EXPECT_EQ(ra.Error, rb.Error);
    ASSERT_TRUE(
      CutAndRefine(rigid, tube.Rest, tube.Frames, tube.Faces, count, rigidOnly, a, ra, 1));
    ASSERT_TRUE(CutAndRefine(rigid, tube.Rest, tube.Frames, tube.Faces, count, every, b, rb, 1));
    EXPECT_GE(ra.MultiLevelError, 0.0) << "the rigid tree's multi-level chain ran";
    EXPECT_EQ(a, b);
    EXPECT_EQ(ra.MultiLevelError, rb.MultiLevelError);
    Labels both;
    MotionMergeRefineResult bothResult;
    ASSERT_TRUE(CutAndRefine({ &affine, &rigid }, tube.Rest, tube.Frames, tube.Faces, count,
      rigidOnly, both, bothResult, 2));
    Labels affineOnly;
    MotionMergeRefineResult affineResult;
    ASSERT_TRUE(CutAndRefine(
      affine, tube.Rest, tube.Frames, tube.Faces, count, none, affineOnly, affineResult, 1));
    EXPECT_EQ(bothResult.Error, std::min(affineResult.Error, ra.Error));
    EXPECT_EQ(both, affineResult.Error <= ra.Error ? affineOnly : a);
  }
  EXPECT_FALSE(MotionMergeRefineParameters().MultiLevelRigidTreesOnly) << "off by default";
}

namespace
{
/// CutAndRefine of `tree` at `count` with `plain` and with `other` parameters (the latter at 1
/// and 2 threads, which must agree), and the checks every alternative grouping must pass: the
/// error at most the plain one, the exact count, connected segments, an error that is the
/// labels' own.
struct AlternativeRun
{
  Labels Without, With;
  MotionMergeRefineResult Plain, Other;
};

AlternativeRun RunWithAlternative(const MotionMergeTree& tree, const ArticulatedTube& tube,
  int count, const MotionMergeRefineParameters& plain, const MotionMergeRefineParameters& other)
{
  AlternativeRun run;
  Labels twoThreads;
  MotionMergeRefineResult twoThreadsResult;
  EXPECT_TRUE(CutAndRefine(
    tree, tube.Rest, tube.Frames, tube.Faces, count, plain, run.Without, run.Plain, 1));
  EXPECT_TRUE(CutAndRefine(
    tree, tube.Rest, tube.Frames, tube.Faces, count, other, run.With, run.Other, 1));
  EXPECT_TRUE(CutAndRefine(
    tree, tube.Rest, tube.Frames, tube.Faces, count, other, twoThreads, twoThreadsResult, 2));
  EXPECT_EQ(run.With, twoThreads) << "thread independent";
  EXPECT_LE(run.Other.Error, run.Plain.Error);
  EXPECT_EQ(animseg_test::CountLabels(run.With), count);
  EXPECT_EQ(animseg_test::CountDisconnected(run.With, tube.Faces), 0);
  EXPECT_NEAR(run.Other.Error,
    animseg_test::DirectSegmentationError(tube.Rest, tube.Frames, run.With),
    1e-9 * (1.0 + run.Other.Error));
  return run;
}
} // namespace

// RegroupLastMerge: every variant's error is at most the one without it (the variant keeps the
// lower of its greedy and regrouped last merges), the labels are what a plain run of the same
// variant gives unless the regrouped merge won, the result is the same for 1 and 2 threads, and
// it is reported.
TEST(MotionMerge, RegroupingTheLastMergeNeverRaisesTheError)
{
  const ArticulatedTube tube = MakeArticulatedTube(7, 4, 12, 8, 0.08);
  const Labels initial = Patches(tube, 12);
  MotionMergeTree tree;
  ASSERT_TRUE(BuildMotionMergeTree(
    tube.Rest, tube.Frames, tube.Faces, initial, MotionMergeCost::Rigid, tree));
  MotionMergeRefineParameters plain;
  plain.MultiLevelFactor = 4.0;
  MotionMergeRefineParameters regroup = plain;
  regroup.RegroupLastMerge = true;
  int used = 0;
  for (int count : { 2, 3, 4, 5, 6, 8 })
  {
    const AlternativeRun run = RunWithAlternative(tree, tube, count, plain, regroup);
    const MotionMergeRefineResult &r0 = run.Plain, &r1 = run.Other;
    EXPECT_FALSE(r0.UsedRegrouping);
    EXPECT_EQ(r1.OneStageError, r0.OneStageError) << "the one-stage variant has no merge";
    EXPECT_LE(r1.TwoStageError, r0.TwoStageError);
    EXPECT_LE(r1.MultiLevelError, r0.MultiLevelError);
    if (r1.UsedRegrouping)
    {
      ++used;
      EXPECT_LT(r1.Error, r0.Error);
    }
    else
    {
      EXPECT_EQ(run.With, run.Without);
    }
  }
  EXPECT_GT(used, 0) << "no regrouped merge won: the test would not test it";
}

// SpectralGroupingFactor: the one-stage variant's error is at most the one without it, the
// other variants are unaffected, the flag is reported, the result is the same for 1 and 2
// threads, and counts whose finer cut exceeds MaximumSpectralGroupingUnits skip it.
TEST(MotionMerge, SpectralGroupingNeverRaisesTheOneStageError)
{
  const ArticulatedTube tube = MakeArticulatedTube(7, 4, 12, 8, 0.08);
  MotionMergeTree tree;
  ASSERT_TRUE(BuildMotionMergeTree(tube.Rest, tube.Frames, tube.Faces,
    SingleVertexLabels(static_cast<int>(tube.Rest.rows())), tree));
  MotionMergeRefineParameters plain;
  plain.MultiLevelFactor = 4.0;
  MotionMergeRefineParameters spectral = plain;
  spectral.SpectralGroupingFactor = 8.0;
  int used = 0;
  for (int count : { 2, 3, 4, 5, 7, 9 })
  {
    const AlternativeRun run = RunWithAlternative(tree, tube, count, plain, spectral);
    const MotionMergeRefineResult &r0 = run.Plain, &r1 = run.Other;
    EXPECT_FALSE(r0.UsedSpectralGrouping);
    EXPECT_LE(r1.OneStageError, r0.OneStageError);
    EXPECT_EQ(r1.TwoStageError, r0.TwoStageError);
    EXPECT_EQ(r1.MultiLevelError, r0.MultiLevelError);
    used += r1.OneStageError < r0.OneStageError ? 1 : 0;
    EXPECT_EQ(r1.UsedSpectralGrouping, !r1.UsedTwoStage && !r1.UsedMultiLevel &&
        r1.OneStageError < r0.OneStageError);
  }
  EXPECT_GT(used, 0) << "the spectral grouping never won: the test would not test it";
  // 8 x 65 segments exceed MaximumSpectralGroupingUnits: the plain result.
  const ArticulatedTube longTube = MakeArticulatedTube(4, 60, 4, 3, 0.05);
  MotionMergeTree longTree;
  ASSERT_TRUE(BuildMotionMergeTree(longTube.Rest, longTube.Frames, longTube.Faces,
    SingleVertexLabels(static_cast<int>(longTube.Rest.rows())), longTree));
  const int count = MaximumSpectralGroupingUnits / 8 + 1;
  ASSERT_GT(8 * count, MaximumSpectralGroupingUnits);
  ASSERT_LE(8 * count, longTree.MaximumNumberOfSegments());
  Labels without, with;
  MotionMergeRefineResult r0, r1;
  ASSERT_TRUE(CutAndRefine(
    longTree, longTube.Rest, longTube.Frames, longTube.Faces, count, plain, without, r0, 1));
  ASSERT_TRUE(CutAndRefine(
    longTree, longTube.Rest, longTube.Frames, longTube.Faces, count, spectral, with, r1, 1));
  EXPECT_EQ(with, without);
  EXPECT_EQ(r1.OneStageError, r0.OneStageError);
}

// The statistics of a tree from single vertices: 13 (frames + 1) doubles per vertex.
TEST(MotionMerge, VertexTreeStatisticsAndTheirBound)
{
  const double perVertex48 = 13.0 * 49.0 * sizeof(double) / (1024.0 * 1024.0);
  EXPECT_DOUBLE_EQ(VertexTreeStatisticsMiB(1, 48), perVertex48);
  EXPECT_DOUBLE_EQ(VertexTreeStatisticsMiB(1000, 48), 1000 * perVertex48);
  EXPECT_EQ(VertexTreeStatisticsMiB(0, 48), 0.0);
  EXPECT_TRUE(VertexTreesFit(42321, 48, 256.0));
  EXPECT_FALSE(VertexTreesFit(42321, 48, 64.0));
  EXPECT_FALSE(VertexTreesFit(1, 48, 0.0));
  EXPECT_FALSE(VertexTreesFit(1, 48, -1.0));
}

// Leaves filled frame by frame (in any order, as the streamed segmentation does) give the trees
// that the leaves computed at once give.
TEST(MotionMerge, LeavesFilledFrameByFrameGiveTheSameTrees)
{
  const animseg_test::ArticulatedTube tube = animseg_test::MakeArticulatedTube(4, 6, 16, 7, 0.01);
  const Labels initial = Patches(tube, 16);
  Trajectories trajectories;
  ASSERT_TRUE(trajectories.Assign(tube.Rest, tube.Frames));
  for (const MotionMergeCost cost : { MotionMergeCost::Affine, MotionMergeCost::Rigid })
  {
    MotionMergeTree whole, streamed;
    ASSERT_TRUE(BuildMotionMergeTree(tube.Rest, tube.Frames, tube.Faces, initial, cost, whole, 2));
    MotionMergeLeaves leaves;
    ASSERT_TRUE(leaves.Begin(tube.Rest, initial, 7));
    std::vector<double> buffer;
    for (int f = 6; f >= 0; --f)
    {
      ASSERT_TRUE(leaves.AddFrame(f, tube.Frames[f], buffer));
    }
    EXPECT_FALSE(leaves.AddFrame(7, tube.Frames[0], buffer));
    ASSERT_TRUE(BuildMotionMergeTree(std::move(leaves), tube.Faces, cost, streamed, 1));
    ASSERT_EQ(whole.Steps.size(), streamed.Steps.size());
    for (size_t i = 0; i < whole.Steps.size(); ++i)
    {
      EXPECT_EQ(whole.Steps[i].First, streamed.Steps[i].First);
      EXPECT_EQ(whole.Steps[i].Second, streamed.Steps[i].Second);
      EXPECT_EQ(whole.Steps[i].Cost, streamed.Steps[i].Cost);
      EXPECT_EQ(whole.Steps[i].TotalResidual, streamed.Steps[i].TotalResidual);
    }
  }
  // Leaves that were never begun are an error.
  MotionMergeTree tree;
  MotionMergeLeaves unbegun;
  unbegun.LeafOfVertex = initial;
  unbegun.NumberOfLeaves = initial.maxCoeff() + 1;
  const Status s = BuildMotionMergeTree(unbegun, tube.Faces, MotionMergeCost::Rigid, tree);
  EXPECT_FALSE(s);
  EXPECT_NE(s.Message().find("Begin not called"), std::string::npos) << s.Message();
}
