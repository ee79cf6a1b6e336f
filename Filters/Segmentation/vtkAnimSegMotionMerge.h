/**
 * @class   vtkAnimSegMotionMerge
 * @brief   Greedy bottom-up merging of adjacent segments by the least-squares affine-fit error of
 *          their vertex trajectories, to exactly NumberOfSegments segments.
 *
 * Input: a pose series whose first pose carries an integer point array with the initial
 * segmentation (InputArrayName, default "SegmentId", e.g. from vtkAnimSegOverSegmentation), and a
 * rest pose (port 1, or the pose RestPoseIndex). With StartFromVertices on, no initial array is
 * needed: every vertex starts as its own segment (for small meshes: about 5 kB of statistics per
 * vertex for 48 poses, ~210 MB for 42k vertices).
 *
 * Each step merges the adjacent pair of segments whose union increases the total residual of
 * the per-segment, per-pose affine fits (rest pose → every pose of the series) the least; see
 * animseg/MotionMerge.h. The whole merge tree is kept: when only NumberOfSegments changes, the
 * filter re-targets by cutting the cached tree (O(#V)) without re-running the merges. The cache is
 * keyed on the modification times of the input series, its poses and the rest pose, the
 * StartFromVertices flag, the values of the initial segmentation, the MergeCost and whether the
 * trees from single vertices are built (VertexTreeMemoryLimit). With RefineResult, the
 * refined results of the cached trees are remembered too (the last 64 counts and refinement
 * settings), so that going back to a count already visited costs a copy, not a refinement.
 *
 * Output: the copied series with ONE integer array (SegmentArrayName, default "SegmentId"),
 * values 0..N−1 numbered in the order of first appearance by vertex index, shared by all poses;
 * field data "NumberOfSegments" (1 tuple) and "MotionMergeResidual" (the total squared residual
 * of the affine fits of the result; with RefineResult, of the refined result, and also
 * "MotionMergeUsedTwoStage", "MotionMergeUsedRegrouping" and "MotionMergeUsedSpectralGrouping"
 * 0/1). Segments of different mesh components are never merged, so
 * NumberOfSegments below the number of components of the segment adjacency graph is an error, as
 * is a count above the number of initial segments.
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
  /** The number of segments of the output, >= 1. Default 10. */
  vtkSetClampMacro(NumberOfSegments, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfSegments, int);
  ///@}

  ///@{
  /**
   * Start from one segment per vertex instead of the input segmentation (no per-pose stage).
   * Default off. Memory grows with the vertex count (see the class description).
   */
  vtkSetMacro(StartFromVertices, bool);
  vtkGetMacro(StartFromVertices, bool);
  vtkBooleanMacro(StartFromVertices, bool);
  ///@}

  ///@{
  /**
   * Refine the result too (animseg::CutAndRefine): boundary refinement of the cut, and, with
   * TwoStageFactor > 1, also cut at TwoStageFactor x NumberOfSegments, refine, merge again to
   * NumberOfSegments and refine, keeping whichever has the lower error. Default off (a pure
   * merge; chain vtkAnimSegBoundaryRefinement for the one-stage result). On is the default
   * pipeline's choice: on horse- and elephant-gallop it is the variant that reaches the
   * reference figures at every count (e.g. elephant, 10 segments: 7.94 one-stage, 7.44 two-stage).
   * Changing NumberOfSegments still reuses the merge tree; only the refinements re-run.
   */
  vtkSetMacro(RefineResult, bool);
  vtkGetMacro(RefineResult, bool);
  vtkBooleanMacro(RefineResult, bool);
  ///@}

  ///@{
  /** RefineResult: cap on the rounds of each refinement. Default 10. */
  vtkSetClampMacro(MaximumNumberOfRefinementIterations, int, 0, 100000);
  vtkGetMacro(MaximumNumberOfRefinementIterations, int);
  ///@}

  ///@{
  /** RefineResult: the two-stage factor (<= 1 disables the two-stage variant). Default 2. */
  vtkSetClampMacro(TwoStageFactor, double, 0.0, 1000.0);
  vtkGetMacro(TwoStageFactor, double);
  ///@}

  ///@{
  /**
   * RefineResult: the multi-level factor (animseg::MotionMergeRefineParameters::MultiLevelFactor:
   * cut at MultiLevelFactor x NumberOfSegments, then refine and merge by halves down to
   * NumberOfSegments; <= 1 disables it). Default 1 (off); the Default preset of
   * vtkAnimSegSegmentation sets 4.
   */
  vtkSetClampMacro(MultiLevelFactor, double, 0.0, 1000.0);
  vtkGetMacro(MultiLevelFactor, double);
  ///@}

  ///@{
  /**
   * RefineResult: run the multi-level variant only for the rigid-cost tree(s)
   * (animseg::MotionMergeRefineParameters::MultiLevelRigidTreesOnly). Default off; the Default
   * preset of vtkAnimSegSegmentation turns it on with its alternative groupings.
   */
  vtkSetMacro(MultiLevelRigidTreesOnly, bool);
  vtkGetMacro(MultiLevelRigidTreesOnly, bool);
  vtkBooleanMacro(MultiLevelRigidTreesOnly, bool);
  ///@}

  ///@{
  /**
   * RefineResult: also regroup the last merge of the two-stage and multi-level variants
   * (animseg::MotionMergeRefineParameters::RegroupLastMerge: whole refined segments exchanged
   * between the groups while that lowers the affine error, then refined too; the lower error is
   * kept). Default off; the Default preset of vtkAnimSegSegmentation turns it on.
   */
  vtkSetMacro(RegroupLastMerge, bool);
  vtkGetMacro(RegroupLastMerge, bool);
  vtkBooleanMacro(RegroupLastMerge, bool);
  ///@}

  ///@{
  /**
   * RefineResult: the spectral grouping factor of the one-stage variant
   * (animseg::MotionMergeRefineParameters::SpectralGroupingFactor: the tree's cut at
   * Factor x NumberOfSegments grouped spectrally into NumberOfSegments connected groups, then
   * refined too; the lower error is kept; <= 1 disables it). Default 1 (off); the Default preset
   * of vtkAnimSegSegmentation sets 8.
   */
  vtkSetClampMacro(SpectralGroupingFactor, double, 0.0, 1000.0);
  vtkGetMacro(SpectralGroupingFactor, double);
  ///@}

  ///@{
  /**
   * Also build the merge trees (of the same MergeCost) from single vertices, besides those of
   * the input segmentation, when their statistics take at most this many MiB per tree
   * (animseg::VertexTreeStatisticsMiB: about 0.85 kB per vertex per pose, e.g. 41 MiB for
   * 8.4k vertices and 48 poses). With RefineResult every tree is cut and refined and the labels
   * of lowest affine error are kept (ties: the input segmentation's trees), so the result is
   * never worse than without them; without RefineResult they are built (for a refined run that
   * follows) but the cut is the input segmentation's. Default 0: never. The Default preset of
   * vtkAnimSegSegmentation sets animseg::DefaultPresetVertexTreeMiB (64). Ignored with
   * StartFromVertices. The merges from single vertices cost time too: on horse-gallop at 18
   * segments the Default preset's motion merge takes 1.03-1.08 s instead of 0.18-0.21 s.
   */
  vtkSetClampMacro(VertexTreeMemoryLimit, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(VertexTreeMemoryLimit, double);
  ///@}

  enum MergeCostType
  {
    AFFINE = 0,          ///< merges by the affine-fit residual (animseg::MotionMergeCost::Affine)
    RIGID = 1,           ///< merges by the rigid-fit residual (animseg::MotionMergeCost::Rigid)
    AFFINE_AND_RIGID = 2 ///< both trees; RefineResult keeps the lower affine error
  };

  ///@{
  /**
   * The cost the merge tree is built with. AFFINE (default): the increase of the affine-fit
   * residual, the error the result is judged by. RIGID: the increase of the rigid (rotation +
   * translation) residual, as the bottom-up baseline; its trees are often better at fine levels.
   * AFFINE_AND_RIGID: both trees are built and cached (about 3x the build time of one); with
   * RefineResult on, each is cut and refined and the labels of lower affine error are kept
   * (ties: the affine tree), which is never worse than either alone. Without RefineResult the
   * affine tree is cut. The Default preset of vtkAnimSegSegmentation uses AFFINE_AND_RIGID.
   */
  vtkSetClampMacro(MergeCost, int, AFFINE, AFFINE_AND_RIGID);
  vtkGetMacro(MergeCost, int);
  void SetMergeCostToAffine() { this->SetMergeCost(AFFINE); }
  void SetMergeCostToRigid() { this->SetMergeCost(RIGID); }
  void SetMergeCostToAffineAndRigid() { this->SetMergeCost(AFFINE_AND_RIGID); }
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
  /// How many executions returned a remembered refined result (RefineResult: the refined
  /// labels of the last 64 parameter sets of the cached trees are kept, so going back to a
  /// count already visited does not refine again).
  vtkGetMacro(RememberedResultCount, int);

protected:
  vtkAnimSegMotionMerge();
  ~vtkAnimSegMotionMerge() override;

  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;


  int NumberOfSegments = 10;
  bool StartFromVertices = false;
  bool RefineResult = false;
  int MaximumNumberOfRefinementIterations = 10;
  double TwoStageFactor = 2.0;
  double MultiLevelFactor = 1.0;
  bool MultiLevelRigidTreesOnly = false;
  bool RegroupLastMerge = false;
  double SpectralGroupingFactor = 1.0;
  double VertexTreeMemoryLimit = 0.0;
  int MergeCost = AFFINE;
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
