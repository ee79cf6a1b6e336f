/**
 * @file   BoundaryRefinement.h
 * @brief  Moves boundary vertices between adjacent segments to lower the total affine-fit error,
 *         without ever splitting or emptying a segment.
 *
 * Each round:
 *  1. refits one affine transform per segment and frame (least squares over the segment's
 *     vertices, AffineFit.h) and takes the total error E = Σ_segments R (= Σ_v of the residual of
 *     vertex v under its segment's transforms);
 *  2. for every movable boundary vertex v of segment s, finds the adjacent segment t (a label of
 *     v's 1-ring) whose current transforms predict v's trajectory best; v is a candidate when
 *     r(v, t) < r(v, s) strictly (ties go to the segment whose first vertex has the smaller index);
 *  3. a pass picks, in order of decreasing gain r(v, s) − r(v, t) (ties: smaller vertex index),
 *     an independent set of candidates (no two adjacent) and moves them all; passes repeat under
 *     the same transforms (re-evaluating only the vertices next to a move and the candidates
 *     left over) until a pass moves nothing or MaximumPassesPerRound passes ran.
 * Under the fixed transforms the error drops by the sum of the gains; the refit of the next
 * round is least squares, so it cannot raise it: E never increases from round to round. The
 * rounds stop when no vertex moves (converged) or after MaximumIterations rounds.
 *
 * The per-segment statistics are computed once and then updated per moved vertex (AffineFit's
 * AddVertex/RemoveVertex), so a round costs O(vertices near the moves × frames). A round after
 * the first evaluates only the vertices in or next to a segment that changed in the round before:
 * the others were found without a move under the same transforms and the same labels (exact).
 *
 * Movable vertices (so that no segment is split or emptied): v's 1-ring must be manifold — its
 * link (the edges opposite v in its triangles) is one simple cycle (interior vertex) or one simple
 * path (a vertex on the border of an open mesh; the fan is then handled like a cycle with a gap)
 * — and the neighbours of v in its own segment must form one non-empty contiguous arc of that
 * link. Vertices whose link is neither (non-manifold vertices, isolated vertices) never move.
 * Removing such a v keeps its segment connected (the arc joins all of v's segment neighbours
 * without v); since moved vertices are pairwise non-adjacent, the arc conditions checked before
 * the moves still hold after them, and the arc's vertices stay, so a segment never loses its last
 * vertex. (A segment that is disconnected in the input is not made worse: none of its components
 * is split or emptied.)
 *
 * The kernel keeps the input's segment ids (any non-negative values; every id present stays
 * present). Identical results for any thread count.
 */
#ifndef animseg_BoundaryRefinement_h
#define animseg_BoundaryRefinement_h

#include "animseg/AffineFit.h"
#include "animseg/MeshTopology.h"
#include "animseg/Status.h"
#include "animseg/Types.h"

#include <vector>

namespace animseg
{
class Trajectories;

/// What a refinement did.
struct BoundaryRefinementResult
{
  int Iterations = 0;     ///< rounds that moved at least one vertex
  bool Converged = false; ///< true when the last round found no move (before the cap)
  int MovedVertices = 0;  ///< total number of moves
  /// Errors[0] is the total error E of the input (refitted); Errors[i] that after round i
  /// (refitted). Size Iterations + 1. Non-increasing.
  std::vector<double> Errors;
  /// FixedTransformErrors[i−1]: the error after the moves of round i, under the transforms of
  /// round i's fit (before the refit): Errors[i] ≤ FixedTransformErrors[i−1] < Errors[i−1].
  std::vector<double> FixedTransformErrors;
  std::vector<int> MovesPerRound;  ///< size Iterations
  std::vector<int> PassesPerRound; ///< size Iterations: passes that moved vertices
  double InitialError() const { return this->Errors.empty() ? 0.0 : this->Errors.front(); }
  double FinalError() const { return this->Errors.empty() ? 0.0 : this->Errors.back(); }
};

/// Parameters of RefineBoundaries.
struct BoundaryRefinementParameters
{
  /// Cap on the rounds (refit + passes); ≥ 0, 0 only evaluates the error. Default 10: the
  /// error curve of the shared animations is flat after that (most moves happen in the first
  /// rounds) and the cost stays bounded on large meshes.
  int MaximumIterations = 10;
  /// Cap on the passes (independent sets) under the fixed transforms of one round; 0 (default)
  /// = until a pass moves nothing (always finite: each pass lowers the error strictly). 1 gives
  /// one independent set per round.
  int MaximumPassesPerRound = 0;
};

/// Which vertices have a manifold 1-ring (link = one simple cycle or one simple path): only
/// those may move. #V flags (all 0 when a triangle indexes outside [0, numberOfVertices)).
std::vector<char> ManifoldRingVertices(int numberOfVertices, const Triangles& triangles);

/// The connectivity a refinement reads, built once per mesh (BuildRefinementMesh): the cut
/// refinements of the motion merge refine one mesh some 16 times, and rebuilding it each time
/// cost as much as a few refinement rounds.
struct RefinementMesh
{
  VertexAdjacency Adjacency;
  /// The link of vertex v: for each triangle incident to v, its two other vertices, in
  /// Link[LinkOffsets[v] .. LinkOffsets[v+1]).
  std::vector<int> LinkOffsets;
  std::vector<std::pair<int, int>> Link;
  /// ManifoldRingVertices: the vertices that may move.
  std::vector<char> Movable;

  int NumberOfVertices() const { return this->Adjacency.NumberOfVertices(); }
};

/// The refinement mesh of `triangles` (#F by 3, indices checked to be in [0, numberOfVertices)).
Status BuildRefinementMesh(int numberOfVertices, const Triangles& triangles, RefinementMesh& mesh,
  int numberOfThreads = 0);

/// @param[in] rest       #V by 3 rest coordinates
/// @param[in] frames     #frames poses, each #V by 3
/// @param[in] triangles  #F by 3
/// @param[in] labels     #V non-negative segment ids
/// @param[in] parameters  caps on rounds and passes
/// @param[out] refined   #V refined segment ids (same id set as `labels`)
/// @param[out] result    rounds, moves, errors
Status RefineBoundaries(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& labels, const BoundaryRefinementParameters& parameters, Labels& refined,
  BoundaryRefinementResult& result, int numberOfThreads = 0);

/// The same from stored trajectories (identical results; the PoseList overload stores them).
Status RefineBoundaries(const Trajectories& trajectories, const Triangles& triangles,
  const Labels& labels, const BoundaryRefinementParameters& parameters, Labels& refined,
  BoundaryRefinementResult& result, int numberOfThreads = 0);

/// The same on a refinement mesh built before (identical results).
Status RefineBoundaries(const Trajectories& trajectories, const RefinementMesh& mesh,
  const Labels& labels, const BoundaryRefinementParameters& parameters, Labels& refined,
  BoundaryRefinementResult& result, int numberOfThreads = 0);

/// The same with the segments' fit statistics handed in and out, for a caller that refines again
/// after merging the refined segments (CutAndRefine), so that they are not computed from the
/// trajectories each time. `labels` must be 0..S−1 (each present). When `statistics` is not
/// empty it must hold S statistics over all frames, statistics[s] those of segment s (e.g. sums
/// of the refined segments' statistics; they may differ from computed ones by rounding), and
/// they are used instead of being computed; on return it holds those of the refined segments
/// (same ids), updated move by move.
Status RefineBoundaries(const Trajectories& trajectories, const RefinementMesh& mesh,
  const Labels& labels, const BoundaryRefinementParameters& parameters, Labels& refined,
  BoundaryRefinementResult& result, std::vector<AffineFitStatistics>& statistics,
  int numberOfThreads = 0);

/// Same with default parameters except the round cap.
Status RefineBoundaries(const Points& rest, const PoseList& frames, const Triangles& triangles,
  const Labels& labels, int maximumIterations, Labels& refined, BoundaryRefinementResult& result,
  int numberOfThreads = 0);
} // namespace animseg

#endif
