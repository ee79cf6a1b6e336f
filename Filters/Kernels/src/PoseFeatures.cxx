#include "animseg/PoseFeatures.h"

#include "AnimationChecks.h"
#include "animseg/Threads.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace animseg
{
//------------------------------------------------------------------------------
Status PoseFeatureRest::Build(const Points& rest, const Triangles& triangles)
{
  Status status = this->Rest.Build(rest, triangles);
  if (!status)
  {
    return status;
  }
  const int n = static_cast<int>(rest.rows());
  const Eigen::Index nf = triangles.rows();
  this->Offsets.assign(static_cast<size_t>(n) + 1, 0);
  for (Eigen::Index f = 0; f < nf; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++this->Offsets[triangles(f, c) + 1];
    }
  }
  for (int v = 0; v < n; ++v)
  {
    if (this->Offsets[v + 1] == 0)
    {
      std::ostringstream msg;
      msg << "vertex " << v << " is used by no triangle (its feature is undefined)";
      return Status::Error(msg.str());
    }
    this->Offsets[v + 1] += this->Offsets[v];
  }
  this->Incident.resize(static_cast<size_t>(this->Offsets[n]));
  this->Weights.resize(this->Incident.size());
  std::vector<int> fill(this->Offsets.begin(), this->Offsets.end() - 1);
  const Eigen::VectorXd& areas = this->Rest.GetTriangleAreas();
  for (Eigen::Index f = 0; f < nf; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int k = fill[triangles(f, c)]++;
      this->Incident[k] = static_cast<int>(f);
      this->Weights[k] = areas[f];
    }
  }
  for (int v = 0; v < n; ++v)
  {
    double total = 0.0;
    for (int k = this->Offsets[v]; k < this->Offsets[v + 1]; ++k)
    {
      total += this->Weights[k];
    }
    for (int k = this->Offsets[v]; k < this->Offsets[v + 1]; ++k)
    {
      this->Weights[k] /= total;
    }
  }
  return Status::Ok();
}

//------------------------------------------------------------------------------
Status ComputePoseFeatures(const PoseFeatureRest& rest, const Points& pose,
  const PoseFeatureSelection& selection, PoseFeatureValues& values, int numberOfThreads)
{
  const int n = rest.NumberOfVertices();
  const int nf = rest.NumberOfTriangles();
  if (pose.rows() != n)
  {
    std::ostringstream msg;
    msg << "the pose has " << pose.rows() << " vertices, the rest pose has " << n;
    return Status::Error(msg.str());
  }
  if (!pose.allFinite())
  {
    for (int v = 0; v < n; ++v)
    {
      if (!pose.row(v).allFinite())
      {
        std::ostringstream msg;
        msg << "vertex " << v << " has a non-finite coordinate";
        return Status::Error(msg.str());
      }
    }
  }
  const int threads = ResolveThreadCount(numberOfThreads);
  const DeformationGradientRest& gradients = rest.Gradients();
  const bool angle = selection.RotationAngle;
  const bool vector = selection.RotationVector;
  const bool stretch = selection.Stretch;

  // Per-triangle values (kept as scratch when PerTriangle is off).
  if (angle || vector || stretch)
  {
    values.TriangleRotationAngle.resize(angle ? nf : 0);
    values.TriangleRotationVector.resize(vector ? nf : 0, 3);
    values.TriangleStretch.resize(stretch ? nf : 0);
    DeformationGradientRest::MeasureOutput out;
    out.Angle = angle ? values.TriangleRotationAngle.data() : nullptr;
    out.Vector = vector ? values.TriangleRotationVector.data() : nullptr;
    out.Stretch = stretch ? values.TriangleStretch.data() : nullptr;
    // Runs of triangles, each measured in batches (DeformationGradientRest::RotationMeasures).
    constexpr int run = 1024;
    const int runs = (nf + run - 1) / run;
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1)
    for (int r = 0; r < runs; ++r)
    {
      const int first = r * run;
      DeformationGradientRest::MeasureOutput at;
      at.Angle = out.Angle ? out.Angle + first : nullptr;
      at.Vector = out.Vector ? out.Vector + 3 * static_cast<size_t>(first) : nullptr;
      at.Stretch = out.Stretch ? out.Stretch + first : nullptr;
      gradients.RotationMeasures(pose, first, std::min(nf, first + run), at);
    }
  }
  else
  {
    values.TriangleRotationAngle.resize(0);
    values.TriangleRotationVector.resize(0, 3);
    values.TriangleStretch.resize(0);
  }

  // Per-vertex area-weighted means (each vertex by one thread, fixed order: deterministic).
  values.RotationAngle.resize(angle ? n : 0);
  values.RotationVector.resize(vector ? n : 0, 3);
  values.Stretch.resize(stretch ? n : 0);
  values.Displacement.resize(selection.Displacement ? n : 0, 3);
  if (angle)
  {
    rest.TrianglesToVertices(values.TriangleRotationAngle, values.RotationAngle);
  }
  if (vector)
  {
    rest.TrianglesToVertices(values.TriangleRotationVector, values.RotationVector);
  }
  if (stretch)
  {
    rest.TrianglesToVertices(values.TriangleStretch, values.Stretch);
  }
  if (selection.Displacement)
  {
    values.Displacement = pose - gradients.GetRest();
  }
  if (!selection.PerTriangle)
  {
    values.TriangleRotationAngle.resize(0);
    values.TriangleRotationVector.resize(0, 3);
    values.TriangleStretch.resize(0);
  }
  return Status::Ok();
}

//------------------------------------------------------------------------------
Status ComputePoseFeatures(const Points& rest, const Points& pose, const Triangles& triangles,
  const PoseFeatureSelection& selection, PoseFeatureValues& values, int numberOfThreads)
{
  PoseFeatureRest restData;
  Status status = restData.Build(rest, triangles);
  if (!status)
  {
    return status;
  }
  return ComputePoseFeatures(restData, pose, selection, values, numberOfThreads);
}

//------------------------------------------------------------------------------
Status ComputePoseFeaturesForPoses(const PoseFeatureRest& rest, const PoseList& poses,
  const PoseFeatureSelection& selection, std::vector<PoseFeatureValues>& values,
  int numberOfThreads)
{
  const int count = static_cast<int>(poses.size());
  const int threads = ResolveThreadCount(numberOfThreads);
  values.resize(poses.size());
  std::vector<Status> statuses(poses.size(), Status::Ok());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) if (threads > 1)
  for (int p = 0; p < count; ++p)
  {
    statuses[p] = ComputePoseFeatures(rest, poses[p], selection, values[p], 1);
  }
  return FirstPoseFailure(statuses);
}
} // namespace animseg
