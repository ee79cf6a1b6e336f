/**
 * @class   vtkAnimSegPoseSeries
 * @brief   The AnimSeg data model: an animation is a tree whose leaves, in order, are poses.
 *
 * An animation (a "pose series") is a vtkMultiBlockDataSet, or a
 * vtkPartitionedDataSetCollection such as vtkGroupTimeStepsFilter makes, whose leaves in
 * depth-first order are vtkPolyData poses of one triangle mesh: same number of points, same
 * triangles. Each pose may carry, in its field data, its time value (a one-tuple double array
 * named by TimeArrayName()) and the file it was read from (a string array named by
 * FileNameArrayName()); both are used in messages and by the writers.
 *
 * Validate() is the one validation routine that every AnimSeg filter and the command line use.
 * It returns an empty string for a valid series, else one message that names the pose (index and,
 * when known, file) and the fault.
 *
 * CopySeries() makes the output tree of a filter: a new vtkMultiBlockDataSet with one new
 * vtkPolyData per pose that shares the input's points, cells and arrays but owns its attribute
 * containers, so that adding arrays to the copy never modifies the caller's data (on VTK 9.1
 * vtkDataObjectTree::ShallowCopy would share the leaves themselves).
 */
#ifndef vtkAnimSegPoseSeries_h
#define vtkAnimSegPoseSeries_h

#include "AnimSegCoreModule.h"
#include "vtkObject.h"

#include "vtkWrappingHints.h"

#include <string>
#include <vector>

class vtkDataObject;
class vtkMultiBlockDataSet;
class vtkPolyData;

class ANIMSEGCORE_EXPORT vtkAnimSegPoseSeries : public vtkObject
{
public:
  static vtkAnimSegPoseSeries* New();
  vtkTypeMacro(vtkAnimSegPoseSeries, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Number of leaves of the tree (0 for a null or non-tree object).
  static int GetNumberOfPoses(vtkDataObject* series);

  /// All leaves in order, each as vtkPolyData or nullptr when a leaf is of another type (C++ only).
  VTK_WRAPEXCLUDE static std::vector<vtkPolyData*> CollectPoses(vtkDataObject* series);

  /// The leaf `index` as vtkPolyData, or nullptr when it is missing or not a vtkPolyData.
  static vtkPolyData* GetPose(vtkDataObject* series, int index);

  /// The latest modification time of the poses (their points, cells and arrays included) and of
  /// `rest` (may be null); null poses are skipped (C++ only). Caches compare it: modification
  /// times only grow, so a changed or replaced pose gives a later time.
  VTK_WRAPEXCLUDE static vtkMTimeType GetModificationTime(
    const std::vector<vtkPolyData*>& poses, vtkPolyData* rest);

  ///@{
  /**
   * Checks a pose series and returns "" when it is valid, else one message naming the first
   * fault found: not a tree, empty series, fewer than `minimumPoses` poses, a leaf that is not
   * vtkPolyData, a point-count mismatch, non-triangle cells, a malformed triangle array or a
   * triangle whose point id is outside the pose's points, connectivity differing from pose 0,
   * NaN/Inf coordinates, zero-area triangles (|cross| <= 1e-12 * (longest edge)^2: coincident or
   * collinear corners), unused vertices. `rest`, when given, is checked against the series the
   * same way and named "rest pose". With `checkGeometry` false only the structure is checked
   * (counts, cell types, point ids, connectivity): nothing that reads coordinates by index.
   */
  static std::string Validate(vtkDataObject* series, vtkPolyData* rest = nullptr,
    int minimumPoses = 1, bool checkGeometry = true);
  ///@}

  /**
   * Validate() for one pose of an animation streamed pose by pose: `series` must hold that one
   * pose, which is checked against `rest` with the same checks (geometry included) and the same
   * messages as in Validate(), naming it "pose `index`".
   */
  static std::string ValidateStreamedPose(vtkDataObject* series, vtkPolyData* rest, int index);

  /// "pose 3 ('0004.obj')" or "pose 3" when the file is unknown; "rest pose" for index -1.
  static std::string DescribePose(vtkPolyData* pose, int index);

  /// A new series with one shallow-copied leaf per pose (see the class description); the block
  /// names and the pose field data travel along. The caller owns the returned object.
  static vtkMultiBlockDataSet* CopySeries(vtkDataObject* series);

  ///@{
  /// Time value of a pose (field data), or `fallback` when it has none.
  static double GetPoseTime(vtkPolyData* pose, double fallback);
  static void SetPoseTime(vtkPolyData* pose, double time);
  ///@}

  ///@{
  /// File a pose was read from (field data), or "" when unknown.
  static std::string GetPoseFileName(vtkPolyData* pose);
  static void SetPoseFileName(vtkPolyData* pose, const std::string& fileName);
  ///@}

  ///@{
  /// Names of the field-data arrays that carry a pose's time value and source file.
  static const char* TimeArrayName() { return "TimeValue"; }
  static const char* FileNameArrayName() { return "FileName"; }
  ///@}

protected:
  vtkAnimSegPoseSeries() = default;
  ~vtkAnimSegPoseSeries() override = default;

private:
  vtkAnimSegPoseSeries(const vtkAnimSegPoseSeries&) = delete;
  void operator=(const vtkAnimSegPoseSeries&) = delete;
};

#endif
