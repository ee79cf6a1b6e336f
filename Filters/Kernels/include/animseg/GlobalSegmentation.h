/**
 * @file   GlobalSegmentation.h
 * @brief  The global (whole-animation) segmentations the paper compares against.
 *
 * - KMeans ([LD12]'s initialisation): Lloyd's k-means on vertex trajectories. The feature of a
 *   vertex is its concatenated coordinates over all frames (3k values; Feature = Positions, the
 *   default, which is what matches the reference figures) or its displacements from the rest pose
 *   (Feature = Displacements). Seeding: NumberOfSegments distinct vertices drawn uniformly with the
 *   given seed (default), or k-means++. Iterations until no label changes or MaxIterations (the
 *   paper used 5 for every method; the default 100 lets the runs converge). An empty cluster is
 *   re-seeded with the vertex farthest from its centre. Restarts > 1 keeps the run of lowest
 *   inertia (run r > 0 uses a seed derived from Seed). Single runs depend strongly on the seed;
 *   the reference figures of k-means are those of KMeansPlusPlus with Restarts = 10, the usual
 *   library default.
 * - Spectral ([DATTS08]-style): SampleFraction (1%) of the vertices, at least 2 NumberOfSegments,
 *   drawn uniformly with the seed. Normalised spectral embedding of the samples (Ng-Jordan-Weiss:
 *   D^-1/2 W D^-1/2, the NumberOfSegments leading eigenvectors, rows normalised), k-means of the
 *   embeddings (k-means++ seeding, 10 restarts with derived seeds, lowest inertia wins), then
 *   every vertex joins a sample cluster. Two variants (SpectralAffinity):
 *   TrajectoryDistance (default): affinity exp(-||p_i - p_j||^2 / (sigma_i sigma_j)) of the
 *   trajectories (self-tuning local scales), every vertex takes the cluster of its nearest sample
 *   in trajectory space. DistanceVariation: affinity from the standard deviation over the frames
 *   of the samples' distance (rigidity, as [DATTS08] motivate it; local scales too), every vertex
 *   takes the cluster whose samples' distances to it vary least on average. DistanceVariation
 *   recovers exactly rigid parts (synthetic tests) but scores much worse on the shared
 *   animations, hence the default.
 * - BottomUp ([SY07]-style): every vertex starts as its own cluster; the pair of adjacent clusters
 *   (sharing a mesh edge) whose union increases the total rigid fit error least is merged, until
 *   NumberOfSegments remain. The rigid fit error of a cluster is sum_f min_{R,t} sum_v
 *   ||R r_v + t - a_vf||^2 (rotations only, det R = +1), from sufficient statistics. Ties go to the
 *   pair with the smaller ids. Lazy re-evaluation: a queued pair one of whose clusters has grown
 *   since it was scored is re-scored when it reaches the top of the queue (exact greedy when merge
 *   costs only grow, which is the usual case; it keeps the cost near O(#E log #E) evaluations).
 *   Segments are connected by construction; a mesh with more separate pieces than the target is
 *   an error. Memory: 6 + 12k doubles per vertex (42k vertices x 48 frames: about 200 MB).
 *
 * Connected option (MakeSegmentsConnected): the segments are split into their connected mesh
 * components; while there are more components than the target, the component with the fewest
 * vertices (ties: smallest id) is merged into its best neighbour, the adjacent component whose
 * union with it increases the total rigid fit error least (ties: the smaller id). Components
 * without a neighbour (separate mesh pieces) are never merged, so the target is unreachable (an
 * error) when the mesh has more pieces than the target. When the split gives fewer components than
 * the target, they are left as they are.
 *
 * Outputs are compact labels 0..N-1. All methods are deterministic for any thread count.
 */
#ifndef animseg_GlobalSegmentation_h
#define animseg_GlobalSegmentation_h

#include "animseg/Status.h"
#include "animseg/Types.h"

#include <cstdint>

namespace animseg
{
enum class GlobalSegmentationMethod
{
  KMeans,
  Spectral,
  BottomUp
};

/// The trajectory feature of KMeans.
enum class TrajectoryFeature
{
  Positions,    ///< a_v1 .. a_vk concatenated (3k values)
  Displacements ///< a_vf - r_v concatenated (3k values)
};

/// The affinity of two samples in the Spectral method.
enum class SpectralAffinity
{
  /// exp(-||p_i - p_j||^2 / (sigma_i sigma_j)), p the trajectory (concatenated coordinates),
  /// sigma_i the distance from sample i to its 7th nearest sample (self-tuning local scale)
  TrajectoryDistance,
  /// exp(-s_ij^2 / (2 sigma^2)), s_ij the standard deviation over the frames of the distance
  /// between the samples (0 for samples moving rigidly together), sigma the mean s_ij
  DistanceVariation
};

struct GlobalSegmentationOptions
{
  GlobalSegmentationMethod Method = GlobalSegmentationMethod::KMeans;
  int NumberOfSegments = 10;  ///< >= 1 and <= #V
  bool Connected = false;     ///< make every segment connected, with exactly NumberOfSegments
  std::uint32_t Seed = 1;     ///< seeding of k-means and of the spectral samples
  int MaxIterations = 100;    ///< Lloyd iterations (k-means; the spectral k-means), >= 1
  bool KMeansPlusPlus = false; ///< KMeans only: k-means++ instead of uniform seeding
  /// KMeans only: independent runs (seeds derived from Seed), the lowest inertia wins; >= 1
  int Restarts = 1;
  TrajectoryFeature Feature = TrajectoryFeature::Positions; ///< KMeans only
  double SampleFraction = 0.01; ///< Spectral only, in (0, 1]
  /// Spectral only: the affinity of two samples (see the file comment)
  SpectralAffinity Affinity = SpectralAffinity::TrajectoryDistance;
  int NumberOfThreads = 0;
};

/**
 * @param[in] rest       #V by 3 rest pose (BottomUp and Connected fit rigid motions from it;
 *                       Displacements features are relative to it)
 * @param[in] frames     k >= 1 frames, #V by 3 each
 * @param[in] triangles  #F by 3 (adjacency for BottomUp and Connected; may be empty otherwise)
 * @param[out] segments  #V compact segment ids
 */
Status ComputeGlobalSegmentation(const Points& rest, const PoseList& frames,
  const Triangles& triangles, const GlobalSegmentationOptions& options, Labels& segments);

/**
 * Lloyd's k-means of the rows of `features` (#V by D).
 * @param[in] numberOfClusters  1..#V
 * @param[out] labels  #V cluster ids 0..numberOfClusters-1 (every cluster non-empty)
 * @param[out] inertia sum of squared distances to the centres (optional)
 * @return iterations run in `iterations` (optional)
 */
Status KMeansClustering(const Eigen::MatrixXd& features, int numberOfClusters, std::uint32_t seed,
  int maxIterations, bool plusPlus, int numberOfThreads, Labels& labels, double* inertia = nullptr,
  int* iterations = nullptr);

/// The Connected option on its own (see the file comment): `segments` (#V ids >= 0) becomes
/// compact connected segments, exactly `target` of them when the split gives at least that many.
Status MakeSegmentsConnected(const Points& rest, const PoseList& frames, const Triangles& triangles,
  int target, int numberOfThreads, Labels& segments);

/// Number of segments that are not connected on the mesh (0 = all connected).
int CountDisconnectedSegments(int numberOfVertices, const Triangles& triangles,
  const Labels& segments);
} // namespace animseg

#endif
