#include "animseg/RealTimeSegmentation.h"

#include "AnimationChecks.h"
#include "animseg/Threads.h"

#include <vector>

namespace animseg
{
//------------------------------------------------------------------------------
Status RealTimeSegmentation::Initialize(const Points& rest, const Triangles& triangles,
  RealTimeFeature feature, const PoseClusteringParameters& parameters)
{
  this->Initialized = false;
  Status status = CheckPoseClusteringParameters(parameters, static_cast<int>(rest.rows()));
  if (!status)
  {
    return status;
  }
  status = this->FeatureRest.Build(rest, triangles);
  if (!status)
  {
    return status;
  }
  const int n = static_cast<int>(rest.rows());
  status = this->Topology.Build(n, triangles);
  if (!status)
  {
    return status;
  }
  this->Builder.Initialize(this->Topology.GetAdjacency());
  this->Faces = triangles;
  this->Feature = feature;
  this->Parameters = parameters;
  this->Initialized = true;
  return Status::Ok();
}

//------------------------------------------------------------------------------
Status RealTimeSegmentation::ClusterOnePose(
  const Points& pose, Labels& clusters, int numberOfThreads) const
{
  PoseFeatureSelection selection;
  selection.RotationAngle = this->Feature == RealTimeFeature::RotationAngle;
  selection.RotationVector = this->Feature == RealTimeFeature::RotationVector;
  PoseFeatureValues values;
  Status status =
    ComputePoseFeatures(this->FeatureRest, pose, selection, values, numberOfThreads);
  if (!status)
  {
    return status;
  }
  // The weights of the offline clustering filter: the vertex areas of the pose itself.
  const Eigen::VectorXd weights = VertexAreas(pose, this->Faces);
  int count = 0;
  if (this->Feature == RealTimeFeature::RotationVector)
  {
    return ClusterPose(
      this->Topology, values.RotationVector, weights, this->Parameters, clusters, count);
  }
  return ClusterPose(
    this->Topology, values.RotationAngle, weights, this->Parameters, clusters, count);
}

//------------------------------------------------------------------------------
Status RealTimeSegmentation::AddPose(const Points& pose, int numberOfThreads)
{
  if (!this->Initialized)
  {
    return Status::Error("the real-time segmentation is not initialized");
  }
  Labels clusters;
  const Status status = this->ClusterOnePose(pose, clusters, numberOfThreads);
  if (!status)
  {
    return status;
  }
  return this->Builder.AddPose(clusters, numberOfThreads);
}

//------------------------------------------------------------------------------
Status RealTimeSegmentation::AddPoses(const PoseList& poses, int numberOfThreads)
{
  if (!this->Initialized)
  {
    return Status::Error("the real-time segmentation is not initialized");
  }
  const int count = static_cast<int>(poses.size());
  const int threads = ResolveThreadCount(numberOfThreads);
  std::vector<Labels> clusters(poses.size());
  std::vector<Status> statuses(poses.size(), Status::Ok());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) if (threads > 1 && count > 1)
  for (int p = 0; p < count; ++p)
  {
    // One pose per thread; a lone pose gets them all.
    statuses[p] = this->ClusterOnePose(poses[p], clusters[p], count > 1 ? 1 : threads);
  }
  const Status status = FirstPoseFailure(statuses);
  if (!status)
  {
    return status;
  }
  // Unreachable failure for labels the clustering made; all or none either way.
  return this->Builder.AddPoses(clusters, numberOfThreads);
}
} // namespace animseg
