#include "animseg/P2PCleaning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>

namespace animseg
{
namespace
{
__extension__ typedef unsigned __int128 UInt128;
}

//------------------------------------------------------------------------------
bool AreaAtMost(std::int64_t a, double h, std::int64_t x)
{
  if (a <= 0)
  {
    return true;
  }
  if (!(h > 0.0) || x <= 0)
  {
    return false;
  }
  int e = 0;
  const double m = std::frexp(h, &e); // h = m * 2^e, m in [0.5, 1)
  const std::int64_t M = static_cast<std::int64_t>(std::ldexp(m, 53)); // exact
  const int s = 53 - e; // h = M / 2^s
  if (s < 0)
  {
    return true; // h >= 2^53: only reachable for h > 1
  }
  // a <= M x / 2^s  <=>  a <= floor(M x / 2^s) (a is an integer); M < 2^53, x < 2^63.
  if (s >= 128)
  {
    return false;
  }
  const UInt128 rhs = static_cast<UInt128>(M) * static_cast<UInt128>(x);
  return static_cast<UInt128>(a) <= (rhs >> s);
}

//------------------------------------------------------------------------------
double CriticalRatio(std::int64_t a, std::int64_t x)
{
  if (a <= 0)
  {
    return 0.0;
  }
  if (x <= 0 || a > x)
  {
    return 2.0;
  }
  double c = static_cast<double>(a) / static_cast<double>(x);
  c = std::min(c, 1.0);
  while (!AreaAtMost(a, c, x))
  {
    c = std::nextafter(c, 2.0);
  }
  for (;;)
  {
    const double below = std::nextafter(c, 0.0);
    if (below > 0.0 && AreaAtMost(a, below, x))
    {
      c = below;
    }
    else
    {
      break;
    }
  }
  return c;
}

//------------------------------------------------------------------------------
Status CleanSegmentGraph(
  const SegmentGraph& g, double h, CleaningResult& result, const CleaningOptions& options)
{
  if (!(h >= 0.0 && h <= 1.0))
  {
    std::ostringstream msg;
    msg << "h must be in [0, 1], got " << h;
    return Status::Error(msg.str());
  }
  const int r = g.NumberOfSegments;
  const int k = g.NumberOfPoses;
  std::vector<int> parent(static_cast<size_t>(r));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::int64_t> area(g.Area.begin(), g.Area.end());
  std::vector<int> minVertex(g.MinVertex.begin(), g.MinVertex.end());
  std::vector<int> best(static_cast<size_t>(r), -1);
  std::vector<char> absorbed(static_cast<size_t>(r), 0);
  std::vector<int> touched, taken;
  auto find = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x)
    {
      parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
      x = parent[static_cast<size_t>(x)];
    }
    return x;
  };
  // B is a better absorber than C (both candidates): larger area, then smaller smallest vertex.
  auto better = [&](int b, int c) {
    const std::int64_t ab = area[static_cast<size_t>(b)], ac = area[static_cast<size_t>(c)];
    return ab > ac ||
      (ab == ac && minVertex[static_cast<size_t>(b)] < minVertex[static_cast<size_t>(c)]);
  };
  auto offer = [&](int a, int b) {
    if (area[static_cast<size_t>(b)] <= area[static_cast<size_t>(a)])
    {
      return;
    }
    int& cur = best[static_cast<size_t>(a)];
    if (cur < 0)
    {
      cur = b;
      touched.push_back(a);
    }
    else if (cur != b && better(b, cur))
    {
      cur = b;
    }
  };

  std::mt19937 rng(options.ShuffleSeed);
  std::vector<int> order;
  double low = 0.0, high = 2.0;
  int absorptions = 0;
  for (int p = k - 1; p >= 0; --p)
  {
    const int begin = g.PoseEdgeOffsets[static_cast<size_t>(p)];
    const int end = g.PoseEdgeOffsets[static_cast<size_t>(p) + 1];
    if (begin == end)
    {
      continue;
    }
    const int* edges = g.PoseEdges.data() + begin;
    if (options.ShuffleSeed != 0)
    {
      order.assign(edges, edges + (end - begin));
      std::shuffle(order.begin(), order.end(), rng);
      edges = order.data();
    }
    touched.clear();
    for (int i = 0; i < end - begin; ++i)
    {
      const int e = edges[i];
      int a = find(g.EdgeA[static_cast<size_t>(e)]);
      int b = find(g.EdgeB[static_cast<size_t>(e)]);
      if (options.ShuffleSeed != 0 && (rng() & 1u))
      {
        std::swap(a, b);
      }
      // a != b: current segments at step p are uniform in pose p, and the edge's ends differ there.
      offer(a, b);
      offer(b, a);
    }
    if (options.ShuffleSeed != 0)
    {
      std::shuffle(touched.begin(), touched.end(), rng);
    }
    // Decisions (start-of-step areas).
    taken.clear();
    const std::int64_t* cluster = g.ClusterArea.data() + static_cast<size_t>(p) * r;
    const std::int64_t* parentArea = g.ParentArea.data() + static_cast<size_t>(p) * r;
    for (const int a : touched)
    {
      const std::int64_t x = std::min(cluster[a], parentArea[a]);
      const std::int64_t aa = area[static_cast<size_t>(a)];
      if (AreaAtMost(aa, h, x))
      {
        absorbed[static_cast<size_t>(a)] = 1;
        taken.push_back(a);
        low = std::max(low, CriticalRatio(aa, x));
      }
      else
      {
        high = std::min(high, CriticalRatio(aa, x));
      }
    }
    // Apply together: each absorbed segment joins the root of its chain.
    for (const int a : taken)
    {
      int root = best[static_cast<size_t>(a)];
      while (absorbed[static_cast<size_t>(root)])
      {
        root = best[static_cast<size_t>(root)];
      }
      parent[static_cast<size_t>(a)] = root;
    }
    for (const int a : taken)
    {
      const int root = parent[static_cast<size_t>(a)];
      area[static_cast<size_t>(root)] += area[static_cast<size_t>(a)];
      minVertex[static_cast<size_t>(root)] =
        std::min(minVertex[static_cast<size_t>(root)], minVertex[static_cast<size_t>(a)]);
    }
    for (const int a : taken)
    {
      absorbed[static_cast<size_t>(a)] = 0;
    }
    for (const int a : touched)
    {
      best[static_cast<size_t>(a)] = -1;
    }
    absorptions += static_cast<int>(taken.size());
  }

  result.NumberOfSegments = r - absorptions;
  result.NumberOfAbsorptions = absorptions;
  result.IntervalLow = low;
  result.IntervalHigh = high;
  result.VertexLabels.resize(0);
  result.SegmentLabels.resize(0);
  result.Areas.clear();
  if (options.ComputeLabels)
  {
    std::vector<int> roots;
    roots.reserve(static_cast<size_t>(result.NumberOfSegments));
    for (int s = 0; s < r; ++s)
    {
      if (find(s) == s)
      {
        roots.push_back(s);
      }
    }
    std::sort(roots.begin(), roots.end(), [&](int a, int b) {
      const std::int64_t aa = area[static_cast<size_t>(a)], ab = area[static_cast<size_t>(b)];
      return aa > ab ||
        (aa == ab && minVertex[static_cast<size_t>(a)] < minVertex[static_cast<size_t>(b)]);
    });
    std::vector<int> id(static_cast<size_t>(r), -1);
    result.Areas.resize(roots.size());
    for (size_t i = 0; i < roots.size(); ++i)
    {
      id[static_cast<size_t>(roots[i])] = static_cast<int>(i);
      result.Areas[i] = area[static_cast<size_t>(roots[i])];
    }
    result.SegmentLabels.resize(r);
    for (int s = 0; s < r; ++s)
    {
      result.SegmentLabels[s] = id[static_cast<size_t>(find(s))];
    }
    result.VertexLabels.resize(g.NumberOfVertices);
    for (int v = 0; v < g.NumberOfVertices; ++v)
    {
      result.VertexLabels[v] = result.SegmentLabels[g.VertexSegment[v]];
    }
  }
  return Status::Ok();
}

//------------------------------------------------------------------------------
Status ComputeCriticalH(
  const SegmentGraph& graph, std::vector<CriticalValue>& values, bool* complete, int maximumRuns)
{
  values.clear();
  CleaningOptions options;
  options.ComputeLabels = false;
  CleaningResult run;
  double h = 0.0;
  int runs = 0;
  bool done = false;
  while (maximumRuns <= 0 || runs < maximumRuns)
  {
    Status s = CleanSegmentGraph(graph, h, run, options);
    if (!s)
    {
      return s;
    }
    ++runs;
    if (values.empty() || values.back().Count != run.NumberOfSegments)
    {
      values.push_back({ h, run.NumberOfSegments });
    }
    if (!(run.IntervalHigh <= 1.0))
    {
      done = true;
      break;
    }
    h = run.IntervalHigh;
  }
  if (complete)
  {
    *complete = done;
  }
  return Status::Ok();
}

//------------------------------------------------------------------------------
Status SolveTargetNumberOfSegments(const SegmentGraph& graph, int target, TargetSolution& solution,
  std::vector<CriticalValue>* criticalCache)
{
  solution = TargetSolution();
  solution.Target = target;
  if (target < 1)
  {
    std::ostringstream msg;
    msg << "the target number of segments must be at least 1, got " << target;
    return Status::Error(msg.str());
  }
  CleaningOptions options;
  options.ComputeLabels = false;
  struct Probe
  {
    double Low, High;
    int Count;
  };
  auto probe = [&](double h, Probe& out) -> Status {
    CleaningResult run;
    Status s = CleanSegmentGraph(graph, h, run, options);
    ++solution.NumberOfRuns;
    out = { run.IntervalLow, std::min(run.IntervalHigh, 1.0), run.NumberOfSegments };
    if (run.IntervalHigh > 1.0)
    {
      out.High = 1.0;
    }
    return s;
  };
  auto finish = [&](const Probe& p) {
    solution.Reached = p.Count;
    solution.Exact = p.Count == target;
    solution.Low = p.Low;
    solution.High = p.High;
    solution.H = p.Low + 0.5 * (p.High - p.Low);
    // The middle must stay inside [Low, High) (or be 1 when the interval ends at 1).
    if (!(solution.H >= p.Low))
    {
      solution.H = p.Low;
    }
  };

  Probe lower, upper;
  Status s = probe(0.0, lower);
  if (!s)
  {
    return s;
  }
  if (lower.Count == target)
  {
    finish(lower);
    return Status::Ok();
  }
  s = probe(1.0, upper);
  if (!s)
  {
    return s;
  }
  if (upper.Count == target)
  {
    finish(upper);
    return Status::Ok();
  }
  if (lower.Count > target && upper.Count < target)
  {
    // Exact bisection over breakpoints: lower is an interval with more segments, upper one with
    // fewer, lower.High <= upper.Low.
    while (lower.High < upper.Low)
    {
      double mid = lower.High + 0.5 * (upper.Low - lower.High);
      if (!(mid >= lower.High && mid < upper.Low))
      {
        mid = lower.High;
      }
      Probe p;
      s = probe(mid, p);
      if (!s)
      {
        return s;
      }
      if (p.Count == target)
      {
        finish(p);
        return Status::Ok();
      }
      if (p.Count > target)
      {
        lower = p;
      }
      else
      {
        upper = p;
      }
    }
  }
  // The count jumps over the target (or the target is outside [count(1), r]): sweep everything.
  solution.UsedFullSweep = true;
  std::vector<CriticalValue> local;
  std::vector<CriticalValue>& values = criticalCache ? *criticalCache : local;
  if (values.empty())
  {
    s = ComputeCriticalH(graph, values);
    if (!s)
    {
      values.clear();
      return s;
    }
    solution.NumberOfRuns += static_cast<int>(values.size());
  }
  int bestIndex = -1;
  auto width = [&](size_t i) {
    const double hi = i + 1 < values.size() ? values[i + 1].H : 1.0;
    return hi - values[i].H;
  };
  for (size_t i = 0; i < values.size(); ++i)
  {
    if (bestIndex < 0)
    {
      bestIndex = static_cast<int>(i);
      continue;
    }
    const CriticalValue& b = values[static_cast<size_t>(bestIndex)];
    const long db = std::labs(static_cast<long>(b.Count) - target);
    const long dc = std::labs(static_cast<long>(values[i].Count) - target);
    if (dc < db || (dc == db && values[i].Count > b.Count) ||
      (dc == db && values[i].Count == b.Count && width(i) > width(static_cast<size_t>(bestIndex))))
    {
      bestIndex = static_cast<int>(i);
    }
  }
  const size_t i = static_cast<size_t>(bestIndex);
  Probe chosen{ values[i].H, i + 1 < values.size() ? values[i + 1].H : 1.0, values[i].Count };
  finish(chosen);
  return Status::Ok();
}
} // namespace animseg
