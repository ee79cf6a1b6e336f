/**
 * @class   vtkAnimSegStreamedSegmentation
 * @brief   The segmentation of an animation that is read one pose at a time: memory of the
 *          per-pose stages independent of the number of poses.
 *
 * Input port 0: a streaming producer of the poses (vtkAnimSegSequenceReader or
 * vtkAnimSegSyntheticAnimationSource with StreamPoses on, or a pose-series filter after one; see
 * vtkAnimSegPoseStreaming). Input port 1: the rest pose (e.g. the reader's port 1).
 * Output: the rest pose (its points, cells and arrays shared) with the integer point array
 * SegmentId and, in its field data, NumberOfSegments, NumberOfOverSegments, NumberOfPoses and,
 * for the Faithful method, UsedH.
 *
 * One execution requests every pose in turn (vtkStreamingDemandDrivenPipeline's
 * CONTINUE_EXECUTING, as vtkTemporalStatistics does). Each pose goes through the per-pose stages
 * of animseg::RealTimeSegmentation — its feature (rotation angle for Faithful, rotation vector
 * for Default), its clustering and the over-segmentation update, NumberOfThreads poses at a time
 * (one per thread) — and is then dropped. What is kept depends on the method:
 * - Method FAITHFUL: each pose's cluster labels (4 bytes per vertex per pose), for the
 *   p2p-cleaning of the paper on their segment graph (animseg::CleanToTarget with
 *   NumberOfSegments, or H when NumberOfSegments is 0).
 * - Method DEFAULT: four passes over the poses, so that the largest things are never in memory
 *   together. Pass 1 (per-pose stages) keeps only the over-segmentation (no per-pose labels).
 *   Passes 2 and 3, one per merge cost (animseg::DefaultPresetMergeCosts: affine, rigid; the
 *   affine one only, and three passes in all, when NumberOfRefinementIterations is 0), add
 *   each pose to the fit statistics of the over-segments (animseg::MotionMergeLeaves, 13 doubles
 *   per over-segment per pose), from which that cost's merge tree is built; the statistics are
 *   then dropped. Both passes make the same statistics (they give the rigid residuals too):
 *   made twice, only one set is ever in memory, where one pass would hold a copy per tree.
 *   Pass 4 stores each pose's points in an
 *   animseg::Trajectories in their own precision (12 bytes per vertex per pose for float32 files,
 *   6 GB for a million vertices and 500 poses; 24 for double), which the cuts' boundary
 *   refinement reads (it moves single vertices, so it needs their positions in every pose).
 *   The trees, cuts and refinement are those of vtkAnimSegSegmentation's Default method
 *   (animseg::DefaultPresetMergeCosts, DefaultPresetCutAndRefine); on small meshes
 *   (animseg::DefaultPresetUsesVertexTrees) its trees from single vertices are built at the end
 *   from the stored trajectories, with no further pass.
 * The SegmentId is identical to that of vtkAnimSegSegmentation with the same settings on the
 * whole series (OverSegmentationMode offline; the feature chosen by the method).
 *
 * Many processes (Controller with several processes, e.g. a vtkMPIController under mpirun): the
 * poses are dealt round robin (pose i to process i mod R); each process reads and computes only
 * its own, then the partial over-segmentations are reduced to process 0 by
 * animseg::CombineSegmentations (label intersection and connected components, an associative
 * operation) in a binary tree; process 0 gathers what the last stage needs (each pose's cluster
 * labels for Faithful; for Default the sum of the processes' leaf statistics, each process having
 * added its own poses, and each pose's coordinates), runs it and broadcasts the result:
 * every process's output is the segmentation, identical to the single-process one. A failure on
 * any process fails the execution on all of them (one agreement at the end of the loop).
 *
 * Progress events report the poses done; GetNumberOfPosesDone() and the per-phase seconds
 * (GetPoseStageSeconds: reading excluded, GetFinalStageSeconds) are kept after an execution.
 * Errors (no time steps on the input, a pose that is not of the rest pose's mesh, a bad pose)
 * name the pose and its file and end the execution; a pose the input fails to produce (an
 * unreadable file) ends it too, with the input's error and an empty output
 * (vtkAnimSegPoseStreamingExecutive).
 */
#ifndef vtkAnimSegStreamedSegmentation_h
#define vtkAnimSegStreamedSegmentation_h

#include "AnimSegSegmentationModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>

class vtkAlgorithmOutput;
class vtkMultiProcessController;

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegStreamedSegmentation : public vtkPolyDataAlgorithm
{
public:
  static vtkAnimSegStreamedSegmentation* New();
  vtkTypeMacro(vtkAnimSegStreamedSegmentation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// vtkAnimSegSegmentation::DEFAULT (0, the default) or FAITHFUL (1).
  vtkSetClampMacro(Method, int, 0, 1);
  vtkGetMacro(Method, int);
  void SetMethodToDefault() { this->SetMethod(0); }
  void SetMethodToFaithful() { this->SetMethod(1); }
  ///@}

  ///@{
  /// Clusters per pose; 0 (the default): vtkAnimSegSegmentation::DefaultNumberOfClusters.
  vtkSetClampMacro(NumberOfClusters, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfClusters, int);
  ///@}

  ///@{
  /// Per-pose clustering: 0 top-down (the default), 1 region growing.
  vtkSetClampMacro(ClusteringMethod, int, 0, 1);
  vtkGetMacro(ClusteringMethod, int);
  ///@}

  ///@{
  /// Segments wanted (exact for Default; the nearest reachable count for Faithful). 0 with
  /// Faithful: clean with H instead. Default 18.
  vtkSetClampMacro(NumberOfSegments, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfSegments, int);
  ///@}

  ///@{
  /// Faithful method: the p2p-cleaning parameter when NumberOfSegments is 0. Default 0.1.
  vtkSetClampMacro(H, double, 0.0, 1.0);
  vtkGetMacro(H, double);
  ///@}

  ///@{
  /// Default method: boundary refinement rounds. Default 10.
  vtkSetClampMacro(NumberOfRefinementIterations, int, 0, 100000);
  vtkGetMacro(NumberOfRefinementIterations, int);
  ///@}

  ///@{
  /// Default method: the bound in MiB on the trees from single vertices, as
  /// vtkAnimSegSegmentation::VertexTreeMemoryLimit (0: never). Default
  /// animseg::DefaultPresetVertexTreeMiB.
  vtkSetClampMacro(VertexTreeMemoryLimit, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(VertexTreeMemoryLimit, double);
  ///@}

  ///@{
  /// Default method: the alternative groupings, as vtkAnimSegSegmentation::AlternativeGroupings.
  /// Default on.
  vtkSetMacro(AlternativeGroupings, bool);
  vtkGetMacro(AlternativeGroupings, bool);
  vtkBooleanMacro(AlternativeGroupings, bool);
  ///@}

  ///@{
  /// Threads (0: the library default); also the number of poses computed at once.
  vtkSetClampMacro(NumberOfThreads, int, 0, 4096);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// The processes that share the poses; default: the global controller
  /// (vtkMultiProcessController::GetGlobalController(), none outside MPI). Null or one process:
  /// everything here.
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController();
  ///@}

  /// Connects the rest pose (input port 1).
  void SetRestPoseConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  /// Passes over the poses of one execution: 1 (Faithful), 4 (Default: per-pose stages, the
  /// statistics of the affine-cost tree, those of the rigid-cost tree, trajectories);
  /// GetCurrentPass() is the one under way (0-based), for progress observers.
  int GetNumberOfPasses();
  int GetCurrentPass();

  ///@{
  /// After an execution: segments reached, over-segments, poses done, the h used (Faithful; -1
  /// for Default), the seconds of the per-pose stages (reading not included), of the Default
  /// method's later passes (reading included, tree building excluded) and of the final stage
  /// (cleaning, or the merge trees, the cuts and their refinement).
  vtkGetMacro(ReachedSegments, int);
  vtkGetMacro(NumberOfOverSegments, int);
  vtkGetMacro(NumberOfPosesDone, int);
  vtkGetMacro(UsedH, double);
  vtkGetMacro(PoseStageSeconds, double);
  vtkGetMacro(LaterPassesSeconds, double);
  vtkGetMacro(FinalStageSeconds, double);
  ///@}

protected:
  vtkAnimSegStreamedSegmentation();
  ~vtkAnimSegStreamedSegmentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  vtkExecutive* CreateDefaultExecutive() override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = 0;
  int NumberOfClusters = 0;
  int ClusteringMethod = 0;
  int NumberOfSegments = 18;
  double H = 0.1;
  int NumberOfRefinementIterations = 10;
  double VertexTreeMemoryLimit = 0.0; ///< the constructor sets animseg::DefaultPresetVertexTreeMiB
  bool AlternativeGroupings = true;
  int NumberOfThreads = 0;

  int ReachedSegments = 0;
  int NumberOfOverSegments = 0;
  int NumberOfPosesDone = 0;
  double UsedH = -1.0;
  double PoseStageSeconds = 0.0;
  double LaterPassesSeconds = 0.0;
  double FinalStageSeconds = 0.0;

private:
  vtkAnimSegStreamedSegmentation(const vtkAnimSegStreamedSegmentation&) = delete;
  void operator=(const vtkAnimSegStreamedSegmentation&) = delete;

  /// Starts a new execution (first pose): the stream on the rest pose's mesh.
  bool Begin(vtkPolyData* rest);
  /// Adds the waiting poses to the stream; false (error reported) when one is bad.
  bool FlushPoses();
  /// Queues the pose of this update (pose `index`, validated by the caller).
  bool TakePose(vtkDataObject* input, int index);
  /// The end of a pass that another follows (collective with several processes): after pass 0
  /// the over-segmentation on every process; after a statistics pass the leaves' statistics
  /// summed on process 0 and that cost's merge tree built there; then the next statistics
  /// pass's leaves begun.
  bool EndPass(vtkPolyData* rest);
  /// The last stage once every pose is in (collective with several processes); fills `output`.
  bool Finish(vtkPolyData* rest, vtkPolyData* output);
  /// The last stage itself, from the over-segmentation of all poses (process 0).
  bool SegmentOnThisProcess();
  /// Ends an execution (success or not): the loop state is reset.
  void EndLoop(vtkInformation* request);
  /// Whether every process succeeded so far (a collective call with several processes).
  bool AgreeOnSuccess(bool succeeded);
  /// Several processes: the over-segmentation of all poses on process 0 (reduction tree), into
  /// the internal over-segmentation.
  void ReduceOverSegmentation();
  /// Several processes: on process 0, the cluster labels (Faithful) or coordinates (Default) of
  /// every pose, in pose order, from their processes.
  void GatherPoses(vtkPolyData* rest);
  /// Several processes: process 0's result (the internal labels and the counts) to every
  /// process.
  void BroadcastResult();

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
