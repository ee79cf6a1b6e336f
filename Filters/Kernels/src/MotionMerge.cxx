#include "animseg/MotionMerge.h"

#include "animseg/AffineFit.h"
#include "animseg/BoundaryRefinement.h"
#include "animseg/MeshTopology.h"
#include "animseg/Threads.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <string>

namespace animseg
{
namespace
{
struct Candidate
{
  double Cost;
  int First;
  int Second;
};

/// Orders the queue so that top() is the smallest cost, ties by the smaller pair of node ids.
struct CandidateAfter
{
  bool operator()(const Candidate& x, const Candidate& y) const
  {
    if (x.Cost != y.Cost)
    {
      return x.Cost > y.Cost;
    }
    if (x.First != y.First)
    {
      return x.First > y.First;
    }
    return x.Second > y.Second;
  }
};

Status CheckMesh(int n, const Triangles& triangles)
{
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (triangles(f, c) < 0 || triangles(f, c) >= n)
      {
        return Status::Error("triangle " + std::to_string(f) + " has vertex index " +
          std::to_string(triangles(f, c)) + " outside [0, " + std::to_string(n) + ")");
      }
    }
  }
  return Status::Ok();
}

/// Removes a and b from the sorted list and appends c (c is larger than every live id).
void ReplaceNeighbors(std::vector<int>& list, int a, int b, int c)
{
  list.erase(std::remove_if(list.begin(), list.end(), [a, b](int x) { return x == a || x == b; }),
    list.end());
  list.push_back(c);
}
} // namespace

Labels SingleVertexLabels(int numberOfVertices)
{
  Labels labels(std::max(0, numberOfVertices));
  std::iota(labels.data(), labels.data() + labels.size(), 0);
  return labels;
}

Status MotionMergeTree::Cut(int numberOfSegments, Labels& labels) const
{
  if (numberOfSegments > this->MaximumNumberOfSegments())
  {
    return Status::Error("cannot make " + std::to_string(numberOfSegments) +
      " segments from an initial segmentation of " +
      std::to_string(this->MaximumNumberOfSegments()) + " segments");
  }
  if (numberOfSegments < this->MinimumNumberOfSegments())
  {
    return Status::Error("cannot make " + std::to_string(numberOfSegments) +
      " segments: the segment adjacency graph has " +
      std::to_string(this->MinimumNumberOfSegments()) +
      " connected components (segments of different mesh components are never merged)");
  }
  const int leaves = this->Leaves;
  const int merges = leaves - numberOfSegments;
  std::vector<int> parent(static_cast<size_t>(leaves + merges));
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < merges; ++i)
  {
    parent[this->Steps[i].First] = this->Steps[i].Result;
    parent[this->Steps[i].Second] = this->Steps[i].Result;
  }
  // Roots of the leaves (nodes are created in increasing order, so resolve from the top down).
  for (int node = leaves + merges - 1; node >= 0; --node)
  {
    const int p = parent[node];
    if (p != node)
    {
      parent[node] = parent[p]; // parent[p] is already p's root
    }
  }
  std::vector<int> number(static_cast<size_t>(leaves + merges), -1);
  labels.resize(this->LeafOfVertex.size());
  int next = 0;
  for (Eigen::Index v = 0; v < this->LeafOfVertex.size(); ++v)
  {
    const int root = parent[this->LeafOfVertex[v]];
    if (number[root] < 0)
    {
      number[root] = next++;
    }
    labels[v] = number[root];
  }
  return Status::Ok();
}

double MotionMergeTree::TotalResidual(int numberOfSegments) const
{
  const int merges = this->Leaves - numberOfSegments;
  if (merges <= 0 || this->Steps.empty())
  {
    return this->InitialResidual;
  }
  return this->Steps[std::min<size_t>(merges, this->Steps.size()) - 1].TotalResidual;
}

Status BuildMotionMergeTree(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& initial, MotionMergeTree& tree, int numberOfThreads)
{
  Status status = CheckTrajectories(rest, frames);
  if (!status)
  {
    return status;
  }
  const int n = static_cast<int>(rest.rows());
  if (initial.size() != n)
  {
    return Status::Error("the initial segmentation has " + std::to_string(initial.size()) +
      " labels but the mesh has " + std::to_string(n) + " vertices");
  }
  for (int v = 0; v < n; ++v)
  {
    if (initial[v] < 0)
    {
      return Status::Error(
        "vertex " + std::to_string(v) + " has a negative segment id " + std::to_string(initial[v]));
    }
  }
  status = CheckMesh(n, triangles);
  if (!status)
  {
    return status;
  }
  const int threads = ResolveThreadCount(numberOfThreads);

  Labels leaf = initial;
  const int leaves = CompactLabels(leaf);
  std::vector<AffineFitStatistics> stats;
  status = AffineFitStatistics::ComputeSegments(rest, frames, leaf, leaves, stats, threads);
  if (!status)
  {
    return status;
  }

  // Segment adjacency from the mesh edges (sorted, unique).
  const VertexAdjacency adjacency = BuildVertexAdjacency(n, triangles);
  std::vector<std::pair<int, int>> pairs;
  for (int u = 0; u < n; ++u)
  {
    for (const int* it = adjacency.Begin(u); it != adjacency.End(u); ++it)
    {
      const int a = leaf[u], b = leaf[*it];
      if (u < *it && a != b)
      {
        pairs.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  const int maxNodes = 2 * leaves;
  std::vector<std::vector<int>> neighbors(static_cast<size_t>(maxNodes));
  for (const auto& p : pairs)
  {
    neighbors[p.first].push_back(p.second);
    neighbors[p.second].push_back(p.first);
  }
  for (int s = 0; s < leaves; ++s)
  {
    std::sort(neighbors[s].begin(), neighbors[s].end());
  }
  std::vector<double> residual(static_cast<size_t>(maxNodes), 0.0);
  std::vector<int> slot(static_cast<size_t>(maxNodes), -1);
  std::vector<char> alive(static_cast<size_t>(maxNodes), 0);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int s = 0; s < leaves; ++s)
  {
    residual[s] = stats[s].Residual();
  }
  double total = 0.0;
  for (int s = 0; s < leaves; ++s)
  {
    slot[s] = s;
    alive[s] = 1;
    total += residual[s];
  }

  std::vector<Candidate> initialCandidates(pairs.size());
  const long long pairCount = static_cast<long long>(pairs.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
  for (long long i = 0; i < pairCount; ++i)
  {
    const int a = pairs[i].first, b = pairs[i].second;
    const double merged = AffineFitStatistics::MergedResidual(stats[a], stats[b]);
    initialCandidates[i] = Candidate{ merged - residual[a] - residual[b], a, b };
  }
  std::priority_queue<Candidate, std::vector<Candidate>, CandidateAfter> queue(
    CandidateAfter(), std::move(initialCandidates));

  tree.LeafOfVertex = leaf;
  tree.Steps.clear();
  tree.Steps.reserve(static_cast<size_t>(std::max(0, leaves - 1)));
  tree.InitialResidual = total;
  tree.Leaves = leaves;

  int next = leaves;
  std::vector<double> newCosts;
  while (!queue.empty())
  {
    const Candidate top = queue.top();
    queue.pop();
    if (!alive[top.First] || !alive[top.Second])
    {
      continue; // stale entry
    }
    const int a = top.First, b = top.Second, c = next++;
    AffineFitStatistics& sa = stats[slot[a]];
    sa.Merge(stats[slot[b]]);
    stats[slot[b]] = AffineFitStatistics(); // release the memory
    slot[c] = slot[a];
    alive[a] = alive[b] = 0;
    alive[c] = 1;
    residual[c] = sa.Residual();
    total += residual[c] - residual[a] - residual[b];
    MotionMergeStep step;
    step.First = a;
    step.Second = b;
    step.Result = c;
    step.Cost = top.Cost;
    step.TotalResidual = total;
    tree.Steps.push_back(step);

    // Neighbours of c: the union of a's and b's, without a and b (all sorted).
    std::vector<int>& nc = neighbors[c];
    std::set_union(neighbors[a].begin(), neighbors[a].end(), neighbors[b].begin(),
      neighbors[b].end(), std::back_inserter(nc));
    nc.erase(std::remove_if(nc.begin(), nc.end(), [a, b](int x) { return x == a || x == b; }),
      nc.end());
    std::vector<int>().swap(neighbors[a]);
    std::vector<int>().swap(neighbors[b]);
    for (const int x : nc)
    {
      ReplaceNeighbors(neighbors[x], a, b, c);
    }
    const int count = static_cast<int>(nc.size());
    newCosts.assign(static_cast<size_t>(count), 0.0);
    const AffineFitStatistics& merged = stats[slot[c]];
#pragma omp parallel for num_threads(threads) schedule(static) if (count > 256)
    for (int i = 0; i < count; ++i)
    {
      const int x = nc[i];
      newCosts[i] = AffineFitStatistics::MergedResidual(stats[slot[x]], merged) - residual[x] -
        residual[c];
    }
    for (int i = 0; i < count; ++i)
    {
      queue.push(Candidate{ newCosts[i], nc[i], c });
    }
  }
  return Status::Ok();
}

Status CutAndRefine(const MotionMergeTree& tree, const Points& rest, const PoseList& frames,
  const Triangles& triangles, int numberOfSegments, const MotionMergeRefineParameters& parameters,
  Labels& labels, MotionMergeRefineResult& result, int numberOfThreads)
{
  result = MotionMergeRefineResult();
  if (tree.NumberOfVertices() != rest.rows())
  {
    return Status::Error("the merge tree has " + std::to_string(tree.NumberOfVertices()) +
      " vertices but the mesh has " + std::to_string(rest.rows()));
  }
  Labels cut;
  Status status = tree.Cut(numberOfSegments, cut);
  if (!status)
  {
    return status;
  }
  BoundaryRefinementParameters refine;
  refine.MaximumIterations = parameters.RefinementIterations;
  const int finer = static_cast<int>(std::min<double>(
    tree.MaximumNumberOfSegments(), std::round(parameters.TwoStageFactor * numberOfSegments)));
  const bool twoStage = parameters.TwoStageFactor > 1.0 && finer > numberOfSegments;
  Labels one;
  BoundaryRefinementResult oneResult;
  if (!twoStage || parameters.KeepBetter)
  {
    status = RefineBoundaries(rest, frames, triangles, cut, refine, one, oneResult, numberOfThreads);
    if (!status)
    {
      return status;
    }
    result.OneStageError = oneResult.FinalError();
  }
  if (twoStage)
  {
    Labels fine, fineRefined, merged, two;
    BoundaryRefinementResult fineResult, twoResult;
    status = tree.Cut(finer, fine);
    if (status)
    {
      status = RefineBoundaries(
        rest, frames, triangles, fine, refine, fineRefined, fineResult, numberOfThreads);
    }
    if (status)
    {
      status = MotionMerge(
        rest, frames, triangles, fineRefined, numberOfSegments, merged, numberOfThreads);
    }
    if (status)
    {
      status =
        RefineBoundaries(rest, frames, triangles, merged, refine, two, twoResult, numberOfThreads);
    }
    if (!status)
    {
      return status;
    }
    result.TwoStageError = twoResult.FinalError();
    if (!parameters.KeepBetter || result.TwoStageError < result.OneStageError)
    {
      result.UsedTwoStage = true;
      result.Error = result.TwoStageError;
      labels = two;
    }
  }
  if (!result.UsedTwoStage)
  {
    result.Error = result.OneStageError;
    labels = one;
  }
  CompactLabels(labels);
  return Status::Ok();
}

Status MotionMerge(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& initial, int numberOfSegments, Labels& labels, int numberOfThreads)
{
  if (numberOfSegments < 1)
  {
    return Status::Error("the number of segments must be at least 1, got " +
      std::to_string(numberOfSegments));
  }
  MotionMergeTree tree;
  Status status = BuildMotionMergeTree(rest, frames, triangles, initial, tree, numberOfThreads);
  if (!status)
  {
    return status;
  }
  return tree.Cut(numberOfSegments, labels);
}
} // namespace animseg
