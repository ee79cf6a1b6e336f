#include "animseg/PoseClustering.h"

#include "AnimationChecks.h"
#include "animseg/Threads.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <sstream>
#include <utility>

namespace animseg
{
//------------------------------------------------------------------------------
Status PoseClusteringTopology::Build(int numberOfVertices, const Triangles& triangles)
{
  if (numberOfVertices < 1)
  {
    return Status::Error("the mesh has no vertices");
  }
  const Status indices = CheckTriangleIndices(triangles, numberOfVertices);
  if (!indices)
  {
    return indices;
  }
  this->Adjacency = BuildVertexAdjacency(numberOfVertices, triangles);
  this->ComponentCount = ConnectedComponents(this->Adjacency, this->Components);
  this->LowerDegree.resize(static_cast<size_t>(numberOfVertices));
  for (int v = 0; v < numberOfVertices; ++v)
  {
    this->LowerDegree[v] = static_cast<int>(
      std::lower_bound(this->Adjacency.Begin(v), this->Adjacency.End(v), v) - this->Adjacency.Begin(v));
  }
  return Status::Ok();
}

namespace
{
/// The per-pose inputs in flat form.
struct Problem
{
  const VertexAdjacency* Adjacency = nullptr;
  int N = 0;
  int D = 0;
  const double* F = nullptr; ///< N*D, vertex-major: the caller's, or Copy's
  std::vector<double> Copy;  ///< the feature in that layout, when the caller's is not
  std::vector<double> W;     ///< N

  const double* Feature(int v) const { return this->F + static_cast<size_t>(v) * this->D; }
  double Distance2(int v, const double* reference) const
  {
    const double* f = this->Feature(v);
    double sum = 0.0;
    for (int k = 0; k < this->D; ++k)
    {
      const double t = f[k] - reference[k];
      sum += t * t;
    }
    return sum;
  }
};

/// A vertex set's weighted total, weighted mean feature and sum of squared deviations from it.
struct ClusterStatistics
{
  double Weight = 0.0;
  double Sse = 0.0;
  std::vector<double> Mean; ///< D
  /// For D = 3: the lower triangle of the weighted covariance Σ w (f − mean)(f − mean)ᵀ, summed
  /// in member order (00, 10, 20, 11, 21, 22), for the projection of a split.
  double Covariance[6] = {};

  /// Sums the members in their order, divides, then sums the squared deviations from the mean
  /// (a second pass over the set).
  void Compute(const Problem& problem, const std::vector<int>& members)
  {
    if (problem.D == 3)
    {
      this->ComputeRotationVector(problem, members);
      return;
    }
    const int d = problem.D;
    this->Weight = 0.0;
    this->Mean.assign(static_cast<size_t>(d), 0.0);
    for (const int v : members)
    {
      const double w = problem.W[v];
      const double* f = problem.Feature(v);
      this->Weight += w;
      for (int k = 0; k < d; ++k)
      {
        this->Mean[k] += w * f[k];
      }
    }
    for (int k = 0; k < d; ++k)
    {
      this->Mean[k] /= this->Weight;
    }
    this->Sse = 0.0;
    for (const int v : members)
    {
      this->Sse += problem.W[v] * problem.Distance2(v, this->Mean.data());
    }
  }

private:
  /// Compute for d = 3 (the rotation vector): the same operations in the same order, on local
  /// variables that stay in registers (the vector's entries were reloaded and stored at every
  /// member). The second pass also sums the covariance that a split of the set projects on, with
  /// the same deviations: a split's own pass for it cost a tenth of the clustering.
  void ComputeRotationVector(const Problem& problem, const std::vector<int>& members)
  {
    double weight = 0.0, s0 = 0.0, s1 = 0.0, s2 = 0.0;
    for (const int v : members)
    {
      const double w = problem.W[v];
      const double* f = problem.Feature(v);
      weight += w;
      s0 += w * f[0];
      s1 += w * f[1];
      s2 += w * f[2];
    }
    const double m0 = s0 / weight, m1 = s1 / weight, m2 = s2 / weight;
    double sse = 0.0;
    double c00 = 0.0, c10 = 0.0, c20 = 0.0, c11 = 0.0, c21 = 0.0, c22 = 0.0;
    for (const int v : members)
    {
      const double* f = problem.Feature(v);
      const double w = problem.W[v];
      const double t0 = f[0] - m0, t1 = f[1] - m1, t2 = f[2] - m2;
      double distance2 = 0.0;
      distance2 += t0 * t0;
      distance2 += t1 * t1;
      distance2 += t2 * t2;
      sse += w * distance2;
      c00 += t0 * (w * t0);
      c10 += t0 * (w * t1);
      c20 += t0 * (w * t2);
      c11 += t1 * (w * t1);
      c21 += t1 * (w * t2);
      c22 += t2 * (w * t2);
    }
    this->Weight = weight;
    this->Mean.assign({ m0, m1, m2 });
    this->Sse = sse;
    this->Covariance[0] = c00;
    this->Covariance[1] = c10;
    this->Covariance[2] = c20;
    this->Covariance[3] = c11;
    this->Covariance[4] = c21;
    this->Covariance[5] = c22;
  }
};

// ---------------------------------------------------------------------------------------------
// Top-down splitting
class TopDownSplitter
{
public:
  TopDownSplitter(const Problem& problem, const PoseClusteringTopology& topology, int iterations)
    : P(problem)
    , Topology(topology)
    , Iterations(iterations)
    , Member(static_cast<size_t>(problem.N), -1)
    , Centred(static_cast<size_t>(problem.D))
  {
  }

  /// Splits a connected cluster of >= 2 vertices, with its statistics, into two connected
  /// non-empty parts, with theirs (the same values as ClusterStatistics::Compute on each part).
  void Split(const std::vector<int>& members, const ClusterStatistics& statistics,
    std::vector<int>& first, ClusterStatistics& firstStatistics, std::vector<int>& second,
    ClusterStatistics& secondStatistics);

private:
  /// X: the members' projections; returns whether they vary (false: all equal).
  bool Project(const std::vector<int>& members, const ClusterStatistics& statistics);
  void GeometricProjection(const std::vector<int>& members);
  int Bfs(const std::vector<int>& members, int sourceLocal, std::vector<int>& distance);
  void TwoMeans(const std::vector<int>& members, double weight);
  static int Root(int* parent, int i);
  int Pieces(const std::vector<int>& members);
  void MergePieces(const std::vector<int>& members, int pieceCount);

  const Problem& P;
  const PoseClusteringTopology& Topology;
  int Iterations;
  /// vertex -> 2 * its index in the cluster being split + its side, else -1 (one load gives a
  /// neighbour's index and side); set by Pieces (and with side 0 by GeometricProjection before
  /// it), reset by Split
  std::vector<int> Member;
  std::vector<double> X;    ///< projection per local index
  std::vector<char> Side;   ///< 0/1 per local index
  std::vector<char> NextSide; ///< TwoMeans' scratch: the sides of the next threshold
  std::vector<double> Weight; ///< TwoMeans' scratch: the vertex weight per local index
  std::vector<double> WeightedX; ///< TwoMeans' scratch: weight times projection per local index
  std::vector<int> Piece;   ///< piece per local index
  std::vector<int> Parent;  ///< Pieces' union-find: a smaller or equal local index of the same piece
  std::vector<std::pair<int, int>> CrossEdges; ///< Pieces' edges between the two sides, once each
  std::vector<int> Queue;
  std::vector<double> Centred;  ///< Project's scratch: one feature minus the mean
  Eigen::MatrixXd Covariance;   ///< Project's scratch: the weighted feature covariance
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> Solver;
};

bool TopDownSplitter::Project(
  const std::vector<int>& members, const ClusterStatistics& statistics)
{
  const double* mean = statistics.Mean.data();
  const int m = static_cast<int>(members.size());
  const int d = this->P.D;
  this->X.resize(static_cast<size_t>(m));
  // The range as the projections are written (no second pass over them).
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
  if (d == 1)
  {
    for (int i = 0; i < m; ++i)
    {
      const double x = this->P.F[members[i]];
      this->X[i] = x;
      lowest = std::min(lowest, x);
      highest = std::max(highest, x);
    }
    return lowest < highest;
  }
  // Plain loops rather than dynamic-size Eigen expressions (which cost more than the arithmetic
  // at d = 3), each value computed with the operations, in the order, that those expressions use.
  // Only the lower triangle of the covariance: the solver reads nothing else.
  this->Covariance.setZero(d, d);
  if (d == 3)
  {
    // The rotation vector: the covariance that ClusterStatistics summed with its deviations.
    this->Covariance(0, 0) = statistics.Covariance[0];
    this->Covariance(1, 0) = statistics.Covariance[1];
    this->Covariance(2, 0) = statistics.Covariance[2];
    this->Covariance(1, 1) = statistics.Covariance[3];
    this->Covariance(2, 1) = statistics.Covariance[4];
    this->Covariance(2, 2) = statistics.Covariance[5];
  }
  else
  {
    double* t = this->Centred.data();
    for (int i = 0; i < m; ++i)
    {
      const double w = this->P.W[members[i]];
      const double* f = this->P.Feature(members[i]);
      for (int k = 0; k < d; ++k)
      {
        t[k] = f[k] - mean[k];
      }
      // The outer product (w t) t^T, column by column.
      for (int c = 0; c < d; ++c)
      {
        for (int r = c; r < d; ++r)
        {
          this->Covariance(r, c) += t[c] * (w * t[r]);
        }
      }
    }
  }
  this->Solver.compute(this->Covariance);
  const auto axis = this->Solver.eigenvectors().col(d - 1);
  for (int i = 0; i < m; ++i)
  {
    const double* f = this->P.Feature(members[i]);
    double x = (f[0] - mean[0]) * axis[0];
    for (int k = 1; k < d; ++k)
    {
      x += (f[k] - mean[k]) * axis[k];
    }
    this->X[i] = x;
    lowest = std::min(lowest, x);
    highest = std::max(highest, x);
  }
  return lowest < highest;
}

int TopDownSplitter::Bfs(const std::vector<int>& members, int sourceLocal, std::vector<int>& distance)
{
  distance.assign(members.size(), -1);
  this->Queue.clear();
  this->Queue.push_back(sourceLocal);
  distance[sourceLocal] = 0;
  int farthest = sourceLocal;
  for (size_t head = 0; head < this->Queue.size(); ++head)
  {
    const int i = this->Queue[head];
    const int u = members[i];
    if (distance[i] > distance[farthest] || (distance[i] == distance[farthest] && i < farthest))
    {
      farthest = i;
    }
    for (const int* it = this->P.Adjacency->Begin(u); it != this->P.Adjacency->End(u); ++it)
    {
      const int tag = this->Member[*it];
      const int j = tag >> 1;
      if (tag >= 0 && distance[j] < 0)
      {
        distance[j] = distance[i] + 1;
        this->Queue.push_back(j);
      }
    }
  }
  return farthest;
}

void TopDownSplitter::GeometricProjection(const std::vector<int>& members)
{
  for (size_t i = 0; i < members.size(); ++i)
  {
    this->Member[members[i]] = 2 * static_cast<int>(i);
  }
  std::vector<int> distance;
  const int end = this->Bfs(members, 0, distance);
  this->Bfs(members, end, distance);
  for (size_t i = 0; i < members.size(); ++i)
  {
    this->X[i] = static_cast<double>(distance[i]);
  }
}

void TopDownSplitter::TwoMeans(const std::vector<int>& members, double weight)
{
  // Each side's sums are accumulated in member order, as a plain loop over w[side] would, but
  // in registers, over the weights and weighted projections computed once. A branch on the side
  // rather than adding 0.0 to the other side's sums: the sides come in runs along the members,
  // so it predicts well, and each side's additions then wait only on that side's previous ones
  // (this is the inner loop of the top-down clustering). `weight` is the members' total weight,
  // summed in member order.
  const int m = static_cast<int>(members.size());
  this->Weight.resize(static_cast<size_t>(m));
  this->WeightedX.resize(static_cast<size_t>(m));
  double sum = 0.0;
  for (int i = 0; i < m; ++i)
  {
    const double wi = this->P.W[members[i]];
    this->Weight[i] = wi;
    this->WeightedX[i] = wi * this->X[i];
    sum += this->WeightedX[i];
  }
  const double threshold = sum / weight;
  this->Side.resize(static_cast<size_t>(m));
  this->NextSide.resize(static_cast<size_t>(m));
  // Plain pointers: a char store may alias a vector's own pointers, which would then be
  // reloaded at every element.
  const double* x = this->X.data();
  const double* vertexWeight = this->Weight.data();
  const double* weightedX = this->WeightedX.data();
  char* side = this->Side.data();
  char* nextSide = this->NextSide.data();
  // Each pass sets the sides of a threshold and sums the sides' weights and weighted
  // projections, in member order, for the next threshold (one pass per Lloyd step).
  double w0 = 0.0, w1 = 0.0, s0 = 0.0, s1 = 0.0;
  auto assign = [&](double t, char* out, int& ones, int& changes) {
    w0 = w1 = s0 = s1 = 0.0;
    ones = 0;
    changes = 0; // counted, so the loop has no early exit
    for (int i = 0; i < m; ++i)
    {
      const char sideOfI = x[i] >= t ? 1 : 0;
      if (sideOfI != 0)
      {
        w1 += vertexWeight[i];
        s1 += weightedX[i];
      }
      else
      {
        w0 += vertexWeight[i];
        s0 += weightedX[i];
      }
      ones += sideOfI;
      changes += sideOfI != side[i];
      out[i] = sideOfI;
    }
  };
  int ones = 0, changes = 0;
  assign(threshold, side, ones, changes); // (its change count is not used)
  for (int it = 0; it < this->Iterations; ++it)
  {
    if (!(w0 > 0.0) || !(w1 > 0.0))
    {
      break;
    }
    const double next = 0.5 * (s0 / w0 + s1 / w1);
    assign(next, nextSide, ones, changes);
    if (ones == 0 || ones == m)
    {
      break; // cannot happen in exact arithmetic; keep the previous threshold
    }
    std::swap(side, nextSide);
    this->Side.swap(this->NextSide);
    if (changes == 0)
    {
      break;
    }
  }
}

int TopDownSplitter::Root(int* parent, int i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]]; // path halving keeps parent[i] <= i
    i = parent[i];
  }
  return i;
}

int TopDownSplitter::Pieces(const std::vector<int>& members)
{
  // Union-find over the edges joining members of one side, visiting the members in order (a
  // stream through the adjacency, where a breadth-first search jumps around it). Each set's root
  // is its smallest member, and pieces are numbered in the order of their smallest member: the
  // numbering of a breadth-first search started from each unlabelled member in turn.
  // Plain pointers: the stores into Parent may alias the vectors' own pointers, which would
  // then be reloaded at every edge.
  const int m = static_cast<int>(members.size());
  this->Parent.resize(static_cast<size_t>(m));
  int* parent = this->Parent.data();
  int* member = this->Member.data();
  const char* side = this->Side.data();
  for (int i = 0; i < m; ++i)
  {
    parent[i] = i;
    member[members[i]] = 2 * i + side[i];
  }
  this->CrossEdges.clear();
  const VertexAdjacency& adjacency = *this->P.Adjacency;
  for (int i = 0; i < m; ++i)
  {
    const int u = members[i];
    const int sideOfI = side[i];
    int root = -1; // of i, found at its first union
    // Each edge once, from its lower vertex.
    const int* end = adjacency.End(u);
    for (const int* it = this->Topology.BeginHigher(u); it != end; ++it)
    {
      const int tag = member[*it];
      if (tag < 0)
      {
        continue;
      }
      const int j = tag >> 1;
      if ((tag & 1) != sideOfI)
      {
        this->CrossEdges.emplace_back(i, j);
        continue;
      }
      if (root < 0)
      {
        root = Root(parent, i);
      }
      const int other = Root(parent, j);
      if (other != root)
      {
        parent[std::max(root, other)] = std::min(root, other);
        root = std::min(root, other);
      }
    }
  }
  this->Piece.resize(static_cast<size_t>(m));
  int* piece = this->Piece.data();
  int count = 0;
  for (int i = 0; i < m; ++i)
  {
    // parent[i] < i is already a root here: its own parent was resolved earlier in this loop.
    parent[i] = parent[parent[i]];
    piece[i] = parent[i] == i ? count++ : piece[parent[i]];
  }
  return count;
}

void TopDownSplitter::MergePieces(const std::vector<int>& members, int pieceCount)
{
  const int m = static_cast<int>(members.size());
  std::vector<double> area(static_cast<size_t>(pieceCount), 0.0);
  std::vector<double> sum(static_cast<size_t>(pieceCount), 0.0);
  std::vector<std::map<int, int>> neighbours(static_cast<size_t>(pieceCount));
  for (int i = 0; i < m; ++i)
  {
    const int p = this->Piece[i];
    area[p] += this->Weight[i];
    sum[p] += this->WeightedX[i];
  }
  // The edges between pieces are exactly those between the sides (adjacent members of one side
  // are in one piece); each shared edge is counted once per direction.
  for (const auto& [i, j] : this->CrossEdges)
  {
    ++neighbours[this->Piece[i]][this->Piece[j]];
    ++neighbours[this->Piece[j]][this->Piece[i]];
  }
  std::vector<int> into(static_cast<size_t>(pieceCount));
  for (int p = 0; p < pieceCount; ++p)
  {
    into[p] = p;
  }
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> smallest;
  for (int p = 0; p < pieceCount; ++p)
  {
    smallest.emplace(area[p], p);
  }
  int alive = pieceCount;
  while (alive > 2 && !smallest.empty())
  {
    const Entry top = smallest.top();
    smallest.pop();
    const int p = top.second;
    if (into[p] != p || top.first != area[p])
    {
      continue; // merged away, or a stale area
    }
    const double meanP = sum[p] / area[p];
    int best = -1;
    double bestGap = 0.0;
    int bestShared = 0;
    for (const auto& [q, shared] : neighbours[p])
    {
      const double gap = std::abs(sum[q] / area[q] - meanP);
      if (best < 0 || gap < bestGap || (gap == bestGap && shared > bestShared))
      {
        best = q;
        bestGap = gap;
        bestShared = shared;
      }
    }
    if (best < 0)
    {
      continue; // no neighbour: impossible for a connected cluster
    }
    const int q = best;
    for (const auto& [r, shared] : neighbours[p])
    {
      neighbours[r].erase(p);
      if (r != q)
      {
        neighbours[q][r] += shared;
        neighbours[r][q] += shared;
      }
    }
    neighbours[q].erase(p);
    neighbours[p].clear();
    area[q] += area[p];
    sum[q] += sum[p];
    into[p] = q;
    --alive;
    smallest.emplace(area[q], q);
  }
  // Each piece's final piece once, then each member's by one lookup.
  for (int p = 0; p < pieceCount; ++p)
  {
    int q = p;
    while (into[q] != q)
    {
      q = into[q];
    }
    into[p] = q;
  }
  for (int i = 0; i < m; ++i)
  {
    this->Piece[i] = into[this->Piece[i]];
  }
}

void TopDownSplitter::Split(const std::vector<int>& members, const ClusterStatistics& statistics,
  std::vector<int>& first, ClusterStatistics& firstStatistics, std::vector<int>& second,
  ClusterStatistics& secondStatistics)
{
  const int m = static_cast<int>(members.size());
  if (!this->Project(members, statistics))
  {
    this->GeometricProjection(members);
  }
  this->TwoMeans(members, statistics.Weight);
  const int pieceCount = this->Pieces(members);
  if (pieceCount > 2)
  {
    this->MergePieces(members, pieceCount);
  }
  first.clear();
  second.clear();
  const int firstPiece = this->Piece[0];
  for (int i = 0; i < m; ++i)
  {
    const int v = members[i];
    (this->Piece[i] == firstPiece ? first : second).push_back(v);
    this->Member[v] = -1;
  }
  firstStatistics.Compute(this->P, first);
  secondStatistics.Compute(this->P, second);
}

void ClusterTopDown(const Problem& problem, const PoseClusteringTopology& topology, int k,
  int iterations, Labels& labels)
{
  std::vector<std::vector<int>> clusters(static_cast<size_t>(topology.NumberOfComponents()));
  for (int v = 0; v < problem.N; ++v)
  {
    clusters[topology.GetComponents()[v]].push_back(v);
  }
  std::vector<ClusterStatistics> statistics(clusters.size()); // the mean for the split's projection
  for (size_t c = 0; c < clusters.size(); ++c)
  {
    statistics[c].Compute(problem, clusters[c]);
  }
  TopDownSplitter splitter(problem, topology, iterations);
  std::vector<int> first, second;
  ClusterStatistics firstStatistics, secondStatistics;
  while (static_cast<int>(clusters.size()) < k)
  {
    int chosen = -1;
    for (size_t c = 0; c < clusters.size(); ++c)
    {
      if (clusters[c].size() < 2)
      {
        continue;
      }
      const ClusterStatistics& candidate = statistics[c];
      if (chosen < 0 || candidate.Sse > statistics[chosen].Sse ||
        (candidate.Sse == statistics[chosen].Sse && candidate.Weight > statistics[chosen].Weight))
      {
        chosen = static_cast<int>(c);
      }
    }
    if (chosen < 0)
    {
      break; // every cluster is a single vertex (cannot happen for k <= #V)
    }
    splitter.Split(
      clusters[chosen], statistics[chosen], first, firstStatistics, second, secondStatistics);
    clusters[chosen].swap(first);
    clusters.push_back(second);
    std::swap(statistics[chosen], firstStatistics);
    statistics.push_back(secondStatistics);
  }
  labels.resize(problem.N);
  for (size_t c = 0; c < clusters.size(); ++c)
  {
    for (const int v : clusters[c])
    {
      labels[v] = static_cast<int>(c);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Region growing
std::uint64_t SplitMix64(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::vector<int> UniformSeeds(
  const Problem& problem, const PoseClusteringTopology& topology, int k, std::uint32_t seed)
{
  const int components = topology.NumberOfComponents();
  const Labels& component = topology.GetComponents();
  std::vector<std::vector<int>> vertices(static_cast<size_t>(components));
  std::vector<double> area(static_cast<size_t>(components), 0.0);
  for (int v = 0; v < problem.N; ++v)
  {
    vertices[component[v]].push_back(v);
    area[component[v]] += problem.W[v];
  }
  // D'Hondt allocation of the seeds beyond one per component.
  std::vector<int> quota(static_cast<size_t>(components), 1);
  using Entry = std::pair<double, int>; // (area per seed after one more, -component)
  std::priority_queue<Entry> next;
  for (int c = 0; c < components; ++c)
  {
    if (vertices[c].size() > 1)
    {
      next.emplace(area[c] / 2.0, -c);
    }
  }
  for (int extra = k - components; extra > 0 && !next.empty(); --extra)
  {
    const int c = -next.top().second;
    next.pop();
    ++quota[c];
    if (quota[c] < static_cast<int>(vertices[c].size()))
    {
      next.emplace(area[c] / (quota[c] + 1.0), -c);
    }
  }
  // Farthest-point sampling in hop distance inside each component.
  std::vector<int> seeds;
  std::vector<int> distance(static_cast<size_t>(problem.N), std::numeric_limits<int>::max());
  std::vector<int> queue;
  const VertexAdjacency& adjacency = *problem.Adjacency;
  for (int c = 0; c < components; ++c)
  {
    const std::vector<int>& list = vertices[c];
    int current = list[SplitMix64((static_cast<std::uint64_t>(seed) << 32) ^
                    static_cast<std::uint64_t>(c)) %
      list.size()];
    for (int s = 0; s < quota[c]; ++s)
    {
      if (s > 0)
      {
        current = -1;
        for (const int v : list)
        {
          if (current < 0 || distance[v] > distance[current])
          {
            current = v;
          }
        }
      }
      seeds.push_back(current);
      distance[current] = 0;
      queue.assign(1, current);
      for (size_t head = 0; head < queue.size(); ++head)
      {
        const int u = queue[head];
        for (const int* it = adjacency.Begin(u); it != adjacency.End(u); ++it)
        {
          if (distance[*it] > distance[u] + 1)
          {
            distance[*it] = distance[u] + 1;
            queue.push_back(*it);
          }
        }
      }
    }
  }
  return seeds;
}

/// Number of cost levels of the region-growing queue.
constexpr int GrowLevels = 4096;

/**
 * The growth queue: a bucket queue over the feature distance, quantised into GrowLevels levels of
 * the features' bounding-box diagonal, first-in first-out within a level, O(1) per operation.
 * A vertex is offered again only at a strictly lower level than its best offer so far (so of
 * clusters offering the same level the first one keeps it: flat features grow like breadth-first
 * Voronoi regions instead of being stolen over rounding-level differences); the cluster of the
 * best offer is kept in `Offer`, and the vertex joins it when its first entry pops (later
 * entries find it labelled).
 */
struct GrowWorkspace
{
  std::vector<int> BestLevel;
  std::vector<double> Below;
  std::vector<int> Offer;
  std::vector<std::vector<int>> Levels;
  std::vector<size_t> Heads;
};

void Grow(const Problem& problem, const std::vector<int>& seeds,
  const std::vector<double>& reference, double diagonal, Labels& labels, GrowWorkspace& work)
{
  const int d = problem.D;
  const VertexAdjacency& adjacency = *problem.Adjacency;
  labels.setConstant(problem.N, -1);
  work.BestLevel.assign(static_cast<size_t>(problem.N), GrowLevels);
  work.Offer.assign(static_cast<size_t>(problem.N), -1);
  work.Levels.resize(GrowLevels);
  work.Heads.assign(GrowLevels, 0);
  for (auto& level : work.Levels)
  {
    level.clear();
  }
  const double scale = diagonal > 0.0 ? (GrowLevels - 1) / diagonal : 0.0;
  auto levelOf = [&](double cost) {
    const double q = std::sqrt(cost) * scale;
    return q >= GrowLevels - 1 ? GrowLevels - 1 : static_cast<int>(q);
  };
  // below[l]: a cost at or above it cannot have a level < l (a slightly generous bound, so the
  // exact level is still computed by levelOf; it only saves square roots).
  work.Below.resize(GrowLevels + 1);
  for (int l = 0; l <= GrowLevels; ++l)
  {
    work.Below[l] = scale > 0.0 ? (l / scale) * (l / scale) * (1.0 + 1e-9)
                                : (l > 0 ? std::numeric_limits<double>::infinity() : 0.0);
  }
  for (size_t c = 0; c < seeds.size(); ++c)
  {
    work.BestLevel[seeds[c]] = 0;
    work.Offer[seeds[c]] = static_cast<int>(c);
    work.Levels[0].push_back(seeds[c]);
  }
  int current = 0;
  while (current < GrowLevels)
  {
    std::vector<int>& level = work.Levels[current];
    if (work.Heads[current] == level.size())
    {
      level.clear();
      work.Heads[current] = 0;
      ++current;
      continue;
    }
    const int vertex = level[work.Heads[current]++];
    if (labels[vertex] >= 0)
    {
      continue;
    }
    const int cluster = work.Offer[vertex];
    labels[vertex] = cluster;
    const double* ref = reference.data() + static_cast<size_t>(cluster) * d;
    int lowest = current;
    for (const int* it = adjacency.Begin(vertex); it != adjacency.End(vertex); ++it)
    {
      const int v = *it;
      if (labels[v] >= 0)
      {
        continue;
      }
      const double cost = problem.Distance2(v, ref);
      if (!(cost < work.Below[work.BestLevel[v]]))
      {
        continue;
      }
      const int l = levelOf(cost);
      if (l < work.BestLevel[v])
      {
        work.BestLevel[v] = l;
        work.Offer[v] = cluster;
        work.Levels[l].push_back(v);
        lowest = std::min(lowest, l);
      }
    }
    current = lowest;
  }
}

/// Diagonal of the bounding box of the features (the largest possible feature distance).
double FeatureDiagonal(const Problem& problem)
{
  double sum = 0.0;
  for (int k = 0; k < problem.D; ++k)
  {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int v = 0; v < problem.N; ++v)
    {
      lo = std::min(lo, problem.F[static_cast<size_t>(v) * problem.D + k]);
      hi = std::max(hi, problem.F[static_cast<size_t>(v) * problem.D + k]);
    }
    sum += (hi - lo) * (hi - lo);
  }
  return std::sqrt(sum);
}

void ClusterRegionGrowing(const Problem& problem, const PoseClusteringTopology& topology, int k,
  int iterations, std::uint32_t seed, Labels& labels)
{
  const int d = problem.D;
  const VertexAdjacency& adjacency = *problem.Adjacency;
  std::vector<int> seeds = UniformSeeds(problem, topology, k, seed);
  const int m = static_cast<int>(seeds.size());
  std::vector<double> reference(static_cast<size_t>(m) * d);
  for (int c = 0; c < m; ++c)
  {
    std::copy(problem.Feature(seeds[c]), problem.Feature(seeds[c]) + d, reference.begin() + c * d);
  }
  GrowWorkspace work;
  const double diagonal = FeatureDiagonal(problem);
  std::vector<int> depth(static_cast<size_t>(problem.N));
  std::vector<int> queue;
  std::vector<double> weight(static_cast<size_t>(m));
  for (int pass = 0; pass < iterations; ++pass)
  {
    Grow(problem, seeds, reference, diagonal, labels, work);
    if (pass + 1 == iterations)
    {
      break;
    }
    // Weighted mean feature of each cluster (breaks ties when the seeds move).
    std::fill(reference.begin(), reference.end(), 0.0);
    std::fill(weight.begin(), weight.end(), 0.0);
    for (int v = 0; v < problem.N; ++v)
    {
      const int c = labels[v];
      const double w = problem.W[v];
      weight[c] += w;
      const double* f = problem.Feature(v);
      for (int j = 0; j < d; ++j)
      {
        reference[static_cast<size_t>(c) * d + j] += w * f[j];
      }
    }
    for (int c = 0; c < m; ++c)
    {
      for (int j = 0; j < d; ++j)
      {
        reference[static_cast<size_t>(c) * d + j] /= weight[c];
      }
    }
    // Hop distance from each cluster's boundary, inside the cluster.
    queue.clear();
    for (int v = 0; v < problem.N; ++v)
    {
      depth[v] = -1;
      for (const int* it = adjacency.Begin(v); it != adjacency.End(v); ++it)
      {
        if (labels[*it] != labels[v])
        {
          depth[v] = 0;
          queue.push_back(v);
          break;
        }
      }
    }
    for (size_t head = 0; head < queue.size(); ++head)
    {
      const int u = queue[head];
      for (const int* it = adjacency.Begin(u); it != adjacency.End(u); ++it)
      {
        if (depth[*it] < 0 && labels[*it] == labels[u])
        {
          depth[*it] = depth[u] + 1;
          queue.push_back(*it);
        }
      }
    }
    // Each seed moves to its cluster's most interior vertex (clusters without a boundary keep it).
    std::vector<int> moved(static_cast<size_t>(m), -1);
    std::vector<double> movedGap(static_cast<size_t>(m), 0.0);
    for (int v = 0; v < problem.N; ++v)
    {
      if (depth[v] < 0)
      {
        continue;
      }
      const int c = labels[v];
      const double gap = problem.Distance2(v, reference.data() + static_cast<size_t>(c) * d);
      const int current = moved[c];
      if (current < 0 || depth[v] > depth[current] ||
        (depth[v] == depth[current] && gap < movedGap[c]))
      {
        moved[c] = v;
        movedGap[c] = gap;
      }
    }
    for (int c = 0; c < m; ++c)
    {
      if (moved[c] >= 0)
      {
        seeds[c] = moved[c];
      }
      // The next pass grows each cluster around its new seed's feature.
      std::copy(problem.Feature(seeds[c]), problem.Feature(seeds[c]) + d,
        reference.begin() + static_cast<size_t>(c) * d);
    }
  }
}

template <class Feature>
Status CheckInputs(const PoseClusteringTopology& topology, const Feature& feature,
  const Eigen::VectorXd& weights, const PoseClusteringParameters& parameters)
{
  const int n = topology.NumberOfVertices();
  std::ostringstream msg;
  if (n < 1)
  {
    return Status::Error("the clustering topology is empty (PoseClusteringTopology::Build not run)");
  }
  const Status valid = CheckPoseClusteringParameters(parameters, n);
  if (!valid)
  {
    return valid;
  }
  if (feature.rows() != n || feature.cols() < 1)
  {
    msg << "the feature is " << feature.rows() << " by " << feature.cols() << ", expected " << n
        << " (vertices) by d >= 1";
    return Status::Error(msg.str());
  }
  if (!feature.allFinite())
  {
    for (int v = 0; v < n; ++v)
    {
      if (!feature.row(v).allFinite())
      {
        msg << "the feature of vertex " << v << " is not finite";
        return Status::Error(msg.str());
      }
    }
  }
  if (weights.size() != 0)
  {
    if (weights.size() != n)
    {
      msg << "there are " << weights.size() << " vertex weights for " << n << " vertices";
      return Status::Error(msg.str());
    }
    for (int v = 0; v < n; ++v)
    {
      if (!(weights[v] > 0.0) || !std::isfinite(weights[v]))
      {
        msg << "the weight (area) of vertex " << v << " is " << weights[v]
            << ", it must be positive and finite";
        return Status::Error(msg.str());
      }
    }
  }
  return Status::Ok();
}
} // namespace

//------------------------------------------------------------------------------
Status CheckPoseClusteringParameters(
  const PoseClusteringParameters& parameters, int numberOfVertices)
{
  std::ostringstream msg;
  if (parameters.NumberOfClusters < 1)
  {
    msg << "the number of clusters must be at least 1, got " << parameters.NumberOfClusters;
    return Status::Error(msg.str());
  }
  if (parameters.NumberOfClusters > numberOfVertices)
  {
    msg << "more clusters (" << parameters.NumberOfClusters << ") than vertices ("
        << numberOfVertices << ")";
    return Status::Error(msg.str());
  }
  if (parameters.NumberOfIterations < 1)
  {
    msg << "the number of iterations must be at least 1, got " << parameters.NumberOfIterations;
    return Status::Error(msg.str());
  }
  return Status::Ok();
}

namespace
{
/// ClusterPose on checked inputs, `problem` holding the feature (F and D).
Status Cluster(const PoseClusteringTopology& topology, Problem& problem,
  const Eigen::VectorXd& weights, const PoseClusteringParameters& parameters, Labels& clusters,
  int& numberOfClusters)
{
  problem.Adjacency = &topology.GetAdjacency();
  problem.N = topology.NumberOfVertices();
  if (weights.size() == 0)
  {
    problem.W.assign(static_cast<size_t>(problem.N), 1.0);
  }
  else
  {
    problem.W.assign(weights.data(), weights.data() + weights.size());
  }
  if (parameters.Method == PoseClusteringMethod::TopDown)
  {
    ClusterTopDown(
      problem, topology, parameters.NumberOfClusters, parameters.NumberOfIterations, clusters);
  }
  else
  {
    ClusterRegionGrowing(problem, topology, parameters.NumberOfClusters,
      parameters.NumberOfIterations, parameters.Seed, clusters);
  }
  numberOfClusters = CompactLabels(clusters);
  return Status::Ok();
}
} // namespace

//------------------------------------------------------------------------------
Status ClusterPose(const PoseClusteringTopology& topology,
  const Eigen::Ref<const Eigen::MatrixXd>& feature, const Eigen::VectorXd& weights,
  const PoseClusteringParameters& parameters, Labels& clusters, int& numberOfClusters)
{
  Status status = CheckInputs(topology, feature, weights, parameters);
  if (!status)
  {
    return status;
  }
  Problem problem;
  problem.D = static_cast<int>(feature.cols());
  const int n = topology.NumberOfVertices();
  problem.Copy.resize(static_cast<size_t>(n) * problem.D);
  for (int v = 0; v < n; ++v)
  {
    for (int k = 0; k < problem.D; ++k)
    {
      problem.Copy[static_cast<size_t>(v) * problem.D + k] = feature(v, k);
    }
  }
  problem.F = problem.Copy.data();
  return Cluster(topology, problem, weights, parameters, clusters, numberOfClusters);
}

//------------------------------------------------------------------------------
Status ClusterPose(const PoseClusteringTopology& topology, const double* feature, int dimension,
  const Eigen::VectorXd& weights, const PoseClusteringParameters& parameters, Labels& clusters,
  int& numberOfClusters)
{
  if (!feature || dimension < 1)
  {
    return Status::Error("the feature is missing or has fewer than 1 component per vertex");
  }
  using VertexMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const VertexMajor> matrix(feature, topology.NumberOfVertices(), dimension);
  Status status = CheckInputs(topology, matrix, weights, parameters);
  if (!status)
  {
    return status;
  }
  Problem problem;
  problem.D = dimension;
  problem.F = feature; // read in place
  return Cluster(topology, problem, weights, parameters, clusters, numberOfClusters);
}

//------------------------------------------------------------------------------
Status ClusterPoses(const PoseClusteringTopology& topology,
  const std::vector<Eigen::MatrixXd>& features, const std::vector<Eigen::VectorXd>& weights,
  const PoseClusteringParameters& parameters, std::vector<Labels>& clusters,
  std::vector<int>& numberOfClusters, int numberOfThreads)
{
  const int count = static_cast<int>(features.size());
  if (!weights.empty() && weights.size() != 1 && weights.size() != features.size())
  {
    std::ostringstream msg;
    msg << "there are " << weights.size() << " weight vectors for " << count
        << " poses (expected 0, 1 or one per pose)";
    return Status::Error(msg.str());
  }
  const int threads = ResolveThreadCount(numberOfThreads);
  clusters.resize(features.size());
  numberOfClusters.assign(features.size(), 0);
  std::vector<Status> statuses(features.size(), Status::Ok());
  const Eigen::VectorXd none;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) if (threads > 1)
  for (int p = 0; p < count; ++p)
  {
    const Eigen::VectorXd& w =
      weights.empty() ? none : (weights.size() == 1 ? weights[0] : weights[p]);
    statuses[p] =
      ClusterPose(topology, features[p], w, parameters, clusters[p], numberOfClusters[p]);
  }
  return FirstPoseFailure(statuses);
}
} // namespace animseg
