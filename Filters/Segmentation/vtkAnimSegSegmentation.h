/**
 * @class   vtkAnimSegSegmentation
 * @brief   The whole AnimSeg pipeline as one filter, with the two presets of the product.
 *
 * Method Default (the product's default, best skinning error):
 *   vtkAnimSegPoseFeature (RotationVector) -> vtkAnimSegPoseClustering (NumberOfClusters)
 *   -> vtkAnimSegOverSegmentation -> vtkAnimSegMotionMerge (NumberOfSegments, with RefineResult:
 *   boundary refinement of the cut, NumberOfRefinementIterations rounds; see animseg::CutAndRefine)
 * The motion merge builds the trees of both costs (affine and rigid) from the over-segmentation
 * and, on small meshes (animseg::DefaultPresetUsesVertexTrees: up to about 13k vertices at 48
 * poses), from single vertices too, and keeps the refined result of lowest error.
 * With UsePoseStage off, the motion merge starts from single vertices only (small meshes only).
 *
 * Method Faithful (the paper's method, exactly):
 *   vtkAnimSegPoseFeature (RotationAngle) -> vtkAnimSegPoseClustering (ClusteringMethod, TopDown by default)
 *   -> vtkAnimSegOverSegmentation (OverSegmentationMode) -> vtkAnimSegCleaning (H, or
 *   NumberOfSegments when it is > 0). In Variable mode the per-pose segmentations are the
 *   result (the paper does not clean them).
 *
 * The stages are kept inside this filter as a demand-driven pipeline of their own: changing
 * NumberOfSegments or H re-executes only the last stages (motion merge re-targets its cached
 * merge tree; the cleaning reuses its segment graph), never the per-pose stages. The output is
 * the series with the per-pose PoseClusterId and the SegmentId array (shared by all poses except
 * in Variable mode); the rest pose goes on port 1, or is pose RestPoseIndex.
 *
 * After each execution, GetNumberOfStages()/GetStageName(i)/GetStageSeconds(i) give the stages
 * and their wall times in this execution (0 for a stage that did not need to run).
 */
#ifndef vtkAnimSegSegmentation_h
#define vtkAnimSegSegmentation_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegPoseSeriesAlgorithm.h"

#include <memory>

class vtkAnimSegMotionMerge;

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegSegmentation : public vtkAnimSegPoseSeriesAlgorithm
{
public:
  static vtkAnimSegSegmentation* New();
  vtkTypeMacro(vtkAnimSegSegmentation, vtkAnimSegPoseSeriesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    DEFAULT = 0,
    FAITHFUL = 1
  };

  ///@{
  /// The preset: DEFAULT (motion merge + refinement) or FAITHFUL (the paper). Default: DEFAULT.
  vtkSetClampMacro(Method, int, DEFAULT, FAITHFUL);
  vtkGetMacro(Method, int);
  void SetMethodToDefault() { this->SetMethod(DEFAULT); }
  void SetMethodToFaithful() { this->SetMethod(FAITHFUL); }
  ///@}

  enum Features
  {
    FEATURE_BY_METHOD = 0, ///< RotationVector for Default, RotationAngle for Faithful
    ROTATION_ANGLE = 1,
    ROTATION_VECTOR = 2,
    STRETCH = 3,
    DISPLACEMENT = 4
  };

  ///@{
  /// The per-pose feature the clustering works on. Default: FEATURE_BY_METHOD.
  vtkSetClampMacro(Feature, int, FEATURE_BY_METHOD, DISPLACEMENT);
  vtkGetMacro(Feature, int);
  ///@}

  ///@{
  /**
   * Clusters per pose of the per-pose clustering; 0 (the default) chooses by method: 20 for
   * Default (finer over-segmentation leaves for the motion merge; with 10 the fair bottom-up
   * baseline wins at 40 segments on the shared animations, see Testing/Benchmarks/results) and
   * 10 for Faithful (the paper's elephant setting). GetUsedNumberOfClusters() tells the value
   * of the last execution.
   */
  vtkSetClampMacro(NumberOfClusters, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfClusters, int);
  ///@}

  ///@{
  /// Per-pose clustering method: 0 TopDown (the paper's choice), 1 RegionGrowing (its real-time
  /// choice). Default: TopDown.
  vtkSetClampMacro(ClusteringMethod, int, 0, 1);
  vtkGetMacro(ClusteringMethod, int);
  void SetClusteringMethodToTopDown() { this->SetClusteringMethod(0); }
  void SetClusteringMethodToRegionGrowing() { this->SetClusteringMethod(1); }
  ///@}

  ///@{
  /**
   * The number of segments. Default method: always reached exactly. Faithful method: 0 uses H;
   * > 0 solves for an h giving that count (or the nearest reachable one, with a warning).
   * Default: 18.
   */
  vtkSetClampMacro(NumberOfSegments, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfSegments, int);
  ///@}

  ///@{
  /// The p2p-cleaning parameter h of the Faithful method when NumberOfSegments is 0. Default 0.5.
  vtkSetClampMacro(H, double, 0.0, 1.0);
  vtkGetMacro(H, double);
  ///@}

  ///@{
  /// Over-segmentation mode of the Faithful method: 0 Offline, 1 RealTime, 2 Variable (the
  /// Default method needs one segmentation for all poses: Offline or RealTime, same result).
  /// Default: Offline.
  vtkSetClampMacro(OverSegmentationMode, int, 0, 2);
  vtkGetMacro(OverSegmentationMode, int);
  ///@}

  ///@{
  /// Default method: run the per-pose stages (on) or merge from single vertices (off; small
  /// meshes only). Default: on.
  vtkSetMacro(UsePoseStage, bool);
  vtkGetMacro(UsePoseStage, bool);
  vtkBooleanMacro(UsePoseStage, bool);
  ///@}

  ///@{
  /// Default method: rounds of boundary refinement (0: none). Default: 10.
  vtkSetClampMacro(NumberOfRefinementIterations, int, 0, 100000);
  vtkGetMacro(NumberOfRefinementIterations, int);
  ///@}

  ///@{
  /// Default method with refinement: also merge from single vertices when one such tree's
  /// statistics take at most this many MiB (vtkAnimSegMotionMerge::VertexTreeMemoryLimit; 0:
  /// never, which on the horse is about 3 times faster). Default
  /// animseg::DefaultPresetVertexTreeMiB (64: about 13k vertices at 48 poses).
  vtkSetClampMacro(VertexTreeMemoryLimit, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(VertexTreeMemoryLimit, double);
  ///@}

  ///@{
  /// Default method with refinement: also try the regrouped last merge and the spectral
  /// grouping of the one-stage cut, keeping the lowest error, and run the multi-level cuts for
  /// the rigid-cost trees only (animseg::DefaultPresetRefineParameters). Off gives the results
  /// of the release before them, never better, and is a little faster at fine counts
  /// (elephant-gallop, one thread, motion merge: about the same at 18 segments, a tenth less at
  /// 40). Default on.
  vtkSetMacro(AlternativeGroupings, bool);
  vtkGetMacro(AlternativeGroupings, bool);
  vtkBooleanMacro(AlternativeGroupings, bool);
  ///@}

  ///@{
  /**
   * Default method: return the motion merge tree's cut without the boundary refinement, a
   * re-target of a few milliseconds instead of a refinement of seconds on a 40k-vertex mesh.
   * This is what vtkAnimSegViewer shows while its resolution slider is dragged; the refined
   * result follows when it is released. No effect on the Faithful method. Default: off.
   */
  vtkSetMacro(Preview, bool);
  vtkGetMacro(Preview, bool);
  vtkBooleanMacro(Preview, bool);
  ///@}

  ///@{
  /// Stages of the last execution, in pipeline order, and their wall time in seconds in that
  /// execution (0 when the stage did not need to run).
  int GetNumberOfStages();
  const char* GetStageName(int stage);
  double GetStageSeconds(int stage);

  /// The clusters per pose a method uses when NumberOfClusters is 0: 10 for FAITHFUL (the
  /// paper's), 20 for DEFAULT.
  static int DefaultNumberOfClusters(int method);

  /// Sets up `merge` as the Default method's last stage: `numberOfSegments`, both merge costs,
  /// the two-stage and multi-level (4N) refinement candidates, `refinementIterations` rounds
  /// (no refinement when `refine` is false or the rounds are 0), the trees from single vertices
  /// within `vertexTreeMemoryLimit` MiB (with refinement rounds), and the alternative groupings
  /// when `alternativeGroupings`.
  static void ConfigureDefaultMotionMerge(vtkAnimSegMotionMerge* merge, int numberOfSegments,
    int refinementIterations, bool refine, double vertexTreeMemoryLimit,
    bool alternativeGroupings, int numberOfThreads);
  ///@}

  /// Segments of the last result (for Variable mode: of the last pose).
  vtkGetMacro(ReachedSegments, int);
  /// h used by the Faithful method's cleaning in the last execution (-1 for the Default method).
  vtkGetMacro(UsedH, double);
  /// Clusters per pose used in the last execution (NumberOfClusters, or the method's choice).
  vtkGetMacro(UsedNumberOfClusters, int);
  /// Number of segments of the over-segmentation (-1 without the per-pose stage).
  vtkGetMacro(NumberOfOverSegments, int);

protected:
  vtkAnimSegSegmentation();
  ~vtkAnimSegSegmentation() override;

  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;

  /// The internal stages check the coordinates; this filter checks only the structure.
  bool NeedsGeometry() override { return false; }

  int Method = DEFAULT;
  int Feature = FEATURE_BY_METHOD;
  int NumberOfClusters = 0;
  int UsedNumberOfClusters = 0;
  int ClusteringMethod = 0;
  int NumberOfSegments = 18;
  double H = 0.5;
  int OverSegmentationMode = 0;
  bool UsePoseStage = true;
  int NumberOfRefinementIterations = 10;
  double VertexTreeMemoryLimit = 0.0; ///< the constructor sets animseg::DefaultPresetVertexTreeMiB
  bool AlternativeGroupings = true;
  bool Preview = false;
  int ReachedSegments = 0;
  double UsedH = -1.0;
  int NumberOfOverSegments = -1;

private:
  vtkAnimSegSegmentation(const vtkAnimSegSegmentation&) = delete;
  void operator=(const vtkAnimSegSegmentation&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Stages;
};

#endif
