/**
 * @class   vtkAnimSegCleaning
 * @brief   p2p-cleaning of an over-segmentation (paper §3.2, §4.4) with h or a target count.
 *
 * Input port 0: a pose series carrying, on every pose, its cluster array (ClusterArrayName,
 * default "PoseClusterId") and one over-segmentation shared by all poses (SegmentArrayName,
 * default "SegmentId", as made by vtkAnimSegOverSegmentation in Offline or RealTime mode; a
 * per-pose Variable-mode segmentation is an error). Optional port 1: a rest pose whose vertex
 * areas are used; without it the areas are those of pose RestPoseIndex (default 0, the first
 * pose). The area of a segment is the sum of its vertices' areas (1/3 of the incident triangles'
 * areas), in exact integer units (animseg/SegmentGraph.h).
 *
 * The reduction rule (1)-(4) is applied from the last pose to the first with the ORDER-FREE
 * semantics documented in animseg/P2PCleaning.h: synchronous steps (every decision of a pose step
 * uses the segmentation at the start of the step, absorptions applied together, chains resolved to
 * their root), exact area comparisons, largest-neighbour ties broken by the smallest vertex index.
 *
 * Output: the series with SegmentArrayName replaced by the cleaned segmentation (one array object
 * shared by all leaves), numbered 0..N-1 by decreasing area (ties: smallest vertex index), every
 * segment connected; field data "ReachedSegments" (int) and "UsedH" (double).
 *
 * With TargetNumberOfSegments > 0 the filter finds an h giving exactly that many segments when one
 * exists (exact search over the critical values of h, see animseg::SolveTargetNumberOfSegments);
 * otherwise it uses the reachable count nearest to the target, says so with a warning, and
 * reports it in ReachedSegments / UsedH. The count is not monotone in h.
 *
 * The segment graph (per-segment areas, CAVs, adjacency) is cached between executions while the
 * input arrays and the area pose are unchanged, so changing H or the target re-runs only the
 * cleaning itself (a fraction of a millisecond per run), never the upstream stages.
 */
#ifndef vtkAnimSegCleaning_h
#define vtkAnimSegCleaning_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegPoseSeriesAlgorithm.h"
#include "vtkDoubleArray.h" // for the vtkNew member
#include "vtkNew.h"

#include <memory>

class vtkPoints;

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegCleaning : public vtkAnimSegPoseSeriesAlgorithm
{
public:
  static vtkAnimSegCleaning* New();
  vtkTypeMacro(vtkAnimSegCleaning, vtkAnimSegPoseSeriesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The cleaning parameter h in [0, 1]. Default 0.5: a segment is absorbed only when it is at most
   * half of its cluster in the pose and at most half of the segment it was split from — i.e. only
   * a minority piece is ever cleaned away. h = 0 keeps the over-segmentation. Ignored when
   * TargetNumberOfSegments > 0.
   */
  vtkSetClampMacro(H, double, 0.0, 1.0);
  vtkGetMacro(H, double);
  ///@}

  ///@{
  /** Number of segments wanted; 0 (the default) uses H instead. */
  vtkSetClampMacro(TargetNumberOfSegments, int, 0, VTK_INT_MAX);
  vtkGetMacro(TargetNumberOfSegments, int);
  ///@}

  ///@{
  /** Name of the per-pose cluster point array. Default "PoseClusterId". */
  vtkSetStringMacro(ClusterArrayName);
  vtkGetStringMacro(ClusterArrayName);
  ///@}

  ///@{
  /** Name of the input over-segmentation point array, replaced in the output. Default "SegmentId". */
  vtkSetStringMacro(SegmentArrayName);
  vtkGetStringMacro(SegmentArrayName);
  ///@}

  /// Results of the last execution: the count obtained, the h used (H itself, or the h found for
  /// the target), and whether the target was reached exactly (1 when no target is set).
  vtkGetMacro(ReachedSegments, int);
  vtkGetMacro(UsedH, double);
  vtkGetMacro(TargetReached, int);
  /// Number of segments of the input over-segmentation in the last execution.
  vtkGetMacro(NumberOfInputSegments, int);

  /**
   * The values of h in [0, 1] where the number of segments changes, as a 2-component array of
   * (h, count) tuples: from h on (up to the next tuple's h) the cleaning gives count segments.
   * Updates the input pipeline if needed. Returns nullptr (with an error) when the input is
   * missing or invalid. The array is owned by the filter and overwritten by the next call.
   */
  vtkDoubleArray* ComputeCriticalH();

protected:
  vtkAnimSegCleaning();
  ~vtkAnimSegCleaning() override;

  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;
  // Only the area pose needs valid geometry; it is checked separately.
  bool NeedsGeometry() override { return false; }

  double H = 0.5;
  int TargetNumberOfSegments = 0;
  char* ClusterArrayName = nullptr;
  char* SegmentArrayName = nullptr;
  int ReachedSegments = 0;
  double UsedH = 0.0;
  int TargetReached = 1;
  int NumberOfInputSegments = 0;
  vtkNew<vtkDoubleArray> CriticalH;

private:
  vtkAnimSegCleaning(const vtkAnimSegCleaning&) = delete;
  void operator=(const vtkAnimSegCleaning&) = delete;

  /// Builds (or reuses) the segment graph; false with an error reported.
  bool PrepareGraph(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest);
  /// Finds and checks each pose's cluster and segment arrays; false with an error.
  bool CollectLabelArrays(const std::vector<vtkPolyData*>& poses);
  /// Reads pose 0's segment array, checking that every pose carries the same; false with an error.
  bool ReadSharedSegmentation(const std::vector<vtkPolyData*>& poses);
  /// Builds the segment graph from the collected arrays; false with an error.
  bool BuildGraph(const std::vector<vtkPolyData*>& poses, vtkPoints* areaPoints);

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
