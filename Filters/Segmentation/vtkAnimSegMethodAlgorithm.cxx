#include "vtkAnimSegMethodAlgorithm.h"

#include "animseg/MethodSettings.h"

// The enum constants are the kernel's enum values (front doors cast between them).
static_assert(vtkAnimSegMethodAlgorithm::FAITHFUL ==
    static_cast<int>(animseg::SegmentationMethod::Faithful),
  "Methods");
static_assert(vtkAnimSegMethodAlgorithm::DISPLACEMENT ==
      static_cast<int>(animseg::ClusteringFeature::Displacement) &&
    vtkAnimSegMethodAlgorithm::ROTATION_VECTOR ==
      static_cast<int>(animseg::ClusteringFeature::RotationVector),
  "Features");
static_assert(vtkAnimSegMethodAlgorithm::REGION_GROWING ==
    static_cast<int>(animseg::PoseClusteringMethod::RegionGrowing),
  "ClusteringMethods");
static_assert(vtkAnimSegMethodAlgorithm::VARIABLE ==
      static_cast<int>(animseg::OverSegmentationMode::Variable) &&
    vtkAnimSegMethodAlgorithm::REAL_TIME ==
      static_cast<int>(animseg::OverSegmentationMode::RealTime),
  "OverSegmentationModes");

//------------------------------------------------------------------------------
vtkAnimSegMethodAlgorithm::vtkAnimSegMethodAlgorithm()
{
  this->SetSettings(animseg::MethodSettings());
}

//------------------------------------------------------------------------------
vtkAnimSegMethodAlgorithm::~vtkAnimSegMethodAlgorithm() = default;

//------------------------------------------------------------------------------
animseg::MethodSettings vtkAnimSegMethodAlgorithm::GetSettings() const
{
  animseg::MethodSettings settings;
  settings.Method = static_cast<animseg::SegmentationMethod>(this->Method);
  settings.Feature = static_cast<animseg::ClusteringFeature>(this->Feature);
  settings.NumberOfClusters = this->NumberOfClusters;
  settings.ClusteringMethod = static_cast<animseg::PoseClusteringMethod>(this->ClusteringMethod);
  if (this->NumberOfSegments == 0)
  {
    settings.H = this->H;
  }
  else
  {
    settings.NumberOfSegments = this->NumberOfSegments;
  }
  settings.Mode = static_cast<animseg::OverSegmentationMode>(this->OverSegmentationMode);
  settings.UsePoseStage = this->UsePoseStage;
  settings.NumberOfRefinementIterations = this->NumberOfRefinementIterations;
  settings.VertexTreeMemoryLimit = this->VertexTreeMemoryLimit;
  settings.AlternativeGroupings = this->AlternativeGroupings;
  return settings;
}

//------------------------------------------------------------------------------
void vtkAnimSegMethodAlgorithm::SetSettings(const animseg::MethodSettings& settings)
{
  this->SetMethod(static_cast<int>(settings.Method));
  this->SetFeature(static_cast<int>(settings.Feature));
  this->SetNumberOfClusters(settings.NumberOfClusters);
  this->SetClusteringMethod(static_cast<int>(settings.ClusteringMethod));
  this->SetNumberOfSegments(settings.H
      ? 0
      : settings.NumberOfSegments.value_or(animseg::MethodSettings::DefaultNumberOfSegments));
  this->SetH(settings.H.value_or(animseg::MethodSettings::DefaultH));
  this->SetOverSegmentationMode(static_cast<int>(settings.Mode));
  this->SetUsePoseStage(settings.UsePoseStage);
  this->SetNumberOfRefinementIterations(settings.NumberOfRefinementIterations);
  this->SetVertexTreeMemoryLimit(settings.VertexTreeMemoryLimit);
  this->SetAlternativeGroupings(settings.AlternativeGroupings);
}

//------------------------------------------------------------------------------
std::string vtkAnimSegMethodAlgorithm::CheckSettings()
{
  return animseg::CheckMethodSettings(this->GetSettings()).Message();
}

//------------------------------------------------------------------------------
int vtkAnimSegMethodAlgorithm::GetChoiceValue(const char* key, const char* word)
{
  int value = -1;
  return animseg::ParseSettingWord(key ? key : "", word ? word : "", value) ? value : -1;
}

//------------------------------------------------------------------------------
std::string vtkAnimSegMethodAlgorithm::GetChoiceError(const char* key, const char* word)
{
  int value = -1;
  return animseg::ParseSettingWord(key ? key : "", word ? word : "", value).Message();
}

//------------------------------------------------------------------------------
void vtkAnimSegMethodAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto word = [](const char* text) { return text ? text : "(none)"; };
  const animseg::MethodSettings s = this->GetSettings();
  os << indent << "Method: " << word(animseg::MethodWords().Word(s.Method)) << "\n";
  os << indent << "Feature: " << word(animseg::FeatureWords().Word(s.Feature)) << "\n";
  os << indent << "NumberOfClusters: " << this->NumberOfClusters << "\n";
  os << indent << "ClusteringMethod: "
     << word(animseg::ClusteringWords().Word(s.ClusteringMethod)) << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "H: " << this->H << "\n";
  os << indent << "OverSegmentationMode: " << word(animseg::ModeWords().Word(s.Mode)) << "\n";
  os << indent << "UsePoseStage: " << this->UsePoseStage << "\n";
  os << indent << "NumberOfRefinementIterations: " << this->NumberOfRefinementIterations << "\n";
  os << indent << "VertexTreeMemoryLimit: " << this->VertexTreeMemoryLimit << " MiB\n";
  os << indent << "AlternativeGroupings: " << this->AlternativeGroupings << "\n";
  os << indent << "ReachedSegments: " << this->ReachedSegments << "\n";
  os << indent << "UsedH: " << this->UsedH << "\n";
  os << indent << "UsedNumberOfClusters: " << this->UsedNumberOfClusters << "\n";
  os << indent << "NumberOfOverSegments: " << this->NumberOfOverSegments << "\n";
}
