#include "vtkAnimSegPoseFeature.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "animseg/PoseFeatures.h"

#include <map>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkAnimSegPoseFeature);

namespace
{
/// The arrays computed for one pose.
struct PoseArrays
{
  vtkSmartPointer<vtkPoints> Points; ///< held so that the key's address stays unique
  vtkMTimeType PointsTime = 0;
  std::vector<vtkSmartPointer<vtkDataArray>> PointArrays;
  std::vector<vtkSmartPointer<vtkDataArray>> CellArrays;
};

/// Everything the cached results depend on besides a pose's own points.
struct Signature
{
  vtkPoints* RestPoints = nullptr;
  vtkMTimeType RestTime = 0;
  vtkDataArray* Connectivity = nullptr;
  vtkMTimeType ConnectivityTime = 0;
  vtkIdType NumberOfPoints = -1;
  std::string Settings;
  bool operator==(const Signature& o) const
  {
    return this->RestPoints == o.RestPoints && this->RestTime == o.RestTime &&
      this->Connectivity == o.Connectivity && this->ConnectivityTime == o.ConnectivityTime &&
      this->NumberOfPoints == o.NumberOfPoints && this->Settings == o.Settings;
  }
};

vtkSmartPointer<vtkDoubleArray> NewArray(const char* name, int components, vtkIdType tuples,
  const double* values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  std::copy(values, values + components * tuples, array->GetPointer(0));
  return array;
}
} // namespace

struct vtkAnimSegPoseFeature::vtkInternals
{
  Signature Key;
  vtkSmartPointer<vtkPoints> RestPointsHeld;
  vtkSmartPointer<vtkDataArray> ConnectivityHeld;
  animseg::PoseFeatureRest Rest;
  bool RestValid = false;
  std::map<vtkPoints*, PoseArrays> Cache;
};

//------------------------------------------------------------------------------
vtkAnimSegPoseFeature::vtkAnimSegPoseFeature()
  : Internals(new vtkInternals)
{
  this->UseRestPosePort();
  this->SetRotationAngleArrayName("RotationAngle");
  this->SetRotationVectorArrayName("RotationVector");
  this->SetStretchArrayName("Stretch");
  this->SetDisplacementArrayName("Displacement");
}

//------------------------------------------------------------------------------
vtkAnimSegPoseFeature::~vtkAnimSegPoseFeature()
{
  this->SetRotationAngleArrayName(nullptr);
  this->SetRotationVectorArrayName(nullptr);
  this->SetStretchArrayName(nullptr);
  this->SetDisplacementArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseFeature::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkMultiBlockDataSet* output)
{
  this->NumberOfPosesComputed = 0;
  if (!this->ComputeRotationAngle && !this->ComputeRotationVector && !this->ComputeStretch &&
    !this->ComputeDisplacement)
  {
    vtkErrorMacro(<< "no feature selected: turn on at least one of ComputeRotationAngle, "
                     "ComputeRotationVector, ComputeStretch, ComputeDisplacement");
    return 0;
  }
  const struct
  {
    bool On;
    const char* Name;
    const char* Property;
  } names[] = { { this->ComputeRotationAngle, this->RotationAngleArrayName, "RotationAngleArrayName" },
    { this->ComputeRotationVector, this->RotationVectorArrayName, "RotationVectorArrayName" },
    { this->ComputeStretch, this->StretchArrayName, "StretchArrayName" },
    { this->ComputeDisplacement, this->DisplacementArrayName, "DisplacementArrayName" } };
  std::string settings;
  for (const auto& entry : names)
  {
    if (entry.On && (!entry.Name || !*entry.Name))
    {
      vtkErrorMacro(<< entry.Property << " is not set");
      return 0;
    }
    settings += entry.On ? std::string("1") + entry.Name + '\n' : std::string("0\n");
  }
  settings += this->ComputeCellFeatures ? "cells" : "nocells";

  vtkInternals& in = *this->Internals;
  vtkDataArray* connectivity = poses[0]->GetPolys()->GetConnectivityArray();
  Signature key;
  key.RestPoints = rest->GetPoints();
  key.RestTime = rest->GetPoints()->GetMTime();
  key.Connectivity = connectivity;
  key.ConnectivityTime = connectivity->GetMTime();
  key.NumberOfPoints = poses[0]->GetNumberOfPoints();
  key.Settings = settings;
  if (!(key == in.Key) || !in.RestValid)
  {
    in.Cache.clear();
    in.RestValid = false;
    in.Key = key;
    in.RestPointsHeld = rest->GetPoints();
    in.ConnectivityHeld = connectivity;
    const animseg::Status status =
      in.Rest.Build(vtkAnimSegEigen::ToPoints(rest->GetPoints()), vtkAnimSegEigen::ToTriangles(poses[0]));
    if (!status)
    {
      in.Key = Signature();
      vtkErrorMacro(<< status.Message());
      return 0;
    }
    in.RestValid = true;
  }

  // Poses that need computing: points not in the cache, or modified since.
  const int count = static_cast<int>(poses.size());
  std::vector<int> todo;
  std::map<vtkPoints*, PoseArrays> cache;
  for (int p = 0; p < count; ++p)
  {
    vtkPoints* points = poses[static_cast<size_t>(p)]->GetPoints();
    if (cache.count(points))
    {
      continue;
    }
    auto hit = in.Cache.find(points);
    if (hit != in.Cache.end() && hit->second.PointsTime == points->GetMTime())
    {
      cache[points] = hit->second;
    }
    else
    {
      PoseArrays& entry = cache[points];
      entry.Points = points;
      entry.PointsTime = points->GetMTime();
      todo.push_back(p);
    }
  }
  in.Cache.clear();

  animseg::PoseFeatureSelection selection;
  selection.RotationAngle = this->ComputeRotationAngle;
  selection.RotationVector = this->ComputeRotationVector;
  selection.Stretch = this->ComputeStretch;
  selection.Displacement = this->ComputeDisplacement;
  selection.PerTriangle = this->ComputeCellFeatures;
  const int threads = this->GetResolvedNumberOfThreads();
  const int jobs = static_cast<int>(todo.size());
  // The output arrays of one pose, in a fixed order.
  auto makeArrays = [&](vtkPolyData* pose, const animseg::PoseFeatureValues& v, PoseArrays& entry) {
    const vtkIdType n = pose->GetNumberOfPoints();
    const vtkIdType nf = pose->GetNumberOfCells();
    if (this->ComputeRotationAngle)
    {
      entry.PointArrays.push_back(NewArray(this->RotationAngleArrayName, 1, n, v.RotationAngle.data()));
      if (this->ComputeCellFeatures)
      {
        entry.CellArrays.push_back(
          NewArray(this->RotationAngleArrayName, 1, nf, v.TriangleRotationAngle.data()));
      }
    }
    if (this->ComputeRotationVector)
    {
      entry.PointArrays.push_back(
        NewArray(this->RotationVectorArrayName, 3, n, v.RotationVector.data()));
      if (this->ComputeCellFeatures)
      {
        entry.CellArrays.push_back(
          NewArray(this->RotationVectorArrayName, 3, nf, v.TriangleRotationVector.data()));
      }
    }
    if (this->ComputeStretch)
    {
      entry.PointArrays.push_back(NewArray(this->StretchArrayName, 1, n, v.Stretch.data()));
      if (this->ComputeCellFeatures)
      {
        entry.CellArrays.push_back(NewArray(this->StretchArrayName, 1, nf, v.TriangleStretch.data()));
      }
    }
    if (this->ComputeDisplacement)
    {
      entry.PointArrays.push_back(NewArray(this->DisplacementArrayName, 3, n, v.Displacement.data()));
    }
  };
  std::vector<PoseArrays*> entries(todo.size());
  for (int j = 0; j < jobs; ++j)
  {
    entries[j] = &cache[poses[static_cast<size_t>(todo[j])]->GetPoints()];
  }
  std::vector<animseg::Status> statuses(todo.size(), animseg::Status::Ok());
  const int inner = jobs > 1 ? 1 : threads;
#pragma omp parallel num_threads(threads) if (threads > 1 && jobs > 1)
  {
    // One set of values per thread, its allocations reused from pose to pose; each pose's
    // arrays are made (and their memory first touched) by its own thread.
    animseg::PoseFeatureValues values;
#pragma omp for schedule(dynamic, 1)
    for (int j = 0; j < jobs; ++j)
    {
      vtkPolyData* pose = poses[static_cast<size_t>(todo[j])];
      const animseg::Points points = vtkAnimSegEigen::ToPoints(pose->GetPoints());
      statuses[j] = animseg::ComputePoseFeatures(in.Rest, points, selection, values, inner);
      if (statuses[j])
      {
        makeArrays(pose, values, *entries[j]);
      }
    }
  }
  this->UpdateProgress(0.8);
  for (int j = 0; j < jobs; ++j)
  {
    if (!statuses[j])
    {
      vtkErrorMacro(<< vtkAnimSegPoseSeries::DescribePose(poses[static_cast<size_t>(todo[j])], todo[j])
                    << ": " << statuses[j].Message());
      return 0;
    }
  }
  this->NumberOfPosesComputed = jobs;

  const std::vector<vtkPolyData*> leaves = vtkAnimSegPoseSeries::CollectPoses(output);
  for (int p = 0; p < count; ++p)
  {
    const PoseArrays& entry = cache[poses[static_cast<size_t>(p)]->GetPoints()];
    vtkPolyData* leaf = leaves[static_cast<size_t>(p)];
    for (const auto& array : entry.PointArrays)
    {
      leaf->GetPointData()->AddArray(array);
    }
    for (const auto& array : entry.CellArrays)
    {
      leaf->GetCellData()->AddArray(array);
    }
  }
  in.Cache.swap(cache);
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegPoseFeature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto name = [](const char* s) { return s ? s : "(none)"; };
  os << indent << "ComputeRotationAngle: " << this->ComputeRotationAngle << "\n";
  os << indent << "ComputeRotationVector: " << this->ComputeRotationVector << "\n";
  os << indent << "ComputeStretch: " << this->ComputeStretch << "\n";
  os << indent << "ComputeDisplacement: " << this->ComputeDisplacement << "\n";
  os << indent << "ComputeCellFeatures: " << this->ComputeCellFeatures << "\n";
  os << indent << "RotationAngleArrayName: " << name(this->RotationAngleArrayName) << "\n";
  os << indent << "RotationVectorArrayName: " << name(this->RotationVectorArrayName) << "\n";
  os << indent << "StretchArrayName: " << name(this->StretchArrayName) << "\n";
  os << indent << "DisplacementArrayName: " << name(this->DisplacementArrayName) << "\n";
  os << indent << "NumberOfPosesComputed: " << this->NumberOfPosesComputed << "\n";
}
