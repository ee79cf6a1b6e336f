/**
 * @class   vtkAnimSegRigFit
 * @brief   A skinning rig from a segmented animation: one rigid bone per segment, smooth
 *          weights (at most MaxInfluences <= 4 per vertex), a bone hierarchy and joints.
 *
 * Input port 0: a pose series whose FIRST pose carries the integer point array SegmentArrayName
 * (default "SegmentId", e.g. vtkAnimSegSegmentation's output). Port 1: the rest pose (optional;
 * else the pose RestPoseIndex of the series). Every pose of the series is a frame (at least 2).
 * The fit is animseg::FitRig (animseg/RigFit.h): Kabsch bones per segment and frame, weights by
 * the smooth-skinning solver over the own and adjacent segments' bones, NumberOfIterations
 * alternations (bones given weights, weights given bones) that never increase the error, a
 * maximum spanning tree of the segments' shared boundary lengths from the root as hierarchy, and
 * joints at the centroid of the boundary with the parent.
 *
 * Outputs:
 * - port 0 (vtkPolyData): the rest mesh (a shallow copy: the input is untouched) with point
 *   arrays "JointIndices" (vtkIntArray, 4 components, bone ids, -1 in unused slots),
 *   "JointWeights" (vtkFloatArray, 4 components, >= 0, 0 in unused slots, each tuple sums to 1)
 *   and the SegmentArrayName labels; field data "ERMS", "ScaleFreeERMS" (of the fitted rig,
 *   computed by the skinning-error evaluation code), "NumberOfBones", and the rest pose's
 *   source file when it has one (vtkAnimSegPoseSeries::GetPoseFileName).
 * - port 1 (vtkTable, one row per bone): Bone, Parent (-1 for the root), SegmentId, JointX,
 *   JointY, JointZ (rest position of the joint).
 * - port 2 (vtkTable, one row per bone and frame, bone-major): Bone, Frame, Time (the pose's
 *   time value, see vtkAnimSegPoseSeries::GetPoseTime; the frame index when a pose has none),
 *   QX, QY, QZ, QW (unit rotation quaternion) and TX, TY, TZ: the bone maps a rest point r to
 *   R(q) r + t in that frame.
 *
 * Errors (vtkErrorMacro, no output): a missing or bad label array, fewer than 2 frames, a
 * NumberOfBones different from the number of non-empty segments (e.g. more bones requested than
 * segments), a RootSegment without vertices.
 */
#ifndef vtkAnimSegRigFit_h
#define vtkAnimSegRigFit_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegPoseSeriesAlgorithm.h"

class vtkTable;

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegRigFit : public vtkAnimSegPoseSeriesAlgorithm
{
public:
  static vtkAnimSegRigFit* New();
  vtkTypeMacro(vtkAnimSegRigFit, vtkAnimSegPoseSeriesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Most bones per vertex, 1..4 (glTF's JOINTS_0 holds 4). Default 4. */
  vtkSetClampMacro(MaxInfluences, int, 1, 4);
  vtkGetMacro(MaxInfluences, int);
  ///@}

  ///@{
  /** Bone/weight alternations after the initial fit, 0..1000. Default 5 (enough to beat rigid-bone
   *  SSDR on the shared animations, see the README). */
  vtkSetClampMacro(NumberOfIterations, int, 0, 1000);
  vtkGetMacro(NumberOfIterations, int);
  ///@}

  ///@{
  /** Segment id of the root bone; -1 (the default) takes the largest segment. */
  vtkSetClampMacro(RootSegment, int, -1, VTK_INT_MAX);
  vtkGetMacro(RootSegment, int);
  ///@}

  ///@{
  /**
   * Number of bones expected (0, the default: one per non-empty segment, whatever their number).
   * A different number of non-empty segments is an error.
   */
  vtkSetClampMacro(NumberOfBones, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfBones, int);
  ///@}

  ///@{
  /** Name of the segment id point array read from the first pose. Default "SegmentId". */
  vtkSetStringMacro(SegmentArrayName);
  vtkGetStringMacro(SegmentArrayName);
  ///@}

  ///@{
  /** Figures of the last successful execution (0 before): the fitted rig's E_RMS and its
   *  scale-free variant, the number of bones, the E_RMS before any alternation. */
  double GetERMS() const { return this->LastERMS; }
  double GetScaleFreeERMS() const { return this->LastScaleFreeERMS; }
  int GetFittedNumberOfBones() const { return this->LastNumberOfBones; }
  double GetInitialERMS() const { return this->LastInitialERMS; }
  ///@}

  ///@{
  /** The outputs: the skinned rest mesh (port 0), the bones (1), the per-frame transforms (2). */
  vtkPolyData* GetRestMesh();
  vtkTable* GetBoneTable();
  vtkTable* GetTransformTable();
  ///@}

protected:
  vtkAnimSegRigFit();
  ~vtkAnimSegRigFit() override;

  int GetMinimumNumberOfPoses() override { return 2; }
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  /// The fit itself; `output` is unused (nullptr): this stage's outputs are ports 0-2.
  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;

  int MaxInfluences = 4;
  int NumberOfIterations = 5;
  int RootSegment = -1;
  int NumberOfBones = 0;
  char* SegmentArrayName = nullptr;
  double LastERMS = 0.0;
  double LastScaleFreeERMS = 0.0;
  double LastInitialERMS = 0.0;
  int LastNumberOfBones = 0;

private:
  struct vtkFit;
  /// Clears the outputs and checks the array name; false with an error.
  bool PrepareOutputs();
  /// Reads the first pose's segment ids; false with an error.
  bool ReadSegments(vtkPolyData* first, vtkFit& fit);
  /// Fits the rig; false with an error.
  bool ComputeRig(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest, vtkFit& fit);
  void WriteRestMesh(vtkPolyData* rest, const vtkFit& fit);
  void WriteBoneTable(const vtkFit& fit);
  void WriteTransformTable(const std::vector<vtkPolyData*>& poses, const vtkFit& fit);

  vtkAnimSegRigFit(const vtkAnimSegRigFit&) = delete;
  void operator=(const vtkAnimSegRigFit&) = delete;
};

#endif
