/**
 * @file   MethodSettings.h
 * @brief  The method's settings: what a user chooses (MethodSettings, the one home of their
 *         defaults), the check of a choice, the words the command line and the Python package
 *         spell the enumerated settings with, and the resolution of a choice into the parameters
 *         of every stage (MethodStages).
 *
 * Every front door maps its names onto MethodSettings: the filters vtkAnimSegSegmentation and
 * vtkAnimSegStreamedSegmentation (their properties have the member names below), the command
 * line (`animseg segment --method ... --segments ...`), the Python package (`animseg.segment`)
 * and the ParaView plugin (whose enumeration values are the enum values below). The filters of
 * the single stages (vtkAnimSegMotionMerge, ...) run ResolveMethodSettings on the choices they
 * hold, so that a pipeline of the stages gives what the whole-method filters give.
 *
 * Two methods:
 * - Default: per-pose feature (rotation vector), per-pose clustering (20 clusters), the
 *   over-segmentation, then the motion merge (MotionMerge.h) of the affine- and rigid-cost trees
 *   (with refinement), from the over-segmentation and, on small meshes, from single vertices too,
 *   cut at exactly NumberOfSegments segments and boundary-refined (BoundaryRefinement.h).
 * - Faithful: the paper's method: rotation angle, 10 clusters per pose, the over-segmentation
 *   (offline, real-time or variable), then the p2p-cleaning (P2PCleaning.h) with h or a target
 *   count; in variable mode the per-pose segmentations are the result.
 */
#ifndef animseg_MethodSettings_h
#define animseg_MethodSettings_h

#include "animseg/MotionMerge.h"
#include "animseg/PoseClustering.h"
#include "animseg/RealTimeSegmentation.h"
#include "animseg/Status.h"
#include "animseg/Types.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace animseg
{
/// The two methods of AnimSeg.
enum class SegmentationMethod
{
  Default = 0, ///< motion merge and boundary refinement (the lowest skinning error)
  Faithful = 1 ///< the paper's p2p-cleaning
};

/// The per-vertex feature the per-pose clustering works on (PoseFeatures.h).
enum class ClusteringFeature
{
  ByMethod = 0,       ///< RotationVector for the Default method, RotationAngle for Faithful
  RotationAngle = 1,  ///< the angle of each triangle's rotation against the rest pose
  RotationVector = 2, ///< its axis times its angle (3 components)
  Stretch = 3,        ///< the norm of its stretch minus the identity
  Displacement = 4    ///< the vertex's displacement from the rest pose (3 components)
};

/// How the over-segmentation is made from the per-pose clusters (OverSegmentation.h).
enum class OverSegmentationMode
{
  Offline = 0,  ///< from all poses at once
  RealTime = 1, ///< pose by pose (the same result as Offline)
  Variable = 2  ///< one segmentation per pose (pose j with pose j + 1); Faithful method only
};

/// What a user chooses. The member initialisers (and DefaultNumberOfSegments, DefaultH) are the
/// defaults of every front door.
struct MethodSettings
{
  /// The count when neither NumberOfSegments nor H is chosen.
  static constexpr int DefaultNumberOfSegments = 18;
  /// The p2p-cleaning's h when the faithful method is given neither a count nor h.
  static constexpr double DefaultH = 0.5;
  /// The largest NumberOfRefinementIterations.
  static constexpr int MaximumRefinementIterations = 100000;

  SegmentationMethod Method = SegmentationMethod::Default;
  ClusteringFeature Feature = ClusteringFeature::ByMethod;
  /// Clusters per pose; 0: by method (DefaultNumberOfClusters).
  int NumberOfClusters = 0;
  PoseClusteringMethod ClusteringMethod = PoseClusteringMethod::TopDown;
  /// Segments wanted, >= 1: reached exactly by the Default method, the nearest reachable count
  /// for Faithful. Not chosen: DefaultNumberOfSegments, unless H is chosen.
  std::optional<int> NumberOfSegments;
  /// Faithful method: clean with this h in [0, 1] instead of solving for a count.
  std::optional<double> H;
  OverSegmentationMode Mode = OverSegmentationMode::Offline;
  /// Default method: run the per-pose stages (true) or merge from single vertices only (false,
  /// for small meshes: VertexTreeStatisticsMiB per tree).
  bool UsePoseStage = true;
  /// Default method: rounds of each boundary refinement, in [0, MaximumRefinementIterations];
  /// 0: the affine-cost merge tree's cut, unrefined.
  int NumberOfRefinementIterations = 10;
  /// Default method with refinement: also merge from single vertices when one such tree's
  /// statistics take at most this many MiB (VertexTreesFit; 64 admits about 13k vertices at 48
  /// poses); 0: never.
  double VertexTreeMemoryLimit = 64.0;
  /// Default method with refinement: also try the regrouped last merge of the two-stage and
  /// multi-level cuts and the spectral grouping of the one-stage cut, keeping the lowest error;
  /// the multi-level cuts then run for the rigid-cost trees only. Off: the multi-level cuts of
  /// every tree, without the alternatives (a little faster at fine counts).
  bool AlternativeGroupings = true;
};

/// The clusters per pose of a method when NumberOfClusters is 0: 20 for Default (finer atoms for
/// the motion merge), 10 for Faithful (the paper's).
int DefaultNumberOfClusters(SegmentationMethod method);

/// How a front door spells the settings in the messages of CheckMethodSettings (the command line:
/// "--segments", ...). The defaults are the filters' property names.
struct MethodSettingNames
{
  std::string Method = "Method";
  std::string Feature = "Feature";
  std::string NumberOfClusters = "NumberOfClusters";
  std::string ClusteringMethod = "ClusteringMethod";
  std::string NumberOfSegments = "NumberOfSegments";
  std::string H = "H";
  std::string Mode = "OverSegmentationMode";
  std::string UsePoseStage = "UsePoseStage";
  std::string NumberOfRefinementIterations = "NumberOfRefinementIterations";
  std::string VertexTreeMemoryLimit = "VertexTreeMemoryLimit";
};

/// Reports every out-of-range or contradictory setting in one message (Ok when there is none):
/// counts and ranges, h with the default method, h together with a segment count, variable mode
/// with the default method, the faithful method without the pose stage.
Status CheckMethodSettings(
  const MethodSettings& settings, const MethodSettingNames& names = MethodSettingNames());

/// CheckMethodSettings and what the pose-at-a-time segmentation (RealTimeSegmentation's per-pose
/// stages, vtkAnimSegStreamedSegmentation) can run: the offline or real-time over-segmentation,
/// the rotation angle or vector, the pose stage.
Status CheckStreamedMethodSettings(
  const MethodSettings& settings, const MethodSettingNames& names = MethodSettingNames());

/// The words of an enumerated setting, as the command line and the Python package spell them.
template <typename Enum>
class SettingWords
{
public:
  struct Entry
  {
    const char* Word;
    Enum Value;
  };
  explicit SettingWords(std::vector<Entry> entries)
    : Entries(std::move(entries))
  {
  }

  /// The value of `word`; false when it is none of the words.
  bool Find(const std::string& word, Enum& value) const
  {
    for (const Entry& entry : this->Entries)
    {
      if (word == entry.Word)
      {
        value = entry.Value;
        return true;
      }
    }
    return false;
  }
  /// The word of `value` (nullptr for a value outside the enum).
  const char* Word(Enum value) const
  {
    for (const Entry& entry : this->Entries)
    {
      if (entry.Value == value)
      {
        return entry.Word;
      }
    }
    return nullptr;
  }
  /// Every word, in the order of the values, joined by `separator` ("default|faithful").
  std::string Join(const std::string& separator) const
  {
    std::string joined;
    for (const Entry& entry : this->Entries)
    {
      joined += (joined.empty() ? "" : separator) + std::string(entry.Word);
    }
    return joined;
  }
  /// Find, or the message "<name> must be one of default, faithful, got '<word>'".
  Status Parse(const std::string& name, const std::string& word, Enum& value) const
  {
    return this->Find(word, value)
      ? Status::Ok()
      : Status::Error(name + " must be one of " + this->Join(", ") + ", got '" + word + "'");
  }

private:
  std::vector<Entry> Entries;
};

/// The words of each enumerated setting: default, faithful ...
const SettingWords<SegmentationMethod>& MethodWords();
/// ... auto (ByMethod), angle, vector, stretch, displacement ...
const SettingWords<ClusteringFeature>& FeatureWords();
/// ... topdown, region ...
const SettingWords<PoseClusteringMethod>& ClusteringWords();
/// ... offline, realtime, variable.
const SettingWords<OverSegmentationMode>& ModeWords();

/// The word tables by the key of their setting ("method", "feature", "clustering", "mode"), for
/// front doors that reach them by name (the Python package through the wrapped filters):
/// `value` is the enum value of `word`; the message names the key.
Status ParseSettingWord(const std::string& key, const std::string& word, int& value);

/// Each stage's parameters for a choice of settings (ResolveMethodSettings).
struct MethodStages
{
  SegmentationMethod Method = SegmentationMethod::Default;
  /// The feature the clustering works on (never ByMethod).
  ClusteringFeature Feature = ClusteringFeature::RotationVector;
  /// The per-pose clustering: its method and clusters per pose.
  PoseClusteringParameters Clustering;
  /// Default method: Offline or RealTime (one segmentation for all poses, the same either way).
  OverSegmentationMode Mode = OverSegmentationMode::Offline;
  /// Default method: false merges from single vertices only.
  bool UsePoseStage = true;
  /// Faithful method: the p2p-cleaning runs (not in variable mode).
  bool Clean = false;
  /// Segments wanted; 0 (Faithful only): the cleaning uses H.
  int NumberOfSegments = MethodSettings::DefaultNumberOfSegments;
  /// Faithful method: the cleaning's h when NumberOfSegments is 0.
  double H = MethodSettings::DefaultH;
  /// Default method: the merge trees' costs, for each initial segmentation (affine and rigid with
  /// refinement, affine alone without: its cut is then the result).
  std::vector<MotionMergeCost> MergeCosts;
  /// Default method: the cuts and refinements of the trees (CutMergeTrees); RefinementIterations
  /// 0 means no refinement. With refinement: one-stage, two-stage (factor 2) and multi-level
  /// (factor 4: 4N, 2N, N) cuts, the lowest exact affine error kept; with AlternativeGroupings
  /// also the regrouped last merge and the spectral grouping (factor 8), and the multi-level
  /// cuts for the rigid-cost trees only.
  MotionMergeRefineParameters Refinement;
  /// Default method: the bound on the trees from single vertices (0 without refinement or
  /// without the pose stage, whose trees are from single vertices already).
  double VertexTreeMemoryLimit = 0.0;

  /// Whether the Default method also merges from single vertices, for a mesh of that size.
  bool UsesVertexTrees(int numberOfVertices, int numberOfFrames) const;
  /// The Default method's initial segmentations, whose trees are built (MergeCosts each, in
  /// order): the over-segmentation and, when UsesVertexTrees, single vertices; without the pose
  /// stage single vertices only (`overSegmentation` then gives the vertex count).
  std::vector<Labels> InitialSegmentations(
    const Labels& overSegmentation, int numberOfFrames) const;
};

/// Checks `settings` (CheckMethodSettings, whose message it returns) and resolves them into each
/// stage's parameters: the feature and clusters by method, the count or h, the merge costs, the
/// refinement's variants and the trees from single vertices.
Status ResolveMethodSettings(const MethodSettings& settings, MethodStages& stages,
  const MethodSettingNames& names = MethodSettingNames());

/// The pose-at-a-time segmentation's feature for a resolved one (CheckStreamedMethodSettings
/// admits RotationAngle and RotationVector only).
RealTimeFeature StreamedFeature(ClusteringFeature resolved);
} // namespace animseg

#endif
