#include "vtkAnimSegRenderer.h"

#include "AnimSegMarkedPNG.h"
#include "vtkAnimSegPoseSeries.h"

#include "vtkActor.h"
#include "vtkAutoInit.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLegendBoxActor.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include "animseg/ColorPropagation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);
VTK_MODULE_INIT(vtkInteractionStyle);

vtkStandardNewMacro(vtkAnimSegRenderer);

struct vtkAnimSegRenderer::Internals
{
  struct Panel
  {
    vtkSmartPointer<vtkPolyData> Pose;
    std::string ArrayName;
    bool HasArrayName = false;
    std::string Caption;
  };
  std::vector<Panel> Panels;
  std::vector<vtkSmartPointer<vtkRenderer>> Renderers;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkImageData> Image;
};

//------------------------------------------------------------------------------
vtkAnimSegRenderer::vtkAnimSegRenderer()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkAnimSegRenderer::~vtkAnimSegRenderer()
{
  if (this->Internal->Window)
  {
    for (auto& renderer : this->Internal->Renderers)
    {
      this->Internal->Window->RemoveRenderer(renderer);
    }
    this->Internal->Window->Finalize();
  }
  delete this->Internal;
}

//------------------------------------------------------------------------------
int vtkAnimSegRenderer::AddPanel(vtkPolyData* pose, const char* arrayName, const char* caption)
{
  Internals::Panel panel;
  panel.Pose = pose;
  panel.HasArrayName = arrayName && *arrayName;
  panel.ArrayName = panel.HasArrayName ? arrayName : "";
  panel.Caption = caption ? caption : "";
  this->Internal->Panels.push_back(panel);
  this->Modified();
  return static_cast<int>(this->Internal->Panels.size()) - 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegRenderer::ClearPanels()
{
  this->Internal->Panels.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkAnimSegRenderer::GetNumberOfPanels()
{
  return static_cast<int>(this->Internal->Panels.size());
}

//------------------------------------------------------------------------------
int vtkAnimSegRenderer::AddPosesOfSeries(
  vtkDataObject* series, const char* arrayName, int step, int maximumPanels)
{
  const std::vector<vtkPolyData*> poses = vtkAnimSegPoseSeries::CollectPoses(series);
  step = std::max(1, step);
  int added = 0;
  for (size_t i = 0; i < poses.size(); i += static_cast<size_t>(step))
  {
    if (maximumPanels > 0 && added >= maximumPanels)
    {
      break;
    }
    if (!poses[i])
    {
      continue;
    }
    std::string caption = "pose " + std::to_string(i);
    const std::string file = vtkAnimSegPoseSeries::GetPoseFileName(poses[i]);
    if (!file.empty())
    {
      caption += " (" + file.substr(file.find_last_of("/\\") + 1) + ")";
    }
    this->AddPanel(poses[i], arrayName, caption.c_str());
    ++added;
  }
  return added;
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkAnimSegRenderer::GetRenderWindow()
{
  if (!this->Internal->Window)
  {
    this->Internal->Window = vtkSmartPointer<vtkRenderWindow>::New();
    this->Internal->Window->SetMultiSamples(0);
  }
  return this->Internal->Window;
}

//------------------------------------------------------------------------------
vtkRenderer* vtkAnimSegRenderer::GetPanelRenderer(int index)
{
  if (index < 0 || index >= static_cast<int>(this->Internal->Renderers.size()))
  {
    return nullptr;
  }
  return this->Internal->Renderers[static_cast<size_t>(index)];
}

//------------------------------------------------------------------------------
vtkImageData* vtkAnimSegRenderer::GetImage()
{
  return this->Internal->Image;
}

namespace
{
bool IsIntegerValued(vtkDataArray* array)
{
  switch (array->GetDataType())
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      return true;
    default:
      return false;
  }
}

/// A small image of one colour, the icon of a legend entry.
vtkSmartPointer<vtkImageData> SwatchIcon(const std::array<double, 3>& color)
{
  auto icon = vtkSmartPointer<vtkImageData>::New();
  icon->SetDimensions(8, 8, 1);
  icon->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* p = static_cast<unsigned char*>(icon->GetScalarPointer());
  for (int i = 0; i < 64; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      p[3 * i + c] = static_cast<unsigned char>(std::lround(255.0 * color[static_cast<size_t>(c)]));
    }
  }
  return icon;
}

void AddLegendBox(vtkRenderer* renderer,
  const std::vector<std::pair<std::string, std::array<double, 3>>>& entries, int maximumEntries,
  int total)
{
  vtkNew<vtkLegendBoxActor> legend;
  const int shown = std::min(static_cast<int>(entries.size()), maximumEntries);
  const bool more = static_cast<int>(entries.size()) > shown;
  legend->SetNumberOfEntries(shown + (more ? 1 : 0));
  // Colour swatches as icons; a negative entry colour keeps the texts in the text colour.
  double textColor[3] = { -1.0, -1.0, -1.0 };
  // An icon alone makes the actor complain on every render, an empty symbol too: one point and
  // no cell draws nothing.
  vtkNew<vtkPolyData> noSymbol;
  vtkNew<vtkPoints> symbolPoints;
  symbolPoints->InsertNextPoint(0, 0, 0);
  noSymbol->SetPoints(symbolPoints);
  for (int i = 0; i < shown; ++i)
  {
    const auto& entry = entries[static_cast<size_t>(i)];
    legend->SetEntry(
      i, noSymbol.GetPointer(), SwatchIcon(entry.second).GetPointer(), entry.first.c_str(), textColor);
  }
  if (more)
  {
    const std::string rest = "... " + std::to_string(total - shown) + " more";
    legend->SetEntry(shown, noSymbol.GetPointer(), SwatchIcon({ 0.95, 0.95, 0.95 }).GetPointer(),
      rest.c_str(), textColor);
  }
  legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  legend->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  const double height = std::min(0.6, 0.04 * (shown + (more ? 1 : 0)) + 0.02);
  legend->SetPosition(0.72, 0.02);
  legend->SetPosition2(0.27, height);
  legend->BorderOff();
  legend->SetPadding(2);
  legend->UseBackgroundOn();
  legend->SetBackgroundColor(0.95, 0.95, 0.95);
  legend->SetBackgroundOpacity(1.0);
  legend->GetEntryTextProperty()->SetColor(0.1, 0.1, 0.1);
  legend->GetEntryTextProperty()->SetFontSize(10);
  renderer->AddViewProp(legend);
}
} // namespace

namespace
{
using LegendEntries = std::vector<std::pair<std::string, std::array<double, 3>>>;

/// Entries of (count, value) pairs sorted by decreasing count, then by value.
template <class Value>
std::vector<std::pair<int, Value>> ByDecreasingCount(const std::map<Value, int>& counts)
{
  std::vector<std::pair<int, Value>> order;
  for (const auto& c : counts)
  {
    order.emplace_back(-c.second, c.first);
  }
  std::sort(order.begin(), order.end());
  return order;
}

/// How one panel's array is shown: the mapper to set up, and its legend.
struct PanelColoring
{
  vtkRenderer* Renderer;
  vtkPolyDataMapper* Mapper;
  vtkDataArray* Array;
  const char* ArrayName;
  bool Legend;
  int MaximumLegendEntries;

  void AddLegend(const LegendEntries& entries) const
  {
    AddLegendBox(this->Renderer, entries, this->MaximumLegendEntries, static_cast<int>(entries.size()));
  }

  /// RGB(A) bytes shown as they are; returns the number of distinct colours.
  int ShowColors(vtkUnsignedCharArray* bytes) const
  {
    this->Mapper->SetColorModeToDirectScalars();
    const int nc = bytes->GetNumberOfComponents();
    std::map<std::uint32_t, int> counts;
    for (vtkIdType i = 0; i < bytes->GetNumberOfTuples(); ++i)
    {
      const unsigned char* c = bytes->GetPointer(nc * i);
      ++counts[(std::uint32_t(c[0]) << 16) | (std::uint32_t(c[1]) << 8) | c[2]];
    }
    if (this->Legend)
    {
      LegendEntries entries;
      for (const auto& o : ByDecreasingCount(counts))
      {
        char label[64];
        std::snprintf(label, sizeof(label), "#%06X  %d v", static_cast<unsigned>(o.second), -o.first);
        entries.push_back({ label,
          { ((o.second >> 16) & 255) / 255.0, ((o.second >> 8) & 255) / 255.0,
            (o.second & 255) / 255.0 } });
      }
      this->AddLegend(entries);
    }
    return static_cast<int>(counts.size());
  }

  /// Integer labels in the palette's colours (negative ones grey); returns the number of labels.
  int ShowLabels() const
  {
    vtkDataArray* array = this->Array;
    std::map<long long, int> counts;
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      ++counts[static_cast<long long>(array->GetComponent(i, 0))];
    }
    const long long maximum = counts.empty() ? 0 : std::max(0LL, counts.rbegin()->first);
    const int size = static_cast<int>(std::min<long long>(maximum + 1, 1 << 20));
    vtkNew<vtkLookupTable> lut;
    lut->SetNumberOfTableValues(size);
    lut->SetTableRange(-0.5, size - 0.5);
    for (int i = 0; i < size; ++i)
    {
      unsigned char c[3];
      animseg::PaletteColor(i, c);
      lut->SetTableValue(i, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 1.0);
    }
    lut->UseBelowRangeColorOn();
    lut->SetBelowRangeColor(0.5, 0.5, 0.5, 1.0);
    lut->Build();
    this->Mapper->SetLookupTable(lut);
    this->Mapper->SetColorModeToMapScalars();
    this->Mapper->UseLookupTableScalarRangeOn();
    if (this->Legend)
    {
      LegendEntries entries;
      for (const auto& o : ByDecreasingCount(counts))
      {
        unsigned char c[3];
        animseg::PaletteColor(o.second < 0 ? -1 : static_cast<int>(o.second), c);
        entries.push_back({ std::string(this->ArrayName) + " " + std::to_string(o.second) + "  " +
            std::to_string(-o.first) + " v",
          { c[0] / 255.0, c[1] / 255.0, c[2] / 255.0 } });
      }
      this->AddLegend(entries);
    }
    return static_cast<int>(counts.size());
  }

  /// Continuous values: blue to red over the range of the first component (or the magnitude).
  void ShowValues() const
  {
    vtkDataArray* array = this->Array;
    double range[2];
    array->GetRange(range, array->GetNumberOfComponents() == 1 ? 0 : -1);
    if (!(range[1] > range[0]))
    {
      range[1] = range[0] + 1.0;
    }
    vtkNew<vtkLookupTable> lut;
    lut->SetHueRange(0.667, 0.0);
    lut->SetTableRange(range);
    lut->Build();
    this->Mapper->SetLookupTable(lut);
    this->Mapper->SetColorModeToMapScalars();
    this->Mapper->SetScalarRange(range);
    if (array->GetNumberOfComponents() > 1)
    {
      lut->SetVectorModeToMagnitude();
    }
    if (this->Legend)
    {
      vtkNew<vtkScalarBarActor> bar;
      bar->SetLookupTable(lut);
      bar->SetTitle(this->ArrayName);
      bar->SetNumberOfLabels(5);
      bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
      bar->SetPosition(0.86, 0.1);
      bar->SetWidth(0.12);
      bar->SetHeight(0.8);
      bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
      bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
      this->Renderer->AddViewProp(bar);
    }
  }
};
} // namespace

//------------------------------------------------------------------------------
int vtkAnimSegRenderer::SetUpRenderer(vtkRenderer* renderer, vtkPolyData* pose,
  const char* arrayName, bool legend, int maximumLegendEntries, bool lighting)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(pose);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetColor(0.8, 0.8, 0.8);
  if (!lighting)
  {
    property->LightingOff();
    property->SetAmbient(1.0);
    property->SetDiffuse(0.0);
    property->SetSpecular(0.0);
  }
  renderer->AddActor(actor);

  vtkDataArray* array =
    (pose && arrayName && *arrayName) ? pose->GetPointData()->GetArray(arrayName) : nullptr;
  if (!array)
  {
    return -1;
  }
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray(arrayName);
  mapper->InterpolateScalarsBeforeMappingOff();
  const PanelColoring coloring = { renderer, mapper, array, arrayName, legend, maximumLegendEntries };
  auto* bytes = vtkUnsignedCharArray::SafeDownCast(array);
  if (bytes && (bytes->GetNumberOfComponents() == 3 || bytes->GetNumberOfComponents() == 4))
  {
    return coloring.ShowColors(bytes);
  }
  if (array->GetNumberOfComponents() == 1 && IsIntegerValued(array))
  {
    return coloring.ShowLabels();
  }
  coloring.ShowValues();
  return 0;
}

//------------------------------------------------------------------------------
void vtkAnimSegRenderer::SetUpCamera(
  vtkRenderer* renderer, const double direction[3], const double up[3], double zoom)
{
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  if (!(bounds[0] <= bounds[1]))
  {
    return;
  }
  const double center[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  double d[3] = { direction[0], direction[1], direction[2] };
  const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(norm > 0))
  {
    d[0] = -1, d[1] = 0, d[2] = 0;
  }
  else
  {
    d[0] /= norm, d[1] /= norm, d[2] /= norm;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(center);
  camera->SetPosition(center[0] - d[0], center[1] - d[1], center[2] - d[2]);
  camera->SetViewUp(up[0], up[1], up[2]);
  renderer->ResetCamera(bounds);
  camera->Zoom(zoom);
  renderer->ResetCameraClippingRange(bounds);
}

//------------------------------------------------------------------------------
int vtkAnimSegRenderer::Render()
{
  const int count = static_cast<int>(this->Internal->Panels.size());
  if (count == 0)
  {
    vtkErrorMacro(<< "no panel to render (AddPanel or AddPosesOfSeries first)");
    return 0;
  }
  for (int i = 0; i < count; ++i)
  {
    if (!this->Internal->Panels[static_cast<size_t>(i)].Pose)
    {
      vtkErrorMacro(<< "panel " << i << " has no pose");
      return 0;
    }
  }
  const int columns =
    this->Columns > 0 ? this->Columns : static_cast<int>(std::ceil(std::sqrt(double(count))));
  const int rows = (count + columns - 1) / columns;
  const double width = double(columns) * this->PanelSize[0];
  const double height = double(rows) * this->PanelSize[1];
  if (this->PanelSize[0] < 1 || this->PanelSize[1] < 1 || width > MAXIMUM_IMAGE_SIDE ||
    height > MAXIMUM_IMAGE_SIDE)
  {
    vtkErrorMacro(<< "the image would be " << width << " x " << height << " pixels (" << columns
                  << " x " << rows << " panels of " << this->PanelSize[0] << " x "
                  << this->PanelSize[1] << "); each side must be 1 to " << MAXIMUM_IMAGE_SIDE
                  << " pixels");
    return 0;
  }
  vtkRenderWindow* window = this->GetRenderWindow();
  for (auto& renderer : this->Internal->Renderers)
  {
    window->RemoveRenderer(renderer);
  }
  this->Internal->Renderers.clear();
  window->SetOffScreenRendering(this->OffScreen ? 1 : 0);
  window->SetSize(columns * this->PanelSize[0], rows * this->PanelSize[1]);
  for (int i = 0; i < count; ++i)
  {
    const Internals::Panel& panel = this->Internal->Panels[static_cast<size_t>(i)];
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    const int col = i % columns, row = i / columns;
    renderer->SetViewport(double(col) / columns, 1.0 - double(row + 1) / rows,
      double(col + 1) / columns, 1.0 - double(row) / rows);
    renderer->SetBackground(this->Background);
    SetUpRenderer(renderer, panel.Pose, panel.HasArrayName ? panel.ArrayName.c_str() : nullptr,
      this->ShowLegend, this->MaximumLegendEntries, this->Lighting);
    SetUpCamera(renderer, this->ViewDirection, this->ViewUp, this->Zoom);
    if (this->ShowCaptions && !panel.Caption.empty())
    {
      vtkNew<vtkTextActor> caption;
      caption->SetInput(panel.Caption.c_str());
      caption->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
      caption->SetPosition(0.02, 0.93);
      caption->GetTextProperty()->SetFontSize(14);
      const double brightness = this->Background[0] + this->Background[1] + this->Background[2];
      const double ink = brightness > 1.5 ? 0.0 : 1.0;
      caption->GetTextProperty()->SetColor(ink, ink, ink);
      renderer->AddViewProp(caption);
    }
    window->AddRenderer(renderer);
    this->Internal->Renderers.push_back(renderer);
  }
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] != columns * this->PanelSize[0] || dims[1] != rows * this->PanelSize[1])
  {
    vtkErrorMacro(<< "the render window gave a " << dims[0] << " x " << dims[1]
                  << " image instead of " << columns * this->PanelSize[0] << " x "
                  << rows * this->PanelSize[1] << " (is an X server available? use xvfb-run)");
    return 0;
  }
  this->Internal->Image = vtkSmartPointer<vtkImageData>::New();
  this->Internal->Image->DeepCopy(image);
  return 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegRenderer::WritePNG(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    vtkErrorMacro(<< "no PNG file name given");
    return 0;
  }
  if (!this->Render())
  {
    return 0;
  }
  AnimSegOutput::InputPaths inputs; // a panel's source file is never replaced
  for (const Internals::Panel& panel : this->Internal->Panels)
  {
    inputs.AddFile(vtkAnimSegPoseSeries::GetPoseFileName(panel.Pose));
  }
  const std::string error =
    AnimSegRendering::WriteMarkedPNG(this->Internal->Image, fileName, inputs);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Panels: " << this->Internal->Panels.size() << "\n";
  os << indent << "Columns: " << this->Columns << "\n";
  os << indent << "PanelSize: " << this->PanelSize[0] << " x " << this->PanelSize[1] << "\n";
  os << indent << "Background: " << this->Background[0] << " " << this->Background[1] << " "
     << this->Background[2] << "\n";
  os << indent << "ViewDirection: " << this->ViewDirection[0] << " " << this->ViewDirection[1]
     << " " << this->ViewDirection[2] << "\n";
  os << indent << "ViewUp: " << this->ViewUp[0] << " " << this->ViewUp[1] << " " << this->ViewUp[2]
     << "\n";
  os << indent << "Zoom: " << this->Zoom << "\n";
  os << indent << "ShowLegend: " << this->ShowLegend << "\n";
  os << indent << "ShowCaptions: " << this->ShowCaptions << "\n";
  os << indent << "MaximumLegendEntries: " << this->MaximumLegendEntries << "\n";
  os << indent << "Lighting: " << this->Lighting << "\n";
  os << indent << "OffScreen: " << this->OffScreen << "\n";
}
