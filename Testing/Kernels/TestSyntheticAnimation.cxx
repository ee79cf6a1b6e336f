#include "animseg/MeshTopology.h"
#include "animseg/SyntheticAnimation.h"

#include "KernelTestUtilities.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

using namespace animseg;

namespace
{
/// Checks that the triangles form one closed, manifold, consistently oriented, outward-facing
/// genus-0 surface without degenerate triangles or unused vertices; returns "" or the fault.
std::string CheckWatertight(const Points& points, const Triangles& faces)
{
  const int nv = static_cast<int>(points.rows());
  const int nf = static_cast<int>(faces.rows());
  std::map<std::pair<int, int>, int> directed;
  std::vector<char> used(nv, 0);
  for (int f = 0; f < nf; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = faces(f, c), b = faces(f, (c + 1) % 3);
      if (a < 0 || a >= nv || b < 0 || b >= nv)
      {
        return "index out of range in triangle " + std::to_string(f);
      }
      if (a == b)
      {
        return "repeated vertex in triangle " + std::to_string(f);
      }
      used[a] = 1;
      if (++directed[{ a, b }] != 1)
      {
        return "directed edge used twice (inconsistent orientation or non-manifold) in triangle " +
          std::to_string(f);
      }
    }
  }
  for (const auto& entry : directed)
  {
    if (directed.count({ entry.first.second, entry.first.first }) != 1)
    {
      return "boundary edge " + std::to_string(entry.first.first) + "-" +
        std::to_string(entry.first.second);
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    if (!used[v])
    {
      return "unused vertex " + std::to_string(v);
    }
  }
  const int edges = static_cast<int>(directed.size()) / 2;
  if (nv - edges + nf != 2)
  {
    return "Euler characteristic " + std::to_string(nv - edges + nf) + " != 2";
  }
  const VertexAdjacency adjacency = BuildVertexAdjacency(nv, faces);
  Labels components;
  if (ConnectedComponents(adjacency, components) != 1)
  {
    return "more than one connected component";
  }
  const Eigen::VectorXd areas = TriangleAreas(points, faces);
  if (areas.minCoeff() <= 1e-8 * areas.maxCoeff())
  {
    return "near-degenerate triangle, area " + std::to_string(areas.minCoeff());
  }
  // Outward orientation: positive enclosed volume.
  double volume = 0.0;
  for (int f = 0; f < nf; ++f)
  {
    const Eigen::Vector3d a = points.row(faces(f, 0)), b = points.row(faces(f, 1)),
                          c = points.row(faces(f, 2));
    volume += a.dot(b.cross(c)) / 6.0;
  }
  if (volume <= 0.0)
  {
    return "non-positive enclosed volume " + std::to_string(volume);
  }
  return "";
}

SyntheticAnimationParameters Params(SyntheticShape shape, int parts, int resolution, int poses = 4)
{
  SyntheticAnimationParameters p;
  p.Shape = shape;
  p.NumberOfParts = parts;
  p.Resolution = resolution;
  p.NumberOfPoses = poses;
  return p;
}

bool BitIdentical(const Points& a, const Points& b)
{
  return a.rows() == b.rows() &&
    std::equal(a.data(), a.data() + a.size(), b.data());
}
} // namespace

TEST(SyntheticAnimation, DefaultQuadrupedIsWatertightWithAllParts)
{
  SyntheticAnimation anim;
  const SyntheticAnimationParameters p;
  ASSERT_TRUE(GenerateSyntheticAnimation(p, anim));
  const int nv = static_cast<int>(anim.Rest.rows());
  EXPECT_GT(nv, 2000);
  EXPECT_LT(nv, 6000);
  EXPECT_EQ(anim.Faces.rows(), 2 * nv - 4); // closed genus-0 triangle surface
  EXPECT_EQ(CheckWatertight(anim.Rest, anim.Faces), "");
  ASSERT_EQ(anim.Poses.size(), 24u);
  ASSERT_EQ(anim.Times.size(), 24u);
  for (int f = 0; f < 24; ++f)
  {
    EXPECT_EQ(anim.Poses[f].rows(), nv);
    EXPECT_EQ(anim.Times[f], f);
    EXPECT_TRUE(anim.Poses[f].allFinite());
    const Eigen::VectorXd areas = TriangleAreas(anim.Poses[f], anim.Faces);
    EXPECT_GT(areas.minCoeff(), 0.0) << "frame " << f;
  }
  EXPECT_EQ(anim.TruePartId.minCoeff(), 0);
  EXPECT_EQ(anim.TruePartId.maxCoeff(), 9);
  EXPECT_EQ(anim.Skeleton.Parent.size(), 10u);
  EXPECT_EQ(anim.Skeleton.PartNames[0], "torso");
  EXPECT_EQ(anim.Skeleton.PartNames[1], "head");
  EXPECT_EQ(anim.Skeleton.PartNames[2], "hind_left_upper");
  EXPECT_EQ(anim.Skeleton.PartNames[9], "front_right_lower");
}

TEST(SyntheticAnimation, EveryShapePartCountAndResolutionIsWatertight)
{
  std::vector<SyntheticAnimationParameters> cases;
  for (int parts : { 6, 7, 9, 10, 12, 15, 16, 20, 24 })
  {
    for (int resolution : { 6, 7, 16 })
    {
      cases.push_back(Params(SyntheticShape::Quadruped, parts, resolution, 2));
    }
  }
  for (int parts : { 2, 3, 10, 64 })
  {
    for (int resolution : { 6, 7, 16 })
    {
      cases.push_back(Params(SyntheticShape::Chain, parts, resolution, 2));
    }
  }
  SyntheticAnimationParameters wide = Params(SyntheticShape::Quadruped, 16, 9, 2);
  wide.BlendWidth = 0.45;
  cases.push_back(wide);
  wide.BlendWidth = 0.0;
  cases.push_back(wide);
  for (const SyntheticAnimationParameters& p : cases)
  {
    SCOPED_TRACE("shape " + std::to_string(static_cast<int>(p.Shape)) + " parts " +
      std::to_string(p.NumberOfParts) + " resolution " + std::to_string(p.Resolution) +
      " blend " + std::to_string(p.BlendWidth));
    SyntheticAnimation anim;
    ASSERT_TRUE(GenerateSyntheticAnimation(p, anim));
    EXPECT_EQ(CheckWatertight(anim.Rest, anim.Faces), "");
    EXPECT_EQ(CheckWatertight(anim.Poses[1], anim.Faces).find("unused"), std::string::npos);
    // Parts: ids 0..P-1, each one connected piece of the surface.
    const int nv = static_cast<int>(anim.Rest.rows());
    const VertexAdjacency adjacency = BuildVertexAdjacency(nv, anim.Faces);
    Labels pieces;
    const Labels& part = anim.TruePartId;
    const int count = ConnectedComponents(
      adjacency, [&part](int u, int v) { return part[u] == part[v]; }, pieces);
    std::set<int> ids(part.data(), part.data() + nv);
    EXPECT_EQ(static_cast<int>(ids.size()), p.NumberOfParts);
    EXPECT_EQ(*ids.begin(), 0);
    EXPECT_EQ(*ids.rbegin(), p.NumberOfParts - 1);
    EXPECT_EQ(count, p.NumberOfParts) << "a part is split into several pieces";
    // Tree: parents precede their children.
    for (int q = 0; q < p.NumberOfParts; ++q)
    {
      EXPECT_LT(anim.Skeleton.Parent[q], q);
      EXPECT_GE(anim.Skeleton.Parent[q], q == 0 ? -1 : 0);
    }
    // Blend weights: 0 outside joints, never more than one half, partner is a tree neighbour.
    for (int v = 0; v < nv; ++v)
    {
      const double w = anim.BlendWeight[v];
      ASSERT_GE(w, 0.0);
      ASSERT_LE(w, 0.5);
      if (w > 0.0)
      {
        const int a = part[v], b = anim.BlendPartId[v];
        ASSERT_TRUE(anim.Skeleton.Parent[a] == b || anim.Skeleton.Parent[b] == a)
          << "vertex " << v << " blends non-adjacent parts " << a << ", " << b;
      }
      else
      {
        ASSERT_EQ(anim.BlendPartId[v], -1);
      }
    }
    if (p.BlendWidth == 0.0)
    {
      EXPECT_EQ(anim.BlendWeight.maxCoeff(), 0.0);
    }
    else
    {
      EXPECT_GT(anim.BlendWeight.maxCoeff(), 0.0);
    }
  }
}

TEST(SyntheticAnimation, ResolutionScalesTheVertexCount)
{
  int previous = 0;
  for (int resolution : { 8, 16, 32, 64 })
  {
    SyntheticAnimation anim;
    ASSERT_TRUE(GenerateSyntheticRig(Params(SyntheticShape::Quadruped, 10, resolution), anim));
    const int nv = static_cast<int>(anim.Rest.rows());
    EXPECT_GT(nv, 3 * previous) << "resolution " << resolution;
    EXPECT_TRUE(anim.Poses.empty());
    previous = nv;
  }
}

TEST(SyntheticAnimation, VerticesOutsideBlendZonesMoveRigidly)
{
  for (SyntheticShape shape : { SyntheticShape::Quadruped, SyntheticShape::Chain })
  {
    SyntheticAnimation anim;
    ASSERT_TRUE(GenerateSyntheticAnimation(Params(shape, 10, 12, 6), anim));
    const int nv = static_cast<int>(anim.Rest.rows());
    // Up to 40 rigid vertices of each part, spread over its vertices.
    std::vector<std::vector<int>> members(10);
    for (int v = 0; v < nv; ++v)
    {
      if (anim.BlendWeight[v] == 0.0)
      {
        members[anim.TruePartId[v]].push_back(v);
      }
    }
    for (int f = 0; f < 6; ++f)
    {
      PartTransforms transforms;
      ASSERT_TRUE(ComputeSyntheticPartTransforms(anim, f, transforms));
      for (int q = 0; q < 10; ++q)
      {
        ASSERT_GE(members[q].size(), 10u) << "part " << q;
        const int step = std::max<int>(1, static_cast<int>(members[q].size()) / 40);
        std::vector<int> sample;
        for (size_t i = 0; i < members[q].size(); i += step)
        {
          sample.push_back(members[q][i]);
        }
        for (size_t i = 0; i < sample.size(); ++i)
        {
          for (size_t j = i + 1; j < sample.size(); ++j)
          {
            const double rest = (anim.Rest.row(sample[i]) - anim.Rest.row(sample[j])).norm();
            const double pose =
              (anim.Poses[f].row(sample[i]) - anim.Poses[f].row(sample[j])).norm();
            ASSERT_NEAR(pose, rest, 1e-12 * (1.0 + rest)) << "part " << q << " frame " << f;
          }
        }
        // The vertices follow the part's ground-truth transform.
        const Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> t(
          transforms.row(q).data());
        EXPECT_NEAR(t.leftCols<3>().determinant(), 1.0, 1e-12);
        for (int v : sample)
        {
          const Eigen::Vector3d expected =
            t.leftCols<3>() * anim.Rest.row(v).transpose() + t.col(3);
          ASSERT_LT((expected - anim.Poses[f].row(v).transpose()).norm(), 1e-12);
        }
      }
    }
    // Blended vertices really blend: they lie between the two parts' motions, not on either.
    int blended = 0;
    PartTransforms transforms;
    ASSERT_TRUE(ComputeSyntheticPartTransforms(anim, 3, transforms));
    for (int v = 0; v < nv; ++v)
    {
      const double w = anim.BlendWeight[v];
      if (w < 0.2)
      {
        continue;
      }
      const Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> ta(
        transforms.row(anim.TruePartId[v]).data());
      const Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> tb(
        transforms.row(anim.BlendPartId[v]).data());
      const Eigen::Vector3d x = anim.Rest.row(v).transpose();
      const Eigen::Vector3d a = ta.leftCols<3>() * x + ta.col(3);
      const Eigen::Vector3d b = tb.leftCols<3>() * x + tb.col(3);
      const Eigen::Vector3d expected = (1.0 - w) * a + w * b;
      ASSERT_LT((expected - anim.Poses[3].row(v).transpose()).norm(), 1e-12);
      ++blended;
    }
    EXPECT_GT(blended, 0);
  }
}

TEST(SyntheticAnimation, JointsBendDifferentlyWithinFortyFiveDegrees)
{
  SyntheticAnimation anim;
  ASSERT_TRUE(GenerateSyntheticAnimation(Params(SyntheticShape::Quadruped, 16, 8, 24), anim));
  const SyntheticSkeleton& sk = anim.Skeleton;
  const double maxAngle = 45.0 * 3.14159265358979323846 / 180.0;
  double largest = 0.0;
  for (int q = 1; q < 16; ++q)
  {
    const double sum = sk.Curves(q, 0) + sk.Curves(q, 2) + sk.Curves(q, 4);
    EXPECT_LE(sum, maxAngle + 1e-12);
    largest = std::max(largest, sum);
    for (int r = 1; r < q; ++r)
    {
      EXPECT_NE(sk.Curves(q, 1), sk.Curves(r, 1)) << "joints " << q << " and " << r;
    }
  }
  EXPECT_GT(largest, 15.0 * 3.14159265358979323846 / 180.0);
  // Relative rotation of each part to its parent over the frames: bends, and not all alike.
  std::vector<double> maxRelative(16, 0.0);
  for (int f = 0; f < 24; ++f)
  {
    PartTransforms t;
    ASSERT_TRUE(ComputeSyntheticPartTransforms(anim, f, t));
    for (int q = 1; q < 16; ++q)
    {
      const Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> child(t.row(q).data());
      const Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> parent(
        t.row(sk.Parent[q]).data());
      const Eigen::Matrix3d relative =
        parent.leftCols<3>().transpose() * child.leftCols<3>();
      const double angle = Eigen::AngleAxisd(relative).angle();
      EXPECT_LE(angle, 1.2 * maxAngle); // two axes compose to a little more than one
      maxRelative[q] = std::max(maxRelative[q], angle);
    }
  }
  for (int q = 1; q < 16; ++q)
  {
    EXPECT_GT(maxRelative[q], 5.0 * 3.14159265358979323846 / 180.0) << "joint " << q;
  }
}

TEST(SyntheticAnimation, DeterministicForSeedAndThreadCount)
{
  SyntheticAnimationParameters p = Params(SyntheticShape::Quadruped, 12, 10, 5);
  p.NoiseAmplitude = 0.05;
  p.Seed = 7;
  SyntheticAnimation a, b, c, d;
  ASSERT_TRUE(GenerateSyntheticAnimation(p, a, 1));
  ASSERT_TRUE(GenerateSyntheticAnimation(p, b, 2));
  ASSERT_TRUE(GenerateSyntheticAnimation(p, c, 1));
  EXPECT_TRUE(BitIdentical(a.Rest, b.Rest));
  EXPECT_TRUE(a.Faces == b.Faces);
  EXPECT_TRUE(a.TruePartId == b.TruePartId);
  for (int f = 0; f < 5; ++f)
  {
    EXPECT_TRUE(BitIdentical(a.Poses[f], b.Poses[f])) << "frame " << f;
    EXPECT_TRUE(BitIdentical(a.Poses[f], c.Poses[f])) << "frame " << f;
  }
  // One frame on its own equals the same frame of the whole animation.
  SyntheticAnimation rig;
  ASSERT_TRUE(GenerateSyntheticRig(p, rig));
  Points frame;
  ASSERT_TRUE(GenerateSyntheticFrame(rig, 3, frame, 2));
  EXPECT_TRUE(BitIdentical(frame, a.Poses[3]));
  // Another seed: same mesh, other motion.
  p.Seed = 8;
  ASSERT_TRUE(GenerateSyntheticAnimation(p, d, 1));
  EXPECT_TRUE(BitIdentical(a.Rest, d.Rest));
  EXPECT_FALSE(BitIdentical(a.Poses[2], d.Poses[2]));
}

TEST(SyntheticAnimation, NoiseIsBoundedPerFrameAndSeeded)
{
  SyntheticAnimationParameters p = Params(SyntheticShape::Chain, 4, 8, 3);
  SyntheticAnimation clean, noisy;
  ASSERT_TRUE(GenerateSyntheticAnimation(p, clean));
  p.NoiseAmplitude = 0.1;
  ASSERT_TRUE(GenerateSyntheticAnimation(p, noisy));
  for (int f = 0; f < 3; ++f)
  {
    const Eigen::VectorXd offset = (noisy.Poses[f] - clean.Poses[f]).rowwise().norm();
    EXPECT_GT(offset.minCoeff(), 0.0);
    EXPECT_LE(offset.maxCoeff(), 0.1 * 0.5 * std::sqrt(3.0) + 1e-12);
    EXPECT_GT(offset.mean(), 0.1 * 0.5 * 0.3);
  }
  // Different noise in different frames.
  const Eigen::MatrixXd n0 = noisy.Poses[0] - clean.Poses[0];
  const Eigen::MatrixXd n1 = noisy.Poses[1] - clean.Poses[1];
  EXPECT_GT((n0 - n1).norm(), 0.0);
}

TEST(SyntheticAnimation, RejectsBadParameters)
{
  auto expectError = [](SyntheticAnimationParameters p, const std::string& word) {
    SyntheticAnimation anim;
    const Status status = GenerateSyntheticAnimation(p, anim);
    EXPECT_FALSE(status.IsOk()) << word;
    EXPECT_NE(status.Message().find(word), std::string::npos) << status.Message();
  };
  SyntheticAnimationParameters p;
  p.NumberOfParts = 5;
  expectError(p, "NumberOfParts");
  p.NumberOfParts = 25;
  expectError(p, "NumberOfParts");
  p = SyntheticAnimationParameters();
  p.Shape = SyntheticShape::Chain;
  p.NumberOfParts = 1;
  expectError(p, "NumberOfParts");
  p.NumberOfParts = 65;
  expectError(p, "NumberOfParts");
  p = SyntheticAnimationParameters();
  p.NumberOfPoses = 0;
  expectError(p, "NumberOfPoses");
  p = SyntheticAnimationParameters();
  p.Resolution = 5;
  expectError(p, "Resolution");
  p.Resolution = 1025;
  expectError(p, "Resolution");
  p = SyntheticAnimationParameters();
  p.NoiseAmplitude = -0.1;
  expectError(p, "NoiseAmplitude");
  p.NoiseAmplitude = std::nan("");
  expectError(p, "NoiseAmplitude");
  p = SyntheticAnimationParameters();
  p.BlendWidth = 0.5;
  expectError(p, "BlendWidth");
  p.BlendWidth = -1.0;
  expectError(p, "BlendWidth");
  p = SyntheticAnimationParameters();
  p.Shape = static_cast<SyntheticShape>(7);
  expectError(p, "shape");
  // A chain may have as few as 2 parts.
  p = SyntheticAnimationParameters();
  p.Shape = SyntheticShape::Chain;
  p.NumberOfParts = 2;
  SyntheticAnimation anim;
  EXPECT_TRUE(GenerateSyntheticAnimation(p, anim));
  // Frames out of range, and a rig that was never generated.
  Points pose;
  EXPECT_NE(GenerateSyntheticFrame(anim, 24, pose).Message().find("frame 24"), std::string::npos);
  EXPECT_FALSE(GenerateSyntheticFrame(anim, -1, pose).IsOk());
  SyntheticAnimation empty;
  EXPECT_FALSE(GenerateSyntheticFrame(empty, 0, pose).IsOk());
  PartTransforms transforms;
  EXPECT_FALSE(ComputeSyntheticPartTransforms(empty, 0, transforms).IsOk());
}

TEST(SyntheticAnimation, ResolutionForAVertexCountIsTheNearest)
{
  auto vertexCount = [](SyntheticAnimationParameters p, int resolution) {
    p.Resolution = resolution;
    SyntheticAnimation rig;
    EXPECT_TRUE(GenerateSyntheticRig(p, rig));
    return static_cast<std::int64_t>(rig.Rest.rows());
  };
  struct Case
  {
    SyntheticShape Shape;
    int Parts;
    std::int64_t Target;
  };
  for (const Case& c : { Case{ SyntheticShape::Quadruped, 10, 2978 },
         Case{ SyntheticShape::Quadruped, 10, 20000 }, Case{ SyntheticShape::Quadruped, 24, 50000 },
         Case{ SyntheticShape::Quadruped, 6, 770 }, Case{ SyntheticShape::Chain, 10, 3000 },
         Case{ SyntheticShape::Chain, 2, 40000 }, Case{ SyntheticShape::Chain, 64, 100000 } })
  {
    SCOPED_TRACE(std::to_string(c.Parts) + " parts, target " + std::to_string(c.Target));
    SyntheticAnimationParameters p = Params(c.Shape, c.Parts, 16);
    int resolution = -1;
    ASSERT_TRUE(SyntheticResolutionForVertexCount(p, c.Target, resolution));
    const bool quadruped = c.Shape == SyntheticShape::Quadruped;
    EXPECT_TRUE(quadruped ? resolution % 4 == 0 && resolution >= 8 : resolution >= 6);
    const std::int64_t gap = std::llabs(vertexCount(p, resolution) - c.Target);
    // No resolution is nearer (the counts grow with the resolution: checking up to where they
    // pass twice the target covers all).
    for (int r = quadruped ? 8 : 6; r <= 1024; r += quadruped ? 4 : 1)
    {
      const std::int64_t count = vertexCount(p, r);
      EXPECT_GE(std::llabs(count - c.Target), gap) << "resolution " << r << " is nearer";
      if (count > 2 * c.Target)
      {
        break;
      }
    }
  }
  // The default quadruped's own count gives its own resolution.
  int resolution = 0;
  ASSERT_TRUE(SyntheticResolutionForVertexCount(SyntheticAnimationParameters(), 2978, resolution));
  EXPECT_EQ(resolution, 16);

  // Out of reach, and bad parameters.
  Status status = SyntheticResolutionForVertexCount(SyntheticAnimationParameters(), 500, resolution);
  EXPECT_NE(status.Message().find("below the smallest quadruped with 10 parts (738 vertices"),
    std::string::npos)
    << status.Message();
  status = SyntheticResolutionForVertexCount(SyntheticAnimationParameters(), 0, resolution);
  EXPECT_FALSE(status.IsOk());
  status = SyntheticResolutionForVertexCount(SyntheticAnimationParameters(), 100000000, resolution);
  EXPECT_NE(status.Message().find("beyond the largest quadruped with 10 parts (about 12"),
    std::string::npos)
    << status.Message();
  SyntheticAnimationParameters bad;
  bad.NumberOfParts = 30;
  status = SyntheticResolutionForVertexCount(bad, 5000, resolution);
  EXPECT_NE(status.Message().find("NumberOfParts 30"), std::string::npos) << status.Message();
}
