#ifndef animseg_P2PCleaning_h
#define animseg_P2PCleaning_h

/**
 * p2p-cleaning (paper §3.2, Algorithm 2) with an order-free semantics, the critical values of h,
 * and solving for a target number of segments.
 *
 * Semantics (0-based poses p = k-1 down to 0; the paper's pose i is p+1). The current segments
 * start as the over-segmentation. One synchronous step per pose p:
 *  - Every decision of the step uses the segmentation, and the areas, as they stood at the start
 *    of the step.
 *  - A candidate absorber of a current segment A is a current neighbour B whose CAV equals A's on
 *    poses 0..p-1 and differs in pose p (rule (3)) with a(B) > a(A) (rule (4)). The absorber of A
 *    is the candidate with the largest area; exact ties are broken by the smaller smallest-vertex
 *    index (deterministic; invariant under segment renumbering, and under vertex renumbering
 *    whenever no two candidates have exactly the same area in integer units).
 *  - A is absorbed when it has an absorber and
 *      (1) a(A) <= h * a(C), C = the vertices of A's cluster in pose p (the labels as given), and
 *      (2) a(A) <= h * a(segment(A, p-1)), the connected union of the over-segmentation's segments
 *          whose CAVs agree with A's on poses 0..p-1 (for p = 0: A's connected component of the
 *          mesh).
 *  - All absorptions of the step are applied together; a chain A -> B -> C ends in its root (areas
 *    strictly increase along a chain, so the absorption graph is a forest) and every tree becomes
 *    one segment that keeps the root's CAV. Nothing is lost: by rule (3) all members of a tree share
 *    their clusters in poses 0..p-1, the only poses consulted later. By induction every current
 *    segment at step p is uniform in poses 0..p, so a(C) and a(segment(A, p-1)) are the same
 *    whether computed from the original or the current segments (they are precomputed in the
 *    SegmentGraph), and only the graph edges whose first CAV difference is pose p are examined at
 *    step p: a run costs O(#segment edges + r), independent of k.
 *  - One round per step (as the paper's single pass), no fix-point iteration.
 * Areas are integer units (SegmentGraph) and a(A) <= h * X is decided exactly on the double value
 * of h (128-bit integer arithmetic), so results never depend on rounding or on any numbering.
 * h = 0 returns the over-segmentation (every area is at least one unit).
 * Output: segments numbered 0..N-1 by decreasing area, ties by smallest vertex index; every
 * output segment is connected (each tree is connected through its absorption edges).
 *
 * Since every decision is a comparison h >= a(A) / X, the result is piecewise constant in h: a run
 * reports the interval [low, high) of h on which its result is unchanged (the largest threshold it
 * passed, the smallest it failed), so ComputeCriticalH sweeps [0, 1] exactly, one run per distinct
 * result. The count is not monotone in h.
 */

#include "animseg/SegmentGraph.h"
#include "animseg/Status.h"
#include "animseg/Types.h"

#include <cstdint>
#include <vector>

namespace animseg
{
/// Options of a cleaning run.
struct CleaningOptions
{
  /// Compute the final vertex and segment labels numbered by decreasing area (else only counts
  /// and the interval, for sweeps).
  bool ComputeLabels = true;
  /// Testing only: when non-zero, visits the edges and segments of every step in a random order
  /// drawn from this seed (the result must not change).
  std::uint32_t ShuffleSeed = 0;
};

/// The result of one cleaning run.
struct CleaningResult
{
  int NumberOfSegments = 0;
  /// #V final segment ids, 0..N-1 by decreasing area (stable by smallest vertex); only with
  /// ComputeLabels.
  Labels VertexLabels;
  /// r: the final segment id of each segment of the graph; only with ComputeLabels.
  Labels SegmentLabels;
  /// N: the area (units) of each final segment; only with ComputeLabels.
  std::vector<std::int64_t> Areas;
  /// The result is identical for every h in [IntervalLow, IntervalHigh) (IntervalHigh > 1 when
  /// the interval extends to h = 1 inclusive).
  double IntervalLow = 0.0;
  double IntervalHigh = 2.0;
  int NumberOfAbsorptions = 0;
};

/// Exact a <= h * x for integer areas a, x >= 0 and h in [0, 1] (the exact double value of h).
bool AreaAtMost(std::int64_t a, double h, std::int64_t x);
/// The smallest double h with a <= h * x (> 1 when no h in [0, 1] satisfies it).
double CriticalRatio(std::int64_t a, std::int64_t x);

/**
 * One p2p-cleaning run on a segment graph.
 * @param[in] graph  from BuildSegmentGraph
 * @param[in] h      in [0, 1]
 */
Status CleanSegmentGraph(const SegmentGraph& graph, double h, CleaningResult& result,
  const CleaningOptions& options = CleaningOptions());

/// One breakpoint of the cleaning as a function of h: for h in [H, next H) the result has Count
/// segments.
struct CriticalValue
{
  double H;
  int Count;
};

/**
 * All values of h in [0, 1] at which the number of segments of the cleaning changes, with the
 * count from each on: values[0].H == 0 (count r), each H is the smallest double at which its count
 * is obtained, the last interval includes h = 1; consecutive entries have different counts. The
 * sweep makes one run per interval of constant result (the partition can change, through a
 * different sequence of absorptions, without changing its count; those intervals are merged).
 * @param[in] maximumRuns  stop after this many runs (0 = no limit); `complete` tells whether the
 *                         sweep reached h = 1.
 */
Status ComputeCriticalH(const SegmentGraph& graph, std::vector<CriticalValue>& values,
  bool* complete = nullptr, int maximumRuns = 0, int* numberOfRuns = nullptr,
  int numberOfThreads = 0);

/// The outcome of SolveTargetNumberOfSegments.
struct TargetSolution
{
  int Target = 0;
  int Reached = 0;     ///< the count obtained at H
  bool Exact = false;  ///< Reached == Target
  double H = 0.0;      ///< the h used: the middle of the interval [Low, High] that gives Reached
  double Low = 0.0, High = 0.0; ///< that interval (High is capped at 1)
  int NumberOfRuns = 0;        ///< cleaning runs made (probes + sweep runs)
  bool UsedFullSweep = false; ///< bisection alone did not settle it
};

/**
 * Finds an h that gives exactly `target` segments when one exists, else the reachable count
 * nearest to the target (ties: the larger count), with its h.
 * Method: exact bisection over the breakpoints between h = 0 (r segments) and h = 1 — every probe
 * returns its whole constancy interval, so the search steps from breakpoint to breakpoint and
 * ends either on an interval with the target count or at a breakpoint where the count jumps over
 * the target; in the latter case (or when the target is outside [count(1), r]) the complete
 * breakpoint list (ComputeCriticalH) decides, since the count is not monotone in h. Among several
 * intervals of the chosen count found by the full sweep, the widest is used.
 * Cost: a few runs (~log of the number of breakpoints) when bisection settles it; the full sweep
 * (one run per breakpoint) otherwise.
 * @param[in,out] criticalCache  optional: the complete breakpoint list of this graph. When it is
 *   non-empty it is used instead of a new sweep; when empty and a sweep runs, the sweep is stored
 *   in it (so that later unreachable targets on the same graph are answered at once).
 */
Status SolveTargetNumberOfSegments(const SegmentGraph& graph, int target, TargetSolution& solution,
  std::vector<CriticalValue>* criticalCache = nullptr, int numberOfThreads = 0);

/**
 * The cleaning step of a segmentation with its two parameters: with `target` > 0 the h found by
 * SolveTargetNumberOfSegments (the nearest reachable count when no h gives the target exactly,
 * see solution.Exact), else `h`; then one cleaning run with that h (labels computed). Both the
 * in-memory and the streamed segmentation filters clean this way.
 * @param[out] solution  the target search (solution.H is the h used; Exact is true without target)
 */
Status CleanToTarget(const SegmentGraph& graph, int target, double h, CleaningResult& result,
  TargetSolution& solution, std::vector<CriticalValue>* criticalCache = nullptr,
  int numberOfThreads = 0);
} // namespace animseg

#endif
