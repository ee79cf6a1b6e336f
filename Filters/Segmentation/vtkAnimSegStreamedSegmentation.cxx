#include "vtkAnimSegStreamedSegmentation.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegMotionMerge.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegPoseStreaming.h"
#include "vtkAnimSegSegmentation.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTrivialProducer.h"

#include "animseg/MeshTopology.h"
#include "animseg/P2PCleaning.h"
#include "animseg/RealTimeSegmentation.h"
#include "animseg/SegmentGraph.h"
#include "animseg/Threads.h"

#include <chrono>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkAnimSegStreamedSegmentation);

namespace
{
double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void AddFieldValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fd->RemoveArray(name);
  fd->AddArray(array);
}
} // namespace

struct vtkAnimSegStreamedSegmentation::vtkInternals
{
  std::vector<double> Times;  ///< the input's poses
  int NextPose = 0;           ///< the pose the next update requests (0: no loop under way)
  int Threads = 1;
  animseg::RealTimeSegmentation Stream;
  // Poses read but not yet added (up to Threads of them), with their descriptions for errors.
  animseg::PoseList Waiting;
  std::vector<std::string> WaitingNames;
  // Default method: the poses as read (points and field data shared), for the motion merge.
  std::vector<vtkSmartPointer<vtkPolyData>> Kept;
};

//------------------------------------------------------------------------------
vtkAnimSegStreamedSegmentation::vtkAnimSegStreamedSegmentation()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkAnimSegStreamedSegmentation::~vtkAnimSegStreamedSegmentation() = default;

//------------------------------------------------------------------------------
int vtkAnimSegStreamedSegmentation::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(),
    port == 0 ? "vtkMultiBlockDataSet" : "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegStreamedSegmentation::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Internals->Times =
    vtkAnimSegPoseStreaming::GetPoseTimes(inputVector[0]->GetInformationObject(0));
  // The output (the rest pose with its segments) is not temporal.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  return 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegStreamedSegmentation::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  const vtkInternals& in = *this->Internals;
  if (!in.Times.empty())
  {
    vtkAnimSegPoseStreaming::RequestPose(
      inputVector[0]->GetInformationObject(0), in.Times[static_cast<size_t>(in.NextPose)]);
  }
  vtkAnimSegPoseStreaming::RequestWholeSeries(inputVector[1]->GetInformationObject(0));
  return 1;
}

//------------------------------------------------------------------------------
bool vtkAnimSegStreamedSegmentation::Begin(vtkPolyData* rest)
{
  vtkInternals& in = *this->Internals;
  const bool faithful = this->Method == vtkAnimSegSegmentation::FAITHFUL;
  animseg::PoseClusteringParameters parameters;
  parameters.Method = this->ClusteringMethod == 1 ? animseg::PoseClusteringMethod::RegionGrowing
                                                  : animseg::PoseClusteringMethod::TopDown;
  parameters.NumberOfClusters = this->NumberOfClusters > 0
    ? this->NumberOfClusters
    : vtkAnimSegSegmentation::DefaultNumberOfClusters(this->Method);
  if (!faithful && this->NumberOfSegments < 1)
  {
    vtkErrorMacro(<< "the Default method needs NumberOfSegments >= 1");
    return false;
  }
  if (!rest || rest->GetNumberOfPoints() == 0 || rest->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro(<< "the rest pose (input port 1) is missing or has no triangles");
    return false;
  }
  animseg::Status status = in.Stream.Initialize(vtkAnimSegEigen::ToPoints(rest->GetPoints()),
    vtkAnimSegEigen::ToTriangles(rest),
    faithful ? animseg::RealTimeFeature::RotationAngle : animseg::RealTimeFeature::RotationVector,
    parameters);
  if (!status)
  {
    vtkErrorMacro(<< "rest pose: " << status.Message());
    return false;
  }
  in.Threads = animseg::ResolveThreadCount(this->NumberOfThreads);
  in.Waiting.clear();
  in.WaitingNames.clear();
  in.Kept.clear();
  this->NumberOfPosesDone = 0;
  this->PoseStageSeconds = 0.0;
  this->FinalStageSeconds = 0.0;
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegStreamedSegmentation::FlushPoses()
{
  vtkInternals& in = *this->Internals;
  if (in.Waiting.empty())
  {
    return true;
  }
  const auto start = std::chrono::steady_clock::now();
  const int first = in.Stream.NumberOfPoses();
  animseg::Status status = in.Stream.AddPoses(in.Waiting, in.Threads);
  this->PoseStageSeconds += SecondsSince(start);
  if (!status)
  {
    vtkErrorMacro(<< "the poses from " << first << " on (" << in.WaitingNames.front()
                  << "...): " << status.Message());
    return false;
  }
  in.Waiting.clear();
  in.WaitingNames.clear();
  this->NumberOfPosesDone = in.Stream.NumberOfPoses();
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegStreamedSegmentation::Finish(vtkPolyData* rest, vtkPolyData* output)
{
  vtkInternals& in = *this->Internals;
  const auto start = std::chrono::steady_clock::now();
  const animseg::Labels& segments = in.Stream.Segments();
  this->NumberOfOverSegments = in.Stream.NumberOfSegments();
  vtkSmartPointer<vtkIntArray> segmentIds;
  if (this->Method == vtkAnimSegSegmentation::FAITHFUL)
  {
    const animseg::Points restPoints = vtkAnimSegEigen::ToPoints(rest->GetPoints());
    const animseg::Triangles triangles = vtkAnimSegEigen::ToTriangles(rest);
    const animseg::VertexAdjacency adjacency =
      animseg::BuildVertexAdjacency(static_cast<int>(restPoints.rows()), triangles);
    animseg::SegmentGraph graph;
    animseg::Status status = animseg::BuildSegmentGraph(adjacency, in.Stream.AllPoseClusters(),
      segments, animseg::VertexAreas(restPoints, triangles), graph, in.Threads);
    animseg::CleaningResult result;
    animseg::TargetSolution solution;
    if (status)
    {
      status = animseg::CleanToTarget(
        graph, this->NumberOfSegments, this->H, result, solution, nullptr, in.Threads);
    }
    if (!status)
    {
      vtkErrorMacro(<< "cleaning: " << status.Message());
      return false;
    }
    if (!solution.Exact)
    {
      vtkWarningMacro(<< "no value of h gives exactly " << this->NumberOfSegments
                      << " segments (the over-segmentation has " << graph.NumberOfSegments
                      << "); using the nearest reachable count, " << solution.Reached
                      << " segments at h = " << solution.H);
    }
    this->UsedH = solution.H;
    this->ReachedSegments = result.NumberOfSegments;
    segmentIds = vtkAnimSegEigen::ToIntArray(result.VertexLabels, "SegmentId");
  }
  else
  {
    // The kept poses with the over-segmentation, through the Default method's merge stage.
    vtkNew<vtkMultiBlockDataSet> series;
    series->SetNumberOfBlocks(static_cast<unsigned int>(in.Kept.size()));
    auto overSegments = vtkAnimSegEigen::ToIntArray(segments, "SegmentId");
    for (size_t i = 0; i < in.Kept.size(); ++i)
    {
      in.Kept[i]->GetPointData()->AddArray(overSegments);
      series->SetBlock(static_cast<unsigned int>(i), in.Kept[i]);
    }
    vtkNew<vtkTrivialProducer> poses, restProducer;
    poses->SetOutput(series);
    restProducer->SetOutput(rest);
    vtkNew<vtkAnimSegMotionMerge> merge;
    merge->SetInputConnection(0, poses->GetOutputPort());
    merge->SetRestPoseConnection(restProducer->GetOutputPort());
    vtkAnimSegSegmentation::ConfigureDefaultMotionMerge(
      merge, this->NumberOfSegments, this->NumberOfRefinementIterations, true, in.Threads);
    merge->Update();
    vtkPolyData* merged = vtkAnimSegPoseSeries::GetPose(merge->GetOutputDataObject(0), 0);
    vtkDataArray* labels = merged ? merged->GetPointData()->GetArray("SegmentId") : nullptr;
    in.Kept.clear();
    if (!labels)
    {
      vtkErrorMacro(<< "the motion merge failed (see its error above)");
      return false;
    }
    segmentIds = vtkIntArray::SafeDownCast(labels);
    this->UsedH = -1.0;
    this->ReachedSegments = this->NumberOfSegments;
  }
  output->ShallowCopy(rest);
  output->GetPointData()->RemoveArray("SegmentId");
  output->GetPointData()->AddArray(segmentIds);
  vtkFieldData* fd = output->GetFieldData();
  AddFieldValue(fd, "NumberOfSegments", this->ReachedSegments);
  AddFieldValue(fd, "NumberOfOverSegments", this->NumberOfOverSegments);
  AddFieldValue(fd, "NumberOfPoses", this->NumberOfPosesDone);
  if (this->UsedH >= 0.0)
  {
    AddFieldValue(fd, "UsedH", this->UsedH);
  }
  this->FinalStageSeconds = SecondsSince(start);
  return true;
}

//------------------------------------------------------------------------------
void vtkAnimSegStreamedSegmentation::EndLoop(vtkInformation* request)
{
  vtkInternals& in = *this->Internals;
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  in.NextPose = 0;
  in.Waiting.clear();
  in.WaitingNames.clear();
  in.Kept.clear();
}

//------------------------------------------------------------------------------
int vtkAnimSegStreamedSegmentation::RequestData(vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInternals& in = *this->Internals;
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* rest = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (in.Times.empty())
  {
    vtkErrorMacro(<< "the input does not stream its poses (no time steps): turn StreamPoses on "
                     "in the reader or source");
    return 0;
  }
  const int count = static_cast<int>(in.Times.size());
  if (in.NextPose == 0 && !this->Begin(rest))
  {
    this->EndLoop(request);
    return 0;
  }

  // The pose of this update: one pose, of the rest pose's mesh.
  const int index = in.NextPose;
  if (vtkAnimSegPoseSeries::GetNumberOfPoses(input) != 1)
  {
    vtkErrorMacro(<< "pose " << index << ": the input gave "
                  << vtkAnimSegPoseSeries::GetNumberOfPoses(input)
                  << " poses for one requested time (is it a streaming producer?)");
    this->EndLoop(request);
    return 0;
  }
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(input, 0);
  const std::string fault = vtkAnimSegPoseSeries::Validate(input, rest, 1, false);
  if (!fault.empty())
  {
    vtkErrorMacro(<< "pose " << index << " of " << count << ": " << fault);
    this->EndLoop(request);
    return 0;
  }
  in.Waiting.push_back(vtkAnimSegEigen::ToPoints(pose->GetPoints()));
  in.WaitingNames.push_back(vtkAnimSegPoseSeries::DescribePose(pose, index));
  if (this->Method != vtkAnimSegSegmentation::FAITHFUL)
  {
    vtkNew<vtkPolyData> kept;
    kept->ShallowCopy(pose);
    kept->GetPointData()->Initialize();
    in.Kept.push_back(kept.GetPointer());
  }
  const bool last = index + 1 == count;
  if ((static_cast<int>(in.Waiting.size()) >= in.Threads || last) && !this->FlushPoses())
  {
    this->EndLoop(request);
    return 0;
  }
  this->UpdateProgress(static_cast<double>(index + 1) / static_cast<double>(count + 1));
  if (!last)
  {
    in.NextPose = index + 1;
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  const bool finished = this->Finish(rest, output);
  this->EndLoop(request);
  this->UpdateProgress(1.0);
  return finished ? 1 : 0;
}

//------------------------------------------------------------------------------
void vtkAnimSegStreamedSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << (this->Method == 1 ? "Faithful" : "Default") << "\n";
  os << indent << "NumberOfClusters: " << this->NumberOfClusters << "\n";
  os << indent << "ClusteringMethod: " << this->ClusteringMethod << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "H: " << this->H << "\n";
  os << indent << "NumberOfRefinementIterations: " << this->NumberOfRefinementIterations << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
