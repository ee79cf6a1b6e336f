/**
 * @class   vtkAnimSegBoundaryRefinement
 * @brief   Moves boundary vertices between adjacent segments so that each segment's per-pose
 *          affine transforms predict its vertices' trajectories better, never splitting or
 *          emptying a segment.
 *
 * Input: a pose series whose first pose carries an integer point array with a segmentation
 * (InputArrayName, default "SegmentId", non-negative ids), and a rest pose (port 1, or the pose
 * RestPoseIndex). Rounds of: refit one affine transform per segment and pose (least squares,
 * rest pose → pose), then move boundary vertices to the adjacent segment whose transforms predict
 * their trajectory best, in independent sets of vertices whose same-segment neighbours form one
 * arc of their 1-ring; the total squared error never increases, and the rounds stop when nothing
 * moves or after MaximumNumberOfIterations rounds. See animseg/BoundaryRefinement.h.
 *
 * Output: the copied series with ONE integer array (SegmentArrayName, default "SegmentId") shared
 * by all poses, holding the refined ids (the same id set as the input); field data
 * "NumberOfSegments", "RefinementIterations" (rounds that moved vertices), "RefinementMoves"
 * (vertices moved in total), "RefinementErrorBefore" and "RefinementErrorAfter" (total squared
 * residual Σ_v Σ_pose ‖y − T x̃‖² of the affine fits before and after; divide by 3·#V·#poses and
 * take the square root for an RMS).
 */
#ifndef vtkAnimSegBoundaryRefinement_h
#define vtkAnimSegBoundaryRefinement_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegPoseSeriesAlgorithm.h"

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegBoundaryRefinement : public vtkAnimSegPoseSeriesAlgorithm
{
public:
  static vtkAnimSegBoundaryRefinement* New();
  vtkTypeMacro(vtkAnimSegBoundaryRefinement, vtkAnimSegPoseSeriesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Cap on the rounds (refit + moves). Default 10 (the error of the shared animations barely
   * changes after that); 0 only evaluates the error.
   */
  vtkSetClampMacro(MaximumNumberOfIterations, int, 0, 100000);
  vtkGetMacro(MaximumNumberOfIterations, int);
  ///@}

  ///@{
  /**
   * Cap on the passes (independent sets of moves) under the fixed transforms of one round.
   * Default 0: until a pass moves nothing. 1: one independent set per round.
   */
  vtkSetClampMacro(MaximumNumberOfPassesPerIteration, int, 0, 100000);
  vtkGetMacro(MaximumNumberOfPassesPerIteration, int);
  ///@}

  ///@{
  /** Name of the segmentation point array read from the first pose. Default "SegmentId". */
  vtkSetStringMacro(InputArrayName);
  vtkGetStringMacro(InputArrayName);
  ///@}

  ///@{
  /** Name of the output segment point array. Default "SegmentId". */
  vtkSetStringMacro(SegmentArrayName);
  vtkGetStringMacro(SegmentArrayName);
  ///@}

  ///@{
  /** Results of the last execution: rounds that moved vertices, moves, errors before/after. */
  vtkGetMacro(IterationsRun, int);
  vtkGetMacro(MovedVertices, int);
  vtkGetMacro(ErrorBefore, double);
  vtkGetMacro(ErrorAfter, double);
  ///@}

protected:
  vtkAnimSegBoundaryRefinement();
  ~vtkAnimSegBoundaryRefinement() override;

  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;

  int MaximumNumberOfIterations = 10;
  int MaximumNumberOfPassesPerIteration = 0;
  char* InputArrayName = nullptr;
  char* SegmentArrayName = nullptr;
  int IterationsRun = 0;
  int MovedVertices = 0;
  double ErrorBefore = 0.0;
  double ErrorAfter = 0.0;

private:
  vtkAnimSegBoundaryRefinement(const vtkAnimSegBoundaryRefinement&) = delete;
  void operator=(const vtkAnimSegBoundaryRefinement&) = delete;
};

#endif
