/**
 * @class   vtkAnimSegMotionMerge
 * @brief   The Default method's last stage: greedy bottom-up merging of adjacent segments by the
 *          least-squares fit error of their vertex trajectories, cut at exactly NumberOfSegments
 *          segments and boundary-refined.
 *
 * Input: a pose series whose first pose carries an integer point array with the initial
 * segmentation (InputArrayName, default "SegmentId", e.g. from vtkAnimSegOverSegmentation), and a
 * rest pose (port 1, or the pose RestPoseIndex). With StartFromVertices on, no initial array is
 * needed: every vertex starts as its own segment (for small meshes: about 5 kB of statistics per
 * vertex for 48 poses, ~210 MB for 42k vertices).
 *
 * Each merge joins the adjacent pair of segments whose union increases the total residual of the
 * per-segment, per-pose fits (rest pose -> every pose of the series) the least; see
 * animseg/MotionMerge.h. The settings are the Default method's (animseg::MethodSettings, with the
 * same defaults), resolved by animseg::ResolveMethodSettings: with refinement the trees of the
 * affine and the rigid cost, from the input segmentation and, within VertexTreeMemoryLimit, from
 * single vertices too, each cut and refined in several variants (animseg::CutMergeTrees), the
 * lowest exact affine error kept; without refinement the affine tree's cut. So
 * vtkAnimSegPoseFeature (RotationVector) -> vtkAnimSegPoseClustering (20 clusters on
 * RotationVector) -> vtkAnimSegOverSegmentation -> this filter gives vtkAnimSegSegmentation's
 * Default result.
 *
 * The merge trees are kept: when only NumberOfSegments (or AlternativeGroupings, Preview)
 * changes, the filter cuts and refines the cached trees without re-running the merges. The cache
 * is keyed on the modification times of the input series, its poses and the rest pose,
 * StartFromVertices, the values of the initial segmentation, the merge costs and whether trees
 * from single vertices are built. The refined results of the cached trees are remembered too
 * (the last 64 counts and settings), so that going back to a count already visited costs a copy.
 *
 * The settings are set as given and checked together when the filter executes
 * (animseg::CheckMethodSettings: one message naming every setting out of range).
 *
 * Output: the copied series with ONE integer array (SegmentArrayName, default "SegmentId"),
 * values 0..N-1 numbered in the order of first appearance by vertex index, shared by all poses;
 * field data "NumberOfSegments" (1 tuple) and "MotionMergeResidual" (the total squared residual
 * of the affine fits of the result) and, when refined, "MotionMergeUsedTwoStage",
 * "MotionMergeUsedRegrouping" and "MotionMergeUsedSpectralGrouping" (0/1: where the result came
 * from). Segments of different mesh components are never merged, so NumberOfSegments below the
 * number of components of the segment adjacency graph is an error, as is a count above the
 * number of initial segments.
 */
#ifndef vtkAnimSegMotionMerge_h
#define vtkAnimSegMotionMerge_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegPoseSeriesAlgorithm.h"

#include <memory>

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegMotionMerge : public vtkAnimSegPoseSeriesAlgorithm
{
public:
  static vtkAnimSegMotionMerge* New();
  vtkTypeMacro(vtkAnimSegMotionMerge, vtkAnimSegPoseSeriesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The number of segments of the output, >= 1. Default 18. */
  vtkSetMacro(NumberOfSegments, int);
  vtkGetMacro(NumberOfSegments, int);
  ///@}

  ///@{
  /**
   * Start from one segment per vertex instead of the input segmentation (the Default method
   * without its pose stage). Default off. Memory grows with the vertex count (see the class
   * description).
   */
  vtkSetMacro(StartFromVertices, bool);
  vtkGetMacro(StartFromVertices, bool);
  vtkBooleanMacro(StartFromVertices, bool);
  ///@}

  ///@{
  /**
   * Rounds of each boundary refinement, in [0, 100000]; 0: the affine-cost tree's cut, unrefined
   * (a pure merge). Default 10.
   */
  vtkSetMacro(NumberOfRefinementIterations, int);
  vtkGetMacro(NumberOfRefinementIterations, int);
  ///@}

  ///@{
  /**
   * With refinement: also build the merge trees from single vertices, besides those of the input
   * segmentation, when their statistics take at most this many MiB per tree
   * (animseg::VertexTreeStatisticsMiB: 13 (poses + 1) doubles per vertex, about 5 kB at 48 poses,
   * so 64 admits about 13k vertices). The lowest affine error over all trees is kept (ties: the
   * input segmentation's), so the result is never worse than without them. 0: never. Ignored
   * with StartFromVertices. Default 64.
   */
  vtkSetMacro(VertexTreeMemoryLimit, double);
  vtkGetMacro(VertexTreeMemoryLimit, double);
  ///@}

  ///@{
  /**
   * With refinement: also try the regrouped last merge and the spectral grouping of the one-stage
   * cut, keeping the lowest error, and run the multi-level cuts for the rigid-cost trees only
   * (animseg::MethodSettings::AlternativeGroupings). Default on.
   */
  vtkSetMacro(AlternativeGroupings, bool);
  vtkGetMacro(AlternativeGroupings, bool);
  vtkBooleanMacro(AlternativeGroupings, bool);
  ///@}

  ///@{
  /**
   * Return the cut of the trees without the refinement (the trees are those of the refined
   * settings, so a refined execution that follows reuses them): a re-cut of milliseconds, for
   * interactive changes of NumberOfSegments. Default off.
   */
  vtkSetMacro(Preview, bool);
  vtkGetMacro(Preview, bool);
  vtkBooleanMacro(Preview, bool);
  ///@}

  ///@{
  /** Name of the initial segmentation point array read from the first pose. Default "SegmentId". */
  vtkSetStringMacro(InputArrayName);
  vtkGetStringMacro(InputArrayName);
  ///@}

  ///@{
  /** Name of the output segment point array. Default "SegmentId". */
  vtkSetStringMacro(SegmentArrayName);
  vtkGetStringMacro(SegmentArrayName);
  ///@}

  /// Number of initial segments of the cached merge tree (0 before the first execution).
  int GetNumberOfInitialSegments() const;
  /// Smallest reachable count of the cached tree (components of the segment graph).
  int GetMinimumNumberOfSegments() const;
  /// How many times the merge tree was built (re-targeting does not build it).
  vtkGetMacro(TreeBuildCount, int);
  /// How many executions returned a remembered refined result (the refined labels of the last
  /// 64 settings of the cached trees are kept, so going back to a count already visited does not
  /// refine again).
  vtkGetMacro(RememberedResultCount, int);

protected:
  vtkAnimSegMotionMerge();
  ~vtkAnimSegMotionMerge() override;

  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;

  // The settings: zero here, the constructor sets them from animseg::MethodSettings (the
  // Default method's defaults).
  int NumberOfSegments = 0;
  bool StartFromVertices = false;
  int NumberOfRefinementIterations = 0;
  double VertexTreeMemoryLimit = 0.0;
  bool AlternativeGroupings = false;
  bool Preview = false;
  char* InputArrayName = nullptr;
  char* SegmentArrayName = nullptr;
  int TreeBuildCount = 0;
  int RememberedResultCount = 0;

private:
  vtkAnimSegMotionMerge(const vtkAnimSegMotionMerge&) = delete;
  void operator=(const vtkAnimSegMotionMerge&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
