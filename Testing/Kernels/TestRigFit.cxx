// Tests of animseg/RigFit.h: exact rigs of rigid parts, weight constraints, the alternations
// never increasing the error, the hierarchy and joints, bad input, thread determinism.
#include "ArticulatedTestMeshes.h"
#include "KernelTestUtilities.h"

#include "animseg/RigFit.h"
#include "animseg/SyntheticAnimation.h"

#include <Eigen/Dense>

#include <cmath>
#include <set>

namespace
{
using namespace animseg;
using animseg_test::MakeSyntheticAnimation;

void ExpectValidWeights(const RigFitResult& rig, int maxInfluences)
{
  ASSERT_EQ(rig.Weights.Bones.cols(), maxInfluences);
  for (Eigen::Index v = 0; v < rig.Weights.Bones.rows(); ++v)
  {
    double sum = 0.0;
    std::set<int> seen;
    for (int i = 0; i < maxInfluences; ++i)
    {
      const int b = rig.Weights.Bones(v, i);
      const double w = rig.Weights.Weights(v, i);
      EXPECT_GE(w, 0.0);
      if (b < 0)
      {
        EXPECT_EQ(w, 0.0);
        continue;
      }
      EXPECT_LT(b, rig.NumberOfBones);
      EXPECT_TRUE(seen.insert(b).second) << "bone " << b << " twice at vertex " << v;
      sum += w;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "vertex " << v;
  }
}

TEST(RigFit, RigidPartsAtTheTrueBoneCountGiveZero)
{
  for (SyntheticShape shape : { SyntheticShape::Chain, SyntheticShape::Quadruped })
  {
    const int parts = shape == SyntheticShape::Chain ? 4 : 10;
    const SyntheticAnimation a = MakeSyntheticAnimation(shape, parts, 0.0);
    RigFitOptions o;
    o.NumberOfBones = parts;
    RigFitResult rig;
    ASSERT_TRUE(FitRig(a.Rest, a.Poses, a.Faces, a.TruePartId, o, rig).IsOk());
    EXPECT_EQ(rig.NumberOfBones, parts);
    EXPECT_LT(rig.Error.ERMS, 1e-6); // 1e-9 mesh units: rounding
    ExpectValidWeights(rig, 4);
    ASSERT_EQ(rig.Transforms.size(), static_cast<size_t>(parts) * 12);
    for (const Transform34& t : rig.Transforms)
    {
      const Eigen::Matrix3d r = t.leftCols<3>();
      EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    }
  }
}

TEST(RigFit, HierarchyFollowsTheSkeletonAndJointsSitOnBoundaries)
{
  const SyntheticAnimation a = MakeSyntheticAnimation(SyntheticShape::Quadruped, 10, 0.0);
  RigFitResult rig;
  ASSERT_TRUE(FitRig(a.Rest, a.Poses, a.Faces, a.TruePartId, {}, rig).IsOk());
  // Root: the largest part; every other bone has a parent and the tree has no cycle.
  Eigen::VectorXi size = Eigen::VectorXi::Zero(10);
  for (Eigen::Index v = 0; v < a.TruePartId.size(); ++v)
  {
    ++size[a.TruePartId[v]];
  }
  int largest = 0;
  size.maxCoeff(&largest);
  EXPECT_EQ(rig.Root, largest);
  EXPECT_EQ(rig.Parent[rig.Root], -1);
  for (int b = 0; b < rig.NumberOfBones; ++b)
  {
    int steps = 0;
    for (int c = b; c != rig.Root; c = rig.Parent[c])
    {
      ASSERT_GE(rig.Parent[c], 0) << "bone " << c << " has no parent";
      ASSERT_LT(++steps, rig.NumberOfBones) << "cycle through bone " << b;
    }
  }
  // The generator's tree is the adjacency tree of its tubes, rooted at part 0 (the torso, the
  // largest): the spanning tree must be the same tree, and joints lie near the true joints.
  ASSERT_EQ(largest, 0);
  const double diagonal = BoundingBoxDiagonal(a.Rest);
  for (int b = 1; b < rig.NumberOfBones; ++b)
  {
    EXPECT_EQ(rig.Parent[b], a.Skeleton.Parent[b]) << "bone " << b;
    EXPECT_LT((rig.Joints.row(b) - a.Skeleton.Joints.row(b)).norm(), 0.05 * diagonal)
      << "bone " << b;
  }
  // A given root.
  RigFitOptions o;
  o.RootSegment = 3;
  RigFitResult rooted;
  ASSERT_TRUE(FitRig(a.Rest, a.Poses, a.Faces, a.TruePartId, o, rooted).IsOk());
  EXPECT_EQ(rooted.Root, 3);
  EXPECT_EQ(rooted.Parent[3], -1);
  for (int b = 0; b < rooted.NumberOfBones; ++b)
  {
    if (b != 3)
    {
      const int p = rooted.Parent[b];
      EXPECT_TRUE(p == a.Skeleton.Parent[b] || a.Skeleton.Parent[p] == b)
        << "bone " << b << " hangs from " << p << ", not a skeleton neighbour";
    }
  }
}

TEST(RigFit, DisconnectedPiecesHangFromTheRoot)
{
  // Two separate grids: the left one in two segments (0: x < 3, 18 vertices; 1: x >= 3, 30), the
  // right one whole (segment 2, 48), each piece moving rigidly.
  Points rest;
  Triangles triangles;
  animseg_test::MakeTwoGrids(8, 6, rest, triangles);
  const Eigen::Index half = rest.rows() / 2;
  Labels segments(rest.rows());
  for (Eigen::Index v = 0; v < rest.rows(); ++v)
  {
    segments[v] = v >= half ? 2 : (rest(v, 0) < 3.0 ? 0 : 1);
  }
  PoseList frames;
  for (int f = 0; f < 3; ++f)
  {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.2 * f, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Points pose = animseg_test::RigidlyMoved(rest, r, Eigen::Vector3d(0.1 * f, 0.0, 0.0));
    pose.bottomRows(half) = animseg_test::RigidlyMoved(rest, Eigen::Matrix3d::Identity(),
      Eigen::Vector3d(0.0, 0.5 * f, 0.0)).bottomRows(half);
    frames.push_back(pose);
  }
  RigFitResult rig;
  ASSERT_TRUE(FitRig(rest, frames, triangles, segments, {}, rig).IsOk());
  EXPECT_LT(rig.Error.ERMS, 1e-6);
  ASSERT_EQ(rig.Root, 2) << "the whole right grid is the largest segment";
  EXPECT_EQ(rig.Parent[2], -1);
  EXPECT_EQ(rig.Parent[1], 2) << "the left piece's largest segment hangs from the root";
  EXPECT_EQ(rig.Parent[0], 1);
  // Joints: the piece tops at their centroids, bone 0 on the line between x = 2 and x = 3.
  EXPECT_LT((rig.Joints.row(2) - rest.bottomRows(half).colwise().mean()).norm(), 1e-12);
  Eigen::RowVector3d left = Eigen::RowVector3d::Zero();
  int count = 0;
  for (Eigen::Index v = 0; v < half; ++v)
  {
    if (segments[v] == 1)
    {
      left += rest.row(v);
      ++count;
    }
  }
  EXPECT_LT((rig.Joints.row(1) - left / count).norm(), 1e-12);
  EXPECT_NEAR(rig.Joints(0, 0), 2.5, 1e-12);
}

TEST(RigFit, AlternationsNeverIncreaseTheErrorAndHelpOnBlendedJoints)
{
  const SyntheticAnimation a = MakeSyntheticAnimation(SyntheticShape::Quadruped, 10, 0.3, 0.02);
  RigFitOptions o;
  o.NumberOfIterations = 0;
  RigFitResult initial;
  ASSERT_TRUE(FitRig(a.Rest, a.Poses, a.Faces, a.TruePartId, o, initial).IsOk());
  o.NumberOfIterations = 4;
  RigFitResult refined;
  ASSERT_TRUE(FitRig(a.Rest, a.Poses, a.Faces, a.TruePartId, o, refined).IsOk());
  ASSERT_EQ(refined.IterationERMS.size(), 5u);
  EXPECT_DOUBLE_EQ(refined.IterationERMS[0], initial.Error.ERMS);
  for (size_t i = 1; i < refined.IterationERMS.size(); ++i)
  {
    EXPECT_LE(refined.IterationERMS[i], refined.IterationERMS[i - 1] * (1.0 + 1e-12)) << i;
  }
  EXPECT_LT(refined.Error.ERMS, 0.99 * initial.Error.ERMS);
  EXPECT_EQ(refined.BestIteration, 4);

  ExpectValidWeights(refined, 4);

  // The reported error is the evaluation code's on the returned rig, and beats the smooth
  // skinning error of the same segmentation (the initial fit equals it).
  SkinningErrorResult check;
  ASSERT_TRUE(EvaluateLinearBlendSkinning(
    a.Rest, a.Poses, a.TruePartId, refined.Transforms, refined.Weights, 1, check)
                .IsOk());
  EXPECT_DOUBLE_EQ(check.ERMS, refined.Error.ERMS);
  SmoothSkinningOptions smooth;
  smooth.Fit = SkinningFit::Rigid;
  SkinningErrorResult reference;
  SkinningWeights referenceWeights;
  ASSERT_TRUE(ComputeSmoothSkinningError(
    a.Rest, a.Poses, a.TruePartId, a.Faces, smooth, reference, referenceWeights)
                .IsOk());
  EXPECT_NEAR(initial.Error.ERMS, reference.ERMS, 1e-12 * reference.ERMS);

  // Two influences: at most two bones per vertex.
  o.MaxInfluences = 2;
  RigFitResult two;
  ASSERT_TRUE(FitRig(a.Rest, a.Poses, a.Faces, a.TruePartId, o, two).IsOk());
  ExpectValidWeights(two, 2);
}

TEST(RigFit, NonCompactIdsAndBadInput)
{
  const SyntheticAnimation a = MakeSyntheticAnimation(SyntheticShape::Chain, 3, 0.0);
  Labels sparse = a.TruePartId * 5 + Labels::Constant(a.TruePartId.size(), 2); // ids 2, 7, 12
  RigFitResult rig;
  ASSERT_TRUE(FitRig(a.Rest, a.Poses, a.Faces, sparse, {}, rig).IsOk());
  EXPECT_EQ(rig.NumberOfBones, 3);
  EXPECT_EQ(rig.BoneSegment, (std::vector<int>{ 2, 7, 12 }));

  auto message = [&](const PoseList& frames, const Labels& labels, const RigFitOptions& o) {
    RigFitResult r;
    const Status s = FitRig(a.Rest, frames, a.Faces, labels, o, r);
    EXPECT_FALSE(s.IsOk());
    return s.Message();
  };
  RigFitOptions o;
  o.NumberOfBones = 4;
  EXPECT_NE(message(a.Poses, a.TruePartId, o).find("4 bones requested but the segmentation has 3"),
    std::string::npos);
  EXPECT_NE(message(PoseList(a.Poses.begin(), a.Poses.begin() + 1), a.TruePartId, {})
              .find("at least 2 frames"),
    std::string::npos);
  RigFitOptions badRoot;
  badRoot.RootSegment = 1;
  EXPECT_NE(message(a.Poses, sparse, badRoot).find("root segment 1 has no vertices"),
    std::string::npos);
  RigFitOptions badInfluences;
  badInfluences.MaxInfluences = 0;
  EXPECT_NE(message(a.Poses, a.TruePartId, badInfluences).find("MaxInfluences"), std::string::npos);
  Labels negative = a.TruePartId;
  negative[5] = -1;
  EXPECT_NE(message(a.Poses, negative, {}).find("negative"), std::string::npos);
}

TEST(RigFit, DeterministicForOneAndTwoThreads)
{
  const SyntheticAnimation a = MakeSyntheticAnimation(SyntheticShape::Quadruped, 10, 0.3, 0.05);
  RigFitResult one, two;
  RigFitOptions o;
  o.NumberOfIterations = 3;
  o.NumberOfThreads = 1;
  ASSERT_TRUE(FitRig(a.Rest, a.Poses, a.Faces, a.TruePartId, o, one).IsOk());
  o.NumberOfThreads = 2;
  ASSERT_TRUE(FitRig(a.Rest, a.Poses, a.Faces, a.TruePartId, o, two).IsOk());
  EXPECT_EQ(one.Error.ERMS, two.Error.ERMS);
  EXPECT_EQ(one.IterationERMS, two.IterationERMS);
  EXPECT_EQ(one.Parent, two.Parent);
  EXPECT_TRUE(one.Joints == two.Joints);
  EXPECT_TRUE(one.Weights.Bones == two.Weights.Bones);
  EXPECT_TRUE(one.Weights.Weights == two.Weights.Weights);
  ASSERT_EQ(one.Transforms.size(), two.Transforms.size());
  for (size_t i = 0; i < one.Transforms.size(); ++i)
  {
    EXPECT_TRUE(one.Transforms[i] == two.Transforms[i]) << i;
  }
}
} // namespace
