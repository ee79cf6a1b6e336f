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
 * CutAndRefine turns cuts into a final segmentation: boundary refinement (BoundaryRefinement.h)
 * of the cut at N (one-stage), of a finer cut merged again to N (two-stage, multi-level), and of
 * alternative groupings of the finer segments, over one or several trees, keeping the lowest
 * exact affine error (MotionMergeRefineParameters). CutMergeTrees is the Default method's last
 * stage over its trees (MethodSettings.h resolves which trees and variants).
 *
 * Merge cost (MotionMergeCost): the affine residual (default) or the rigid (Kabsch) residual, as
 * the bottom-up baseline of GlobalSegmentation.h; either way the recorded TotalResidual is the
 * affine one. The two costs give different trees, and neither's refined cuts win at every count.
 *
 * Memory: 13·(#frames + 1) doubles per live segment (AffineFit.h), i.e. ~5 kB per segment for
 * 48 frames: negligible from an over-segmentation of a few thousand segments, ~210 MB when
 * starting from every vertex of a 42k-vertex mesh (use single vertices only for small meshes).
 */
#ifndef animseg_MotionMerge_h
#define animseg_MotionMerge_h

#include "animseg/AffineFit.h"
#include "animseg/MeshTopology.h"
#include "animseg/Status.h"
#include "animseg/Types.h"

#include <vector>

namespace animseg
{
class Trajectories;

/// What a merge of the tree minimises (the increase of the summed per-segment fit residual).
enum class MotionMergeCost
{
  Affine = 0, ///< least-squares affine fits (AffineFit.h): the error E_RMS measures
  Rigid = 1   ///< rotation + translation fits (Kabsch, det R = +1), as the bottom-up baseline
};

/// One merge of the tree: nodes First < Second (both alive before) become node Result.
struct MotionMergeStep
{
  int First = -1;
  int Second = -1;
  int Result = -1;
  double Cost = 0.0; ///< R(First ∪ Second) − R(First) − R(Second) of the tree's cost (R rigid or affine)
  double TotalResidual = 0.0; ///< Σ over the live segments of the AFFINE R after this merge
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
  /// The cost the merges were ordered by (CutAndRefine's re-merges use the same cost).
  MotionMergeCost Cost = MotionMergeCost::Affine;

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
  friend struct MotionMergeTreeAccess; // the tree builder's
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

/// The same with the merge cost chosen: MotionMergeCost::Affine is the overload above;
/// MotionMergeCost::Rigid orders the merges by the increase of the summed RIGID fit residual
/// (AffineFitStatistics::RigidResidual, from the same statistics), while the recorded
/// TotalResidual stays the affine one (the error the result is judged by).
Status BuildMotionMergeTree(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& initial, MotionMergeCost cost, MotionMergeTree& tree, int numberOfThreads = 0);

/// The same from stored trajectories (identical trees; every function of this file that takes
/// a rest pose and frames stores them as Trajectories and calls its Trajectories overload).
Status BuildMotionMergeTree(const Trajectories& trajectories, const Triangles& triangles,
  const Labels& initial, MotionMergeCost cost, MotionMergeTree& tree, int numberOfThreads = 0);

/// What a merge tree starts from: the initial segments (the leaves) and their affine fit
/// statistics (which give the rigid residuals too), computed at once from trajectories (Compute)
/// or frame by frame as the poses stream in (Begin, then AddFrame for every frame; identical
/// results).
struct MotionMergeLeaves
{
  Points Rest;                             ///< #V by 3
  Labels LeafOfVertex;                     ///< #V leaf ids 0..NumberOfLeaves−1 (CompactLabels)
  int NumberOfLeaves = 0;
  int Frames = 0;
  std::vector<AffineFitStatistics> Affine; ///< per leaf

  /// The rest parts of the statistics for `numberOfFrames` frames. `initial`: #V non-negative
  /// segment ids (any values).
  Status Begin(const Points& rest, const Labels& initial, int numberOfFrames);
  /// Frame `frame` (#V by 3); concurrent calls for different frames are safe (each with its
  /// own `buffer`).
  Status AddFrame(int frame, const Points& pose, std::vector<double>& buffer);
  /// Begin and every frame of `trajectories` (in parallel over frames).
  Status Compute(const Trajectories& trajectories, const Labels& initial, int numberOfThreads = 0);
};

/// The tree from given leaves (taken by value: the merges consume their statistics).
Status BuildMotionMergeTree(MotionMergeLeaves leaves, const Triangles& triangles,
  MotionMergeCost cost, MotionMergeTree& tree, int numberOfThreads = 0);
/// The same on the mesh's vertex adjacency (BuildVertexAdjacency of the triangles), for callers
/// that hold it already.
Status BuildMotionMergeTree(MotionMergeLeaves leaves, const VertexAdjacency& adjacency,
  MotionMergeCost cost, MotionMergeTree& tree, int numberOfThreads = 0);

/// One tree per cost in `costs` (at least one): the initial pair costs of each with every
/// thread, then the trees' merges concurrently (a tree's merges are sequential); `trees` gets
/// one tree per cost, in order, each identical to BuildMotionMergeTree's.
Status BuildMotionMergeTrees(const Trajectories& trajectories, const Triangles& triangles,
  const Labels& initial, const std::vector<MotionMergeCost>& costs,
  std::vector<MotionMergeTree>& trees, int numberOfThreads = 0);
/// The same from given leaves, which it consumes: memory is one copy of the statistics per
/// further tree.
Status BuildMotionMergeTrees(MotionMergeLeaves&& leaves, const Triangles& triangles,
  const std::vector<MotionMergeCost>& costs, std::vector<MotionMergeTree>& trees,
  int numberOfThreads = 0);

/// Parameters of CutAndRefine: its variants (each an independent chain of cuts, refinements and
/// merges) and their alternatives. The lowest exact affine error of them all is kept (ties: the
/// earlier variant, in the order one-stage, two-stage, multi-level). The defaults run the
/// one-stage and two-stage variants alone; ResolveMethodSettings (MethodSettings.h) sets the
/// Default method's.
struct MotionMergeRefineParameters
{
  /// Rounds cap of each boundary refinement (BoundaryRefinement.h).
  int RefinementIterations = 10;
  /// Two-stage variant: cut at round(Factor·N) segments (at most the number of leaves), refine,
  /// merge the refined segmentation again down to N (a new, small merge with the tree's cost),
  /// refine: the boundaries of the finer segments are repaired before the last merges are
  /// decided. ≤ 1 disables it.
  double TwoStageFactor = 2.0;
  /// Multi-level variant, the two-stage one repeated: cut at L = min(#leaves, round(Factor·N))
  /// segments, then refine, merge the refined segmentation to max(N, ⌊L/2⌋), refine, ... until N
  /// segments are refined. Run only when L exceeds the two-stage count (otherwise it would repeat
  /// it); ≤ 1 disables it.
  double MultiLevelFactor = 1.0;
  /// Run the multi-level variant only for the trees of the rigid merge cost
  /// (MotionMergeCost::Rigid).
  bool MultiLevelRigidTreesOnly = false;
  /// Two-stage and multi-level variants: also regroup the refined segments of the last merge
  /// (RegroupSegments, Regrouping.h: whole refined segments exchanged between the N groups, a
  /// pair of groups re-partitioned or merged while another is split, whenever that lowers the
  /// total affine-fit error) and, when that moved anything, refine that grouping too; the
  /// variant keeps the lower error of the two (ties: the greedy merge's). The greedy merge never
  /// undoes a merge, and its last ones decide the coarse grouping.
  bool RegroupLastMerge = false;
  /// One-stage variant: also group the tree's cut at M = min(#leaves, round(Factor·N)) segments
  /// spectrally into N connected groups (GroupSegmentsSpectrally, SpectralGrouping.h: a
  /// normalised spectral clustering of the segments' adjacency weighted by their merge costs,
  /// then regrouped), refine that too and keep the lower error (ties: the cut's). The greedy
  /// merges decide the coarse grouping one pair at a time; the spectral clustering from every
  /// pair's cost at once. Skipped when M ≤ N or M > MaximumSpectralGroupingUnits (512: its
  /// eigen-decomposition is dense). ≤ 1 disables it.
  double SpectralGroupingFactor = 1.0;
};

/// What CutAndRefine did.
struct MotionMergeRefineResult
{
  double OneStageError = 0.0; ///< total squared error of cut N + refinement
  double TwoStageError = -1.0; ///< of the two-stage variant (−1 when not run)
  double MultiLevelError = -1.0; ///< of the multi-level variant (−1 when not run)
  bool UsedTwoStage = false;
  bool UsedMultiLevel = false;
  bool UsedRegrouping = false; ///< the labels came from a regrouped last merge
  bool UsedSpectralGrouping = false; ///< the labels came from the spectral grouping
  /// The tree the returned labels came from (the overload over several trees; 0 otherwise).
  int UsedTree = 0;
  double Error = 0.0; ///< of the returned labels
};

/// Segmentation with exactly `numberOfSegments` segments from the tree, boundary-refined: the
/// lowest error of the variants of MotionMergeRefineParameters. Labels 0..N−1 in order
/// of first appearance. Every segment stays connected when the tree's leaves are connected.
Status CutAndRefine(const MotionMergeTree& tree, const Points& rest, const PoseList& frames,
  const Triangles& triangles, int numberOfSegments, const MotionMergeRefineParameters& parameters,
  Labels& labels, MotionMergeRefineResult& result, int numberOfThreads = 0);

/// The same from stored trajectories.
Status CutAndRefine(const MotionMergeTree& tree, const Trajectories& trajectories,
  const Triangles& triangles, int numberOfSegments, const MotionMergeRefineParameters& parameters,
  Labels& labels, MotionMergeRefineResult& result, int numberOfThreads = 0);

/// CutAndRefine of each tree (e.g. an affine-cost and a rigid-cost tree of the same initial
/// segmentation), keeping the labels of lowest error (ties: the earlier tree); result.UsedTree
/// says which. Every candidate's error is the exact total squared affine-fit error, so choosing
/// the lowest is sound: the result is never worse than CutAndRefine of any one of the trees.
/// The trees must have the same vertex count; at least one tree.
Status CutAndRefine(const std::vector<const MotionMergeTree*>& trees, const Points& rest,
  const PoseList& frames, const Triangles& triangles, int numberOfSegments,
  const MotionMergeRefineParameters& parameters, Labels& labels, MotionMergeRefineResult& result,
  int numberOfThreads = 0);

/// The same from stored trajectories.
Status CutAndRefine(const std::vector<const MotionMergeTree*>& trees,
  const Trajectories& trajectories, const Triangles& triangles, int numberOfSegments,
  const MotionMergeRefineParameters& parameters, Labels& labels, MotionMergeRefineResult& result,
  int numberOfThreads = 0);

/// BuildMotionMergeTrees (from the trajectories) then CutAndRefine over the trees, with the same
/// trees and labels, overlapped: each tree's refinement chains start as soon as that tree is
/// built, so that no thread idles while the slower tree (the rigid one) is still merging.
Status BuildTreesAndCutAndRefine(const Trajectories& trajectories, const Triangles& triangles,
  const Labels& initial, const std::vector<MotionMergeCost>& costs, int numberOfSegments,
  const MotionMergeRefineParameters& parameters, std::vector<MotionMergeTree>& trees,
  Labels& labels, MotionMergeRefineResult& result, int numberOfThreads = 0);

/// The same with the trees of several initial segmentations (e.g. the over-segmentation and
/// SingleVertexLabels): one tree per initial segmentation and cost, initial-major (every cost of
/// the first, then of the next), all cut, refined and compared as above (ties: the earlier tree).
/// Memory: each tree merges its own copy of its leaves' statistics.
Status BuildTreesAndCutAndRefine(const Trajectories& trajectories, const Triangles& triangles,
  const std::vector<Labels>& initials, const std::vector<MotionMergeCost>& costs,
  int numberOfSegments, const MotionMergeRefineParameters& parameters,
  std::vector<MotionMergeTree>& trees, Labels& labels, MotionMergeRefineResult& result,
  int numberOfThreads = 0);

/// The segmentation with exactly `numberOfSegments` segments from merge trees (at least one, of
/// the same mesh), the last stage of the Default method: CutAndRefine over all of them when
/// parameters.RefinementIterations > 0, else the cut of the first tree (result.Error: its total
/// residual).
Status CutMergeTrees(const std::vector<MotionMergeTree>& trees, const Trajectories& trajectories,
  const Triangles& triangles, int numberOfSegments, const MotionMergeRefineParameters& parameters,
  Labels& labels, MotionMergeRefineResult& result, int numberOfThreads = 0);

/// The memory of the leaves' statistics of one tree from single vertices, in MiB
/// (AffineFitStatistics::SizeInBytes per vertex; each such tree holds a copy while it merges).
double VertexTreeStatisticsMiB(int numberOfVertices, int numberOfFrames);

/// True when `limitMiB` > 0 and VertexTreeStatisticsMiB is at most `limitMiB`.
bool VertexTreesFit(int numberOfVertices, int numberOfFrames, double limitMiB);
} // namespace animseg

#endif
