#include "vtkAnimSegSyntheticAnimationSource.h"

#include "vtkAnimSegPoseSeries.h"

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

//------------------------------------------------------------------------------
vtkAnimSegSyntheticAnimationSource::vtkAnimSegSyntheticAnimationSource()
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
int vtkAnimSegSyntheticAnimationSource::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  vtkPolyData* restOutput = vtkPolyData::GetData(outputVector, 1);
  if (!output || !restOutput)
  {
    vtkErrorMacro(<< "Missing output data objects.");
    return 0;
  }
  if (!this->TruePartIdArrayName || !*this->TruePartIdArrayName)
  {
    vtkErrorMacro(<< "TruePartIdArrayName is empty.");
    return 0;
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

  animseg::SyntheticAnimation rig;
  animseg::Status status =
    animseg::GenerateSyntheticRig(parameters, rig, this->NumberOfThreads);
  if (!status)
  {
    vtkErrorMacro(<< status.Message());
    return 0;
  }

  vtkSmartPointer<vtkCellArray> cells = ToVTKTriangles(rig.Faces);
  vtkNew<vtkIntArray> partIds;
  partIds->SetName(this->TruePartIdArrayName);
  partIds->SetNumberOfValues(rig.TruePartId.size());
  std::copy(rig.TruePartId.data(), rig.TruePartId.data() + rig.TruePartId.size(),
    partIds->GetPointer(0));

  restOutput->Initialize();
  restOutput->SetPoints(ToVTKPoints(rig.Rest));
  restOutput->SetPolys(cells);
  restOutput->GetPointData()->AddArray(partIds);

  output->Initialize();
  output->SetNumberOfBlocks(static_cast<unsigned int>(this->NumberOfPoses));
  animseg::Points frame;
  for (int f = 0; f < this->NumberOfPoses; ++f)
  {
    status = animseg::GenerateSyntheticFrame(rig, f, frame, this->NumberOfThreads);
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
    const unsigned int block = static_cast<unsigned int>(f);
    output->SetBlock(block, pose);
    output->GetMetaData(block)->Set(
      vtkCompositeDataSet::NAME(), PoseName(f, this->NumberOfPoses).c_str());
    this->UpdateProgress(static_cast<double>(f + 1) / this->NumberOfPoses);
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
}
