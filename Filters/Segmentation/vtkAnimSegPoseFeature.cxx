#include "vtkAnimSegPoseFeature.h"

#include "AnimSegInputKey.h"
#include "AnimSegMeshTopology.h"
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
/// The arrays computed for one pose, and the identity of the points they were computed from.
struct PoseArrays
{
  AnimSegCache::ObjectKey<vtkPoints> Points;
  std::vector<vtkSmartPointer<vtkDataArray>> PointArrays;
  std::vector<vtkSmartPointer<vtkDataArray>> CellArrays;
};
using PoseCache = std::map<vtkPoints*, PoseArrays>;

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

/// The selected features and their array names: what the output arrays of a pose are made of.
struct FeatureArrays
{
  bool Angle, Vector, Stretch, Displacement, Cells;
  const char *AngleName, *VectorName, *StretchName, *DisplacementName;

  /// The output arrays of one pose, in a fixed order.
  void Make(vtkPolyData* pose, const animseg::PoseFeatureValues& v, PoseArrays& entry) const
  {
    const vtkIdType n = pose->GetNumberOfPoints();
    const vtkIdType nf = pose->GetNumberOfCells();
    if (this->Angle)
    {
      entry.PointArrays.push_back(NewArray(this->AngleName, 1, n, v.RotationAngle.data()));
      if (this->Cells)
      {
        entry.CellArrays.push_back(NewArray(this->AngleName, 1, nf, v.TriangleRotationAngle.data()));
      }
    }
    if (this->Vector)
    {
      entry.PointArrays.push_back(NewArray(this->VectorName, 3, n, v.RotationVector.data()));
      if (this->Cells)
      {
        entry.CellArrays.push_back(
          NewArray(this->VectorName, 3, nf, v.TriangleRotationVector.data()));
      }
    }
    if (this->Stretch)
    {
      entry.PointArrays.push_back(NewArray(this->StretchName, 1, n, v.Stretch.data()));
      if (this->Cells)
      {
        entry.CellArrays.push_back(NewArray(this->StretchName, 1, nf, v.TriangleStretch.data()));
      }
    }
    if (this->Displacement)
    {
      entry.PointArrays.push_back(NewArray(this->DisplacementName, 3, n, v.Displacement.data()));
    }
  }
};
} // namespace

struct vtkAnimSegPoseFeature::vtkInternals
{
  // What Rest was built from: the selection, rest points, connectivity, point count; and the
  // same of this execution.
  AnimSegCache::InputKey RestKey, WantedKey;
  AnimSegMeshTopology::Pointer Topology;
  animseg::PoseFeatureRest Rest;
  PoseCache Cache; // the arrays of the last execution's poses
  PoseCache Next;  // those of this execution, one entry per distinct points object

  /// Moves the still valid entries of Cache into Next and returns the poses whose points are new
  /// or modified since (their entries in Next still empty).
  std::vector<int> TakeCachedPoses(const std::vector<vtkPolyData*>& poses)
  {
    PoseCache& next = this->Next;
    next.clear();
    std::vector<int> todo;
    for (int p = 0; p < static_cast<int>(poses.size()); ++p)
    {
      vtkPoints* points = poses[static_cast<size_t>(p)]->GetPoints();
      if (next.count(points))
      {
        continue;
      }
      auto hit = this->Cache.find(points);
      if (hit != this->Cache.end() && hit->second.Points.Matches(points))
      {
        next[points] = hit->second;
      }
      else
      {
        next[points].Points.Set(points);
        todo.push_back(p);
      }
    }
    this->Cache.clear();
    return todo;
  }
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
bool vtkAnimSegPoseFeature::CheckSelection()
{
  AnimSegCache::InputKey& key = this->Internals->WantedKey;
  key.Clear();
  if (!this->ComputeRotationAngle && !this->ComputeRotationVector && !this->ComputeStretch &&
    !this->ComputeDisplacement)
  {
    vtkErrorMacro(<< "no feature selected: turn on at least one of ComputeRotationAngle, "
                     "ComputeRotationVector, ComputeStretch, ComputeDisplacement");
    return false;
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
  for (const auto& entry : names)
  {
    if (entry.On && (!entry.Name || !*entry.Name))
    {
      vtkErrorMacro(<< entry.Property << " is not set");
      return false;
    }
    key.AddParameterText(entry.On ? entry.Name : nullptr);
  }
  key.AddParameter(this->ComputeCellFeatures);
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegPoseFeature::PrepareRest(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest)
{
  vtkInternals& in = *this->Internals;
  AnimSegCache::InputKey& key = in.WantedKey;
  key.Add(rest->GetPoints()).Add(poses[0]->GetPolys()->GetConnectivityArray());
  key.AddParameter(poses[0]->GetNumberOfPoints());
  if (key == in.RestKey)
  {
    return true;
  }
  // Everything cached was computed against another rest pose, mesh or selection.
  in.Cache.clear();
  in.RestKey.Clear();
  in.Topology = AnimSegMeshTopology::Of(poses[0]);
  const animseg::Status status =
    in.Rest.Build(vtkAnimSegEigen::ToPoints(rest->GetPoints()), in.Topology->GetTriangles());
  if (!status)
  {
    vtkErrorMacro(<< status.Message());
    return false;
  }
  in.RestKey = key;
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegPoseFeature::ComputePoses(
  const std::vector<vtkPolyData*>& poses, const std::vector<int>& todo)
{
  PoseCache& next = this->Internals->Next;
  const animseg::PoseFeatureRest& restPart = this->Internals->Rest;
  animseg::PoseFeatureSelection selection;
  selection.RotationAngle = this->ComputeRotationAngle;
  selection.RotationVector = this->ComputeRotationVector;
  selection.Stretch = this->ComputeStretch;
  selection.Displacement = this->ComputeDisplacement;
  selection.PerTriangle = this->ComputeCellFeatures;
  const FeatureArrays arrays = { this->ComputeRotationAngle, this->ComputeRotationVector,
    this->ComputeStretch, this->ComputeDisplacement, this->ComputeCellFeatures,
    this->RotationAngleArrayName, this->RotationVectorArrayName, this->StretchArrayName,
    this->DisplacementArrayName };
  const int threads = this->GetResolvedNumberOfThreads();
  const int jobs = static_cast<int>(todo.size());
  std::vector<PoseArrays*> entries(todo.size());
  for (int j = 0; j < jobs; ++j)
  {
    entries[j] = &next[poses[static_cast<size_t>(todo[j])]->GetPoints()];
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
      statuses[j] = animseg::ComputePoseFeatures(restPart, points, selection, values, inner);
      if (statuses[j])
      {
        arrays.Make(pose, values, *entries[j]);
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
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseFeature::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkMultiBlockDataSet* output)
{
  this->NumberOfPosesComputed = 0;
  if (!this->CheckSelection() || !this->PrepareRest(poses, rest))
  {
    return 0;
  }
  // Only the poses whose points are new or modified are computed.
  vtkInternals& in = *this->Internals;
  const std::vector<int> todo = in.TakeCachedPoses(poses);
  if (!this->ComputePoses(poses, todo))
  {
    in.Next.clear();
    return 0;
  }
  this->NumberOfPosesComputed = static_cast<int>(todo.size());

  const std::vector<vtkPolyData*> leaves = vtkAnimSegPoseSeries::CollectPoses(output);
  for (size_t p = 0; p < poses.size(); ++p)
  {
    const PoseArrays& entry = in.Next[poses[p]->GetPoints()];
    for (const auto& array : entry.PointArrays)
    {
      leaves[p]->GetPointData()->AddArray(array);
    }
    for (const auto& array : entry.CellArrays)
    {
      leaves[p]->GetCellData()->AddArray(array);
    }
  }
  in.Cache.swap(in.Next);
  in.Next.clear();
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
