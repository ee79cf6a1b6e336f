#include "vtkAnimSegBoundaryRefinement.h"

#include "AnimSegLabelArrays.h"
#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "animseg/BoundaryRefinement.h"

#include <set>

vtkStandardNewMacro(vtkAnimSegBoundaryRefinement);

vtkAnimSegBoundaryRefinement::vtkAnimSegBoundaryRefinement()
{
  this->UseRestPosePort();
  this->SetInputArrayName("SegmentId");
  this->SetSegmentArrayName("SegmentId");
}

vtkAnimSegBoundaryRefinement::~vtkAnimSegBoundaryRefinement()
{
  this->SetInputArrayName(nullptr);
  this->SetSegmentArrayName(nullptr);
}

int vtkAnimSegBoundaryRefinement::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkMultiBlockDataSet* output)
{
  if (!this->SegmentArrayName || !*this->SegmentArrayName)
  {
    vtkErrorMacro(<< "SegmentArrayName is empty");
    return 0;
  }
  const vtkIdType n = poses[0]->GetNumberOfPoints();
  vtkDataArray* array =
    this->InputArrayName ? poses[0]->GetPointData()->GetArray(this->InputArrayName) : nullptr;
  if (!array)
  {
    vtkErrorMacro(<< "the first pose has no point array '"
                  << (this->InputArrayName ? this->InputArrayName : "")
                  << "' with the segmentation to refine");
    return 0;
  }
  if (array->GetNumberOfTuples() != n)
  {
    vtkErrorMacro(<< "the segmentation '" << this->InputArrayName << "' has "
                  << array->GetNumberOfTuples() << " values but the poses have " << n
                  << " points");
    return 0;
  }
  animseg::Labels labels;
  std::string error;
  if (!AnimSegLabelArrays::ToLabels(array, poses[0], 0, this->InputArrayName, labels, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const animseg::Points restPoints = vtkAnimSegEigen::ToPoints(rest->GetPoints());
  const int threads = this->GetResolvedNumberOfThreads();
  const animseg::PoseList frames = vtkAnimSegEigen::ToPoseList(poses, threads);
  const animseg::Triangles triangles = vtkAnimSegEigen::ToTriangles(poses[0]);
  this->UpdateProgress(0.2);

  animseg::BoundaryRefinementParameters parameters;
  parameters.MaximumIterations = this->MaximumNumberOfIterations;
  parameters.MaximumPassesPerRound = this->MaximumNumberOfPassesPerIteration;
  animseg::Labels refined;
  animseg::BoundaryRefinementResult result;
  const animseg::Status status = animseg::RefineBoundaries(
    restPoints, frames, triangles, labels, parameters, refined, result, threads);
  if (!status)
  {
    vtkErrorMacro(<< status.Message());
    return 0;
  }
  this->IterationsRun = result.Iterations;
  this->MovedVertices = result.MovedVertices;
  this->ErrorBefore = result.InitialError();
  this->ErrorAfter = result.FinalError();

  vtkSmartPointer<vtkIntArray> segments =
    vtkAnimSegEigen::ToIntArray(refined, this->SegmentArrayName);
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(output))
  {
    pose->GetPointData()->AddArray(segments);
  }
  vtkFieldData* fd = output->GetFieldData();
  auto addInt = [fd](const char* name, int value) {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    fd->AddArray(a);
  };
  auto addDouble = [fd](const char* name, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    fd->AddArray(a);
  };
  const std::set<int> ids(refined.data(), refined.data() + refined.size());
  addInt("NumberOfSegments", static_cast<int>(ids.size()));
  addInt("RefinementIterations", result.Iterations);
  addInt("RefinementMoves", result.MovedVertices);
  addDouble("RefinementErrorBefore", result.InitialError());
  addDouble("RefinementErrorAfter", result.FinalError());
  return 1;
}

void vtkAnimSegBoundaryRefinement::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumNumberOfIterations: " << this->MaximumNumberOfIterations << "\n";
  os << indent << "MaximumNumberOfPassesPerIteration: " << this->MaximumNumberOfPassesPerIteration
     << "\n";
  os << indent << "InputArrayName: " << (this->InputArrayName ? this->InputArrayName : "(none)")
     << "\n";
  os << indent
     << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "(none)")
     << "\n";
  os << indent << "IterationsRun: " << this->IterationsRun << "\n";
  os << indent << "MovedVertices: " << this->MovedVertices << "\n";
  os << indent << "ErrorBefore: " << this->ErrorBefore << "\n";
  os << indent << "ErrorAfter: " << this->ErrorAfter << "\n";
}
