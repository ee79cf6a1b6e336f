/**
 * @class   vtkAnimSegSegmentation
 * @brief   The whole AnimSeg method as one filter, on a pose series in memory.
 *
 * The settings are those of vtkAnimSegMethodAlgorithm (animseg::MethodSettings), resolved by
 * animseg::ResolveMethodSettings into the stages it runs inside:
 * - Method DEFAULT: vtkAnimSegPoseFeature (RotationVector) -> vtkAnimSegPoseClustering (20 clusters
 *   per pose) -> vtkAnimSegOverSegmentation -> vtkAnimSegMotionMerge (NumberOfSegments, exactly;
 *   its trees, cuts and boundary refinement). With UsePoseStage off the motion merge starts from
 *   single vertices.
 * - Method FAITHFUL (the paper's method): vtkAnimSegPoseFeature (RotationAngle) ->
 *   vtkAnimSegPoseClustering (10 clusters per pose) -> vtkAnimSegOverSegmentation
 *   (OverSegmentationMode) -> vtkAnimSegCleaning (H, or NumberOfSegments when it is > 0). In
 *   Variable mode the per-pose segmentations are the result.
 * The same stages with the same settings, connected by hand, give the same SegmentId.
 *
 * The stages are a demand-driven pipeline of their own: changing NumberOfSegments or H re-executes
 * only the last stages (the motion merge re-cuts its cached merge trees; the cleaning reuses its
 * segment graph), never the per-pose stages. The output is the series with the per-pose
 * PoseClusterId and the SegmentId array (shared by all poses except in Variable mode); the rest
 * pose goes on port 1, or is pose RestPoseIndex.
 *
 * After each execution, GetNumberOfStages()/GetStageName(i)/GetStageSeconds(i) give the stages
 * and their wall times in this execution (0 for a stage that did not need to run).
 */
#ifndef vtkAnimSegSegmentation_h
#define vtkAnimSegSegmentation_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegMethodAlgorithm.h"

#include <memory>

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegSegmentation : public vtkAnimSegMethodAlgorithm
{
public:
  static vtkAnimSegSegmentation* New();
  vtkTypeMacro(vtkAnimSegSegmentation, vtkAnimSegMethodAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Method DEFAULT: return the motion merge trees' cut without the boundary refinement (the same
   * trees, so the refined result that follows reuses them): a re-cut of milliseconds instead of
   * a refinement. vtkAnimSegViewer turns it on while its resolution slider is dragged. No effect
   * on the Faithful method. Default: off.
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
  ///@}

protected:
  vtkAnimSegSegmentation();
  ~vtkAnimSegSegmentation() override;

  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;

  /// The internal stages check the coordinates; this filter checks only the structure.
  bool NeedsGeometry() override { return false; }

  bool Preview = false;

private:
  vtkAnimSegSegmentation(const vtkAnimSegSegmentation&) = delete;
  void operator=(const vtkAnimSegSegmentation&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Stages;
};

#endif
