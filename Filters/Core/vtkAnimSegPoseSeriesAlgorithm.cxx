#include "vtkAnimSegPoseSeriesAlgorithm.h"

#include "vtkAnimSegPoseSeries.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTrivialProducer.h"

#include "animseg/Threads.h"

#include <algorithm>
#include <sstream>

//------------------------------------------------------------------------------
vtkAnimSegPoseSeriesAlgorithm::vtkAnimSegPoseSeriesAlgorithm()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkAnimSegPoseSeriesAlgorithm::~vtkAnimSegPoseSeriesAlgorithm() = default;

//------------------------------------------------------------------------------
void vtkAnimSegPoseSeriesAlgorithm::UseRestPosePort()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
void vtkAnimSegPoseSeriesAlgorithm::SetRestPoseConnection(vtkAlgorithmOutput* output)
{
  if (this->GetNumberOfInputPorts() < 2)
  {
    vtkErrorMacro(<< this->GetClassName() << " does not use a rest pose");
    return;
  }
  this->SetInputConnection(1, output);
}

//------------------------------------------------------------------------------
void vtkAnimSegPoseSeriesAlgorithm::SetRestPoseData(vtkPolyData* rest)
{
  if (this->GetNumberOfInputPorts() < 2)
  {
    vtkErrorMacro(<< this->GetClassName() << " does not use a rest pose");
    return;
  }
  this->SetInputDataObject(1, rest);
}

//------------------------------------------------------------------------------
void vtkAnimSegPoseSeriesAlgorithm::SetGlobalNumberOfThreads(int numberOfThreads)
{
  animseg::SetNumberOfThreads(numberOfThreads);
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseSeriesAlgorithm::GetGlobalNumberOfThreads()
{
  return animseg::GetNumberOfThreads();
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseSeriesAlgorithm::GetMaximumNumberOfThreads()
{
  return animseg::MaximumThreadCount;
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseSeriesAlgorithm::GetResolvedNumberOfThreads() const
{
  return animseg::ResolveThreadCount(this->NumberOfThreads);
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseSeriesAlgorithm::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
    return 1;
  }
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return 0;
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseSeriesAlgorithm::PrepareInput(vtkInformationVector** inputVector,
  std::vector<vtkPolyData*>& poses, vtkPolyData*& rest)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  rest = nullptr;
  bool restFromPort = false;
  if (this->GetNumberOfInputPorts() > 1 && this->GetNumberOfInputConnections(1) > 0)
  {
    rest = vtkPolyData::GetData(inputVector[1], 0);
    restFromPort = true;
    if (!rest)
    {
      vtkErrorMacro(<< "the rest pose on input port 1 is not a vtkPolyData");
      return 0;
    }
  }

  poses = vtkAnimSegPoseSeries::CollectPoses(input);
  const int minimumPoses = this->GetMinimumNumberOfPoses();
  const bool geometry = this->NeedsGeometry();
  // The tree's own time too: a block set or removed at its top level modifies only the tree.
  const vtkMTimeType time = std::max(
    input ? input->GetMTime() : 0, vtkAnimSegPoseSeries::GetModificationTime(poses, rest));
  const ValidatedInput& last = this->LastValidated;
  const bool validated = input && last.Input == input && last.Poses == poses && last.Rest == rest &&
    last.Time == time && last.MinimumNumberOfPoses == minimumPoses &&
    (last.Geometry || !geometry);
  if (!validated)
  {
    this->LastValidated = ValidatedInput();
    const std::string fault =
      vtkAnimSegPoseSeries::Validate(input, rest, minimumPoses, geometry);
    if (!fault.empty())
    {
      vtkErrorMacro(<< fault);
      return 0;
    }
    this->LastValidated = { input, poses, rest, time, minimumPoses, geometry };
  }
  if (this->GetNumberOfInputPorts() > 1 && !restFromPort)
  {
    if (this->RestPoseIndex >= static_cast<int>(poses.size()))
    {
      vtkErrorMacro(<< "RestPoseIndex " << this->RestPoseIndex << " is out of range: the series has "
                    << poses.size() << " poses");
      return 0;
    }
    rest = poses[static_cast<size_t>(this->RestPoseIndex)];
  }

  return 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseSeriesAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  if (!output)
  {
    vtkErrorMacro(<< "no output data object");
    return 0;
  }
  std::vector<vtkPolyData*> poses;
  vtkPolyData* rest = nullptr;
  if (!this->PrepareInput(inputVector, poses, rest))
  {
    return 0;
  }

  vtkSmartPointer<vtkMultiBlockDataSet> copy;
  copy.TakeReference(vtkAnimSegPoseSeries::CopySeries(input));
  output->ShallowCopy(copy);

  this->UpdateProgress(0.0);
  const int ok = this->ExecuteSeries(poses, rest, output);
  if (!ok)
  {
    output->Initialize();
    return 0;
  }
  this->UpdateProgress(1.0);
  ++this->ExecutionCount;
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegPoseSeriesAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "RestPoseIndex: " << this->RestPoseIndex << "\n";
  os << indent << "ExecutionCount: " << this->ExecutionCount << "\n";
}
