/**
 * @class   vtkAnimSegPoseFeature
 * @brief   Per-pose deformation features against a rest pose (paper §3.1).
 *
 * For every pose of the input series and every triangle, the deformation gradient against the
 * rest pose (Sumner & Popović 2004) and its polar decomposition Q = R S give the features (see
 * animseg/PoseFeatures.h and animseg/DeformationGradient.h):
 * - RotationAngle  (on by default) the angle of R in radians, in [0, pi] (the paper's feature),
 * - RotationVector (off) the axis-angle vector of R, 3 components,
 * - Stretch        (off) ||S - I||_F,
 * - Displacement   (off) the vertex position minus its rest position, 3 components.
 * Each selected feature is written as a point-data double array on every output pose, the
 * per-vertex value being the mean over the incident triangles weighted by their REST-pose areas
 * (the rotation vector averaged component-wise). With ComputeCellFeatures on, the per-triangle
 * values of RotationAngle, RotationVector and Stretch are also written as cell-data arrays of the
 * same names (Displacement has no per-triangle value).
 *
 * Rest pose: the vtkPolyData on input port 1 when connected (SetRestPoseConnection /
 * SetRestPoseData), else pose RestPoseIndex (default 0) of the series. The choice matters:
 * horse-gallop's rest.obj is far from every frame (median rotation about 42 degrees), so a
 * rest-relative feature carries a large offset everywhere; choose it deliberately.
 *
 * Per-pose caching: the filter keeps the arrays it computed. When it re-executes with the same
 * rest pose, connectivity and feature settings, a pose whose points are the same vtkPoints
 * object with the same modification time as before reuses its arrays (the same array objects);
 * only changed or new poses are computed (GetNumberOfPosesComputed()). Poses are computed in
 * parallel (NumberOfThreads), with identical results for any thread count.
 */
#ifndef vtkAnimSegPoseFeature_h
#define vtkAnimSegPoseFeature_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegPoseSeriesAlgorithm.h"

#include <memory>

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegPoseFeature : public vtkAnimSegPoseSeriesAlgorithm
{
public:
  static vtkAnimSegPoseFeature* New();
  vtkTypeMacro(vtkAnimSegPoseFeature, vtkAnimSegPoseSeriesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Compute the rotation angle (radians, [0, pi]). Default on. */
  vtkSetMacro(ComputeRotationAngle, bool);
  vtkGetMacro(ComputeRotationAngle, bool);
  vtkBooleanMacro(ComputeRotationAngle, bool);
  ///@}

  ///@{
  /** Compute the rotation vector (axis times angle, 3 components). Default off. */
  vtkSetMacro(ComputeRotationVector, bool);
  vtkGetMacro(ComputeRotationVector, bool);
  vtkBooleanMacro(ComputeRotationVector, bool);
  ///@}

  ///@{
  /** Compute the stretch ||S - I||_F. Default off. */
  vtkSetMacro(ComputeStretch, bool);
  vtkGetMacro(ComputeStretch, bool);
  vtkBooleanMacro(ComputeStretch, bool);
  ///@}

  ///@{
  /** Compute the displacement from the rest pose (3 components). Default off. */
  vtkSetMacro(ComputeDisplacement, bool);
  vtkGetMacro(ComputeDisplacement, bool);
  vtkBooleanMacro(ComputeDisplacement, bool);
  ///@}

  ///@{
  /** Also write per-triangle (cell-data) arrays of angle, vector and stretch. Default off. */
  vtkSetMacro(ComputeCellFeatures, bool);
  vtkGetMacro(ComputeCellFeatures, bool);
  vtkBooleanMacro(ComputeCellFeatures, bool);
  ///@}

  ///@{
  /** Name of the rotation-angle arrays. Default "RotationAngle". */
  vtkSetStringMacro(RotationAngleArrayName);
  vtkGetStringMacro(RotationAngleArrayName);
  ///@}

  ///@{
  /** Name of the rotation-vector arrays. Default "RotationVector". */
  vtkSetStringMacro(RotationVectorArrayName);
  vtkGetStringMacro(RotationVectorArrayName);
  ///@}

  ///@{
  /** Name of the stretch arrays. Default "Stretch". */
  vtkSetStringMacro(StretchArrayName);
  vtkGetStringMacro(StretchArrayName);
  ///@}

  ///@{
  /** Name of the displacement array. Default "Displacement". */
  vtkSetStringMacro(DisplacementArrayName);
  vtkGetStringMacro(DisplacementArrayName);
  ///@}

  /// Number of poses whose features the last execution computed (the others came from the
  /// per-pose cache).
  vtkGetMacro(NumberOfPosesComputed, int);

protected:
  vtkAnimSegPoseFeature();
  ~vtkAnimSegPoseFeature() override;

  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;

  bool ComputeRotationAngle = true;
  bool ComputeRotationVector = false;
  bool ComputeStretch = false;
  bool ComputeDisplacement = false;
  bool ComputeCellFeatures = false;
  char* RotationAngleArrayName = nullptr;
  char* RotationVectorArrayName = nullptr;
  char* StretchArrayName = nullptr;
  char* DisplacementArrayName = nullptr;
  int NumberOfPosesComputed = 0;

private:
  /// Checks the selection (the start of the rest key); false with an error.
  bool CheckSelection();
  /// Rebuilds the rest-pose part (and forgets every cached pose) unless the rest pose,
  /// connectivity and selection are those of the cached results; false with an error.
  bool PrepareRest(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest);
  /// Computes the poses `todo` into the internal next cache (in parallel); false with an error.
  bool ComputePoses(const std::vector<vtkPolyData*>& poses, const std::vector<int>& todo);

  vtkAnimSegPoseFeature(const vtkAnimSegPoseFeature&) = delete;
  void operator=(const vtkAnimSegPoseFeature&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
