#include "animseg/SpectralGrouping.h"

#include "SegmentUnits.h"
#include "animseg/GlobalSegmentation.h"
#include "animseg/Regrouping.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace animseg
{
namespace
{
/// The NJW embedding of the unit graph (S by G, rows normalised) from the merge-cost affinities.
Eigen::MatrixXd SpectralEmbedding(
  const VertexAdjacency& units, const std::vector<AffineFitStatistics>& statistics, int groups)
{
  const int count = units.NumberOfVertices();
  std::vector<double> residual(static_cast<size_t>(count));
  for (int s = 0; s < count; ++s)
  {
    residual[s] = statistics[s].Residual();
  }
  Eigen::MatrixXd affinity = Eigen::MatrixXd::Zero(count, count);
  std::vector<double> costs;
  for (int i = 0; i < count; ++i)
  {
    for (const int* it = units.Begin(i); it != units.End(i); ++it)
    {
      const int j = *it;
      if (i < j)
      {
        const double cost = std::max(0.0,
          AffineFitStatistics::MergedResidual(statistics[i], statistics[j]) - residual[i] -
            residual[j]);
        affinity(i, j) = affinity(j, i) = cost;
        costs.push_back(cost);
      }
    }
  }
  // The median cost, but at least 1e-12 of the largest: when most pairs lie within exactly rigid
  // parts their costs are rounding, and those pairs should stay near affinity 1.
  double sigma = std::numeric_limits<double>::min();
  if (!costs.empty())
  {
    const double largest = *std::max_element(costs.begin(), costs.end());
    std::nth_element(costs.begin(), costs.begin() + costs.size() / 2, costs.end());
    sigma = std::max({ sigma, costs[costs.size() / 2], 1e-12 * largest });
  }
  for (int i = 0; i < count; ++i)
  {
    for (const int* it = units.Begin(i); it != units.End(i); ++it)
    {
      affinity(i, *it) = std::exp(-affinity(i, *it) / sigma);
    }
  }
  // D^−1/2 W D^−1/2 (a unit without neighbours keeps a zero row).
  const Eigen::VectorXd degree = affinity.rowwise().sum();
  Eigen::VectorXd scale(count);
  for (int i = 0; i < count; ++i)
  {
    scale[i] = degree[i] > 0.0 ? 1.0 / std::sqrt(degree[i]) : 0.0;
  }
  const Eigen::MatrixXd normalised = scale.asDiagonal() * affinity * scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(normalised);
  Eigen::MatrixXd embedding = solver.eigenvectors().rightCols(groups); // the largest eigenvalues
  for (int i = 0; i < count; ++i)
  {
    const double norm = embedding.row(i).norm();
    if (norm > 0.0)
    {
      embedding.row(i) /= norm;
    }
  }
  return embedding;
}

/// The connected pieces of each cluster in the unit graph: piece ids 0..P−1 per unit.
int ClusterPieces(const VertexAdjacency& units, const Labels& cluster, std::vector<int>& piece)
{
  const int count = units.NumberOfVertices();
  piece.assign(static_cast<size_t>(count), -1);
  int pieces = 0;
  std::vector<int> queue;
  for (int start = 0; start < count; ++start)
  {
    if (piece[start] >= 0)
    {
      continue;
    }
    piece[start] = pieces;
    queue.assign(1, start);
    for (size_t head = 0; head < queue.size(); ++head)
    {
      for (const int* it = units.Begin(queue[head]); it != units.End(queue[head]); ++it)
      {
        if (piece[*it] < 0 && cluster[*it] == cluster[start])
        {
          piece[*it] = pieces;
          queue.push_back(*it);
        }
      }
    }
    ++pieces;
  }
  return pieces;
}

/// Merges the pieces down to `groups` (the smallest into its cheapest neighbour, repeatedly);
/// false when some piece has no neighbour left to join.
bool MergePiecesToGroups(const VertexAdjacency& units,
  const std::vector<AffineFitStatistics>& statistics, int pieces, int groups,
  std::vector<int>& piece)
{
  const int count = units.NumberOfVertices();
  std::vector<AffineFitStatistics> sums(
    static_cast<size_t>(pieces), AffineFitStatistics(statistics.front().NumberOfFrames()));
  std::vector<int> size(static_cast<size_t>(pieces), 0);
  for (int s = 0; s < count; ++s)
  {
    sums[piece[s]].Merge(statistics[s]);
    ++size[piece[s]];
  }
  std::vector<char> alive(static_cast<size_t>(pieces), 1);
  for (int live = pieces; live > groups; --live)
  {
    int smallest = -1;
    for (int p = 0; p < pieces; ++p)
    {
      if (alive[p] && (smallest < 0 || size[p] < size[smallest]))
      {
        smallest = p;
      }
    }
    int into = -1;
    double cheapest = std::numeric_limits<double>::infinity();
    for (int s = 0; s < count; ++s)
    {
      if (piece[s] != smallest)
      {
        continue;
      }
      for (const int* it = units.Begin(s); it != units.End(s); ++it)
      {
        const int other = piece[*it];
        if (other == smallest || other == into)
        {
          continue;
        }
        const double cost = AffineFitStatistics::MergedResidual(sums[smallest], sums[other]) -
          sums[other].Residual();
        if (cost < cheapest || (cost == cheapest && other < into))
        {
          cheapest = cost;
          into = other;
        }
      }
    }
    if (into < 0)
    {
      return false;
    }
    for (int s = 0; s < count; ++s)
    {
      piece[s] = piece[s] == smallest ? into : piece[s];
    }
    sums[into].Merge(sums[smallest]);
    size[into] += size[smallest];
    alive[smallest] = 0;
  }
  std::vector<int> id(static_cast<size_t>(pieces), -1);
  int next = 0;
  for (int s = 0; s < count; ++s)
  {
    if (id[piece[s]] < 0)
    {
      id[piece[s]] = next++;
    }
    piece[s] = id[piece[s]];
  }
  return true;
}
} // namespace

Status GroupSegmentsSpectrally(const VertexAdjacency& adjacency, const Labels& segments,
  const std::vector<AffineFitStatistics>& statistics, int groups, std::vector<int>& groupOf)
{
  Status status = CheckSegmentUnits(adjacency, segments, statistics);
  if (!status)
  {
    return status;
  }
  const int count = static_cast<int>(statistics.size());
  if (groups < 1 || groups > count || count > MaximumSpectralGroupingUnits)
  {
    return Status::Error("spectral grouping of " + std::to_string(count) + " segments into " +
      std::to_string(groups) + " groups: need 1 <= groups <= segments <= " +
      std::to_string(MaximumSpectralGroupingUnits));
  }
  const VertexAdjacency units = BuildSegmentAdjacency(adjacency, segments, count);
  const Eigen::MatrixXd embedding = SpectralEmbedding(units, statistics, groups);
  Labels clusters, run;
  double lowest = std::numeric_limits<double>::infinity();
  for (std::uint32_t seed = 1; seed <= 10; ++seed)
  {
    double inertia = 0.0;
    status = KMeansClustering(embedding, groups, seed, 100, true, 1, run, &inertia);
    if (!status)
    {
      return status;
    }
    if (inertia < lowest)
    {
      lowest = inertia;
      clusters = run;
    }
  }
  std::vector<int> piece;
  const int pieces = ClusterPieces(units, clusters, piece);
  if (pieces < groups || !MergePiecesToGroups(units, statistics, pieces, groups, piece))
  {
    return Status::Error("the segment adjacency graph has more than " + std::to_string(groups) +
      " connected components, or the clustering fewer than " + std::to_string(groups) +
      " pieces");
  }
  RegroupingResult moves;
  status = RegroupSegments(adjacency, segments, statistics, RegroupingParameters(), piece, moves);
  if (status)
  {
    groupOf.swap(piece);
  }
  return status;
}
} // namespace animseg
