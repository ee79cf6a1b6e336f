/**
 * @class   vtkAnimSegOverSegmentation
 * @brief   Over-segmentation of a pose series from its per-pose clusters (paper §3.1, §4.2, §4.3).
 *
 * Input: a pose series whose every pose carries a per-vertex integer cluster array
 * (ClusterArrayName, default "PoseClusterId", e.g. from vtkAnimSegPoseClustering). Only labels are
 * read: the coordinates are not needed.
 *
 * The segments are the connected components of the mesh graph that keeps only the edges whose two
 * vertices share their cluster in EVERY pose (equal clustering animation vectors), numbered
 * 0..N-1 in the order of their smallest vertex; see animseg/OverSegmentation.h.
 *
 * Modes:
 * - Offline (default): all poses at once. Output: ONE SegmentId array object shared by all leaves;
 *   field data "NumberOfSegments" (1 tuple) on the output.
 * - RealTime: the same result, maintained incrementally by an animseg::OverSegmentationBuilder
 *   kept between executions (it stores the per-pose labels, never coordinates). When the filter
 *   re-executes, poses whose cluster arrays are unchanged (same array object and modification time,
 *   or equal values) are not touched; changed poses are replaced, new poses appended, missing
 *   trailing poses removed, each in O(#E) independent of the number of poses
 *   (GetNumberOfPoseUpdates() tells how many poses the last execution processed). The output is
 *   identical to Offline.
 * - Variable: one segmentation per pose: pose j carries the over-segmentation of poses j and j+1
 *   (the current pose joined with the next one, paper §4.3), the last pose the connected
 *   components of its own clusters. Each pose has its own SegmentId array; the field data
 *   "NumberOfSegments" has one tuple per pose.
 */
#ifndef vtkAnimSegOverSegmentation_h
#define vtkAnimSegOverSegmentation_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegPoseSeriesAlgorithm.h"

#include <memory>

class vtkIntArray;

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegOverSegmentation : public vtkAnimSegPoseSeriesAlgorithm
{
public:
  static vtkAnimSegOverSegmentation* New();
  vtkTypeMacro(vtkAnimSegOverSegmentation, vtkAnimSegPoseSeriesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ModeType
  {
    OFFLINE = 0,
    REAL_TIME = 1,
    VARIABLE = 2
  };

  ///@{
  /** Offline (default), RealTime or Variable; see the class description. */
  vtkSetClampMacro(Mode, int, OFFLINE, VARIABLE);
  vtkGetMacro(Mode, int);
  void SetModeToOffline() { this->SetMode(OFFLINE); }
  void SetModeToRealTime() { this->SetMode(REAL_TIME); }
  void SetModeToVariable() { this->SetMode(VARIABLE); }
  ///@}

  ///@{
  /** Name of the per-pose cluster point array read from every pose. Default "PoseClusterId". */
  vtkSetStringMacro(ClusterArrayName);
  vtkGetStringMacro(ClusterArrayName);
  ///@}

  ///@{
  /** Name of the output segment point array. Default "SegmentId". */
  vtkSetStringMacro(SegmentArrayName);
  vtkGetStringMacro(SegmentArrayName);
  ///@}

  /// Number of segments of the last execution (Variable: of the first pose's segmentation).
  vtkGetMacro(NumberOfSegments, int);

  /// RealTime: number of poses added, replaced or removed by the last execution (0 otherwise).
  vtkGetMacro(NumberOfPoseUpdates, int);

protected:
  vtkAnimSegOverSegmentation();
  ~vtkAnimSegOverSegmentation() override;

  bool NeedsGeometry() override { return false; }
  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;

  int Mode = OFFLINE;
  char* ClusterArrayName = nullptr;
  char* SegmentArrayName = nullptr;
  int NumberOfSegments = 0;
  int NumberOfPoseUpdates = 0;

private:
  /// Finds and checks each pose's cluster array; false with an error naming the pose.
  bool CollectClusterArrays(const std::vector<vtkPolyData*>& poses);
  /// Reads the labels of pose p (into the internals); false with an error, the real-time state
  /// then dropped.
  bool ReadLabels(const std::vector<vtkPolyData*>& poses, int p);
  /// RealTime: brings the builder up to the poses (a new builder for a new mesh, then the
  /// poses whose cluster arrays changed replaced, removed or added); false with an error.
  bool UpdateBuilder(const std::vector<vtkPolyData*>& poses);
  bool ReplaceChangedPoses(const std::vector<vtkPolyData*>& poses);
  /// Offline and Variable: the segmentation of all poses at once, written to `output`, its
  /// segment counts to `count`; false with an error.
  bool ExecuteAllPoses(
    const std::vector<vtkPolyData*>& poses, vtkMultiBlockDataSet* output, vtkIntArray* count);

  vtkAnimSegOverSegmentation(const vtkAnimSegOverSegmentation&) = delete;
  void operator=(const vtkAnimSegOverSegmentation&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
