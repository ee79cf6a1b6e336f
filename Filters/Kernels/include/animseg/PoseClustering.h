/**
 * @file   PoseClustering.h
 * @brief  Per-pose partition of the vertices into connected clusters of similar feature
 *         (paper §3.1 and §4: top-down hierarchical clustering after [GFW*06], and multi-source
 *         region growing after [KSO10]).
 *
 * Input per pose: a feature per vertex (#V by d, d >= 1; the pose features give d = 1 for the
 * rotation angle or stretch, d = 3 for the rotation vector or displacement) and a positive weight
 * per vertex (its area; the VTK filter uses the pose's own vertex areas, one third of the incident
 * triangle areas). Output: cluster ids 0..m-1 per vertex, numbered in the order of each cluster's
 * smallest vertex, with every cluster connected on the mesh and at least one cluster per connected
 * component of the mesh. m equals the requested NumberOfClusters K, except when the mesh has more
 * than K components: then m is the number of components (one cluster each).
 *
 * TopDown (the paper's choice). Start with one cluster per connected component. While there are
 * fewer than K clusters, split the cluster with the largest weighted sum of squared deviations of
 * its features from their weighted mean (its area-weighted variance times its area, so large
 * inhomogeneous clusters go first and tiny noisy ones do not attract every split; ties: the larger
 * area, then the smaller id; single vertices are never chosen). A split:
 *   1. projects the cluster's features on their weighted principal direction (d = 1: the value
 *      itself; d > 1: the top eigenvector of the weighted covariance),
 *   2. runs weighted 2-means on that 1-D projection (Lloyd iterations from a threshold at the
 *      weighted mean, at most NumberOfIterations of them, stopping when stable), which gives two
 *      non-empty sides whenever the projection is not constant; a cluster with constant feature
 *      is split geometrically instead (2-means on the hop distance from one end of the cluster),
 *   3. takes the connected components of each side inside the cluster ("pieces"), and merges the
 *      pieces, smallest area first, each into its adjacent piece of closest mean projection (ties:
 *      the larger shared boundary, then the smaller piece id), until two pieces remain.
 * So a split adds exactly one cluster, both parts are connected, and small leftovers of a
 * threshold are MERGED into a neighbour (never kept as extra clusters).
 *
 * RegionGrowing (the paper's real-time choice). Seeds are spread uniformly: each component gets
 * one seed, the remaining K - C seeds go one by one to the component with the largest area per
 * seed (D'Hondt), and within a component by farthest-point sampling in hop distance, starting at
 * a vertex chosen from Seed. Then NumberOfIterations passes of: grow all clusters at once from
 * their seeds with a priority queue keyed on the feature distance between a vertex and the
 * cluster's seed feature. The queue is a bucket queue: distances are quantised into 4096 levels
 * of the features' bounding-box diagonal, equal levels are served in first-reached order, and a
 * vertex joins the cluster that first offered it its lowest level (so flat features grow like
 * breadth-first Voronoi regions). (Growing against the cluster's mean feature instead starves
 * clusters: in a rigid region of constant feature, a cluster whose mean is off by any amount
 * loses every vertex to a neighbour whose mean is exact.) Between passes each seed moves to its
 * cluster's most interior vertex (largest hop distance from the cluster's boundary; ties: the
 * feature closest to the cluster mean, then the smaller index). Each cluster grows from one seed
 * along mesh edges, so it is connected.
 *
 * Everything is deterministic for given inputs and Seed, and independent of the thread count
 * (ClusterPoses runs each pose on one thread).
 */
#ifndef animseg_PoseClustering_h
#define animseg_PoseClustering_h

#include "animseg/MeshTopology.h"
#include "animseg/Status.h"
#include "animseg/Types.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace animseg
{
enum class PoseClusteringMethod
{
  TopDown = 0,      ///< top-down hierarchical splitting (the paper's choice)
  RegionGrowing = 1 ///< multi-source region growing (the paper's real-time choice)
};

struct PoseClusteringParameters
{
  PoseClusteringMethod Method = PoseClusteringMethod::TopDown;
  int NumberOfClusters = 10;  ///< K, in [1, #V]
  int NumberOfIterations = 5; ///< >= 1: growth passes (RegionGrowing), Lloyd steps per split (TopDown)
  std::uint32_t Seed = 0;     ///< first region-growing seed of each component (TopDown: unused)
};

/// The mesh part of the clustering, built once per mesh and shared by every pose (read-only).
class PoseClusteringTopology
{
public:
  /// @param[in] numberOfVertices #V;  @param[in] triangles  #F by 3 indices in [0, #V)
  Status Build(int numberOfVertices, const Triangles& triangles);

  int NumberOfVertices() const { return this->Adjacency.NumberOfVertices(); }
  const VertexAdjacency& GetAdjacency() const { return this->Adjacency; }
  /// Connected component of each vertex (ids in the order of their smallest vertex).
  const Labels& GetComponents() const { return this->Components; }
  int NumberOfComponents() const { return this->ComponentCount; }
  /// The neighbours of v above v: the suffix [BeginHigher(v), GetAdjacency().End(v)) of its
  /// sorted row (each edge once, from its lower vertex).
  const int* BeginHigher(int v) const { return this->Adjacency.Begin(v) + this->LowerDegree[v]; }

private:
  VertexAdjacency Adjacency;
  Labels Components;
  int ComponentCount = 0;
  std::vector<int> LowerDegree; ///< per vertex, its number of neighbours below it
};

/// The checks of ClusterPose on the parameters alone: K in [1, #V], iterations >= 1.
Status CheckPoseClusteringParameters(
  const PoseClusteringParameters& parameters, int numberOfVertices);

/**
 * Clusters one pose.
 * @param[in]  topology  the mesh
 * @param[in]  feature   #V by d feature (d >= 1), finite
 * @param[in]  weights   #V positive finite vertex weights (areas), or empty for uniform weights
 * @param[in]  parameters  method, K, iterations, seed
 * @param[out] clusters  #V cluster ids 0..m-1
 * @param[out] numberOfClusters  m
 * @return an error for K < 1, K > #V, iterations < 1, wrong sizes, a non-finite feature or a
 *   non-positive weight (each naming the vertex)
 */
Status ClusterPose(const PoseClusteringTopology& topology,
  const Eigen::Ref<const Eigen::MatrixXd>& feature, const Eigen::VectorXd& weights,
  const PoseClusteringParameters& parameters, Labels& clusters, int& numberOfClusters);

/// The same with the feature given vertex after vertex (#V × `dimension` values, the layout of a
/// VTK array), read in place rather than copied; the same results. The caller guarantees the
/// #V × dimension values (a pointer carries no size); a null pointer or a dimension below 1 is
/// an error.
Status ClusterPose(const PoseClusteringTopology& topology, const double* feature, int dimension,
  const Eigen::VectorXd& weights, const PoseClusteringParameters& parameters, Labels& clusters,
  int& numberOfClusters);

/**
 * Clusters many poses, OpenMP over poses (one thread per pose: identical results for any
 * thread count). `weights` holds one vector per pose, or a single vector shared by all poses, or
 * is empty (uniform). On failure the message names the pose.
 */
Status ClusterPoses(const PoseClusteringTopology& topology,
  const std::vector<Eigen::MatrixXd>& features, const std::vector<Eigen::VectorXd>& weights,
  const PoseClusteringParameters& parameters, std::vector<Labels>& clusters,
  std::vector<int>& numberOfClusters, int numberOfThreads = 0);
} // namespace animseg

#endif
