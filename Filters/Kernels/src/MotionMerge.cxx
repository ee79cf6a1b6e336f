#include "animseg/MotionMerge.h"

#include "AnimationChecks.h"
#include "animseg/AffineFit.h"
#include "animseg/BoundaryRefinement.h"
#include "animseg/MeshTopology.h"
#include "animseg/Regrouping.h"
#include "animseg/SpectralGrouping.h"
#include "animseg/Threads.h"
#include "animseg/Trajectories.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <deque>
#include <iterator>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <queue>
#include <string>
#include <thread>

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
  return CheckTriangleIndices(triangles, n);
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
  return BuildMotionMergeTree(
    rest, frames, triangles, initial, MotionMergeCost::Affine, tree, numberOfThreads);
}

Status BuildMotionMergeTree(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& initial, MotionMergeCost cost, MotionMergeTree& tree, int numberOfThreads)
{
  Trajectories trajectories;
  Status status = trajectories.Assign(rest, frames, numberOfThreads);
  if (!status)
  {
    return status;
  }
  return BuildMotionMergeTree(trajectories, triangles, initial, cost, tree, numberOfThreads);
}

Status BuildMotionMergeTree(const Trajectories& trajectories, const Triangles& triangles,
  const Labels& initial, MotionMergeCost cost, MotionMergeTree& tree, int numberOfThreads)
{
  MotionMergeLeaves leaves;
  Status status = leaves.Compute(trajectories, initial, numberOfThreads);
  if (!status)
  {
    return status;
  }
  return BuildMotionMergeTree(std::move(leaves), triangles, cost, tree, numberOfThreads);
}

Status MotionMergeLeaves::Begin(const Points& rest, const Labels& initial, int numberOfFrames)
{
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
  this->Rest = rest;
  this->LeafOfVertex = initial;
  this->NumberOfLeaves = CompactLabels(this->LeafOfVertex);
  this->Frames = numberOfFrames;
  this->Affine.clear();
  return AffineFitStatistics::BeginSegments(
    rest, this->LeafOfVertex, this->NumberOfLeaves, numberOfFrames, this->Affine);
}

Status MotionMergeLeaves::AddFrame(int frame, const Points& pose, std::vector<double>& buffer)
{
  const int frames = this->Frames;
  if (frame < 0 || frame >= frames || pose.rows() != this->Rest.rows())
  {
    return Status::Error("frame " + std::to_string(frame) + " of " + std::to_string(pose.rows()) +
      " vertices does not fit leaves of " + std::to_string(frames) + " frames and " +
      std::to_string(this->Rest.rows()) + " vertices");
  }
  AffineFitStatistics::AddSegmentsFrame(
    frame, pose, this->Rest, this->LeafOfVertex, this->Affine, buffer);
  return Status::Ok();
}

Status MotionMergeLeaves::Compute(
  const Trajectories& trajectories, const Labels& initial, int numberOfThreads)
{
  Status status = this->Begin(trajectories.RestPose(), initial, trajectories.NumberOfFrames());
  if (status)
  {
    // The same sums as AddFrame for every frame (identical results).
    AffineFitStatistics::AddSegmentsTrajectories(
      trajectories, this->LeafOfVertex, this->Affine, numberOfThreads);
  }
  return status;
}

Status BuildMotionMergeTree(MotionMergeLeaves start, const Triangles& triangles,
  MotionMergeCost cost, MotionMergeTree& tree, int numberOfThreads)
{
  const int n = static_cast<int>(start.LeafOfVertex.size());
  const Status status = CheckMesh(n, triangles);
  if (!status)
  {
    return status;
  }
  return BuildMotionMergeTree(
    std::move(start), BuildVertexAdjacency(n, triangles), cost, tree, numberOfThreads);
}

/// The tree builder's access to a tree's leaf count.
struct MotionMergeTreeAccess
{
  static void SetLeaves(MotionMergeTree& tree, int leaves) { tree.Leaves = leaves; }
};

namespace
{
/// The greedy merging of one tree in two phases, so that several trees can share the threads:
/// Start computes the leaves' residuals and the costs of the initial pairs (in parallel); Merge
/// makes the merges one after the other, computing each new pair's cost. A merge's new pairs
/// are few (about ten), too little work for a parallel region: under load from another process
/// every region waits for a descheduled thread, which made the elephant's rigid tree take 22 s
/// instead of 0.4 s when its new pairs ran in parallel. Trees therefore run concurrently, one per
/// thread, and a merge's costs go parallel only from hundreds of new pairs.
class MotionMergeTreeBuilder
{
public:
  Status Start(MotionMergeLeaves start, const VertexAdjacency& adjacency, MotionMergeCost cost,
    int numberOfThreads);
  /// The whole tree (the builder is empty afterwards).
  void Merge(MotionMergeTree& tree, int numberOfThreads);

private:
  /// The tree's cost of merging nodes x and y.
  double MergeCost(int x, int y) const
  {
    const AffineFitStatistics& sx = this->Stats[this->Slot[x]];
    const AffineFitStatistics& sy = this->Stats[this->Slot[y]];
    return this->Rigid
      ? AffineFitStatistics::MergedRigidResidual(sx, sy) - this->RigidResidual[x] -
        this->RigidResidual[y]
      : AffineFitStatistics::MergedResidual(sx, sy) - this->Residual[x] - this->Residual[y];
  }

  MotionMergeCost Cost = MotionMergeCost::Affine;
  bool Rigid = false;
  Labels LeafOfVertex;
  int Leaves = 0;
  std::vector<AffineFitStatistics> Stats; ///< by slot: a merged node takes its first part's
  std::vector<std::vector<int>> Neighbors; ///< by node, sorted
  /// The affine residual per node (the tree's TotalResidual) and, for the rigid cost, the rigid
  /// residual per node (from the same statistics).
  std::vector<double> Residual, RigidResidual;
  std::vector<int> Slot;
  std::vector<char> Alive;
  double Total = 0.0;
  std::vector<Candidate> InitialCandidates;
};

Status MotionMergeTreeBuilder::Start(MotionMergeLeaves start, const VertexAdjacency& adjacency,
  MotionMergeCost cost, int numberOfThreads)
{
  const int n = static_cast<int>(start.LeafOfVertex.size());
  if (static_cast<int>(start.Affine.size()) != start.NumberOfLeaves)
  {
    return Status::Error("the leaves have " + std::to_string(start.Affine.size()) +
      " statistics for " + std::to_string(start.NumberOfLeaves) + " leaves (Begin not called?)");
  }
  if (adjacency.NumberOfVertices() != n)
  {
    return Status::Error("the mesh adjacency has " + std::to_string(adjacency.NumberOfVertices()) +
      " vertices but the leaves " + std::to_string(n));
  }
  const int threads = ResolveThreadCount(numberOfThreads);
  this->Cost = cost;
  this->Rigid = cost == MotionMergeCost::Rigid;
  this->LeafOfVertex = std::move(start.LeafOfVertex);
  this->Leaves = start.NumberOfLeaves;
  this->Stats = std::move(start.Affine);
  const Labels& leaf = this->LeafOfVertex;
  const int leaves = this->Leaves;
  // Segment adjacency from the mesh edges (sorted, unique).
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
  this->Neighbors.assign(static_cast<size_t>(maxNodes), std::vector<int>());
  for (const auto& p : pairs)
  {
    this->Neighbors[p.first].push_back(p.second);
    this->Neighbors[p.second].push_back(p.first);
  }
  for (int s = 0; s < leaves; ++s)
  {
    std::sort(this->Neighbors[s].begin(), this->Neighbors[s].end());
  }
  this->Residual.assign(static_cast<size_t>(maxNodes), 0.0);
  this->RigidResidual.assign(this->Rigid ? static_cast<size_t>(maxNodes) : 0, 0.0);
  this->Slot.assign(static_cast<size_t>(maxNodes), -1);
  this->Alive.assign(static_cast<size_t>(maxNodes), 0);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int s = 0; s < leaves; ++s)
  {
    this->Residual[s] = this->Stats[s].Residual();
    if (this->Rigid)
    {
      this->RigidResidual[s] = this->Stats[s].RigidResidual();
    }
  }
  this->Total = 0.0;
  for (int s = 0; s < leaves; ++s)
  {
    this->Slot[s] = s;
    this->Alive[s] = 1;
    this->Total += this->Residual[s];
  }
  this->InitialCandidates.resize(pairs.size());
  const long long pairCount = static_cast<long long>(pairs.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
  for (long long i = 0; i < pairCount; ++i)
  {
    const int a = pairs[i].first, b = pairs[i].second;
    this->InitialCandidates[i] = Candidate{ this->MergeCost(a, b), a, b };
  }
  return Status::Ok();
}

void MotionMergeTreeBuilder::Merge(MotionMergeTree& tree, int numberOfThreads)
{
  const int threads = ResolveThreadCount(numberOfThreads);
  const int leaves = this->Leaves;
  std::priority_queue<Candidate, std::vector<Candidate>, CandidateAfter> queue(
    CandidateAfter(), std::move(this->InitialCandidates));
  tree.Steps.clear();
  tree.Steps.reserve(static_cast<size_t>(std::max(0, leaves - 1)));
  tree.InitialResidual = this->Total;
  tree.Cost = this->Cost;
  MotionMergeTreeAccess::SetLeaves(tree, leaves);

  std::vector<std::vector<int>>& neighbors = this->Neighbors;
  std::vector<AffineFitStatistics>& stats = this->Stats;
  std::vector<int>& slot = this->Slot;
  std::vector<char>& alive = this->Alive;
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
    this->Residual[c] = sa.Residual();
    if (this->Rigid)
    {
      this->RigidResidual[c] = sa.RigidResidual();
    }
    slot[c] = slot[a];
    alive[a] = alive[b] = 0;
    alive[c] = 1;
    this->Total += this->Residual[c] - this->Residual[a] - this->Residual[b];
    MotionMergeStep step;
    step.First = a;
    step.Second = b;
    step.Result = c;
    step.Cost = top.Cost;
    step.TotalResidual = this->Total;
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
#pragma omp parallel for num_threads(threads) schedule(static) if (count > 256)
    for (int i = 0; i < count; ++i)
    {
      newCosts[i] = this->MergeCost(nc[i], c);
    }
    for (int i = 0; i < count; ++i)
    {
      queue.push(Candidate{ newCosts[i], nc[i], c });
    }
  }
  tree.LeafOfVertex = std::move(this->LeafOfVertex);
  *this = MotionMergeTreeBuilder(); // the statistics' memory back
}

/// Start of one builder per cost (each with every thread), each merging its own copy of the
/// leaves (the last takes them).
Status StartTrees(MotionMergeLeaves&& leaves, const VertexAdjacency& adjacency,
  const std::vector<MotionMergeCost>& costs, int threads,
  std::vector<MotionMergeTreeBuilder>& builders)
{
  const int count = static_cast<int>(costs.size());
  builders.resize(costs.size());
  Status status = Status::Ok();
  for (int t = 0; t < count && status; ++t)
  {
    MotionMergeLeaves start;
    if (t == count - 1)
    {
      start = std::move(leaves);
    }
    else
    {
      // Each tree merges its own copy of the leaves' statistics (tens of MiB on a large mesh):
      // copied in parallel.
      start.Rest = leaves.Rest;
      start.LeafOfVertex = leaves.LeafOfVertex;
      start.NumberOfLeaves = leaves.NumberOfLeaves;
      start.Frames = leaves.Frames;
      start.Affine.resize(leaves.Affine.size());
      const int leafCount = static_cast<int>(leaves.Affine.size());
#pragma omp parallel for num_threads(threads) schedule(static)
      for (int s = 0; s < leafCount; ++s)
      {
        start.Affine[s] = leaves.Affine[s];
      }
    }
    status = builders[t].Start(std::move(start), adjacency, costs[t], threads);
  }
  return status;
}
} // namespace

Status BuildMotionMergeTree(MotionMergeLeaves start, const VertexAdjacency& adjacency,
  MotionMergeCost cost, MotionMergeTree& tree, int numberOfThreads)
{
  MotionMergeTreeBuilder builder;
  const Status status = builder.Start(std::move(start), adjacency, cost, numberOfThreads);
  if (status)
  {
    builder.Merge(tree, numberOfThreads);
  }
  return status;
}

Status BuildMotionMergeTrees(const Trajectories& trajectories, const Triangles& triangles,
  const Labels& initial, const std::vector<MotionMergeCost>& costs,
  std::vector<MotionMergeTree>& trees, int numberOfThreads)
{
  MotionMergeLeaves leaves;
  Status status = leaves.Compute(trajectories, initial, numberOfThreads);
  if (!status)
  {
    return status;
  }
  return BuildMotionMergeTrees(std::move(leaves), triangles, costs, trees, numberOfThreads);
}

Status BuildMotionMergeTrees(MotionMergeLeaves&& leaves, const Triangles& triangles,
  const std::vector<MotionMergeCost>& costs, std::vector<MotionMergeTree>& trees,
  int numberOfThreads)
{
  if (costs.empty())
  {
    return Status::Error("BuildMotionMergeTrees needs at least one merge cost");
  }
  const int n = static_cast<int>(leaves.LeafOfVertex.size());
  Status status = CheckMesh(n, triangles);
  if (!status)
  {
    return status;
  }
  const int count = static_cast<int>(costs.size());
  const int threads = ResolveThreadCount(numberOfThreads);
  // Each tree's initial pairs with every thread, then the trees' merges concurrently, a thread
  // each. Measured on elephant-gallop with 2 threads: 0.48-0.50 s, where one tree after the
  // other with each merge's new pairs in parallel took 0.45-0.50 s unloaded but 22 s with
  // another process busy on one core.
  std::vector<MotionMergeTreeBuilder> builders;
  status = StartTrees(
    std::move(leaves), BuildVertexAdjacency(n, triangles), costs, threads, builders);
  if (!status)
  {
    return status;
  }
  trees.assign(costs.size(), MotionMergeTree());
  const int outer = std::max(1, std::min(threads, count));
  const int inner = std::max(1, threads / outer);
#pragma omp parallel for num_threads(outer) schedule(dynamic, 1)
  for (int t = 0; t < count; ++t)
  {
    builders[t].Merge(trees[t], inner);
  }
  return Status::Ok();
}

Status CutAndRefine(const MotionMergeTree& tree, const Points& rest, const PoseList& frames,
  const Triangles& triangles, int numberOfSegments, const MotionMergeRefineParameters& parameters,
  Labels& labels, MotionMergeRefineResult& result, int numberOfThreads)
{
  return CutAndRefine(std::vector<const MotionMergeTree*>{ &tree }, rest, frames, triangles,
    numberOfSegments, parameters, labels, result, numberOfThreads);
}

Status CutAndRefine(const MotionMergeTree& tree, const Trajectories& trajectories,
  const Triangles& triangles, int numberOfSegments, const MotionMergeRefineParameters& parameters,
  Labels& labels, MotionMergeRefineResult& result, int numberOfThreads)
{
  return CutAndRefine(std::vector<const MotionMergeTree*>{ &tree }, trajectories, triangles,
    numberOfSegments, parameters, labels, result, numberOfThreads);
}

namespace
{
/// The motion merge of refined segments `segments` (ids 0..S−1) given their statistics (S, by
/// id) down to `count` segments with `cost`: `groupOf` (S) is the merged segment of each
/// refined one (0..count−1, in order of first appearance by vertex).
Status MergeRefined(const Labels& segments, const VertexAdjacency& adjacency, int count,
  MotionMergeCost cost, const std::vector<AffineFitStatistics>& statistics,
  std::vector<int>& groupOf, int numberOfThreads)
{
  const int n = static_cast<int>(segments.size());
  MotionMergeLeaves leaves; // the tree reads neither Rest nor Frames
  leaves.LeafOfVertex = segments;
  leaves.NumberOfLeaves = CompactLabels(leaves.LeafOfVertex);
  std::vector<int> segmentOfLeaf(static_cast<size_t>(leaves.NumberOfLeaves), 0);
  for (int v = 0; v < n; ++v)
  {
    segmentOfLeaf[leaves.LeafOfVertex[v]] = segments[v];
  }
  leaves.Affine.reserve(segmentOfLeaf.size());
  for (const int segment : segmentOfLeaf)
  {
    leaves.Affine.push_back(statistics[segment]);
  }
  MotionMergeTree tree;
  Labels merged;
  Status status = BuildMotionMergeTree(std::move(leaves), adjacency, cost, tree, numberOfThreads);
  if (status)
  {
    status = tree.Cut(count, merged);
  }
  if (!status)
  {
    return status;
  }
  groupOf.assign(statistics.size(), 0);
  for (int v = 0; v < n; ++v)
  {
    groupOf[segments[v]] = merged[v];
  }
  return Status::Ok();
}

/// The segmentation into `count` groups of refined segments (`groupOf`, by segment id) and the
/// groups' statistics, each the sum of its segments' (added in order of first appearance by
/// vertex, the order of the merge tree's leaves).
void GroupSegments(const Labels& segments, const std::vector<int>& groupOf, int count,
  const std::vector<AffineFitStatistics>& statistics, Labels& grouped,
  std::vector<AffineFitStatistics>& sums)
{
  grouped.resize(segments.size());
  sums.assign(
    static_cast<size_t>(count), AffineFitStatistics(statistics.front().NumberOfFrames()));
  std::vector<char> added(statistics.size(), 0);
  for (Eigen::Index v = 0; v < segments.size(); ++v)
  {
    const int segment = segments[v];
    grouped[v] = groupOf[segment];
    if (!added[segment])
    {
      added[segment] = 1;
      sums[groupOf[segment]].Merge(statistics[segment]);
    }
  }
}

/// The variants of CutAndRefine, in their order of preference on ties.
enum class RefineVariant
{
  OneStage,   ///< cut N, refine
  TwoStage,   ///< cut Factor·N, refine, merge to N, refine
  MultiLevel, ///< cut Factor·N, then refine and merge by halves down to N
};

/// The grouping a chain's result came from, when not its own cuts and merges.
enum class RefineAlternative
{
  None,
  Regrouped, ///< the regrouped last merge (two-stage, multi-level)
  Spectral,  ///< the spectral grouping of a finer cut (one-stage)
};

/// One variant of one tree: an independent chain of refinements and merges.
struct RefineChain
{
  int Tree = 0;
  RefineVariant Variant = RefineVariant::OneStage;
  int StartCount = 0; ///< segments of the first cut
  Labels Refined;     ///< the refined N segments
  double Error = 0.0; ///< their total squared affine-fit error
  RefineAlternative Alternative = RefineAlternative::None; ///< where Refined came from
  Status Outcome = Status::Ok();
};

/// The chains that CutAndRefine runs for `tree` (see MotionMergeRefineParameters), in
/// preference order.
std::vector<RefineChain> PlanChains(const MotionMergeTree& tree, int treeIndex,
  int numberOfSegments, const MotionMergeRefineParameters& parameters)
{
  const int leaves = tree.MaximumNumberOfSegments();
  auto level = [&](double factor) {
    return static_cast<int>(std::min<double>(leaves, std::round(factor * numberOfSegments)));
  };
  const int finer = level(parameters.TwoStageFactor);
  const bool twoStage = parameters.TwoStageFactor > 1.0 && finer > numberOfSegments;
  const int finest = level(parameters.MultiLevelFactor);
  const bool multiLevel = parameters.MultiLevelFactor > 1.0 && finest > numberOfSegments &&
    finest > (twoStage ? finer : numberOfSegments) &&
    (!parameters.MultiLevelRigidTreesOnly || tree.Cost == MotionMergeCost::Rigid);
  std::vector<RefineChain> chains;
  auto add = [&](RefineVariant variant, int startCount) {
    RefineChain chain;
    chain.Tree = treeIndex;
    chain.Variant = variant;
    chain.StartCount = startCount;
    chains.push_back(std::move(chain));
  };
  add(RefineVariant::OneStage, numberOfSegments);
  if (twoStage)
  {
    add(RefineVariant::TwoStage, finer);
  }
  if (multiLevel)
  {
    add(RefineVariant::MultiLevel, finest);
  }
  return chains;
}

/// The spectral grouping of the one-stage variant (MotionMergeRefineParameters::
/// SpectralGroupingFactor): the tree's cut at M = min(#leaves, round(factor·N)) segments grouped
/// into N by GroupSegmentsSpectrally, as labels and summed statistics; `grouped` stays empty when
/// M is not above N or above MaximumSpectralGroupingUnits.
Status SpectralAlternative(const MotionMergeTree& tree, const Trajectories& trajectories,
  const RefinementMesh& mesh, int numberOfSegments, double factor, Labels& grouped,
  std::vector<AffineFitStatistics>& sums)
{
  const int units = static_cast<int>(std::min<double>(
    tree.MaximumNumberOfSegments(), std::round(factor * numberOfSegments)));
  if (units <= numberOfSegments || units > MaximumSpectralGroupingUnits)
  {
    return Status::Ok();
  }
  Labels cut;
  std::vector<AffineFitStatistics> statistics;
  std::vector<int> groupOf;
  Status status = tree.Cut(units, cut);
  if (status)
  {
    status = AffineFitStatistics::ComputeSegments(trajectories, cut, units, statistics, 1);
  }
  if (status)
  {
    status =
      GroupSegmentsSpectrally(mesh.Adjacency, cut, statistics, numberOfSegments, groupOf);
  }
  if (status)
  {
    GroupSegments(cut, groupOf, numberOfSegments, statistics, grouped, sums);
  }
  return status;
}

/// Runs a chain: cut the tree at its start count, refine, then merge (by halves for the
/// multi-level variant, else straight to N) and refine, until N segments are refined. The
/// statistics of the refined segments are carried through the merges into the next refinement.
/// A chain may also refine an alternative grouping into N and keep the lower error of the two
/// (ties: its own): with `regroup`, the regrouped last merge (Regrouping.h) when that moved
/// anything; for the one-stage variant with `spectralFactor` > 1, the spectral grouping
/// (SpectralAlternative).
void RunChain(const MotionMergeTree& tree, const Trajectories& trajectories,
  const RefinementMesh& mesh, int numberOfSegments, int refinementIterations, bool regroup,
  double spectralFactor, RefineChain& chain, int numberOfThreads)
{
  BoundaryRefinementParameters refine;
  refine.MaximumIterations = refinementIterations;
  const bool halve = chain.Variant == RefineVariant::MultiLevel;
  int count = chain.StartCount;
  Labels current;
  chain.Outcome = tree.Cut(count, current);
  std::vector<AffineFitStatistics> statistics; // computed by the first refinement
  Labels alternative;                          // an alternative grouping into N, if any
  std::vector<AffineFitStatistics> alternativeStatistics;
  RefineAlternative kind = RefineAlternative::None;
  if (chain.Outcome && chain.Variant == RefineVariant::OneStage && spectralFactor > 1.0)
  {
    chain.Outcome = SpectralAlternative(tree, trajectories, mesh, numberOfSegments,
      spectralFactor, alternative, alternativeStatistics);
    kind = RefineAlternative::Spectral;
  }
  while (chain.Outcome)
  {
    BoundaryRefinementResult refined;
    chain.Outcome = RefineBoundaries(
      trajectories, mesh, current, refine, chain.Refined, refined, statistics, numberOfThreads);
    if (!chain.Outcome)
    {
      return;
    }
    chain.Error = refined.FinalError();
    if (count == numberOfSegments)
    {
      break;
    }
    count = halve ? std::max(numberOfSegments, count / 2) : numberOfSegments;
    std::vector<int> groupOf;
    chain.Outcome = MergeRefined(
      chain.Refined, mesh.Adjacency, count, tree.Cost, statistics, groupOf, numberOfThreads);
    if (chain.Outcome && regroup && count == numberOfSegments)
    {
      std::vector<int> regroupedOf = groupOf;
      RegroupingResult moves;
      chain.Outcome = RegroupSegments(mesh.Adjacency, chain.Refined, statistics,
        RegroupingParameters(), regroupedOf, moves);
      if (chain.Outcome && moves.Moves > 0)
      {
        GroupSegments(
          chain.Refined, regroupedOf, count, statistics, alternative, alternativeStatistics);
        kind = RefineAlternative::Regrouped;
      }
    }
    if (chain.Outcome)
    {
      std::vector<AffineFitStatistics> sums;
      GroupSegments(chain.Refined, groupOf, count, statistics, current, sums);
      statistics.swap(sums);
    }
  }
  if (!chain.Outcome || alternative.size() == 0)
  {
    return;
  }
  Labels refinedAlternative;
  BoundaryRefinementResult refined;
  chain.Outcome = RefineBoundaries(trajectories, mesh, alternative, refine, refinedAlternative,
    refined, alternativeStatistics, numberOfThreads);
  if (chain.Outcome && refined.FinalError() < chain.Error)
  {
    chain.Refined.swap(refinedAlternative);
    chain.Error = refined.FinalError();
    chain.Alternative = kind;
  }
}

/// The chains' indices, those that start from the most segments (the longest) first.
std::vector<int> LongestFirst(const std::vector<RefineChain>& chains)
{
  std::vector<int> order(chains.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&chains](int x, int y) { return chains[x].StartCount > chains[y].StartCount; });
  return order;
}

/// Checks `tree` for a refinement to N segments and appends its chains (PlanChains) to `chains`.
Status PlanTreeChains(const MotionMergeTree& tree, int treeIndex,
  const Trajectories& trajectories, int numberOfSegments,
  const MotionMergeRefineParameters& parameters, std::vector<RefineChain>& chains)
{
  if (tree.NumberOfVertices() != trajectories.NumberOfVertices())
  {
    return Status::Error("the merge tree has " + std::to_string(tree.NumberOfVertices()) +
      " vertices but the mesh has " + std::to_string(trajectories.NumberOfVertices()));
  }
  Labels cut;
  const Status reachable = tree.Cut(numberOfSegments, cut); // the count's own checks
  if (!reachable)
  {
    return reachable;
  }
  for (RefineChain& chain : PlanChains(tree, treeIndex, numberOfSegments, parameters))
  {
    chains.push_back(std::move(chain));
  }
  return Status::Ok();
}

/// The result of run chains (in tree order, each tree's in preference order): per tree, the
/// variant of lowest error (ties: the earlier variant), then the tree of lowest error (ties: the
/// earlier tree).
Status ChooseRefined(std::vector<RefineChain>& chains, int numberOfTrees, Labels& labels,
  MotionMergeRefineResult& result)
{
  std::vector<MotionMergeRefineResult> results(static_cast<size_t>(numberOfTrees));
  std::vector<int> chosen(static_cast<size_t>(numberOfTrees), -1);
  for (int i = 0; i < static_cast<int>(chains.size()); ++i)
  {
    const RefineChain& chain = chains[i];
    if (!chain.Outcome)
    {
      return chain.Outcome;
    }
    MotionMergeRefineResult& r = results[chain.Tree];
    switch (chain.Variant)
    {
      case RefineVariant::OneStage:
        r.OneStageError = chain.Error;
        break;
      case RefineVariant::TwoStage:
        r.TwoStageError = chain.Error;
        break;
      case RefineVariant::MultiLevel:
        r.MultiLevelError = chain.Error;
        break;
    }
    int& best = chosen[chain.Tree];
    if (best < 0 || chain.Error < chains[best].Error)
    {
      best = i;
      r.Error = chain.Error;
      r.UsedTwoStage = chain.Variant == RefineVariant::TwoStage;
      r.UsedMultiLevel = chain.Variant == RefineVariant::MultiLevel;
      r.UsedRegrouping = chain.Alternative == RefineAlternative::Regrouped;
      r.UsedSpectralGrouping = chain.Alternative == RefineAlternative::Spectral;
    }
  }
  int best = 0;
  for (int t = 1; t < numberOfTrees; ++t)
  {
    if (results[t].Error < results[best].Error)
    {
      best = t;
    }
  }
  result = results[best];
  result.UsedTree = best;
  labels.swap(chains[chosen[best]].Refined);
  CompactLabels(labels);
  return Status::Ok();
}
} // namespace

Status CutAndRefine(const std::vector<const MotionMergeTree*>& trees, const Points& rest,
  const PoseList& frames, const Triangles& triangles, int numberOfSegments,
  const MotionMergeRefineParameters& parameters, Labels& labels, MotionMergeRefineResult& result,
  int numberOfThreads)
{
  result = MotionMergeRefineResult();
  Trajectories trajectories;
  Status status = trajectories.Assign(rest, frames, numberOfThreads);
  if (!status)
  {
    return status;
  }
  return CutAndRefine(trees, trajectories, triangles, numberOfSegments, parameters, labels,
    result, numberOfThreads);
}

Status CutAndRefine(const std::vector<const MotionMergeTree*>& trees,
  const Trajectories& trajectories, const Triangles& triangles, int numberOfSegments,
  const MotionMergeRefineParameters& parameters, Labels& labels, MotionMergeRefineResult& result,
  int numberOfThreads)
{
  result = MotionMergeRefineResult();
  if (trees.empty())
  {
    return Status::Error("CutAndRefine needs at least one merge tree");
  }
  for (const MotionMergeTree* tree : trees)
  {
    if (!tree)
    {
      return Status::Error("CutAndRefine was given a null merge tree");
    }
  }
  // The chains (variants of each tree) are independent: with several threads they run
  // concurrently, the longest first (the multi-level chains cost most), each on its share of
  // the threads. Every chain's result is identical for any thread count, and the choice is made
  // afterwards in tree and variant order, so the result is too. (A thread per tree left one
  // core idle for the last third: the rigid tree's chains take longer.)
  const int threads = ResolveThreadCount(numberOfThreads);
  std::vector<RefineChain> chains;
  for (int t = 0; t < static_cast<int>(trees.size()); ++t)
  {
    const Status planned =
      PlanTreeChains(*trees[t], t, trajectories, numberOfSegments, parameters, chains);
    if (!planned)
    {
      return planned;
    }
  }
  RefinementMesh mesh;
  Status status = BuildRefinementMesh(trajectories.NumberOfVertices(), triangles, mesh, threads);
  if (!status)
  {
    return status;
  }
  const std::vector<int> order = LongestFirst(chains);
  const int count = static_cast<int>(chains.size());
  const int outer = std::max(1, std::min(threads, count));
  const int inner = std::max(1, threads / outer);
#pragma omp parallel for num_threads(outer) schedule(dynamic, 1)
  for (int i = 0; i < count; ++i)
  {
    RefineChain& chain = chains[order[i]];
    RunChain(*trees[chain.Tree], trajectories, mesh, numberOfSegments,
      parameters.RefinementIterations, parameters.RegroupLastMerge,
      parameters.SpectralGroupingFactor, chain, inner);
  }
  return ChooseRefined(chains, static_cast<int>(trees.size()), labels, result);
}

Status BuildTreesAndCutAndRefine(const Trajectories& trajectories, const Triangles& triangles,
  const Labels& initial, const std::vector<MotionMergeCost>& costs, int numberOfSegments,
  const MotionMergeRefineParameters& parameters, std::vector<MotionMergeTree>& trees,
  Labels& labels, MotionMergeRefineResult& result, int numberOfThreads)
{
  return BuildTreesAndCutAndRefine(trajectories, triangles, std::vector<Labels>{ initial }, costs,
    numberOfSegments, parameters, trees, labels, result, numberOfThreads);
}

Status BuildTreesAndCutAndRefine(const Trajectories& trajectories, const Triangles& triangles,
  const std::vector<Labels>& initials, const std::vector<MotionMergeCost>& costs,
  int numberOfSegments, const MotionMergeRefineParameters& parameters,
  std::vector<MotionMergeTree>& trees, Labels& labels, MotionMergeRefineResult& result,
  int numberOfThreads)
{
  result = MotionMergeRefineResult();
  if (costs.empty() || initials.empty())
  {
    return Status::Error(
      "BuildTreesAndCutAndRefine needs at least one initial segmentation and one merge cost");
  }
  const int n = trajectories.NumberOfVertices();
  Status status = CheckMesh(n, triangles);
  if (!status)
  {
    return status;
  }
  const int threads = ResolveThreadCount(numberOfThreads);
  // The refinement mesh first: the trees start from its vertex adjacency.
  RefinementMesh mesh;
  status = BuildRefinementMesh(n, triangles, mesh, threads);
  // Trees initial-major: every cost of the first initial segmentation, then of the next.
  std::vector<MotionMergeTreeBuilder> builders;
  for (size_t i = 0; i < initials.size() && status; ++i)
  {
    MotionMergeLeaves leaves;
    status = leaves.Compute(trajectories, initials[i], threads);
    std::vector<MotionMergeTreeBuilder> started;
    if (status)
    {
      status = StartTrees(std::move(leaves), mesh.Adjacency, costs, threads, started);
    }
    std::move(started.begin(), started.end(), std::back_inserter(builders));
  }
  if (!status)
  {
    return status;
  }
  // One work list for every thread: the trees' merges first, then each tree's chains (the
  // longest first) as soon as that tree is built, so that no thread idles while the slower
  // tree (the rigid one) is still merging. Every job is the same for any thread count.
  const int count = static_cast<int>(builders.size());
  trees.assign(builders.size(), MotionMergeTree());
  std::vector<std::vector<RefineChain>> chains(builders.size());
  std::vector<Status> planned(builders.size(), Status::Ok());
  struct Job
  {
    int Tree;
    int Chain; ///< −1: the tree's merges
  };
  std::deque<Job> jobs;
  for (int t = 0; t < count; ++t)
  {
    jobs.push_back(Job{ t, -1 });
  }
  int treesMerging = count;
  std::mutex lock;
#pragma omp parallel num_threads(threads)
  while (true)
  {
    Job job{ -1, -1 };
    bool finished = false;
    {
      const std::lock_guard<std::mutex> guard(lock);
      if (!jobs.empty())
      {
        job = jobs.front();
        jobs.pop_front();
      }
      finished = jobs.empty() && job.Tree < 0 && treesMerging == 0;
    }
    if (finished)
    {
      break;
    }
    if (job.Tree < 0)
    {
      std::this_thread::yield(); // the chains to come wait for a tree still merging
      continue;
    }
    if (job.Chain >= 0)
    {
      RunChain(trees[job.Tree], trajectories, mesh, numberOfSegments,
        parameters.RefinementIterations, parameters.RegroupLastMerge,
        parameters.SpectralGroupingFactor, chains[job.Tree][job.Chain], 1);
      continue;
    }
    MotionMergeTree& tree = trees[job.Tree];
    builders[job.Tree].Merge(tree, 1);
    planned[job.Tree] = PlanTreeChains(
      tree, job.Tree, trajectories, numberOfSegments, parameters, chains[job.Tree]);
    const std::lock_guard<std::mutex> guard(lock);
    for (const int c : LongestFirst(chains[job.Tree]))
    {
      jobs.push_back(Job{ job.Tree, c });
    }
    --treesMerging;
  }
  std::vector<RefineChain> all;
  for (int t = 0; t < count; ++t)
  {
    if (!planned[t])
    {
      return planned[t];
    }
    for (RefineChain& chain : chains[t])
    {
      all.push_back(std::move(chain));
    }
  }
  return ChooseRefined(all, count, labels, result);
}

double VertexTreeStatisticsMiB(int numberOfVertices, int numberOfFrames)
{
  return AffineFitStatistics::SizeInBytes(numberOfFrames) * std::max(0, numberOfVertices) /
    (1024.0 * 1024.0);
}

bool VertexTreesFit(int numberOfVertices, int numberOfFrames, double limitMiB)
{
  return limitMiB > 0.0 && VertexTreeStatisticsMiB(numberOfVertices, numberOfFrames) <= limitMiB;
}

Status CutMergeTrees(const std::vector<MotionMergeTree>& trees, const Trajectories& trajectories,
  const Triangles& triangles, int numberOfSegments, const MotionMergeRefineParameters& parameters,
  Labels& labels, MotionMergeRefineResult& result, int numberOfThreads)
{
  result = MotionMergeRefineResult();
  if (trees.empty())
  {
    return Status::Error("CutMergeTrees needs at least one merge tree");
  }
  if (parameters.RefinementIterations <= 0)
  {
    const MotionMergeTree& first = trees.front();
    const Status status = first.Cut(numberOfSegments, labels);
    result.Error = first.TotalResidual(numberOfSegments);
    result.OneStageError = result.Error;
    return status;
  }
  std::vector<const MotionMergeTree*> candidates;
  for (const MotionMergeTree& tree : trees)
  {
    candidates.push_back(&tree);
  }
  return CutAndRefine(candidates, trajectories, triangles, numberOfSegments, parameters, labels,
    result, numberOfThreads);
}
} // namespace animseg
