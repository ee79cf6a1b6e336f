/**
 * @file   MotionMerge.h
 * @brief  Greedy bottom-up merging of adjacent segments by the exact least-squares affine-fit
 *         error of their vertex trajectories, recorded as a merge tree (dendrogram).
 *
 * Starting from an initial segmentation (the over-segmentation, or one segment per vertex, see
 * SingleVertexLabels), every step merges the pair of adjacent segments (sharing a mesh edge) whose
 * union increases the total residual of the per-segment, per-frame affine fits (rest pose → every
 * frame, AffineFit.h) the least:
 *   cost(a, b) = R(a ∪ b) − R(a) − R(b) ≥ 0,   R = Σ_f min_T Σ_v ‖y_{v,f} − T x̃_v‖².
 * Each segment carries its AffineFitStatistics, so a cost is O(frames) and a merge is a sum. The
 * candidate pairs sit in a priority queue with lazy invalidation: merged segments get a new node
 * id and die, and entries naming a dead node are dropped when popped. Ties are broken by the
 * pair of node ids (smaller first), node ids being assigned deterministically (leaves 0..S−1 in
 * order of first appearance of the initial labels by vertex index, merge i creates node S+i), so
 * the tree is the same for any thread count (the costs are computed independently in parallel).
 *
 * The merges continue until no adjacent pair is left, so the tree reaches every count from S
 * down to the number of connected components of the segment adjacency graph (1 for a connected
 * mesh, C for C mesh components when no initial segment spans two components). Any count in that
 * range is read off the tree by MotionMergeTree::Cut in O(#V + S) without re-running the merges.
 *
 * CutAndRefine turns a cut into the default pipeline's final segmentation: boundary refinement
 * of the cut (one-stage) and the two-stage variant (cut at 2N, refine, merge again to N, refine),
 * keeping the lower error. Measured (scale-free E_RMS, 20 clusters per pose): horse-gallop
 * 11.63 / 5.95 / 3.50 and elephant-gallop 7.44 / 3.80 / 2.52 at 10 / 18 / 30 segments, where the
 * one-stage result is 11.63 / 6.01 / 3.70 and 7.94 / 3.81 / 2.62.
 *
 * Memory: 13·(#frames + 1) doubles per live segment (AffineFit.h), i.e. ~5 kB per segment for
 * 48 frames: negligible from an over-segmentation of a few thousand segments, ~210 MB when
 * starting from every vertex of a 42k-vertex mesh (use single vertices only for small meshes).
 */
#ifndef animseg_MotionMerge_h
#define animseg_MotionMerge_h

#include "animseg/Status.h"
#include "animseg/Types.h"

#include <vector>

namespace animseg
{
/// One merge of the tree: nodes First < Second (both alive before) become node Result.
struct MotionMergeStep
{
  int First = -1;
  int Second = -1;
  int Result = -1;
  double Cost = 0.0;          ///< R(First ∪ Second) − R(First) − R(Second)
  double TotalResidual = 0.0; ///< Σ over the live segments of R after this merge
};

/// The dendrogram of a motion merge.
class MotionMergeTree
{
public:
  /// #V: the vertex i belongs to leaf LeafOfVertex[i] (leaves 0..NumberOfLeaves()−1).
  Labels LeafOfVertex;
  /// The merges in order; node NumberOfLeaves() + i is Steps[i].Result.
  std::vector<MotionMergeStep> Steps;
  /// Σ of the leaves' residuals (the total residual before any merge).
  double InitialResidual = 0.0;

  int NumberOfVertices() const { return static_cast<int>(this->LeafOfVertex.size()); }
  int NumberOfLeaves() const { return this->Leaves; }
  /// The largest count a cut can give (the number of initial segments).
  int MaximumNumberOfSegments() const { return this->Leaves; }
  /// The smallest count (the components of the segment adjacency graph).
  int MinimumNumberOfSegments() const { return this->Leaves - static_cast<int>(this->Steps.size()); }

  /// Labels of the segmentation with exactly `numberOfSegments` segments (the first
  /// NumberOfLeaves() − numberOfSegments merges applied), numbered 0..N−1 in the order of first
  /// appearance by vertex index. Fails when the count is outside [Minimum, Maximum].
  Status Cut(int numberOfSegments, Labels& labels) const;

  /// The total residual of the segmentation with `numberOfSegments` segments (same range).
  double TotalResidual(int numberOfSegments) const;

private:
  int Leaves = 0;
  friend Status BuildMotionMergeTree(const Points&, const PoseList&, const Triangles&,
    const Labels&, MotionMergeTree&, int);
};

/// Labels 0..#V−1, one segment per vertex: the initial segmentation of the "start from vertices"
/// option (no per-pose stage). See the memory note above.
Labels SingleVertexLabels(int numberOfVertices);

/// Builds the whole merge tree.
/// @param[in] rest       #V by 3 rest coordinates
/// @param[in] frames     #frames poses, each #V by 3 (at least one)
/// @param[in] triangles  #F by 3 vertex indices in [0, #V)
/// @param[in] initial    #V non-negative segment ids (any values; compacted internally)
/// @param[out] tree      the dendrogram
/// @param[in] numberOfThreads  0 = library default; the tree is identical for any count
Status BuildMotionMergeTree(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& initial, MotionMergeTree& tree, int numberOfThreads = 0);

/// Parameters of CutAndRefine.
struct MotionMergeRefineParameters
{
  /// Rounds cap of each boundary refinement (BoundaryRefinement.h). Default 10.
  int RefinementIterations = 10;
  /// Two-stage variant: cut at round(Factor·N) segments (at most the number of leaves), refine,
  /// merge the refined segmentation again down to N (a new, small merge), refine. ≤ 1 disables it.
  /// Default 2: measured on horse- and elephant-gallop, it repairs boundaries of the fine atoms
  /// before the last merges are decided (e.g. elephant at 10 segments 7.94 → 7.44).
  double TwoStageFactor = 2.0;
  /// Keep whichever of the one-stage (cut N, refine) and two-stage results has the lower
  /// error (ties: one-stage). Default on: neither variant wins at every count.
  bool KeepBetter = true;
};

/// What CutAndRefine did.
struct MotionMergeRefineResult
{
  double OneStageError = 0.0; ///< total squared error of cut N + refinement
  double TwoStageError = -1.0; ///< of the two-stage variant (−1 when not run)
  bool UsedTwoStage = false;
  double Error = 0.0; ///< of the returned labels
};

/// Segmentation with exactly `numberOfSegments` segments from the tree, boundary-refined: the
/// one-stage and/or two-stage variant (see MotionMergeRefineParameters). Labels 0..N−1 in order
/// of first appearance. Every segment stays connected when the tree's leaves are connected.
Status CutAndRefine(const MotionMergeTree& tree, const Points& rest, const PoseList& frames,
  const Triangles& triangles, int numberOfSegments, const MotionMergeRefineParameters& parameters,
  Labels& labels, MotionMergeRefineResult& result, int numberOfThreads = 0);

/// Convenience: BuildMotionMergeTree then Cut(numberOfSegments). Fails when the count exceeds the
/// number of initial segments or is below the number of components of the segment graph.
Status MotionMerge(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& initial, int numberOfSegments, Labels& labels, int numberOfThreads = 0);
} // namespace animseg

#endif
