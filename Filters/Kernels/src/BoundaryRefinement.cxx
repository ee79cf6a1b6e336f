#include "animseg/BoundaryRefinement.h"

#include "AnimationChecks.h"
#include "animseg/AffineFit.h"
#include "animseg/MeshTopology.h"
#include "animseg/Threads.h"
#include "animseg/Trajectories.h"

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>
#include <string>

namespace animseg
{
namespace
{
int Root(std::vector<int>& parent, int x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/// The two vertices of triangle f other than v (false when the triangle is degenerate at v).
bool Opposite(const Triangles& triangles, int f, int v, int& a, int& b)
{
  const int t0 = triangles(f, 0), t1 = triangles(f, 1), t2 = triangles(f, 2);
  if (t0 == v)
  {
    a = t1;
    b = t2;
  }
  else if (t1 == v)
  {
    a = t2;
    b = t0;
  }
  else
  {
    a = t0;
    b = t1;
  }
  return a != b && a != v && b != v;
}

bool IsManifoldRing(int v, const VertexAdjacency& adjacency, const VertexTriangles& incident,
  const Triangles& triangles)
{
  const int L = adjacency.Degree(v);
  const int T = incident.Offsets[v + 1] - incident.Offsets[v];
  const bool cycle = (T == L && L >= 3);
  const bool path = (T == L - 1 && L >= 2);
  if (!cycle && !path)
  {
    return false;
  }
  std::vector<int> degree(static_cast<size_t>(L), 0);
  std::vector<int> parent(static_cast<size_t>(L));
  std::iota(parent.begin(), parent.end(), 0);
  const int* ring = adjacency.Begin(v);
  int components = L;
  for (int i = incident.Offsets[v]; i < incident.Offsets[v + 1]; ++i)
  {
    int a, b;
    if (!Opposite(triangles, incident.Triangles[i], v, a, b))
    {
      return false;
    }
    const int ia = static_cast<int>(std::lower_bound(ring, ring + L, a) - ring);
    const int ib = static_cast<int>(std::lower_bound(ring, ring + L, b) - ring);
    if (++degree[ia] > 2 || ++degree[ib] > 2)
    {
      return false;
    }
    const int ra = Root(parent, ia), rb = Root(parent, ib);
    if (ra != rb)
    {
      parent[ra] = rb;
      --components;
    }
  }
  return components == 1;
}

/// The residual of a vertex under one fit of a segment; when Complete is false, Value is a sum
/// stopped at a bound (at least that bound).
struct CachedResidual
{
  int Segment = -1;
  int Fit = -1;
  double Value = 0.0;
  bool Complete = false;
};

/// A few CachedResidual entries per vertex (its own segment and one to three neighbouring ones
/// is the common case); each vertex's entries are touched only by the thread evaluating it.
class ResidualCache
{
public:
  explicit ResidualCache(int numberOfVertices)
    : Entries(static_cast<size_t>(numberOfVertices) * PerVertex)
  {
  }

  /// Vertex v's entry of `segment`, or null.
  const CachedResidual* Find(int v, int segment) const
  {
    const CachedResidual* entries = this->Entries.data() + static_cast<size_t>(v) * PerVertex;
    for (int i = 0; i < PerVertex; ++i)
    {
      if (entries[i].Segment == segment)
      {
        return &entries[i];
      }
    }
    return nullptr;
  }

  /// The entry to hold vertex v's value of `segment`: its entry, else an unused one, else a
  /// fixed one.
  CachedResidual* Slot(int v, int segment)
  {
    CachedResidual* entries = this->Entries.data() + static_cast<size_t>(v) * PerVertex;
    for (int i = 0; i < PerVertex; ++i)
    {
      if (entries[i].Segment == segment)
      {
        return &entries[i];
      }
    }
    for (int i = 0; i < PerVertex; ++i)
    {
      if (entries[i].Segment < 0)
      {
        return &entries[i];
      }
    }
    return &entries[segment % PerVertex];
  }

private:
  static constexpr int PerVertex = 4;
  std::vector<CachedResidual> Entries;
};

Status CheckLabels(int n, const Labels& labels)
{
  if (labels.size() != n)
  {
    return Status::Error("the segmentation has " + std::to_string(labels.size()) +
      " labels but the mesh has " + std::to_string(n) + " vertices");
  }
  for (int v = 0; v < n; ++v)
  {
    if (labels[v] < 0)
    {
      return Status::Error(
        "vertex " + std::to_string(v) + " has a negative segment id " + std::to_string(labels[v]));
    }
  }
  return Status::Ok();
}
} // namespace

std::vector<char> ManifoldRingVertices(int numberOfVertices, const Triangles& triangles)
{
  RefinementMesh mesh;
  if (!BuildRefinementMesh(numberOfVertices, triangles, mesh, 1))
  {
    return std::vector<char>(static_cast<size_t>(std::max(0, numberOfVertices)), 0);
  }
  return mesh.Movable;
}

Status BuildRefinementMesh(
  int numberOfVertices, const Triangles& triangles, RefinementMesh& mesh, int numberOfThreads)
{
  const int n = numberOfVertices;
  const Status status = CheckTriangleIndices(triangles, n);
  if (!status)
  {
    return status;
  }
  mesh.Adjacency = BuildVertexAdjacency(n, triangles);
  const VertexTriangles incident = BuildVertexTriangles(n, triangles);
  mesh.LinkOffsets = incident.Offsets;
  mesh.Link.resize(incident.Triangles.size());
  mesh.Movable.assign(static_cast<size_t>(n), 0);
  const int threads = ResolveThreadCount(numberOfThreads);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1024)
  for (int v = 0; v < n; ++v)
  {
    mesh.Movable[v] = IsManifoldRing(v, mesh.Adjacency, incident, triangles) ? 1 : 0;
    for (int i = incident.Offsets[v]; i < incident.Offsets[v + 1]; ++i)
    {
      Opposite(triangles, incident.Triangles[i], v, mesh.Link[i].first, mesh.Link[i].second);
    }
  }
  return Status::Ok();
}

Status RefineBoundaries(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& labels, const BoundaryRefinementParameters& parameters, Labels& refined,
  BoundaryRefinementResult& result, int numberOfThreads)
{
  Trajectories trajectories;
  const Status status = trajectories.Assign(rest, frames, numberOfThreads);
  if (!status)
  {
    return status;
  }
  return RefineBoundaries(
    trajectories, triangles, labels, parameters, refined, result, numberOfThreads);
}

Status RefineBoundaries(const Trajectories& trajectories, const Triangles& triangles,
  const Labels& labels, const BoundaryRefinementParameters& parameters, Labels& refined,
  BoundaryRefinementResult& result, int numberOfThreads)
{
  RefinementMesh mesh;
  const Status status =
    BuildRefinementMesh(trajectories.NumberOfVertices(), triangles, mesh, numberOfThreads);
  if (!status)
  {
    return status;
  }
  return RefineBoundaries(trajectories, mesh, labels, parameters, refined, result, numberOfThreads);
}

namespace
{
/// RefineBoundaries; with `statisticsById`, `statistics` is handed in (when not empty) and out
/// by segment id.
Status Refine(const Trajectories& trajectories, const RefinementMesh& mesh, const Labels& labels,
  const BoundaryRefinementParameters& parameters, Labels& refined,
  BoundaryRefinementResult& result, std::vector<AffineFitStatistics>& statistics,
  int numberOfThreads, bool statisticsById)
{
  const int maximumIterations = parameters.MaximumIterations;
  const int maximumPassesPerRound = parameters.MaximumPassesPerRound;
  const int n = trajectories.NumberOfVertices();
  if (mesh.NumberOfVertices() != n)
  {
    return Status::Error("the refinement mesh has " + std::to_string(mesh.NumberOfVertices()) +
      " vertices but the trajectories have " + std::to_string(n));
  }
  Status status = CheckLabels(n, labels);
  if (!status)
  {
    return status;
  }
  if (maximumIterations < 0)
  {
    return Status::Error("the maximum number of iterations must be non-negative, got " +
      std::to_string(maximumIterations));
  }
  const int threads = ResolveThreadCount(numberOfThreads);
  const size_t frames = static_cast<size_t>(trajectories.NumberOfFrames());
  // Work on compact ids 0..S−1 (any non-negative input ids, however large), mapped back at the end.
  Labels current = labels;
  const int segments = CompactLabels(current);
  std::vector<int> originalId(static_cast<size_t>(segments), 0);
  for (int v = 0; v < n; ++v)
  {
    originalId[current[v]] = labels[v];
  }
  const bool given = !statistics.empty();
  if (statisticsById)
  {
    const int largest = n > 0 ? labels.maxCoeff() : -1;
    if (largest != segments - 1 || (given && static_cast<int>(statistics.size()) != segments))
    {
      return Status::Error("statistics by segment id need labels 0.." +
        std::to_string(segments - 1) + " (got ids up to " + std::to_string(largest) +
        ") and one statistics per segment (got " + std::to_string(statistics.size()) + ")");
    }
    for (const AffineFitStatistics& segment : statistics)
    {
      if (segment.NumberOfFrames() != static_cast<int>(trajectories.NumberOfFrames()))
      {
        return Status::Error("the given statistics have " +
          std::to_string(segment.NumberOfFrames()) + " frames, the trajectories " +
          std::to_string(trajectories.NumberOfFrames()));
      }
    }
  }

  const VertexAdjacency& adjacency = mesh.Adjacency;
  const std::vector<char>& movable = mesh.Movable;

  result = BoundaryRefinementResult();
  std::vector<AffineFitStatistics> stats;
  std::vector<AffineTransforms> transforms(static_cast<size_t>(segments));
  std::vector<double> residuals(static_cast<size_t>(segments), 0.0);
  std::vector<double> gain(static_cast<size_t>(n), 0.0);
  std::vector<int> target(static_cast<size_t>(n), -1);
  std::vector<int> candidates, worklist, nextWorklist;
  std::vector<char> blocked(static_cast<size_t>(n), 0);
  std::vector<char> listed(static_cast<size_t>(n), 0);
  std::vector<double> moveScratch;
  // The residuals of a vertex under the transforms of its own and neighbouring segments stay
  // valid until those segments are refit (fitVersion counts the refits): the later passes of a
  // round, and the later rounds for segments that did not change, evaluate the same vertices
  // again under the same transforms.
  ResidualCache cache(n);
  std::vector<int> fitVersion(static_cast<size_t>(segments), 0);

  // How far each segment's fit moved at each of its last refits: G = Σ_f D_fᵀ D_f with D_f the
  // change of frame f's transform (4x4; and the square roots of its diagonal, for the rounding
  // margin). A residual r cached under an earlier fit lies within (√r ± Σ √(x̃ᵀ G x̃))² under the
  // current one, the sum over the refits since (the triangle inequality over all frames).
  constexpr int driftHistory = 4;
  struct Drift
  {
    int Version = -1; ///< the fit this drift led to
    Eigen::Matrix4d G = Eigen::Matrix4d::Zero();
    Eigen::Vector4d Scale = Eigen::Vector4d::Zero();
  };
  std::vector<AffineTransforms> previousFit(static_cast<size_t>(segments));
  std::vector<std::array<Drift, driftHistory>> drifts(static_cast<size_t>(segments));
  // Vertex v's cached residual of `segment`, widened by the segment's drift since it was
  // computed: an upper bound (complete values only) or a lower bound (partial ones too: they are
  // at most the full residual). False when there is no such value.
  auto cachedBound = [&](int v, int segment, const Eigen::Vector4d& xh, bool upper,
                       double& bound) {
    const CachedResidual* e = cache.Find(v, segment);
    if (!e || (upper && !e->Complete) || fitVersion[segment] - e->Fit > driftHistory)
    {
      return false;
    }
    double shift = 0.0;
    for (int version = e->Fit + 1; version <= fitVersion[segment]; ++version)
    {
      const Drift& d = drifts[segment][version % driftHistory];
      if (d.Version != version)
      {
        return false;
      }
      // |G_ij| ≤ √(G_ii G_jj), so the form's rounding is far below (Σ_i |x̃_i| √G_ii)².
      const double q = xh.dot(d.G * xh);
      const double scale = xh.cwiseAbs().dot(d.Scale);
      shift += std::sqrt(std::max(0.0, q) + 1e-12 * scale * scale);
    }
    const double root = std::sqrt(e->Value);
    bound = upper ? (root + shift) * (root + shift)
                  : (root > shift ? (root - shift) * (root - shift) : 0.0);
    return true;
  };
  // True when the cached residuals already show, with a margin far above rounding, that every
  // neighbouring segment predicts v worse than its own: the evaluation would find no move.
  auto staysPut = [&](int v, int s, const Eigen::Vector3d& x) {
    const Eigen::Vector4d xh(x[0], x[1], x[2], 1.0);
    double ownUpper;
    if (!cachedBound(v, s, xh, true, ownUpper))
    {
      return false;
    }
    const double absolute = 1e-12 * static_cast<double>(frames) * xh.squaredNorm();
    // Each neighbouring segment once (a ring has a few segments, each on several neighbours).
    constexpr int remembered = 8;
    int checked[remembered];
    int numberChecked = 0;
    for (const int* it = adjacency.Begin(v); it != adjacency.End(v); ++it)
    {
      const int t = current[*it];
      if (t == s || std::find(checked, checked + numberChecked, t) != checked + numberChecked)
      {
        continue;
      }
      double lower;
      if (!cachedBound(v, t, xh, false, lower) ||
        !(lower > ownUpper + 1e-9 * (ownUpper + lower) + absolute))
      {
        return false;
      }
      if (numberChecked < remembered)
      {
        checked[numberChecked++] = t;
      }
    }
    return true;
  };

  // Sets target[v] (−1: no move) and gain[v] for vertex v under the current transforms.
  auto evaluate = [&](int v) {
    target[v] = -1;
    if (!movable[v])
    {
      return;
    }
    const int s = current[v];
    int same = 0;
    bool boundary = false;
    for (const int* it = adjacency.Begin(v); it != adjacency.End(v); ++it)
    {
      if (current[*it] == s)
      {
        ++same;
      }
      else
      {
        boundary = true;
      }
    }
    if (!boundary || same == 0)
    {
      return;
    }
    int internal = 0;
    for (int i = mesh.LinkOffsets[v]; i < mesh.LinkOffsets[v + 1]; ++i)
    {
      if (current[mesh.Link[i].first] == s && current[mesh.Link[i].second] == s)
      {
        ++internal;
      }
    }
    if (internal != same - 1)
    {
      return; // the same-segment neighbours are not one arc
    }
    const Eigen::Vector3d x = trajectories.RestPosition(v);
    if (staysPut(v, s, x))
    {
      return;
    }
    // A candidate's sum stops once it reaches the best so far: it could not win (exact).
    auto residual = [&](int segment, double bound) {
      CachedResidual* entry = cache.Slot(v, segment);
      if (entry->Segment == segment && entry->Fit == fitVersion[segment] &&
        (entry->Complete || entry->Value >= bound))
      {
        return entry->Value;
      }
      const AffineTransforms& fit = transforms[segment];
      const double value = trajectories.Read(v, [&](const auto* y) {
        return VertexResidual(x, y, std::min(frames, fit.size()), fit, bound);
      });
      *entry = CachedResidual{ segment, fitVersion[segment], value, value < bound };
      return value;
    };
    const double own = residual(s, std::numeric_limits<double>::infinity());
    double bestResidual = own;
    int best = -1;
    // Distinct other labels of the ring, ascending (ties go to the smaller id).
    int lastTried = -1;
    while (true)
    {
      int t = std::numeric_limits<int>::max();
      for (const int* it = adjacency.Begin(v); it != adjacency.End(v); ++it)
      {
        const int l = current[*it];
        if (l != s && l > lastTried && l < t)
        {
          t = l;
        }
      }
      if (t == std::numeric_limits<int>::max())
      {
        break;
      }
      lastTried = t;
      const double r = residual(t, bestResidual);
      if (r < bestResidual)
      {
        bestResidual = r;
        best = t;
      }
    }
    if (best >= 0)
    {
      target[v] = best;
      gain[v] = own - bestResidual;
    }
  };

  // The statistics are computed once, then updated by the moves (exact downdate/update), so a
  // pass costs O(vertices near the last moves * frames) and a refit only touches the segments
  // that changed.
  if (given)
  {
    stats.resize(static_cast<size_t>(segments));
    for (int c = 0; c < segments; ++c)
    {
      stats[c] = std::move(statistics[originalId[c]]);
    }
  }
  else
  {
    status = AffineFitStatistics::ComputeSegments(trajectories, current, segments, stats, threads);
    if (!status)
    {
      return status;
    }
  }
  std::vector<char> dirty(static_cast<size_t>(segments), 1);
  // The boundary vertices (a neighbour in another segment), ascending: only they can move. A
  // move changes the status of the moved vertex and its ring only (nearMoves, per round).
  auto isBoundary = [&](int v) {
    for (const int* it = adjacency.Begin(v); it != adjacency.End(v); ++it)
    {
      if (current[*it] != current[v])
      {
        return true;
      }
    }
    return false;
  };
  std::vector<char> onBoundary(static_cast<size_t>(n), 0);
  std::vector<int> boundaryVertices, nearMoves;
  for (int v = 0; v < n; ++v)
  {
    if (isBoundary(v))
    {
      onBoundary[v] = 1;
      boundaryVertices.push_back(v);
    }
  }
  // Whether the passes of the last round ended by the pass cap (candidates may be left).
  bool passesCapped = false;
  while (true)
  {
    // 0. The vertices to evaluate this round: the boundary vertices in or next to a segment
    // that changed (every boundary vertex in the first round and after a capped round).
    if (!nearMoves.empty())
    {
      for (const int v : nearMoves)
      {
        const char now = isBoundary(v) ? 1 : 0;
        if (now && !onBoundary[v])
        {
          boundaryVertices.push_back(v);
        }
        onBoundary[v] = now;
      }
      nearMoves.clear();
      boundaryVertices.erase(std::remove_if(boundaryVertices.begin(), boundaryVertices.end(),
                               [&onBoundary](int v) { return !onBoundary[v]; }),
        boundaryVertices.end());
      std::sort(boundaryVertices.begin(), boundaryVertices.end());
    }
    worklist.clear();
    for (const int v : boundaryVertices)
    {
      bool touched = passesCapped || dirty[current[v]];
      for (const int* it = adjacency.Begin(v); !touched && it != adjacency.End(v); ++it)
      {
        touched = dirty[current[*it]] != 0;
      }
      if (touched)
      {
        worklist.push_back(v);
      }
    }
    // 1. Refit the segments that changed (in parallel only when there are many: a refit is
    // O(frames), and small parallel regions cost more than they save on a loaded machine).
#pragma omp parallel for num_threads(threads) schedule(dynamic, 16) if (segments > 256)
    for (int s = 0; s < segments; ++s)
    {
      if (dirty[s])
      {
        ++fitVersion[s];
        residuals[s] = stats[s].Residual();
        if (!stats[s].IsEmpty())
        {
          previousFit[s].swap(transforms[s]);
          stats[s].Solve(transforms[s]);
          if (previousFit[s].size() == transforms[s].size())
          {
            Drift& d = drifts[s][fitVersion[s] % driftHistory];
            d.Version = fitVersion[s];
            d.G.setZero();
            for (size_t f = 0; f < transforms[s].size(); ++f)
            {
              const Eigen::Matrix<double, 3, 4> change = transforms[s][f] - previousFit[s][f];
              d.G.noalias() += change.transpose() * change;
            }
            d.Scale = d.G.diagonal().cwiseMax(0.0).cwiseSqrt();
          }
        }
        dirty[s] = 0;
      }
    }
    double error = 0.0;
    for (int s = 0; s < segments; ++s)
    {
      error += residuals[s];
    }
    result.Errors.push_back(error);
    if (result.Iterations >= maximumIterations)
    {
      break;
    }

    // 2. Passes under the fixed transforms: each evaluates the vertices of the work list (the
    // round's in the first pass, then those next to a move and the candidates left over), and
    // moves an independent set of candidates in order of decreasing gain.
    int roundMoves = 0, passes = 0;
    double roundGain = 0.0;
    while (!worklist.empty() && (maximumPassesPerRound <= 0 || passes < maximumPassesPerRound))
    {
      const int count = static_cast<int>(worklist.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256) if (count > 4096)
      for (int i = 0; i < count; ++i)
      {
        evaluate(worklist[i]);
      }
      candidates.clear();
      for (const int v : worklist)
      {
        if (target[v] >= 0)
        {
          candidates.push_back(v);
        }
      }
      std::stable_sort(candidates.begin(), candidates.end(),
        [&gain](int x, int y) { return gain[x] > gain[y] || (gain[x] == gain[y] && x < y); });
      nextWorklist.clear();
      auto enlist = [&](int v) {
        if (!listed[v])
        {
          listed[v] = 1;
          nextWorklist.push_back(v);
        }
      };
      int moves = 0;
      for (const int v : candidates)
      {
        if (blocked[v])
        {
          continue;
        }
        blocked[v] = 1;
        for (const int* it = adjacency.Begin(v); it != adjacency.End(v); ++it)
        {
          blocked[*it] = 1;
        }
        const int from = current[v], to = target[v];
        stats[from].RemoveVertex(v, trajectories, moveScratch);
        stats[to].AddVertex(v, trajectories, moveScratch);
        dirty[from] = dirty[to] = 1;
        current[v] = to;
        roundGain += gain[v];
        ++moves;
      }
      // Next work list: the moved vertices, their rings, and the unmoved candidates.
      for (const int v : candidates)
      {
        if (current[v] == target[v])
        {
          enlist(v);
          nearMoves.push_back(v);
          for (const int* it = adjacency.Begin(v); it != adjacency.End(v); ++it)
          {
            enlist(*it);
            nearMoves.push_back(*it);
          }
        }
        else
        {
          enlist(v);
        }
      }
      for (const int v : candidates)
      {
        blocked[v] = 0;
        for (const int* it = adjacency.Begin(v); it != adjacency.End(v); ++it)
        {
          blocked[*it] = 0;
        }
      }
      for (const int v : nextWorklist)
      {
        listed[v] = 0;
      }
      std::sort(nextWorklist.begin(), nextWorklist.end());
      worklist.swap(nextWorklist);
      if (moves == 0)
      {
        break;
      }
      roundMoves += moves;
      ++passes;
    }
    passesCapped = !worklist.empty();
    if (roundMoves == 0)
    {
      result.Converged = true;
      break;
    }
    result.FixedTransformErrors.push_back(error - roundGain);
    result.MovesPerRound.push_back(roundMoves);
    result.PassesPerRound.push_back(passes);
    result.MovedVertices += roundMoves;
    ++result.Iterations;
  }
  refined.resize(n);
  for (int v = 0; v < n; ++v)
  {
    refined[v] = originalId[current[v]];
  }
  if (statisticsById)
  {
    statistics.resize(static_cast<size_t>(segments));
    for (int c = 0; c < segments; ++c)
    {
      statistics[originalId[c]] = std::move(stats[c]);
    }
  }
  return Status::Ok();
}
} // namespace

Status RefineBoundaries(const Trajectories& trajectories, const RefinementMesh& mesh,
  const Labels& labels, const BoundaryRefinementParameters& parameters, Labels& refined,
  BoundaryRefinementResult& result, int numberOfThreads)
{
  std::vector<AffineFitStatistics> statistics;
  return Refine(
    trajectories, mesh, labels, parameters, refined, result, statistics, numberOfThreads, false);
}

Status RefineBoundaries(const Trajectories& trajectories, const RefinementMesh& mesh,
  const Labels& labels, const BoundaryRefinementParameters& parameters, Labels& refined,
  BoundaryRefinementResult& result, std::vector<AffineFitStatistics>& statistics,
  int numberOfThreads)
{
  return Refine(
    trajectories, mesh, labels, parameters, refined, result, statistics, numberOfThreads, true);
}


Status RefineBoundaries(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& labels, int maximumIterations, Labels& refined, BoundaryRefinementResult& result,
  int numberOfThreads)
{
  BoundaryRefinementParameters parameters;
  parameters.MaximumIterations = maximumIterations;
  return RefineBoundaries(
    rest, frames, triangles, labels, parameters, refined, result, numberOfThreads);
}
} // namespace animseg
