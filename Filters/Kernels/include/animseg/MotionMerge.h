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
 * Merge cost (MotionMergeCost): the affine residual (default) or the rigid (Kabsch) residual, as
 * the bottom-up baseline of GlobalSegmentation.h; either way the recorded TotalResidual is the
 * affine one. The two costs give different trees and neither's refined cuts win at every count,
 * so the Default preset builds both, refines one-stage, two-stage and multi-level cuts of each
 * (MotionMergeRefineParameters) and keeps the lowest exact affine error (CutAndRefine over
 * several trees); on small meshes it builds both from single vertices too
 * (DefaultPresetVertexTreeMiB), it regroups the last merge of the two-stage and multi-level
 * cuts (RegroupLastMerge) and groups the one-stage cut spectrally too (SpectralGroupingFactor).
 * Measured with `animseg segment --clusters 20` (multi-level factor 4; scale-free E_RMS at 10 /
 * 14 / 18 / 24 / 30 / 40 segments): horse-gallop 11.625 / 7.747 / 5.954 / 4.241 / 3.371 / 2.620
 * (4.290 at 24 without the regrouping, 4.313 without the trees from single vertices too),
 * elephant-gallop 7.438 / 4.996 / 3.784 / 3.103 / 2.515 / 1.987,
 * below the bottom-up baseline made connected and refined (11.625 / 7.775 / 5.955 / 4.446 /
 * 3.515 / 2.675 and 7.440 / 5.105 / 3.814 / 3.179 / 2.628 / 2.047) at every count; at 10 on the
 * horse by 5e-6 relative only (every candidate and the baseline reach nearly the same refined
 * partition).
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
  /// Multi-level variant, the two-stage one repeated: cut at L = min(#leaves, round(Factor·N))
  /// segments, then refine, merge the refined segmentation (a new, small merge with the tree's
  /// cost) to max(N, ⌊L/2⌋), refine, ... until N segments are refined. Run only when L exceeds
  /// the two-stage count (otherwise it would repeat it); ≤ 1 disables it. Default 1 (off, the
  /// behaviour before the option existed); the Default preset of vtkAnimSegSegmentation uses 4
  /// (cut 4N, then 2N, N): the boundaries of every level are repaired before its merges are
  /// decided. Measured on horse-gallop (20 clusters per pose, affine and rigid trees) at 40
  /// segments, scale-free E_RMS: 2.683 without it, 2.620 with 4, 2.683 with 8, 2.663 with 16,
  /// where the refined bottom-up baseline gets 2.675. With 4 the chain costs less than half of
  /// 16's (the finest levels have the most boundary vertices), and the Default preset was below
  /// that baseline at all 12 counts of the benchmark. So it was with 16, but not with 8, nor 16
  /// with 2 or 3 rounds at each intermediate level: the fine counts are sensitive to every such
  /// choice, so the margin at 40 on the horse (2 %) is the figure to watch.
  double MultiLevelFactor = 1.0;
  /// Run the multi-level variant only for the trees of the rigid merge cost
  /// (MotionMergeCost::Rigid). Default off (every tree, the behaviour before the option
  /// existed); the Default preset turns it on together with its alternative groupings. Measured
  /// over the benchmark's 36 cases (horse- and elephant-gallop and the 4 synthetic animations,
  /// at 10 to 40 segments each), Default preset: the multi-level chain of an affine-cost tree
  /// never gave the lowest error once the regrouped last merges were there (without them it did,
  /// e.g. elephant-gallop at 30 segments: 2.553 against 2.595), so every result is the same
  /// without it, and it is a seventh of the motion merge's work on the elephant (the cuts at 4N,
  /// 2N and N refined: 0.26 s of 1.9 s single-threaded at 18 segments). The rigid trees'
  /// multi-level chain did give the lowest error in 7 of the cases (horse-gallop at 24 segments:
  /// 4.241 against 4.288 without it).
  bool MultiLevelRigidTreesOnly = false;
  /// Keep whichever of the variants (one-stage = cut N, refine; two-stage; multi-level) has the
  /// lowest error (ties: the earlier in that order). Default on: no variant wins at every count.
  /// Off: the last variant that ran is returned.
  bool KeepBetter = true;
  /// Two-stage and multi-level variants: also regroup the refined segments of the last merge
  /// (RegroupSegments, Regrouping.h: whole refined segments exchanged between the N groups, a
  /// pair of groups re-partitioned or merged while another is split, whenever that lowers the
  /// total affine-fit error) and, when that moved anything, refine that grouping too; the
  /// variant keeps the lower error of the two (ties: the greedy merge's). The greedy merge never
  /// undoes a merge, and its last ones decide the coarse grouping. Default off (the behaviour
  /// before the option existed); the Default preset turns it on. Measured with it, scale-free
  /// E_RMS: elephant-gallop at 30 / 40 segments 2.553 → 2.515 / 2.031 → 1.987, horse-gallop at
  /// 24 4.290 → 4.241; never higher (the variant keeps the lower error), at the cost of at most
  /// one more refinement at N per variant.
  bool RegroupLastMerge = false;
  /// One-stage variant: also group the tree's cut at M = min(#leaves, round(Factor·N)) segments
  /// spectrally into N connected groups (GroupSegmentsSpectrally, SpectralGrouping.h: a
  /// normalised spectral clustering of the segments' adjacency weighted by their merge costs,
  /// then regrouped), refine that too and keep the lower error (ties: the cut's). The greedy
  /// merges decide the coarse grouping one pair at a time; the spectral clustering from every
  /// pair's cost at once. Skipped when M ≤ N or M > MaximumSpectralGroupingUnits (512: its
  /// eigen-decomposition is dense). ≤ 1 disables it. Default 1 (off); the Default preset uses 8,
  /// measured on the synthetic animations of the benchmark: with 4 the chain at 14 segments
  /// stays above the spectral baseline (2.3506 against 2.3426), with 8 it is below (2.3380).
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
/// one-stage and/or two-stage variant (see MotionMergeRefineParameters). Labels 0..N−1 in order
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

/// The memory of the leaves' statistics of one tree from single vertices, in MiB
/// (AffineFitStatistics::SizeInBytes per vertex; each such tree holds a copy while it merges).
double VertexTreeStatisticsMiB(int numberOfVertices, int numberOfFrames);

/// True when `limitMiB` > 0 and VertexTreeStatisticsMiB is at most `limitMiB`.
bool VertexTreesFit(int numberOfVertices, int numberOfFrames, double limitMiB);

/// The Default preset also merges from single vertices, besides the over-segmentation, when
/// refinement is on and VertexTreeStatisticsMiB is at most this: horse-gallop (8,431 vertices,
/// 48 poses) needs 41 MiB, elephant-gallop (42,321) 206 MiB, so the bound admits about 13k
/// vertices at 48 poses. Why: the over-segmentation fixes the atoms the merges start from, and
/// on some animations the trees from single vertices reach lower refined errors. Measured
/// (scale-free E_RMS, `animseg benchmark` on four `animseg synth` animations of 8.3-9.0k
/// vertices and 48 poses, 6 counts each, against the connected and refined baselines): the
/// preset without them was above the best baseline at 7 of the 24 counts, with them at 2 (the
/// spectral baseline at the coarsest counts of two of them). On horse-gallop at 24 segments
/// 4.2895 instead of 4.3131; the other 5 counts are unchanged. Every tree's refined result is
/// compared by its exact error, so the result is never worse than without them; the price is
/// time (horse-gallop at 18 segments, paired runs: 1.17-1.24 s instead of 0.31-0.38 s after
/// reading, the motion merge 1.03-1.08 s instead of 0.18-0.21 s) and memory, hence the bound.
constexpr double DefaultPresetVertexTreeMiB = 64.0;

/// The Default preset's rule for the trees from single vertices: refinement on and
/// VertexTreesFit within `limitMiB` (DefaultPresetVertexTreeMiB unless the caller chose another
/// bound; 0 turns them off).
bool DefaultPresetUsesVertexTrees(int numberOfVertices, int numberOfFrames,
  int refinementIterations, double limitMiB = DefaultPresetVertexTreeMiB);

/// The Default preset's initial segmentations: `initial` (the over-segmentation), and
/// SingleVertexLabels when DefaultPresetUsesVertexTrees.
std::vector<Labels> DefaultPresetInitialSegmentations(const Labels& initial, int numberOfFrames,
  int refinementIterations, double limitMiB = DefaultPresetVertexTreeMiB);

/// The Default preset's merge stage (vtkAnimSegSegmentation, vtkAnimSegStreamedSegmentation):
/// the trees of both costs (neither cost's refined cuts win at every count); without refinement
/// (refinementIterations ≤ 0) only the affine tree, whose cut is then the result ...
std::vector<MotionMergeCost> DefaultPresetMergeCosts(int refinementIterations);
/// ... cut and refined one-stage, two-stage (factor 2) and multi-level (factor 4: cut 4N,
/// bounded by the leaves, then refine and merge by halves), keeping the lowest exact affine
/// error. Measured: the multi-level variant is what beats the refined bottom-up baseline at the
/// fine counts (horse-gallop, 20 clusters per pose, 40 segments: 2.620 vs 2.675; 2.683 with 8,
/// 2.663 with 16 at more than twice the time). With `alternativeGroupings` (the default) also
/// the regrouped last merge (RegroupLastMerge) and the spectral grouping of the one-stage cut
/// (SpectralGroupingFactor 8), and the multi-level variant for the rigid trees only
/// (MultiLevelRigidTreesOnly: the affine trees' never won beside the regrouped merges); without
/// them the results are those of the release before the alternatives, never better, and the
/// motion merge takes about as long (elephant-gallop, one thread, paired runs: 1.09-1.18 s
/// without and 1.11-1.14 s with them at 18 segments, 1.44-1.56 s against 1.61-1.72 s at 40).
MotionMergeRefineParameters DefaultPresetRefineParameters(
  int refinementIterations, bool alternativeGroupings = true);

/// The Default preset's cut of given trees (those of DefaultPresetMergeCosts, in order, for
/// each of DefaultPresetInitialSegmentations):
/// CutAndRefine with DefaultPresetRefineParameters, or with refinementIterations = 0 the cut of
/// the first tree, exactly `numberOfSegments` segments.
Status DefaultPresetCutAndRefine(const std::vector<MotionMergeTree>& trees,
  const Trajectories& trajectories, const Triangles& triangles, int numberOfSegments,
  int refinementIterations, Labels& labels, int numberOfThreads = 0,
  bool alternativeGroupings = true);

/// The Default preset's merge stage on stored trajectories: the trees of
/// DefaultPresetMergeCosts for each of DefaultPresetInitialSegmentations, then
/// DefaultPresetCutAndRefine.
Status DefaultPresetMotionMerge(const Trajectories& trajectories, const Triangles& triangles,
  const Labels& initial, int numberOfSegments, int refinementIterations, Labels& labels,
  int numberOfThreads = 0, bool alternativeGroupings = true);

/// Convenience: BuildMotionMergeTree then Cut(numberOfSegments). Fails when the count exceeds the
/// number of initial segments or is below the number of components of the segment graph.
Status MotionMerge(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& initial, int numberOfSegments, Labels& labels, int numberOfThreads = 0);

/// The same with the merge cost chosen.
Status MotionMerge(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& initial, int numberOfSegments, MotionMergeCost cost, Labels& labels,
  int numberOfThreads = 0);

/// The same from stored trajectories.
Status MotionMerge(const Trajectories& trajectories, const Triangles& triangles,
  const Labels& initial, int numberOfSegments, MotionMergeCost cost, Labels& labels,
  int numberOfThreads = 0);
} // namespace animseg

#endif
