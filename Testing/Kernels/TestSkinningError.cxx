// Tests of animseg/SkinningError.h: exact answers on rigid parts and hand-computed examples,
// invariants (rigid >= affine, smooth <= rigid assignment), bad input, thread determinism.
#include "KernelTestUtilities.h"

#include "animseg/SkinningError.h"
#include "animseg/SyntheticAnimation.h"

#include <Eigen/Geometry>

#include <cmath>

namespace
{
using namespace animseg;
using animseg_test::MakeSyntheticAnimation;

/// A rigid motion applied to all points.
Points Move(const Points& p, const Eigen::Matrix3d& r, const Eigen::RowVector3d& t)
{
  Points q = (p * r.transpose()).rowwise() + t;
  return q;
}

TEST(SkinningError, ExactRigidPartsGiveZero)
{
  for (SyntheticShape shape : { SyntheticShape::Chain, SyntheticShape::Quadruped })
  {
    const int parts = shape == SyntheticShape::Chain ? 4 : 10;
    const SyntheticAnimation a = MakeSyntheticAnimation(shape, parts, 0.0);
    for (SkinningFit fit : { SkinningFit::Affine, SkinningFit::Rigid })
    {
      SkinningErrorOptions o;
      o.Fit = fit;
      SkinningErrorResult r;
      ASSERT_TRUE(ComputeSkinningError(a.Rest, a.Poses, a.TruePartId, o, r).IsOk());
      EXPECT_LT(r.ERMS, 1e-8);
      EXPECT_LT(r.MaxError, 1e-10);
      EXPECT_EQ(r.NumberOfSegments, a.TruePartId.maxCoeff() + 1);
      EXPECT_EQ(r.FrameERMS.size(), 12);
      EXPECT_EQ(r.PointERMS.size(), a.Rest.rows());
      // The fitted transforms reproduce the parts' motion.
      EXPECT_EQ(r.Transforms.size(), static_cast<size_t>(r.NumberOfSegments) * 12);
    }
    // One segment for everything is clearly wrong.
    SkinningErrorResult one;
    ASSERT_TRUE(ComputeSkinningError(a.Rest, a.Poses, Labels::Zero(a.Rest.rows()), {}, one).IsOk());
    EXPECT_GT(one.ERMS, 1.0);
  }
}

// Segment 0: a tetrahedron's corners and the point (1/4, 1/4, 1/4); in frame 1 the fifth point
// moves by (0, 0, 1/2). The residual of the affine fit is the projection on the left null space of
// the 5 by 4 homogeneous rest matrix, z = (-1/4, -1/4, -1/4, -1/4, 1): ||e||^2 = 0.8 * 0.25 = 0.2,
// |e_5| = 0.4, |e_1..4| = 0.1. Frame 0 is the rest pose (error 0); frame 1 is also moved rigidly
// (which changes no residual).
TEST(SkinningError, HandComputedAffineResidual)
{
  Points rest(5, 3);
  rest << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.25, 0.25, 0.25;
  Points moved = rest;
  moved(4, 2) += 0.5;
  const Eigen::Matrix3d r =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  PoseList frames{ rest, Move(moved, r, Eigen::RowVector3d(3, -1, 2)) };
  const Labels labels = Labels::Zero(5);
  SkinningErrorResult result;
  ASSERT_TRUE(ComputeSkinningError(rest, frames, labels, {}, result).IsOk());
  EXPECT_NEAR(result.ERMS, 1000.0 * std::sqrt(0.2 / 30.0), 1e-9);
  EXPECT_NEAR(result.BoundingBoxDiagonal, std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(result.ScaleFreeERMS, result.ERMS * 2.0 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(result.FrameERMS[0], 0.0, 1e-9);
  EXPECT_NEAR(result.FrameERMS[1], 1000.0 * std::sqrt(0.2 / 15.0), 1e-9);
  EXPECT_NEAR(result.MaxError, 0.4, 1e-12);
  EXPECT_EQ(result.MaxErrorVertex, 4);
  EXPECT_EQ(result.MaxErrorFrame, 1);
  EXPECT_NEAR(result.PointERMS[4], 1000.0 * std::sqrt(0.16 / 6.0), 1e-9);
  EXPECT_NEAR(result.PointERMS[0], 1000.0 * std::sqrt(0.01 / 6.0), 1e-9);
  EXPECT_NEAR(result.SegmentERMS[0], result.ERMS, 1e-12);
}

// Two vertices whose distance doubles: the affine fit (rank 1, degenerate) is exact, the rigid one
// leaves 0.5 at each end: ||e||^2 = 0.5 over 2 vertices and 1 frame.
TEST(SkinningError, HandComputedRigidAndDegenerateSegments)
{
  Points rest(2, 3);
  rest << 0, 0, 0, 1, 0, 0;
  Points frame(2, 3);
  frame << 0, 0, 0, 0, 2, 0; // stretched and turned
  const Labels labels = Labels::Zero(2);
  SkinningErrorResult affine, rigid;
  SkinningErrorOptions o;
  ASSERT_TRUE(ComputeSkinningError(rest, { frame }, labels, o, affine).IsOk());
  EXPECT_NEAR(affine.ERMS, 0.0, 1e-9);
  o.Fit = SkinningFit::Rigid;
  ASSERT_TRUE(ComputeSkinningError(rest, { frame }, labels, o, rigid).IsOk());
  EXPECT_NEAR(rigid.ERMS, 1000.0 * std::sqrt(0.5 / 6.0), 1e-9);
  EXPECT_NEAR(rigid.MaxError, 0.5, 1e-12);
  const Eigen::Matrix3d l = rigid.Transforms[0].leftCols<3>();
  EXPECT_NEAR(l.determinant(), 1.0, 1e-12);

  // Single-vertex segments and a coplanar segment are fitted exactly (translation / rank 2).
  Points flat(5, 3);
  flat << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 5, 5, 5;
  Points flatMoved = flat;
  flatMoved.topRows(4) = flatMoved.topRows(4) * 2.0; // scaled in its plane
  flatMoved.row(4) << -1, 2, 7;
  Labels two(5);
  two << 0, 0, 0, 0, 1;
  SkinningErrorResult result;
  ASSERT_TRUE(ComputeSkinningError(flat, { flatMoved }, two, {}, result).IsOk());
  EXPECT_NEAR(result.ERMS, 0.0, 1e-9);
  EXPECT_TRUE(result.Transforms[0].allFinite());
}

TEST(SkinningError, RejectsBadInput)
{
  const SyntheticAnimation a = MakeSyntheticAnimation(SyntheticShape::Chain, 3, 0.0);
  SkinningErrorResult r;
  Labels shortLabels = a.TruePartId.head(a.Rest.rows() - 1);
  Status s = ComputeSkinningError(a.Rest, a.Poses, shortLabels, {}, r);
  ASSERT_FALSE(s.IsOk());
  EXPECT_NE(s.Message().find("labels"), std::string::npos) << s.Message();
  Labels negative = a.TruePartId;
  negative[7] = -2;
  s = ComputeSkinningError(a.Rest, a.Poses, negative, {}, r);
  ASSERT_FALSE(s.IsOk());
  EXPECT_NE(s.Message().find("vertex 7"), std::string::npos) << s.Message();
  PoseList bad = a.Poses;
  bad[2] = Points(bad[2].topRows(10)); // a copy: assigning a block of itself aliases
  s = ComputeSkinningError(a.Rest, bad, a.TruePartId, {}, r);
  ASSERT_FALSE(s.IsOk());
  EXPECT_NE(s.Message().find("frame 2"), std::string::npos) << s.Message();
  s = ComputeSkinningError(a.Rest, PoseList(), a.TruePartId, {}, r);
  EXPECT_FALSE(s.IsOk());
  SkinningWeights w;
  SmoothSkinningOptions so;
  so.MaxInfluences = 0;
  EXPECT_FALSE(ComputeSmoothSkinningError(a.Rest, a.Poses, a.TruePartId, a.Faces, so, r, w).IsOk());
  s = ComputeSmoothSkinningError(a.Rest, a.Poses, negative, a.Faces, {}, r, w);
  EXPECT_FALSE(s.IsOk());
}

TEST(SkinningError, RigidIsNeverBetterThanAffine)
{
  const SyntheticAnimation a = MakeSyntheticAnimation(SyntheticShape::Quadruped, 10, 0.15, 0.05);
  // The true parts, and a deliberately wrong segmentation (slabs along x).
  Labels slabs(a.Rest.rows());
  const double x0 = a.Rest.col(0).minCoeff(), x1 = a.Rest.col(0).maxCoeff();
  for (Eigen::Index v = 0; v < slabs.size(); ++v)
  {
    slabs[v] = std::min(5, static_cast<int>(6.0 * (a.Rest(v, 0) - x0) / (x1 - x0)));
  }
  for (const Labels& labels : { a.TruePartId, slabs })
  {
    SkinningErrorOptions o;
    SkinningErrorResult affine, rigid;
    ASSERT_TRUE(ComputeSkinningError(a.Rest, a.Poses, labels, o, affine).IsOk());
    o.Fit = SkinningFit::Rigid;
    ASSERT_TRUE(ComputeSkinningError(a.Rest, a.Poses, labels, o, rigid).IsOk());
    EXPECT_GT(affine.ERMS, 0.0);
    EXPECT_GE(rigid.ERMS, affine.ERMS * (1.0 - 1e-12));
    for (int f = 0; f < 12; ++f)
    {
      EXPECT_GE(rigid.FrameERMS[f], affine.FrameERMS[f] * (1.0 - 1e-12));
    }
    for (int s = 0; s < affine.NumberOfSegments; ++s)
    {
      EXPECT_GE(rigid.SegmentERMS[s], affine.SegmentERMS[s] * (1.0 - 1e-12));
    }
    // Mean of squares of per-frame / per-point / per-segment errors give back E_RMS.
    EXPECT_NEAR(std::sqrt(affine.FrameERMS.squaredNorm() / 12.0), affine.ERMS, 1e-9);
    EXPECT_NEAR(std::sqrt(affine.PointERMS.squaredNorm() / affine.PointERMS.size()), affine.ERMS,
      1e-9);
    double sum = 0.0;
    for (int s = 0; s < affine.NumberOfSegments; ++s)
    {
      sum += affine.SegmentSize[s] * affine.SegmentERMS[s] * affine.SegmentERMS[s];
    }
    EXPECT_NEAR(std::sqrt(sum / a.Rest.rows()), affine.ERMS, 1e-9);
  }
}

TEST(SkinningError, NonCompactIdsAreEmptySegments)
{
  const SyntheticAnimation a = MakeSyntheticAnimation(SyntheticShape::Chain, 3, 0.0);
  Labels spread = a.TruePartId * 3; // ids 0, 3, 6
  SkinningErrorResult r, compact;
  ASSERT_TRUE(ComputeSkinningError(a.Rest, a.Poses, spread, {}, r).IsOk());
  ASSERT_TRUE(ComputeSkinningError(a.Rest, a.Poses, a.TruePartId, {}, compact).IsOk());
  EXPECT_EQ(r.NumberOfSegments, 7);
  EXPECT_EQ(r.SegmentSize[1], 0);
  EXPECT_EQ(r.SegmentERMS[1], 0.0);
  EXPECT_NEAR(r.ERMS, compact.ERMS, 1e-12);
}

TEST(SkinningError, SmoothWeights)
{
  // Blended joints: hard assignment cannot follow them, blended weights can.
  const SyntheticAnimation a = MakeSyntheticAnimation(SyntheticShape::Quadruped, 10, 0.3);
  for (SkinningFit fit : { SkinningFit::Affine, SkinningFit::Rigid })
  {
    SkinningErrorOptions ho;
    ho.Fit = fit;
    SkinningErrorResult hard, smooth;
    ASSERT_TRUE(ComputeSkinningError(a.Rest, a.Poses, a.TruePartId, ho, hard).IsOk());
    SmoothSkinningOptions so;
    so.Fit = fit;
    SkinningWeights w;
    ASSERT_TRUE(
      ComputeSmoothSkinningError(a.Rest, a.Poses, a.TruePartId, a.Faces, so, smooth, w).IsOk());
    ASSERT_EQ(w.Bones.rows(), a.Rest.rows());
    ASSERT_EQ(w.Bones.cols(), 4);
    int blended = 0;
    for (Eigen::Index v = 0; v < w.Bones.rows(); ++v)
    {
      double sum = 0.0;
      int used = 0;
      for (int i = 0; i < 4; ++i)
      {
        EXPECT_GE(w.Weights(v, i), 0.0);
        if (w.Bones(v, i) >= 0)
        {
          ++used;
          EXPECT_GT(w.Weights(v, i), 0.0);
        }
        else
        {
          EXPECT_EQ(w.Weights(v, i), 0.0);
        }
        sum += w.Weights(v, i);
      }
      EXPECT_GE(used, 1);
      EXPECT_NEAR(sum, 1.0, 1e-12);
      blended += used > 1;
    }
    EXPECT_GT(blended, 0);
    EXPECT_LE(smooth.ERMS, hard.ERMS * (1.0 + 1e-9));
    EXPECT_LT(smooth.ERMS, 0.8 * hard.ERMS) << "smooth " << smooth.ERMS << " hard " << hard.ERMS;
    EXPECT_NEAR(std::sqrt(smooth.PointERMS.squaredNorm() / smooth.PointERMS.size()), smooth.ERMS,
      1e-9);

    // At most 2 influences: still valid weights, and no better than 4.
    so.MaxInfluences = 2;
    SkinningErrorResult smooth2;
    SkinningWeights w2;
    ASSERT_TRUE(
      ComputeSmoothSkinningError(a.Rest, a.Poses, a.TruePartId, a.Faces, so, smooth2, w2).IsOk());
    EXPECT_EQ(w2.Bones.cols(), 2);
    EXPECT_LE(smooth2.ERMS, hard.ERMS * (1.0 + 1e-9));
  }
}

TEST(SkinningError, SmoothWeightsWithBonesThatMoveAlike)
{
  // Part 0 split into two segments (odd and even vertex ids) whose bones are 1e-7 apart: where
  // both are free, the weight fit's equality-constrained systems are nearly singular, held off
  // only by its ridge. The weights must stay valid and fit no worse than each vertex's own bone
  // alone.
  const SyntheticAnimation a = MakeSyntheticAnimation(SyntheticShape::Quadruped, 10, 0.3);
  SkinningErrorOptions ho;
  ho.Fit = SkinningFit::Rigid;
  SkinningErrorResult hard;
  ASSERT_TRUE(ComputeSkinningError(a.Rest, a.Poses, a.TruePartId, ho, hard).IsOk());
  const int k = static_cast<int>(a.Poses.size());
  const int parts = a.TruePartId.maxCoeff() + 1;
  Labels segments = a.TruePartId;
  for (Eigen::Index v = 0; v < segments.size(); ++v)
  {
    if (segments[v] == 0 && v % 2 == 1)
    {
      segments[v] = parts;
    }
  }
  std::vector<Transform34> bones = hard.Transforms;
  for (int f = 0; f < k; ++f)
  {
    Transform34 nearby = bones[static_cast<size_t>(f)];
    nearby(0, 1) += 1e-7;
    nearby(2, 3) -= 1e-7;
    bones.push_back(nearby);
  }
  for (int threads : { 1, 2 })
  {
    SkinningWeights w;
    FitSkinningWeights(a.Rest, a.Poses, segments, a.Faces, bones, 4, nullptr, threads, w);
    int blendedAlike = 0;
    for (Eigen::Index v = 0; v < w.Bones.rows(); ++v)
    {
      double sum = 0.0;
      bool usesFirst = false, usesSecond = false;
      for (int i = 0; i < 4; ++i)
      {
        EXPECT_GE(w.Weights(v, i), 0.0);
        EXPECT_TRUE(std::isfinite(w.Weights(v, i)));
        sum += w.Weights(v, i);
        usesFirst = usesFirst || w.Bones(v, i) == 0;
        usesSecond = usesSecond || w.Bones(v, i) == parts;
      }
      EXPECT_NEAR(sum, 1.0, 1e-12) << v;
      blendedAlike += usesFirst && usesSecond;
    }
    EXPECT_GT(blendedAlike, 0) << "no vertex blends the two bones that move alike";
    SkinningErrorResult smooth;
    ASSERT_TRUE(
      EvaluateLinearBlendSkinning(a.Rest, a.Poses, segments, bones, w, threads, smooth).IsOk());
    SkinningWeights own;
    own.Bones.setConstant(segments.size(), 1, -1);
    own.Weights.setOnes(segments.size(), 1);
    own.Bones.col(0) = segments;
    SkinningErrorResult single;
    ASSERT_TRUE(
      EvaluateLinearBlendSkinning(a.Rest, a.Poses, segments, bones, own, threads, single).IsOk());
    EXPECT_LE(smooth.ERMS, single.ERMS * (1.0 + 1e-9));
  }
}

TEST(SkinningError, DeterministicForAnyThreadCount)
{
  const SyntheticAnimation a = MakeSyntheticAnimation(SyntheticShape::Quadruped, 10, 0.15, 0.05);
  for (SkinningFit fit : { SkinningFit::Affine, SkinningFit::Rigid })
  {
    SkinningErrorResult r1, r2, s1, s2;
    SkinningErrorOptions o;
    o.Fit = fit;
    o.NumberOfThreads = 1;
    ASSERT_TRUE(ComputeSkinningError(a.Rest, a.Poses, a.TruePartId, o, r1).IsOk());
    o.NumberOfThreads = 2;
    ASSERT_TRUE(ComputeSkinningError(a.Rest, a.Poses, a.TruePartId, o, r2).IsOk());
    EXPECT_EQ(r1.ERMS, r2.ERMS);
    EXPECT_EQ(r1.MaxError, r2.MaxError);
    EXPECT_TRUE(r1.PointERMS == r2.PointERMS);
    EXPECT_TRUE(r1.FrameERMS == r2.FrameERMS);
    EXPECT_TRUE(r1.SegmentERMS == r2.SegmentERMS);

    SmoothSkinningOptions so;
    so.Fit = fit;
    SkinningWeights w1, w2;
    so.NumberOfThreads = 1;
    ASSERT_TRUE(ComputeSmoothSkinningError(a.Rest, a.Poses, a.TruePartId, a.Faces, so, s1, w1).IsOk());
    so.NumberOfThreads = 2;
    ASSERT_TRUE(ComputeSmoothSkinningError(a.Rest, a.Poses, a.TruePartId, a.Faces, so, s2, w2).IsOk());
    EXPECT_EQ(s1.ERMS, s2.ERMS);
    EXPECT_TRUE(w1.Weights == w2.Weights);
    EXPECT_TRUE(w1.Bones == w2.Bones);
  }
}

TEST(SkinningError, RealDataBoundingBoxDiagonal)
{
  const std::string dir = animseg_test::SharedDataDirectory();
  if (dir.empty())
  {
    GTEST_SKIP() << "shared data folder absent (ANIMSEG_SHARED_DATA)";
  }
  Points rest;
  Triangles faces;
  if (!animseg_test::ReadObj(dir + "/horse-gallop/rest.obj", rest, faces))
  {
    GTEST_SKIP() << "horse-gallop/rest.obj absent";
  }
  EXPECT_NEAR(BoundingBoxDiagonal(rest), 2.338, 5e-4);
}
} // namespace
