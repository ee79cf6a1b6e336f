#include "animseg/OverSegmentation.h"

#include "KernelTestUtilities.h"

#include <algorithm>
#include <map>
#include <random>

using namespace animseg;

namespace
{
/// Spatially coherent labels like a per-pose clustering: bands along a random direction with
/// random offsets, plus a few random flips (so clusters are not always connected).
std::vector<Labels> RandomLabelings(const Points& points, int poses, int clusters, unsigned seed,
  double flipProbability = 0.0)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Labels> out;
  const double extent = points.cwiseAbs().maxCoeff() + 1.0;
  for (int p = 0; p < poses; ++p)
  {
    const double angle = 6.283185307179586 * u(rng);
    const double dx = std::cos(angle), dy = std::sin(angle), offset = u(rng);
    const double width = 2.0 * extent / clusters;
    Labels labels(points.rows());
    for (int v = 0; v < points.rows(); ++v)
    {
      const double t = points(v, 0) * dx + points(v, 1) * dy + extent;
      labels[v] = std::max(0, static_cast<int>(std::floor(t / width + offset)));
      if (flipProbability > 0.0 && u(rng) < flipProbability)
      {
        labels[v] = static_cast<int>(rng() % static_cast<unsigned>(clusters));
      }
    }
    out.push_back(labels);
  }
  return out;
}

/// Brute force from the definition: BFS over mesh edges whose ends have equal label vectors.
Labels BruteForce(const Triangles& triangles, int n, const std::vector<Labels>& labelings)
{
  std::vector<std::vector<int>> nbr(static_cast<size_t>(n));
  for (int f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = triangles(f, c), b = triangles(f, (c + 1) % 3);
      nbr[static_cast<size_t>(a)].push_back(b);
      nbr[static_cast<size_t>(b)].push_back(a);
    }
  }
  auto same = [&](int a, int b) {
    for (const Labels& l : labelings)
    {
      if (l[a] != l[b])
      {
        return false;
      }
    }
    return true;
  };
  Labels out = Labels::Constant(n, -1);
  int count = 0;
  for (int s = 0; s < n; ++s)
  {
    if (out[s] >= 0)
    {
      continue;
    }
    std::vector<int> queue{ s };
    out[s] = count;
    for (size_t i = 0; i < queue.size(); ++i)
    {
      for (int w : nbr[static_cast<size_t>(queue[i])])
      {
        if (out[w] < 0 && same(queue[i], w))
        {
          out[w] = count;
          queue.push_back(w);
        }
      }
    }
    ++count;
  }
  return out;
}

struct Mesh
{
  Points P;
  Triangles F;
  VertexAdjacency A;
};

Mesh MakeMesh(int nx, int ny)
{
  Mesh m;
  animseg_test::MakeGrid(nx, ny, m.P, m.F);
  m.A = BuildVertexAdjacency(static_cast<int>(m.P.rows()), m.F);
  return m;
}
} // namespace

TEST(OverSegmentation, MatchesBruteForceOnRandomLabelings)
{
  const Mesh m = MakeMesh(23, 17);
  const int n = static_cast<int>(m.P.rows());
  for (unsigned seed = 1; seed <= 12; ++seed)
  {
    const auto labelings = RandomLabelings(m.P, 1 + static_cast<int>(seed % 6), 4, seed, seed % 3 ? 0.02 : 0.0);
    Labels segments;
    int count = 0;
    ASSERT_TRUE(ComputeOverSegmentation(m.A, labelings, segments, count, 1));
    const Labels expected = BruteForce(m.F, n, labelings);
    EXPECT_EQ(count, expected.maxCoeff() + 1);
    EXPECT_TRUE((segments.array() == expected.array()).all()) << "seed " << seed;
  }
}

TEST(OverSegmentation, KnownAnswerTwoPosesCrossing)
{
  // 4x4 grid: pose 0 splits left/right, pose 1 splits bottom/top: four quadrants.
  const Mesh m = MakeMesh(4, 4);
  Labels a(16), b(16);
  for (int v = 0; v < 16; ++v)
  {
    a[v] = (v % 4) < 2 ? 0 : 1;
    b[v] = (v / 4) < 2 ? 7 : 3;
  }
  Labels segments;
  int count = 0;
  ASSERT_TRUE(ComputeOverSegmentation(m.A, { a, b }, segments, count));
  EXPECT_EQ(count, 4);
  EXPECT_EQ(segments[0], 0);  // bottom-left, smallest vertex 0
  EXPECT_EQ(segments[2], 1);  // bottom-right, smallest vertex 2
  EXPECT_EQ(segments[8], 2);  // top-left
  EXPECT_EQ(segments[15], 3); // top-right
}

TEST(OverSegmentation, SameClusterLabelInDisconnectedPlacesGivesSeparateSegments)
{
  // Label 0 on the two ends of a strip, 1 in the middle: three segments, not two.
  const Mesh m = MakeMesh(6, 2);
  Labels l(12);
  for (int v = 0; v < 12; ++v)
  {
    const int x = v % 6;
    l[v] = (x == 2 || x == 3) ? 1 : 0;
  }
  Labels segments;
  int count = 0;
  ASSERT_TRUE(ComputeOverSegmentation(m.A, { l }, segments, count));
  EXPECT_EQ(count, 3);
}

TEST(OverSegmentation, IndependentOfPoseOrderAndThreads)
{
  const Mesh m = MakeMesh(200, 150); // > 50000 edges: the parallel path runs
  auto labelings = RandomLabelings(m.P, 9, 6, 77, 0.001);
  Labels s1, s2, s3;
  int c1 = 0, c2 = 0, c3 = 0;
  ASSERT_TRUE(ComputeOverSegmentation(m.A, labelings, s1, c1, 1));
  ASSERT_TRUE(ComputeOverSegmentation(m.A, labelings, s2, c2, 2));
  std::reverse(labelings.begin(), labelings.end());
  std::swap(labelings[1], labelings[5]);
  ASSERT_TRUE(ComputeOverSegmentation(m.A, labelings, s3, c3, 2));
  EXPECT_EQ(c1, c2);
  EXPECT_EQ(c1, c3);
  EXPECT_TRUE((s1.array() == s2.array()).all());
  EXPECT_TRUE((s1.array() == s3.array()).all());
}

TEST(OverSegmentation, RealTimeBuilderEqualsOfflineAfterEveryPose)
{
  const Mesh m = MakeMesh(31, 19);
  const auto labelings = RandomLabelings(m.P, 10, 5, 5, 0.01);
  OverSegmentationBuilder builder(m.A);
  EXPECT_EQ(builder.NumberOfSegments(), 1); // no pose yet: the mesh's one component
  for (size_t p = 0; p < labelings.size(); ++p)
  {
    ASSERT_TRUE(builder.AddPose(labelings[p]));
    std::vector<Labels> prefix(labelings.begin(), labelings.begin() + static_cast<long>(p) + 1);
    Labels offline;
    int count = 0;
    ASSERT_TRUE(ComputeOverSegmentation(m.A, prefix, offline, count));
    EXPECT_EQ(builder.NumberOfSegments(), count) << "after pose " << p;
    EXPECT_TRUE((builder.Segments().array() == offline.array()).all()) << "after pose " << p;
  }
}

TEST(OverSegmentation, EditingAndRemovingEqualRecompute)
{
  const Mesh m = MakeMesh(29, 21);
  auto labelings = RandomLabelings(m.P, 8, 5, 11, 0.01);
  const auto replacements = RandomLabelings(m.P, 3, 7, 12, 0.02);
  OverSegmentationBuilder builder(m.A);
  for (const Labels& l : labelings)
  {
    ASSERT_TRUE(builder.AddPose(l));
  }
  auto check = [&](const char* what) {
    Labels offline;
    int count = 0;
    ASSERT_TRUE(ComputeOverSegmentation(m.A, labelings, offline, count));
    EXPECT_EQ(builder.NumberOfSegments(), count) << what;
    EXPECT_TRUE((builder.Segments().array() == offline.array()).all()) << what;
  };
  ASSERT_TRUE(builder.ReplacePose(3, replacements[0]));
  labelings[3] = replacements[0];
  check("replace 3");
  ASSERT_TRUE(builder.ReplacePose(0, replacements[1]));
  labelings[0] = replacements[1];
  check("replace 0");
  ASSERT_TRUE(builder.RemovePose(5));
  labelings.erase(labelings.begin() + 5);
  check("remove 5");
  ASSERT_TRUE(builder.AddPose(replacements[2]));
  labelings.push_back(replacements[2]);
  check("append");
  EXPECT_EQ(builder.NumberOfPoses(), 8);
}

TEST(OverSegmentation, CombineIsAssociativeAndEqualsOverSegmentationOfTheUnion)
{
  const Mesh m = MakeMesh(27, 25);
  const auto labelings = RandomLabelings(m.P, 9, 5, 21, 0.01);
  auto os = [&](size_t b, size_t e) {
    Labels s;
    int c = 0;
    EXPECT_TRUE(ComputeOverSegmentation(m.A,
      std::vector<Labels>(labelings.begin() + static_cast<long>(b), labelings.begin() + static_cast<long>(e)), s, c));
    return s;
  };
  const Labels all = os(0, 9), a = os(0, 3), b = os(3, 7), c = os(7, 9);
  Labels ab, abc1, bc, abc2;
  int n1 = 0, n2 = 0, nt = 0;
  ASSERT_TRUE(CombineSegmentations(m.A, a, b, ab, nt));
  ASSERT_TRUE(CombineSegmentations(m.A, ab, c, abc1, n1));
  ASSERT_TRUE(CombineSegmentations(m.A, b, c, bc, nt));
  ASSERT_TRUE(CombineSegmentations(m.A, bc, a, abc2, n2)); // also commuted
  EXPECT_EQ(n1, n2);
  EXPECT_TRUE((abc1.array() == all.array()).all());
  EXPECT_TRUE((abc2.array() == all.array()).all());
}

TEST(OverSegmentation, VariableModeJoinsEachPoseWithTheNext)
{
  const Mesh m = MakeMesh(21, 21);
  const auto labelings = RandomLabelings(m.P, 5, 4, 31, 0.01);
  std::vector<Labels> segments;
  std::vector<int> counts;
  ASSERT_TRUE(ComputeVariableSegmentation(m.A, labelings, segments, counts));
  ASSERT_EQ(segments.size(), 5u);
  for (size_t p = 0; p < 5; ++p)
  {
    std::vector<Labels> pair{ labelings[p] };
    if (p + 1 < 5)
    {
      pair.push_back(labelings[p + 1]);
    }
    const Labels expected = BruteForce(m.F, static_cast<int>(m.P.rows()), pair);
    EXPECT_EQ(counts[p], expected.maxCoeff() + 1);
    EXPECT_TRUE((segments[p].array() == expected.array()).all()) << "pose " << p;
  }
}

TEST(OverSegmentation, ClearErrors)
{
  const Mesh m = MakeMesh(5, 5);
  Labels good = Labels::Zero(25), shortLabels = Labels::Zero(24), negative = Labels::Zero(25);
  negative[7] = -2;
  Labels out;
  int count = 0;
  Status s = ComputeOverSegmentation(m.A, {}, out, count);
  EXPECT_FALSE(s);
  s = ComputeOverSegmentation(m.A, { good, shortLabels }, out, count);
  ASSERT_FALSE(s);
  EXPECT_NE(s.Message().find("pose 1 has 24 labels"), std::string::npos) << s.Message();
  s = ComputeOverSegmentation(m.A, { negative }, out, count);
  ASSERT_FALSE(s);
  EXPECT_NE(s.Message().find("vertex 7"), std::string::npos) << s.Message();
  EXPECT_FALSE(CombineSegmentations(m.A, good, shortLabels, out, count));
  OverSegmentationBuilder builder(m.A);
  EXPECT_FALSE(builder.AddPose(shortLabels));
  EXPECT_EQ(builder.NumberOfPoses(), 0);
  EXPECT_FALSE(builder.ReplacePose(0, good));
  EXPECT_FALSE(builder.RemovePose(0));
  std::vector<Labels> seg;
  std::vector<int> counts;
  EXPECT_FALSE(ComputeVariableSegmentation(m.A, {}, seg, counts));
}
