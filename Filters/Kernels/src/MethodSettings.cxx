#include "animseg/MethodSettings.h"

#include <cmath>
#include <sstream>

namespace animseg
{
namespace
{
/// A number as a message shows it (shortest round trip for doubles: 0.3, not 0.300000).
template <typename Number>
std::string Text(Number value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

/// "<name> <value> is none of <words>" for an enum value cast from an out-of-range int.
template <typename Enum>
void CheckWord(const SettingWords<Enum>& words, Enum value, const std::string& name,
  std::vector<std::string>& problems)
{
  if (!words.Word(value))
  {
    problems.push_back(name + " must be one of " + words.Join(", ") + ", got " +
      std::to_string(static_cast<int>(value)));
  }
}

/// The ranges of the numbers.
void CheckRanges(
  const MethodSettings& s, const MethodSettingNames& names, std::vector<std::string>& problems)
{
  if (s.NumberOfClusters < 0)
  {
    problems.push_back(names.NumberOfClusters + " must be 0 (by method) or positive, got " +
      std::to_string(s.NumberOfClusters));
  }
  if (s.NumberOfSegments && *s.NumberOfSegments < 1)
  {
    problems.push_back(
      names.NumberOfSegments + " must be at least 1, got " + std::to_string(*s.NumberOfSegments));
  }
  if (s.H && !(*s.H >= 0.0 && *s.H <= 1.0))
  {
    problems.push_back(names.H + " must be in [0, 1], got " + Text(*s.H));
  }
  if (s.NumberOfRefinementIterations < 0 ||
    s.NumberOfRefinementIterations > MethodSettings::MaximumRefinementIterations)
  {
    problems.push_back(names.NumberOfRefinementIterations + " must be in [0, " +
      std::to_string(MethodSettings::MaximumRefinementIterations) + "], got " +
      std::to_string(s.NumberOfRefinementIterations));
  }
  if (!(s.VertexTreeMemoryLimit >= 0.0))
  {
    problems.push_back(names.VertexTreeMemoryLimit + " must be 0 or more MiB, got " +
      Text(s.VertexTreeMemoryLimit));
  }
}

/// The settings that contradict each other.
void CheckContradictions(
  const MethodSettings& s, const MethodSettingNames& names, std::vector<std::string>& problems)
{
  const bool faithful = s.Method == SegmentationMethod::Faithful;
  if (s.H && !faithful)
  {
    problems.push_back(names.H + " is a parameter of the faithful method (" + names.Method +
      " faithful); the default method needs " + names.NumberOfSegments + " >= 1");
  }
  if (s.H && s.NumberOfSegments)
  {
    problems.push_back("give either " + names.H + " or " + names.NumberOfSegments + ", not both");
  }
  if (s.Mode == OverSegmentationMode::Variable && !faithful)
  {
    problems.push_back(names.Mode + " variable needs the faithful method (the default method "
                                    "makes one segmentation for all poses)");
  }
  if (!s.UsePoseStage && faithful)
  {
    problems.push_back(names.UsePoseStage + ": the faithful method always runs the pose stage");
  }
}

/// SettingWords::Parse into the enum's int value.
template <typename Enum>
Status ParseWordAsInt(
  const SettingWords<Enum>& words, const std::string& name, const std::string& word, int& value)
{
  Enum parsed{};
  const Status status = words.Parse(name, word, parsed);
  if (status)
  {
    value = static_cast<int>(parsed);
  }
  return status;
}

/// The problems as one message.
Status Report(const std::vector<std::string>& problems)
{
  std::string message;
  for (const std::string& problem : problems)
  {
    message += (message.empty() ? "" : "; ") + problem;
  }
  return message.empty() ? Status::Ok() : Status::Error(message);
}

/// The problems of CheckMethodSettings.
std::vector<std::string> Problems(const MethodSettings& s, const MethodSettingNames& names)
{
  std::vector<std::string> problems;
  CheckWord(MethodWords(), s.Method, names.Method, problems);
  CheckWord(FeatureWords(), s.Feature, names.Feature, problems);
  CheckWord(ClusteringWords(), s.ClusteringMethod, names.ClusteringMethod, problems);
  CheckWord(ModeWords(), s.Mode, names.Mode, problems);
  CheckRanges(s, names, problems);
  CheckContradictions(s, names, problems);
  return problems;
}

/// The feature after "by method".
ClusteringFeature ResolvedFeature(const MethodSettings& s)
{
  if (s.Feature != ClusteringFeature::ByMethod)
  {
    return s.Feature;
  }
  return s.Method == SegmentationMethod::Faithful ? ClusteringFeature::RotationAngle
                                                  : ClusteringFeature::RotationVector;
}

/// The Default method's merge stage: trees, cuts, refinement, trees from single vertices.
void ResolveMotionMerge(const MethodSettings& s, MethodStages& stages)
{
  const int iterations = s.NumberOfRefinementIterations;
  const bool refine = iterations > 0;
  const bool alternatives = s.AlternativeGroupings;
  stages.MergeCosts = { MotionMergeCost::Affine };
  if (refine)
  {
    stages.MergeCosts.push_back(MotionMergeCost::Rigid);
  }
  MotionMergeRefineParameters& r = stages.Refinement;
  r.RefinementIterations = iterations;
  r.TwoStageFactor = 2.0;
  r.MultiLevelFactor = 4.0;
  r.MultiLevelRigidTreesOnly = alternatives;
  r.RegroupLastMerge = alternatives;
  r.SpectralGroupingFactor = alternatives ? 8.0 : 1.0;
  stages.VertexTreeMemoryLimit = refine && s.UsePoseStage ? s.VertexTreeMemoryLimit : 0.0;
}
} // namespace

int DefaultNumberOfClusters(SegmentationMethod method)
{
  return method == SegmentationMethod::Faithful ? 10 : 20;
}

Status CheckMethodSettings(const MethodSettings& settings, const MethodSettingNames& names)
{
  return Report(Problems(settings, names));
}

Status CheckStreamedMethodSettings(const MethodSettings& settings, const MethodSettingNames& names)
{
  std::vector<std::string> problems = Problems(settings, names);
  const std::string streamed = "the pose-at-a-time segmentation ";
  if (settings.Mode == OverSegmentationMode::Variable)
  {
    problems.push_back(
      streamed + "makes one over-segmentation for all poses (" + names.Mode + " " +
      ModeWords().Word(OverSegmentationMode::Offline) + " or " +
      ModeWords().Word(OverSegmentationMode::RealTime) + ")");
  }
  const ClusteringFeature feature = ResolvedFeature(settings);
  if (feature != ClusteringFeature::RotationAngle && feature != ClusteringFeature::RotationVector)
  {
    problems.push_back(streamed + "clusters the rotation angle or vector (" + names.Feature +
      " " + FeatureWords().Word(ClusteringFeature::ByMethod) + ", " +
      FeatureWords().Word(ClusteringFeature::RotationAngle) + " or " +
      FeatureWords().Word(ClusteringFeature::RotationVector) + ")");
  }
  if (!settings.UsePoseStage && settings.Method == SegmentationMethod::Default)
  {
    problems.push_back(streamed + "needs the pose stage (" + names.UsePoseStage + ")");
  }
  return Report(problems);
}

const SettingWords<SegmentationMethod>& MethodWords()
{
  static const SettingWords<SegmentationMethod> words({ { "default", SegmentationMethod::Default },
    { "faithful", SegmentationMethod::Faithful } });
  return words;
}

const SettingWords<ClusteringFeature>& FeatureWords()
{
  static const SettingWords<ClusteringFeature> words({ { "auto", ClusteringFeature::ByMethod },
    { "angle", ClusteringFeature::RotationAngle }, { "vector", ClusteringFeature::RotationVector },
    { "stretch", ClusteringFeature::Stretch },
    { "displacement", ClusteringFeature::Displacement } });
  return words;
}

const SettingWords<PoseClusteringMethod>& ClusteringWords()
{
  static const SettingWords<PoseClusteringMethod> words(
    { { "topdown", PoseClusteringMethod::TopDown },
      { "region", PoseClusteringMethod::RegionGrowing } });
  return words;
}

const SettingWords<OverSegmentationMode>& ModeWords()
{
  static const SettingWords<OverSegmentationMode> words(
    { { "offline", OverSegmentationMode::Offline },
      { "realtime", OverSegmentationMode::RealTime },
      { "variable", OverSegmentationMode::Variable } });
  return words;
}

Status ParseSettingWord(const std::string& key, const std::string& word, int& value)
{
  if (key == "method")
  {
    return ParseWordAsInt(MethodWords(), key, word, value);
  }
  if (key == "feature")
  {
    return ParseWordAsInt(FeatureWords(), key, word, value);
  }
  if (key == "clustering")
  {
    return ParseWordAsInt(ClusteringWords(), key, word, value);
  }
  if (key == "mode")
  {
    return ParseWordAsInt(ModeWords(), key, word, value);
  }
  return Status::Error("'" + key + "' is none of the settings that take words (method, feature, "
                       "clustering, mode)");
}

bool MethodStages::UsesVertexTrees(int numberOfVertices, int numberOfFrames) const
{
  return VertexTreesFit(numberOfVertices, numberOfFrames, this->VertexTreeMemoryLimit);
}

std::vector<Labels> MethodStages::InitialSegmentations(
  const Labels& overSegmentation, int numberOfFrames) const
{
  const int n = static_cast<int>(overSegmentation.size());
  if (!this->UsePoseStage)
  {
    return { SingleVertexLabels(n) };
  }
  std::vector<Labels> initials{ overSegmentation };
  if (this->UsesVertexTrees(n, numberOfFrames))
  {
    initials.push_back(SingleVertexLabels(n));
  }
  return initials;
}

Status ResolveMethodSettings(
  const MethodSettings& settings, MethodStages& stages, const MethodSettingNames& names)
{
  const Status status = CheckMethodSettings(settings, names);
  if (!status)
  {
    return status;
  }
  stages = MethodStages();
  const bool faithful = settings.Method == SegmentationMethod::Faithful;
  stages.Method = settings.Method;
  stages.Feature = ResolvedFeature(settings);
  stages.Clustering.Method = settings.ClusteringMethod;
  stages.Clustering.NumberOfClusters = settings.NumberOfClusters > 0
    ? settings.NumberOfClusters
    : DefaultNumberOfClusters(settings.Method);
  stages.Mode = settings.Mode;
  stages.UsePoseStage = faithful || settings.UsePoseStage;
  stages.Clean = faithful && settings.Mode != OverSegmentationMode::Variable;
  stages.NumberOfSegments =
    settings.NumberOfSegments.value_or(settings.H ? 0 : MethodSettings::DefaultNumberOfSegments);
  stages.H = settings.H.value_or(MethodSettings::DefaultH);
  if (!faithful)
  {
    ResolveMotionMerge(settings, stages);
  }
  return Status::Ok();
}

RealTimeFeature StreamedFeature(ClusteringFeature resolved)
{
  return resolved == ClusteringFeature::RotationAngle ? RealTimeFeature::RotationAngle
                                                      : RealTimeFeature::RotationVector;
}
} // namespace animseg
