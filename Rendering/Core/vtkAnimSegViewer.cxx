#include "vtkAnimSegViewer.h"

#include "AnimSegMarkedPNG.h"

#include "vtkAnimSegCleaning.h"
#include "vtkAnimSegColorPropagation.h"
#include "vtkAnimSegMotionMerge.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegRenderer.h"
#include "vtkAnimSegSegmentation.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty2D.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSliderRepresentation2D.h"
#include "vtkSliderWidget.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <unordered_set>
#include <vector>

vtkStandardNewMacro(vtkAnimSegViewer);

namespace
{
/// The trackball camera style, with the viewer's keys handled first.
class vtkAnimSegViewerStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static vtkAnimSegViewerStyle* New();
  vtkTypeMacro(vtkAnimSegViewerStyle, vtkInteractorStyleTrackballCamera);
  vtkAnimSegViewer* Viewer = nullptr;

  void OnKeyPress() override
  {
    vtkRenderWindowInteractor* rwi = this->Interactor;
    const char* key = rwi ? rwi->GetKeySym() : nullptr;
    if (this->Viewer && key && this->Viewer->HandleKey(key))
    {
      return;
    }
    this->Superclass::OnKeyPress();
  }
  void OnChar() override
  {
    vtkRenderWindowInteractor* rwi = this->Interactor;
    const char* key = rwi ? rwi->GetKeySym() : nullptr;
    // The viewer's keys were handled on key press; keep the style's quit/reset/fly keys only.
    const std::string k = key ? key : "";
    if (k == "s" || k == "h" || k == "question" || k == "space" || k == "w" || k == "p" ||
      k == "3")
    {
      return;
    }
    this->Superclass::OnChar();
  }
};
vtkStandardNewMacro(vtkAnimSegViewerStyle);

double Seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

const char* HelpText = "Keys\n"
                       "  Left / Right   previous / next pose\n"
                       "  Up / Down      resolution + / - one step\n"
                       "  space          play / pause\n"
                       "  s              save a screenshot (PNG)\n"
                       "  r              reset the camera\n"
                       "  h or ?         show / hide this help\n"
                       "  q or e         quit\n"
                       "Mouse: rotate (left button), pan (shift+left or middle),\n"
                       "       zoom (wheel or right button)";

vtkSmartPointer<vtkSliderWidget> MakeSlider(vtkRenderWindowInteractor* interactor,
  vtkRenderer* renderer, const char* title, double minimum, double maximum, double x0, double x1)
{
  vtkNew<vtkSliderRepresentation2D> rep;
  rep->SetMinimumValue(minimum);
  rep->SetMaximumValue(maximum);
  rep->SetValue(minimum);
  rep->SetTitleText(title);
  rep->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  rep->GetPoint1Coordinate()->SetValue(x0, 0.07);
  rep->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  rep->GetPoint2Coordinate()->SetValue(x1, 0.07);
  rep->SetSliderLength(0.02);
  rep->SetSliderWidth(0.03);
  rep->SetEndCapLength(0.01);
  rep->SetTubeWidth(0.006);
  rep->SetTitleHeight(0.025);
  rep->SetLabelHeight(0.022);
  rep->GetTitleProperty()->SetColor(0.1, 0.1, 0.1);
  rep->GetLabelProperty()->SetColor(0.1, 0.1, 0.1);
  rep->GetTubeProperty()->SetColor(0.4, 0.4, 0.4);
  rep->GetCapProperty()->SetColor(0.3, 0.3, 0.3);
  rep->GetSliderProperty()->SetColor(0.1, 0.3, 0.8);
  auto widget = vtkSmartPointer<vtkSliderWidget>::New();
  widget->SetInteractor(interactor);
  widget->SetDefaultRenderer(renderer);
  widget->SetCurrentRenderer(renderer);
  widget->SetRepresentation(rep);
  widget->SetAnimationModeToJump();
  return widget;
}
} // namespace

struct vtkAnimSegViewer::Internals
{
  vtkSmartPointer<vtkAnimSegColorPropagation> Colors;
  vtkSmartPointer<vtkAlgorithm> Producer; // input by connection
  int ProducerPort = 0;
  vtkSmartPointer<vtkDataObject> Data; // input by data
  vtkSmartPointer<vtkAlgorithm> ResolutionAlgorithm;
  vtkSmartPointer<vtkDataObject> Output; // what is shown
  std::vector<vtkPolyData*> Poses;

  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Mesh;
  vtkSmartPointer<vtkRenderer> Overlay;
  vtkSmartPointer<vtkRenderWindowInteractor> Interactor;
  vtkSmartPointer<vtkAnimSegViewerStyle> Style;
  vtkSmartPointer<vtkSliderWidget> PoseSlider;
  vtkSmartPointer<vtkSliderWidget> ResolutionSlider;
  vtkSmartPointer<vtkTextActor> Status;
  vtkSmartPointer<vtkTextActor> Help;
  vtkSmartPointer<vtkImageData> Image;
  std::string StatusText;
  std::string Message; // transient note (e.g. the last screenshot)
  int TimerId = -1;
  bool Initialized = false;
  bool InCallback = false;

  // Segment count cache: the counted array and its modification time.
  vtkDataArray* CountedArray = nullptr;
  vtkMTimeType CountedTime = 0;
  int CountedValue = 0;

  /// The window, its two layers (the mesh, the overlay with the status and help texts) and the
  /// interactor with the viewer's style.
  void CreateWindow(vtkAnimSegViewer* viewer);
  /// The pose slider and, when the resolution has a range, the resolution slider.
  void MakeSliders(vtkAnimSegViewer* viewer);
  /// The play timer's observer.
  void ObserveTimer(vtkAnimSegViewer* viewer);
  /// The sliders' callback (client data: the viewer).
  static void OnSlider(vtkObject* caller, unsigned long event, void* clientData, void*);
};

//------------------------------------------------------------------------------
void vtkAnimSegViewer::Internals::CreateWindow(vtkAnimSegViewer* viewer)
{
  this->Window = vtkSmartPointer<vtkRenderWindow>::New();
  this->Window->SetMultiSamples(0);
  this->Window->SetNumberOfLayers(2);
  this->Window->SetWindowName("AnimSeg viewer");
  this->Mesh = vtkSmartPointer<vtkRenderer>::New();
  this->Mesh->SetBackground(1, 1, 1);
  this->Mesh->SetLayer(0);
  this->Overlay = vtkSmartPointer<vtkRenderer>::New();
  this->Overlay->SetLayer(1);
  this->Overlay->InteractiveOff();
  this->Window->AddRenderer(this->Mesh);
  this->Window->AddRenderer(this->Overlay);
  this->Interactor = vtkSmartPointer<vtkRenderWindowInteractor>::New();
  this->Style = vtkSmartPointer<vtkAnimSegViewerStyle>::New();
  this->Style->Viewer = viewer;
  this->Style->SetDefaultRenderer(this->Mesh);
  this->Interactor->SetInteractorStyle(this->Style);
  this->Interactor->SetRenderWindow(this->Window);

  this->Status = vtkSmartPointer<vtkTextActor>::New();
  this->Status->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  this->Status->SetPosition(0.01, 0.95);
  this->Status->GetTextProperty()->SetFontSize(16);
  this->Status->GetTextProperty()->SetColor(0.05, 0.05, 0.05);
  this->Overlay->AddViewProp(this->Status);
  this->Help = vtkSmartPointer<vtkTextActor>::New();
  this->Help->SetInput(HelpText);
  this->Help->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  this->Help->SetPosition(0.01, 0.55);
  this->Help->GetTextProperty()->SetFontSize(14);
  this->Help->GetTextProperty()->SetFontFamilyToCourier();
  this->Help->GetTextProperty()->SetColor(0.05, 0.05, 0.05);
  this->Help->GetTextProperty()->SetBackgroundColor(0.92, 0.92, 0.85);
  this->Help->GetTextProperty()->SetBackgroundOpacity(0.9);
  this->Help->SetVisibility(viewer->HelpVisible);
  this->Overlay->AddViewProp(this->Help);
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::Internals::OnSlider(
  vtkObject* caller, unsigned long event, void* clientData, void*)
{
  auto* viewer = static_cast<vtkAnimSegViewer*>(clientData);
  Internals& internal = *viewer->Internal;
  if (internal.InCallback)
  {
    return;
  }
  auto* widget = static_cast<vtkSliderWidget*>(caller);
  const double value =
    static_cast<vtkSliderRepresentation*>(widget->GetRepresentation())->GetValue();
  internal.InCallback = true;
  if (widget == internal.PoseSlider.GetPointer())
  {
    const int pose = static_cast<int>(std::lround(value));
    if (pose != viewer->GetPose())
    {
      viewer->SetPose(pose);
    }
  }
  else
  {
    const double v =
      viewer->GetResolutionParameter() == NUMBER_OF_SEGMENTS ? std::round(value) : value;
    if (event == vtkCommand::InteractionEvent)
    {
      if (v != viewer->GetResolution())
      {
        viewer->PreviewResolution(v);
      }
    }
    else if (v != viewer->GetResolution() || viewer->GetShowingPreview())
    {
      viewer->SetResolution(v);
    }
  }
  internal.InCallback = false;
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::Internals::MakeSliders(vtkAnimSegViewer* viewer)
{
  if (this->PoseSlider)
  {
    this->PoseSlider->EnabledOff();
  }
  const int k = viewer->GetNumberOfPoses();
  this->PoseSlider =
    MakeSlider(this->Interactor, this->Overlay, "pose", 0.0, std::max(1, k - 1), 0.05, 0.5);
  vtkNew<vtkCallbackCommand> poseCommand;
  poseCommand->SetCallback(&Internals::OnSlider);
  poseCommand->SetClientData(viewer);
  this->PoseSlider->AddObserver(vtkCommand::InteractionEvent, poseCommand);
  this->PoseSlider->EnabledOn();
  if (this->ResolutionSlider)
  {
    this->ResolutionSlider->EnabledOff();
    this->ResolutionSlider = nullptr;
  }
  const double* range = viewer->ResolutionRange;
  if (range[1] > range[0])
  {
    this->ResolutionSlider = MakeSlider(this->Interactor, this->Overlay,
      viewer->ResolutionParameter == H ? "h" : "segments", range[0], range[1], 0.58, 0.95);
    vtkNew<vtkCallbackCommand> resolutionCommand;
    resolutionCommand->SetCallback(&Internals::OnSlider);
    resolutionCommand->SetClientData(viewer);
    // While dragging: the preview (instant); on release: the final result.
    this->ResolutionSlider->AddObserver(vtkCommand::InteractionEvent, resolutionCommand);
    this->ResolutionSlider->AddObserver(vtkCommand::EndInteractionEvent, resolutionCommand);
    this->ResolutionSlider->EnabledOn();
    static_cast<vtkSliderRepresentation*>(this->ResolutionSlider->GetRepresentation())
      ->SetValue(std::min(std::max(viewer->Resolution, range[0]), range[1]));
  }
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::Internals::ObserveTimer(vtkAnimSegViewer* viewer)
{
  auto timerCallback = [](vtkObject*, unsigned long, void* clientData, void*) {
    auto* self = static_cast<vtkAnimSegViewer*>(clientData);
    if (self->GetPlaying())
    {
      self->NextPose();
    }
  };
  vtkNew<vtkCallbackCommand> timerCommand;
  timerCommand->SetCallback(timerCallback);
  timerCommand->SetClientData(viewer);
  this->Interactor->RemoveObservers(vtkCommand::TimerEvent);
  this->Interactor->AddObserver(vtkCommand::TimerEvent, timerCommand);
}

//------------------------------------------------------------------------------
vtkAnimSegViewer::vtkAnimSegViewer()
  : Internal(new Internals)
{
  this->SetSegmentArrayName("SegmentId");
  this->SetArrayName("SegmentColor");
  this->SetScreenshotPrefix("animseg-screenshot-");
  this->Internal->Colors = vtkSmartPointer<vtkAnimSegColorPropagation>::New();
}

//------------------------------------------------------------------------------
vtkAnimSegViewer::~vtkAnimSegViewer()
{
  if (this->Internal->PoseSlider)
  {
    this->Internal->PoseSlider->EnabledOff();
  }
  if (this->Internal->ResolutionSlider)
  {
    this->Internal->ResolutionSlider->EnabledOff();
  }
  if (this->Internal->Window)
  {
    this->Internal->Window->Finalize();
  }
  this->SetSegmentArrayName(nullptr);
  this->SetArrayName(nullptr);
  this->SetScreenshotPrefix(nullptr);
  delete this->Internal;
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::SetInputConnection(vtkAlgorithmOutput* output)
{
  this->Internal->Producer = output ? output->GetProducer() : nullptr;
  this->Internal->ProducerPort = output ? output->GetIndex() : 0;
  this->Internal->Data = nullptr;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::SetInputData(vtkDataObject* series)
{
  this->Internal->Data = series;
  this->Internal->Producer = nullptr;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::SetResolutionAlgorithm(vtkAlgorithm* algorithm)
{
  this->Internal->ResolutionAlgorithm = algorithm;
  this->Modified();
}

//------------------------------------------------------------------------------
vtkAlgorithm* vtkAnimSegViewer::GetResolutionAlgorithm()
{
  return this->Internal->ResolutionAlgorithm;
}

//------------------------------------------------------------------------------
int vtkAnimSegViewer::GetNumberOfPoses()
{
  return static_cast<int>(this->Internal->Poses.size());
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkAnimSegViewer::GetRenderWindow()
{
  return this->Internal->Window;
}
vtkRenderer* vtkAnimSegViewer::GetRenderer()
{
  return this->Internal->Mesh;
}
vtkRenderWindowInteractor* vtkAnimSegViewer::GetInteractor()
{
  return this->Internal->Interactor;
}
vtkSliderWidget* vtkAnimSegViewer::GetPoseSlider()
{
  return this->Internal->PoseSlider;
}
vtkSliderWidget* vtkAnimSegViewer::GetResolutionSlider()
{
  return this->Internal->ResolutionSlider;
}

//------------------------------------------------------------------------------
const char* vtkAnimSegViewer::GetStatusText()
{
  return this->Internal->StatusText.c_str();
}

//------------------------------------------------------------------------------
int vtkAnimSegViewer::UpdatePipeline()
{
  Internals& in = *this->Internal;
  vtkDataObject* output = nullptr;
  this->LastUpstreamSeconds = 0.0;
  this->LastColorSeconds = 0.0;
  if (this->ColorSegments)
  {
    if (in.Producer)
    {
      in.Colors->SetInputConnection(in.Producer->GetOutputPort(in.ProducerPort));
      const double start = Seconds();
      if (!in.Producer->GetExecutive()->Update(in.ProducerPort))
      {
        vtkErrorMacro(<< "the pipeline failed to update (see the errors above)");
        return 0;
      }
      this->LastUpstreamSeconds = Seconds() - start;
    }
    else if (in.Data)
    {
      in.Colors->SetInputData(in.Data);
    }
    else
    {
      vtkErrorMacro(<< "no input: call SetInputConnection or SetInputData");
      return 0;
    }
    in.Colors->SetSegmentArrayName(this->SegmentArrayName);
    const double start = Seconds();
    if (!in.Colors->GetExecutive()->Update())
    {
      vtkErrorMacro(<< "the pipeline failed to update (see the errors above)");
      return 0;
    }
    this->LastColorSeconds = Seconds() - start;
    output = in.Colors->GetOutputDataObject(0);
  }
  else if (in.Producer)
  {
    const double start = Seconds();
    if (!in.Producer->GetExecutive()->Update(in.ProducerPort))
    {
      vtkErrorMacro(<< "the pipeline failed to update (see the errors above)");
      return 0;
    }
    this->LastUpstreamSeconds = Seconds() - start;
    output = in.Producer->GetOutputDataObject(in.ProducerPort);
  }
  else if (in.Data)
  {
    output = in.Data;
  }
  else
  {
    vtkErrorMacro(<< "no input: call SetInputConnection or SetInputData");
    return 0;
  }
  std::vector<vtkPolyData*> poses = vtkAnimSegPoseSeries::CollectPoses(output);
  if (poses.empty() || std::find(poses.begin(), poses.end(), nullptr) != poses.end())
  {
    vtkErrorMacro(<< "the input is not a pose series (a tree of vtkPolyData leaves)");
    return 0;
  }
  in.Output = output;
  in.Poses = poses;
  return 1;
}

//------------------------------------------------------------------------------
int vtkAnimSegViewer::Initialize()
{
  Internals& in = *this->Internal;
  if (!this->UpdatePipeline())
  {
    return 0;
  }
  if (!in.Window)
  {
    in.CreateWindow(this);
  }
  in.Window->SetOffScreenRendering(this->OffScreen ? 1 : 0);
  in.Window->SetSize(this->WindowSize[0], this->WindowSize[1]);
  in.Interactor->Initialize();
  // The sliders are re-made at each Initialize, so that their ranges follow the input.
  in.MakeSliders(this);
  in.ObserveTimer(this);

  in.Initialized = true;
  this->Pose = std::min(std::max(this->Pose, 0), this->GetNumberOfPoses() - 1);
  this->ShowPose();
  vtkAnimSegRenderer::SetUpCamera(in.Mesh, this->ViewDirection, this->ViewUp, 1.0);
  this->Render();
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::Start()
{
  if (!this->Internal->Initialized && !this->Initialize())
  {
    return;
  }
  this->Render();
  this->Internal->Interactor->Start();
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::ShowPose()
{
  Internals& in = *this->Internal;
  if (!in.Initialized || in.Poses.empty())
  {
    return;
  }
  vtkPolyData* pose = in.Poses[static_cast<size_t>(this->Pose)];
  // Segment count of the shown pose (cached while the array object and its time are unchanged).
  vtkDataArray* segments =
    this->SegmentArrayName ? pose->GetPointData()->GetArray(this->SegmentArrayName) : nullptr;
  if (!segments)
  {
    this->NumberOfSegments = 0;
  }
  else if (segments != in.CountedArray || segments->GetMTime() != in.CountedTime)
  {
    std::unordered_set<long long> values;
    for (vtkIdType i = 0; i < segments->GetNumberOfTuples(); ++i)
    {
      values.insert(static_cast<long long>(segments->GetComponent(i, 0)));
    }
    in.CountedArray = segments;
    in.CountedTime = segments->GetMTime();
    in.CountedValue = static_cast<int>(values.size());
    this->NumberOfSegments = in.CountedValue;
  }
  else
  {
    this->NumberOfSegments = in.CountedValue;
  }
  in.Mesh->RemoveAllViewProps();
  const char* shown = this->ColorSegments ? in.Colors->GetColorArrayName() : this->ArrayName;
  vtkAnimSegRenderer::SetUpRenderer(in.Mesh, pose, shown, false, 0, true);
  if (in.PoseSlider)
  {
    static_cast<vtkSliderRepresentation*>(in.PoseSlider->GetRepresentation())->SetValue(this->Pose);
  }
  this->UpdateStatus();
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::UpdateStatus()
{
  Internals& in = *this->Internal;
  std::string text = "pose " + std::to_string(this->Pose) + " / " +
    std::to_string(std::max(0, this->GetNumberOfPoses() - 1));
  if (!in.Poses.empty())
  {
    const std::string file =
      vtkAnimSegPoseSeries::GetPoseFileName(in.Poses[static_cast<size_t>(this->Pose)]);
    if (!file.empty())
    {
      text += " (" + file.substr(file.find_last_of("/\\") + 1) + ")";
    }
  }
  text += "    segments: " + std::to_string(this->NumberOfSegments);
  double usedH = -1.0;
  if (auto* cleaning = vtkAnimSegCleaning::SafeDownCast(in.ResolutionAlgorithm))
  {
    usedH = cleaning->GetUsedH();
  }
  else if (auto* pipeline = vtkAnimSegSegmentation::SafeDownCast(in.ResolutionAlgorithm))
  {
    usedH = pipeline->GetUsedH();
  }
  char buffer[64];
  if (usedH >= 0.0)
  {
    std::snprintf(buffer, sizeof(buffer), "    h = %.4g", usedH);
    text += buffer;
  }
  if (this->ResolutionRange[1] > this->ResolutionRange[0] && this->ResolutionParameter == H &&
    usedH < 0.0)
  {
    std::snprintf(buffer, sizeof(buffer), "    h = %.4g", this->Resolution);
    text += buffer;
  }
  if (this->ShowingPreview)
  {
    text += "    [preview: release the slider to refine]";
  }
  if (this->Playing)
  {
    text += "    [playing]";
  }
  text += "    (h or ? for help)";
  if (!in.Message.empty())
  {
    text += "\n" + in.Message;
  }
  in.StatusText = text;
  if (in.Status)
  {
    in.Status->SetInput(text.c_str());
  }
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::SetPose(int pose)
{
  const double start = Seconds();
  const int k = this->GetNumberOfPoses();
  this->Pose = k > 0 ? std::min(std::max(pose, 0), k - 1) : std::max(pose, 0);
  this->Modified();
  if (this->Internal->Initialized)
  {
    this->ShowPose();
    this->Render();
  }
  this->LastChangeSeconds = Seconds() - start;
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::NextPose()
{
  const int k = this->GetNumberOfPoses();
  if (k > 0)
  {
    this->SetPose((this->Pose + 1) % k);
  }
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::ApplyResolution(double value)
{
  vtkAlgorithm* algorithm = this->Internal->ResolutionAlgorithm;
  const int count = static_cast<int>(std::lround(std::max(1.0, value)));
  const double h = std::min(std::max(value, 0.0), 1.0);
  if (auto* pipeline = vtkAnimSegSegmentation::SafeDownCast(algorithm))
  {
    if (this->ResolutionParameter == H)
    {
      pipeline->SetNumberOfSegments(0);
      pipeline->SetH(h);
    }
    else
    {
      pipeline->SetNumberOfSegments(count);
    }
  }
  else if (auto* cleaning = vtkAnimSegCleaning::SafeDownCast(algorithm))
  {
    if (this->ResolutionParameter == H)
    {
      cleaning->SetTargetNumberOfSegments(0);
      cleaning->SetH(h);
    }
    else
    {
      cleaning->SetTargetNumberOfSegments(count);
    }
  }
  else if (auto* merge = vtkAnimSegMotionMerge::SafeDownCast(algorithm))
  {
    if (this->ResolutionParameter == H)
    {
      vtkWarningMacro(<< "vtkAnimSegMotionMerge has no h; set ResolutionParameter to NUMBER_OF_SEGMENTS");
    }
    else
    {
      merge->SetNumberOfSegments(count);
    }
  }
}

//------------------------------------------------------------------------------
int vtkAnimSegViewer::SetResolution(double value)
{
  return this->ChangeResolution(value, false);
}

//------------------------------------------------------------------------------
int vtkAnimSegViewer::PreviewResolution(double value)
{
  return this->ChangeResolution(value, true);
}

//------------------------------------------------------------------------------
int vtkAnimSegViewer::ChangeResolution(double value, bool preview)
{
  const double start = Seconds();
  Internals& in = *this->Internal;
  if (this->ResolutionParameter == NUMBER_OF_SEGMENTS)
  {
    value = std::round(value);
  }
  if (this->ResolutionRange[1] > this->ResolutionRange[0])
  {
    value = std::min(std::max(value, this->ResolutionRange[0]), this->ResolutionRange[1]);
  }
  this->Resolution = value;
  this->Modified();
  // Keep the colours of the parts that persist: the shown colouring is the reference.
  if (this->ColorSegments && in.Initialized && !in.Poses.empty())
  {
    vtkPointData* pd = in.Poses[0]->GetPointData();
    vtkDataArray* segments = pd->GetArray(this->SegmentArrayName);
    vtkDataArray* colors = pd->GetArray(in.Colors->GetColorIndexArrayName());
    in.Colors->SetReferenceColoring(segments, colors);
  }
  this->ApplyResolution(value);
  auto* pipeline = vtkAnimSegSegmentation::SafeDownCast(in.ResolutionAlgorithm);
  this->ShowingPreview =
    preview && pipeline && pipeline->GetMethod() == vtkAnimSegSegmentation::DEFAULT;
  if (pipeline)
  {
    pipeline->SetPreview(this->ShowingPreview);
  }
  this->InvokeEvent(ResolutionChangedEvent, &value);
  int ok = 1;
  if (in.Initialized)
  {
    ok = this->UpdatePipeline();
    if (ok)
    {
      in.Message.clear();
    }
    else
    {
      in.Message = "the update failed (see the console)";
    }
    this->Pose = std::min(this->Pose, std::max(0, this->GetNumberOfPoses() - 1));
    this->ShowPose();
    if (in.ResolutionSlider)
    {
      static_cast<vtkSliderRepresentation*>(in.ResolutionSlider->GetRepresentation())
        ->SetValue(value);
    }
    this->Render();
  }
  this->LastChangeSeconds = Seconds() - start;
  return ok;
}

//------------------------------------------------------------------------------
bool vtkAnimSegViewer::HandleKey(const char* keySymbol)
{
  if (!keySymbol)
  {
    return false;
  }
  Internals& in = *this->Internal;
  const std::string key = keySymbol;
  if (key == "Right")
  {
    this->SetPose(this->Pose + 1);
  }
  else if (key == "Left")
  {
    this->SetPose(this->Pose - 1);
  }
  else if (key == "Up" || key == "Down")
  {
    if (!(this->ResolutionRange[1] > this->ResolutionRange[0]))
    {
      return false;
    }
    this->SetResolution(this->Resolution + (key == "Up" ? 1 : -1) * this->ResolutionStep);
  }
  else if (key == "space")
  {
    this->Playing = !this->Playing;
    if (in.Initialized && in.Interactor)
    {
      if (this->Playing)
      {
        in.TimerId = in.Interactor->CreateRepeatingTimer(
          static_cast<unsigned long>(std::max(1.0, 1000.0 / this->FramesPerSecond)));
      }
      else if (in.TimerId >= 0)
      {
        in.Interactor->DestroyTimer(in.TimerId);
        in.TimerId = -1;
      }
    }
    this->UpdateStatus();
    this->Render();
  }
  else if (key == "s")
  {
    char number[16];
    std::snprintf(number, sizeof(number), "%03d", this->ScreenshotCount++);
    const std::string file =
      std::string(this->ScreenshotPrefix ? this->ScreenshotPrefix : "animseg-screenshot-") + number +
      ".png";
    in.Message = this->SaveScreenshot(file.c_str()) ? "saved " + file : "could not save " + file;
    this->UpdateStatus();
    this->Render();
  }
  else if (key == "h" || key == "question")
  {
    this->HelpVisible = !this->HelpVisible;
    if (in.Help)
    {
      in.Help->SetVisibility(this->HelpVisible);
    }
    this->Render();
  }
  else if (key == "r" && in.Initialized)
  {
    vtkAnimSegRenderer::SetUpCamera(in.Mesh, this->ViewDirection, this->ViewUp, 1.0);
    this->Render();
  }
  else
  {
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::Render()
{
  if (this->Internal->Initialized && this->Internal->Window)
  {
    const double start = Seconds();
    this->Internal->Window->Render();
    this->LastRenderSeconds = Seconds() - start;
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkAnimSegViewer::GetImage()
{
  Internals& in = *this->Internal;
  if (!in.Initialized)
  {
    return nullptr;
  }
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(in.Window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  in.Image = vtkSmartPointer<vtkImageData>::New();
  in.Image->DeepCopy(grab->GetOutput());
  return in.Image;
}

//------------------------------------------------------------------------------
int vtkAnimSegViewer::SaveScreenshot(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    vtkErrorMacro(<< "no screenshot file name given");
    return 0;
  }
  vtkImageData* image = this->GetImage();
  if (!image)
  {
    vtkErrorMacro(<< "nothing to save: call Initialize() first");
    return 0;
  }
  const std::string error = AnimSegRendering::WriteMarkedPNG(image, fileName);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegViewer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ResolutionParameter: " << (this->ResolutionParameter == H ? "H" : "NUMBER_OF_SEGMENTS")
     << "\n";
  os << indent << "ResolutionRange: " << this->ResolutionRange[0] << " " << this->ResolutionRange[1]
     << "\n";
  os << indent << "ResolutionStep: " << this->ResolutionStep << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "ColorSegments: " << this->ColorSegments << "\n";
  os << indent << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "(none)")
     << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(none)") << "\n";
  os << indent << "WindowSize: " << this->WindowSize[0] << " x " << this->WindowSize[1] << "\n";
  os << indent << "OffScreen: " << this->OffScreen << "\n";
  os << indent << "FramesPerSecond: " << this->FramesPerSecond << "\n";
  os << indent << "Pose: " << this->Pose << "\n";
  os << indent << "Playing: " << this->Playing << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "LastChangeSeconds: " << this->LastChangeSeconds << "\n";
  os << indent << "LastUpstreamSeconds: " << this->LastUpstreamSeconds << "\n";
  os << indent << "LastColorSeconds: " << this->LastColorSeconds << "\n";
  os << indent << "LastRenderSeconds: " << this->LastRenderSeconds << "\n";
}
