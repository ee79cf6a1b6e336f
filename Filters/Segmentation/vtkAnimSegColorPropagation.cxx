#include "vtkAnimSegColorPropagation.h"

#include "AnimSegLabelArrays.h"
#include "AnimSegMeshTopology.h"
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

/// One execution: the poses' segment arrays, where each run of equal segmentations starts, and
/// the colouring carried from one run to the next.
struct vtkAnimSegColorPropagation::vtkPropagation
{
  const std::vector<vtkPolyData*>& Poses;
  std::vector<vtkDataArray*> Arrays;
  std::vector<int> First; // First[p]: the first pose of p's run of equal segmentations
  bool Shared = true;     // one run
  AnimSegMeshTopology::Pointer Mesh;
  animseg::Labels PreviousSegments, PreviousColors;
  vtkSmartPointer<vtkUnsignedCharArray> RGB;
  vtkSmartPointer<vtkIntArray> Index;
};

//------------------------------------------------------------------------------
bool vtkAnimSegColorPropagation::CollectSegmentArrays(vtkPropagation& run)
{
  const int k = static_cast<int>(run.Poses.size());
  run.Arrays.assign(static_cast<size_t>(k), nullptr);
  for (int p = 0; p < k; ++p)
  {
    std::string error;
    run.Arrays[static_cast<size_t>(p)] =
      GetLabelArray(run.Poses[static_cast<size_t>(p)], p, this->SegmentArrayName, error);
    if (!run.Arrays[static_cast<size_t>(p)])
    {
      vtkErrorMacro(<< error);
      return false;
    }
  }
  // Runs of equal segmentations (consecutive poses).
  run.First.assign(static_cast<size_t>(k), 0);
  for (int p = 1; p < k; ++p)
  {
    const bool same = SameValues(run.Arrays[static_cast<size_t>(p)], run.Arrays[static_cast<size_t>(p - 1)]);
    run.First[static_cast<size_t>(p)] = same ? run.First[static_cast<size_t>(p - 1)] : p;
    run.Shared = run.Shared && same;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegColorPropagation::ReadReferenceColoring(vtkPropagation& run)
{
  const vtkIdType n = run.Poses[0]->GetNumberOfPoints();
  if (this->ReferenceSegments->GetNumberOfComponents() != 1 ||
    this->ReferenceColorIndices->GetNumberOfComponents() != 1 ||
    this->ReferenceSegments->GetNumberOfTuples() != n ||
    this->ReferenceColorIndices->GetNumberOfTuples() != n)
  {
    vtkErrorMacro(<< "the reference colouring has "
                  << this->ReferenceSegments->GetNumberOfTuples() << " segment values and "
                  << this->ReferenceColorIndices->GetNumberOfTuples()
                  << " colour indices (one component each expected) for " << n << " points");
    return false;
  }
  run.PreviousSegments = vtkAnimSegEigen::ToLabels(this->ReferenceSegments);
  run.PreviousColors = vtkAnimSegEigen::ToLabels(this->ReferenceColorIndices);
  if (run.PreviousSegments.size() > 0 && run.PreviousSegments.minCoeff() < 0)
  {
    vtkErrorMacro(<< "the reference segmentation has negative values");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegColorPropagation::ColorRun(vtkPropagation& run, int p)
{
  vtkPolyData* pose = run.Poses[static_cast<size_t>(p)];
  animseg::Labels segments;
  std::string error;
  if (!AnimSegLabelArrays::ToLabels(
        run.Arrays[static_cast<size_t>(p)], pose, p, this->SegmentArrayName, segments, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  if (p == 0 && this->ReferenceSegments && !this->ReadReferenceColoring(run))
  {
    return false;
  }
  // The first run takes the reference's colours when there is one, the others the previous
  // run's when propagating.
  const bool propagate = p == 0 ? this->ReferenceSegments != nullptr : this->PropagateColors;
  const int threads = this->GetResolvedNumberOfThreads();
  const animseg::Triangles& triangles = run.Mesh->GetTriangles();
  animseg::ColoringOptions options;
  options.AvoidSecondRing = this->AvoidSecondRing;
  animseg::SegmentColoring coloring;
  const animseg::Status status = !propagate
    ? animseg::ColorSegments(triangles, segments, coloring, options, threads)
    : animseg::PropagateSegmentColors(
        triangles, run.PreviousSegments, run.PreviousColors, segments, coloring, options, threads);
  if (!status)
  {
    vtkErrorMacro(<< vtkAnimSegPoseSeries::DescribePose(pose, p) << ": " << status.Message());
    return false;
  }
  this->NumberOfColors = std::max(this->NumberOfColors, coloring.NumberOfColors);
  MakeArrays(coloring.VertexColorIndex, this->ColorArrayName, this->ColorIndexArrayName, threads,
    run.RGB, run.Index);
  run.PreviousSegments = std::move(segments);
  run.PreviousColors = std::move(coloring.VertexColorIndex);
  return true;
}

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
  vtkPropagation run{ poses };
  if (!this->CollectSegmentArrays(run))
  {
    return 0;
  }
  run.Mesh = AnimSegMeshTopology::Of(poses[0]);
  // Each run of equal segmentations is coloured once; its poses share the arrays.
  const int k = static_cast<int>(poses.size());
  std::vector<vtkPolyData*> leaves = vtkAnimSegPoseSeries::CollectPoses(output);
  int distinct = 0;
  for (int p = 0; p < k; ++p)
  {
    if (run.First[static_cast<size_t>(p)] == p)
    {
      if (!this->ColorRun(run, p))
      {
        return 0;
      }
      ++distinct;
    }
    vtkPointData* pd = leaves[static_cast<size_t>(p)]->GetPointData();
    pd->RemoveArray(this->ColorArrayName);
    pd->RemoveArray(this->ColorIndexArrayName);
    pd->AddArray(run.RGB);
    pd->AddArray(run.Index);
    this->UpdateProgress(static_cast<double>(p + 1) / k);
  }
  this->SharedSegmentation = run.Shared;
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
