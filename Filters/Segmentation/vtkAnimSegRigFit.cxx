#include "vtkAnimSegRigFit.h"

#include "AnimSegMeshTopology.h"
#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include "animseg/RigFit.h"

#include <Eigen/Geometry>

#include <cmath>

vtkStandardNewMacro(vtkAnimSegRigFit);

namespace
{
template <class Array>
vtkSmartPointer<Array> Column(const char* name, vtkIdType rows)
{
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  a->SetNumberOfValues(rows);
  return a;
}

void AddFieldValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
} // namespace

//------------------------------------------------------------------------------
vtkAnimSegRigFit::vtkAnimSegRigFit()
{
  this->UseRestPosePort();
  this->SetNumberOfOutputPorts(3);
  this->SetSegmentArrayName("SegmentId");
}

vtkAnimSegRigFit::~vtkAnimSegRigFit()
{
  this->SetSegmentArrayName(nullptr);
}

int vtkAnimSegRigFit::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

vtkPolyData* vtkAnimSegRigFit::GetRestMesh()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkTable* vtkAnimSegRigFit::GetBoneTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

vtkTable* vtkAnimSegRigFit::GetTransformTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(2));
}

//------------------------------------------------------------------------------
int vtkAnimSegRigFit::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  this->LastERMS = this->LastScaleFreeERMS = this->LastInitialERMS = 0.0;
  this->LastNumberOfBones = 0;
  std::vector<vtkPolyData*> poses;
  vtkPolyData* rest = nullptr;
  if (!this->PrepareInput(inputVector, poses, rest))
  {
    return 0;
  }
  this->UpdateProgress(0.0);
  if (!this->ExecuteSeries(poses, rest, nullptr))
  {
    this->GetRestMesh()->Initialize();
    this->GetBoneTable()->Initialize();
    this->GetTransformTable()->Initialize();
    return 0;
  }
  this->UpdateProgress(1.0);
  ++this->ExecutionCount;
  return 1;
}

/// The fit of one execution: the segmentation it rigged and the rig.
struct vtkAnimSegRigFit::vtkFit
{
  animseg::Labels Labels;
  animseg::RigFitResult Rig;
  vtkIdType NumberOfPoints = 0;
  int NumberOfFrames = 0;
};

//------------------------------------------------------------------------------
bool vtkAnimSegRigFit::PrepareOutputs()
{
  vtkPolyData* mesh = this->GetRestMesh();
  vtkTable* boneTable = this->GetBoneTable();
  vtkTable* transformTable = this->GetTransformTable();
  if (!mesh || !boneTable || !transformTable)
  {
    vtkErrorMacro(<< "no output data object");
    return false;
  }
  mesh->Initialize();
  boneTable->Initialize();
  transformTable->Initialize();
  if (!this->SegmentArrayName || !*this->SegmentArrayName)
  {
    vtkErrorMacro(<< "SegmentArrayName is empty");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegRigFit::ReadSegments(vtkPolyData* first, vtkFit& fit)
{
  const vtkIdType n = first->GetNumberOfPoints();
  vtkDataArray* array = first->GetPointData()->GetArray(this->SegmentArrayName);
  if (!array)
  {
    vtkErrorMacro(<< vtkAnimSegPoseSeries::DescribePose(first, 0) << " has no point array '"
                  << this->SegmentArrayName
                  << "' with the segmentation to rig (run vtkAnimSegSegmentation first)");
    return false;
  }
  if (array->GetNumberOfComponents() != 1 || array->GetNumberOfTuples() != n)
  {
    vtkErrorMacro(<< "the segment array '" << this->SegmentArrayName << "' has "
                  << array->GetNumberOfComponents() << " components and "
                  << array->GetNumberOfTuples() << " values, expected 1 component and " << n
                  << " values");
    return false;
  }
  fit.NumberOfPoints = n;
  animseg::Labels& labels = fit.Labels;
  labels.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double x = array->GetComponent(i, 0);
    if (!(x >= 0.0) || x != std::floor(x) || x > 2147483647.0)
    {
      vtkErrorMacro(<< "the segment array '" << this->SegmentArrayName << "' has the value " << x
                    << " at point " << i << " (segment ids must be non-negative integers)");
      return false;
    }
    labels[i] = static_cast<int>(x);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegRigFit::ComputeRig(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkFit& fit)
{
  const int threads = this->GetResolvedNumberOfThreads();
  const animseg::Points restPoints = vtkAnimSegEigen::ToPoints(rest->GetPoints());
  const animseg::PoseList frames = vtkAnimSegEigen::ToPoseList(poses, threads);
  fit.NumberOfFrames = static_cast<int>(frames.size());
  this->UpdateProgress(0.2);

  animseg::RigFitOptions options;
  options.MaxInfluences = this->MaxInfluences;
  options.NumberOfIterations = this->NumberOfIterations;
  options.RootSegment = this->RootSegment;
  options.NumberOfBones = this->NumberOfBones;
  options.NumberOfThreads = threads;
  const animseg::Status status = animseg::FitRig(restPoints, frames,
    AnimSegMeshTopology::Of(poses[0])->GetTriangles(), fit.Labels, options, fit.Rig);
  if (!status)
  {
    vtkErrorMacro(<< status.Message());
    return false;
  }
  this->UpdateProgress(0.9);
  return true;
}

//------------------------------------------------------------------------------
void vtkAnimSegRigFit::WriteRestMesh(vtkPolyData* rest, const vtkFit& fit)
{
  // The rest mesh with the weights in 4 slots.
  vtkPolyData* mesh = this->GetRestMesh();
  const animseg::RigFitResult& rig = fit.Rig;
  const vtkIdType n = fit.NumberOfPoints;
  mesh->ShallowCopy(rest);
  vtkNew<vtkIntArray> jointIndices;
  jointIndices->SetName("JointIndices");
  jointIndices->SetNumberOfComponents(4);
  jointIndices->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> jointWeights;
  jointWeights->SetName("JointWeights");
  jointWeights->SetNumberOfComponents(4);
  jointWeights->SetNumberOfTuples(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    for (int i = 0; i < 4; ++i)
    {
      const bool used = i < this->MaxInfluences && rig.Weights.Bones(v, i) >= 0;
      jointIndices->SetTypedComponent(v, i, used ? rig.Weights.Bones(v, i) : -1);
      jointWeights->SetTypedComponent(
        v, i, used ? static_cast<float>(rig.Weights.Weights(v, i)) : 0.0f);
    }
  }
  mesh->GetPointData()->AddArray(jointIndices);
  mesh->GetPointData()->AddArray(jointWeights);
  mesh->GetPointData()->AddArray(vtkAnimSegEigen::ToIntArray(fit.Labels, this->SegmentArrayName));
  vtkNew<vtkFieldData> fieldData;
  AddFieldValue(fieldData, "ERMS", rig.Error.ERMS);
  AddFieldValue(fieldData, "ScaleFreeERMS", rig.Error.ScaleFreeERMS);
  AddFieldValue(fieldData, "NumberOfBones", rig.NumberOfBones);
  mesh->SetFieldData(fieldData);
  // The rest pose's source travels along, so that a writer can refuse to overwrite it.
  const std::string restFile = vtkAnimSegPoseSeries::GetPoseFileName(rest);
  if (!restFile.empty())
  {
    vtkAnimSegPoseSeries::SetPoseFileName(mesh, restFile);
  }
}

//------------------------------------------------------------------------------
void vtkAnimSegRigFit::WriteBoneTable(const vtkFit& fit)
{
  vtkTable* boneTable = this->GetBoneTable();
  const animseg::RigFitResult& rig = fit.Rig;
  const int bones = rig.NumberOfBones;
  auto boneId = Column<vtkIntArray>("Bone", bones);
  auto parent = Column<vtkIntArray>("Parent", bones);
  auto segment = Column<vtkIntArray>("SegmentId", bones);
  vtkSmartPointer<vtkDoubleArray> joint[3] = { Column<vtkDoubleArray>("JointX", bones),
    Column<vtkDoubleArray>("JointY", bones), Column<vtkDoubleArray>("JointZ", bones) };
  for (int b = 0; b < bones; ++b)
  {
    boneId->SetValue(b, b);
    parent->SetValue(b, rig.Parent[b]);
    segment->SetValue(b, rig.BoneSegment[b]);
    for (int c = 0; c < 3; ++c)
    {
      joint[c]->SetValue(b, rig.Joints(b, c));
    }
  }
  boneTable->AddColumn(boneId);
  boneTable->AddColumn(parent);
  boneTable->AddColumn(segment);
  for (auto& column : joint)
  {
    boneTable->AddColumn(column);
  }
}

//------------------------------------------------------------------------------
void vtkAnimSegRigFit::WriteTransformTable(const std::vector<vtkPolyData*>& poses, const vtkFit& fit)
{
  // Per bone and frame, the rotation as a unit quaternion and the translation.
  vtkTable* transformTable = this->GetTransformTable();
  const animseg::RigFitResult& rig = fit.Rig;
  const int bones = rig.NumberOfBones;
  const int k = fit.NumberOfFrames;
  const vtkIdType rows = static_cast<vtkIdType>(bones) * k;
  auto rowBone = Column<vtkIntArray>("Bone", rows);
  auto rowFrame = Column<vtkIntArray>("Frame", rows);
  auto time = Column<vtkDoubleArray>("Time", rows);
  const char* names[7] = { "QX", "QY", "QZ", "QW", "TX", "TY", "TZ" };
  vtkSmartPointer<vtkDoubleArray> values[7];
  for (int c = 0; c < 7; ++c)
  {
    values[c] = Column<vtkDoubleArray>(names[c], rows);
  }
  for (int b = 0; b < bones; ++b)
  {
    for (int f = 0; f < k; ++f)
    {
      const vtkIdType row = static_cast<vtkIdType>(b) * k + f;
      const animseg::Transform34& t = rig.Transforms[static_cast<size_t>(row)];
      const Eigen::Quaterniond q(Eigen::Matrix3d(t.leftCols<3>()));
      rowBone->SetValue(row, b);
      rowFrame->SetValue(row, f);
      time->SetValue(row, vtkAnimSegPoseSeries::GetPoseTime(poses[f], f));
      const double v[7] = { q.x(), q.y(), q.z(), q.w(), t(0, 3), t(1, 3), t(2, 3) };
      for (int c = 0; c < 7; ++c)
      {
        values[c]->SetValue(row, v[c]);
      }
    }
  }
  transformTable->AddColumn(rowBone);
  transformTable->AddColumn(rowFrame);
  transformTable->AddColumn(time);
  for (auto& column : values)
  {
    transformTable->AddColumn(column);
  }
}

//------------------------------------------------------------------------------
int vtkAnimSegRigFit::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkMultiBlockDataSet*)
{
  vtkFit fit;
  if (!this->PrepareOutputs() || !this->ReadSegments(poses[0], fit) || !this->ComputeRig(poses, rest, fit))
  {
    return 0;
  }
  // Port 0: the skinned rest mesh; port 1: the bones; port 2: the transforms.
  this->WriteRestMesh(rest, fit);
  this->WriteBoneTable(fit);
  this->WriteTransformTable(poses, fit);
  this->LastERMS = fit.Rig.Error.ERMS;
  this->LastScaleFreeERMS = fit.Rig.Error.ScaleFreeERMS;
  this->LastInitialERMS = fit.Rig.IterationERMS.front();
  this->LastNumberOfBones = fit.Rig.NumberOfBones;
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegRigFit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxInfluences: " << this->MaxInfluences << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "RootSegment: " << this->RootSegment << "\n";
  os << indent << "NumberOfBones: " << this->NumberOfBones << "\n";
  os << indent
     << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "(none)")
     << "\n";
  os << indent << "ERMS: " << this->LastERMS << "\n";
  os << indent << "ScaleFreeERMS: " << this->LastScaleFreeERMS << "\n";
}
