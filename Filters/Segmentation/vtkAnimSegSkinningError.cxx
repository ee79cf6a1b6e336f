#include "vtkAnimSegSkinningError.h"

#include "AnimSegLabelArrays.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include "animseg/SkinningError.h"

#include <cmath>

vtkStandardNewMacro(vtkAnimSegSkinningError);

namespace
{
vtkSmartPointer<vtkDoubleArray> Column(const char* name, vtkIdType rows)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(rows);
  return a;
}

vtkSmartPointer<vtkIntArray> IntColumn(const char* name, vtkIdType rows)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(rows);
  return a;
}
} // namespace

//------------------------------------------------------------------------------
vtkAnimSegSkinningError::vtkAnimSegSkinningError()
{
  this->UseRestPosePort();
  this->SetNumberOfOutputPorts(4);
  this->SetSegmentArrayName("SegmentId");
  this->SetErrorArrayName("SkinningError");
}

vtkAnimSegSkinningError::~vtkAnimSegSkinningError()
{
  this->SetSegmentArrayName(nullptr);
  this->SetErrorArrayName(nullptr);
}

int vtkAnimSegSkinningError::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    return this->Superclass::FillOutputPortInformation(port, info);
  }
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
  return 1;
}

vtkTable* vtkAnimSegSkinningError::GetSummaryTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

vtkTable* vtkAnimSegSkinningError::GetFrameTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(2));
}

vtkTable* vtkAnimSegSkinningError::GetSegmentTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(3));
}

//------------------------------------------------------------------------------
int vtkAnimSegSkinningError::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkMultiBlockDataSet* output)
{
  this->LastERMS = this->LastScaleFreeERMS = this->LastMaxError = 0.0;
  if (!this->ErrorArrayName || !*this->ErrorArrayName)
  {
    vtkErrorMacro(<< "ErrorArrayName is empty");
    return 0;
  }
  if (!this->SegmentArrayName || !*this->SegmentArrayName)
  {
    vtkErrorMacro(<< "SegmentArrayName is empty");
    return 0;
  }
  vtkTable* tables[3] = { this->GetSummaryTable(), this->GetFrameTable(),
    this->GetSegmentTable() };
  for (vtkTable* table : tables)
  {
    if (!table)
    {
      vtkErrorMacro(<< "no output table");
      return 0;
    }
    table->Initialize();
  }

  // Labels: the first pose's array.
  vtkPolyData* first = poses[0];
  const vtkIdType n = first->GetNumberOfPoints();
  std::string fault;
  vtkDataArray* array =
    AnimSegLabelArrays::GetLabelArray(first, 0, this->SegmentArrayName, fault);
  animseg::Labels labels;
  if (!array || !AnimSegLabelArrays::ToLabels(array, first, 0, this->SegmentArrayName, labels, fault))
  {
    vtkErrorMacro(<< fault);
    return 0;
  }

  // Geometry.
  const int threads = this->GetResolvedNumberOfThreads();
  const animseg::Points restPoints = vtkAnimSegEigen::ToPoints(rest->GetPoints());
  const int k = static_cast<int>(poses.size());
  const animseg::PoseList frames = vtkAnimSegEigen::ToPoseList(poses, threads);
  this->UpdateProgress(0.3);

  animseg::SkinningErrorResult result;
  animseg::SkinningWeights weights;
  const animseg::SkinningFit fit =
    this->Fit == RIGID ? animseg::SkinningFit::Rigid : animseg::SkinningFit::Affine;
  animseg::Status status = animseg::Status::Ok();
  if (this->Smooth)
  {
    animseg::SmoothSkinningOptions options;
    options.Fit = fit;
    options.MaxInfluences = this->MaxInfluences;
    options.NumberOfThreads = threads;
    status = animseg::ComputeSmoothSkinningError(restPoints, frames, labels,
      vtkAnimSegEigen::ToTriangles(first), options, result, weights);
  }
  else
  {
    animseg::SkinningErrorOptions options;
    options.Fit = fit;
    options.NumberOfThreads = threads;
    status = animseg::ComputeSkinningError(restPoints, frames, labels, options, result);
  }
  if (!status)
  {
    vtkErrorMacro(<< status.Message());
    return 0;
  }
  this->UpdateProgress(0.9);

  // Port 0: the shared per-point arrays and the headline figures.
  vtkSmartPointer<vtkDoubleArray> error =
    vtkAnimSegEigen::ToDoubleArray(result.PointERMS, this->ErrorArrayName);
  vtkSmartPointer<vtkIntArray> bones;
  vtkSmartPointer<vtkDoubleArray> blend;
  if (this->Smooth)
  {
    bones = vtkSmartPointer<vtkIntArray>::New();
    bones->SetName("SkinningBones");
    bones->SetNumberOfComponents(this->MaxInfluences);
    bones->SetNumberOfTuples(n);
    std::copy(weights.Bones.data(), weights.Bones.data() + weights.Bones.size(),
      bones->GetPointer(0));
    blend = vtkAnimSegEigen::ToDoubleArray(weights.Weights, "SkinningWeights");
  }
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(output))
  {
    pose->GetPointData()->AddArray(error);
    if (this->Smooth)
    {
      pose->GetPointData()->AddArray(bones);
      pose->GetPointData()->AddArray(blend);
    }
  }
  vtkNew<vtkDoubleArray> erms;
  erms->SetName("ERMS");
  erms->InsertNextValue(result.ERMS);
  output->GetFieldData()->AddArray(erms);
  vtkNew<vtkDoubleArray> scaleFree;
  scaleFree->SetName("ScaleFreeERMS");
  scaleFree->InsertNextValue(result.ScaleFreeERMS);
  output->GetFieldData()->AddArray(scaleFree);

  // Port 1: summary.
  const double toScaleFree =
    result.BoundingBoxDiagonal > 0.0 ? 2.0 / result.BoundingBoxDiagonal : 0.0;
  vtkTable* summary = tables[0];
  auto addValue = [summary](const char* name, double value) {
    auto c = Column(name, 1);
    c->SetValue(0, value);
    summary->AddColumn(c);
  };
  auto addInt = [summary](const char* name, int value) {
    auto c = IntColumn(name, 1);
    c->SetValue(0, value);
    summary->AddColumn(c);
  };
  addValue("ERMS", result.ERMS);
  addValue("ScaleFreeERMS", result.ScaleFreeERMS);
  addValue("MaxError", result.MaxError);
  addInt("MaxErrorPoint", result.MaxErrorVertex);
  addInt("MaxErrorFrame", result.MaxErrorFrame);
  addValue("BoundingBoxDiagonal", result.BoundingBoxDiagonal);
  addInt("NumberOfPoints", static_cast<int>(n));
  addInt("NumberOfFrames", k);
  addInt("NumberOfSegments", result.NumberOfSegments);
  addInt("Smooth", this->Smooth ? 1 : 0);
  addInt("Fit", this->Fit);

  // Port 2: per frame.
  auto frameId = IntColumn("Frame", k);
  auto frameERMS = Column("ERMS", k);
  auto frameScaleFree = Column("ScaleFreeERMS", k);
  for (int f = 0; f < k; ++f)
  {
    frameId->SetValue(f, f);
    frameERMS->SetValue(f, result.FrameERMS[f]);
    frameScaleFree->SetValue(f, result.FrameERMS[f] * toScaleFree);
  }
  tables[1]->AddColumn(frameId);
  tables[1]->AddColumn(frameERMS);
  tables[1]->AddColumn(frameScaleFree);

  // Port 3: per segment.
  const int s = result.NumberOfSegments;
  auto segmentId = IntColumn("SegmentId", s);
  auto segmentSize = IntColumn("NumberOfPoints", s);
  auto segmentERMS = Column("ERMS", s);
  auto segmentScaleFree = Column("ScaleFreeERMS", s);
  for (int i = 0; i < s; ++i)
  {
    segmentId->SetValue(i, i);
    segmentSize->SetValue(i, result.SegmentSize[i]);
    segmentERMS->SetValue(i, result.SegmentERMS[i]);
    segmentScaleFree->SetValue(i, result.SegmentERMS[i] * toScaleFree);
  }
  tables[2]->AddColumn(segmentId);
  tables[2]->AddColumn(segmentSize);
  tables[2]->AddColumn(segmentERMS);
  tables[2]->AddColumn(segmentScaleFree);

  this->LastERMS = result.ERMS;
  this->LastScaleFreeERMS = result.ScaleFreeERMS;
  this->LastMaxError = result.MaxError;
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegSkinningError::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Fit: " << (this->Fit == RIGID ? "Rigid" : "Affine") << "\n";
  os << indent << "Smooth: " << (this->Smooth ? "On" : "Off") << "\n";
  os << indent << "MaxInfluences: " << this->MaxInfluences << "\n";
  os << indent
     << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "(none)")
     << "\n";
  os << indent << "ErrorArrayName: " << (this->ErrorArrayName ? this->ErrorArrayName : "(none)")
     << "\n";
  os << indent << "ERMS: " << this->LastERMS << "\n";
  os << indent << "ScaleFreeERMS: " << this->LastScaleFreeERMS << "\n";
}
