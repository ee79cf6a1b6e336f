/**
 * @class   vtkAnimSegPoseStreaming
 * @brief   The pose-at-a-time protocol of the pipeline: a producer that streams its poses
 *          advertises them as time steps, a consumer asks for one pose per update.
 *
 * An animation too large to hold (a million vertices × hundreds of poses) travels through the
 * pipeline one pose at a time with VTK's own temporal requests:
 * - a *streaming producer* (vtkAnimSegSequenceReader and vtkAnimSegSyntheticAnimationSource with
 *   StreamPoses on) reports one time step per pose (TIME_STEPS, TIME_RANGE: AdvertisePoses) and,
 *   for a request carrying UPDATE_TIME_STEP, produces a pose series of that single pose
 *   (GetRequestedPose picks it);
 * - a *streaming consumer* (vtkAnimSegSeriesWriter, vtkAnimSegStreamedSegmentation) reads the
 *   time steps of its input (GetPoseTimes), requests pose i in RequestUpdateExtent (RequestPose)
 *   and loops with vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING() over the poses it
 *   needs, as vtkTemporalStatistics does; it keeps what it computes, never the poses.
 * Filters between the two (the pose-series filters) pass the time steps down and the request up
 * unchanged, so a streamed pose flows through them as a one-pose series. Producers stream only
 * when asked (StreamPoses), so that ParaView, which always requests a time, still gets the whole
 * series from them by default.
 */
#ifndef vtkAnimSegPoseStreaming_h
#define vtkAnimSegPoseStreaming_h

#include "AnimSegCoreModule.h"
#include "vtkObject.h"

#include "vtkWrappingHints.h"

#include <vector>

class vtkInformation;

class ANIMSEGCORE_EXPORT vtkAnimSegPoseStreaming : public vtkObject
{
public:
  static vtkAnimSegPoseStreaming* New();
  vtkTypeMacro(vtkAnimSegPoseStreaming, vtkObject);

  ///@{
  /// Producer side. AdvertisePoses sets TIME_STEPS and TIME_RANGE of `outInfo` to the poses'
  /// times (non-decreasing, at least one). GetRequestedPose returns the index of the pose that
  /// an update of `outInfo` asks for: the last pose whose time is at or before UPDATE_TIME_STEP
  /// (the first pose for an earlier time or when no time is requested).
  VTK_WRAPEXCLUDE static void AdvertisePoses(
    vtkInformation* outInfo, const std::vector<double>& times);
  VTK_WRAPEXCLUDE static int GetRequestedPose(
    vtkInformation* outInfo, const std::vector<double>& times);
  ///@}

  /// The pose of `times` (non-decreasing, at least one) at time `t`: the last at or before it,
  /// the first for an earlier time.
  VTK_WRAPEXCLUDE static int PoseAtTime(const std::vector<double>& times, double t);

  ///@{
  /// Consumer side. GetPoseTimes returns the time steps `inInfo` advertises (empty when its
  /// producer does not stream). RequestPose asks the producer for the pose at `time`;
  /// RequestWholeSeries removes such a request.
  VTK_WRAPEXCLUDE static std::vector<double> GetPoseTimes(vtkInformation* inInfo);
  VTK_WRAPEXCLUDE static void RequestPose(vtkInformation* inInfo, double time);
  VTK_WRAPEXCLUDE static void RequestWholeSeries(vtkInformation* inInfo);
  ///@}

protected:
  vtkAnimSegPoseStreaming() = default;
  ~vtkAnimSegPoseStreaming() override = default;

private:
  vtkAnimSegPoseStreaming(const vtkAnimSegPoseStreaming&) = delete;
  void operator=(const vtkAnimSegPoseStreaming&) = delete;
};

#endif
