#include "vtkAnimSegOverSegmentation.h"

#include "AnimSegLabelArrays.h"
#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "animseg/MeshTopology.h"
#include "animseg/OverSegmentation.h"

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkAnimSegOverSegmentation);

struct vtkAnimSegOverSegmentation::vtkInternals
{
  // Real-time state.
  animseg::OverSegmentationBuilder Builder;
  bool HasBuilder = false;
  vtkSmartPointer<vtkCellArray> Cells; // the connectivity the builder was made for
  vtkMTimeType CellsTime = 0;
  vtkIdType NumberOfPoints = -1;
  std::vector<AnimSegLabelArrays::ArrayKey> Keys; // one per pose in the builder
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
int vtkAnimSegOverSegmentation::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData*, vtkMultiBlockDataSet* output)
{
  if (!this->SegmentArrayName || !*this->SegmentArrayName)
  {
    vtkErrorMacro(<< "SegmentArrayName is not set");
    return 0;
  }
  const int k = static_cast<int>(poses.size());
  const int n = static_cast<int>(poses[0]->GetNumberOfPoints());
  const int threads = this->GetResolvedNumberOfThreads();
  std::string error;

  // Cluster arrays (checked before anything is computed).
  std::vector<vtkDataArray*> arrays(static_cast<size_t>(k));
  for (int p = 0; p < k; ++p)
  {
    arrays[static_cast<size_t>(p)] =
      AnimSegLabelArrays::GetLabelArray(poses[static_cast<size_t>(p)], p, this->ClusterArrayName, error);
    if (!arrays[static_cast<size_t>(p)])
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }
  auto readLabels = [&](int p, animseg::Labels& labels) {
    if (!AnimSegLabelArrays::ToLabels(arrays[static_cast<size_t>(p)], poses[static_cast<size_t>(p)], p,
          this->ClusterArrayName, labels, error))
    {
      vtkErrorMacro(<< error);
      this->Internals->HasBuilder = false; // never keep a half-updated real-time state
      return false;
    }
    return true;
  };

  vtkCellArray* cells = poses[0]->GetPolys();
  vtkInternals& in = *this->Internals;
  this->NumberOfPoseUpdates = 0;
  vtkNew<vtkIntArray> count;
  count->SetName("NumberOfSegments");

  if (this->Mode == REAL_TIME)
  {
    const bool sameMesh = in.HasBuilder && in.Cells == cells && cells->GetMTime() == in.CellsTime &&
      in.NumberOfPoints == n;
    if (!sameMesh)
    {
      const animseg::Triangles triangles = vtkAnimSegEigen::ToTriangles(poses[0]);
      in.Builder.Initialize(animseg::BuildVertexAdjacency(n, triangles));
      in.Keys.clear();
      in.HasBuilder = true;
      in.Cells = cells;
      in.CellsTime = cells->GetMTime();
      in.NumberOfPoints = n;
    }
    animseg::Labels labels;
    const int common = std::min(k, in.Builder.NumberOfPoses());
    for (int p = 0; p < common; ++p)
    {
      if (in.Keys[static_cast<size_t>(p)].Matches(arrays[static_cast<size_t>(p)]))
      {
        continue;
      }
      if (!readLabels(p, labels))
      {
        return 0;
      }
      in.Keys[static_cast<size_t>(p)].Set(arrays[static_cast<size_t>(p)]);
      const animseg::Labels& old = in.Builder.PoseLabels(p);
      if (std::memcmp(old.data(), labels.data(), sizeof(int) * static_cast<size_t>(n)) == 0)
      {
        continue; // a new array with the same labels
      }
      animseg::Status s = in.Builder.ReplacePose(p, labels, threads);
      if (!s)
      {
        vtkErrorMacro(<< s.Message());
        return 0;
      }
      ++this->NumberOfPoseUpdates;
    }
    while (in.Builder.NumberOfPoses() > k)
    {
      in.Builder.RemovePose(in.Builder.NumberOfPoses() - 1, threads);
      in.Keys.pop_back();
      ++this->NumberOfPoseUpdates;
    }
    for (int p = in.Builder.NumberOfPoses(); p < k; ++p)
    {
      if (!readLabels(p, labels))
      {
        return 0;
      }
      animseg::Status s = in.Builder.AddPose(labels, threads);
      if (!s)
      {
        vtkErrorMacro(<< s.Message());
        return 0;
      }
      in.Keys.emplace_back();
      in.Keys.back().Set(arrays[static_cast<size_t>(p)]);
      ++this->NumberOfPoseUpdates;
      this->UpdateProgress(static_cast<double>(p + 1) / k);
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

  // Offline and variable modes: read every pose's labels.
  in.HasBuilder = false; // a later real-time execution starts afresh
  in.Keys.clear();
  std::vector<animseg::Labels> labelings(static_cast<size_t>(k));
  for (int p = 0; p < k; ++p)
  {
    if (!readLabels(p, labelings[static_cast<size_t>(p)]))
    {
      return 0;
    }
  }
  const animseg::Triangles triangles = vtkAnimSegEigen::ToTriangles(poses[0]);
  const animseg::VertexAdjacency adjacency = animseg::BuildVertexAdjacency(n, triangles);
  std::vector<vtkPolyData*> leaves = vtkAnimSegPoseSeries::CollectPoses(output);
  if (this->Mode == OFFLINE)
  {
    animseg::Labels segments;
    animseg::Status s =
      animseg::ComputeOverSegmentation(adjacency, labelings, segments, this->NumberOfSegments, threads);
    if (!s)
    {
      vtkErrorMacro(<< s.Message());
      return 0;
    }
    auto array = vtkAnimSegEigen::ToIntArray(segments, this->SegmentArrayName);
    for (vtkPolyData* leaf : leaves)
    {
      leaf->GetPointData()->AddArray(array);
    }
    count->InsertNextValue(this->NumberOfSegments);
  }
  else
  {
    std::vector<animseg::Labels> segments;
    std::vector<int> counts;
    animseg::Status s =
      animseg::ComputeVariableSegmentation(adjacency, labelings, segments, counts, threads);
    if (!s)
    {
      vtkErrorMacro(<< s.Message());
      return 0;
    }
    for (int p = 0; p < k; ++p)
    {
      leaves[static_cast<size_t>(p)]->GetPointData()->AddArray(
        vtkAnimSegEigen::ToIntArray(segments[static_cast<size_t>(p)], this->SegmentArrayName));
      vtkNew<vtkIntArray> poseCount;
      poseCount->SetName("NumberOfSegments");
      poseCount->InsertNextValue(counts[static_cast<size_t>(p)]);
      leaves[static_cast<size_t>(p)]->GetFieldData()->AddArray(poseCount);
      count->InsertNextValue(counts[static_cast<size_t>(p)]);
    }
    this->NumberOfSegments = counts[0];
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
