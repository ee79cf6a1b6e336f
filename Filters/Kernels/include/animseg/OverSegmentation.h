#ifndef animseg_OverSegmentation_h
#define animseg_OverSegmentation_h

/**
 * Over-segmentation of a mesh animation from per-pose clusterings (paper §3.1, Definition 3.3),
 * in its three modes: offline (all poses), real-time (one pose at a time, OverSegmentationBuilder),
 * variable (one segmentation per pair of consecutive poses), plus the combination of
 * segmentations of the same mesh (paper §4.5) and editing/appending (paper §4.6).
 *
 * Definition used everywhere (not the vertex-order scan of Algorithm 1, which overwrites labels
 * without merging, see PAPER-NOTES): the segments are the connected components of the graph that
 * keeps only the mesh edges (u, v) whose two vertices carry the same label in EVERY given labeling
 * (equal clustering animation vectors). Segment ids are 0..N-1, numbered in the order of each
 * segment's smallest vertex index. The result depends only on the set of labelings, never on their
 * order, so the pairwise operation CombineSegmentations is associative and commutative (as a
 * partition) and the over-segmentation of all poses equals the combination of the
 * over-segmentations of any split of the poses (e.g. one partial result per MPI rank).
 *
 * Labels are arbitrary non-negative integers (only equality matters).
 */

#include "animseg/MeshTopology.h"
#include "animseg/Status.h"
#include "animseg/Types.h"

#include <cstdint>
#include <vector>

namespace animseg
{
/**
 * Offline over-segmentation: label intersection of all labelings + connected components.
 * Cost O(#E * k) at worst, less in practice (edges already cut are not tested again).
 * @param[in]  adjacency        vertex adjacency of the mesh (#V vertices)
 * @param[in]  labelings        k >= 1 labelings, each #V non-negative labels (e.g. per-pose clusters)
 * @param[out] segments         #V segment ids 0..N-1 (numbered by smallest vertex)
 * @param[out] numberOfSegments N
 * @param[in]  numberOfThreads  0 = library default
 */
Status ComputeOverSegmentation(const VertexAdjacency& adjacency, const std::vector<Labels>& labelings,
  Labels& segments, int& numberOfSegments, int numberOfThreads = 0);

/**
 * Combines two segmentations (or any two labelings) of the same mesh: the connected components of
 * the edges whose vertices share their label in both. Combining the over-segmentations of two
 * sets of poses gives the over-segmentation of their union (paper §4.5; the reduction of
 * per-rank partial results).
 * @param[in] a, b  #V labels each
 * @param[out] combined  #V segment ids, numbered by smallest vertex
 */
Status CombineSegmentations(const VertexAdjacency& adjacency, const Labels& a, const Labels& b,
  Labels& combined, int& numberOfSegments, int numberOfThreads = 0);

/**
 * Variable segmentation (paper §4.3): for each pose j < k-1, the over-segmentation of the pair
 * of consecutive poses (j, j+1) — "the current pose joined with the next one"; the last pose gets
 * the connected components of its own clustering.
 * @param[out] segments          k arrays of #V segment ids
 * @param[out] numberOfSegments  k counts
 */
Status ComputeVariableSegmentation(const VertexAdjacency& adjacency,
  const std::vector<Labels>& labelings, std::vector<Labels>& segments,
  std::vector<int>& numberOfSegments, int numberOfThreads = 0);

/**
 * Real-time (incremental) over-segmentation with editing (paper §4.2, §4.6).
 *
 * Keeps, for every mesh edge, the number of poses in which its two vertices are in different
 * clusters, and the per-pose label arrays (never coordinates). Adding, replacing or removing a pose
 * updates the counts in O(#E) and the segmentation is the connected components of the edges with a
 * zero count, in O(#V + #E): the cost of every operation is independent of the number of poses
 * already seen, and the result is always identical to ComputeOverSegmentation of the current poses
 * (same numbering).
 */
class OverSegmentationBuilder
{
public:
  /// An empty builder; call Initialize before use.
  OverSegmentationBuilder() = default;
  /// @param[in] adjacency  the mesh's vertex adjacency (copied)
  explicit OverSegmentationBuilder(const VertexAdjacency& adjacency) { this->Initialize(adjacency); }
  void Initialize(const VertexAdjacency& adjacency);

  /// Appends one pose's labels (#V). With no pose, the segmentation is the mesh's components.
  Status AddPose(const Labels& labels, int numberOfThreads = 0);
  /// Appends several poses' labels, in order: all of them, or none when one is invalid (named
  /// by its index in `labelings`).
  Status AddPoses(const std::vector<Labels>& labelings, int numberOfThreads = 0);

  /// Whether the per-pose labels are kept (default on). Off, memory no longer grows with the
  /// poses (the edge counts are all the segmentation needs), but ReplacePose, RemovePose,
  /// PoseLabels and AllPoseLabels are unavailable (errors; AllPoseLabels is empty). Set it
  /// before the first pose.
  void SetKeepPoseLabels(bool keep) { this->KeepPoseLabels = keep; }
  bool GetKeepPoseLabels() const { return this->KeepPoseLabels; }
  /// Replaces the labels of pose `index` (editing a pose).
  Status ReplacePose(int index, const Labels& labels, int numberOfThreads = 0);
  /// Removes pose `index` (later poses shift down by one).
  Status RemovePose(int index, int numberOfThreads = 0);

  int NumberOfPoses() const { return this->PoseCount; }
  int NumberOfVertices() const { return this->Adjacency.NumberOfVertices(); }
  const Labels& PoseLabels(int index) const { return this->Poses[static_cast<size_t>(index)]; }
  /// The labels of every pose, in order (e.g. for BuildSegmentGraph).
  const std::vector<Labels>& AllPoseLabels() const { return this->Poses; }

  /// The current over-segmentation (#V ids numbered by smallest vertex); computed lazily.
  const Labels& Segments();
  int NumberOfSegments();

private:
  Status CheckLabels(const Labels& labels) const;
  Status CheckPoseKept(const char* operation, int index) const;
  void Accumulate(const Labels& labels, int sign, int numberOfThreads);
  void Update();

  VertexAdjacency Adjacency;
  std::vector<int> EdgeU, EdgeV;    // unique edges u < v
  std::vector<std::int32_t> CutCount; // per edge: poses in which it is cut
  std::vector<Labels> Poses; // KeepPoseLabels only
  int PoseCount = 0;
  bool KeepPoseLabels = true;
  Labels Current;
  int CurrentCount = 0;
  bool UpToDate = false;
};
} // namespace animseg

#endif
