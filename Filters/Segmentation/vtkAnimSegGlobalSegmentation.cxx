#include "vtkAnimSegGlobalSegmentation.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "animseg/GlobalSegmentation.h"

vtkStandardNewMacro(vtkAnimSegGlobalSegmentation);

//------------------------------------------------------------------------------
vtkAnimSegGlobalSegmentation::vtkAnimSegGlobalSegmentation()
{
  this->UseRestPosePort();
  this->SetSegmentArrayName("SegmentId");
}

vtkAnimSegGlobalSegmentation::~vtkAnimSegGlobalSegmentation()
{
  this->SetSegmentArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkAnimSegGlobalSegmentation::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkMultiBlockDataSet* output)
{
  if (!this->SegmentArrayName || !*this->SegmentArrayName)
  {
    vtkErrorMacro(<< "SegmentArrayName is empty");
    return 0;
  }
  const vtkIdType n = poses[0]->GetNumberOfPoints();
  if (this->NumberOfSegments > n)
  {
    vtkErrorMacro(<< "NumberOfSegments (" << this->NumberOfSegments << ") exceeds the number of "
                  << "points (" << n << ")");
    return 0;
  }
  const int threads = this->GetResolvedNumberOfThreads();
  const animseg::Points restPoints = vtkAnimSegEigen::ToPoints(rest->GetPoints());
  const animseg::PoseList frames = vtkAnimSegEigen::ToPoseList(poses, threads);
  const animseg::Triangles triangles = vtkAnimSegEigen::ToTriangles(poses[0]);
  this->UpdateProgress(0.2);

  animseg::GlobalSegmentationOptions options;
  options.Method = this->Method == SPECTRAL ? animseg::GlobalSegmentationMethod::Spectral
    : this->Method == BOTTOM_UP             ? animseg::GlobalSegmentationMethod::BottomUp
                                            : animseg::GlobalSegmentationMethod::KMeans;
  options.NumberOfSegments = this->NumberOfSegments;
  options.Connected = this->Connected;
  options.Seed = this->Seed;
  options.MaxIterations = this->MaxIterations;
  options.KMeansPlusPlus = this->KMeansPlusPlus;
  options.Restarts = this->Restarts;
  options.Feature = this->UseDisplacements ? animseg::TrajectoryFeature::Displacements
                                           : animseg::TrajectoryFeature::Positions;
  options.SampleFraction = this->SampleFraction;
  options.Affinity = this->RigidityAffinity ? animseg::SpectralAffinity::DistanceVariation
                                            : animseg::SpectralAffinity::TrajectoryDistance;
  options.NumberOfThreads = threads;
  animseg::Labels labels;
  const animseg::Status status =
    animseg::ComputeGlobalSegmentation(restPoints, frames, triangles, options, labels);
  if (!status)
  {
    vtkErrorMacro(<< status.Message());
    return 0;
  }
  this->UpdateProgress(0.9);

  vtkSmartPointer<vtkIntArray> segments =
    vtkAnimSegEigen::ToIntArray(labels, this->SegmentArrayName);
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(output))
  {
    pose->GetPointData()->AddArray(segments);
  }
  vtkNew<vtkIntArray> count;
  count->SetName("NumberOfSegments");
  count->InsertNextValue(labels.size() ? labels.maxCoeff() + 1 : 0);
  output->GetFieldData()->AddArray(count);
  vtkNew<vtkIntArray> disconnected;
  disconnected->SetName("NumberOfDisconnectedSegments");
  disconnected->InsertNextValue(
    animseg::CountDisconnectedSegments(static_cast<int>(n), triangles, labels));
  output->GetFieldData()->AddArray(disconnected);
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegGlobalSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* methods[] = { "KMeans", "Spectral", "BottomUp" };
  os << indent << "Method: " << methods[this->Method] << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "Connected: " << (this->Connected ? "On" : "Off") << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "KMeansPlusPlus: " << (this->KMeansPlusPlus ? "On" : "Off") << "\n";
  os << indent << "Restarts: " << this->Restarts << "\n";
  os << indent << "UseDisplacements: " << (this->UseDisplacements ? "On" : "Off") << "\n";
  os << indent << "SampleFraction: " << this->SampleFraction << "\n";
  os << indent << "RigidityAffinity: " << (this->RigidityAffinity ? "On" : "Off") << "\n";
  os << indent
     << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "(none)")
     << "\n";
}
