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

#include "animseg/MethodSettings.h"

#include <chrono>
#include <initializer_list>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkAnimSegSegmentation);

// The stages take the resolved kernel enums as their own constants.
static_assert(vtkAnimSegPoseClustering::REGION_GROWING ==
    static_cast<int>(animseg::PoseClusteringMethod::RegionGrowing),
  "vtkAnimSegPoseClustering::MethodType");
static_assert(vtkAnimSegOverSegmentation::REAL_TIME ==
      static_cast<int>(animseg::OverSegmentationMode::RealTime) &&
    vtkAnimSegOverSegmentation::VARIABLE ==
      static_cast<int>(animseg::OverSegmentationMode::Variable),
  "vtkAnimSegOverSegmentation::ModeType");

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
  enum Stage : size_t
  {
    FeatureStage,
    ClusteringStage,
    OverSegmentationStage,
    CleaningStage,
    MotionMergeStage
  };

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
    this->Watch(FeatureStage, "feature", this->Feature);
    this->Watch(ClusteringStage, "clustering", this->Clustering);
    this->Watch(OverSegmentationStage, "over-segmentation", this->OverSegmentation);
    this->Watch(CleaningStage, "cleaning", this->Cleaning);
    this->Watch(MotionMergeStage, "motion merge", this->MotionMerge); // with the refinement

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

  /// The feature, clustering and over-segmentation stages of `stages`.
  void ConfigurePoseStages(const animseg::MethodStages& stages, int threads);
  /// The stages after them (cleaning or motion merge), the stages to run selected; returns the
  /// last one.
  vtkAlgorithm* ConfigureLastStages(
    const animseg::MethodStages& stages, vtkAnimSegSegmentation* self);
  /// Adds stages to those of this execution, their records cleared.
  void Select(std::initializer_list<size_t> stages);
  /// The first error of this execution's stages, with the stage's name ("" when none failed).
  std::string FirstError() const;
  /// The results of the method after a successful execution.
  void RecordResults(const animseg::MethodStages& stages, vtkAnimSegSegmentation* self) const;
};

namespace
{
/// The point array of vtkAnimSegPoseFeature that holds a (resolved) feature.
const char* FeatureArrayName(vtkAnimSegPoseFeature* feature, animseg::ClusteringFeature chosen)
{
  switch (chosen)
  {
    case animseg::ClusteringFeature::RotationAngle:
      return feature->GetRotationAngleArrayName();
    case animseg::ClusteringFeature::Stretch:
      return feature->GetStretchArrayName();
    case animseg::ClusteringFeature::Displacement:
      return feature->GetDisplacementArrayName();
    default:
      return feature->GetRotationVectorArrayName();
  }
}
} // namespace

//------------------------------------------------------------------------------
void vtkAnimSegSegmentation::Internals::ConfigurePoseStages(
  const animseg::MethodStages& stages, int threads)
{
  const animseg::ClusteringFeature chosen = stages.Feature;
  this->Feature->SetNumberOfThreads(threads);
  this->Feature->SetComputeRotationAngle(chosen == animseg::ClusteringFeature::RotationAngle);
  this->Feature->SetComputeRotationVector(chosen == animseg::ClusteringFeature::RotationVector);
  this->Feature->SetComputeStretch(chosen == animseg::ClusteringFeature::Stretch);
  this->Feature->SetComputeDisplacement(chosen == animseg::ClusteringFeature::Displacement);
  this->Clustering->SetNumberOfThreads(threads);
  this->Clustering->SetFeatureArrayName(FeatureArrayName(this->Feature, chosen));
  this->Clustering->SetNumberOfClusters(stages.Clustering.NumberOfClusters);
  this->Clustering->SetMethod(static_cast<int>(stages.Clustering.Method));
  this->OverSegmentation->SetNumberOfThreads(threads);
  this->OverSegmentation->SetMode(static_cast<int>(stages.Mode));
}

//------------------------------------------------------------------------------
vtkAlgorithm* vtkAnimSegSegmentation::Internals::ConfigureLastStages(
  const animseg::MethodStages& stages, vtkAnimSegSegmentation* self)
{
  const int threads = self->NumberOfThreads;
  if (stages.Method == animseg::SegmentationMethod::Faithful)
  {
    this->Select({ FeatureStage, ClusteringStage, OverSegmentationStage });
    if (!stages.Clean)
    {
      return this->OverSegmentation;
    }
    this->Cleaning->SetNumberOfThreads(threads);
    this->Cleaning->SetH(stages.H);
    this->Cleaning->SetTargetNumberOfSegments(stages.NumberOfSegments);
    this->Select({ CleaningStage });
    return this->Cleaning;
  }
  // The motion merge filter resolves the same settings into its trees, cuts and refinement.
  if (stages.UsePoseStage)
  {
    this->Select({ FeatureStage, ClusteringStage, OverSegmentationStage });
  }
  vtkAnimSegMotionMerge* merge = this->MotionMerge;
  merge->SetInputConnection(0,
    stages.UsePoseStage ? this->OverSegmentation->GetOutputPort() : this->Input->GetOutputPort());
  merge->SetNumberOfThreads(threads);
  merge->SetStartFromVertices(!stages.UsePoseStage);
  merge->SetNumberOfSegments(stages.NumberOfSegments);
  merge->SetNumberOfRefinementIterations(self->NumberOfRefinementIterations);
  merge->SetVertexTreeMemoryLimit(self->VertexTreeMemoryLimit);
  merge->SetAlternativeGroupings(self->AlternativeGroupings);
  merge->SetPreview(self->Preview);
  this->Select({ MotionMergeStage });
  return merge;
}

//------------------------------------------------------------------------------
void vtkAnimSegSegmentation::Internals::Select(std::initializer_list<size_t> stages)
{
  for (const size_t index : stages)
  {
    this->Records[index].Seconds = 0.0;
    this->Records[index].Error.clear();
    this->LastStages.push_back(&this->Records[index]);
  }
}

//------------------------------------------------------------------------------
std::string vtkAnimSegSegmentation::Internals::FirstError() const
{
  for (const StageRecord* record : this->LastStages)
  {
    if (!record->Error.empty())
    {
      return record->Name + ": " + record->Error;
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
vtkAnimSegSegmentation::vtkAnimSegSegmentation()
  : Stages(new Internals)
{
  this->UseRestPosePort();
}

//------------------------------------------------------------------------------
vtkAnimSegSegmentation::~vtkAnimSegSegmentation() = default;

//------------------------------------------------------------------------------
int vtkAnimSegSegmentation::ExecuteSeries(
  const std::vector<vtkPolyData*>&, vtkPolyData* rest, vtkMultiBlockDataSet* output)
{
  animseg::MethodStages stages;
  const animseg::Status resolved = animseg::ResolveMethodSettings(this->GetSettings(), stages);
  if (!resolved)
  {
    vtkErrorMacro(<< resolved.Message());
    return 0;
  }
  Internals& s = *this->Stages;
  // Hand the caller's objects themselves to the internal pipeline: unchanged input means no
  // re-execution of the per-pose stages.
  s.Input->SetOutput(this->GetInputDataObject(0, 0));
  s.Rest->SetOutput(rest);
  s.LastStages.clear();
  s.ConfigurePoseStages(stages, this->NumberOfThreads);
  vtkAlgorithm* last = s.ConfigureLastStages(stages, this);
  last->Update();
  const std::string error = s.FirstError();
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  auto* result = vtkMultiBlockDataSet::SafeDownCast(last->GetOutputDataObject(0));
  if (!result || result->GetNumberOfBlocks() == 0)
  {
    vtkErrorMacro(<< "the internal pipeline produced no output");
    return 0;
  }
  output->ShallowCopy(result);
  s.RecordResults(stages, this);
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegSegmentation::Internals::RecordResults(
  const animseg::MethodStages& stages, vtkAnimSegSegmentation* self) const
{
  self->UsedNumberOfClusters = stages.Clustering.NumberOfClusters;
  self->NumberOfOverSegments =
    stages.UsePoseStage ? this->OverSegmentation->GetNumberOfSegments() : -1;
  if (stages.Method == animseg::SegmentationMethod::Default)
  {
    self->ReachedSegments = stages.NumberOfSegments;
    self->UsedH = -1.0;
  }
  else
  {
    self->ReachedSegments = stages.Clean ? this->Cleaning->GetReachedSegments()
                                         : this->OverSegmentation->GetNumberOfSegments();
    self->UsedH = stages.Clean ? this->Cleaning->GetUsedH() : -1.0;
  }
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
  os << indent << "Preview: " << this->Preview << "\n";
}
