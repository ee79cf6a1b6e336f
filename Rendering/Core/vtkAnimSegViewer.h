/**
 * @class   vtkAnimSegViewer
 * @brief   Interactive viewer of a segmented pose series: pose slider, resolution slider,
 *          play/pause, count and h on screen, key help, screenshots; drivable headless.
 *
 * Input: a pose series carrying a segmentation point array (SegmentArrayName, default
 * "SegmentId"), given as a pipeline connection (SetInputConnection, typically the output of
 * vtkAnimSegSegmentation, vtkAnimSegCleaning or vtkAnimSegMotionMerge) or as data
 * (SetInputData). With ColorSegments on (the default) the viewer colours the series itself with
 * an internal vtkAnimSegColorPropagation and shows its "SegmentColor" array; with it off it shows
 * ArrayName of the input as vtkAnimSegRenderer does (RGB directly, integers through the palette,
 * other arrays through a lookup table).
 *
 * The resolution slider drives one parameter of an upstream algorithm (SetResolutionAlgorithm):
 * - vtkAnimSegSegmentation: NumberOfSegments or H (ResolutionParameter);
 * - vtkAnimSegCleaning: TargetNumberOfSegments or H;
 * - vtkAnimSegMotionMerge: NumberOfSegments (H is not available);
 * - any other algorithm: the viewer only fires ResolutionChangedEvent (call data: a double* to
 *   the new value) and then updates the pipeline, so an observer can set whatever property it
 *   wants (C++ or Python: viewer.AddObserver(vtkAnimSegViewer.ResolutionChangedEvent, f) and read
 *   viewer.GetResolution()). The event is fired for the known classes too.
 * Only what lies downstream of that parameter re-executes (the stages cache their inputs), so a
 * change re-cleans or re-targets and recolours; the time of the last change (pipeline update and
 * render) is GetLastChangeSeconds(). While the resolution slider is dragged, a Default-method
 * vtkAnimSegSegmentation shows its unrefined merge-tree cut (PreviewResolution, milliseconds);
 * releasing the slider refines it (SetResolution; a count already refined once is remembered).
 *
 * On screen: the pose slider (bottom left), the resolution slider (bottom right, when a
 * resolution range is set: SetResolutionRange, min < max), a status line (top left: pose index
 * and file, number of segments of the shown pose, h when the resolution algorithm reports one, the
 * resolution value) and, toggled by 'h' or '?', the key bindings:
 *   Left/Right  previous/next pose        Up/Down  resolution +/- one step (ResolutionStep)
 *   space       play/pause                s        save a screenshot (ScreenshotPrefix + NNN.png)
 *   r           reset the camera          h, ?     show/hide this help
 *   q, e        quit
 * Mouse: trackball camera (rotate, pan with shift or the middle button, zoom with the wheel).
 *
 * Headless use (tests, benchmarks): OffScreen on, Initialize(), then SetPose(), SetResolution(),
 * HandleKey("Right"), Render(), GetImage() or SaveScreenshot(file); Start() is the interactive
 * event loop (it calls Initialize() when needed).
 */
#ifndef vtkAnimSegViewer_h
#define vtkAnimSegViewer_h

#include "AnimSegRenderingModule.h"
#include "vtkCommand.h"
#include "vtkObject.h"

class vtkAlgorithm;
class vtkAlgorithmOutput;
class vtkDataObject;
class vtkImageData;
class vtkRenderWindow;
class vtkRenderWindowInteractor;
class vtkRenderer;
class vtkSliderWidget;

class ANIMSEGRENDERING_EXPORT vtkAnimSegViewer : public vtkObject
{
public:
  static vtkAnimSegViewer* New();
  vtkTypeMacro(vtkAnimSegViewer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Fired before the pipeline is updated for a new resolution (call data: double* value).
  enum
  {
    ResolutionChangedEvent = vtkCommand::UserEvent + 501
  };

  /// What the resolution slider drives on a known algorithm.
  enum ResolutionParameters
  {
    NUMBER_OF_SEGMENTS = 0,
    H = 1
  };

  ///@{
  /// The pose series to show: a pipeline connection or fixed data (the last call wins).
  void SetInputConnection(vtkAlgorithmOutput* output);
  void SetInputData(vtkDataObject* series);
  ///@}

  ///@{
  /**
   * The upstream algorithm whose parameter the resolution slider drives (see the class
   * description), or nullptr (the default: the slider only fires ResolutionChangedEvent).
   */
  void SetResolutionAlgorithm(vtkAlgorithm* algorithm);
  vtkAlgorithm* GetResolutionAlgorithm();
  ///@}

  ///@{
  /// NUMBER_OF_SEGMENTS (the default) or H.
  vtkSetClampMacro(ResolutionParameter, int, NUMBER_OF_SEGMENTS, H);
  vtkGetMacro(ResolutionParameter, int);
  void SetResolutionParameterToNumberOfSegments() { this->SetResolutionParameter(NUMBER_OF_SEGMENTS); }
  void SetResolutionParameterToH() { this->SetResolutionParameter(H); }
  ///@}

  ///@{
  /**
   * Range of the resolution slider. Default [0, 0]: no slider. Values are rounded to integers for
   * NUMBER_OF_SEGMENTS.
   */
  vtkSetVector2Macro(ResolutionRange, double);
  vtkGetVector2Macro(ResolutionRange, double);
  ///@}

  ///@{
  /// Step of the Up/Down keys. Default 1 (use e.g. 0.02 for h).
  vtkSetMacro(ResolutionStep, double);
  vtkGetMacro(ResolutionStep, double);
  ///@}

  ///@{
  /// Colour the segmentation with vtkAnimSegColorPropagation (default on), or show ArrayName.
  vtkSetMacro(ColorSegments, bool);
  vtkGetMacro(ColorSegments, bool);
  vtkBooleanMacro(ColorSegments, bool);
  ///@}

  ///@{
  /// The segmentation array (default "SegmentId"), counted and coloured.
  vtkSetStringMacro(SegmentArrayName);
  vtkGetStringMacro(SegmentArrayName);
  ///@}

  ///@{
  /// The array shown when ColorSegments is off. Default "SegmentColor".
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

  ///@{
  /// Window size in pixels. Default 1000 x 700.
  vtkSetVector2Macro(WindowSize, int);
  vtkGetVector2Macro(WindowSize, int);
  ///@}

  ///@{
  /// Render off-screen (headless tests). Default off.
  vtkSetMacro(OffScreen, bool);
  vtkGetMacro(OffScreen, bool);
  vtkBooleanMacro(OffScreen, bool);
  ///@}

  ///@{
  /// Frames per second when playing. Default 12.
  vtkSetClampMacro(FramesPerSecond, double, 0.1, 240.0);
  vtkGetMacro(FramesPerSecond, double);
  ///@}

  ///@{
  /// Prefix of the screenshots saved by the 's' key: prefix + NNN + ".png". Default
  /// "animseg-screenshot-".
  vtkSetStringMacro(ScreenshotPrefix);
  vtkGetStringMacro(ScreenshotPrefix);
  ///@}

  ///@{
  /// Camera direction and up vector (as vtkAnimSegRenderer: default side view (-1,0,0), up +y).
  vtkSetVector3Macro(ViewDirection, double);
  vtkGetVector3Macro(ViewDirection, double);
  vtkSetVector3Macro(ViewUp, double);
  vtkGetVector3Macro(ViewUp, double);
  ///@}

  /// Builds the window, the sliders and the texts and shows the first pose. Returns 1, or 0 with
  /// an error when the input is missing, fails to update or is not a pose series.
  int Initialize();

  /// Initialize() when needed, render, and run the interactive event loop.
  void Start();

  ///@{
  /// The pose shown (clamped to the series); re-renders when initialized.
  void SetPose(int pose);
  int GetPose() { return this->Pose; }
  int GetNumberOfPoses();
  ///@}

  ///@{
  /**
   * The resolution: applies it to the resolution algorithm (see the class description), fires
   * ResolutionChangedEvent, updates the pipeline and re-renders. Returns 1, or 0 when the update
   * failed (the previous output stays on screen).
   */
  int SetResolution(double value);
  double GetResolution() { return this->Resolution; }
  ///@}

  ///@{
  /**
   * What dragging the resolution slider does (SetResolution is what releasing it does): with a
   * Default-method vtkAnimSegSegmentation as the resolution algorithm, its Preview is turned on,
   * so the unrefined merge-tree cut shows at once (milliseconds) instead of the refinement
   * (seconds on a 40k-vertex mesh); with any other algorithm the same as SetResolution, whose
   * re-cleaning is already interactive. GetShowingPreview() tells whether the screen shows a
   * preview that SetResolution would replace by the refined result.
   */
  int PreviewResolution(double value);
  vtkGetMacro(ShowingPreview, bool);
  ///@}

  /// Handles a key as the window would (key symbols as VTK names them: "Left", "Right", "Up",
  /// "Down", "space", "s", "h", "question", ...). Returns true when the viewer used it.
  bool HandleKey(const char* keySymbol);

  ///@{
  /// State shown on screen, for tests.
  bool GetPlaying() { return this->Playing; }
  bool GetHelpVisible() { return this->HelpVisible; }
  int GetNumberOfSegments() { return this->NumberOfSegments; }
  const char* GetStatusText();
  ///@}

  ///@{
  /**
   * Wall times in seconds: of the last SetPose/SetResolution as a whole (pipeline update and
   * render), and its parts: the upstream pipeline's update (the input connection's producer),
   * the colouring (the internal vtkAnimSegColorPropagation), and the last render.
   */
  vtkGetMacro(LastChangeSeconds, double);
  vtkGetMacro(LastUpstreamSeconds, double);
  vtkGetMacro(LastColorSeconds, double);
  vtkGetMacro(LastRenderSeconds, double);
  ///@}

  /// Renders the window (when initialized).
  void Render();

  /// The current image of the window (RGB), or nullptr before Initialize().
  vtkImageData* GetImage();

  /// Writes the current image as PNG, marked as AnimSeg's (a tEXt chunk) and atomically; an
  /// existing file is replaced only when AnimSeg wrote it (AnimSegStagedFile.h). Returns 1 on
  /// success.
  int SaveScreenshot(const char* fileName);

  ///@{
  /// The parts, after Initialize().
  vtkRenderWindow* GetRenderWindow();
  vtkRenderer* GetRenderer();
  vtkRenderWindowInteractor* GetInteractor();
  /// The slider widgets (nullptr before Initialize(); the resolution slider also without a range).
  vtkSliderWidget* GetPoseSlider();
  vtkSliderWidget* GetResolutionSlider();
  ///@}

  /// Advances to the next pose, wrapping around (the play timer calls it).
  void NextPose();

protected:
  vtkAnimSegViewer();
  ~vtkAnimSegViewer() override;

  void ShowPose();
  void UpdateStatus();
  void ApplyResolution(double value);
  int UpdatePipeline();

  int ResolutionParameter = NUMBER_OF_SEGMENTS;
  double ResolutionRange[2] = { 0.0, 0.0 };
  double ResolutionStep = 1.0;
  double Resolution = 0.0;
  bool ColorSegments = true;
  char* SegmentArrayName = nullptr;
  char* ArrayName = nullptr;
  int WindowSize[2] = { 1000, 700 };
  bool OffScreen = false;
  double FramesPerSecond = 12.0;
  char* ScreenshotPrefix = nullptr;
  double ViewDirection[3] = { -1.0, 0.0, 0.0 };
  double ViewUp[3] = { 0.0, 1.0, 0.0 };
  int Pose = 0;
  bool Playing = false;
  bool HelpVisible = false;
  int NumberOfSegments = 0;
  int ScreenshotCount = 0;
  double LastChangeSeconds = 0.0;
  double LastUpstreamSeconds = 0.0;
  double LastColorSeconds = 0.0;
  double LastRenderSeconds = 0.0;

private:
  int ChangeResolution(double value, bool preview);
  bool ShowingPreview = false;

  vtkAnimSegViewer(const vtkAnimSegViewer&) = delete;
  void operator=(const vtkAnimSegViewer&) = delete;

  struct Internals;
  Internals* Internal;
};

#endif
