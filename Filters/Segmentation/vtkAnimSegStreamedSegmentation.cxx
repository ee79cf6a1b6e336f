#include "vtkAnimSegStreamedSegmentation.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegPoseStreaming.h"
#include "vtkAnimSegPoseStreamingExecutive.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkCommunicator.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "animseg/MeshTopology.h"
#include "animseg/MethodSettings.h"
#include "animseg/MotionMerge.h"
#include "animseg/OverSegmentation.h"
#include "animseg/P2PCleaning.h"
#include "animseg/RealTimeSegmentation.h"
#include "animseg/SegmentGraph.h"

#include <algorithm>
#include <chrono>
#include <iterator>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <string>
#include <vector>

vtkStandardNewMacro(vtkAnimSegStreamedSegmentation);

namespace
{
double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Message tags between the processes of one execution (messages between two processes arrive in
/// the order they were sent, so one tag per kind is enough).
constexpr int OverSegmentationTag = 7301;
constexpr int PoseTag = 7302;

/// Passes over the poses: the per-pose stages; for Default also one statistics pass per merge
/// cost and the trajectories.
int PassesOf(const animseg::MethodStages& stages)
{
  return stages.Method == animseg::SegmentationMethod::Faithful
    ? 1
    : 2 + static_cast<int>(stages.MergeCosts.size());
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
  animseg::MethodStages Stages; ///< of this execution (resolved by Begin)
  vtkSmartPointer<vtkMultiProcessController> Controller;
  int Ranks = 1;              ///< processes sharing the poses
  int Rank = 0;               ///< this process
  std::vector<double> Times;  ///< the input's poses
  std::vector<int> OwnPoses;  ///< the poses this process reads (all of them with one process)
  int NextOwn = 0;            ///< index into OwnPoses of the next request (0: no loop under way)
  bool AwaitingPose = false;  ///< a pose was requested and RequestData has not run since
  int Threads = 1;
  animseg::RealTimeSegmentation Stream;
  // Poses read but not yet added (up to Threads of them), with their descriptions for errors.
  animseg::PoseList Waiting;
  std::vector<std::string> WaitingNames;
  // Default method: the trajectories of this process's poses for the motion merge, in the
  // points' own precision (float32 files stay float32); process 0 holds every pose (its own as
  // they are read, the others' after GatherPoses), another process its own ones in order.
  animseg::Trajectories Motion; ///< no frames until the trajectories pass's first pose
  // Default method: 0 the per-pose stages, then one pass per merge cost (the leaves'
  // statistics of that cost, then its tree), then the trajectories.
  int Pass = 0;
  std::chrono::steady_clock::time_point PassStart;
  animseg::MotionMergeLeaves Leaves;        ///< a statistics pass's (every process: its frames)
  std::vector<double> LeafBuffer;
  std::vector<animseg::MotionMergeTree> Trees; ///< built on process 0 after pass 1
  animseg::Points RestPoints; ///< the rest pose, converted once per execution
  animseg::Triangles Faces;
  // Faithful method with several processes: on process 0 after GatherPoses, every pose's labels.
  std::vector<animseg::Labels> GatheredClusters;
  animseg::Labels OverSegments; ///< of all poses (process 0 with several processes)
  animseg::Labels Result;       ///< the segmentation

  /// Forgets the state of a loop over the poses (the poses waiting, the statistics, the trees,
  /// the trajectories).
  void ResetLoop()
  {
    this->Waiting.clear();
    this->WaitingNames.clear();
    this->Motion = animseg::Trajectories();
    this->Pass = 0;
    this->Leaves = animseg::MotionMergeLeaves();
    this->Trees.clear();
  }

  /// The pose the next update requests (a process without poses reads pose 0 and ignores it).
  double RequestedTime() const
  {
    const size_t own = this->OwnPoses.empty() ? 0 : this->NextOwn;
    return this->Times[this->OwnPoses.empty() ? 0 : static_cast<size_t>(this->OwnPoses[own])];
  }
};

//------------------------------------------------------------------------------
vtkAnimSegStreamedSegmentation::vtkAnimSegStreamedSegmentation()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
  this->Internals->Controller = vtkMultiProcessController::GetGlobalController();
}

//------------------------------------------------------------------------------
vtkExecutive* vtkAnimSegStreamedSegmentation::CreateDefaultExecutive()
{
  // Ends the loop over the poses when the input fails (VTK 9.1 would repeat it forever).
  return vtkAnimSegPoseStreamingExecutive::New();
}

//------------------------------------------------------------------------------
void vtkAnimSegStreamedSegmentation::SetController(vtkMultiProcessController* controller)
{
  if (this->Internals->Controller != controller)
  {
    this->Internals->Controller = controller;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkMultiProcessController* vtkAnimSegStreamedSegmentation::GetController()
{
  return this->Internals->Controller;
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
int vtkAnimSegStreamedSegmentation::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkAnimSegStreamedSegmentation::GetOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(0));
}

//------------------------------------------------------------------------------
int vtkAnimSegStreamedSegmentation::ExecuteSeries(
  const std::vector<vtkPolyData*>&, vtkPolyData*, vtkMultiBlockDataSet*)
{
  vtkErrorMacro(<< "the streamed segmentation runs its passes in RequestData");
  return 0;
}

//------------------------------------------------------------------------------
std::string vtkAnimSegStreamedSegmentation::CheckSettings()
{
  return animseg::CheckStreamedMethodSettings(this->GetSettings()).Message();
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
  vtkInternals& in = *this->Internals;
  if (in.Times.empty())
  {
    return 1;
  }
  if (in.AwaitingPose && (in.NextOwn > 0 || in.Pass > 0))
  {
    // The last loop ended without its pose: its input failed (vtkAnimSegPoseStreamingExecutive
    // ended it and reported it). Start over.
    in.NextOwn = 0;
    in.ResetLoop();
  }
  in.AwaitingPose = true;
  if (in.NextOwn == 0)
  {
    // A new pass (or execution): this process's share of the poses, the same in every pass.
    vtkMultiProcessController* controller = in.Controller;
    in.Ranks = controller ? std::max(1, controller->GetNumberOfProcesses()) : 1;
    in.Rank = controller ? controller->GetLocalProcessId() : 0;
    in.OwnPoses.clear();
    for (int p = in.Rank; p < static_cast<int>(in.Times.size()); p += in.Ranks)
    {
      in.OwnPoses.push_back(p);
    }
  }
  vtkAnimSegPoseStreaming::RequestPose(inputVector[0]->GetInformationObject(0), in.RequestedTime());
  vtkAnimSegPoseStreaming::RequestWholeSeries(inputVector[1]->GetInformationObject(0));
  return 1;
}

//------------------------------------------------------------------------------
bool vtkAnimSegStreamedSegmentation::Begin(vtkPolyData* rest)
{
  vtkInternals& in = *this->Internals;
  const animseg::MethodSettings settings = this->GetSettings();
  animseg::Status status = animseg::CheckStreamedMethodSettings(settings);
  if (status)
  {
    status = animseg::ResolveMethodSettings(settings, in.Stages);
  }
  if (!status)
  {
    vtkErrorMacro(<< status.Message());
    return false;
  }
  const bool faithful = in.Stages.Method == animseg::SegmentationMethod::Faithful;
  if (!rest || rest->GetNumberOfPoints() == 0 || rest->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro(<< "the rest pose (input port 1) is missing or has no triangles");
    return false;
  }
  in.RestPoints = vtkAnimSegEigen::ToPoints(rest->GetPoints());
  in.Faces = vtkAnimSegEigen::ToTriangles(rest);
  status = in.Stream.Initialize(in.RestPoints, in.Faces,
    animseg::StreamedFeature(in.Stages.Feature), in.Stages.Clustering);
  if (!status)
  {
    vtkErrorMacro(<< "rest pose: " << status.Message());
    return false;
  }
  // Only the p2p-cleaning reads each pose's clusters; the motion merge reads the trajectories.
  in.Stream.SetKeepPoseClusters(faithful);
  in.Threads = this->GetResolvedNumberOfThreads();
  in.ResetLoop();
  this->NumberOfPosesDone = 0;
  this->PoseStageSeconds = 0.0;
  this->LaterPassesSeconds = 0.0;
  this->FinalStageSeconds = 0.0;
  this->UsedNumberOfClusters = in.Stages.Clustering.NumberOfClusters;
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
  animseg::Status status = in.Stream.AddPoses(in.Waiting, in.Threads);
  this->PoseStageSeconds += SecondsSince(start);
  if (!status)
  {
    vtkErrorMacro(<< "the poses " << in.WaitingNames.front() << " .. " << in.WaitingNames.back()
                  << ": " << status.Message());
    return false;
  }
  in.Waiting.clear();
  in.WaitingNames.clear();
  this->NumberOfPosesDone = in.Stream.NumberOfPoses();
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegStreamedSegmentation::AgreeOnSuccess(bool succeeded)
{
  vtkInternals& in = *this->Internals;
  if (in.Ranks < 2)
  {
    return succeeded;
  }
  const int mine = succeeded ? 1 : 0;
  int all = 0;
  in.Controller->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
  return all == 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegStreamedSegmentation::ReduceOverSegmentation()
{
  vtkInternals& in = *this->Internals;
  vtkMultiProcessController* controller = in.Controller;
  in.OverSegments = in.Stream.Segments();
  const vtkIdType n = in.OverSegments.size();
  const animseg::VertexAdjacency& adjacency = in.Stream.Adjacency();
  // Binary tree: at distance d, process r (r mod 2d == d) sends to r - d, which combines.
  for (int distance = 1; distance < in.Ranks; distance *= 2)
  {
    if (in.Rank % (2 * distance) == distance)
    {
      controller->Send(in.OverSegments.data(), n, in.Rank - distance, OverSegmentationTag);
      return;
    }
    if (in.Rank % (2 * distance) == 0 && in.Rank + distance < in.Ranks)
    {
      animseg::Labels theirs(n);
      controller->Receive(theirs.data(), n, in.Rank + distance, OverSegmentationTag);
      animseg::Labels combined;
      int count = 0;
      animseg::CombineSegmentations(adjacency, in.OverSegments, theirs, combined, count, in.Threads);
      in.OverSegments.swap(combined);
    }
  }
}

//------------------------------------------------------------------------------
void vtkAnimSegStreamedSegmentation::GatherPoses(vtkPolyData* rest)
{
  vtkInternals& in = *this->Internals;
  vtkMultiProcessController* controller = in.Controller;
  const bool faithful = in.Stages.Method == animseg::SegmentationMethod::Faithful;
  const vtkIdType n = rest->GetNumberOfPoints();
  const int count = static_cast<int>(in.Times.size());
  in.GatheredClusters.clear();
  std::vector<float> single;
  std::vector<double> coordinates;
  for (int p = 0; p < count; ++p)
  {
    const int owner = p % in.Ranks;
    const int local = p / in.Ranks; // its index among the owner's poses
    if (in.Rank == 0 && faithful)
    {
      animseg::Labels labels(n);
      if (owner == 0)
      {
        labels = in.Stream.AllPoseClusters()[static_cast<size_t>(local)];
      }
      else
      {
        controller->Receive(labels.data(), n, owner, PoseTag);
      }
      in.GatheredClusters.push_back(std::move(labels));
    }
    else if (in.Rank == 0 && owner != 0)
    {
      // The coordinates in the owner's precision (exact for float and double files).
      int isSingle = 0;
      controller->Receive(&isSingle, 1, owner, PoseTag);
      if (isSingle)
      {
        single.resize(static_cast<size_t>(3 * n));
        controller->Receive(single.data(), 3 * n, owner, PoseTag);
        in.Motion.SetFrame(p, single.data(), n);
      }
      else
      {
        coordinates.resize(static_cast<size_t>(3 * n));
        controller->Receive(coordinates.data(), 3 * n, owner, PoseTag);
        in.Motion.SetFrame(p, coordinates.data(), n);
      }
    }
    else if (in.Rank == owner && in.Rank != 0)
    {
      if (faithful)
      {
        controller->Send(
          in.Stream.AllPoseClusters()[static_cast<size_t>(local)].data(), n, 0, PoseTag);
        continue;
      }
      int isSingle = in.Motion.GetPrecision() == animseg::Trajectories::Precision::Single;
      controller->Send(&isSingle, 1, 0, PoseTag);
      if (isSingle)
      {
        single.resize(static_cast<size_t>(3 * n));
        in.Motion.GetFrame(local, single.data());
        controller->Send(single.data(), 3 * n, 0, PoseTag);
      }
      else
      {
        coordinates.resize(static_cast<size_t>(3 * n));
        in.Motion.GetFrame(local, coordinates.data());
        controller->Send(coordinates.data(), 3 * n, 0, PoseTag);
      }
    }
  }
  if (in.Rank != 0)
  {
    in.Motion = animseg::Trajectories(); // sent: process 0 holds them now
  }
}

//------------------------------------------------------------------------------
namespace
{
/// Gives the freed heap back to the system. The leaves' statistics are many blocks (one per
/// over-segment) below glibc's mmap threshold, which free() keeps in the heap: without this,
/// the memory of a finished statistics pass stays resident under the next one.
void ReleaseFreedMemory()
{
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

/// Element-wise sum over the processes of `data`, on process 0 (in pieces, to bound the buffer).
void SumOnProcessZero(vtkMultiProcessController* controller, std::vector<double>& data)
{
  const size_t piece = 1 << 20;
  std::vector<double> sum(std::min(piece, data.size()));
  for (size_t start = 0; start < data.size(); start += piece)
  {
    const size_t length = std::min(piece, data.size() - start);
    controller->Reduce(data.data() + start, sum.data(), static_cast<vtkIdType>(length),
      vtkCommunicator::SUM_OP, 0);
    if (controller->GetLocalProcessId() == 0)
    {
      std::copy(sum.begin(), sum.begin() + length, data.begin() + start);
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
bool vtkAnimSegStreamedSegmentation::EndPass(vtkPolyData* rest)
{
  vtkInternals& in = *this->Internals;
  const bool parallel = in.Ranks > 1;
  const std::vector<animseg::MotionMergeCost>& costs = in.Stages.MergeCosts;
  animseg::Status status = animseg::Status::Ok();
  if (in.Pass == 0)
  {
    // The over-segmentation of all poses, on every process (the leaves of the next passes).
    if (parallel)
    {
      this->ReduceOverSegmentation();
      in.OverSegments.resize(rest->GetNumberOfPoints());
      in.Controller->Broadcast(in.OverSegments.data(), in.OverSegments.size(), 0);
    }
    else
    {
      in.OverSegments = in.Stream.Segments();
    }
    in.Stream = animseg::RealTimeSegmentation(); // the per-pose stages are done
  }
  else
  {
    // A statistics pass done: each process added its own frames; their sum is every frame
    // (exactly: a frame's entries are zero on the other processes). Then its tree, on process 0.
    this->LaterPassesSeconds += SecondsSince(in.PassStart);
    const auto start = std::chrono::steady_clock::now();
    animseg::MotionMergeLeaves& leaves = in.Leaves;
    if (parallel)
    {
      for (animseg::AffineFitStatistics& leaf : leaves.Affine)
      {
        SumOnProcessZero(in.Controller, leaf.FrameData());
      }
    }
    if (in.Rank == 0)
    {
      in.Trees.emplace_back();
      status = animseg::BuildMotionMergeTree(std::move(leaves), in.Faces,
        costs[static_cast<size_t>(in.Pass - 1)], in.Trees.back(), in.Threads);
    }
    leaves = animseg::MotionMergeLeaves();
    ReleaseFreedMemory();
    this->FinalStageSeconds += SecondsSince(start);
  }
  // The next statistics pass, for the next cost.
  const size_t next = static_cast<size_t>(in.Pass);
  if (status && next < costs.size())
  {
    status =
      in.Leaves.Begin(in.RestPoints, in.OverSegments, static_cast<int>(in.Times.size()));
  }
  if (!status)
  {
    vtkErrorMacro(<< "motion merge: " << status.Message());
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkAnimSegStreamedSegmentation::BroadcastResult()
{
  vtkInternals& in = *this->Internals;
  double counts[3] = { static_cast<double>(this->ReachedSegments),
    static_cast<double>(this->NumberOfOverSegments), this->UsedH };
  in.Controller->Broadcast(counts, 3, 0);
  this->ReachedSegments = static_cast<int>(counts[0]);
  this->NumberOfOverSegments = static_cast<int>(counts[1]);
  this->UsedH = counts[2];
  in.Result.resize(in.OverSegments.size());
  in.Controller->Broadcast(in.Result.data(), in.Result.size(), 0);
}

//------------------------------------------------------------------------------
bool vtkAnimSegStreamedSegmentation::Finish(vtkPolyData* rest, vtkPolyData* output)
{
  vtkInternals& in = *this->Internals;
  const bool faithful = in.Stages.Method == animseg::SegmentationMethod::Faithful;
  if (!faithful)
  {
    this->LaterPassesSeconds += SecondsSince(in.PassStart);
  }
  const auto start = std::chrono::steady_clock::now();
  const bool parallel = in.Ranks > 1;
  if (parallel)
  {
    if (faithful)
    {
      this->ReduceOverSegmentation();
    }
    this->GatherPoses(rest);
    int poses = this->NumberOfPosesDone;
    in.Controller->AllReduce(&poses, &this->NumberOfPosesDone, 1, vtkCommunicator::SUM_OP);
  }
  else if (faithful)
  {
    in.OverSegments = in.Stream.Segments();
  }
  bool succeeded = true;
  if (in.Rank == 0)
  {
    succeeded = this->SegmentOnThisProcess();
  }
  if (parallel)
  {
    int ok = succeeded ? 1 : 0;
    in.Controller->Broadcast(&ok, 1, 0);
    if (!ok)
    {
      if (in.Rank != 0)
      {
        vtkErrorMacro(<< "the last stage failed on process 0");
      }
      return false;
    }
    this->BroadcastResult();
  }
  else if (!succeeded)
  {
    return false;
  }
  output->ShallowCopy(rest);
  output->GetPointData()->RemoveArray("SegmentId");
  output->GetPointData()->AddArray(vtkAnimSegEigen::ToIntArray(in.Result, "SegmentId"));
  vtkFieldData* fd = output->GetFieldData();
  AddFieldValue(fd, "NumberOfSegments", this->ReachedSegments);
  AddFieldValue(fd, "NumberOfOverSegments", this->NumberOfOverSegments);
  AddFieldValue(fd, "NumberOfPoses", this->NumberOfPosesDone);
  if (this->UsedH >= 0.0)
  {
    AddFieldValue(fd, "UsedH", this->UsedH);
  }
  this->FinalStageSeconds += SecondsSince(start);
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegStreamedSegmentation::SegmentOnThisProcess()
{
  vtkInternals& in = *this->Internals;
  const animseg::Labels& segments = in.OverSegments;
  this->NumberOfOverSegments = segments.size() == 0 ? 0 : segments.maxCoeff() + 1;
  return in.Stages.Method == animseg::SegmentationMethod::Faithful ? this->CleanOnThisProcess()
                                                                   : this->MergeOnThisProcess();
}

//------------------------------------------------------------------------------
bool vtkAnimSegStreamedSegmentation::CleanOnThisProcess()
{
  vtkInternals& in = *this->Internals;
  const animseg::MethodStages& stages = in.Stages;
  animseg::SegmentGraph graph;
  animseg::Status status = animseg::BuildSegmentGraph(in.Stream.Adjacency(),
    in.Ranks > 1 ? in.GatheredClusters : in.Stream.AllPoseClusters(), in.OverSegments,
    animseg::VertexAreas(in.RestPoints, in.Faces), graph, in.Threads);
  in.GatheredClusters.clear();
  animseg::CleaningResult result;
  animseg::TargetSolution solution;
  if (status)
  {
    status = animseg::CleanToTarget(
      graph, stages.NumberOfSegments, stages.H, result, solution, nullptr, in.Threads);
  }
  if (!status)
  {
    vtkErrorMacro(<< "cleaning: " << status.Message());
    return false;
  }
  if (!solution.Exact)
  {
    vtkWarningMacro(<< "no value of h gives exactly " << stages.NumberOfSegments
                    << " segments (the over-segmentation has " << graph.NumberOfSegments
                    << "); using the nearest reachable count, " << solution.Reached
                    << " segments at h = " << solution.H);
  }
  this->UsedH = solution.H;
  this->ReachedSegments = result.NumberOfSegments;
  in.Result = result.VertexLabels;
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegStreamedSegmentation::MergeOnThisProcess()
{
  // The over-segmentation's trees come from the statistics passes; the trees of the further
  // initial segmentations (single vertices on small meshes) from the stored trajectories, with
  // no further pass over the poses (VertexTreeMemoryLimit bounds their statistics).
  vtkInternals& in = *this->Internals;
  const animseg::MethodStages& stages = in.Stages;
  const std::vector<animseg::Labels> initials =
    stages.InitialSegmentations(in.OverSegments, in.Motion.NumberOfFrames());
  animseg::Status status = animseg::Status::Ok();
  for (size_t i = 1; i < initials.size() && status; ++i)
  {
    std::vector<animseg::MotionMergeTree> trees;
    status = animseg::BuildMotionMergeTrees(
      in.Motion, in.Faces, initials[i], stages.MergeCosts, trees, in.Threads);
    std::move(trees.begin(), trees.end(), std::back_inserter(in.Trees));
  }
  animseg::Labels labels;
  animseg::MotionMergeRefineResult result;
  if (status)
  {
    status = animseg::CutMergeTrees(in.Trees, in.Motion, in.Faces, stages.NumberOfSegments,
      stages.Refinement, labels, result, in.Threads);
  }
  in.Motion = animseg::Trajectories();
  in.Trees.clear();
  if (!status)
  {
    vtkErrorMacro(<< "motion merge: " << status.Message());
    return false;
  }
  in.Result = labels;
  this->UsedH = -1.0;
  this->ReachedSegments = stages.NumberOfSegments;
  return true;
}

//------------------------------------------------------------------------------
void vtkAnimSegStreamedSegmentation::EndLoop(vtkInformation* request)
{
  vtkInternals& in = *this->Internals;
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  in.NextOwn = 0;
  in.ResetLoop();
}

//------------------------------------------------------------------------------
bool vtkAnimSegStreamedSegmentation::TakePose(vtkDataObject* input, int index)
{
  vtkInternals& in = *this->Internals;
  const int count = static_cast<int>(in.Times.size());
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(input, 0);
  animseg::Status status = animseg::Status::Ok();
  if (in.Pass == 0)
  {
    in.Waiting.push_back(vtkAnimSegEigen::ToPoints(pose->GetPoints()));
    in.WaitingNames.push_back(vtkAnimSegPoseSeries::DescribePose(pose, index));
  }
  else if (in.Pass < PassesOf(in.Stages) - 1)
  {
    status = in.Leaves.AddFrame(index, vtkAnimSegEigen::ToPoints(pose->GetPoints()), in.LeafBuffer);
  }
  else
  {
    // Process 0 stores every pose at its index, another process its own ones in order.
    if (in.Motion.NumberOfFrames() == 0)
    {
      const int frames = in.Rank == 0 ? count : static_cast<int>(in.OwnPoses.size());
      status = in.Motion.Reset(in.RestPoints, frames, vtkAnimSegEigen::ExactPrecision({ pose }));
    }
    if (status)
    {
      status = vtkAnimSegEigen::SetTrajectoryFrame(
        in.Motion, in.Rank == 0 ? index : in.NextOwn, pose->GetPoints());
    }
  }
  if (!status)
  {
    vtkErrorMacro(<< "pose " << index << " of " << count << ": " << status.Message());
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkAnimSegStreamedSegmentation::RequestData(vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInternals& in = *this->Internals;
  in.AwaitingPose = false;
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* rest = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (in.Times.empty())
  {
    vtkErrorMacro(<< "the input does not stream its poses (no time steps): turn StreamPoses on "
                     "in the reader or source");
    return 0;
  }
  // Any failure ends this process's loop; with several processes all of them then fail at the
  // agreement that follows the loop.
  auto fail = [&]() {
    this->AgreeOnSuccess(false);
    this->EndLoop(request);
    return 0;
  };
  const int own = static_cast<int>(in.OwnPoses.size());
  const bool last = own == 0 || in.NextOwn + 1 == own;
  // A process without poses reads pose 0 (and ignores it).
  const int index = own > 0 ? in.OwnPoses[static_cast<size_t>(in.NextOwn)] : 0;
  // Each pose, and the rest pose with it, passes the checks of the in-memory path (geometry
  // included, the same messages) before anything reads it.
  const std::string fault = vtkAnimSegPoseSeries::ValidateStreamedPose(input, rest, index);
  if (!fault.empty())
  {
    vtkErrorMacro(<< fault);
    return fail();
  }
  if (in.NextOwn == 0 && in.Pass == 0 && !this->Begin(rest))
  {
    return fail();
  }
  if (in.NextOwn == 0)
  {
    in.PassStart = std::chrono::steady_clock::now();
  }
  if (own > 0)
  {
    if (!this->TakePose(input, index))
    {
      return fail();
    }
    if (in.Pass == 0 && (static_cast<int>(in.Waiting.size()) >= in.Threads || last) &&
      !this->FlushPoses())
    {
      return fail();
    }
    const int passes = PassesOf(in.Stages);
    this->UpdateProgress(static_cast<double>(in.Pass * own + in.NextOwn + 1) /
      static_cast<double>(passes * own + 1));
  }
  if (!last)
  {
    ++in.NextOwn;
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  if (!this->AgreeOnSuccess(true))
  {
    vtkErrorMacro(<< "another process failed (see its message)");
    this->EndLoop(request);
    return 0;
  }
  if (in.Pass + 1 < PassesOf(in.Stages))
  {
    // The next pass over the poses (collective with several processes).
    if (!this->AgreeOnSuccess(this->EndPass(rest)))
    {
      this->EndLoop(request);
      return 0;
    }
    ++in.Pass;
    in.NextOwn = 0;
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  const bool finished = this->Finish(rest, output);
  this->EndLoop(request);
  this->UpdateProgress(1.0);
  return finished ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkAnimSegStreamedSegmentation::GetNumberOfPasses()
{
  animseg::MethodStages stages;
  if (!animseg::ResolveMethodSettings(this->GetSettings(), stages))
  {
    return 1;
  }
  return PassesOf(stages);
}

//------------------------------------------------------------------------------
int vtkAnimSegStreamedSegmentation::GetCurrentPass()
{
  return this->Internals->Pass;
}

//------------------------------------------------------------------------------
void vtkAnimSegStreamedSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPosesDone: " << this->NumberOfPosesDone << "\n";
}
