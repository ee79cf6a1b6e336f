#include "vtkAnimSegCleaning.h"

#include "AnimSegLabelArrays.h"
#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "animseg/MeshTopology.h"
#include "animseg/P2PCleaning.h"
#include "animseg/SegmentGraph.h"

#include <cmath>
#include <cstring>
#include <sstream>

vtkStandardNewMacro(vtkAnimSegCleaning);

struct vtkAnimSegCleaning::vtkInternals
{
  animseg::SegmentGraph Graph;
  bool Valid = false;
  std::vector<animseg::CriticalValue> Critical; // complete breakpoint list of Graph, once computed
  // Cache keys: every array the graph was built from, the area pose's points, the connectivity.
  std::vector<AnimSegLabelArrays::ArrayKey> ClusterKeys;
  std::vector<AnimSegLabelArrays::ArrayKey> SegmentKeys;
  AnimSegLabelArrays::ArrayKey AreaPoints;
  vtkSmartPointer<vtkCellArray> Cells;
  vtkMTimeType CellsTime = 0;
  std::string ClusterName, SegmentName;
};

//------------------------------------------------------------------------------
vtkAnimSegCleaning::vtkAnimSegCleaning()
  : Internals(new vtkInternals)
{
  this->UseRestPosePort();
  this->SetClusterArrayName("PoseClusterId");
  this->SetSegmentArrayName("SegmentId");
  this->CriticalH->SetName("CriticalH");
  this->CriticalH->SetNumberOfComponents(2);
  this->CriticalH->SetComponentName(0, "h");
  this->CriticalH->SetComponentName(1, "NumberOfSegments");
}

//------------------------------------------------------------------------------
vtkAnimSegCleaning::~vtkAnimSegCleaning()
{
  this->SetClusterArrayName(nullptr);
  this->SetSegmentArrayName(nullptr);
}

//------------------------------------------------------------------------------
bool vtkAnimSegCleaning::PrepareGraph(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest)
{
  vtkInternals& in = *this->Internals;
  const int k = static_cast<int>(poses.size());
  const int n = static_cast<int>(poses[0]->GetNumberOfPoints());
  std::string error;
  if (!this->SegmentArrayName || !*this->SegmentArrayName)
  {
    vtkErrorMacro(<< "SegmentArrayName is not set");
    return false;
  }
  std::vector<vtkDataArray*> clusters(static_cast<size_t>(k)), segments(static_cast<size_t>(k));
  for (int p = 0; p < k; ++p)
  {
    vtkPolyData* pose = poses[static_cast<size_t>(p)];
    clusters[static_cast<size_t>(p)] =
      AnimSegLabelArrays::GetLabelArray(pose, p, this->ClusterArrayName, error);
    if (!clusters[static_cast<size_t>(p)])
    {
      vtkErrorMacro(<< error);
      return false;
    }
    segments[static_cast<size_t>(p)] =
      AnimSegLabelArrays::GetLabelArray(pose, p, this->SegmentArrayName, error);
    if (!segments[static_cast<size_t>(p)])
    {
      vtkErrorMacro(<< error << " (run vtkAnimSegOverSegmentation first)");
      return false;
    }
  }
  vtkPoints* areaPoints = rest ? rest->GetPoints() : nullptr;
  if (!areaPoints)
  {
    vtkErrorMacro(<< "the area pose has no points");
    return false;
  }
  vtkCellArray* cells = poses[0]->GetPolys();

  // Reuse the graph when nothing it depends on changed.
  bool same = in.Valid && static_cast<int>(in.ClusterKeys.size()) == k && in.Cells == cells &&
    in.CellsTime == cells->GetMTime() && in.AreaPoints.Matches(areaPoints->GetData()) &&
    in.ClusterName == this->ClusterArrayName && in.SegmentName == this->SegmentArrayName;
  for (int p = 0; same && p < k; ++p)
  {
    same = in.ClusterKeys[static_cast<size_t>(p)].Matches(clusters[static_cast<size_t>(p)]) &&
      in.SegmentKeys[static_cast<size_t>(p)].Matches(segments[static_cast<size_t>(p)]);
  }
  if (same)
  {
    return true;
  }
  in.Valid = false;
  in.Critical.clear();

  // One over-segmentation shared by all poses.
  animseg::Labels segmentation;
  if (!AnimSegLabelArrays::ToLabels(segments[0], poses[0], 0, this->SegmentArrayName, segmentation, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  for (int p = 1; p < k; ++p)
  {
    if (segments[static_cast<size_t>(p)] == segments[0])
    {
      continue;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (segments[static_cast<size_t>(p)]->GetComponent(i, 0) != segmentation[i])
      {
        vtkErrorMacro(<< vtkAnimSegPoseSeries::DescribePose(poses[static_cast<size_t>(p)], p)
                      << " carries a different '" << this->SegmentArrayName
                      << "' than pose 0 (at point " << i
                      << "): the cleaning needs one over-segmentation shared by all poses, not a "
                         "per-pose (Variable mode) segmentation");
        return false;
      }
    }
  }
  std::vector<animseg::Labels> labelings(static_cast<size_t>(k));
  for (int p = 0; p < k; ++p)
  {
    if (!AnimSegLabelArrays::ToLabels(clusters[static_cast<size_t>(p)], poses[static_cast<size_t>(p)], p,
          this->ClusterArrayName, labelings[static_cast<size_t>(p)], error))
    {
      vtkErrorMacro(<< error);
      return false;
    }
  }
  const animseg::Triangles triangles = vtkAnimSegEigen::ToTriangles(poses[0]);
  const animseg::Points points = vtkAnimSegEigen::ToPoints(areaPoints);
  for (Eigen::Index i = 0; i < points.size(); ++i)
  {
    if (!std::isfinite(points.data()[i]))
    {
      vtkErrorMacro(<< "the area pose has a non-finite coordinate at point " << i / 3);
      return false;
    }
  }
  const Eigen::VectorXd areas = animseg::VertexAreas(points, triangles);
  const animseg::VertexAdjacency adjacency = animseg::BuildVertexAdjacency(n, triangles);
  animseg::Status s = animseg::BuildSegmentGraph(
    adjacency, labelings, segmentation, areas, in.Graph, this->GetResolvedNumberOfThreads());
  if (!s)
  {
    vtkErrorMacro(<< s.Message());
    return false;
  }
  in.ClusterKeys.assign(static_cast<size_t>(k), AnimSegLabelArrays::ArrayKey());
  in.SegmentKeys.assign(static_cast<size_t>(k), AnimSegLabelArrays::ArrayKey());
  for (int p = 0; p < k; ++p)
  {
    in.ClusterKeys[static_cast<size_t>(p)].Set(clusters[static_cast<size_t>(p)]);
    in.SegmentKeys[static_cast<size_t>(p)].Set(segments[static_cast<size_t>(p)]);
  }
  in.AreaPoints.Set(areaPoints->GetData());
  in.Cells = cells;
  in.CellsTime = cells->GetMTime();
  in.ClusterName = this->ClusterArrayName;
  in.SegmentName = this->SegmentArrayName;
  in.Valid = true;
  return true;
}

//------------------------------------------------------------------------------
int vtkAnimSegCleaning::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkMultiBlockDataSet* output)
{
  if (!this->PrepareGraph(poses, rest))
  {
    return 0;
  }
  const animseg::SegmentGraph& graph = this->Internals->Graph;
  this->NumberOfInputSegments = graph.NumberOfSegments;
  animseg::CleaningResult result;
  animseg::TargetSolution solution;
  animseg::Status s = animseg::CleanToTarget(graph, this->TargetNumberOfSegments, this->H, result,
    solution, &this->Internals->Critical, this->GetResolvedNumberOfThreads());
  if (!s)
  {
    vtkErrorMacro(<< s.Message());
    return 0;
  }
  const double h = solution.H;
  this->TargetReached = solution.Exact ? 1 : 0;
  if (!solution.Exact)
  {
    vtkWarningMacro(<< "no value of h gives exactly " << this->TargetNumberOfSegments
                    << " segments (the over-segmentation has " << graph.NumberOfSegments
                    << "); using the nearest reachable count, " << solution.Reached
                    << " segments at h = " << solution.H);
  }
  this->ReachedSegments = result.NumberOfSegments;
  this->UsedH = h;

  auto array = vtkAnimSegEigen::ToIntArray(result.VertexLabels, this->SegmentArrayName);
  for (vtkPolyData* leaf : vtkAnimSegPoseSeries::CollectPoses(output))
  {
    leaf->GetPointData()->RemoveArray(this->SegmentArrayName);
    leaf->GetPointData()->AddArray(array);
  }
  vtkNew<vtkIntArray> reached;
  reached->SetName("ReachedSegments");
  reached->InsertNextValue(this->ReachedSegments);
  vtkNew<vtkDoubleArray> usedH;
  usedH->SetName("UsedH");
  usedH->InsertNextValue(this->UsedH);
  vtkNew<vtkIntArray> count;
  count->SetName("NumberOfSegments");
  count->InsertNextValue(this->ReachedSegments);
  output->GetFieldData()->RemoveArray("NumberOfSegments");
  output->GetFieldData()->AddArray(count);
  output->GetFieldData()->AddArray(reached);
  output->GetFieldData()->AddArray(usedH);
  return 1;
}

//------------------------------------------------------------------------------
vtkDoubleArray* vtkAnimSegCleaning::ComputeCriticalH()
{
  this->CriticalH->SetNumberOfTuples(0);
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    vtkErrorMacro(<< "ComputeCriticalH needs an input on port 0");
    return nullptr;
  }
  vtkAlgorithm* producer = this->GetInputAlgorithm(0, 0);
  producer->Update(this->GetInputConnection(0, 0)->GetIndex());
  vtkDataObject* input = this->GetInputDataObject(0, 0);
  vtkPolyData* rest = nullptr;
  if (this->GetNumberOfInputConnections(1) > 0)
  {
    this->GetInputAlgorithm(1, 0)->Update(this->GetInputConnection(1, 0)->GetIndex());
    rest = vtkPolyData::SafeDownCast(this->GetInputDataObject(1, 0));
    if (!rest)
    {
      vtkErrorMacro(<< "the rest pose on input port 1 is not a vtkPolyData");
      return nullptr;
    }
  }
  const std::string fault = vtkAnimSegPoseSeries::Validate(input, rest, 1, false);
  if (!fault.empty())
  {
    vtkErrorMacro(<< fault);
    return nullptr;
  }
  std::vector<vtkPolyData*> poses = vtkAnimSegPoseSeries::CollectPoses(input);
  if (!rest)
  {
    if (this->RestPoseIndex >= static_cast<int>(poses.size()))
    {
      vtkErrorMacro(<< "RestPoseIndex " << this->RestPoseIndex << " is out of range: the series has "
                    << poses.size() << " poses");
      return nullptr;
    }
    rest = poses[static_cast<size_t>(this->RestPoseIndex)];
  }
  if (!this->PrepareGraph(poses, rest))
  {
    return nullptr;
  }
  std::vector<animseg::CriticalValue>& values = this->Internals->Critical;
  if (values.empty())
  {
    animseg::Status s = animseg::ComputeCriticalH(
      this->Internals->Graph, values, nullptr, 0, nullptr, this->GetResolvedNumberOfThreads());
    if (!s)
    {
      values.clear();
      vtkErrorMacro(<< s.Message());
      return nullptr;
    }
  }
  for (const animseg::CriticalValue& v : values)
  {
    const double tuple[2] = { v.H, static_cast<double>(v.Count) };
    this->CriticalH->InsertNextTuple(tuple);
  }
  return this->CriticalH;
}

//------------------------------------------------------------------------------
void vtkAnimSegCleaning::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "H: " << this->H << "\n";
  os << indent << "TargetNumberOfSegments: " << this->TargetNumberOfSegments << "\n";
  os << indent << "ClusterArrayName: " << (this->ClusterArrayName ? this->ClusterArrayName : "(none)")
     << "\n";
  os << indent << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "(none)")
     << "\n";
  os << indent << "ReachedSegments: " << this->ReachedSegments << "\n";
  os << indent << "UsedH: " << this->UsedH << "\n";
  os << indent << "TargetReached: " << this->TargetReached << "\n";
}
