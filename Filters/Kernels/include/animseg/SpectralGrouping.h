/**
 * @file   SpectralGrouping.h
 * @brief  Groups segments into a given number of connected groups by a normalised spectral
 *         clustering of their adjacency graph, weighted by the motion merge's costs.
 *
 * The greedy merge (MotionMerge.h) decides the coarse grouping of the parts by its last merges,
 * one pair at a time; a spectral clustering decides it at once, from every pair's cost. Given S
 * segments (the units: each connected on the mesh, with their affine-fit statistics), the
 * affinity of two adjacent units i, j is exp(−Δ_ij / σ), with Δ_ij = R(i ∪ j) − R(i) − R(j)
 * the increase of the affine-fit residual their merge would cost and σ the median Δ over the
 * adjacent pairs, at least 1e-12 of the largest Δ (non-adjacent units: 0). The G leading
 * eigenvectors of D^−1/2 W D^−1/2 (rows normalised, Ng-Jordan-Weiss) are clustered by k-means
 * (k-means++ seeding, 10 runs of fixed seeds, the lowest inertia wins). Each cluster's connected pieces (in the unit adjacency) are
 * then groups; while there are more than G, the piece with the fewest units (ties: the smaller
 * id) joins the adjacent piece whose union with it raises the residual least. Finally
 * RegroupSegments (Regrouping.h) improves the grouping by local search.
 *
 * The eigen-decomposition is dense, O(S³): for the few hundred units it is meant for (the motion
 * merge's cut at 8N for N up to 64), a few milliseconds. Deterministic.
 */
#ifndef animseg_SpectralGrouping_h
#define animseg_SpectralGrouping_h

#include "animseg/AffineFit.h"
#include "animseg/MeshTopology.h"
#include "animseg/Status.h"
#include "animseg/Types.h"

#include <vector>

namespace animseg
{
/// The largest number of units GroupSegmentsSpectrally accepts (the dense eigen-decomposition).
constexpr int MaximumSpectralGroupingUnits = 512;

/// @param[in] adjacency   the mesh's vertex adjacency
/// @param[in] segments    #V segment ids 0..S−1 (the units; each id present, each connected)
/// @param[in] statistics  S affine-fit statistics, statistics[s] those of segment s
/// @param[in] groups      G, 1 ≤ G ≤ S ≤ MaximumSpectralGroupingUnits
/// @param[out] groupOf    S group ids 0..G−1, every group non-empty and connected
/// @return an error for bad input, or when the unit graph has more than G connected components
Status GroupSegmentsSpectrally(const VertexAdjacency& adjacency, const Labels& segments,
  const std::vector<AffineFitStatistics>& statistics, int groups, std::vector<int>& groupOf);
} // namespace animseg

#endif
