/**
 * @class   vtkAnimSegPoseStreamingExecutive
 * @brief   The executive of a streaming consumer (vtkAnimSegPoseStreaming): a
 *          vtkCompositeDataPipeline whose pose-at-a-time loop ends when an update fails.
 *
 * A consumer that loops over the poses with CONTINUE_EXECUTING() depends on its input updating
 * once per pose. VTK 9.1's vtkStreamingDemandDrivenPipeline::Update repeats its loop while the
 * algorithm asked to continue, and when the input fails to update (a bad frame file, a failing
 * stage) the algorithm is never called again to withdraw the request: Update() never returns.
 * This executive clears the continuation when an update fails, so the loop ends there; when
 * that happens in the middle of a loop it also empties the algorithm's outputs (a previous
 * execution's result must not pass for this one's) and reports an error on the algorithm (its
 * ErrorEvent observers, else the output window). Note that the executive's Update() returns the
 * result of the loop's first iteration, so a consumer should also check its own bookkeeping: it
 * requested a pose in RequestUpdateExtent and RequestData never came.
 *
 * Use: override CreateDefaultExecutive() to return vtkAnimSegPoseStreamingExecutive::New().
 */
#ifndef vtkAnimSegPoseStreamingExecutive_h
#define vtkAnimSegPoseStreamingExecutive_h

#include "AnimSegCoreModule.h"
#include "vtkCompositeDataPipeline.h"

class ANIMSEGCORE_EXPORT vtkAnimSegPoseStreamingExecutive : public vtkCompositeDataPipeline
{
public:
  static vtkAnimSegPoseStreamingExecutive* New();
  vtkTypeMacro(vtkAnimSegPoseStreamingExecutive, vtkCompositeDataPipeline);

protected:
  vtkAnimSegPoseStreamingExecutive() = default;
  ~vtkAnimSegPoseStreamingExecutive() override = default;

  int UpdateData(int outputPort) override;

private:
  vtkAnimSegPoseStreamingExecutive(const vtkAnimSegPoseStreamingExecutive&) = delete;
  void operator=(const vtkAnimSegPoseStreamingExecutive&) = delete;
};

#endif
