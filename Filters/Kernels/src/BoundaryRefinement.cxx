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
/// The refits of a segment remembered for widening its cached residuals (SegmentFits::Widen).
constexpr int DriftHistory = 4;

/// How far a segment's fit moved at one refit: G = Σ_f D_fᵀ D_f with D_f the change of frame f's
/// transform (4x4), and the square roots of its diagonal (for the rounding margin).
struct Drift
{
  int Version = -1; ///< the fit this drift led to
  Eigen::Matrix4d G = Eigen::Matrix4d::Zero();
  Eigen::Vector4d Scale = Eigen::Vector4d::Zero();
};

/// The affine fits of the segments: their statistics, computed once and then updated by the
/// moves (exact downdate/update), so that a refit only touches the segments that changed; the
/// transforms solved from them; and how far each of the last refits moved a segment's fit. A
/// residual r cached under an earlier fit lies within (√r ± Σ √(x̃ᵀ G x̃))² under the current one,
/// the sum over the refits since (the triangle inequality over all frames).
class SegmentFits
{
public:
  explicit SegmentFits(int segments)
    : Transforms(static_cast<size_t>(segments))
    , Residuals(static_cast<size_t>(segments), 0.0)
    , Version(static_cast<size_t>(segments), 0)
    , Dirty(static_cast<size_t>(segments), 1)
    , PreviousTransforms(static_cast<size_t>(segments))
    , Drifts(static_cast<size_t>(segments))
  {
  }

  int NumberOfSegments() const { return static_cast<int>(this->Transforms.size()); }

  /// Refits the segments that changed and returns the total error (in parallel only when there
  /// are many: a refit is O(frames), and small parallel regions cost more than they save on a
  /// loaded machine).
  double RefitChanged(int threads)
  {
    const int segments = this->NumberOfSegments();
#pragma omp parallel for num_threads(threads) schedule(dynamic, 16) if (segments > 256)
    for (int s = 0; s < segments; ++s)
    {
      if (this->Dirty[s])
      {
        this->Refit(s);
        this->Dirty[s] = 0;
      }
    }
    double error = 0.0;
    for (int s = 0; s < segments; ++s)
    {
      error += this->Residuals[s];
    }
    return error;
  }

  /// `cached` (a residual of `segment` at the vertex x̃ = xh) widened by the segment's drift
  /// since it was computed: an upper bound (complete values only) or a lower bound (partial ones
  /// too: they are at most the full residual). False when the drift is no longer known.
  bool Widen(const CachedResidual& cached, int segment, const Eigen::Vector4d& xh, bool upper,
    double& bound) const
  {
    if ((upper && !cached.Complete) || this->Version[segment] - cached.Fit > DriftHistory)
    {
      return false;
    }
    double shift = 0.0;
    for (int version = cached.Fit + 1; version <= this->Version[segment]; ++version)
    {
      const Drift& d = this->Drifts[segment][version % DriftHistory];
      if (d.Version != version)
      {
        return false;
      }
      // |G_ij| ≤ √(G_ii G_jj), so the form's rounding is far below (Σ_i |x̃_i| √G_ii)².
      const double q = xh.dot(d.G * xh);
      const double scale = xh.cwiseAbs().dot(d.Scale);
      shift += std::sqrt(std::max(0.0, q) + 1e-12 * scale * scale);
    }
    const double root = std::sqrt(cached.Value);
    bound = upper ? (root + shift) * (root + shift)
                  : (root > shift ? (root - shift) * (root - shift) : 0.0);
    return true;
  }

  std::vector<AffineFitStatistics> Statistics;
  std::vector<AffineTransforms> Transforms;
  std::vector<double> Residuals;
  std::vector<int> Version; ///< the refits of each segment so far (cached residuals name theirs)
  std::vector<char> Dirty;  ///< changed since the last refit

private:
  /// Solves segment s's transforms again and records how far they moved.
  void Refit(int s)
  {
    ++this->Version[s];
    this->Residuals[s] = this->Statistics[s].Residual();
    if (this->Statistics[s].IsEmpty())
    {
      return;
    }
    this->PreviousTransforms[s].swap(this->Transforms[s]);
    this->Statistics[s].Solve(this->Transforms[s]);
    if (this->PreviousTransforms[s].size() == this->Transforms[s].size())
    {
      Drift& d = this->Drifts[s][this->Version[s] % DriftHistory];
      d.Version = this->Version[s];
      d.G.setZero();
      for (size_t f = 0; f < this->Transforms[s].size(); ++f)
      {
        const Eigen::Matrix<double, 3, 4> change =
          this->Transforms[s][f] - this->PreviousTransforms[s][f];
        d.G.noalias() += change.transpose() * change;
      }
      d.Scale = d.G.diagonal().cwiseMax(0.0).cwiseSqrt();
    }
  }

  std::vector<AffineTransforms> PreviousTransforms;
  std::vector<std::array<Drift, DriftHistory>> Drifts;
};

/// One run of RefineBoundaries over compact segment ids 0..S−1: the rounds of refits and passes
/// of moves described in BoundaryRefinement.h.
class BoundaryRefiner
{
public:
  BoundaryRefiner(const Trajectories& trajectories, const RefinementMesh& mesh, Labels labels,
    int segments, int threads)
    : Trajectory(trajectories)
    , Mesh(mesh)
    , Adjacency(mesh.Adjacency)
    , Threads(threads)
    , Frames(static_cast<size_t>(trajectories.NumberOfFrames()))
    , Current(std::move(labels))
    , Fits(segments)
    , Cache(trajectories.NumberOfVertices())
    , Gain(static_cast<size_t>(trajectories.NumberOfVertices()), 0.0)
    , Target(static_cast<size_t>(trajectories.NumberOfVertices()), -1)
    , Blocked(static_cast<size_t>(trajectories.NumberOfVertices()), 0)
    , Listed(static_cast<size_t>(trajectories.NumberOfVertices()), 0)
    , OnBoundary(static_cast<size_t>(trajectories.NumberOfVertices()), 0)
  {
  }

  /// The segments' statistics, computed from the trajectories.
  Status ComputeStatistics()
  {
    return AffineFitStatistics::ComputeSegments(this->Trajectory, this->Current,
      this->Fits.NumberOfSegments(), this->Fits.Statistics, this->Threads);
  }

  /// The segments' statistics, moved from `statistics` (indexed by original id).
  void TakeStatistics(std::vector<AffineFitStatistics>& statistics,
    const std::vector<int>& originalId)
  {
    const int segments = this->Fits.NumberOfSegments();
    this->Fits.Statistics.resize(static_cast<size_t>(segments));
    for (int c = 0; c < segments; ++c)
    {
      this->Fits.Statistics[c] = std::move(statistics[originalId[c]]);
    }
  }

  /// The segments' statistics, moved into `statistics` (indexed by original id).
  void GiveStatistics(std::vector<AffineFitStatistics>& statistics,
    const std::vector<int>& originalId)
  {
    const int segments = this->Fits.NumberOfSegments();
    statistics.resize(static_cast<size_t>(segments));
    for (int c = 0; c < segments; ++c)
    {
      statistics[originalId[c]] = std::move(this->Fits.Statistics[c]);
    }
  }

  const Labels& GetLabels() const { return this->Current; }

  /// The rounds, until no vertex moves or after MaximumIterations rounds.
  void Run(const BoundaryRefinementParameters& parameters, BoundaryRefinementResult& result)
  {
    this->FindBoundaryVertices();
    // Whether the passes of the last round ended by the pass cap (candidates may be left).
    bool passesCapped = false;
    while (true)
    {
      // 0. The vertices to evaluate this round.
      this->UpdateBoundaryVertices();
      this->ListRoundVertices(passesCapped);
      // 1. Refit the segments that changed.
      const double error = this->Fits.RefitChanged(this->Threads);
      result.Errors.push_back(error);
      if (result.Iterations >= parameters.MaximumIterations)
      {
        break;
      }
      // 2. Passes of moves under the fixed transforms.
      int passes = 0;
      double roundGain = 0.0;
      const int roundMoves = this->RunPasses(parameters.MaximumPassesPerRound, passes, roundGain);
      passesCapped = !this->Worklist.empty();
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
  }

private:
  // --- The boundary vertices (a neighbour in another segment), ascending: only they can move.
  // A move changes the status of the moved vertex and its ring only (NearMoves, per round).

  bool IsBoundary(int v) const
  {
    for (const int* it = this->Adjacency.Begin(v); it != this->Adjacency.End(v); ++it)
    {
      if (this->Current[*it] != this->Current[v])
      {
        return true;
      }
    }
    return false;
  }

  void FindBoundaryVertices()
  {
    const int n = static_cast<int>(this->Current.size());
    for (int v = 0; v < n; ++v)
    {
      if (this->IsBoundary(v))
      {
        this->OnBoundary[v] = 1;
        this->BoundaryVertices.push_back(v);
      }
    }
  }

  /// The boundary after the last round's moves.
  void UpdateBoundaryVertices()
  {
    if (this->NearMoves.empty())
    {
      return;
    }
    for (const int v : this->NearMoves)
    {
      const char now = this->IsBoundary(v) ? 1 : 0;
      if (now && !this->OnBoundary[v])
      {
        this->BoundaryVertices.push_back(v);
      }
      this->OnBoundary[v] = now;
    }
    this->NearMoves.clear();
    const std::vector<char>& onBoundary = this->OnBoundary;
    this->BoundaryVertices.erase(
      std::remove_if(this->BoundaryVertices.begin(), this->BoundaryVertices.end(),
        [&onBoundary](int v) { return !onBoundary[v]; }),
      this->BoundaryVertices.end());
    std::sort(this->BoundaryVertices.begin(), this->BoundaryVertices.end());
  }

  /// The work list of a round: the boundary vertices in or next to a segment that changed (every
  /// boundary vertex in the first round and after a capped round).
  void ListRoundVertices(bool passesCapped)
  {
    this->Worklist.clear();
    for (const int v : this->BoundaryVertices)
    {
      bool touched = passesCapped || this->Fits.Dirty[this->Current[v]];
      for (const int* it = this->Adjacency.Begin(v); !touched && it != this->Adjacency.End(v);
           ++it)
      {
        touched = this->Fits.Dirty[this->Current[*it]] != 0;
      }
      if (touched)
      {
        this->Worklist.push_back(v);
      }
    }
  }

  // --- Passes under the fixed transforms: each evaluates the vertices of the work list (the
  // round's in the first pass, then those next to a move and the candidates left over), and
  // moves an independent set of candidates in order of decreasing gain.

  /// Returns the moves of the round; `passes` counts the passes that moved vertices, `roundGain`
  /// sums their gains.
  int RunPasses(int maximumPasses, int& passes, double& roundGain)
  {
    int roundMoves = 0;
    while (!this->Worklist.empty() && (maximumPasses <= 0 || passes < maximumPasses))
    {
      const int count = static_cast<int>(this->Worklist.size());
#pragma omp parallel for num_threads(this->Threads) schedule(dynamic, 256) if (count > 4096)
      for (int i = 0; i < count; ++i)
      {
        this->Evaluate(this->Worklist[i]);
      }
      this->ListCandidates();
      const int moves = this->MoveIndependentCandidates(roundGain);
      this->ListNextWork();
      if (moves == 0)
      {
        break;
      }
      roundMoves += moves;
      ++passes;
    }
    return roundMoves;
  }

  /// The evaluated vertices with a move, by decreasing gain (ties: smaller vertex first).
  void ListCandidates()
  {
    this->Candidates.clear();
    for (const int v : this->Worklist)
    {
      if (this->Target[v] >= 0)
      {
        this->Candidates.push_back(v);
      }
    }
    const std::vector<double>& gain = this->Gain;
    std::stable_sort(this->Candidates.begin(), this->Candidates.end(),
      [&gain](int x, int y) { return gain[x] > gain[y] || (gain[x] == gain[y] && x < y); });
  }

  /// Moves the candidates, in order, that are not next to one moved before them.
  int MoveIndependentCandidates(double& roundGain)
  {
    int moves = 0;
    for (const int v : this->Candidates)
    {
      if (this->Blocked[v])
      {
        continue;
      }
      this->SetBlocked(v, 1);
      const int from = this->Current[v], to = this->Target[v];
      this->Fits.Statistics[from].RemoveVertex(v, this->Trajectory, this->MoveScratch);
      this->Fits.Statistics[to].AddVertex(v, this->Trajectory, this->MoveScratch);
      this->Fits.Dirty[from] = this->Fits.Dirty[to] = 1;
      this->Current[v] = to;
      roundGain += this->Gain[v];
      ++moves;
    }
    for (const int v : this->Candidates)
    {
      this->SetBlocked(v, 0);
    }
    return moves;
  }

  /// Marks (or clears) v and its ring.
  void SetBlocked(int v, char blocked)
  {
    this->Blocked[v] = blocked;
    for (const int* it = this->Adjacency.Begin(v); it != this->Adjacency.End(v); ++it)
    {
      this->Blocked[*it] = blocked;
    }
  }

  /// The next pass's work list, ascending: the moved vertices, their rings, and the unmoved
  /// candidates.
  void ListNextWork()
  {
    this->NextWorklist.clear();
    for (const int v : this->Candidates)
    {
      this->Enlist(v);
      if (this->Current[v] == this->Target[v])
      {
        this->NearMoves.push_back(v);
        for (const int* it = this->Adjacency.Begin(v); it != this->Adjacency.End(v); ++it)
        {
          this->Enlist(*it);
          this->NearMoves.push_back(*it);
        }
      }
    }
    for (const int v : this->NextWorklist)
    {
      this->Listed[v] = 0;
    }
    std::sort(this->NextWorklist.begin(), this->NextWorklist.end());
    this->Worklist.swap(this->NextWorklist);
  }

  void Enlist(int v)
  {
    if (!this->Listed[v])
    {
      this->Listed[v] = 1;
      this->NextWorklist.push_back(v);
    }
  }

  // --- The evaluation of one vertex (in parallel: it writes the vertex's Target, Gain and
  // Cache entries only).

  /// Sets Target[v] (−1: no move) and Gain[v] for vertex v under the current transforms.
  void Evaluate(int v)
  {
    this->Target[v] = -1;
    if (!this->KeepsSegmentsWhole(v))
    {
      return;
    }
    const int s = this->Current[v];
    const Eigen::Vector3d x = this->Trajectory.RestPosition(v);
    if (this->StaysPut(v, s, x))
    {
      return;
    }
    const double own = this->Residual(v, x, s, std::numeric_limits<double>::infinity());
    double bestResidual = own;
    int best = -1;
    // Distinct other labels of the ring, ascending (ties go to the smaller id).
    int lastTried = -1;
    while (true)
    {
      int t = std::numeric_limits<int>::max();
      for (const int* it = this->Adjacency.Begin(v); it != this->Adjacency.End(v); ++it)
      {
        const int l = this->Current[*it];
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
      const double r = this->Residual(v, x, t, bestResidual);
      if (r < bestResidual)
      {
        bestResidual = r;
        best = t;
      }
    }
    if (best >= 0)
    {
      this->Target[v] = best;
      this->Gain[v] = own - bestResidual;
    }
  }

  /// Whether v may leave its segment (see BoundaryRefinement.h): a movable boundary vertex whose
  /// neighbours in its own segment are one non-empty arc of its link.
  bool KeepsSegmentsWhole(int v) const
  {
    if (!this->Mesh.Movable[v])
    {
      return false;
    }
    const int s = this->Current[v];
    int same = 0;
    bool boundary = false;
    for (const int* it = this->Adjacency.Begin(v); it != this->Adjacency.End(v); ++it)
    {
      if (this->Current[*it] == s)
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
      return false;
    }
    int internal = 0;
    for (int i = this->Mesh.LinkOffsets[v]; i < this->Mesh.LinkOffsets[v + 1]; ++i)
    {
      if (this->Current[this->Mesh.Link[i].first] == s &&
        this->Current[this->Mesh.Link[i].second] == s)
      {
        ++internal;
      }
    }
    return internal == same - 1; // else the same-segment neighbours are not one arc
  }

  /// Vertex v's residual under `segment`'s transforms. The sum stops once it reaches `bound`
  /// (the best so far: a candidate above it could not win, exact); cached per fit.
  double Residual(int v, const Eigen::Vector3d& x, int segment, double bound)
  {
    CachedResidual* entry = this->Cache.Slot(v, segment);
    const int version = this->Fits.Version[segment];
    if (entry->Segment == segment && entry->Fit == version &&
      (entry->Complete || entry->Value >= bound))
    {
      return entry->Value;
    }
    const AffineTransforms& fit = this->Fits.Transforms[segment];
    const size_t frames = std::min(this->Frames, fit.size());
    const double value = this->Trajectory.Read(
      v, [&](const auto* y) { return VertexResidual(x, y, frames, fit, bound); });
    *entry = CachedResidual{ segment, version, value, value < bound };
    return value;
  }

  /// True when the cached residuals already show, with a margin far above rounding, that every
  /// neighbouring segment predicts v worse than its own s: the evaluation would find no move.
  bool StaysPut(int v, int s, const Eigen::Vector3d& x) const
  {
    const Eigen::Vector4d xh(x[0], x[1], x[2], 1.0);
    double ownUpper;
    if (!this->CachedBound(v, s, xh, true, ownUpper))
    {
      return false;
    }
    const double absolute = 1e-12 * static_cast<double>(this->Frames) * xh.squaredNorm();
    // Each neighbouring segment once (a ring has a few segments, each on several neighbours).
    constexpr int remembered = 8;
    int checked[remembered];
    int numberChecked = 0;
    for (const int* it = this->Adjacency.Begin(v); it != this->Adjacency.End(v); ++it)
    {
      const int t = this->Current[*it];
      if (t == s || std::find(checked, checked + numberChecked, t) != checked + numberChecked)
      {
        continue;
      }
      double lower;
      if (!this->CachedBound(v, t, xh, false, lower) ||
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
  }

  /// Vertex v's cached residual of `segment` widened by the segment's drift since (an upper or a
  /// lower bound, SegmentFits::Widen); false when there is no such value.
  bool CachedBound(int v, int segment, const Eigen::Vector4d& xh, bool upper, double& bound) const
  {
    const CachedResidual* cached = this->Cache.Find(v, segment);
    return cached && this->Fits.Widen(*cached, segment, xh, upper, bound);
  }

  const Trajectories& Trajectory;
  const RefinementMesh& Mesh;
  const VertexAdjacency& Adjacency;
  const int Threads;
  const size_t Frames;
  Labels Current; ///< the segment of each vertex
  SegmentFits Fits;
  // The residuals of a vertex under the transforms of its own and neighbouring segments stay
  // valid until those segments are refit (Fits.Version counts the refits): the later passes of a
  // round, and the later rounds for segments that did not change, evaluate the same vertices
  // again under the same transforms.
  ResidualCache Cache;
  std::vector<double> Gain; ///< of the move of each vertex to its Target
  std::vector<int> Target;  ///< the segment each vertex would move to, −1: none
  std::vector<int> Candidates, Worklist, NextWorklist;
  std::vector<char> Blocked; ///< next to a vertex moved in this pass
  std::vector<char> Listed;  ///< in NextWorklist
  std::vector<double> MoveScratch;
  std::vector<char> OnBoundary;
  std::vector<int> BoundaryVertices, NearMoves;
};

/// The checks of Refine's arguments that need no compaction of the labels.
Status CheckRefinementInput(const Trajectories& trajectories, const RefinementMesh& mesh,
  const Labels& labels, int maximumIterations)
{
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
  return Status::Ok();
}

/// Statistics by segment id need the labels 0..S−1 and, when given, one statistics per segment
/// with the trajectories' frames.
Status CheckStatisticsById(const Trajectories& trajectories, const Labels& labels, int segments,
  const std::vector<AffineFitStatistics>& statistics)
{
  const bool given = !statistics.empty();
  const int largest = labels.size() > 0 ? labels.maxCoeff() : -1;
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
  return Status::Ok();
}

/// RefineBoundaries; with `statisticsById`, `statistics` is handed in (when not empty) and out
/// by segment id.
Status Refine(const Trajectories& trajectories, const RefinementMesh& mesh, const Labels& labels,
  const BoundaryRefinementParameters& parameters, Labels& refined,
  BoundaryRefinementResult& result, std::vector<AffineFitStatistics>& statistics,
  int numberOfThreads, bool statisticsById)
{
  Status status = CheckRefinementInput(trajectories, mesh, labels, parameters.MaximumIterations);
  if (!status)
  {
    return status;
  }
  const int threads = ResolveThreadCount(numberOfThreads);
  const int n = trajectories.NumberOfVertices();
  // Work on compact ids 0..S−1 (any non-negative input ids, however large), mapped back at the end.
  Labels current = labels;
  const int segments = CompactLabels(current);
  std::vector<int> originalId(static_cast<size_t>(segments), 0);
  for (int v = 0; v < n; ++v)
  {
    originalId[current[v]] = labels[v];
  }
  if (statisticsById)
  {
    status = CheckStatisticsById(trajectories, labels, segments, statistics);
    if (!status)
    {
      return status;
    }
  }

  result = BoundaryRefinementResult();
  BoundaryRefiner refiner(trajectories, mesh, std::move(current), segments, threads);
  if (!statistics.empty())
  {
    refiner.TakeStatistics(statistics, originalId);
  }
  else
  {
    status = refiner.ComputeStatistics();
    if (!status)
    {
      return status;
    }
  }
  refiner.Run(parameters, result);
  refined.resize(n);
  for (int v = 0; v < n; ++v)
  {
    refined[v] = originalId[refiner.GetLabels()[v]];
  }
  if (statisticsById)
  {
    refiner.GiveStatistics(statistics, originalId);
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
