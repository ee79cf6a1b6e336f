/**
 * @file   Regrouping.h
 * @brief  Improves a grouping of segments into connected groups by a local search on the total
 *         affine-fit error.
 *
 * The greedy merge (MotionMerge.h) takes the cheapest merge at every step and never undoes one,
 * so its last merges can leave a grouping that a few exchanges of whole segments would improve.
 * Given S segments (the units: each connected on the mesh, with its affine-fit statistics) and a
 * grouping of them into G connected groups, RegroupSegments applies the best of these moves as
 * long as one lowers the total error E = Σ_groups R(group) (AffineFitStatistics::Residual of the
 * sum of the group's statistics) by more than RelativeImprovement · E:
 *  - re-partition: two adjacent groups A, B become the best split of A ∪ B into two connected
 *    parts (which includes moving any of their units from one to the other);
 *  - merge and split: two adjacent groups are merged and a third group is split into its best
 *    two connected parts, so the count stays G.
 * The best split of a set is searched over all its connected bipartitions when it has at most
 * MaximumEnumeratedUnits units, else over those that put one unit on its own side.
 *
 * Guarantees: every group stays non-empty and connected in the unit adjacency (hence on the mesh,
 * the units being connected), the count stays exactly G, and E never increases (each move lowers
 * it strictly, so the search ends). Deterministic: the candidates are visited in ascending order
 * of group ids, the first of equal gains wins (re-partition before merge and split).
 */
#ifndef animseg_Regrouping_h
#define animseg_Regrouping_h

#include "animseg/AffineFit.h"
#include "animseg/MeshTopology.h"
#include "animseg/Status.h"
#include "animseg/Types.h"

#include <vector>

namespace animseg
{
/// Parameters of RegroupSegments.
struct RegroupingParameters
{
  /// A move is taken only when it lowers E by more than this fraction of E: far above the
  /// rounding of the sums, so that no move is taken for a gain that is only rounding.
  double RelativeImprovement = 1e-9;
  /// Sets of at most this many units are split over all their connected bipartitions
  /// (2^(k−1) − 1 of them); larger sets only over those that isolate one unit. 8: at the last
  /// merge of a chain (2N units into N groups) the groups and pairs of groups have a few units.
  int MaximumEnumeratedUnits = 8;
  /// Cap on the moves (each lowers E strictly, so the search ends anyway); 0: 4 · S.
  int MaximumMoves = 0;
};

/// What RegroupSegments did.
struct RegroupingResult
{
  int Moves = 0;             ///< moves applied
  double InitialError = 0.0; ///< E of the given grouping
  double FinalError = 0.0;   ///< E of the returned grouping (≤ InitialError)
};

/// @param[in] adjacency   the mesh's vertex adjacency
/// @param[in] segments    #V segment ids 0..S−1 (the units; each id present)
/// @param[in] statistics  S affine-fit statistics, statistics[s] those of segment s, all with
///                        the same frame count
/// @param[in,out] groupOf S group ids 0..G−1, groupOf[s] the group of segment s: each group
///                        non-empty and connected in the segment adjacency (checked); improved in
///                        place
/// @param[out] result     moves and errors
Status RegroupSegments(const VertexAdjacency& adjacency, const Labels& segments,
  const std::vector<AffineFitStatistics>& statistics, const RegroupingParameters& parameters,
  std::vector<int>& groupOf, RegroupingResult& result);
} // namespace animseg

#endif
