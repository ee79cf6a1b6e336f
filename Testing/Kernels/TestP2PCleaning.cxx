#include "animseg/OverSegmentation.h"
#include "animseg/P2PCleaning.h"
#include "animseg/SegmentGraph.h"

#include "KernelTestUtilities.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <set>

using namespace animseg;

namespace
{
struct Case
{
  Points P;
  Triangles F;
  VertexAdjacency A;
  std::vector<Labels> Poses;
  Eigen::VectorXd Areas;
  Labels Over;
};

/// A perturbed grid (generic areas, no exact ties) with spatially coherent random clusterings.
Case MakeCase(int nx, int ny, int poses, int clusters, unsigned seed)
{
  Case c;
  animseg_test::MakeGrid(nx, ny, c.P, c.F);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int v = 0; v < c.P.rows(); ++v)
  {
    c.P(v, 0) += 0.3 * (u(rng) - 0.5);
    c.P(v, 1) += 0.3 * (u(rng) - 0.5);
  }
  const int n = static_cast<int>(c.P.rows());
  c.A = BuildVertexAdjacency(n, c.F);
  const double extent = std::max(nx, ny);
  for (int p = 0; p < poses; ++p)
  {
    // Voronoi-like clusters around random centres (spatially coherent, shifting per pose).
    std::vector<Eigen::Vector2d> centres;
    for (int j = 0; j < clusters; ++j)
    {
      centres.emplace_back(u(rng) * nx, u(rng) * ny);
    }
    Labels l(n);
    for (int v = 0; v < n; ++v)
    {
      double best = 1e300;
      for (int j = 0; j < clusters; ++j)
      {
        const double d = (c.P.row(v).head<2>().transpose() - centres[static_cast<size_t>(j)]).squaredNorm();
        if (d < best)
        {
          best = d;
          l[v] = j;
        }
      }
    }
    (void)extent;
    c.Poses.push_back(l);
  }
  c.Areas = VertexAreas(c.P, c.F);
  int count = 0;
  EXPECT_TRUE(ComputeOverSegmentation(c.A, c.Poses, c.Over, count));
  return c;
}

/// Reference implementation of the documented semantics, straight from the definitions, on
/// vertices (no segment graph, no precomputation).
Labels Reference(const Case& c, double h)
{
  const int n = static_cast<int>(c.P.rows());
  const int k = static_cast<int>(c.Poses.size());
  double total = c.Areas.sum();
  std::vector<std::int64_t> unit(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v)
  {
    unit[static_cast<size_t>(v)] = std::max<std::int64_t>(
      1, std::llround(c.Areas[v] * (static_cast<double>(AreaUnitsTotal) / total)));
  }
  Labels cur = c.Over;
  auto sameUpTo = [&](int a, int b, int p) { // equal clusters on poses 0..p-1
    for (int q = 0; q < p; ++q)
    {
      if (c.Poses[static_cast<size_t>(q)][a] != c.Poses[static_cast<size_t>(q)][b])
      {
        return false;
      }
    }
    return true;
  };
  for (int p = k - 1; p >= 0; --p)
  {
    // Current segments at the start of the step.
    std::map<int, std::int64_t> area;
    std::map<int, int> minV;
    for (int v = 0; v < n; ++v)
    {
      area[cur[v]] += unit[static_cast<size_t>(v)];
      if (!minV.count(cur[v]))
      {
        minV[cur[v]] = v;
      }
    }
    // Neighbour pairs of current segments.
    std::set<std::pair<int, int>> pairs;
    for (int v = 0; v < n; ++v)
    {
      for (const int* it = c.A.Begin(v); it != c.A.End(v); ++it)
      {
        if (cur[v] != cur[*it])
        {
          pairs.insert({ cur[v], cur[*it] });
        }
      }
    }
    std::map<int, int> absorber;
    for (const auto& [a, b] : pairs)
    {
      const int va = minV[a], vb = minV[b];
      if (!sameUpTo(va, vb, p) || c.Poses[static_cast<size_t>(p)][va] == c.Poses[static_cast<size_t>(p)][vb])
      {
        continue;
      }
      if (area[b] <= area[a])
      {
        continue;
      }
      auto it = absorber.find(a);
      if (it == absorber.end() || area[b] > area[it->second] ||
        (area[b] == area[it->second] && minV[b] < minV[it->second]))
      {
        absorber[a] = b;
      }
    }
    std::map<int, int> parent;
    for (const auto& [a, b] : absorber)
    {
      const int va = minV[a];
      std::int64_t cluster = 0;
      for (int v = 0; v < n; ++v)
      {
        if (c.Poses[static_cast<size_t>(p)][v] == c.Poses[static_cast<size_t>(p)][va])
        {
          cluster += unit[static_cast<size_t>(v)];
        }
      }
      // segment(A, p-1): BFS from va over edges with equal clusters on poses 0..p-1.
      std::vector<char> seen(static_cast<size_t>(n), 0);
      std::vector<int> queue{ va };
      seen[static_cast<size_t>(va)] = 1;
      std::int64_t parentArea = 0;
      for (size_t i = 0; i < queue.size(); ++i)
      {
        parentArea += unit[static_cast<size_t>(queue[i])];
        for (const int* it = c.A.Begin(queue[i]); it != c.A.End(queue[i]); ++it)
        {
          if (!seen[static_cast<size_t>(*it)] && sameUpTo(queue[i], *it, p))
          {
            seen[static_cast<size_t>(*it)] = 1;
            queue.push_back(*it);
          }
        }
      }
      if (AreaAtMost(area[a], h, cluster) && AreaAtMost(area[a], h, parentArea))
      {
        parent[a] = b;
      }
    }
    std::map<int, int> root;
    for (const auto& [a, b] : parent)
    {
      int r = b;
      while (parent.count(r))
      {
        r = parent[r];
      }
      root[a] = r;
    }
    for (int v = 0; v < n; ++v)
    {
      auto it = root.find(cur[v]);
      if (it != root.end())
      {
        cur[v] = it->second;
      }
    }
  }
  // Number by decreasing area, ties by smallest vertex.
  std::map<int, std::int64_t> area;
  std::map<int, int> minV;
  for (int v = 0; v < n; ++v)
  {
    area[cur[v]] += unit[static_cast<size_t>(v)];
    if (!minV.count(cur[v]))
    {
      minV[cur[v]] = v;
    }
  }
  std::vector<int> ids;
  for (const auto& kv : area)
  {
    ids.push_back(kv.first);
  }
  std::sort(ids.begin(), ids.end(), [&](int a, int b) {
    return area[a] > area[b] || (area[a] == area[b] && minV[a] < minV[b]);
  });
  std::map<int, int> rank;
  for (size_t i = 0; i < ids.size(); ++i)
  {
    rank[ids[i]] = static_cast<int>(i);
  }
  Labels out(n);
  for (int v = 0; v < n; ++v)
  {
    out[v] = rank[cur[v]];
  }
  return out;
}

SegmentGraph Graph(const Case& c)
{
  SegmentGraph g;
  Status s = BuildSegmentGraph(c.A, c.Poses, c.Over, c.Areas, g);
  EXPECT_TRUE(s) << s.Message();
  return g;
}

/// Same partition (up to renaming).
bool SamePartition(const Labels& a, const Labels& b)
{
  if (a.size() != b.size())
  {
    return false;
  }
  std::map<int, int> ab, ba;
  for (int v = 0; v < a.size(); ++v)
  {
    auto i = ab.emplace(a[v], b[v]).first;
    auto j = ba.emplace(b[v], a[v]).first;
    if (i->second != b[v] || j->second != a[v])
    {
      return false;
    }
  }
  return true;
}

bool AllSegmentsConnected(const VertexAdjacency& A, const Labels& l)
{
  Labels comp;
  const int c = ConnectedComponents(A, [&](int u, int v) { return l[u] == l[v]; }, comp);
  return c == l.maxCoeff() + 1;
}
} // namespace

TEST(P2PCleaning, ExactAreaComparison)
{
  EXPECT_TRUE(AreaAtMost(1, 0.5, 2));
  EXPECT_FALSE(AreaAtMost(1, std::nextafter(0.5, 0.0), 2));
  EXPECT_TRUE(AreaAtMost(3, 1.0, 3));
  EXPECT_FALSE(AreaAtMost(4, 1.0, 3));
  EXPECT_FALSE(AreaAtMost(1, 0.0, 1000));
  // 1/3 is not a double: a = x/3 needs the double just above 1/3 exactly when rounding says so.
  const std::int64_t x = 3 * 12345678901LL, a = 12345678901LL;
  const double t = CriticalRatio(a, x);
  EXPECT_TRUE(AreaAtMost(a, t, x));
  EXPECT_FALSE(AreaAtMost(a, std::nextafter(t, 0.0), x));
  EXPECT_NEAR(t, 1.0 / 3.0, 1e-15);
  EXPECT_GT(CriticalRatio(5, 4), 1.0);
  std::mt19937_64 rng(3);
  for (int i = 0; i < 2000; ++i)
  {
    const std::int64_t xx = 1 + static_cast<std::int64_t>(rng() % (std::int64_t(1) << 41));
    const std::int64_t aa = 1 + static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(xx));
    const double tt = CriticalRatio(aa, xx);
    ASSERT_TRUE(AreaAtMost(aa, tt, xx));
    ASSERT_FALSE(AreaAtMost(aa, std::nextafter(tt, 0.0), xx));
    ASSERT_NEAR(tt, static_cast<double>(aa) / static_cast<double>(xx), 1e-15);
  }
}

TEST(P2PCleaning, KnownAnswerChainEndsInItsRoot)
{
  // A 6x2 strip; pose 0: one cluster; pose 1: X = column 0 (cluster a), Y = columns 1-2 (b),
  // Z = columns 3-5 (a). Unit vertex areas: a(X)=2, a(Y)=4, a(Z)=6.
  Case c;
  animseg_test::MakeGrid(6, 2, c.P, c.F);
  c.A = BuildVertexAdjacency(12, c.F);
  Labels p0 = Labels::Zero(12), p1(12);
  for (int v = 0; v < 12; ++v)
  {
    const int x = v % 6;
    p1[v] = x == 0 ? 5 : (x <= 2 ? 9 : 5);
  }
  c.Poses = { p0, p1 };
  c.Areas = Eigen::VectorXd::Ones(12);
  int count = 0;
  ASSERT_TRUE(ComputeOverSegmentation(c.A, c.Poses, c.Over, count));
  ASSERT_EQ(count, 3);
  const SegmentGraph g = Graph(c);
  CleaningResult res;
  // h = 1: X -> Y (X <= 1*min(cluster a = 8, parent = 12)), Y -> Z (4 <= 1*min(4, 12)): one segment.
  ASSERT_TRUE(CleanSegmentGraph(g, 1.0, res));
  EXPECT_EQ(res.NumberOfSegments, 1);
  // h = 0.5: X -> Y (2 <= 4 and 2 <= 6), Y stays (4 > 0.5*4): {X,Y}, {Z}; equal areas (6), so
  // the tie goes to the smaller smallest vertex: {X,Y} is id 0.
  ASSERT_TRUE(CleanSegmentGraph(g, 0.5, res));
  EXPECT_EQ(res.NumberOfSegments, 2);
  EXPECT_EQ(res.VertexLabels[0], 0);
  EXPECT_EQ(res.VertexLabels[1], 0);
  EXPECT_EQ(res.VertexLabels[3], 1);
  // h = 0.2: nothing (2 > 0.2*8).
  ASSERT_TRUE(CleanSegmentGraph(g, 0.2, res));
  EXPECT_EQ(res.NumberOfSegments, 3);
  // The breakpoints: X passes at 2/8 = 0.25 (cluster) vs 2/12: max 0.25; Y at 4/4 = 1.
  std::vector<CriticalValue> values;
  bool complete = false;
  ASSERT_TRUE(ComputeCriticalH(g, values, &complete));
  EXPECT_TRUE(complete);
  ASSERT_EQ(values.size(), 3u);
  EXPECT_EQ(values[0].H, 0.0);
  EXPECT_EQ(values[0].Count, 3);
  EXPECT_EQ(values[1].H, 0.25);
  EXPECT_EQ(values[1].Count, 2);
  EXPECT_EQ(values[2].H, 1.0);
  EXPECT_EQ(values[2].Count, 1);
}

TEST(P2PCleaning, MatchesReferenceSemantics)
{
  for (unsigned seed = 1; seed <= 6; ++seed)
  {
    const Case c = MakeCase(14 + static_cast<int>(seed), 11, 3 + static_cast<int>(seed % 3), 5, seed);
    const SegmentGraph g = Graph(c);
    for (double h : { 0.0, 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 0.9, 1.0 })
    {
      CleaningResult res;
      ASSERT_TRUE(CleanSegmentGraph(g, h, res));
      const Labels expected = Reference(c, h);
      EXPECT_EQ(res.NumberOfSegments, expected.maxCoeff() + 1) << "seed " << seed << " h " << h;
      EXPECT_TRUE((res.VertexLabels.array() == expected.array()).all()) << "seed " << seed << " h " << h;
      EXPECT_TRUE(AllSegmentsConnected(c.A, res.VertexLabels));
      for (size_t i = 1; i < res.Areas.size(); ++i)
      {
        EXPECT_GE(res.Areas[i - 1], res.Areas[i]);
      }
    }
    CleaningResult zero;
    ASSERT_TRUE(CleanSegmentGraph(g, 0.0, zero));
    EXPECT_EQ(zero.NumberOfSegments, g.NumberOfSegments);
    EXPECT_TRUE(SamePartition(zero.VertexLabels, c.Over));
  }
}

TEST(P2PCleaning, VisitingOrderDoesNotMatter)
{
  const Case c = MakeCase(40, 30, 8, 7, 99);
  const SegmentGraph g = Graph(c);
  for (double h : { 0.1, 0.3, 0.6, 1.0 })
  {
    CleaningResult natural;
    ASSERT_TRUE(CleanSegmentGraph(g, h, natural));
    for (std::uint32_t seed = 1; seed <= 5; ++seed)
    {
      CleaningOptions options;
      options.ShuffleSeed = seed;
      CleaningResult shuffled;
      ASSERT_TRUE(CleanSegmentGraph(g, h, shuffled, options));
      EXPECT_TRUE((natural.VertexLabels.array() == shuffled.VertexLabels.array()).all())
        << "h " << h << " seed " << seed;
    }
  }
}

TEST(P2PCleaning, RenumberingVerticesAndSegmentsDoesNotMatter)
{
  const Case c = MakeCase(37, 29, 7, 6, 123);
  const int n = static_cast<int>(c.P.rows());
  std::vector<int> perm(static_cast<size_t>(n)); // new index of old vertex
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(7));
  Case d;
  d.P.resize(n, 3);
  d.Areas.resize(n);
  d.Over.resize(n);
  for (int v = 0; v < n; ++v)
  {
    d.P.row(perm[static_cast<size_t>(v)]) = c.P.row(v);
    d.Areas[perm[static_cast<size_t>(v)]] = c.Areas[v];
    d.Over[perm[static_cast<size_t>(v)]] = 1000 - c.Over[v]; // renumbered segments too
  }
  d.F = c.F;
  for (int f = 0; f < d.F.rows(); ++f)
  {
    for (int j = 0; j < 3; ++j)
    {
      d.F(f, j) = perm[static_cast<size_t>(c.F(f, j))];
    }
  }
  d.A = BuildVertexAdjacency(n, d.F);
  for (const Labels& l : c.Poses)
  {
    Labels m(n);
    for (int v = 0; v < n; ++v)
    {
      m[perm[static_cast<size_t>(v)]] = 3 * l[v] + 11; // renumbered clusters as well
    }
    d.Poses.push_back(m);
  }
  const SegmentGraph gc = Graph(c), gd = Graph(d);
  EXPECT_EQ(gc.NumberOfSegments, gd.NumberOfSegments);
  for (double h : { 0.1, 0.25, 0.5, 0.8, 1.0 })
  {
    CleaningResult rc, rd;
    ASSERT_TRUE(CleanSegmentGraph(gc, h, rc));
    ASSERT_TRUE(CleanSegmentGraph(gd, h, rd));
    Labels back(n);
    for (int v = 0; v < n; ++v)
    {
      back[v] = rd.VertexLabels[perm[static_cast<size_t>(v)]];
    }
    EXPECT_TRUE(SamePartition(rc.VertexLabels, back)) << "h " << h;
  }
  std::vector<CriticalValue> vc, vd;
  ASSERT_TRUE(ComputeCriticalH(gc, vc));
  ASSERT_TRUE(ComputeCriticalH(gd, vd));
  ASSERT_EQ(vc.size(), vd.size());
  for (size_t i = 0; i < vc.size(); ++i)
  {
    EXPECT_EQ(vc[i].H, vd[i].H);
    EXPECT_EQ(vc[i].Count, vd[i].Count);
  }
}

TEST(P2PCleaning, CriticalHListIsConsistentWithDirectRuns)
{
  const Case c = MakeCase(45, 35, 10, 6, 4242);
  const SegmentGraph g = Graph(c);
  std::vector<CriticalValue> values;
  bool complete = false;
  ASSERT_TRUE(ComputeCriticalH(g, values, &complete));
  ASSERT_TRUE(complete);
  ASSERT_GE(values.size(), 3u);
  EXPECT_EQ(values.front().H, 0.0);
  EXPECT_EQ(values.front().Count, g.NumberOfSegments);
  CleaningOptions counts;
  counts.ComputeLabels = false;
  for (size_t i = 0; i < values.size(); ++i)
  {
    const double lo = values[i].H, hi = i + 1 < values.size() ? values[i + 1].H : 1.0;
    if (i + 1 < values.size())
    {
      ASSERT_LT(lo, hi);
      EXPECT_NE(values[i].Count, values[i + 1].Count) << "entries are count changes";
    }
    else
    {
      ASSERT_LE(lo, 1.0);
    }
    CleaningResult at, mid, below;
    ASSERT_TRUE(CleanSegmentGraph(g, lo, at));
    ASSERT_TRUE(CleanSegmentGraph(g, lo + 0.5 * (hi - lo), mid));
    EXPECT_EQ(at.NumberOfSegments, values[i].Count);
    EXPECT_EQ(mid.NumberOfSegments, values[i].Count);
    if (i > 0)
    {
      ASSERT_TRUE(CleanSegmentGraph(g, std::nextafter(lo, 0.0), below));
      EXPECT_EQ(below.NumberOfSegments, values[i - 1].Count);
    }
  }
  // Identical for any thread count (chunked parallel sweep).
  {
    std::vector<CriticalValue> one, two;
    bool c1 = false, c2 = false;
    ASSERT_TRUE(ComputeCriticalH(g, one, &c1, 0, nullptr, 1));
    ASSERT_TRUE(ComputeCriticalH(g, two, &c2, 0, nullptr, 2));
    EXPECT_TRUE(c1 && c2);
    ASSERT_EQ(one.size(), two.size());
    for (size_t i = 0; i < one.size(); ++i)
    {
      EXPECT_EQ(one[i].H, two[i].H);
      EXPECT_EQ(one[i].Count, two[i].Count);
    }
  }
  // The sweep (which re-runs only the steps from the first changed decision) equals a naive sweep
  // of complete runs.
  {
    std::vector<CriticalValue> naive;
    double h = 0.0;
    for (;;)
    {
      CleaningResult res;
      ASSERT_TRUE(CleanSegmentGraph(g, h, res, counts));
      if (naive.empty() || naive.back().Count != res.NumberOfSegments)
      {
        naive.push_back({ h, res.NumberOfSegments });
      }
      if (res.IntervalHigh > 1.0)
      {
        break;
      }
      h = res.IntervalHigh;
    }
    ASSERT_EQ(naive.size(), values.size());
    for (size_t i = 0; i < naive.size(); ++i)
    {
      EXPECT_EQ(naive[i].H, values[i].H);
      EXPECT_EQ(naive[i].Count, values[i].Count);
    }
  }
  // A run's reported interval of constancy holds at both of its ends.
  for (int j = 0; j <= 40; ++j)
  {
    const double h = j / 40.0;
    CleaningResult res, atLow, atHigh;
    ASSERT_TRUE(CleanSegmentGraph(g, h, res));
    ASSERT_LE(res.IntervalLow, h);
    ASSERT_GT(res.IntervalHigh, h);
    ASSERT_TRUE(CleanSegmentGraph(g, res.IntervalLow, atLow));
    EXPECT_TRUE((atLow.VertexLabels.array() == res.VertexLabels.array()).all()) << "h " << h;
    const double last = res.IntervalHigh > 1.0 ? 1.0 : std::nextafter(res.IntervalHigh, 0.0);
    ASSERT_TRUE(CleanSegmentGraph(g, last, atHigh));
    EXPECT_TRUE((atHigh.VertexLabels.array() == res.VertexLabels.array()).all()) << "h " << h;
  }
  // A fine grid of h never shows a count outside the list's interval.
  for (int j = 0; j <= 200; ++j)
  {
    const double h = j / 200.0;
    CleaningResult res;
    ASSERT_TRUE(CleanSegmentGraph(g, h, res, counts));
    auto it = std::upper_bound(values.begin(), values.end(), h,
      [](double x, const CriticalValue& v) { return x < v.H; });
    ASSERT_NE(it, values.begin());
    EXPECT_EQ(res.NumberOfSegments, std::prev(it)->Count) << "h " << h;
  }
}

TEST(P2PCleaning, TargetCountsAreExactWhenReachable)
{
  const Case c = MakeCase(45, 35, 10, 6, 4242);
  const SegmentGraph g = Graph(c);
  std::vector<CriticalValue> values;
  ASSERT_TRUE(ComputeCriticalH(g, values));
  std::set<int> reachable;
  for (const auto& v : values)
  {
    reachable.insert(v.Count);
  }
  const int lowest = *reachable.begin(), highest = *reachable.rbegin();
  int exact = 0, inexact = 0;
  for (int target = 1; target <= highest + 2; ++target)
  {
    TargetSolution sol;
    ASSERT_TRUE(SolveTargetNumberOfSegments(g, target, sol));
    CleaningResult res;
    ASSERT_TRUE(CleanSegmentGraph(g, sol.H, res));
    EXPECT_EQ(res.NumberOfSegments, sol.Reached) << "target " << target;
    EXPECT_GE(sol.H, 0.0);
    EXPECT_LE(sol.H, 1.0);
    if (reachable.count(target))
    {
      EXPECT_TRUE(sol.Exact) << "target " << target;
      EXPECT_EQ(sol.Reached, target);
      ++exact;
    }
    else
    {
      EXPECT_FALSE(sol.Exact);
      int bestDistance = 1 << 30;
      for (int r : reachable)
      {
        bestDistance = std::min(bestDistance, std::abs(r - target));
      }
      EXPECT_EQ(std::abs(sol.Reached - target), bestDistance) << "target " << target;
      ++inexact;
    }
  }
  EXPECT_GT(exact, 3);
  (void)lowest;
  (void)inexact;
}

TEST(P2PCleaning, DeterministicAndClearErrors)
{
  const Case c = MakeCase(12, 9, 3, 4, 5);
  SegmentGraph g;
  EXPECT_FALSE(BuildSegmentGraph(c.A, {}, c.Over, c.Areas, g));
  Labels shortLabels = Labels::Zero(c.Over.size() - 1);
  Status s = BuildSegmentGraph(c.A, { c.Poses[0], shortLabels }, c.Over, c.Areas, g);
  ASSERT_FALSE(s);
  EXPECT_NE(s.Message().find("pose 1"), std::string::npos) << s.Message();
  // A segmentation that is not a refinement of the clusters.
  s = BuildSegmentGraph(c.A, c.Poses, Labels::Zero(c.Over.size()), c.Areas, g);
  ASSERT_FALSE(s);
  EXPECT_NE(s.Message().find("not a refinement"), std::string::npos) << s.Message();
  Eigen::VectorXd badAreas = c.Areas;
  badAreas[3] = std::nan("");
  EXPECT_FALSE(BuildSegmentGraph(c.A, c.Poses, c.Over, badAreas, g));
  ASSERT_TRUE(BuildSegmentGraph(c.A, c.Poses, c.Over, c.Areas, g));
  CleaningResult res;
  EXPECT_FALSE(CleanSegmentGraph(g, -0.1, res));
  EXPECT_FALSE(CleanSegmentGraph(g, 1.5, res));
  EXPECT_FALSE(CleanSegmentGraph(g, std::nan(""), res));
  TargetSolution sol;
  EXPECT_FALSE(SolveTargetNumberOfSegments(g, 0, sol));
}

#include "animseg/PoseClustering.h"
#include "animseg/PoseFeatures.h"

TEST(P2PCleaning, HorseGallopRealData)
{
  Points rest;
  Triangles F;
  PoseList poses;
  if (!animseg_test::ReadHorseGallop(rest, F, poses))
  {
    GTEST_SKIP() << "ANIMSEG_SHARED_DATA is not set or horse-gallop is absent";
  }
  const int n = static_cast<int>(rest.rows());
  // The paper's configuration: rotation angle against the rest pose, top-down, 10 clusters.
  PoseFeatureRest featureRest;
  ASSERT_TRUE(featureRest.Build(rest, F));
  std::vector<PoseFeatureValues> values;
  ASSERT_TRUE(ComputePoseFeaturesForPoses(featureRest, poses, PoseFeatureSelection(), values));
  PoseClusteringTopology topology;
  ASSERT_TRUE(topology.Build(n, F));
  std::vector<Eigen::MatrixXd> features;
  for (const auto& v : values)
  {
    features.push_back(v.RotationAngle);
  }
  std::vector<Labels> clusters;
  std::vector<int> counts;
  PoseClusteringParameters parameters;
  parameters.NumberOfClusters = 10;
  ASSERT_TRUE(ClusterPoses(topology, features, { VertexAreas(poses[0], F) }, parameters, clusters, counts));

  const VertexAdjacency A = BuildVertexAdjacency(n, F);
  Labels over;
  int r = 0;
  ASSERT_TRUE(ComputeOverSegmentation(A, clusters, over, r, 1));
  // Real-time builder and reversed pose order agree with the offline result.
  OverSegmentationBuilder builder(A);
  for (const Labels& l : clusters)
  {
    ASSERT_TRUE(builder.AddPose(l));
  }
  EXPECT_TRUE((builder.Segments().array() == over.array()).all());
  std::vector<Labels> reversed(clusters.rbegin(), clusters.rend());
  Labels over2;
  int r2 = 0;
  ASSERT_TRUE(ComputeOverSegmentation(A, reversed, over2, r2, 2));
  EXPECT_TRUE((over2.array() == over.array()).all());
  std::cout << "horse-gallop, 48 poses x 10 clusters: over-segmentation " << r << " segments ("
            << "paper's figure with its clustering: 640)" << std::endl;
  EXPECT_GT(r, 10);

  SegmentGraph g;
  ASSERT_TRUE(BuildSegmentGraph(A, clusters, over, VertexAreas(poses[0], F), g));
  for (double h : { 0.1, 0.3, 0.5, 1.0 })
  {
    CleaningResult res;
    ASSERT_TRUE(CleanSegmentGraph(g, h, res));
    EXPECT_TRUE(AllSegmentsConnected(A, res.VertexLabels)) << "h " << h;
    CleaningOptions shuffled;
    shuffled.ShuffleSeed = 3;
    CleaningResult res2;
    ASSERT_TRUE(CleanSegmentGraph(g, h, res2, shuffled));
    EXPECT_TRUE((res.VertexLabels.array() == res2.VertexLabels.array()).all());
    std::cout << "  h = " << h << ": " << res.NumberOfSegments << " segments" << std::endl;
  }
  for (int target : { 10, 18, 30 })
  {
    TargetSolution sol;
    ASSERT_TRUE(SolveTargetNumberOfSegments(g, target, sol));
    CleaningResult res;
    ASSERT_TRUE(CleanSegmentGraph(g, sol.H, res));
    EXPECT_EQ(res.NumberOfSegments, sol.Reached);
    std::cout << "  target " << target << ": reached " << sol.Reached << " at h = " << sol.H
              << (sol.Exact ? " (exact)" : " (nearest)") << ", " << sol.NumberOfRuns << " runs"
              << std::endl;
  }
}
