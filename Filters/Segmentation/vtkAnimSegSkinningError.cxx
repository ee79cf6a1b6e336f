#include "vtkAnimSegSkinningError.h"

#include "AnimSegLabelArrays.h"
#include "AnimSegMeshTopology.h"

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

/// The figures of one execution.
struct vtkAnimSegSkinningError::vtkEvaluation
{
  vtkIdType NumberOfPoints = 0;
  int NumberOfFrames = 0;
  animseg::SkinningErrorResult Result;
  animseg::SkinningWeights Weights; // Smooth only
};

namespace
{
/// Port 1: one row of the headline figures.
void FillSummaryTable(vtkTable* summary, const animseg::SkinningErrorResult& result,
  vtkIdType numberOfPoints, int numberOfFrames, bool smooth, int fit)
{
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
  addInt("NumberOfPoints", static_cast<int>(numberOfPoints));
  addInt("NumberOfFrames", numberOfFrames);
  addInt("NumberOfSegments", result.NumberOfSegments);
  addInt("Smooth", smooth ? 1 : 0);
  addInt("Fit", fit);
}

/// The factor from raw to scale-free errors (2 / the rest pose's bounding-box diagonal).
double ScaleFreeFactor(const animseg::SkinningErrorResult& result)
{
  return result.BoundingBoxDiagonal > 0.0 ? 2.0 / result.BoundingBoxDiagonal : 0.0;
}

/// Port 2: one row per frame.
void FillFrameTable(vtkTable* table, const animseg::SkinningErrorResult& result, int k)
{
  const double toScaleFree = ScaleFreeFactor(result);
  auto frameId = IntColumn("Frame", k);
  auto frameERMS = Column("ERMS", k);
  auto frameScaleFree = Column("ScaleFreeERMS", k);
  for (int f = 0; f < k; ++f)
  {
    frameId->SetValue(f, f);
    frameERMS->SetValue(f, result.FrameERMS[f]);
    frameScaleFree->SetValue(f, result.FrameERMS[f] * toScaleFree);
  }
  table->AddColumn(frameId);
  table->AddColumn(frameERMS);
  table->AddColumn(frameScaleFree);
}

/// Port 3: one row per segment.
void FillSegmentTable(vtkTable* table, const animseg::SkinningErrorResult& result)
{
  const double toScaleFree = ScaleFreeFactor(result);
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
  table->AddColumn(segmentId);
  table->AddColumn(segmentSize);
  table->AddColumn(segmentERMS);
  table->AddColumn(segmentScaleFree);
}
} // namespace

//------------------------------------------------------------------------------
bool vtkAnimSegSkinningError::PrepareOutputs()
{
  if (!this->ErrorArrayName || !*this->ErrorArrayName)
  {
    vtkErrorMacro(<< "ErrorArrayName is empty");
    return false;
  }
  if (!this->SegmentArrayName || !*this->SegmentArrayName)
  {
    vtkErrorMacro(<< "SegmentArrayName is empty");
    return false;
  }
  for (vtkTable* table : { this->GetSummaryTable(), this->GetFrameTable(), this->GetSegmentTable() })
  {
    if (!table)
    {
      vtkErrorMacro(<< "no output table");
      return false;
    }
    table->Initialize();
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegSkinningError::Evaluate(
  const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkEvaluation& evaluation)
{
  // Labels: the first pose's array.
  vtkPolyData* first = poses[0];
  std::string fault;
  vtkDataArray* array =
    AnimSegLabelArrays::GetLabelArray(first, 0, this->SegmentArrayName, fault);
  animseg::Labels labels;
  if (!array || !AnimSegLabelArrays::ToLabels(array, first, 0, this->SegmentArrayName, labels, fault))
  {
    vtkErrorMacro(<< fault);
    return false;
  }

  // Geometry.
  const int threads = this->GetResolvedNumberOfThreads();
  const animseg::Points restPoints = vtkAnimSegEigen::ToPoints(rest->GetPoints());
  const animseg::PoseList frames = vtkAnimSegEigen::ToPoseList(poses, threads);
  evaluation.NumberOfPoints = first->GetNumberOfPoints();
  evaluation.NumberOfFrames = static_cast<int>(poses.size());
  this->UpdateProgress(0.3);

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
      AnimSegMeshTopology::Of(first)->GetTriangles(), options, evaluation.Result,
      evaluation.Weights);
  }
  else
  {
    animseg::SkinningErrorOptions options;
    options.Fit = fit;
    options.NumberOfThreads = threads;
    status = animseg::ComputeSkinningError(restPoints, frames, labels, options, evaluation.Result);
  }
  if (!status)
  {
    vtkErrorMacro(<< status.Message());
    return false;
  }
  this->UpdateProgress(0.9);
  return true;
}

//------------------------------------------------------------------------------
void vtkAnimSegSkinningError::WritePointArrays(
  const vtkEvaluation& evaluation, vtkMultiBlockDataSet* output)
{
  const animseg::SkinningErrorResult& result = evaluation.Result;
  const animseg::SkinningWeights& weights = evaluation.Weights;
  vtkSmartPointer<vtkDoubleArray> error =
    vtkAnimSegEigen::ToDoubleArray(result.PointERMS, this->ErrorArrayName);
  vtkSmartPointer<vtkIntArray> bones;
  vtkSmartPointer<vtkDoubleArray> blend;
  if (this->Smooth)
  {
    bones = vtkSmartPointer<vtkIntArray>::New();
    bones->SetName("SkinningBones");
    bones->SetNumberOfComponents(this->MaxInfluences);
    bones->SetNumberOfTuples(evaluation.NumberOfPoints);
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
}

//------------------------------------------------------------------------------
int vtkAnimSegSkinningError::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkMultiBlockDataSet* output)
{
  this->LastERMS = this->LastScaleFreeERMS = this->LastMaxError = 0.0;
  vtkEvaluation evaluation;
  if (!this->PrepareOutputs() || !this->Evaluate(poses, rest, evaluation))
  {
    return 0;
  }
  // Port 0: the shared per-point arrays and the headline figures; ports 1-3: the tables.
  this->WritePointArrays(evaluation, output);
  const animseg::SkinningErrorResult& result = evaluation.Result;
  FillSummaryTable(this->GetSummaryTable(), result, evaluation.NumberOfPoints,
    evaluation.NumberOfFrames, this->Smooth, this->Fit);
  FillFrameTable(this->GetFrameTable(), result, evaluation.NumberOfFrames);
  FillSegmentTable(this->GetSegmentTable(), result);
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
