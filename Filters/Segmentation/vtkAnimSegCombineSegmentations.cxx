#include "vtkAnimSegCombineSegmentations.h"

#include "AnimSegLabelArrays.h"
#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkCellArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "animseg/MeshTopology.h"
#include "animseg/OverSegmentation.h"

#include <sstream>

vtkStandardNewMacro(vtkAnimSegCombineSegmentations);

//------------------------------------------------------------------------------
vtkAnimSegCombineSegmentations::vtkAnimSegCombineSegmentations()
{
  this->SetNumberOfInputPorts(2);
  this->SetSegmentArrayName("SegmentId");
}

//------------------------------------------------------------------------------
vtkAnimSegCombineSegmentations::~vtkAnimSegCombineSegmentations()
{
  this->SetSegmentArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkAnimSegCombineSegmentations::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0 || port == 1)
  {
    info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
    return 1;
  }
  return 0;
}

namespace
{
/// The segmentation shared by the poses of one input, or false with `error`.
bool ReadSegmentation(const std::vector<vtkPolyData*>& poses, int input, const char* name,
  animseg::Labels& labels, std::string& error)
{
  vtkDataArray* first = AnimSegLabelArrays::GetLabelArray(poses[0], 0, name, error);
  if (!first || !AnimSegLabelArrays::ToLabels(first, poses[0], 0, name, labels, error))
  {
    error = "input " + std::to_string(input) + ": " + error;
    return false;
  }
  for (size_t p = 1; p < poses.size(); ++p)
  {
    vtkDataArray* a = AnimSegLabelArrays::GetLabelArray(poses[p], static_cast<int>(p), name, error);
    if (!a)
    {
      error = "input " + std::to_string(input) + ": " + error;
      return false;
    }
    if (a == first)
    {
      continue;
    }
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      if (a->GetComponent(i, 0) != labels[i])
      {
        std::ostringstream msg;
        msg << "input " << input << ": " << vtkAnimSegPoseSeries::DescribePose(poses[p], static_cast<int>(p))
            << " carries a different '" << name << "' than pose 0 (at point " << i
            << "): each input must carry one segmentation shared by its poses";
        error = msg.str();
        return false;
      }
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
int vtkAnimSegCombineSegmentations::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  vtkDataObject* inputs[2] = { vtkDataObject::GetData(inputVector[0], 0),
    vtkDataObject::GetData(inputVector[1], 0) };
  if (!output)
  {
    vtkErrorMacro(<< "no output data object");
    return 0;
  }
  if (!inputs[1])
  {
    vtkErrorMacro(<< "the second animation (input port 1) is missing");
    return 0;
  }
  std::vector<vtkPolyData*> poses[2];
  for (int i = 0; i < 2; ++i)
  {
    const std::string fault = vtkAnimSegPoseSeries::Validate(inputs[i], nullptr, 1, false);
    if (!fault.empty())
    {
      vtkErrorMacro(<< "input " << i << ": " << fault);
      return 0;
    }
    poses[i] = vtkAnimSegPoseSeries::CollectPoses(inputs[i]);
  }
  // Same mesh: point count and triangles.
  vtkPolyData* a = poses[0][0];
  vtkPolyData* b = poses[1][0];
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    vtkErrorMacro(<< "the two animations are not of the same mesh: input 0 has "
                  << a->GetNumberOfPoints() << " points, input 1 has " << b->GetNumberOfPoints()
                  << " points");
    return 0;
  }
  const animseg::Triangles ta = vtkAnimSegEigen::ToTriangles(a);
  const animseg::Triangles tb = vtkAnimSegEigen::ToTriangles(b);
  if (ta.rows() != tb.rows())
  {
    vtkErrorMacro(<< "the two animations are not of the same mesh: input 0 has " << ta.rows()
                  << " triangles, input 1 has " << tb.rows());
    return 0;
  }
  for (Eigen::Index f = 0; f < ta.rows(); ++f)
  {
    if (ta.row(f) != tb.row(f))
    {
      vtkErrorMacro(<< "the two animations are not of the same mesh: triangle " << f << " is ("
                    << ta(f, 0) << ", " << ta(f, 1) << ", " << ta(f, 2) << ") in input 0 and ("
                    << tb(f, 0) << ", " << tb(f, 1) << ", " << tb(f, 2) << ") in input 1");
      return 0;
    }
  }
  animseg::Labels la, lb;
  std::string error;
  if (!ReadSegmentation(poses[0], 0, this->SegmentArrayName, la, error) ||
    !ReadSegmentation(poses[1], 1, this->SegmentArrayName, lb, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const int n = static_cast<int>(a->GetNumberOfPoints());
  const animseg::VertexAdjacency adjacency = animseg::BuildVertexAdjacency(n, ta);
  animseg::Labels combined;
  animseg::Status s = animseg::CombineSegmentations(
    adjacency, la, lb, combined, this->NumberOfSegments, this->GetResolvedNumberOfThreads());
  if (!s)
  {
    vtkErrorMacro(<< s.Message());
    return 0;
  }
  auto array = vtkAnimSegEigen::ToIntArray(combined, this->SegmentArrayName);

  vtkNew<vtkMultiBlockDataSet> result;
  unsigned int block = 0;
  for (int i = 0; i < 2; ++i)
  {
    vtkSmartPointer<vtkMultiBlockDataSet> copy;
    copy.TakeReference(vtkAnimSegPoseSeries::CopySeries(inputs[i]));
    for (vtkPolyData* leaf : vtkAnimSegPoseSeries::CollectPoses(copy))
    {
      leaf->GetPointData()->RemoveArray(this->SegmentArrayName);
      leaf->GetPointData()->AddArray(array);
      result->SetBlock(block++, leaf);
    }
  }
  vtkNew<vtkIntArray> count;
  count->SetName("NumberOfSegments");
  count->InsertNextValue(this->NumberOfSegments);
  result->GetFieldData()->AddArray(count);
  output->ShallowCopy(result);
  ++this->ExecutionCount;
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegCombineSegmentations::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "(none)")
     << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
}
