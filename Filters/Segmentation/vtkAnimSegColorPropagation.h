/**
 * @class   vtkAnimSegColorPropagation
 * @brief   Temporally coherent segment colours (paper §4.1): a 12-hue wheel, adjacent segments
 *          never alike, colours carried from pose to pose by overlap.
 *
 * Input port 0: a pose series whose poses carry a segmentation as a point array
 * (SegmentArrayName, default "SegmentId", non-negative integers): either one segmentation shared
 * by every pose (the same array object, or arrays with equal values), or one per pose (the
 * variable mode, or one pose at several resolutions given as several leaves). Coordinates are not
 * used (only labels and the triangles), so poses are validated structurally only.
 *
 * Output: the series with two point arrays added to every pose:
 * - ColorArrayName (default "SegmentColor"): vtkUnsignedCharArray, 3 components (RGB), the
 *   palette colour of the vertex's segment, ready for a mapper in direct-scalars colour mode;
 * - ColorIndexArrayName (default "SegmentColorIndex"): vtkIntArray, the palette index (see
 *   GetPaletteColor and FillLookupTable).
 * When the segmentation is shared, it is coloured once and both arrays are ONE object each,
 * shared by all leaves. Otherwise the first pose is coloured and each further pose takes its
 * colours from the pose before by overlap (animseg/ColorPropagation.h: a segment keeps the colour
 * of the previous segment it overlaps most unless another segment overlaps that one more or it
 * would clash with a neighbour); consecutive poses with equal segmentations share their arrays.
 * With PropagateColors off, every distinct segmentation is coloured on its own.
 *
 * Palette (ring 0, indices 0..11): red, green, blue, yellow, cyan, magenta, orange, spring green,
 * violet, chartreuse, azure, rose (full saturation: 255/128/0 components); indices >= 12 are
 * darker/lighter rings of the same hues, then generated colours (animseg/ColorPropagation.h).
 * Adjacent segments (a triangle edge joins them) never share a palette index; more than 12
 * colours are used only where a segment has 12 or more differently coloured neighbours.
 *
 * A reference colouring (SetReferenceColoring: a segmentation and its per-point palette indices
 * of the same mesh, e.g. the previous output of this filter at another resolution) makes the
 * first pose take its colours from the reference by the same overlap rule instead of being
 * coloured afresh, so that a viewer changing the resolution keeps the colours of the parts that
 * persist.
 *
 * After an execution, GetNumberOfColors() is the number of palette entries used (largest index
 * + 1, over all poses), GetSharedSegmentation() whether one segmentation was found, and
 * GetNumberOfDistinctSegmentations() how many different ones were coloured.
 */
#ifndef vtkAnimSegColorPropagation_h
#define vtkAnimSegColorPropagation_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegPoseSeriesAlgorithm.h"

class vtkDataArray;
class vtkIntArray;
class vtkLookupTable;

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegColorPropagation : public vtkAnimSegPoseSeriesAlgorithm
{
public:
  static vtkAnimSegColorPropagation* New();
  vtkTypeMacro(vtkAnimSegColorPropagation, vtkAnimSegPoseSeriesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Name of the input segmentation point array. Default "SegmentId".
  vtkSetStringMacro(SegmentArrayName);
  vtkGetStringMacro(SegmentArrayName);
  ///@}

  ///@{
  /// Name of the output RGB point array (unsigned char, 3 components). Default "SegmentColor".
  vtkSetStringMacro(ColorArrayName);
  vtkGetStringMacro(ColorArrayName);
  ///@}

  ///@{
  /// Name of the output palette-index point array (int). Default "SegmentColorIndex".
  vtkSetStringMacro(ColorIndexArrayName);
  vtkGetStringMacro(ColorIndexArrayName);
  ///@}

  ///@{
  /**
   * Carry colours from pose to pose by overlap when the poses' segmentations differ. Default on.
   * Off: every distinct segmentation is coloured independently (as the first pose).
   */
  vtkSetMacro(PropagateColors, bool);
  vtkGetMacro(PropagateColors, bool);
  vtkBooleanMacro(PropagateColors, bool);
  ///@}

  ///@{
  /**
   * Prefer colours that no segment within two steps of the segment graph has (the paper's 2-ring
   * neighbourhood) when one is free; the neighbour rule holds either way. Default on.
   */
  vtkSetMacro(AvoidSecondRing, bool);
  vtkGetMacro(AvoidSecondRing, bool);
  vtkBooleanMacro(AvoidSecondRing, bool);
  ///@}

  ///@{
  /**
   * The reference colouring (see the class description): a one-component integer segmentation
   * and the per-point palette indices of it, both with one value per point. The arrays are
   * copied. ClearReferenceColoring() (or nullptr) removes it. Default: none.
   */
  void SetReferenceColoring(vtkDataArray* segments, vtkDataArray* colorIndices);
  void ClearReferenceColoring() { this->SetReferenceColoring(nullptr, nullptr); }
  bool HasReferenceColoring();
  ///@}

  ///@{
  /// Results of the last execution (see the class description).
  vtkGetMacro(NumberOfColors, int);
  vtkGetMacro(SharedSegmentation, bool);
  vtkGetMacro(NumberOfDistinctSegmentations, int);
  ///@}

  ///@{
  /**
   * RGB of palette colour `index` (0..255 components, or 0..1 for the double version); a negative
   * index gives mid grey.
   */
  static void GetPaletteColor(int index, unsigned char rgb[3]);
  static void GetPaletteColorDouble(int index, double rgb[3]);
  ///@}

  /**
   * Fills `lut` so that it maps palette index i to palette colour i for i = 0..numberOfColors-1
   * (at least 1): numberOfColors table values, table range [-0.5, numberOfColors - 0.5], opaque.
   * Use with the ColorIndexArrayName array as scalars.
   */
  static void FillLookupTable(vtkLookupTable* lut, int numberOfColors);

protected:
  vtkAnimSegColorPropagation();
  ~vtkAnimSegColorPropagation() override;

  bool NeedsGeometry() override { return false; }
  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;

  char* SegmentArrayName = nullptr;
  char* ColorArrayName = nullptr;
  char* ColorIndexArrayName = nullptr;
  bool PropagateColors = true;
  bool AvoidSecondRing = true;
  int NumberOfColors = 0;
  bool SharedSegmentation = false;
  int NumberOfDistinctSegmentations = 0;
  vtkIntArray* ReferenceSegments = nullptr;
  vtkIntArray* ReferenceColorIndices = nullptr;

private:
  struct vtkPropagation;
  /// Finds and checks each pose's segment array and the runs of equal ones; false with an error.
  bool CollectSegmentArrays(vtkPropagation& run);
  /// Checks and reads the reference colouring (SetReferenceColoring); false with an error.
  bool ReadReferenceColoring(vtkPropagation& run);
  /// Colours the run that starts at pose p; false with an error.
  bool ColorRun(vtkPropagation& run, int p);

  vtkAnimSegColorPropagation(const vtkAnimSegColorPropagation&) = delete;
  void operator=(const vtkAnimSegColorPropagation&) = delete;
};

#endif
