#include "vtkAnimSegPoseStreaming.h"

#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>

vtkStandardNewMacro(vtkAnimSegPoseStreaming);

//------------------------------------------------------------------------------
void vtkAnimSegPoseStreaming::AdvertisePoses(
  vtkInformation* outInfo, const std::vector<double>& times)
{
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(),
    static_cast<int>(times.size()));
  const double range[2] = { times.front(), times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseStreaming::PoseAtTime(const std::vector<double>& times, double t)
{
  const auto after = std::upper_bound(times.begin(), times.end(), t);
  return after == times.begin() ? 0 : static_cast<int>(after - times.begin()) - 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseStreaming::GetRequestedPose(
  vtkInformation* outInfo, const std::vector<double>& times)
{
  if (!outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    return 0;
  }
  return PoseAtTime(times, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
}

//------------------------------------------------------------------------------
std::vector<double> vtkAnimSegPoseStreaming::GetPoseTimes(vtkInformation* inInfo)
{
  if (!inInfo || !inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    return {};
  }
  const double* steps = inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const int count = inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  return std::vector<double>(steps, steps + count);
}

//------------------------------------------------------------------------------
void vtkAnimSegPoseStreaming::RequestPose(vtkInformation* inInfo, double time)
{
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), time);
}

//------------------------------------------------------------------------------
void vtkAnimSegPoseStreaming::RequestWholeSeries(vtkInformation* inInfo)
{
  inInfo->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
}
