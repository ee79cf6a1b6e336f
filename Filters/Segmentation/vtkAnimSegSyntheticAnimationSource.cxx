#include "vtkAnimSegSyntheticAnimationSource.h"

#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegPoseStreaming.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "animseg/SyntheticAnimation.h"

#include <algorithm>
#include <cstdio>
#include <string>

vtkStandardNewMacro(vtkAnimSegSyntheticAnimationSource);

namespace
{
/// Double-precision vtkPoints holding a copy of `points`.
vtkSmartPointer<vtkPoints> ToVTKPoints(const animseg::Points& points)
{
  vtkNew<vtkDoubleArray> data;
  data->SetNumberOfComponents(3);
  data->SetNumberOfTuples(points.rows());
  std::copy(points.data(), points.data() + points.size(), data->GetPointer(0));
  auto result = vtkSmartPointer<vtkPoints>::New();
  result->SetData(data);
  return result;
}

/// One triangle cell array for the whole series.
vtkSmartPointer<vtkCellArray> ToVTKTriangles(const animseg::Triangles& faces)
{
  const vtkIdType n = faces.rows();
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(n + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(3 * n);
  for (vtkIdType f = 0; f <= n; ++f)
  {
    offsets->SetValue(f, 3 * f);
  }
  for (vtkIdType i = 0; i < 3 * n; ++i)
  {
    connectivity->SetValue(i, faces.data()[i]);
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

std::string PoseName(int index, int count)
{
  const int digits = std::max(3, static_cast<int>(std::to_string(count - 1).size()));
  std::string number = std::to_string(index);
  return "pose_" + std::string(digits - number.size(), '0') + number;
}
} // namespace

/// The rig of the current properties and the VTK arrays every output shares.
struct vtkAnimSegSyntheticAnimationSource::vtkInternals
{
  animseg::SyntheticAnimation Rig; // no frames (GenerateSyntheticRig): O(#V)
  vtkSmartPointer<vtkCellArray> Cells;
  vtkSmartPointer<vtkIntArray> PartIds;
  vtkMTimeType BuiltAt = 0; // the source's modification time when the rig was made

  void Clear() { *this = vtkInternals(); }
};

//------------------------------------------------------------------------------
vtkAnimSegSyntheticAnimationSource::vtkAnimSegSyntheticAnimationSource()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
  this->SetTruePartIdArrayName("TruePartId");
}

//------------------------------------------------------------------------------
vtkAnimSegSyntheticAnimationSource::~vtkAnimSegSyntheticAnimationSource()
{
  this->SetTruePartIdArrayName(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkAnimSegSyntheticAnimationSource::GetShapeAsString()
{
  return this->Shape == CHAIN ? "Chain" : "Quadruped";
}

//------------------------------------------------------------------------------
vtkPolyData* vtkAnimSegSyntheticAnimationSource::GetRestPoseOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkAnimSegSyntheticAnimationSource::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkMultiBlockDataSet");
    return 1;
  }
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
    return 1;
  }
  return 0;
}

//------------------------------------------------------------------------------
bool vtkAnimSegSyntheticAnimationSource::UpdateRig()
{
  vtkInternals& cache = *this->Internals;
  if (cache.Cells && cache.BuiltAt == this->GetMTime())
  {
    return true;
  }
  cache.Clear();
  if (!this->TruePartIdArrayName || !*this->TruePartIdArrayName)
  {
    vtkErrorMacro(<< "TruePartIdArrayName is empty.");
    return false;
  }
  animseg::SyntheticAnimationParameters parameters;
  parameters.Shape =
    this->Shape == CHAIN ? animseg::SyntheticShape::Chain : animseg::SyntheticShape::Quadruped;
  parameters.NumberOfParts = this->NumberOfParts;
  parameters.NumberOfPoses = this->NumberOfPoses;
  parameters.Resolution = this->Resolution;
  parameters.NoiseAmplitude = this->NoiseAmplitude;
  parameters.BlendWidth = this->BlendWidth;
  parameters.Seed = static_cast<std::uint32_t>(this->Seed);
  const animseg::Status status =
    animseg::GenerateSyntheticRig(parameters, cache.Rig, this->NumberOfThreads);
  if (!status)
  {
    vtkErrorMacro(<< status.Message());
    cache.Clear();
    return false;
  }
  cache.Cells = ToVTKTriangles(cache.Rig.Faces);
  cache.PartIds = vtkSmartPointer<vtkIntArray>::New();
  cache.PartIds->SetName(this->TruePartIdArrayName);
  cache.PartIds->SetNumberOfValues(cache.Rig.TruePartId.size());
  std::copy(cache.Rig.TruePartId.data(), cache.Rig.TruePartId.data() + cache.Rig.TruePartId.size(),
    cache.PartIds->GetPointer(0));
  cache.BuiltAt = this->GetMTime();
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegSyntheticAnimationSource::RestPoseIsCurrent(vtkInformationVector* outputVector)
{
  vtkPolyData* rest = vtkPolyData::GetData(outputVector, 1);
  return rest && rest->GetNumberOfPoints() > 0 && rest->GetUpdateTime() > this->GetMTime() &&
    this->Internals->Cells && rest->GetPolys() == this->Internals->Cells;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkAnimSegSyntheticAnimationSource::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_NOT_GENERATED()))
  {
    // Streaming another frame leaves the rest pose as it is (same object, same modification time),
    // so that its consumers do not re-execute once per frame.
    const bool forFrames = request->Has(vtkExecutive::FROM_OUTPUT_PORT()) &&
      request->Get(vtkExecutive::FROM_OUTPUT_PORT()) == 0;
    if (this->StreamPoses && forFrames && this->RestPoseIsCurrent(outputVector))
    {
      outputVector->GetInformationObject(1)->Set(vtkDemandDrivenPipeline::DATA_NOT_GENERATED(), 1);
    }
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkAnimSegSyntheticAnimationSource::RequestInformation(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  if (!this->StreamPoses)
  {
    return 1;
  }
  if (!this->UpdateRig())
  {
    return 0;
  }
  vtkAnimSegPoseStreaming::AdvertisePoses(outInfo, this->Internals->Rig.Times);
  return 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegSyntheticAnimationSource::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  vtkPolyData* restOutput = vtkPolyData::GetData(outputVector, 1);
  if (!output || !restOutput)
  {
    vtkErrorMacro(<< "Missing output data objects.");
    return 0;
  }
  output->Initialize();
  if (!this->UpdateRig())
  {
    return 0;
  }
  const animseg::SyntheticAnimation& rig = this->Internals->Rig;
  vtkCellArray* cells = this->Internals->Cells;
  vtkIntArray* partIds = this->Internals->PartIds;

  if (!outputVector->GetInformationObject(1)->Get(vtkDemandDrivenPipeline::DATA_NOT_GENERATED()))
  {
    restOutput->Initialize();
    restOutput->SetPoints(ToVTKPoints(rig.Rest));
    restOutput->SetPolys(cells);
    restOutput->GetPointData()->AddArray(partIds);
  }

  // The frames: all of them, or the one a streaming consumer asks for.
  int first = 0, count = this->NumberOfPoses;
  if (this->StreamPoses)
  {
    first = vtkAnimSegPoseStreaming::GetRequestedPose(outInfo, rig.Times);
    count = 1;
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), rig.Times[first]);
  }
  output->SetNumberOfBlocks(static_cast<unsigned int>(count));
  animseg::Points frame;
  for (int f = first; f < first + count; ++f)
  {
    const animseg::Status status =
      animseg::GenerateSyntheticFrame(rig, f, frame, this->NumberOfThreads);
    if (!status)
    {
      vtkErrorMacro(<< status.Message());
      output->Initialize();
      return 0;
    }
    vtkNew<vtkPolyData> pose;
    pose->SetPoints(ToVTKPoints(frame));
    pose->SetPolys(cells);
    pose->GetPointData()->AddArray(partIds);
    vtkAnimSegPoseSeries::SetPoseTime(pose, rig.Times[f]);
    const unsigned int block = static_cast<unsigned int>(f - first);
    output->SetBlock(block, pose);
    output->GetMetaData(block)->Set(
      vtkCompositeDataSet::NAME(), PoseName(f, this->NumberOfPoses).c_str());
    this->UpdateProgress(static_cast<double>(f - first + 1) / count);
  }
  if (!this->StreamPoses)
  {
    this->Internals->Clear(); // the whole series is made: keep no second copy of the mesh
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegSyntheticAnimationSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shape: " << this->GetShapeAsString() << "\n";
  os << indent << "NumberOfParts: " << this->NumberOfParts << "\n";
  os << indent << "NumberOfPoses: " << this->NumberOfPoses << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "NoiseAmplitude: " << this->NoiseAmplitude << "\n";
  os << indent << "BlendWidth: " << this->BlendWidth << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "TruePartIdArrayName: "
     << (this->TruePartIdArrayName ? this->TruePartIdArrayName : "(none)") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "StreamPoses: " << (this->StreamPoses ? "On" : "Off") << "\n";
}
