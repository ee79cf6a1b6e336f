#include "vtkAnimSegSegmentation.h"

#include "vtkAnimSegCleaning.h"
#include "vtkAnimSegMotionMerge.h"
#include "vtkAnimSegOverSegmentation.h"
#include "vtkAnimSegPoseClustering.h"
#include "vtkAnimSegPoseFeature.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkTrivialProducer.h"

#include "animseg/MotionMerge.h"

#include <chrono>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkAnimSegSegmentation);

namespace
{
/// Wall time and error message of one internal stage, filled by observers.
struct StageRecord
{
  std::string Name;
  vtkAlgorithm* Algorithm = nullptr;
  std::chrono::steady_clock::time_point Start;
  double Seconds = 0.0;
  std::string Error;
};

void OnStageEvent(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* record = static_cast<StageRecord*>(clientData);
  if (event == vtkCommand::StartEvent)
  {
    record->Start = std::chrono::steady_clock::now();
  }
  else if (event == vtkCommand::EndEvent)
  {
    record->Seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - record->Start).count();
  }
  else if (event == vtkCommand::ErrorEvent && record->Error.empty())
  {
    const std::string text = callData ? static_cast<const char*>(callData) : "failed";
    const size_t marker = text.find("): ");
    record->Error = marker == std::string::npos ? text : text.substr(marker + 3);
    while (!record->Error.empty() && record->Error.back() == '\n')
    {
      record->Error.pop_back();
    }
  }
}
} // namespace

struct vtkAnimSegSegmentation::Internals
{
  vtkNew<vtkTrivialProducer> Input;
  vtkNew<vtkTrivialProducer> Rest;
  vtkNew<vtkAnimSegPoseFeature> Feature;
  vtkNew<vtkAnimSegPoseClustering> Clustering;
  vtkNew<vtkAnimSegOverSegmentation> OverSegmentation;
  vtkNew<vtkAnimSegCleaning> Cleaning;
  vtkNew<vtkAnimSegMotionMerge> MotionMerge;
  std::vector<StageRecord> Records;
  std::vector<StageRecord*> LastStages;

  Internals()
  {
    this->Records.resize(5);
    this->Watch(0, "feature", this->Feature);
    this->Watch(1, "clustering", this->Clustering);
    this->Watch(2, "over-segmentation", this->OverSegmentation);
    this->Watch(3, "cleaning", this->Cleaning);
    this->Watch(4, "motion merge", this->MotionMerge); // includes the refinement

    this->Feature->SetInputConnection(0, this->Input->GetOutputPort());
    this->Clustering->SetInputConnection(0, this->Feature->GetOutputPort());
    this->OverSegmentation->SetInputConnection(0, this->Clustering->GetOutputPort());
    this->Cleaning->SetInputConnection(0, this->OverSegmentation->GetOutputPort());
    for (vtkAnimSegPoseSeriesAlgorithm* stage : { static_cast<vtkAnimSegPoseSeriesAlgorithm*>(
           this->Feature), static_cast<vtkAnimSegPoseSeriesAlgorithm*>(this->Cleaning),
           static_cast<vtkAnimSegPoseSeriesAlgorithm*>(this->MotionMerge) })
    {
      stage->SetRestPoseConnection(this->Rest->GetOutputPort());
    }
  }

  void Watch(size_t index, const char* name, vtkAlgorithm* algorithm)
  {
    StageRecord& record = this->Records[index];
    record.Name = name;
    record.Algorithm = algorithm;
    // One command per stage: its client data is the stage's record.
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(OnStageEvent);
    command->SetClientData(&record);
    algorithm->AddObserver(vtkCommand::StartEvent, command);
    algorithm->AddObserver(vtkCommand::EndEvent, command);
    algorithm->AddObserver(vtkCommand::ErrorEvent, command);
  }
};

//------------------------------------------------------------------------------
vtkAnimSegSegmentation::vtkAnimSegSegmentation()
  : Stages(new Internals)
{
  this->UseRestPosePort();
  this->VertexTreeMemoryLimit = animseg::DefaultPresetVertexTreeMiB;
}

//------------------------------------------------------------------------------
vtkAnimSegSegmentation::~vtkAnimSegSegmentation() = default;

//------------------------------------------------------------------------------
int vtkAnimSegSegmentation::ExecuteSeries(
  const std::vector<vtkPolyData*>&, vtkPolyData* rest, vtkMultiBlockDataSet* output)
{
  Internals& s = *this->Stages;
  // Hand the caller's objects themselves to the internal pipeline: unchanged input means no
  // re-execution of the per-pose stages.
  s.Input->SetOutput(this->GetInputDataObject(0, 0));
  s.Rest->SetOutput(rest);

  const int threads = this->NumberOfThreads;
  const bool faithful = this->Method == FAITHFUL;
  int feature = this->Feature;
  if (feature == FEATURE_BY_METHOD)
  {
    feature = faithful ? ROTATION_ANGLE : ROTATION_VECTOR;
  }
  s.Feature->SetNumberOfThreads(threads);
  s.Feature->SetComputeRotationAngle(feature == ROTATION_ANGLE);
  s.Feature->SetComputeRotationVector(feature == ROTATION_VECTOR);
  s.Feature->SetComputeStretch(feature == STRETCH);
  s.Feature->SetComputeDisplacement(feature == DISPLACEMENT);
  const char* featureArray = feature == ROTATION_ANGLE ? s.Feature->GetRotationAngleArrayName()
    : feature == ROTATION_VECTOR                         ? s.Feature->GetRotationVectorArrayName()
    : feature == STRETCH                                 ? s.Feature->GetStretchArrayName()
                                                         : s.Feature->GetDisplacementArrayName();
  s.Clustering->SetNumberOfThreads(threads);
  s.Clustering->SetFeatureArrayName(featureArray);
  this->UsedNumberOfClusters = this->NumberOfClusters > 0
    ? this->NumberOfClusters
    : DefaultNumberOfClusters(faithful ? FAITHFUL : DEFAULT);
  s.Clustering->SetNumberOfClusters(this->UsedNumberOfClusters);
  s.Clustering->SetMethod(this->ClusteringMethod);
  s.OverSegmentation->SetNumberOfThreads(threads);
  s.OverSegmentation->SetMode(faithful ? this->OverSegmentationMode
                                       : (this->OverSegmentationMode == 1 ? 1 : 0));

  vtkAlgorithm* last = nullptr;
  std::vector<size_t> stages;
  if (faithful)
  {
    stages = { 0, 1, 2 };
    last = s.OverSegmentation;
    if (this->OverSegmentationMode != 2)
    {
      s.Cleaning->SetNumberOfThreads(threads);
      s.Cleaning->SetH(this->H);
      s.Cleaning->SetTargetNumberOfSegments(this->NumberOfSegments);
      stages.push_back(3);
      last = s.Cleaning;
    }
  }
  else
  {
    if (this->NumberOfSegments < 1)
    {
      vtkErrorMacro(<< "the Default method needs NumberOfSegments >= 1");
      return 0;
    }
    if (this->UsePoseStage)
    {
      stages = { 0, 1, 2 };
      s.MotionMerge->SetInputConnection(0, s.OverSegmentation->GetOutputPort());
    }
    else
    {
      s.MotionMerge->SetInputConnection(0, s.Input->GetOutputPort());
    }
    s.MotionMerge->SetStartFromVertices(!this->UsePoseStage);
    ConfigureDefaultMotionMerge(s.MotionMerge, this->NumberOfSegments,
      this->NumberOfRefinementIterations, !this->Preview, this->VertexTreeMemoryLimit,
      this->AlternativeGroupings, threads);
    stages.push_back(4);
    last = s.MotionMerge;
  }

  s.LastStages.clear();
  for (size_t index : stages)
  {
    s.Records[index].Seconds = 0.0;
    s.Records[index].Error.clear();
    s.LastStages.push_back(&s.Records[index]);
  }
  last->Update();
  for (StageRecord* record : s.LastStages)
  {
    if (!record->Error.empty())
    {
      vtkErrorMacro(<< record->Name << ": " << record->Error);
      return 0;
    }
  }
  auto* result = vtkMultiBlockDataSet::SafeDownCast(last->GetOutputDataObject(0));
  if (!result || result->GetNumberOfBlocks() == 0)
  {
    vtkErrorMacro(<< "the internal pipeline produced no output");
    return 0;
  }
  output->ShallowCopy(result);

  this->NumberOfOverSegments =
    (faithful || this->UsePoseStage) ? s.OverSegmentation->GetNumberOfSegments() : -1;
  if (faithful)
  {
    const bool cleaned = this->OverSegmentationMode != 2;
    this->ReachedSegments =
      cleaned ? s.Cleaning->GetReachedSegments() : s.OverSegmentation->GetNumberOfSegments();
    this->UsedH = cleaned ? s.Cleaning->GetUsedH() : -1.0;
  }
  else
  {
    this->ReachedSegments = this->NumberOfSegments;
    this->UsedH = -1.0;
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegSegmentation::DefaultNumberOfClusters(int method)
{
  // The paper's setting for its method; the Default preset's measured best (PAPER-NOTES.md).
  return method == FAITHFUL ? 10 : 20;
}

//------------------------------------------------------------------------------
void vtkAnimSegSegmentation::ConfigureDefaultMotionMerge(vtkAnimSegMotionMerge* merge,
  int numberOfSegments, int refinementIterations, bool refine, double vertexTreeMemoryLimit,
  bool alternativeGroupings, int numberOfThreads)
{
  merge->SetNumberOfThreads(numberOfThreads);
  merge->SetNumberOfSegments(numberOfSegments);
  // The merge filter refines its cut itself (animseg::CutAndRefine: the better of "cut N,
  // refine" and "cut 2N, refine, merge to N, refine"), which beats refining after the merge.
  merge->SetRefineResult(refine && refinementIterations > 0);
  // The preset's trees and variants (animseg::DefaultPresetMotionMerge, which the streamed
  // segmentation runs: the two must agree).
  const animseg::MotionMergeRefineParameters preset =
    animseg::DefaultPresetRefineParameters(refinementIterations, alternativeGroupings);
  merge->SetMaximumNumberOfRefinementIterations(preset.RefinementIterations);
  merge->SetTwoStageFactor(preset.TwoStageFactor);
  merge->SetMultiLevelFactor(preset.MultiLevelFactor);
  merge->SetMultiLevelRigidTreesOnly(preset.MultiLevelRigidTreesOnly);
  merge->SetRegroupLastMerge(preset.RegroupLastMerge);
  merge->SetSpectralGroupingFactor(preset.SpectralGroupingFactor);
  // Both trees also in preview (refine off): the refined result that follows reuses them.
  const bool bothCosts = animseg::DefaultPresetMergeCosts(refinementIterations).size() == 2;
  merge->SetMergeCost(bothCosts ? vtkAnimSegMotionMerge::AFFINE_AND_RIGID
                                : vtkAnimSegMotionMerge::AFFINE);
  // Trees from single vertices too on small meshes (animseg::DefaultPresetUsesVertexTrees);
  // also in preview, so that the refined result that follows reuses them.
  merge->SetVertexTreeMemoryLimit(refinementIterations > 0 ? vertexTreeMemoryLimit : 0.0);
}

//------------------------------------------------------------------------------
int vtkAnimSegSegmentation::GetNumberOfStages()
{
  return static_cast<int>(this->Stages->LastStages.size());
}

//------------------------------------------------------------------------------
const char* vtkAnimSegSegmentation::GetStageName(int stage)
{
  if (stage < 0 || stage >= this->GetNumberOfStages())
  {
    return nullptr;
  }
  return this->Stages->LastStages[static_cast<size_t>(stage)]->Name.c_str();
}

//------------------------------------------------------------------------------
double vtkAnimSegSegmentation::GetStageSeconds(int stage)
{
  if (stage < 0 || stage >= this->GetNumberOfStages())
  {
    return 0.0;
  }
  return this->Stages->LastStages[static_cast<size_t>(stage)]->Seconds;
}

//------------------------------------------------------------------------------
void vtkAnimSegSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << (this->Method == FAITHFUL ? "Faithful" : "Default") << "\n";
  os << indent << "NumberOfClusters: " << this->NumberOfClusters << "\n";
  os << indent << "ClusteringMethod: " << this->ClusteringMethod << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "H: " << this->H << "\n";
  os << indent << "OverSegmentationMode: " << this->OverSegmentationMode << "\n";
  os << indent << "UsePoseStage: " << this->UsePoseStage << "\n";
  os << indent << "NumberOfRefinementIterations: " << this->NumberOfRefinementIterations << "\n";
  os << indent << "VertexTreeMemoryLimit: " << this->VertexTreeMemoryLimit << " MiB\n";
  os << indent << "AlternativeGroupings: " << this->AlternativeGroupings << "\n";
  os << indent << "Preview: " << this->Preview << "\n";
}
