#include "vtkAnimSegOverSegmentation.h"

#include "AnimSegInputKey.h"
#include "AnimSegLabelArrays.h"
#include "AnimSegMeshTopology.h"
#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "animseg/MeshTopology.h"
#include "animseg/OverSegmentation.h"

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkAnimSegOverSegmentation);

namespace
{
vtkSmartPointer<vtkIntArray> NewCountArray()
{
  auto count = vtkSmartPointer<vtkIntArray>::New();
  count->SetName("NumberOfSegments");
  return count;
}
} // namespace

struct vtkAnimSegOverSegmentation::vtkInternals
{
  // Real-time state: the builder, what mesh it was made for (empty: none, or not to be trusted),
  // and the identity of each pose's cluster array in it.
  animseg::OverSegmentationBuilder Builder;
  AnimSegCache::InputKey BuilderMesh;
  std::vector<AnimSegCache::ArrayKey> Keys;
  AnimSegMeshTopology::Pointer Mesh; // the shared topology (held while the builder is)
  std::vector<vtkDataArray*> Arrays; // this execution's cluster arrays, one per pose
  animseg::Labels Labels;            // the labels ReadLabels read last
};

//------------------------------------------------------------------------------
vtkAnimSegOverSegmentation::vtkAnimSegOverSegmentation()
  : Internals(new vtkInternals)
{
  this->SetClusterArrayName("PoseClusterId");
  this->SetSegmentArrayName("SegmentId");
}

//------------------------------------------------------------------------------
vtkAnimSegOverSegmentation::~vtkAnimSegOverSegmentation()
{
  this->SetClusterArrayName(nullptr);
  this->SetSegmentArrayName(nullptr);
}

//------------------------------------------------------------------------------
bool vtkAnimSegOverSegmentation::CollectClusterArrays(const std::vector<vtkPolyData*>& poses)
{
  std::vector<vtkDataArray*>& arrays = this->Internals->Arrays;
  arrays.assign(poses.size(), nullptr);
  std::string error;
  for (int p = 0; p < static_cast<int>(poses.size()); ++p)
  {
    arrays[static_cast<size_t>(p)] =
      AnimSegLabelArrays::GetLabelArray(poses[static_cast<size_t>(p)], p, this->ClusterArrayName, error);
    if (!arrays[static_cast<size_t>(p)])
    {
      vtkErrorMacro(<< error);
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegOverSegmentation::ReadLabels(const std::vector<vtkPolyData*>& poses, int p)
{
  animseg::Labels& labels = this->Internals->Labels;
  std::string error;
  if (!AnimSegLabelArrays::ToLabels(this->Internals->Arrays[static_cast<size_t>(p)],
        poses[static_cast<size_t>(p)], p, this->ClusterArrayName, labels, error))
  {
    vtkErrorMacro(<< error);
    this->Internals->BuilderMesh.Clear(); // never keep a half-updated real-time state
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegOverSegmentation::ReplaceChangedPoses(const std::vector<vtkPolyData*>& poses)
{
  vtkInternals& in = *this->Internals;
  const int k = static_cast<int>(poses.size());
  const size_t bytes = sizeof(int) * static_cast<size_t>(poses[0]->GetNumberOfPoints());
  const int threads = this->GetResolvedNumberOfThreads();
  const animseg::Labels& labels = in.Labels;
  const int common = std::min(k, in.Builder.NumberOfPoses());
  for (int p = 0; p < common; ++p)
  {
    vtkDataArray* array = in.Arrays[static_cast<size_t>(p)];
    if (in.Keys[static_cast<size_t>(p)].Matches(array))
    {
      continue;
    }
    if (!this->ReadLabels(poses, p))
    {
      return false;
    }
    in.Keys[static_cast<size_t>(p)].Set(array);
    if (std::memcmp(in.Builder.PoseLabels(p).data(), labels.data(), bytes) == 0)
    {
      continue; // a new array with the same labels
    }
    animseg::Status s = in.Builder.ReplacePose(p, labels, threads);
    if (!s)
    {
      vtkErrorMacro(<< s.Message());
      return false;
    }
    ++this->NumberOfPoseUpdates;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegOverSegmentation::UpdateBuilder(const std::vector<vtkPolyData*>& poses)
{
  vtkInternals& in = *this->Internals;
  const int k = static_cast<int>(poses.size());
  const int threads = this->GetResolvedNumberOfThreads();
  AnimSegCache::InputKey mesh;
  mesh.Add(poses[0]->GetPolys()).AddParameter(poses[0]->GetNumberOfPoints());
  if (mesh != in.BuilderMesh)
  {
    in.Mesh = AnimSegMeshTopology::Of(poses[0]);
    in.Builder.Initialize(in.Mesh->GetAdjacency());
    in.Keys.clear();
    in.BuilderMesh = mesh;
  }
  if (!this->ReplaceChangedPoses(poses))
  {
    return false;
  }
  while (in.Builder.NumberOfPoses() > k)
  {
    in.Builder.RemovePose(in.Builder.NumberOfPoses() - 1, threads);
    in.Keys.pop_back();
    ++this->NumberOfPoseUpdates;
  }
  for (int p = in.Builder.NumberOfPoses(); p < k; ++p)
  {
    if (!this->ReadLabels(poses, p))
    {
      return false;
    }
    animseg::Status s = in.Builder.AddPose(in.Labels, threads);
    if (!s)
    {
      vtkErrorMacro(<< s.Message());
      return false;
    }
    in.Keys.emplace_back();
    in.Keys.back().Set(in.Arrays[static_cast<size_t>(p)]);
    ++this->NumberOfPoseUpdates;
    this->UpdateProgress(static_cast<double>(p + 1) / k);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegOverSegmentation::ExecuteAllPoses(
  const std::vector<vtkPolyData*>& poses, vtkMultiBlockDataSet* output, vtkIntArray* count)
{
  vtkInternals& in = *this->Internals;
  const int k = static_cast<int>(poses.size());
  const int threads = this->GetResolvedNumberOfThreads();
  std::vector<animseg::Labels> labelings(static_cast<size_t>(k));
  for (int p = 0; p < k; ++p)
  {
    if (!this->ReadLabels(poses, p))
    {
      return false;
    }
    labelings[static_cast<size_t>(p)].swap(in.Labels);
  }
  const AnimSegMeshTopology::Pointer mesh = AnimSegMeshTopology::Of(poses[0]);
  const animseg::VertexAdjacency& adjacency = mesh->GetAdjacency();
  std::vector<vtkPolyData*> leaves = vtkAnimSegPoseSeries::CollectPoses(output);
  if (this->Mode == OFFLINE)
  {
    animseg::Labels segments;
    animseg::Status s =
      animseg::ComputeOverSegmentation(adjacency, labelings, segments, this->NumberOfSegments, threads);
    if (!s)
    {
      vtkErrorMacro(<< s.Message());
      return false;
    }
    auto array = vtkAnimSegEigen::ToIntArray(segments, this->SegmentArrayName);
    for (vtkPolyData* leaf : leaves)
    {
      leaf->GetPointData()->AddArray(array);
    }
    count->InsertNextValue(this->NumberOfSegments);
    in.Mesh = mesh;
    return true;
  }
  std::vector<animseg::Labels> segments;
  std::vector<int> counts;
  animseg::Status s =
    animseg::ComputeVariableSegmentation(adjacency, labelings, segments, counts, threads);
  if (!s)
  {
    vtkErrorMacro(<< s.Message());
    return false;
  }
  for (int p = 0; p < k; ++p)
  {
    leaves[static_cast<size_t>(p)]->GetPointData()->AddArray(
      vtkAnimSegEigen::ToIntArray(segments[static_cast<size_t>(p)], this->SegmentArrayName));
    vtkSmartPointer<vtkIntArray> poseCount = NewCountArray();
    poseCount->InsertNextValue(counts[static_cast<size_t>(p)]);
    leaves[static_cast<size_t>(p)]->GetFieldData()->AddArray(poseCount);
    count->InsertNextValue(counts[static_cast<size_t>(p)]);
  }
  this->NumberOfSegments = counts[0];
  in.Mesh = mesh;
  return true;
}

//------------------------------------------------------------------------------
int vtkAnimSegOverSegmentation::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData*, vtkMultiBlockDataSet* output)
{
  if (!this->SegmentArrayName || !*this->SegmentArrayName)
  {
    vtkErrorMacro(<< "SegmentArrayName is not set");
    return 0;
  }
  // Cluster arrays (checked before anything is computed).
  if (!this->CollectClusterArrays(poses))
  {
    return 0;
  }
  vtkInternals& in = *this->Internals;
  this->NumberOfPoseUpdates = 0;
  vtkSmartPointer<vtkIntArray> count = NewCountArray();
  if (this->Mode == REAL_TIME)
  {
    if (!this->UpdateBuilder(poses))
    {
      return 0;
    }
    this->NumberOfSegments = in.Builder.NumberOfSegments();
    auto segments = vtkAnimSegEigen::ToIntArray(in.Builder.Segments(), this->SegmentArrayName);
    for (vtkPolyData* leaf : vtkAnimSegPoseSeries::CollectPoses(output))
    {
      leaf->GetPointData()->AddArray(segments);
    }
    count->InsertNextValue(this->NumberOfSegments);
    output->GetFieldData()->AddArray(count);
    return 1;
  }
  // Offline and variable modes: every pose's labels, every time.
  in.BuilderMesh.Clear(); // a later real-time execution starts afresh
  in.Keys.clear();
  if (!this->ExecuteAllPoses(poses, output, count))
  {
    return 0;
  }
  output->GetFieldData()->AddArray(count);
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegOverSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: "
     << (this->Mode == OFFLINE ? "Offline" : (this->Mode == REAL_TIME ? "RealTime" : "Variable"))
     << "\n";
  os << indent << "ClusterArrayName: " << (this->ClusterArrayName ? this->ClusterArrayName : "(none)")
     << "\n";
  os << indent << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "(none)")
     << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "NumberOfPoseUpdates: " << this->NumberOfPoseUpdates << "\n";
}
