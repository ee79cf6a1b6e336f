/**
 * @class   vtkAnimSegMethodAlgorithm
 * @brief   The settings of the whole AnimSeg method, held once for the filters that run it
 *          (vtkAnimSegSegmentation in memory, vtkAnimSegStreamedSegmentation pose by pose).
 *
 * Each property is a member of animseg::MethodSettings (animseg/MethodSettings.h, the one home of
 * the defaults stated below); GetSettings() gives them as that struct, SetSettings() sets every
 * property from one. The enum constants equal the kernel's enum values. The properties are set as
 * given, unclamped: an execution first checks them together (animseg::CheckMethodSettings, also
 * CheckSettings()) and fails with one message naming every setting out of range or contradicting
 * another, then resolves them into the stages' parameters (animseg::ResolveMethodSettings).
 *
 * NumberOfSegments > 0 is the count; 0 means "clean with H" (the Faithful method), as
 * animseg::MethodSettings' H chosen instead of a count.
 *
 * After an execution the results of the method are kept: GetReachedSegments(), GetUsedH(),
 * GetUsedNumberOfClusters() and GetNumberOfOverSegments().
 */
#ifndef vtkAnimSegMethodAlgorithm_h
#define vtkAnimSegMethodAlgorithm_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegPoseSeriesAlgorithm.h"

#include <string>

namespace animseg
{
struct MethodSettings;
}

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegMethodAlgorithm : public vtkAnimSegPoseSeriesAlgorithm
{
public:
  vtkTypeMacro(vtkAnimSegMethodAlgorithm, vtkAnimSegPoseSeriesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// animseg::SegmentationMethod
  enum Methods
  {
    DEFAULT = 0, ///< motion merge and boundary refinement (the lowest skinning error)
    FAITHFUL = 1 ///< the paper's method: p2p-cleaning with H or NumberOfSegments
  };

  /// animseg::ClusteringFeature
  enum Features
  {
    FEATURE_BY_METHOD = 0, ///< ROTATION_VECTOR for DEFAULT, ROTATION_ANGLE for FAITHFUL
    ROTATION_ANGLE = 1,
    ROTATION_VECTOR = 2,
    STRETCH = 3,
    DISPLACEMENT = 4
  };

  /// animseg::PoseClusteringMethod
  enum ClusteringMethods
  {
    TOP_DOWN = 0,      ///< top-down splits (the paper's choice)
    REGION_GROWING = 1 ///< region growing (the paper's real-time choice)
  };

  /// animseg::OverSegmentationMode
  enum OverSegmentationModes
  {
    OFFLINE = 0,
    REAL_TIME = 1, ///< the same result as OFFLINE, pose by pose
    VARIABLE = 2   ///< one segmentation per pose, not cleaned (FAITHFUL only)
  };

  ///@{
  /// The method: DEFAULT or FAITHFUL. Default: DEFAULT.
  vtkSetMacro(Method, int);
  vtkGetMacro(Method, int);
  void SetMethodToDefault() { this->SetMethod(DEFAULT); }
  void SetMethodToFaithful() { this->SetMethod(FAITHFUL); }
  ///@}

  ///@{
  /// The per-vertex feature the per-pose clustering works on. Default: FEATURE_BY_METHOD.
  vtkSetMacro(Feature, int);
  vtkGetMacro(Feature, int);
  void SetFeatureToByMethod() { this->SetFeature(FEATURE_BY_METHOD); }
  void SetFeatureToRotationAngle() { this->SetFeature(ROTATION_ANGLE); }
  void SetFeatureToRotationVector() { this->SetFeature(ROTATION_VECTOR); }
  void SetFeatureToStretch() { this->SetFeature(STRETCH); }
  void SetFeatureToDisplacement() { this->SetFeature(DISPLACEMENT); }
  ///@}

  ///@{
  /// Clusters per pose; 0 chooses by method: 20 for DEFAULT, 10 for FAITHFUL
  /// (animseg::DefaultNumberOfClusters). Default: 0.
  vtkSetMacro(NumberOfClusters, int);
  vtkGetMacro(NumberOfClusters, int);
  ///@}

  ///@{
  /// The per-pose clustering: TOP_DOWN or REGION_GROWING. Default: TOP_DOWN.
  vtkSetMacro(ClusteringMethod, int);
  vtkGetMacro(ClusteringMethod, int);
  void SetClusteringMethodToTopDown() { this->SetClusteringMethod(TOP_DOWN); }
  void SetClusteringMethodToRegionGrowing() { this->SetClusteringMethod(REGION_GROWING); }
  ///@}

  ///@{
  /// The number of segments: reached exactly by DEFAULT (which needs at least 1); FAITHFUL solves
  /// for an h giving it (or the nearest reachable count, with a warning), and with 0 cleans with
  /// H. Default: 18.
  vtkSetMacro(NumberOfSegments, int);
  vtkGetMacro(NumberOfSegments, int);
  ///@}

  ///@{
  /// FAITHFUL with NumberOfSegments 0: the p2p-cleaning parameter h, in [0, 1] (larger merges
  /// more). Default: 0.5.
  vtkSetMacro(H, double);
  vtkGetMacro(H, double);
  ///@}

  ///@{
  /// The over-segmentation: OFFLINE, REAL_TIME (the same result) or VARIABLE (FAITHFUL only: one
  /// segmentation per pose, the result without cleaning). Default: OFFLINE.
  vtkSetMacro(OverSegmentationMode, int);
  vtkGetMacro(OverSegmentationMode, int);
  void SetOverSegmentationModeToOffline() { this->SetOverSegmentationMode(OFFLINE); }
  void SetOverSegmentationModeToRealTime() { this->SetOverSegmentationMode(REAL_TIME); }
  void SetOverSegmentationModeToVariable() { this->SetOverSegmentationMode(VARIABLE); }
  ///@}

  ///@{
  /// DEFAULT: run the per-pose stages (on) or merge from single vertices only (off; small meshes
  /// only, see VertexTreeMemoryLimit). FAITHFUL always runs them. Default: on.
  vtkSetMacro(UsePoseStage, bool);
  vtkGetMacro(UsePoseStage, bool);
  vtkBooleanMacro(UsePoseStage, bool);
  ///@}

  ///@{
  /// DEFAULT: rounds of each boundary refinement, in [0, 100000]; 0 returns the affine-cost
  /// merge tree's cut, unrefined. Default: 10.
  vtkSetMacro(NumberOfRefinementIterations, int);
  vtkGetMacro(NumberOfRefinementIterations, int);
  ///@}

  ///@{
  /// DEFAULT with refinement: also merge from single vertices when one such merge tree's
  /// statistics take at most this many MiB (animseg::VertexTreeStatisticsMiB: 13 (poses + 1)
  /// doubles per vertex, about 5 kB at 48 poses, so 64 admits about 13k vertices); 0: never.
  /// The lowest error of all trees is kept, so they never raise it; they cost time and memory.
  /// Default: 64.
  vtkSetMacro(VertexTreeMemoryLimit, double);
  vtkGetMacro(VertexTreeMemoryLimit, double);
  ///@}

  ///@{
  /// DEFAULT with refinement: also try the regrouped last merge and the spectral grouping of the
  /// one-stage cut, keeping the lowest error, and run the multi-level cuts for the rigid-cost
  /// trees only. Off runs the multi-level cuts for every tree instead, without the alternatives
  /// (a little faster at fine counts). Default: on.
  vtkSetMacro(AlternativeGroupings, bool);
  vtkGetMacro(AlternativeGroupings, bool);
  vtkBooleanMacro(AlternativeGroupings, bool);
  ///@}

  ///@{
  /// The settings as the kernel's struct, and every property set from one (H chosen becomes
  /// NumberOfSegments 0; call animseg::CheckMethodSettings first, a contradiction is lost here).
  VTK_WRAPEXCLUDE animseg::MethodSettings GetSettings() const;
  VTK_WRAPEXCLUDE void SetSettings(const animseg::MethodSettings& settings);
  ///@}

  /// The check an execution runs first (animseg::CheckMethodSettings, with the property names):
  /// "" when the settings are consistent and in range, else one message naming every fault.
  virtual std::string CheckSettings();

  ///@{
  /// The words of the enumerated settings (animseg/MethodSettings.h) by their keys "method",
  /// "feature", "clustering" and "mode", for front doors that take words (the Python package):
  /// the enum value of `word` (-1 when it is none of the key's words), and "" or the message
  /// saying which words the key takes.
  static int GetChoiceValue(const char* key, const char* word);
  static std::string GetChoiceError(const char* key, const char* word);
  ///@}

  ///@{
  /// Results of the last execution: the segments reached (Variable mode: of the last pose), the h
  /// of the Faithful method's cleaning (-1 for Default or Variable), the clusters per pose used,
  /// the segments of the over-segmentation (-1 without the per-pose stage).
  vtkGetMacro(ReachedSegments, int);
  vtkGetMacro(UsedH, double);
  vtkGetMacro(UsedNumberOfClusters, int);
  vtkGetMacro(NumberOfOverSegments, int);
  ///@}

protected:
  vtkAnimSegMethodAlgorithm();
  ~vtkAnimSegMethodAlgorithm() override;

  // The settings: zero here, the constructor sets them from animseg::MethodSettings (their
  // defaults).
  int Method = 0;
  int Feature = 0;
  int NumberOfClusters = 0;
  int ClusteringMethod = 0;
  int NumberOfSegments = 0;
  double H = 0.0;
  int OverSegmentationMode = 0;
  bool UsePoseStage = false;
  int NumberOfRefinementIterations = 0;
  double VertexTreeMemoryLimit = 0.0;
  bool AlternativeGroupings = false;

  int ReachedSegments = 0;
  double UsedH = -1.0;
  int UsedNumberOfClusters = 0;
  int NumberOfOverSegments = -1;

private:
  vtkAnimSegMethodAlgorithm(const vtkAnimSegMethodAlgorithm&) = delete;
  void operator=(const vtkAnimSegMethodAlgorithm&) = delete;
};

#endif
