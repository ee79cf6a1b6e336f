#include "vtkAnimSegPoseSeriesToTimeSteps.h"

#include "vtkAlgorithmOutput.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegPoseStreaming.h"
#include "vtkDataObject.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"


vtkStandardNewMacro(vtkAnimSegPoseSeriesToTimeSteps);

namespace
{
/// Pose times: the poses' own time values when all have one and they increase strictly, else
/// the indices.
std::vector<double> PoseTimes(const std::vector<vtkPolyData*>& poses)
{
  std::vector<double> times(poses.size());
  bool own = true;
  for (size_t i = 0; i < poses.size() && own; ++i)
  {
    const double none = -VTK_DOUBLE_MAX;
    times[i] = vtkAnimSegPoseSeries::GetPoseTime(poses[i], none);
    own = times[i] != none && (i == 0 || times[i] > times[i - 1]);
  }
  if (!own)
  {
    for (size_t i = 0; i < poses.size(); ++i)
    {
      times[i] = static_cast<double>(i);
    }
  }
  return times;
}
} // namespace

//------------------------------------------------------------------------------
vtkAnimSegPoseSeriesToTimeSteps::vtkAnimSegPoseSeriesToTimeSteps()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkAnimSegPoseSeriesToTimeSteps::~vtkAnimSegPoseSeriesToTimeSteps() = default;

//------------------------------------------------------------------------------
double vtkAnimSegPoseSeriesToTimeSteps::GetTimeValue(int index) const
{
  if (index < 0 || index >= static_cast<int>(this->TimeValues.size()))
  {
    return 0.0;
  }
  return this->TimeValues[static_cast<size_t>(index)];
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseSeriesToTimeSteps::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port != 0)
  {
    return 0;
  }
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
  return 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseSeriesToTimeSteps::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  this->TimeValues.clear();

  // The time steps are the poses, known only from the data: bring the input up to date now.
  // (The upstream executive runs its own update; afterwards this filter's requests find the
  // input up to date, so changing the time does not re-execute the upstream stages.)
  vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
  vtkAlgorithm* producer = connection ? connection->GetProducer() : nullptr;
  if (!producer)
  {
    vtkErrorMacro(<< "no input connection");
    return 0;
  }
  if (!producer->GetExecutive()->Update(connection->GetIndex()))
  {
    vtkErrorMacro(<< "the input pose series failed to update");
    return 0;
  }
  vtkDataObject* input = producer->GetOutputDataObject(connection->GetIndex());
  const std::string fault = vtkAnimSegPoseSeries::Validate(input, nullptr, 1, false);
  if (!fault.empty())
  {
    vtkErrorMacro(<< fault);
    return 0;
  }
  this->TimeValues = PoseTimes(vtkAnimSegPoseSeries::CollectPoses(input));
  vtkAnimSegPoseStreaming::AdvertisePoses(outInfo, this->TimeValues);
  return 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseSeriesToTimeSteps::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole series is needed whatever the time: the input is not temporal.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  inInfo->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  return 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseSeriesToTimeSteps::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  const std::string fault = vtkAnimSegPoseSeries::Validate(input, nullptr, 1, false);
  if (!fault.empty())
  {
    vtkErrorMacro(<< fault);
    return 0;
  }
  const std::vector<vtkPolyData*> poses = vtkAnimSegPoseSeries::CollectPoses(input);
  const std::vector<double> times = PoseTimes(poses);

  int index = this->DefaultPoseIndex;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    index = vtkAnimSegPoseStreaming::GetRequestedPose(outInfo, times);
  }
  else if (index >= static_cast<int>(poses.size()))
  {
    vtkErrorMacro(<< "DefaultPoseIndex " << index << " is out of range: the series has "
                  << poses.size() << " poses");
    return 0;
  }
  output->ShallowCopy(poses[static_cast<size_t>(index)]);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), times[static_cast<size_t>(index)]);
  this->PoseIndex = index;
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegPoseSeriesToTimeSteps::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DefaultPoseIndex: " << this->DefaultPoseIndex << "\n";
  os << indent << "NumberOfTimeSteps: " << this->TimeValues.size() << "\n";
  os << indent << "PoseIndex: " << this->PoseIndex << "\n";
}
