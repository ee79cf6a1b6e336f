#include "animseg/SegmentGraph.h"

#include "animseg/Threads.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace animseg
{
size_t SegmentGraph::MemoryBytes() const
{
  return sizeof(int) *
    (static_cast<size_t>(this->VertexSegment.size()) + this->MinVertex.size() + this->Cav.size() +
      this->NumberOfClusters.size() + this->NeighborOffsets.size() + this->Neighbors.size() +
      this->EdgeA.size() + this->EdgeB.size() + this->EdgeFirstDifference.size() +
      this->PoseEdgeOffsets.size() + this->PoseEdges.size()) +
    sizeof(std::int64_t) * (this->Area.size() + this->ClusterArea.size() + this->ParentArea.size());
}

namespace
{
/// The checks of BuildSegmentGraph that need no segments (the pose labels are checked against
/// them in AssignPoseClusters); `total` is the mesh area.
Status CheckGraphInput(const VertexAdjacency& adjacency, const std::vector<Labels>& poseLabels,
  const Labels& segments, const Eigen::VectorXd& vertexAreas, double& total)
{
  const int n = adjacency.NumberOfVertices();
  const int k = static_cast<int>(poseLabels.size());
  if (k < 1)
  {
    return Status::Error("the segment graph needs the cluster labels of at least one pose");
  }
  if (segments.size() != n)
  {
    std::ostringstream msg;
    msg << "the segmentation has " << segments.size() << " labels, the mesh has " << n << " vertices";
    return Status::Error(msg.str());
  }
  if (vertexAreas.size() != n)
  {
    std::ostringstream msg;
    msg << "there are " << vertexAreas.size() << " vertex areas, the mesh has " << n << " vertices";
    return Status::Error(msg.str());
  }
  for (int p = 0; p < k; ++p)
  {
    if (poseLabels[static_cast<size_t>(p)].size() != n)
    {
      std::ostringstream msg;
      msg << "pose " << p << " has " << poseLabels[static_cast<size_t>(p)].size()
          << " cluster labels, the mesh has " << n << " vertices";
      return Status::Error(msg.str());
    }
  }
  total = 0.0;
  for (int v = 0; v < n; ++v)
  {
    if (!std::isfinite(vertexAreas[v]) || vertexAreas[v] < 0.0)
    {
      std::ostringstream msg;
      msg << "vertex " << v << " has an invalid area (" << vertexAreas[v] << ")";
      return Status::Error(msg.str());
    }
    if (segments[v] < 0)
    {
      std::ostringstream msg;
      msg << "the segmentation has a negative label (" << segments[v] << ") at vertex " << v;
      return Status::Error(msg.str());
    }
    total += vertexAreas[v];
  }
  if (!(total > 0.0) || !std::isfinite(total))
  {
    return Status::Error("the mesh area is not positive and finite");
  }
  return Status::Ok();
}

/// The vertices of each segment (CSR, ascending).
struct SegmentVertices
{
  std::vector<int> Offsets; ///< r+1
  std::vector<int> List;    ///< #V

  explicit SegmentVertices(const SegmentGraph& g)
    : Offsets(static_cast<size_t>(g.NumberOfSegments) + 1, 0)
    , List(static_cast<size_t>(g.NumberOfVertices))
  {
    const int n = g.NumberOfVertices;
    for (int v = 0; v < n; ++v)
    {
      ++this->Offsets[static_cast<size_t>(g.VertexSegment[v]) + 1];
    }
    std::partial_sum(this->Offsets.begin(), this->Offsets.end(), this->Offsets.begin());
    std::vector<int> fill(this->Offsets.begin(), this->Offsets.end() - 1);
    for (int v = 0; v < n; ++v)
    {
      this->List[static_cast<size_t>(fill[static_cast<size_t>(g.VertexSegment[v])]++)] = v;
    }
  }
};

/// The area units and the smallest vertex of each segment.
void AssignSegmentAreas(const Eigen::VectorXd& vertexAreas, double total, SegmentGraph& g)
{
  const int r = g.NumberOfSegments;
  g.Area.assign(static_cast<size_t>(r), 0);
  g.MinVertex.assign(static_cast<size_t>(r), -1);
  const double scale = static_cast<double>(AreaUnitsTotal) / total;
  for (int v = 0; v < g.NumberOfVertices; ++v)
  {
    const std::int64_t units = std::max<std::int64_t>(1, std::llround(vertexAreas[v] * scale));
    const int s = g.VertexSegment[v];
    g.Area[static_cast<size_t>(s)] += units;
    if (g.MinVertex[static_cast<size_t>(s)] < 0)
    {
      g.MinVertex[static_cast<size_t>(s)] = v;
    }
  }
}

/// The cluster of each segment in pose p, `clusters` (the pose's labels `L`), after checking
/// that each segment is uniform in the pose; `largest` is the largest label.
Status SegmentClusters(
  const SegmentGraph& g, int p, const Labels& L, std::vector<int>& clusters, int& largest)
{
  for (int s = 0; s < g.NumberOfSegments; ++s)
  {
    clusters[static_cast<size_t>(s)] = L[g.MinVertex[static_cast<size_t>(s)]];
  }
  // Uniformity, in vertex order (sequential reads).
  largest = 0;
  for (int v = 0; v < g.NumberOfVertices; ++v)
  {
    const int label = L[v];
    const int expected = clusters[static_cast<size_t>(g.VertexSegment[v])];
    if (label != expected || label < 0)
    {
      std::ostringstream msg;
      if (label < 0)
      {
        msg << "pose " << p << " has a negative cluster label (" << label << ") at vertex " << v;
      }
      else
      {
        msg << "the segmentation is not a refinement of the clusters of pose " << p
            << ": vertices " << g.MinVertex[static_cast<size_t>(g.VertexSegment[v])] << " and "
            << v << " are in one segment but in clusters " << expected << " and " << label;
      }
      return Status::Error(msg.str());
    }
    largest = std::max(largest, label);
  }
  return Status::Ok();
}

/// Writes the segments' `clusters` (labels up to `largest`) as compact ids in order of first
/// appearance by segment into `cav` and returns their number; `table` is scratch.
int CompactClusters(const std::vector<int>& clusters, int largest, int numberOfVertices,
  std::vector<int>& table, int* cav)
{
  const int r = static_cast<int>(clusters.size());
  int m = 0;
  if (largest < 4 * numberOfVertices + 1024)
  {
    table.assign(static_cast<size_t>(largest) + 1, -1);
    for (int s = 0; s < r; ++s)
    {
      int& id = table[static_cast<size_t>(clusters[static_cast<size_t>(s)])];
      if (id < 0)
      {
        id = m++;
      }
      cav[s] = id;
    }
  }
  else
  {
    std::unordered_map<int, int> compact;
    for (int s = 0; s < r; ++s)
    {
      auto it = compact.emplace(clusters[static_cast<size_t>(s)], m).first;
      if (it->second == m)
      {
        ++m;
      }
      cav[s] = it->second;
    }
  }
  return m;
}

/// CAV: each segment must be uniform in each pose; labels compacted per pose.
Status AssignPoseClusters(const std::vector<Labels>& poseLabels, SegmentGraph& g)
{
  const int k = g.NumberOfPoses, r = g.NumberOfSegments;
  g.Cav.assign(static_cast<size_t>(k) * static_cast<size_t>(r), 0);
  g.NumberOfClusters.assign(static_cast<size_t>(k), 0);
  std::vector<int> clusters(static_cast<size_t>(r));
  std::vector<int> table;
  for (int p = 0; p < k; ++p)
  {
    int largest = 0;
    const Status status =
      SegmentClusters(g, p, poseLabels[static_cast<size_t>(p)], clusters, largest);
    if (!status)
    {
      return status;
    }
    int* cav = g.Cav.data() + static_cast<size_t>(p) * static_cast<size_t>(r);
    g.NumberOfClusters[static_cast<size_t>(p)] =
      CompactClusters(clusters, largest, g.NumberOfVertices, table, cav);
  }
  return Status::Ok();
}

/// Segment adjacency (CSR, sorted, unique).
void AssignSegmentNeighbors(
  const VertexAdjacency& adjacency, const SegmentVertices& vertices, SegmentGraph& g)
{
  const int r = g.NumberOfSegments;
  g.NeighborOffsets.assign(static_cast<size_t>(r) + 1, 0);
  std::vector<int> mark(static_cast<size_t>(r), -1);
  std::vector<int> local;
  for (int s = 0; s < r; ++s)
  {
    local.clear();
    for (int i = vertices.Offsets[static_cast<size_t>(s)];
         i < vertices.Offsets[static_cast<size_t>(s) + 1]; ++i)
    {
      const int v = vertices.List[static_cast<size_t>(i)];
      for (const int* it = adjacency.Begin(v); it != adjacency.End(v); ++it)
      {
        const int t = g.VertexSegment[*it];
        if (t != s && mark[static_cast<size_t>(t)] != s)
        {
          mark[static_cast<size_t>(t)] = s;
          local.push_back(t);
        }
      }
    }
    std::sort(local.begin(), local.end());
    g.Neighbors.insert(g.Neighbors.end(), local.begin(), local.end());
    g.NeighborOffsets[static_cast<size_t>(s) + 1] = static_cast<int>(g.Neighbors.size());
  }
}

/// Edges (s < t), their first differing pose, and the edges grouped by it.
void AssignEdges(SegmentGraph& g)
{
  const int k = g.NumberOfPoses, r = g.NumberOfSegments;
  for (int s = 0; s < r; ++s)
  {
    for (int i = g.NeighborOffsets[static_cast<size_t>(s)];
         i < g.NeighborOffsets[static_cast<size_t>(s) + 1]; ++i)
    {
      const int t = g.Neighbors[static_cast<size_t>(i)];
      if (s < t)
      {
        int p = 0;
        while (p < k &&
          g.Cav[static_cast<size_t>(p) * r + static_cast<size_t>(s)] ==
            g.Cav[static_cast<size_t>(p) * r + static_cast<size_t>(t)])
        {
          ++p;
        }
        g.EdgeA.push_back(s);
        g.EdgeB.push_back(t);
        g.EdgeFirstDifference.push_back(p);
      }
    }
  }
  const int m = static_cast<int>(g.EdgeA.size());
  g.PoseEdgeOffsets.assign(static_cast<size_t>(k) + 2, 0);
  for (int e = 0; e < m; ++e)
  {
    ++g.PoseEdgeOffsets[static_cast<size_t>(g.EdgeFirstDifference[static_cast<size_t>(e)]) + 1];
  }
  std::partial_sum(g.PoseEdgeOffsets.begin(), g.PoseEdgeOffsets.end(), g.PoseEdgeOffsets.begin());
  g.PoseEdges.assign(static_cast<size_t>(m), 0);
  std::vector<int> fill(g.PoseEdgeOffsets.begin(), g.PoseEdgeOffsets.end() - 1);
  for (int e = 0; e < m; ++e)
  {
    g.PoseEdges[static_cast<size_t>(
      fill[static_cast<size_t>(g.EdgeFirstDifference[static_cast<size_t>(e)])]++)] = e;
  }
}

/// Cluster areas per pose.
void AssignClusterAreas(SegmentGraph& g)
{
  const int k = g.NumberOfPoses, r = g.NumberOfSegments;
  g.ClusterArea.assign(static_cast<size_t>(k) * static_cast<size_t>(r), 0);
  std::vector<std::int64_t> sum;
  for (int p = 0; p < k; ++p)
  {
    const int* cav = g.Cav.data() + static_cast<size_t>(p) * r;
    sum.assign(static_cast<size_t>(g.NumberOfClusters[static_cast<size_t>(p)]), 0);
    for (int s = 0; s < r; ++s)
    {
      sum[static_cast<size_t>(cav[s])] += g.Area[static_cast<size_t>(s)];
    }
    std::int64_t* out = g.ClusterArea.data() + static_cast<size_t>(p) * r;
    for (int s = 0; s < r; ++s)
    {
      out[s] = sum[static_cast<size_t>(cav[s])];
    }
  }
}

/// Parent areas: components of the edges with first difference >= p, for p = k .. 0.
void AssignParentAreas(SegmentGraph& g)
{
  const int k = g.NumberOfPoses, r = g.NumberOfSegments;
  g.ParentArea.assign(static_cast<size_t>(k) * static_cast<size_t>(r), 0);
  std::vector<int> parent(static_cast<size_t>(r));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::int64_t> area(g.Area.begin(), g.Area.end());
  auto find = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x)
    {
      parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
      x = parent[static_cast<size_t>(x)];
    }
    return x;
  };
  for (int p = k; p >= 0; --p)
  {
    for (int i = g.PoseEdgeOffsets[static_cast<size_t>(p)];
         i < g.PoseEdgeOffsets[static_cast<size_t>(p) + 1]; ++i)
    {
      const int e = g.PoseEdges[static_cast<size_t>(i)];
      int a = find(g.EdgeA[static_cast<size_t>(e)]);
      int b = find(g.EdgeB[static_cast<size_t>(e)]);
      if (a != b)
      {
        if (a > b)
        {
          std::swap(a, b);
        }
        parent[static_cast<size_t>(b)] = a;
        area[static_cast<size_t>(a)] += area[static_cast<size_t>(b)];
      }
    }
    if (p < k)
    {
      std::int64_t* out = g.ParentArea.data() + static_cast<size_t>(p) * r;
      for (int s = 0; s < r; ++s)
      {
        out[s] = area[static_cast<size_t>(find(s))];
      }
    }
  }
}
} // namespace

Status BuildSegmentGraph(const VertexAdjacency& adjacency, const std::vector<Labels>& poseLabels,
  const Labels& segments, const Eigen::VectorXd& vertexAreas, SegmentGraph& graph,
  int numberOfThreads)
{
  double total = 0.0;
  const Status status = CheckGraphInput(adjacency, poseLabels, segments, vertexAreas, total);
  if (!status)
  {
    return status;
  }
  (void)numberOfThreads;

  SegmentGraph& g = graph;
  g = SegmentGraph();
  g.NumberOfVertices = adjacency.NumberOfVertices();
  g.NumberOfPoses = static_cast<int>(poseLabels.size());
  // Segments: connected pieces of the given labels, numbered by smallest vertex.
  g.NumberOfSegments = ConnectedComponents(
    adjacency, [&](int u, int v) { return segments[u] == segments[v]; }, g.VertexSegment);
  const SegmentVertices vertices(g);
  AssignSegmentAreas(vertexAreas, total, g);
  const Status clusters = AssignPoseClusters(poseLabels, g);
  if (!clusters)
  {
    return clusters;
  }
  AssignSegmentNeighbors(adjacency, vertices, g);
  AssignEdges(g);
  AssignClusterAreas(g);
  AssignParentAreas(g);
  return Status::Ok();
}
} // namespace animseg
