/**
 * @class   vtkAnimSegSkinningError
 * @brief   Scores a segmentation of a mesh animation by its skinning error E_RMS
 *          (Kavan et al. 2010), as the paper's comparisons do.
 *
 * Input port 0: a pose series whose FIRST pose carries the integer point array
 * SegmentArrayName (default "SegmentId"; ids >= 0, one per point; arrays on the other poses are
 * ignored, so a shared array or per-pose copies both work). Port 1: the rest pose (optional; else
 * the pose RestPoseIndex of the series). Every pose of the series is a frame.
 *
 * Rigid assignment (Smooth off): every vertex follows its segment's least-squares transform from
 * the rest pose to each frame, a general affine 3x4 map (Fit = Affine, the default) or a rotation
 * + translation (Fit = Rigid). Smooth on: the per-segment transforms are bones and every vertex
 * gets up to MaxInfluences non-negative weights summing to 1 over the bones of its own and the
 * adjacent segments, fitted by least squares over all frames (linear-blend skin). See
 * animseg/SkinningError.h for the definitions and the degenerate-segment rule.
 *
 * E_RMS = 1000 ||A - A'||_F / sqrt(3 n k); scale-free E_RMS = E_RMS * 2 / d, d the rest pose's
 * bounding-box diagonal.
 *
 * Outputs:
 * - port 0: the copied series with ONE double point array ErrorArrayName (default
 *   "SkinningError") shared by all poses: the per-vertex RMS error over the frames on the E_RMS
 *   scale, 1000 sqrt(sum_f |e_vf|^2 / (3k)) (its RMS over the vertices is E_RMS). With Smooth on
 *   also "SkinningBones" (int, MaxInfluences components, -1 unused) and "SkinningWeights"
 *   (double, MaxInfluences components). Field data of the series: "ERMS", "ScaleFreeERMS".
 * - port 1 (vtkTable, one row): ERMS, ScaleFreeERMS, MaxError (largest reconstruction distance
 *   in mesh units), MaxErrorPoint, MaxErrorFrame, BoundingBoxDiagonal, NumberOfPoints,
 *   NumberOfFrames, NumberOfSegments, Smooth (0/1), Fit (0 affine, 1 rigid).
 * - port 2 (vtkTable, one row per frame): Frame, ERMS, ScaleFreeERMS.
 * - port 3 (vtkTable, one row per segment id 0..max): SegmentId, NumberOfPoints, ERMS,
 *   ScaleFreeERMS (ids without points have 0 points and 0 error).
 *
 * Errors (vtkErrorMacro, no output): a missing or multi-component label array, a label array
 * whose length differs from the point count, a negative or non-integer id.
 */
#ifndef vtkAnimSegSkinningError_h
#define vtkAnimSegSkinningError_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegPoseSeriesAlgorithm.h"

class vtkTable;

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegSkinningError : public vtkAnimSegPoseSeriesAlgorithm
{
public:
  static vtkAnimSegSkinningError* New();
  vtkTypeMacro(vtkAnimSegSkinningError, vtkAnimSegPoseSeriesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FitType
  {
    AFFINE = 0,
    RIGID = 1
  };

  ///@{
  /** The per-segment transform model: AFFINE (default) or RIGID (rotation + translation). */
  vtkSetClampMacro(Fit, int, AFFINE, RIGID);
  vtkGetMacro(Fit, int);
  void SetFitToAffine() { this->SetFit(AFFINE); }
  void SetFitToRigid() { this->SetFit(RIGID); }
  ///@}

  ///@{
  /** Smooth (linear-blend) weights instead of the rigid assignment. Default off. */
  vtkSetMacro(Smooth, bool);
  vtkGetMacro(Smooth, bool);
  vtkBooleanMacro(Smooth, bool);
  ///@}

  ///@{
  /** Most influences per vertex with Smooth on, 1..16. Default 4. */
  vtkSetClampMacro(MaxInfluences, int, 1, 16);
  vtkGetMacro(MaxInfluences, int);
  ///@}

  ///@{
  /** Name of the segment id point array read from the first pose. Default "SegmentId". */
  vtkSetStringMacro(SegmentArrayName);
  vtkGetStringMacro(SegmentArrayName);
  ///@}

  ///@{
  /** Name of the per-point error array of the output. Default "SkinningError". */
  vtkSetStringMacro(ErrorArrayName);
  vtkGetStringMacro(ErrorArrayName);
  ///@}

  ///@{
  /** Figures of the last successful execution (0 before): E_RMS, its scale-free variant, the
   *  largest reconstruction distance (mesh units). */
  double GetERMS() const { return this->LastERMS; }
  double GetScaleFreeERMS() const { return this->LastScaleFreeERMS; }
  double GetMaxError() const { return this->LastMaxError; }
  ///@}

  ///@{
  /** The tables of output ports 1 (summary), 2 (per frame) and 3 (per segment). */
  vtkTable* GetSummaryTable();
  vtkTable* GetFrameTable();
  vtkTable* GetSegmentTable();
  ///@}

protected:
  vtkAnimSegSkinningError();
  ~vtkAnimSegSkinningError() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;

  int Fit = AFFINE;
  bool Smooth = false;
  int MaxInfluences = 4;
  char* SegmentArrayName = nullptr;
  char* ErrorArrayName = nullptr;
  double LastERMS = 0.0;
  double LastScaleFreeERMS = 0.0;
  double LastMaxError = 0.0;

private:
  struct vtkEvaluation;
  /// Checks the array names and clears the tables; false with an error.
  bool PrepareOutputs();
  /// Reads the labels and computes the error; false with an error.
  bool Evaluate(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkEvaluation& evaluation);
  /// The per-point arrays (shared by all poses) and the field-data figures of port 0.
  void WritePointArrays(const vtkEvaluation& evaluation, vtkMultiBlockDataSet* output);

  vtkAnimSegSkinningError(const vtkAnimSegSkinningError&) = delete;
  void operator=(const vtkAnimSegSkinningError&) = delete;
};

#endif
