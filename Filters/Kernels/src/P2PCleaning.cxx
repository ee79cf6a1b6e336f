#include "animseg/P2PCleaning.h"

#include "animseg/Threads.h"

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
  // Fast path: the double product is within a relative 2^-52 of h * x (a and x < 2^53).
  const double hx = h * static_cast<double>(x);
  const double ad = static_cast<double>(a);
  if (ad < hx * (1.0 - 1e-12))
  {
    return true;
  }
  if (ad > hx * (1.0 + 1e-12))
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

namespace
{
/// The cleaning state machine. With logging on, every write to the state is recorded so that the
/// state at the start of any step can be restored (used by the sweep over h, which re-runs only
/// the steps from the first decision that changes).
class Engine
{
public:
  Engine(const SegmentGraph& graph, bool logging)
    : G(graph)
    , Logging(logging)
  {
    const size_t r = static_cast<size_t>(graph.NumberOfSegments);
    const size_t k = static_cast<size_t>(graph.NumberOfPoses);
    this->Parent.resize(r);
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
    this->Area.assign(graph.Area.begin(), graph.Area.end());
    this->MinVertex.assign(graph.MinVertex.begin(), graph.MinVertex.end());
    this->Best.assign(r, -1);
    this->Absorbed.assign(r, 0);
    this->StepLow.assign(k, 0.0);
    this->StepHigh.assign(k, 2.0);
    this->StepAbsorptions.assign(k, 0);
    this->Mark.assign(k + 1, 0);
  }

  /// Runs steps `from` down to 0 (the state must be the one at the start of step `from`).
  void Run(double h, int from, std::mt19937* rng)
  {
    for (int p = from; p >= 0; --p)
    {
      this->Mark[static_cast<size_t>(p)] = this->Log.size();
      this->Step(h, p, rng);
    }
  }

  /// Restores the state at the start of step p (logging only).
  void RestoreStartOf(int p)
  {
    const size_t mark = this->Mark[static_cast<size_t>(p)];
    while (this->Log.size() > mark)
    {
      const Entry& e = this->Log.back();
      switch (e.Kind)
      {
        case 0:
          this->Parent[static_cast<size_t>(e.Index)] = static_cast<int>(e.Old);
          break;
        case 1:
          this->Area[static_cast<size_t>(e.Index)] = e.Old;
          break;
        default:
          this->MinVertex[static_cast<size_t>(e.Index)] = static_cast<int>(e.Old);
          break;
      }
      this->Log.pop_back();
    }
  }

  int Find(int x)
  {
    while (this->Parent[static_cast<size_t>(x)] != x)
    {
      const int grand = this->Parent[static_cast<size_t>(this->Parent[static_cast<size_t>(x)])];
      this->SetParent(x, grand);
      x = grand;
    }
    return x;
  }

  const SegmentGraph& G;
  bool Logging;
  std::vector<int> Parent, MinVertex, Best;
  std::vector<std::int64_t> Area;
  std::vector<char> Absorbed;
  std::vector<int> Touched, Taken, Order;
  // Per step of the last run: the largest threshold passed, the smallest failed, and the number
  // of absorptions.
  std::vector<double> StepLow, StepHigh;
  std::vector<int> StepAbsorptions;

private:
  struct Entry
  {
    int Kind;
    int Index;
    std::int64_t Old;
  };
  std::vector<Entry> Log;
  std::vector<size_t> Mark;

  void SetParent(int i, int v)
  {
    if (this->Logging)
    {
      this->Log.push_back({ 0, i, this->Parent[static_cast<size_t>(i)] });
    }
    this->Parent[static_cast<size_t>(i)] = v;
  }
  void SetArea(int i, std::int64_t v)
  {
    if (this->Logging)
    {
      this->Log.push_back({ 1, i, this->Area[static_cast<size_t>(i)] });
    }
    this->Area[static_cast<size_t>(i)] = v;
  }
  void SetMinVertex(int i, int v)
  {
    if (this->Logging)
    {
      this->Log.push_back({ 2, i, this->MinVertex[static_cast<size_t>(i)] });
    }
    this->MinVertex[static_cast<size_t>(i)] = v;
  }

  // B is a better absorber than C: larger area, then smaller smallest vertex.
  bool Better(int b, int c) const
  {
    const std::int64_t ab = this->Area[static_cast<size_t>(b)], ac = this->Area[static_cast<size_t>(c)];
    return ab > ac ||
      (ab == ac && this->MinVertex[static_cast<size_t>(b)] < this->MinVertex[static_cast<size_t>(c)]);
  }
  void Offer(int a, int b)
  {
    if (this->Area[static_cast<size_t>(b)] <= this->Area[static_cast<size_t>(a)])
    {
      return;
    }
    int& cur = this->Best[static_cast<size_t>(a)];
    if (cur < 0)
    {
      cur = b;
      this->Touched.push_back(a);
    }
    else if (cur != b && this->Better(b, cur))
    {
      cur = b;
    }
  }

  void Step(double h, int p, std::mt19937* rng)
  {
    const SegmentGraph& g = this->G;
    const size_t r = static_cast<size_t>(g.NumberOfSegments);
    double low = 0.0, high = 2.0;
    int absorptions = 0;
    const int begin = g.PoseEdgeOffsets[static_cast<size_t>(p)];
    const int end = g.PoseEdgeOffsets[static_cast<size_t>(p) + 1];
    if (begin == end)
    {
      this->StepLow[static_cast<size_t>(p)] = low;
      this->StepHigh[static_cast<size_t>(p)] = high;
      this->StepAbsorptions[static_cast<size_t>(p)] = 0;
      return;
    }
    const int* edges = g.PoseEdges.data() + begin;
    if (rng)
    {
      this->Order.assign(edges, edges + (end - begin));
      std::shuffle(this->Order.begin(), this->Order.end(), *rng);
      edges = this->Order.data();
    }
    this->Touched.clear();
    for (int i = 0; i < end - begin; ++i)
    {
      const int e = edges[i];
      int a = this->Find(g.EdgeA[static_cast<size_t>(e)]);
      int b = this->Find(g.EdgeB[static_cast<size_t>(e)]);
      if (rng && ((*rng)() & 1u))
      {
        std::swap(a, b);
      }
      // a != b: the current segments at step p are uniform in pose p, the edge's ends differ there.
      this->Offer(a, b);
      this->Offer(b, a);
    }
    if (rng)
    {
      std::shuffle(this->Touched.begin(), this->Touched.end(), *rng);
    }
    // Decisions, on the start-of-step areas.
    this->Taken.clear();
    const std::int64_t* cluster = g.ClusterArea.data() + static_cast<size_t>(p) * r;
    const std::int64_t* parentArea = g.ParentArea.data() + static_cast<size_t>(p) * r;
    // The interval bounds are the extreme ratios a / x (compared exactly as fractions), turned
    // into their smallest passing double once per step.
    std::int64_t lowA = 0, lowX = 1, highA = 1, highX = 0; // 0/1 and 1/0 (= +infinity)
    for (const int a : this->Touched)
    {
      const std::int64_t x = std::min(cluster[a], parentArea[a]);
      const std::int64_t aa = this->Area[static_cast<size_t>(a)];
      if (AreaAtMost(aa, h, x))
      {
        this->Absorbed[static_cast<size_t>(a)] = 1;
        this->Taken.push_back(a);
        if (static_cast<UInt128>(aa) * static_cast<UInt128>(lowX) >
          static_cast<UInt128>(lowA) * static_cast<UInt128>(x))
        {
          lowA = aa;
          lowX = x;
        }
      }
      else if (static_cast<UInt128>(aa) * static_cast<UInt128>(highX) <
        static_cast<UInt128>(highA) * static_cast<UInt128>(x))
      {
        highA = aa;
        highX = x;
      }
    }
    low = lowA > 0 ? CriticalRatio(lowA, lowX) : 0.0;
    high = highX > 0 ? CriticalRatio(highA, highX) : 2.0;
    // Apply together: each absorbed segment joins the root of its chain.
    for (const int a : this->Taken)
    {
      int root = this->Best[static_cast<size_t>(a)];
      while (this->Absorbed[static_cast<size_t>(root)])
      {
        root = this->Best[static_cast<size_t>(root)];
      }
      this->SetParent(a, root);
    }
    for (const int a : this->Taken)
    {
      const int root = this->Parent[static_cast<size_t>(a)];
      this->SetArea(root, this->Area[static_cast<size_t>(root)] + this->Area[static_cast<size_t>(a)]);
      if (this->MinVertex[static_cast<size_t>(a)] < this->MinVertex[static_cast<size_t>(root)])
      {
        this->SetMinVertex(root, this->MinVertex[static_cast<size_t>(a)]);
      }
    }
    for (const int a : this->Taken)
    {
      this->Absorbed[static_cast<size_t>(a)] = 0;
    }
    for (const int a : this->Touched)
    {
      this->Best[static_cast<size_t>(a)] = -1;
    }
    absorptions = static_cast<int>(this->Taken.size());
    this->StepLow[static_cast<size_t>(p)] = low;
    this->StepHigh[static_cast<size_t>(p)] = high;
    this->StepAbsorptions[static_cast<size_t>(p)] = absorptions;
  }
};
} // namespace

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
  Engine engine(g, false);
  std::mt19937 rng(options.ShuffleSeed);
  engine.Run(h, k - 1, options.ShuffleSeed != 0 ? &rng : nullptr);
  double low = 0.0, high = 2.0;
  int absorptions = 0;
  for (int p = 0; p < k; ++p)
  {
    low = std::max(low, engine.StepLow[static_cast<size_t>(p)]);
    high = std::min(high, engine.StepHigh[static_cast<size_t>(p)]);
    absorptions += engine.StepAbsorptions[static_cast<size_t>(p)];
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
      if (engine.Find(s) == s)
      {
        roots.push_back(s);
      }
    }
    const auto& area = engine.Area;
    const auto& minVertex = engine.MinVertex;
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
      result.SegmentLabels[s] = id[static_cast<size_t>(engine.Find(s))];
    }
    result.VertexLabels.resize(g.NumberOfVertices);
    for (int v = 0; v < g.NumberOfVertices; ++v)
    {
      result.VertexLabels[v] = result.SegmentLabels[g.VertexSegment[v]];
    }
  }
  return Status::Ok();
}

namespace
{
/// Sweeps h from `start` until the interval of the last run reaches `end` (or h = 1 when `end`
/// > 1): appends (interval low, count) for every run. Returns false when maximumRuns stopped it.
bool SweepRange(const SegmentGraph& graph, double start, double end, int maximumRuns,
  std::vector<CriticalValue>& entries, int& runs)
{
  const int r = graph.NumberOfSegments;
  const int k = graph.NumberOfPoses;
  Engine engine(graph, true);
  double h = start;
  int from = k - 1;
  while (maximumRuns <= 0 || runs < maximumRuns)
  {
    // Steps above `from` are those of the previous run (no decision there changes at h).
    engine.Run(h, from, nullptr);
    ++runs;
    int absorptions = 0;
    double low = 0.0, high = 2.0;
    int highStep = -1;
    for (int p = k - 1; p >= 0; --p)
    {
      absorptions += engine.StepAbsorptions[static_cast<size_t>(p)];
      low = std::max(low, engine.StepLow[static_cast<size_t>(p)]);
      if (engine.StepHigh[static_cast<size_t>(p)] < high)
      {
        high = engine.StepHigh[static_cast<size_t>(p)];
        highStep = p; // the first (highest) step attaining the minimum
      }
    }
    entries.push_back({ low, r - absorptions });
    if (!(high <= 1.0) || high >= end)
    {
      return true;
    }
    h = high;
    engine.RestoreStartOf(highStep);
    from = highStep;
  }
  return false;
}
} // namespace

//------------------------------------------------------------------------------
Status ComputeCriticalH(const SegmentGraph& graph, std::vector<CriticalValue>& values,
  bool* complete, int maximumRuns, int* numberOfRuns, int numberOfThreads)
{
  values.clear();
  const int threads = maximumRuns > 0 ? 1 : ResolveThreadCount(numberOfThreads);
  // Chunks of h, denser near 0 where the breakpoints crowd; each is swept independently and the
  // lists are merged, so the result does not depend on the thread count.
  const int chunks = threads == 1 ? 1 : 64;
  std::vector<std::vector<CriticalValue>> lists(static_cast<size_t>(chunks));
  std::vector<int> runs(static_cast<size_t>(chunks), 0);
  std::vector<char> finished(static_cast<size_t>(chunks), 1);
  auto boundary = [&](int j) {
    if (j >= chunks)
    {
      return 2.0;
    }
    const double t = static_cast<double>(j) / chunks;
    return t * t * t;
  };
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) if (chunks > 1)
  for (int j = 0; j < chunks; ++j)
  {
    finished[static_cast<size_t>(j)] = SweepRange(graph, boundary(j), boundary(j + 1), maximumRuns,
      lists[static_cast<size_t>(j)], runs[static_cast<size_t>(j)]);
  }
  bool done = true;
  int total = 0;
  for (int j = 0; j < chunks; ++j)
  {
    done = done && finished[static_cast<size_t>(j)];
    total += runs[static_cast<size_t>(j)];
    for (const CriticalValue& v : lists[static_cast<size_t>(j)])
    {
      if (!values.empty() && v.H <= values.back().H)
      {
        continue; // the interval holding a chunk boundary, seen by both chunks
      }
      if (values.empty() || values.back().Count != v.Count)
      {
        values.push_back(v);
      }
    }
  }
  if (complete)
  {
    *complete = done;
  }
  if (numberOfRuns)
  {
    *numberOfRuns = total;
  }
  return Status::Ok();
}

//------------------------------------------------------------------------------
namespace
{
/// What a cleaning run at some h gives: the segment count and the interval [Low, High) of the h
/// that give the same run (High capped at 1).
struct Probe
{
  double Low, High;
  int Count;
};

/// The cleaning runs of SolveTargetNumberOfSegments (without labels, counted in the solution)
/// and its answer.
class TargetSearch
{
public:
  TargetSearch(const SegmentGraph& graph, TargetSolution& solution)
    : Graph(graph)
    , Solution(solution)
  {
    this->Options.ComputeLabels = false;
  }

  Status Run(double h, Probe& out)
  {
    CleaningResult run;
    Status s = CleanSegmentGraph(this->Graph, h, run, this->Options);
    ++this->Solution.NumberOfRuns;
    out = { run.IntervalLow, std::min(run.IntervalHigh, 1.0), run.NumberOfSegments };
    if (run.IntervalHigh > 1.0)
    {
      out.High = 1.0;
    }
    return s;
  }

  /// Exact bisection over breakpoints: `lower` is an interval with more segments than the
  /// target, `upper` one with fewer, lower.High <= upper.Low. `found`: a run reached the target
  /// (the solution is then finished).
  Status Bisect(Probe lower, Probe upper, bool& found)
  {
    const int target = this->Solution.Target;
    found = false;
    while (lower.High < upper.Low)
    {
      double mid = lower.High + 0.5 * (upper.Low - lower.High);
      if (!(mid >= lower.High && mid < upper.Low))
      {
        mid = lower.High;
      }
      Probe p;
      const Status s = this->Run(mid, p);
      if (!s)
      {
        return s;
      }
      if (p.Count == target)
      {
        this->Finish(p);
        found = true;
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
    return Status::Ok();
  }

  /// The solution: the middle of the interval of `p`.
  void Finish(const Probe& p)
  {
    TargetSolution& solution = this->Solution;
    solution.Reached = p.Count;
    solution.Exact = p.Count == solution.Target;
    solution.Low = p.Low;
    solution.High = p.High;
    solution.H = p.Low + 0.5 * (p.High - p.Low);
    // The middle must stay inside [Low, High) (or be 1 when the interval ends at 1).
    if (!(solution.H >= p.Low))
    {
      solution.H = p.Low;
    }
  }

private:
  const SegmentGraph& Graph;
  TargetSolution& Solution;
  CleaningOptions Options;
};

/// The critical interval (values[i].H up to the next one, or 1) whose count is nearest to the
/// target; ties: the larger count, then the wider interval, then the first.
int NearestCriticalInterval(const std::vector<CriticalValue>& values, int target)
{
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
  return bestIndex;
}
} // namespace

//------------------------------------------------------------------------------
Status SolveTargetNumberOfSegments(const SegmentGraph& graph, int target, TargetSolution& solution,
  std::vector<CriticalValue>* criticalCache, int numberOfThreads)
{
  solution = TargetSolution();
  solution.Target = target;
  if (target < 1)
  {
    std::ostringstream msg;
    msg << "the target number of segments must be at least 1, got " << target;
    return Status::Error(msg.str());
  }
  TargetSearch search(graph, solution);
  Probe lower, upper;
  Status s = search.Run(0.0, lower);
  if (!s)
  {
    return s;
  }
  if (lower.Count == target)
  {
    search.Finish(lower);
    return Status::Ok();
  }
  s = search.Run(1.0, upper);
  if (!s)
  {
    return s;
  }
  if (upper.Count == target)
  {
    search.Finish(upper);
    return Status::Ok();
  }
  if (lower.Count > target && upper.Count < target)
  {
    bool found = false;
    s = search.Bisect(lower, upper, found);
    if (!s || found)
    {
      return s;
    }
  }
  // The count jumps over the target (or the target is outside [count(1), r]): sweep everything.
  solution.UsedFullSweep = true;
  std::vector<CriticalValue> local;
  std::vector<CriticalValue>& values = criticalCache ? *criticalCache : local;
  if (values.empty())
  {
    int runs = 0;
    s = ComputeCriticalH(graph, values, nullptr, 0, &runs, numberOfThreads);
    if (!s)
    {
      values.clear();
      return s;
    }
    solution.NumberOfRuns += runs;
  }
  const size_t i = static_cast<size_t>(NearestCriticalInterval(values, target));
  search.Finish(Probe{ values[i].H, i + 1 < values.size() ? values[i + 1].H : 1.0, values[i].Count });
  return Status::Ok();
}

//------------------------------------------------------------------------------
Status CleanToTarget(const SegmentGraph& graph, int target, double h, CleaningResult& result,
  TargetSolution& solution, std::vector<CriticalValue>* criticalCache, int numberOfThreads)
{
  solution = TargetSolution();
  if (target > 0)
  {
    Status status =
      SolveTargetNumberOfSegments(graph, target, solution, criticalCache, numberOfThreads);
    if (!status)
    {
      return status;
    }
  }
  else
  {
    solution.H = h;
    solution.Exact = true;
  }
  return CleanSegmentGraph(graph, solution.H, result);
}
} // namespace animseg
