/**
 * @class   vtkAnimSegRenderer
 * @brief   Renders poses coloured by a point array, with a legend, alone or as a contact sheet
 *          (a grid of panels), off-screen, to an image or a PNG file.
 *
 * A panel is one pose (vtkPolyData) coloured by one of its point arrays, with a caption. Panels
 * are laid out in a grid of Columns columns (0, the default: ceil(sqrt(N))) of PanelSize pixels
 * each, all in one render window with one viewport per panel. Typical uses:
 * - one pose: AddPanel(pose, "SegmentColor", "pose 0"), WritePNG("pose.png");
 * - N poses of a series side by side: AddPosesOfSeries(series, "SegmentColor", step);
 * - one pose at several segmentations: AddPanel for each segmented copy, with its caption.
 *
 * How an array colours a panel:
 * - an unsigned char array with 3 or 4 components (e.g. "SegmentColor" of
 *   vtkAnimSegColorPropagation) gives the colours directly;
 * - an integer-valued one-component array (e.g. "SegmentColorIndex", "SegmentId",
 *   "PoseClusterId") is mapped through the AnimSeg palette (value i -> palette colour i, see
 *   animseg/ColorPropagation.h; negative values grey);
 * - any other one-component array is mapped through a blue-to-red lookup table over its range;
 * - no array name (or a missing array) renders the mesh in light grey.
 * Legend (ShowLegend, default on): for a continuous array a scalar bar; otherwise a legend box of
 * the panel's distinct colours, largest first (at most MaximumLegendEntries), each a colour swatch
 * labelled with its value ("SegmentId 7  812 v") or its colour ("#FF0000  812 v") and its vertex
 * count. A segment colouring has at most 12 distinct colours on the wheel, so its legend lists
 * colours, not segments.
 *
 * The camera looks along ViewDirection (default (-1, 0, 0): the side view of the shared horse and
 * elephant, whose up axis is +y) with ViewUp (default (0, 1, 0)), fitted to each panel's pose and
 * scaled by Zoom. With Lighting off (default on) the surface shows its colours unshaded, which the
 * rendering tests use to compare pixels with the segment colours.
 *
 * Rendering happens in an off-screen render window (OffScreen, default on); Debian's VTK needs an
 * X server for that (run under xvfb-run). Render() returns 0 with an error when there is no panel
 * or the window cannot render.
 */
#ifndef vtkAnimSegRenderer_h
#define vtkAnimSegRenderer_h

#include "AnimSegRenderingModule.h"
#include "vtkObject.h"

class vtkDataObject;
class vtkImageData;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;

class ANIMSEGRENDERING_EXPORT vtkAnimSegRenderer : public vtkObject
{
public:
  static vtkAnimSegRenderer* New();
  vtkTypeMacro(vtkAnimSegRenderer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The panels. AddPanel returns the new panel's index. `arrayName` may be null (plain grey);
   * `caption` may be null (no caption). The pose is referenced, not copied.
   */
  int AddPanel(vtkPolyData* pose, const char* arrayName, const char* caption);
  void ClearPanels();
  int GetNumberOfPanels();
  ///@}

  /**
   * Adds one panel per pose of a series (poses 0, step, 2 step, ..., at most maximumPanels when
   * positive), captioned "pose i" (and the pose's file name when known). Returns the number of
   * panels added (0 for a non-series).
   */
  int AddPosesOfSeries(vtkDataObject* series, const char* arrayName, int step, int maximumPanels);

  ///@{
  /// Number of columns of the grid; 0 (the default) uses ceil(sqrt(number of panels)).
  vtkSetClampMacro(Columns, int, 0, 1024);
  vtkGetMacro(Columns, int);
  ///@}

  /// The largest width and height of the whole image, in pixels: Render() fails beyond it.
  enum { MAXIMUM_IMAGE_SIDE = 8192 };

  ///@{
  /// Size of one panel in pixels. Default 400 x 400.
  vtkSetVector2Macro(PanelSize, int);
  vtkGetVector2Macro(PanelSize, int);
  ///@}

  ///@{
  /// Background colour (0..1). Default white.
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  ///@}

  ///@{
  /// Camera direction of view and up vector (see the class description).
  vtkSetVector3Macro(ViewDirection, double);
  vtkGetVector3Macro(ViewDirection, double);
  vtkSetVector3Macro(ViewUp, double);
  vtkGetVector3Macro(ViewUp, double);
  ///@}

  ///@{
  /// Camera zoom factor after fitting the pose. Default 1.
  vtkSetClampMacro(Zoom, double, 0.01, 100.0);
  vtkGetMacro(Zoom, double);
  ///@}

  ///@{
  /// Show a legend in each panel. Default on.
  vtkSetMacro(ShowLegend, bool);
  vtkGetMacro(ShowLegend, bool);
  vtkBooleanMacro(ShowLegend, bool);
  ///@}

  ///@{
  /// Show each panel's caption. Default on.
  vtkSetMacro(ShowCaptions, bool);
  vtkGetMacro(ShowCaptions, bool);
  vtkBooleanMacro(ShowCaptions, bool);
  ///@}

  ///@{
  /// Largest number of entries of a legend box. Default 16.
  vtkSetClampMacro(MaximumLegendEntries, int, 1, 256);
  vtkGetMacro(MaximumLegendEntries, int);
  ///@}

  ///@{
  /// Shade the surface (on, the default) or show its colours unlit.
  vtkSetMacro(Lighting, bool);
  vtkGetMacro(Lighting, bool);
  vtkBooleanMacro(Lighting, bool);
  ///@}

  ///@{
  /// Render off-screen (default on).
  vtkSetMacro(OffScreen, bool);
  vtkGetMacro(OffScreen, bool);
  vtkBooleanMacro(OffScreen, bool);
  ///@}

  /// Builds the scene and renders it. Returns 1 on success, 0 (with an error) on failure.
  int Render();

  /// The image of the last Render() (RGB, unsigned char), or nullptr before it.
  vtkImageData* GetImage();

  /// Render() and write the image as PNG, marked as AnimSeg's (a tEXt chunk) and atomically; an
  /// existing file is replaced only when AnimSeg wrote it, never a panel's source file
  /// (AnimSegStagedFile.h). Returns 1 on success, 0 on failure (a vtkErrorMacro line).
  int WritePNG(const char* fileName);

  /// The render window (created on first use).
  vtkRenderWindow* GetRenderWindow();

  /// The renderer of panel `index` after Render(), or nullptr.
  vtkRenderer* GetPanelRenderer(int index);

  /**
   * Sets up `renderer` to show `pose` coloured by `arrayName` as described above (an actor, and
   * a legend when `legend` is true); used by the panels and by vtkAnimSegViewer. Returns the
   * number of distinct colours for a discrete colouring, 0 for a continuous one, -1 when the
   * array is absent.
   */
  static int SetUpRenderer(vtkRenderer* renderer, vtkPolyData* pose, const char* arrayName,
    bool legend, int maximumLegendEntries, bool lighting);

  /// Points the active camera of `renderer` along `direction` with `up`, fitted to the scene.
  static void SetUpCamera(vtkRenderer* renderer, const double direction[3], const double up[3],
    double zoom);

protected:
  vtkAnimSegRenderer();
  ~vtkAnimSegRenderer() override;

  int Columns = 0;
  int PanelSize[2] = { 400, 400 };
  double Background[3] = { 1.0, 1.0, 1.0 };
  double ViewDirection[3] = { -1.0, 0.0, 0.0 };
  double ViewUp[3] = { 0.0, 1.0, 0.0 };
  double Zoom = 1.0;
  bool ShowLegend = true;
  bool ShowCaptions = true;
  int MaximumLegendEntries = 16;
  bool Lighting = true;
  bool OffScreen = true;

private:
  vtkAnimSegRenderer(const vtkAnimSegRenderer&) = delete;
  void operator=(const vtkAnimSegRenderer&) = delete;

  struct Internals;
  Internals* Internal;
};

#endif
