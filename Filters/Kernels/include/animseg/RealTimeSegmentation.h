/**
 * @file   RealTimeSegmentation.h
 * @brief  The paper's real-time mode as a stream: poses arrive one (or a few) at a time, each is
 *         turned into its feature and its per-pose clustering, and the over-segmentation is
 *         updated from that pose alone; its coordinates are then dropped.
 *
 * Per pose the work is the one of the offline pipeline (PoseFeatures.h, the area weights of the
 * pose, PoseClustering.h, OverSegmentationBuilder::AddPose), so after any sequence of calls the
 * over-segmentation and the per-pose labels equal those of the offline stages on the same poses.
 * What is kept per pose is its cluster labels (#V ints), never its coordinates; the cost of a
 * pose does not depend on the number of poses seen.
 *
 * Throughput on several cores: AddPose gives one pose all the threads (the feature is parallel
 * over triangles; the clustering of one pose is sequential), AddPoses takes the poses that have
 * arrived together and computes their features and clusterings concurrently, one pose per thread,
 * then applies the updates in arrival order. A stream that buffers as many poses as there are
 * threads thus keeps up with a higher pose rate, at a latency of that many poses. Results are the
 * same for any batch size and thread count.
 */
#ifndef animseg_RealTimeSegmentation_h
#define animseg_RealTimeSegmentation_h

#include "animseg/MeshTopology.h"
#include "animseg/OverSegmentation.h"
#include "animseg/PoseClustering.h"
#include "animseg/PoseFeatures.h"
#include "animseg/Status.h"
#include "animseg/Types.h"

namespace animseg
{
/// Which per-vertex feature the clustering of the stream works on.
enum class RealTimeFeature
{
  RotationAngle,  ///< the paper's feature
  RotationVector  ///< axis times angle (3 components), the Default preset's feature
};

class RealTimeSegmentation
{
public:
  /// Prepares the stream for one mesh.
  /// @param[in] rest       #V by 3 rest pose (the features are measured against it)
  /// @param[in] triangles  #F by 3 vertex indices in [0, #V)
  /// @param[in] feature    the feature the clustering uses
  /// @param[in] parameters the per-pose clustering (method, number of clusters, ...)
  /// Errors: those of CheckPoseClusteringParameters, PoseFeatureRest::Build and
  /// PoseClusteringTopology::Build.
  Status Initialize(const Points& rest, const Triangles& triangles, RealTimeFeature feature,
    const PoseClusteringParameters& parameters);

  /// One new pose (#V by 3): feature, clustering, update. Errors name the fault (the pose is
  /// then not added).
  Status AddPose(const Points& pose, int numberOfThreads = 0);

  /// Several poses that arrived together, in arrival order: their features and clusterings
  /// concurrently (one pose per thread), the updates in order. All or none are added: the first
  /// failing pose is named by its index in `poses`.
  Status AddPoses(const PoseList& poses, int numberOfThreads = 0);

  /// Whether each pose's cluster labels are kept (default on; OverSegmentationBuilder::
  /// SetKeepPoseLabels): the p2p-cleaning needs them, the motion merge does not. Off, memory no
  /// longer grows with the poses and PoseClusters/AllPoseClusters are unavailable.
  void SetKeepPoseClusters(bool keep) { this->Builder.SetKeepPoseLabels(keep); }

  /// Poses added so far.
  int NumberOfPoses() const { return this->Builder.NumberOfPoses(); }
  /// The per-pose cluster labels of pose `index` (kept; the coordinates are not).
  const Labels& PoseClusters(int index) const { return this->Builder.PoseLabels(index); }
  /// The per-pose cluster labels of every pose so far, in order.
  const std::vector<Labels>& AllPoseClusters() const { return this->Builder.AllPoseLabels(); }
  /// The vertex adjacency of the mesh (built by Initialize).
  const VertexAdjacency& Adjacency() const { return this->Topology.GetAdjacency(); }
  /// The over-segmentation of the poses so far (#V ids numbered by smallest vertex).
  const Labels& Segments() { return this->Builder.Segments(); }
  int NumberOfSegments() { return this->Builder.NumberOfSegments(); }

private:
  /// Feature and clustering of one pose.
  Status ClusterOnePose(const Points& pose, Labels& clusters, int numberOfThreads) const;

  bool Initialized = false;
  RealTimeFeature Feature = RealTimeFeature::RotationAngle;
  PoseClusteringParameters Parameters;
  Triangles Faces;
  PoseFeatureRest FeatureRest;
  PoseClusteringTopology Topology;
  OverSegmentationBuilder Builder;
};
} // namespace animseg

#endif
