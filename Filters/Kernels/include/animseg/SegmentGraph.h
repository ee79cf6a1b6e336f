#ifndef animseg_SegmentGraph_h
#define animseg_SegmentGraph_h

/**
 * The compact per-segment statistics of an over-segmentation that p2p-cleaning works on
 * (paper §3.2): one node per segment with its area, its clustering animation vector (CAV: the
 * cluster of the segment in every pose) and its adjacency, plus what the reduction rule needs per
 * pose, precomputed once (O(#V k + #E + r k)) so that a cleaning run never touches vertices.
 *
 * Areas are exact integers: every vertex gets round(a_v / A * 2^40) units (at least 1), where a_v
 * is its area (1/3 of its incident triangles, animseg::VertexAreas) and A the mesh area; sums of
 * units are exact and independent of any numbering, so renumbering vertices or segments can never
 * change a comparison.
 */

#include "animseg/MeshTopology.h"
#include "animseg/Status.h"
#include "animseg/Types.h"

#include <cstdint>
#include <vector>

namespace animseg
{
/// Area units of the whole mesh (each vertex: round(a_v / A * AreaUnitsTotal), at least 1).
constexpr std::int64_t AreaUnitsTotal = std::int64_t(1) << 40;

/// The segment graph of an over-segmentation with k poses and r segments (see file comment).
/// "Pose p" below is 0-based (the paper's pose p+1).
struct SegmentGraph
{
  int NumberOfVertices = 0;
  int NumberOfPoses = 0;    ///< k
  int NumberOfSegments = 0; ///< r

  /// #V: the segment of each vertex, 0..r-1 numbered by smallest vertex. The segments are the
  /// connected pieces of the given segment labels (a label whose vertices are not connected gives
  /// one segment per piece).
  Labels VertexSegment;
  std::vector<std::int64_t> Area; ///< r: area in integer units
  std::vector<int> MinVertex;     ///< r: smallest vertex index of each segment

  /// k*r, pose-major: Cav[p*r + s] is the cluster of segment s in pose p, the pose's cluster
  /// labels compacted to 0..m_p-1 (in order of first appearance by segment).
  std::vector<int> Cav;
  std::vector<int> NumberOfClusters; ///< k: m_p

  /// Segment adjacency in CSR form (sorted neighbours).
  std::vector<int> NeighborOffsets; ///< r+1
  std::vector<int> Neighbors;

  /// Unique adjacent pairs (EdgeA[e] < EdgeB[e]) and the first pose in which their CAVs differ
  /// (k when they never differ, possible only when the given segments are not maximal).
  std::vector<int> EdgeA, EdgeB, EdgeFirstDifference;
  /// The edge ids grouped by first difference: pose p's edges are
  /// PoseEdges[PoseEdgeOffsets[p] .. PoseEdgeOffsets[p+1]), p = 0..k (k+2 offsets).
  std::vector<int> PoseEdgeOffsets, PoseEdges;

  /// k*r: area of the cluster of segment s in pose p (the vertices labelled Cav[p*r+s] in pose p).
  std::vector<std::int64_t> ClusterArea;
  /// k*r: area of segment(s, p-1) in the paper's notation: the connected union of the segments
  /// whose CAVs agree with s on poses 0..p-1 (for p = 0: s's connected component of the mesh).
  std::vector<std::int64_t> ParentArea;

  /// Memory held, in bytes (for reports).
  size_t MemoryBytes() const;
};

/**
 * Builds the segment graph.
 * @param[in] adjacency    vertex adjacency of the mesh (#V vertices)
 * @param[in] poseLabels   k >= 1 arrays of #V non-negative cluster ids (one per pose, in order)
 * @param[in] segments     #V segment labels (non-negative), e.g. the over-segmentation of
 *                         poseLabels; every segment must be uniform in every pose's labels
 * @param[in] vertexAreas  #V non-negative per-vertex areas with a positive finite sum
 * @param[out] graph       the graph
 * Errors: size mismatches, negative labels, a segment whose vertices differ in some pose's
 * cluster (names the pose and vertices), bad areas.
 */
Status BuildSegmentGraph(const VertexAdjacency& adjacency, const std::vector<Labels>& poseLabels,
  const Labels& segments, const Eigen::VectorXd& vertexAreas, SegmentGraph& graph,
  int numberOfThreads = 0);
} // namespace animseg

#endif
