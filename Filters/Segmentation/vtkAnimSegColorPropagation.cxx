#include "vtkAnimSegColorPropagation.h"

#include "AnimSegLabelArrays.h"
#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"

#include "vtkIntArray.h"
#include "vtkLookupTable.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include "animseg/ColorPropagation.h"

#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkAnimSegColorPropagation);

//------------------------------------------------------------------------------
vtkAnimSegColorPropagation::vtkAnimSegColorPropagation()
{
  this->SetSegmentArrayName("SegmentId");
  this->SetColorArrayName("SegmentColor");
  this->SetColorIndexArrayName("SegmentColorIndex");
}

//------------------------------------------------------------------------------
vtkAnimSegColorPropagation::~vtkAnimSegColorPropagation()
{
  this->SetSegmentArrayName(nullptr);
  this->SetColorArrayName(nullptr);
  this->SetColorIndexArrayName(nullptr);
  this->SetReferenceColoring(nullptr, nullptr);
}

//------------------------------------------------------------------------------
void vtkAnimSegColorPropagation::SetReferenceColoring(vtkDataArray* segments, vtkDataArray* colorIndices)
{
  if (this->ReferenceSegments)
  {
    this->ReferenceSegments->Delete();
    this->ReferenceSegments = nullptr;
  }
  if (this->ReferenceColorIndices)
  {
    this->ReferenceColorIndices->Delete();
    this->ReferenceColorIndices = nullptr;
  }
  if (segments && colorIndices)
  {
    this->ReferenceSegments = vtkIntArray::New();
    this->ReferenceSegments->DeepCopy(segments);
    this->ReferenceColorIndices = vtkIntArray::New();
    this->ReferenceColorIndices->DeepCopy(colorIndices);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkAnimSegColorPropagation::HasReferenceColoring()
{
  return this->ReferenceSegments != nullptr;
}

//------------------------------------------------------------------------------
void vtkAnimSegColorPropagation::GetPaletteColor(int index, unsigned char rgb[3])
{
  animseg::PaletteColor(index, rgb);
}

//------------------------------------------------------------------------------
void vtkAnimSegColorPropagation::GetPaletteColorDouble(int index, double rgb[3])
{
  unsigned char c[3];
  animseg::PaletteColor(index, c);
  for (int i = 0; i < 3; ++i)
  {
    rgb[i] = c[i] / 255.0;
  }
}

//------------------------------------------------------------------------------
void vtkAnimSegColorPropagation::FillLookupTable(vtkLookupTable* lut, int numberOfColors)
{
  if (!lut)
  {
    return;
  }
  const int n = std::max(1, numberOfColors);
  lut->SetNumberOfTableValues(n);
  lut->SetTableRange(-0.5, n - 0.5);
  for (int i = 0; i < n; ++i)
  {
    double rgb[3];
    GetPaletteColorDouble(i, rgb);
    lut->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  lut->Build();
}

namespace
{
/// The one-component point array `name` of a pose with one value per point, or nullptr with
/// `error` naming the pose (AnimSegLabelArrays::GetLabelArray, with this filter's message for an
/// unset name).
vtkDataArray* GetLabelArray(vtkPolyData* pose, int index, const char* name, std::string& error)
{
  if (!name || !*name)
  {
    error = "no segment array name is set";
    return nullptr;
  }
  return AnimSegLabelArrays::GetLabelArray(pose, index, name, error);
}

bool SameValues(vtkDataArray* a, vtkDataArray* b)
{
  if (a == b)
  {
    return true;
  }
  const vtkIdType n = a->GetNumberOfTuples();
  if (b->GetNumberOfTuples() != n)
  {
    return false;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (a->GetComponent(i, 0) != b->GetComponent(i, 0))
    {
      return false;
    }
  }
  return true;
}

void MakeArrays(const animseg::Labels& colorIndex, const char* colorName, const char* indexName,
  int threads, vtkSmartPointer<vtkUnsignedCharArray>& rgbArray,
  vtkSmartPointer<vtkIntArray>& indexArray)
{
  indexArray = vtkAnimSegEigen::ToIntArray(colorIndex, indexName);
  const animseg::Colors rgb = animseg::ColorIndicesToRGB(colorIndex, threads);
  rgbArray = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgbArray->SetName(colorName);
  rgbArray->SetNumberOfComponents(3);
  rgbArray->SetNumberOfTuples(colorIndex.size());
  std::copy(rgb.data(), rgb.data() + rgb.size(), rgbArray->GetPointer(0));
}
} // namespace

//------------------------------------------------------------------------------
int vtkAnimSegColorPropagation::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData* vtkNotUsed(rest), vtkMultiBlockDataSet* output)
{
  this->NumberOfColors = 0;
  this->SharedSegmentation = false;
  this->NumberOfDistinctSegmentations = 0;
  if (!this->ColorArrayName || !*this->ColorArrayName || !this->ColorIndexArrayName ||
    !*this->ColorIndexArrayName)
  {
    vtkErrorMacro(<< "the output array names must not be empty");
    return 0;
  }
  if (std::string(this->ColorArrayName) == this->ColorIndexArrayName)
  {
    vtkErrorMacro(<< "ColorArrayName and ColorIndexArrayName must differ (both '"
                  << this->ColorArrayName << "')");
    return 0;
  }
  const int k = static_cast<int>(poses.size());
  std::vector<vtkDataArray*> arrays(static_cast<size_t>(k));
  for (int p = 0; p < k; ++p)
  {
    std::string error;
    arrays[static_cast<size_t>(p)] =
      GetLabelArray(poses[static_cast<size_t>(p)], p, this->SegmentArrayName, error);
    if (!arrays[static_cast<size_t>(p)])
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }
  // Runs of equal segmentations: first[p] is the first pose of p's run (consecutive poses).
  std::vector<int> first(static_cast<size_t>(k), 0);
  bool shared = true;
  for (int p = 1; p < k; ++p)
  {
    const bool same = SameValues(arrays[static_cast<size_t>(p)], arrays[static_cast<size_t>(p - 1)]);
    first[static_cast<size_t>(p)] = same ? first[static_cast<size_t>(p - 1)] : p;
    shared = shared && same;
  }

  const int threads = this->GetResolvedNumberOfThreads();
  const animseg::Triangles triangles = vtkAnimSegEigen::ToTriangles(poses[0]);
  animseg::ColoringOptions options;
  options.AvoidSecondRing = this->AvoidSecondRing;

  std::vector<vtkPolyData*> leaves = vtkAnimSegPoseSeries::CollectPoses(output);
  animseg::Labels previousSegments, previousColors;
  vtkSmartPointer<vtkUnsignedCharArray> rgbArray;
  vtkSmartPointer<vtkIntArray> indexArray;
  int distinct = 0;
  for (int p = 0; p < k; ++p)
  {
    if (first[static_cast<size_t>(p)] == p)
    {
      animseg::Labels segments;
      std::string error;
      if (!AnimSegLabelArrays::ToLabels(arrays[static_cast<size_t>(p)], poses[static_cast<size_t>(p)],
            p, this->SegmentArrayName, segments, error))
      {
        vtkErrorMacro(<< error);
        return 0;
      }
      if (p == 0 && this->ReferenceSegments)
      {
        const vtkIdType n = poses[0]->GetNumberOfPoints();
        if (this->ReferenceSegments->GetNumberOfComponents() != 1 ||
          this->ReferenceColorIndices->GetNumberOfComponents() != 1 ||
          this->ReferenceSegments->GetNumberOfTuples() != n ||
          this->ReferenceColorIndices->GetNumberOfTuples() != n)
        {
          vtkErrorMacro(<< "the reference colouring has "
                        << this->ReferenceSegments->GetNumberOfTuples() << " segment values and "
                        << this->ReferenceColorIndices->GetNumberOfTuples()
                        << " colour indices (one component each expected) for " << n << " points");
          return 0;
        }
        previousSegments = vtkAnimSegEigen::ToLabels(this->ReferenceSegments);
        previousColors = vtkAnimSegEigen::ToLabels(this->ReferenceColorIndices);
        if (previousSegments.size() > 0 && previousSegments.minCoeff() < 0)
        {
          vtkErrorMacro(<< "the reference segmentation has negative values");
          return 0;
        }
      }
      const bool propagate = p == 0 ? this->ReferenceSegments != nullptr : this->PropagateColors;
      animseg::SegmentColoring coloring;
      const animseg::Status status = !propagate
        ? animseg::ColorSegments(triangles, segments, coloring, options, threads)
        : animseg::PropagateSegmentColors(
            triangles, previousSegments, previousColors, segments, coloring, options, threads);
      if (!status)
      {
        vtkErrorMacro(<< vtkAnimSegPoseSeries::DescribePose(poses[static_cast<size_t>(p)], p) << ": "
                      << status.Message());
        return 0;
      }
      this->NumberOfColors = std::max(this->NumberOfColors, coloring.NumberOfColors);
      MakeArrays(coloring.VertexColorIndex, this->ColorArrayName, this->ColorIndexArrayName, threads,
        rgbArray, indexArray);
      previousSegments = std::move(segments);
      previousColors = std::move(coloring.VertexColorIndex);
      ++distinct;
    }
    vtkPointData* pd = leaves[static_cast<size_t>(p)]->GetPointData();
    pd->RemoveArray(this->ColorArrayName);
    pd->RemoveArray(this->ColorIndexArrayName);
    pd->AddArray(rgbArray);
    pd->AddArray(indexArray);
    this->UpdateProgress(static_cast<double>(p + 1) / k);
  }
  this->SharedSegmentation = shared;
  this->NumberOfDistinctSegmentations = distinct;
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegColorPropagation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "(none)")
     << "\n";
  os << indent << "ColorArrayName: " << (this->ColorArrayName ? this->ColorArrayName : "(none)") << "\n";
  os << indent << "ColorIndexArrayName: "
     << (this->ColorIndexArrayName ? this->ColorIndexArrayName : "(none)") << "\n";
  os << indent << "PropagateColors: " << this->PropagateColors << "\n";
  os << indent << "AvoidSecondRing: " << this->AvoidSecondRing << "\n";
  os << indent << "NumberOfColors: " << this->NumberOfColors << "\n";
  os << indent << "SharedSegmentation: " << this->SharedSegmentation << "\n";
  os << indent << "NumberOfDistinctSegmentations: " << this->NumberOfDistinctSegmentations << "\n";
  os << indent << "ReferenceColoring: " << (this->ReferenceSegments ? "set" : "none") << "\n";
}
