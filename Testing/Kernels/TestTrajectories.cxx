// Trajectories (vertex-major storage of an animation) and the kernels that read it: the same
// results as from a PoseList, in single precision for float32 data, for any thread count.
#include "animseg/AffineFit.h"
#include "animseg/BoundaryRefinement.h"
#include "animseg/MeshTopology.h"
#include "animseg/MethodSettings.h"
#include "animseg/MotionMerge.h"
#include "animseg/OverSegmentation.h"
#include "animseg/Trajectories.h"

#include "MotionMergeTestUtilities.h"

#include <gtest/gtest.h>

#include <vector>

using namespace animseg;

namespace
{
/// The tube with every coordinate rounded to float32 (what a float32 file holds).
animseg_test::ArticulatedTube FloatTube()
{
  animseg_test::ArticulatedTube tube = animseg_test::MakeArticulatedTube(4, 6, 12, 9, 0.01);
  auto round = [](Points& p) { p = p.cast<float>().cast<double>(); };
  round(tube.Rest);
  for (Points& frame : tube.Frames)
  {
    round(frame);
  }
  return tube;
}

/// The tube's frames stored one at a time in `precision`, from float32 or double coordinates.
Trajectories Streamed(const animseg_test::ArticulatedTube& tube, Trajectories::Precision precision)
{
  Trajectories t;
  EXPECT_TRUE(t.Reset(tube.Rest, static_cast<int>(tube.Frames.size()), precision));
  for (size_t f = 0; f < tube.Frames.size(); ++f)
  {
    const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> single =
      tube.Frames[f].cast<float>();
    EXPECT_TRUE(t.SetFrame(static_cast<int>(f), single.data(), single.rows()));
  }
  return t;
}

Labels Patches(const animseg_test::ArticulatedTube& tube)
{
  Labels labels(tube.Rest.rows());
  for (Eigen::Index v = 0; v < labels.size(); ++v)
  {
    labels[v] = static_cast<int>(v / 24) * 3 + static_cast<int>(v % 12) / 4;
  }
  return labels;
}
} // namespace

TEST(Trajectories, HoldEveryPositionExactlyInEitherPrecision)
{
  const animseg_test::ArticulatedTube tube = FloatTube();
  Trajectories whole;
  ASSERT_TRUE(whole.Assign(tube.Rest, tube.Frames, 2));
  const Trajectories single = Streamed(tube, Trajectories::Precision::Single);
  EXPECT_EQ(single.GetPrecision(), Trajectories::Precision::Single);
  EXPECT_EQ(whole.GetPrecision(), Trajectories::Precision::Double);
  EXPECT_DOUBLE_EQ(single.MemoryBytes() * 2, whole.MemoryBytes());
  std::vector<double> scratch;
  for (int v = 0; v < whole.NumberOfVertices(); ++v)
  {
    std::vector<double> a;
    const double* p = whole.Of(v, scratch);
    a.assign(p, p + 3 * whole.NumberOfFrames());
    const double* q = single.Of(v, scratch);
    for (int f = 0; f < whole.NumberOfFrames(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_EQ(a[3 * f + c], tube.Frames[f](v, c));
        ASSERT_EQ(q[3 * f + c], tube.Frames[f](v, c));
      }
      ASSERT_EQ(single.Position(v, f), whole.Position(v, f));
    }
  }
  // Frames copy back out exactly.
  std::vector<float> frame(3 * tube.Rest.rows());
  ASSERT_TRUE(single.GetFrame(4, frame.data()));
  EXPECT_EQ(frame[3 * 7 + 1], static_cast<float>(tube.Frames[4](7, 1)));
}

TEST(Trajectories, ADoubleFramePromotesSingleStorageAndBadFramesAreErrors)
{
  const animseg_test::ArticulatedTube tube = animseg_test::MakeArticulatedTube(3, 4, 8, 3, 0.01);
  Trajectories t;
  ASSERT_TRUE(t.Reset(tube.Rest, 3, Trajectories::Precision::Single));
  const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> single =
    tube.Frames[0].cast<float>();
  ASSERT_TRUE(t.SetFrame(0, single.data(), single.rows()));
  ASSERT_TRUE(t.SetFrame(1, tube.Frames[1].data(), tube.Frames[1].rows()));
  EXPECT_EQ(t.GetPrecision(), Trajectories::Precision::Double);
  EXPECT_EQ(t.Position(5, 1), Eigen::Vector3d(tube.Frames[1].row(5).transpose()));
  EXPECT_EQ(t.Position(5, 0)[2], static_cast<double>(single(5, 2)));
  std::vector<float> out(3 * tube.Rest.rows());
  EXPECT_FALSE(t.GetFrame(1, out.data())); // would round
  Status s = t.SetFrame(3, tube.Frames[2].data(), tube.Frames[2].rows());
  EXPECT_FALSE(s);
  EXPECT_NE(s.Message().find("frame 3 is outside [0, 3)"), std::string::npos) << s.Message();
  s = t.SetFrame(2, tube.Frames[2].data(), 5);
  EXPECT_NE(s.Message().find("has 5 vertices"), std::string::npos) << s.Message();
  EXPECT_FALSE(t.Reset(tube.Rest, 0, Trajectories::Precision::Double));
  EXPECT_FALSE(t.Assign(tube.Rest, PoseList()));
}

TEST(Trajectories, AllFramesAtOnceEqualFrameByFrame)
{
  const animseg_test::ArticulatedTube tube = FloatTube();
  const int k = static_cast<int>(tube.Frames.size());
  using FloatPoints = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;
  std::vector<FloatPoints> singles;
  std::vector<const float*> singlePointers;
  std::vector<const double*> doublePointers;
  for (const Points& frame : tube.Frames)
  {
    singles.push_back(frame.cast<float>());
    doublePointers.push_back(frame.data());
  }
  for (const FloatPoints& frame : singles)
  {
    singlePointers.push_back(frame.data());
  }
  const auto expectSame = [&](const Trajectories& a, const Trajectories& b) {
    ASSERT_EQ(a.GetPrecision(), b.GetPrecision());
    for (int v = 0; v < a.NumberOfVertices(); ++v)
    {
      for (int f = 0; f < k; ++f)
      {
        ASSERT_EQ(a.Position(v, f), b.Position(v, f)) << v << " " << f;
      }
    }
  };
  for (int threads : { 1, 2 })
  {
    Trajectories single;
    ASSERT_TRUE(single.Reset(tube.Rest, k, Trajectories::Precision::Single));
    ASSERT_TRUE(single.SetFrames(singlePointers, tube.Rest.rows(), threads));
    expectSame(single, Streamed(tube, Trajectories::Precision::Single));
    // Double frames promote Single storage, as SetFrame does.
    Trajectories promoted;
    ASSERT_TRUE(promoted.Reset(tube.Rest, k, Trajectories::Precision::Single));
    ASSERT_TRUE(promoted.SetFrames(doublePointers, tube.Rest.rows(), threads));
    Trajectories whole;
    ASSERT_TRUE(whole.Assign(tube.Rest, tube.Frames, threads));
    expectSame(promoted, whole);
  }
  Trajectories t;
  ASSERT_TRUE(t.Reset(tube.Rest, k, Trajectories::Precision::Single));
  Status s = t.SetFrames(std::vector<const float*>(singlePointers.begin(), singlePointers.end() - 1),
    tube.Rest.rows());
  EXPECT_NE(s.Message().find("frames for trajectories of"), std::string::npos) << s.Message();
  s = t.SetFrames(singlePointers, 5);
  EXPECT_NE(s.Message().find("has 5 vertices"), std::string::npos) << s.Message();
}

TEST(Trajectories, KernelsGiveTheSameResultsAsFromPoseLists)
{
  const animseg_test::ArticulatedTube tube = FloatTube();
  const Trajectories single = Streamed(tube, Trajectories::Precision::Single);
  const Labels initial = Patches(tube);
  const int segments = initial.maxCoeff() + 1;

  std::vector<AffineFitStatistics> fromPoses, fromSingle;
  ASSERT_TRUE(AffineFitStatistics::ComputeSegments(
    tube.Rest, tube.Frames, initial, segments, fromPoses, 1));
  ASSERT_TRUE(AffineFitStatistics::ComputeSegments(single, initial, segments, fromSingle, 2));
  for (int s = 0; s < segments; ++s)
  {
    EXPECT_EQ(fromPoses[s].Residual(), fromSingle[s].Residual());
    EXPECT_EQ(fromPoses[s].SquaredNorm(), fromSingle[s].SquaredNorm());
  }

  for (const MotionMergeCost cost : { MotionMergeCost::Affine, MotionMergeCost::Rigid })
  {
    MotionMergeTree a, b;
    ASSERT_TRUE(BuildMotionMergeTree(tube.Rest, tube.Frames, tube.Faces, initial, cost, a, 1));
    ASSERT_TRUE(BuildMotionMergeTree(single, tube.Faces, initial, cost, b, 2));
    ASSERT_EQ(a.Steps.size(), b.Steps.size());
    for (size_t i = 0; i < a.Steps.size(); ++i)
    {
      EXPECT_EQ(a.Steps[i].Result, b.Steps[i].Result);
      EXPECT_EQ(a.Steps[i].Cost, b.Steps[i].Cost);
      EXPECT_EQ(a.Steps[i].TotalResidual, b.Steps[i].TotalResidual);
    }
  }
  // The Default method's stages at 4 segments: both costs, the tube small enough for the trees
  // from single vertices too.
  MethodSettings settings;
  settings.NumberOfSegments = 4;
  MethodStages stages;
  ASSERT_TRUE(ResolveMethodSettings(settings, stages));
  const std::vector<MotionMergeCost>& costs = stages.MergeCosts;
  const MotionMergeRefineParameters& refinement = stages.Refinement;
  // Both trees at once equal each built alone.
  std::vector<MotionMergeTree> trees;
  ASSERT_TRUE(BuildMotionMergeTrees(single, tube.Faces, initial, costs, trees, 2));
  ASSERT_EQ(trees.size(), 2u);
  MotionMergeTree rigid;
  ASSERT_TRUE(BuildMotionMergeTree(single, tube.Faces, initial, MotionMergeCost::Rigid, rigid, 1));
  EXPECT_EQ(trees[1].Steps.back().TotalResidual, rigid.Steps.back().TotalResidual);
  EXPECT_FALSE(BuildMotionMergeTrees(single, tube.Faces, initial, {}, trees));

  Labels cut;
  ASSERT_TRUE(trees[0].Cut(6, cut));
  Labels refinedPoses, refinedSingle;
  BoundaryRefinementResult r1, r2;
  ASSERT_TRUE(RefineBoundaries(tube.Rest, tube.Frames, tube.Faces, cut, 10, refinedPoses, r1, 1));
  ASSERT_TRUE(RefineBoundaries(single, tube.Faces, cut, BoundaryRefinementParameters(),
    refinedSingle, r2, 2));
  EXPECT_EQ(refinedPoses, refinedSingle);
  EXPECT_EQ(r1.Errors, r2.Errors);

  // The Default method's merge stage is CutAndRefine with its parameters over both trees of the
  // initial segmentation and, the tube being small, both trees from single vertices.
  const int n = static_cast<int>(tube.Rest.rows());
  const std::vector<Labels> starts = stages.InitialSegmentations(initial, single.NumberOfFrames());
  ASSERT_EQ(starts.size(), 2u);
  EXPECT_EQ(starts[1], SingleVertexLabels(n));
  std::vector<MotionMergeTree> vertexTrees;
  ASSERT_TRUE(BuildMotionMergeTrees(single, tube.Faces, starts[1], costs, vertexTrees, 2));
  std::vector<MotionMergeTree> allTreesAlone = trees;
  allTreesAlone.insert(allTreesAlone.end(), vertexTrees.begin(), vertexTrees.end());
  Labels preset, byHand, overSegmentsOnly;
  MotionMergeRefineResult presetResult, result, allTrees;
  ASSERT_TRUE(
    CutMergeTrees(allTreesAlone, single, tube.Faces, 4, refinement, preset, presetResult, 2));
  ASSERT_TRUE(CutAndRefine({ &trees[0], &trees[1], &vertexTrees[0], &vertexTrees[1] }, tube.Rest,
    tube.Frames, tube.Faces, 4, refinement, byHand, allTrees, 1));
  EXPECT_EQ(preset, byHand);
  EXPECT_EQ(presetResult.Error, allTrees.Error);
  EXPECT_EQ(animseg_test::CountLabels(preset), 4);
  ASSERT_TRUE(CutAndRefine({ &trees[0], &trees[1] }, tube.Rest, tube.Frames, tube.Faces, 4,
    refinement, overSegmentsOnly, result, 1));
  EXPECT_LE(allTrees.Error, result.Error);
  // Trees and refinement overlapped give the same trees and labels, for any thread count, from
  // one initial segmentation or several.
  const std::vector<const std::vector<MotionMergeTree>*> treesOfInitial = { &trees, &vertexTrees };
  for (const int threads : { 1, 2 })
  {
    for (const size_t initials : { 1, 2 })
    {
      const std::vector<Labels> first(starts.begin(), starts.begin() + initials);
      std::vector<MotionMergeTree> overlapped;
      Labels combined;
      MotionMergeRefineResult combinedResult;
      ASSERT_TRUE(BuildTreesAndCutAndRefine(single, tube.Faces, first, costs, 4, refinement,
        overlapped, combined, combinedResult, threads));
      ASSERT_EQ(overlapped.size(), 2 * initials);
      for (size_t t = 0; t < overlapped.size(); ++t)
      {
        const MotionMergeTree& alone = (*treesOfInitial[t / 2])[t % 2];
        ASSERT_EQ(overlapped[t].Steps.size(), alone.Steps.size());
        for (size_t i = 0; i < alone.Steps.size(); ++i)
        {
          EXPECT_EQ(overlapped[t].Steps[i].Result, alone.Steps[i].Result);
          EXPECT_EQ(overlapped[t].Steps[i].Cost, alone.Steps[i].Cost);
        }
      }
      const MotionMergeRefineResult& expected = initials == 1 ? result : allTrees;
      EXPECT_EQ(combined, initials == 1 ? overSegmentsOnly : byHand) << threads << " threads";
      EXPECT_EQ(combinedResult.Error, expected.Error);
      EXPECT_EQ(combinedResult.UsedTree, expected.UsedTree);
    }
  }
  Labels unreachable;
  std::vector<MotionMergeTree> unused;
  EXPECT_FALSE(BuildTreesAndCutAndRefine(single, tube.Faces, initial, costs,
    static_cast<int>(tube.Rest.rows()) + 1, refinement, unused, unreachable, result, 2));
  EXPECT_TRUE(animseg_test::SamePartition(preset, tube.Parts));

  // Without refinement the result is the affine tree's cut, and only that tree is built.
  settings.NumberOfRefinementIterations = 0;
  ASSERT_TRUE(ResolveMethodSettings(settings, stages));
  EXPECT_EQ(stages.MergeCosts, std::vector<MotionMergeCost>{ MotionMergeCost::Affine });
  Labels unrefined, cutOfAffine;
  MotionMergeRefineResult unrefinedResult;
  ASSERT_TRUE(CutMergeTrees(
    { trees[0] }, single, tube.Faces, 4, stages.Refinement, unrefined, unrefinedResult, 2));
  ASSERT_TRUE(trees[0].Cut(4, cutOfAffine));
  EXPECT_EQ(unrefined, cutOfAffine);
  EXPECT_EQ(unrefinedResult.Error, trees[0].TotalResidual(4));
}

TEST(OverSegmentationBuilder, WithoutThePoseLabelsGivesTheSameSegments)
{
  const animseg_test::ArticulatedTube tube = animseg_test::MakeArticulatedTube(3, 4, 8, 4);
  const VertexAdjacency adjacency =
    BuildVertexAdjacency(static_cast<int>(tube.Rest.rows()), tube.Faces);
  std::vector<Labels> labelings;
  for (int p = 0; p < 3; ++p)
  {
    Labels labels(tube.Rest.rows());
    for (Eigen::Index v = 0; v < labels.size(); ++v)
    {
      labels[v] = static_cast<int>((v + 5 * p) / (10 + p)) % 4;
    }
    labelings.push_back(labels);
  }
  OverSegmentationBuilder kept(adjacency), dropped(adjacency);
  dropped.SetKeepPoseLabels(false);
  ASSERT_TRUE(kept.AddPoses(labelings));
  ASSERT_TRUE(dropped.AddPoses(labelings));
  EXPECT_EQ(kept.Segments(), dropped.Segments());
  EXPECT_EQ(dropped.NumberOfPoses(), 3);
  EXPECT_TRUE(dropped.AllPoseLabels().empty());
  const Status s = dropped.RemovePose(0);
  EXPECT_FALSE(s);
  EXPECT_NE(s.Message().find("KeepPoseLabels off"), std::string::npos) << s.Message();
  EXPECT_FALSE(dropped.ReplacePose(1, labelings[0]));
  // All or none: a bad labeling among good ones adds nothing.
  std::vector<Labels> bad = labelings;
  bad[1] = Labels::Zero(3);
  EXPECT_FALSE(kept.AddPoses(bad));
  EXPECT_EQ(kept.NumberOfPoses(), 3);
}
