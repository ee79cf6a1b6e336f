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
 * The settings are those of vtkAnimSegMethodAlgorithm (animseg::MethodSettings), resolved by
 * animseg::ResolveMethodSettings as vtkAnimSegSegmentation resolves them, so both give the same
 * SegmentId for the same settings; the per-pose stages here take the offline (or real-time)
 * over-segmentation, the rotation angle or vector, and the pose stage
 * (animseg::CheckStreamedMethodSettings). The rest pose comes on port 1 (RestPoseIndex is not
 * used).
 *
 * One execution requests every pose in turn (vtkStreamingDemandDrivenPipeline's
 * CONTINUE_EXECUTING, as vtkTemporalStatistics does). Each pose goes through the per-pose stages
 * of animseg::RealTimeSegmentation (its feature, its clustering and the over-segmentation update,
 * NumberOfThreads poses at a time, one per thread) and is then dropped. What is kept depends on
 * the method:
 * - Method FAITHFUL: each pose's cluster labels (4 bytes per vertex per pose), for the
 *   p2p-cleaning of the paper on their segment graph (animseg::CleanToTarget with
 *   NumberOfSegments, or H when NumberOfSegments is 0).
 * - Method DEFAULT: more passes over the poses, so that the largest things are never in memory
 *   together. Pass 1 (per-pose stages) keeps only the over-segmentation (no per-pose labels).
 *   Then one pass per merge cost of the resolved stages (affine and rigid with refinement, affine
 *   alone without) adds each pose to the fit statistics of the over-segments
 *   (animseg::MotionMergeLeaves, 13 doubles per over-segment per pose), from which that cost's
 *   merge tree is built; the statistics are then dropped. The passes make the same statistics
 *   (they give the rigid residuals too): made twice, only one set is ever in memory, where one
 *   pass would hold a copy per tree. The last pass stores each pose's points in an
 *   animseg::Trajectories in their own precision (12 bytes per vertex per pose for float32 files,
 *   6 GB for a million vertices and 500 poses; 24 for double), which the boundary refinement
 *   reads (it moves single vertices, so it needs their positions in every pose). When the
 *   resolved stages use trees from single vertices (small meshes), those are built at the end
 *   from the stored trajectories, with no further pass; then animseg::CutMergeTrees makes the
 *   result from all the trees.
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
#include "vtkAnimSegMethodAlgorithm.h"

#include <memory>

class vtkMultiProcessController;
class vtkPolyData;

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegStreamedSegmentation : public vtkAnimSegMethodAlgorithm
{
public:
  static vtkAnimSegStreamedSegmentation* New();
  vtkTypeMacro(vtkAnimSegStreamedSegmentation, vtkAnimSegMethodAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The output: the rest pose with SegmentId.
  vtkPolyData* GetOutput();

  /// animseg::CheckStreamedMethodSettings, with the property names.
  std::string CheckSettings() override;

  ///@{
  /// The processes that share the poses; default: the global controller
  /// (vtkMultiProcessController::GetGlobalController(), none outside MPI). Null or one process:
  /// everything here.
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController();
  ///@}

  /// Passes over the poses of one execution: 1 (Faithful); for Default the per-pose stages, the
  /// statistics of each merge cost's tree, the trajectories (4 with refinement, 3 without);
  /// GetCurrentPass() is the one under way (0-based), for progress observers.
  int GetNumberOfPasses();
  int GetCurrentPass();

  ///@{
  /// After an execution (besides the results of vtkAnimSegMethodAlgorithm): poses done, the
  /// seconds of the per-pose stages (reading not included), of the Default method's later passes
  /// (reading included, tree building excluded) and of the final stage (cleaning, or the merge
  /// trees, the cuts and their refinement).
  vtkGetMacro(NumberOfPosesDone, int);
  vtkGetMacro(PoseStageSeconds, double);
  vtkGetMacro(LaterPassesSeconds, double);
  vtkGetMacro(FinalStageSeconds, double);
  ///@}

protected:
  vtkAnimSegStreamedSegmentation();
  ~vtkAnimSegStreamedSegmentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  vtkExecutive* CreateDefaultExecutive() override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfPosesDone = 0;
  double PoseStageSeconds = 0.0;
  double LaterPassesSeconds = 0.0;
  double FinalStageSeconds = 0.0;

  /// Not used: RequestData runs the passes over the streamed poses.
  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;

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
  /// The last stage itself, from the over-segmentation of all poses (process 0): the cleaning
  /// (Faithful) or the motion merge (Default).
  bool SegmentOnThisProcess();
  bool CleanOnThisProcess();
  bool MergeOnThisProcess();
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
