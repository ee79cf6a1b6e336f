#include "vtkAnimSegCleaning.h"

#include "AnimSegInputKey.h"
#include "AnimSegLabelArrays.h"
#include "AnimSegMeshTopology.h"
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
  std::vector<animseg::CriticalValue> Critical; // complete breakpoint list of Graph, once computed
  // What Graph was built from (empty: no valid graph): the connectivity, the area pose's points,
  // every pose's cluster and segment arrays, the array names.
  AnimSegCache::InputKey GraphKey;
  AnimSegMeshTopology::Pointer Mesh;
  // This execution's label arrays, one per pose, and the shared over-segmentation read.
  std::vector<vtkDataArray*> Clusters, Segments;
  animseg::Labels Segmentation;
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
bool vtkAnimSegCleaning::CollectLabelArrays(const std::vector<vtkPolyData*>& poses)
{
  vtkInternals& in = *this->Internals;
  const size_t k = poses.size();
  in.Clusters.assign(k, nullptr);
  in.Segments.assign(k, nullptr);
  std::string error;
  for (int p = 0; p < static_cast<int>(k); ++p)
  {
    vtkPolyData* pose = poses[static_cast<size_t>(p)];
    in.Clusters[static_cast<size_t>(p)] =
      AnimSegLabelArrays::GetLabelArray(pose, p, this->ClusterArrayName, error);
    if (!in.Clusters[static_cast<size_t>(p)])
    {
      vtkErrorMacro(<< error);
      return false;
    }
    in.Segments[static_cast<size_t>(p)] =
      AnimSegLabelArrays::GetLabelArray(pose, p, this->SegmentArrayName, error);
    if (!in.Segments[static_cast<size_t>(p)])
    {
      vtkErrorMacro(<< error << " (run vtkAnimSegOverSegmentation first)");
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegCleaning::ReadSharedSegmentation(const std::vector<vtkPolyData*>& poses)
{
  vtkInternals& in = *this->Internals;
  const std::vector<vtkDataArray*>& segments = in.Segments;
  animseg::Labels& segmentation = in.Segmentation;
  std::string error;
  if (!AnimSegLabelArrays::ToLabels(segments[0], poses[0], 0, this->SegmentArrayName, segmentation, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  const vtkIdType n = poses[0]->GetNumberOfPoints();
  for (int p = 1; p < static_cast<int>(poses.size()); ++p)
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
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegCleaning::BuildGraph(const std::vector<vtkPolyData*>& poses, vtkPoints* areaPoints)
{
  vtkInternals& in = *this->Internals;
  if (!this->ReadSharedSegmentation(poses))
  {
    return false;
  }
  const int k = static_cast<int>(poses.size());
  std::vector<animseg::Labels> labelings(static_cast<size_t>(k));
  std::string error;
  for (int p = 0; p < k; ++p)
  {
    if (!AnimSegLabelArrays::ToLabels(in.Clusters[static_cast<size_t>(p)], poses[static_cast<size_t>(p)], p,
          this->ClusterArrayName, labelings[static_cast<size_t>(p)], error))
    {
      vtkErrorMacro(<< error);
      return false;
    }
  }
  in.Mesh = AnimSegMeshTopology::Of(poses[0]);
  const animseg::Points points = vtkAnimSegEigen::ToPoints(areaPoints);
  for (Eigen::Index i = 0; i < points.size(); ++i)
  {
    if (!std::isfinite(points.data()[i]))
    {
      vtkErrorMacro(<< "the area pose has a non-finite coordinate at point " << i / 3);
      return false;
    }
  }
  const Eigen::VectorXd areas = animseg::VertexAreas(points, in.Mesh->GetTriangles());
  animseg::Status s = animseg::BuildSegmentGraph(in.Mesh->GetAdjacency(), labelings,
    in.Segmentation, areas, in.Graph, this->GetResolvedNumberOfThreads());
  if (!s)
  {
    vtkErrorMacro(<< s.Message());
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegCleaning::PrepareGraph(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest)
{
  vtkInternals& in = *this->Internals;
  if (!this->SegmentArrayName || !*this->SegmentArrayName)
  {
    vtkErrorMacro(<< "SegmentArrayName is not set");
    return false;
  }
  if (!this->CollectLabelArrays(poses))
  {
    return false;
  }
  vtkPoints* areaPoints = rest ? rest->GetPoints() : nullptr;
  if (!areaPoints)
  {
    vtkErrorMacro(<< "the area pose has no points");
    return false;
  }

  // Reuse the graph when nothing it depends on changed.
  AnimSegCache::InputKey key;
  key.Add(poses[0]->GetPolys()).Add(areaPoints->GetData());
  for (size_t p = 0; p < poses.size(); ++p)
  {
    key.Add(in.Clusters[p]).Add(in.Segments[p]);
  }
  key.AddParameterText(this->ClusterArrayName).AddParameterText(this->SegmentArrayName);
  if (key == in.GraphKey)
  {
    return true;
  }
  in.GraphKey.Clear();
  in.Critical.clear();
  if (!this->BuildGraph(poses, areaPoints))
  {
    return false;
  }
  in.GraphKey = key;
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
