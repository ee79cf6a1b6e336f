// Tests of animseg/GlobalSegmentation.h: the baselines recover the parts of generated articulated
// animations at the true count, the Connected option, bad input, thread determinism, and the
// k-means + evaluator reference figures on horse-gallop.
#include "KernelTestUtilities.h"

#include "animseg/GlobalSegmentation.h"
#include "animseg/MeshTopology.h"
#include "animseg/PartitionComparison.h"
#include "animseg/SkinningError.h"
#include "animseg/SyntheticAnimation.h"

#include <cstdio>

namespace
{
using namespace animseg;

SyntheticAnimation MakeAnimation(SyntheticShape shape, int parts, int poses = 16)
{
  SyntheticAnimationParameters p;
  p.Shape = shape;
  p.NumberOfParts = parts;
  p.NumberOfPoses = poses;
  p.Resolution = 8;
  p.BlendWidth = 0.0;
  SyntheticAnimation a;
  EXPECT_TRUE(GenerateSyntheticAnimation(p, a).IsOk());
  return a;
}

int CountSegments(const Labels& labels)
{
  return labels.size() ? labels.maxCoeff() + 1 : 0;
}

const char* Name(GlobalSegmentationMethod m)
{
  return m == GlobalSegmentationMethod::KMeans ? "KMeans"
    : m == GlobalSegmentationMethod::Spectral  ? "Spectral"
                                               : "BottomUp";
}

// Spectral with the rigidity (distance-variation) affinity and BottomUp recover rigid parts at the
// true count. k-means on positional trajectories clusters by proximity in trajectory space, so it
// cuts at the joints only where the parts' motions dominate their extent: exact on a two-part
// chain, approximate (ARI about 0.7-0.8) on longer chains.
TEST(GlobalSegmentation, RecoversPartsAtTheTrueCount)
{
  struct Case
  {
    GlobalSegmentationMethod Method;
    SyntheticShape Shape;
    int Parts;
    double MinimumARI;
  };
  const Case cases[] = {
    { GlobalSegmentationMethod::KMeans, SyntheticShape::Chain, 2, 0.999 },
    { GlobalSegmentationMethod::KMeans, SyntheticShape::Chain, 3, 0.75 },
    { GlobalSegmentationMethod::Spectral, SyntheticShape::Chain, 2, 0.999 },
    { GlobalSegmentationMethod::Spectral, SyntheticShape::Chain, 3, 0.999 },
    { GlobalSegmentationMethod::Spectral, SyntheticShape::Quadruped, 6, 0.99 },
    { GlobalSegmentationMethod::BottomUp, SyntheticShape::Chain, 5, 0.999 },
    { GlobalSegmentationMethod::BottomUp, SyntheticShape::Quadruped, 6, 0.999 },
  };
  for (const Case& c : cases)
  {
    const SyntheticAnimation a = MakeAnimation(c.Shape, c.Parts);
    GlobalSegmentationOptions o;
    o.Method = c.Method;
    o.NumberOfSegments = c.Parts;
    o.KMeansPlusPlus = true;
    o.Restarts = 5;
    o.Affinity = SpectralAffinity::DistanceVariation;
    o.SampleFraction = 0.1; // enough samples on the small meshes (1% would be a handful)
    Labels labels;
    ASSERT_TRUE(ComputeGlobalSegmentation(a.Rest, a.Poses, a.Faces, o, labels).IsOk());
    EXPECT_EQ(CountSegments(labels), c.Parts);
    const double ari = AdjustedRandIndex(labels, a.TruePartId);
    SkinningErrorResult e;
    ASSERT_TRUE(ComputeSkinningError(a.Rest, a.Poses, labels, {}, e).IsOk());
    std::printf("%s, %d parts: ARI %.4f, E_RMS %.3g\n", Name(c.Method), c.Parts, ari, e.ERMS);
    EXPECT_GT(ari, c.MinimumARI) << Name(c.Method) << " " << c.Parts;
    if (c.MinimumARI > 0.999)
    {
      EXPECT_LT(e.ERMS, 1e-6) << Name(c.Method) << " " << c.Parts;
    }
  }
}

TEST(GlobalSegmentation, BottomUpIsExactOnRigidParts)
{
  const SyntheticAnimation a = MakeAnimation(SyntheticShape::Quadruped, 10);
  GlobalSegmentationOptions o;
  o.Method = GlobalSegmentationMethod::BottomUp;
  o.NumberOfSegments = 10;
  Labels labels;
  ASSERT_TRUE(ComputeGlobalSegmentation(a.Rest, a.Poses, a.Faces, o, labels).IsOk());
  EXPECT_EQ(CountSegments(labels), 10);
  EXPECT_EQ(CountDisconnectedSegments(static_cast<int>(a.Rest.rows()), a.Faces, labels), 0);
  EXPECT_GT(AdjustedRandIndex(labels, a.TruePartId), 0.99);
}

TEST(GlobalSegmentation, ConnectedGivesConnectedSegmentsWithTheExactCount)
{
  const SyntheticAnimation a = MakeAnimation(SyntheticShape::Quadruped, 10);
  const int n = static_cast<int>(a.Rest.rows());
  for (auto method : { GlobalSegmentationMethod::KMeans, GlobalSegmentationMethod::Spectral,
         GlobalSegmentationMethod::BottomUp })
  {
    for (int target : { 3, 7, 12, 20 })
    {
      GlobalSegmentationOptions o;
      o.Method = method;
      o.NumberOfSegments = target;
      o.Connected = true;
      Labels labels;
      ASSERT_TRUE(ComputeGlobalSegmentation(a.Rest, a.Poses, a.Faces, o, labels).IsOk());
      EXPECT_EQ(CountSegments(labels), target) << Name(method);
      EXPECT_EQ(CountDisconnectedSegments(n, a.Faces, labels), 0) << Name(method);
      // Compact labels: every id has vertices.
      std::vector<int> size(target, 0);
      for (int v = 0; v < n; ++v)
      {
        ++size[labels[v]];
      }
      EXPECT_EQ(std::count(size.begin(), size.end(), 0), 0);
    }
  }
  // The option on its own: a segmentation with two far-apart pieces in one id is split and the
  // smallest pieces are merged back to the target count.
  Labels stripes(n);
  for (int v = 0; v < n; ++v)
  {
    stripes[v] = static_cast<int>(std::floor(a.Rest(v, 0) * 2.0)) & 1; // alternating slabs
  }
  Labels connected = stripes;
  ASSERT_TRUE(MakeSegmentsConnected(a.Rest, a.Poses, a.Faces, 4, 0, connected).IsOk());
  EXPECT_GT(CountDisconnectedSegments(n, a.Faces, stripes), 0);
  EXPECT_EQ(CountDisconnectedSegments(n, a.Faces, connected), 0);
  EXPECT_EQ(CountSegments(connected), 4);
}

TEST(GlobalSegmentation, KMeansClustersSeparatedPoints)
{
  // Three well separated blobs of 2-D points: k-means finds them from any seeding.
  Eigen::MatrixXd x(30, 2);
  for (int i = 0; i < 30; ++i)
  {
    const int blob = i % 3;
    x(i, 0) = 10.0 * blob + 0.01 * (i / 3);
    x(i, 1) = -5.0 * blob + 0.02 * (i % 7);
  }
  Labels truth(30);
  for (int i = 0; i < 30; ++i)
  {
    truth[i] = i % 3;
  }
  for (bool plusPlus : { false, true })
  {
    Labels labels;
    double inertia = 0.0;
    int iterations = 0;
    double best = 1e300;
    Labels bestLabels;
    for (std::uint32_t seed = 1; seed <= 5; ++seed)
    {
      ASSERT_TRUE(KMeansClustering(x, 3, seed, 100, plusPlus, 1, labels, &inertia, &iterations).IsOk());
      EXPECT_EQ(CountSegments(labels), 3);
      if (inertia < best)
      {
        best = inertia;
        bestLabels = labels;
      }
    }
    EXPECT_NEAR(AdjustedRandIndex(bestLabels, truth), 1.0, 1e-12);
  }
  Labels labels;
  EXPECT_FALSE(KMeansClustering(x, 0, 1, 10, false, 1, labels).IsOk());
  EXPECT_FALSE(KMeansClustering(x, 31, 1, 10, false, 1, labels).IsOk());
}

TEST(GlobalSegmentation, RejectsBadInput)
{
  const SyntheticAnimation a = MakeAnimation(SyntheticShape::Chain, 3, 4);
  Labels labels;
  GlobalSegmentationOptions o;
  o.NumberOfSegments = 0;
  EXPECT_FALSE(ComputeGlobalSegmentation(a.Rest, a.Poses, a.Faces, o, labels).IsOk());
  o.NumberOfSegments = static_cast<int>(a.Rest.rows()) + 1;
  EXPECT_FALSE(ComputeGlobalSegmentation(a.Rest, a.Poses, a.Faces, o, labels).IsOk());
  o.NumberOfSegments = 3;
  o.MaxIterations = 0;
  EXPECT_FALSE(ComputeGlobalSegmentation(a.Rest, a.Poses, a.Faces, o, labels).IsOk());
  o.MaxIterations = 10;
  o.Method = GlobalSegmentationMethod::BottomUp;
  EXPECT_FALSE(ComputeGlobalSegmentation(a.Rest, a.Poses, Triangles(), o, labels).IsOk());
  PoseList bad = a.Poses;
  bad[1] = Points(bad[1].topRows(5)); // a copy: assigning a block of itself aliases
  const Status s = ComputeGlobalSegmentation(a.Rest, bad, a.Faces, o, labels);
  ASSERT_FALSE(s.IsOk());
  EXPECT_NE(s.Message().find("frame 1"), std::string::npos) << s.Message();
  Triangles wrong = a.Faces;
  wrong(0, 0) = -1;
  EXPECT_FALSE(ComputeGlobalSegmentation(a.Rest, a.Poses, wrong, o, labels).IsOk());
  // Two separate pieces cannot be merged into one connected segment.
  const int n = static_cast<int>(a.Rest.rows());
  Points rest2(2 * n, 3);
  rest2 << a.Rest, a.Rest.rowwise() + Eigen::RowVector3d(100, 0, 0);
  PoseList frames2;
  for (const Points& p : a.Poses)
  {
    Points q(2 * n, 3);
    q << p, p.rowwise() + Eigen::RowVector3d(100, 0, 0);
    frames2.push_back(q);
  }
  Triangles faces2(2 * a.Faces.rows(), 3);
  faces2 << a.Faces, a.Faces.array() + n;
  o.NumberOfSegments = 1;
  EXPECT_FALSE(ComputeGlobalSegmentation(rest2, frames2, faces2, o, labels).IsOk());
  o.Method = GlobalSegmentationMethod::KMeans;
  o.Connected = true;
  EXPECT_FALSE(ComputeGlobalSegmentation(rest2, frames2, faces2, o, labels).IsOk());
  o.NumberOfSegments = 2;
  ASSERT_TRUE(ComputeGlobalSegmentation(rest2, frames2, faces2, o, labels).IsOk());
  EXPECT_EQ(CountSegments(labels), 2);
}

TEST(GlobalSegmentation, DeterministicForAnyThreadCount)
{
  const SyntheticAnimation a = MakeAnimation(SyntheticShape::Quadruped, 10);
  for (auto method : { GlobalSegmentationMethod::KMeans, GlobalSegmentationMethod::Spectral,
         GlobalSegmentationMethod::BottomUp })
  {
    GlobalSegmentationOptions o;
    o.Method = method;
    o.NumberOfSegments = 8;
    o.Connected = true;
    Labels one, two;
    o.NumberOfThreads = 1;
    ASSERT_TRUE(ComputeGlobalSegmentation(a.Rest, a.Poses, a.Faces, o, one).IsOk());
    o.NumberOfThreads = 2;
    ASSERT_TRUE(ComputeGlobalSegmentation(a.Rest, a.Poses, a.Faces, o, two).IsOk());
    EXPECT_TRUE(one == two) << Name(method);
    // Same seed, same result; another seed may differ but is still valid.
    o.Seed = 7;
    ASSERT_TRUE(ComputeGlobalSegmentation(a.Rest, a.Poses, a.Faces, o, two).IsOk());
    EXPECT_EQ(CountSegments(two), 8);
  }
}


// The reference figures (scale-free E_RMS, rigid assignment + affine fit, k-means on vertex
// trajectories) were measured independently: horse-gallop 21.4 / 11.5 / 7.3 at 10 / 18 / 30
// segments. They are matched by the best-inertia solution of 10 k-means++ runs (the common
// library default); single uniformly seeded runs spread widely (18.5-21.9 at 10, 11.4-16.5 at 18
// over seeds 1-6).
TEST(GlobalSegmentation, HorseKMeansReferenceFigures)
{
  Points rest;
  Triangles faces;
  PoseList frames;
  if (!animseg_test::ReadHorseGallop(rest, faces, frames))
  {
    GTEST_SKIP() << "horse-gallop absent from the shared data folder";
  }
  ASSERT_EQ(rest.rows(), 8431);
  const std::pair<int, double> references[] = { { 10, 21.4 }, { 18, 11.5 } };
  for (const auto& reference : references)
  {
    GlobalSegmentationOptions o;
    o.NumberOfSegments = reference.first;
    o.KMeansPlusPlus = true;
    o.Restarts = 10;
    Labels labels;
    ASSERT_TRUE(ComputeGlobalSegmentation(rest, frames, faces, o, labels).IsOk());
    SkinningErrorResult e;
    ASSERT_TRUE(ComputeSkinningError(rest, frames, labels, {}, e).IsOk());
    std::printf("horse k-means %d segments: scale-free E_RMS %.3f (reference %.1f), raw %.3f\n",
      reference.first, e.ScaleFreeERMS, reference.second, e.ERMS);
    EXPECT_NEAR(e.ScaleFreeERMS, reference.second, 0.1 * reference.second);
  }
}
} // namespace
