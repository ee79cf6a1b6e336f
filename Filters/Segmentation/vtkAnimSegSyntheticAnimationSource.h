/**
 * @class   vtkAnimSegSyntheticAnimationSource
 * @brief   A generated articulated animation with known parts (the demo's and the tests' input).
 *
 * A branching tree of limbs (a quadruped: torso chain, neck/head and four legs) or a single chain
 * of limbs, meshed as one watertight, manifold, consistently oriented triangle surface, bending
 * at its joints over time: each joint angle is a smooth periodic curve (sum of three harmonics
 * with seeded amplitudes and phases, up to about 45 degrees) and vertices within BlendWidth of a
 * joint blend the two parts' motions smoothly; all other vertices move rigidly with their part.
 * No file or network is needed, and the same properties (Seed included) give bit-identical output.
 * See animseg/SyntheticAnimation.h for the geometry and how NumberOfParts is split among the
 * quadruped's spine and legs.
 *
 * Outputs (no input):
 * - port 0: the frames, a vtkMultiBlockDataSet of NumberOfPoses vtkPolyData blocks named
 *   "pose_000", "pose_001", ... with their time value (frame index) in field data
 *   (vtkAnimSegPoseSeries::SetPoseTime);
 * - port 1: the rest pose (all joints straight), a vtkPolyData (GetRestPoseOutput(),
 *   GetRestPoseOutputPort()), ready for a stage's rest-pose port.
 * Every pose and the rest pose have double-precision points, share one triangle cell array and
 * one int point array named TruePartIdArrayName (the ground-truth part, 0..NumberOfParts-1).
 *
 * Streaming (StreamPoses on, vtkAnimSegPoseStreaming): port 0 advertises one time step per frame
 * (times 0..NumberOfPoses-1, those of the whole series) and an update makes a series of the one
 * frame requested, bit-identical to that block of the whole series (points, arrays, name, time).
 * The rig (mesh, rest pose, parts, blend weights) is made once and kept while the properties do
 * not change, so memory is O(#V) however many frames are streamed; the rest pose (port 1) is not
 * regenerated when only the requested frame changes.
 *
 * Failures (a property out of range for the shape) are reported with vtkErrorMacro and make
 * RequestData return 0.
 */
#ifndef vtkAnimSegSyntheticAnimationSource_h
#define vtkAnimSegSyntheticAnimationSource_h

#include "AnimSegSegmentationModule.h"
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <memory>

class vtkAlgorithmOutput;
class vtkPolyData;

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegSyntheticAnimationSource
  : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkAnimSegSyntheticAnimationSource* New();
  vtkTypeMacro(vtkAnimSegSyntheticAnimationSource, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Shapes of the character.
  enum ShapeType
  {
    QUADRUPED = 0, ///< torso chain with neck/head and four legs
    CHAIN = 1      ///< one chain of limbs
  };

  ///@{
  /**
   * Shape of the character: QUADRUPED (the default) or CHAIN.
   */
  vtkSetClampMacro(Shape, int, QUADRUPED, CHAIN);
  vtkGetMacro(Shape, int);
  void SetShapeToQuadruped() { this->SetShape(QUADRUPED); }
  void SetShapeToChain() { this->SetShape(CHAIN); }
  const char* GetShapeAsString();
  ///@}

  ///@{
  /**
   * Number of rigid parts (limb segments). Default 10 (torso, head and four two-segment legs).
   * Valid: 6..24 for the quadruped, 2..64 for the chain (checked when the source executes).
   */
  vtkSetClampMacro(NumberOfParts, int, 2, 64);
  vtkGetMacro(NumberOfParts, int);
  ///@}

  ///@{
  /**
   * Number of frames on port 0. Default 24, range 1..100000.
   */
  vtkSetClampMacro(NumberOfPoses, int, 1, 100000);
  vtkGetMacro(NumberOfPoses, int);
  ///@}

  ///@{
  /**
   * Vertices around each limb's circumference (the quadruped rounds it up to a multiple of 4 and
   * uses twice as many around the torso). Default 16 (2,978 vertices for the default
   * quadruped); the vertex count grows as Resolution^2 (300 gives about a million). Range 6..1024.
   */
  vtkSetClampMacro(Resolution, int, 6, 1024);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * Per-vertex, per-frame uniform noise added to every coordinate, relative to the local limb
   * radius. Default 0 (none), range 0..1.
   */
  vtkSetClampMacro(NoiseAmplitude, double, 0.0, 1.0);
  vtkGetMacro(NoiseAmplitude, double);
  ///@}

  ///@{
  /**
   * Half-width of the smooth blend zone around each joint, relative to the shorter of the two
   * parts' lengths. Default 0.15, range 0..0.45 (0: parts move fully rigidly, hard seams).
   */
  vtkSetClampMacro(BlendWidth, double, 0.0, 0.45);
  vtkGetMacro(BlendWidth, double);
  ///@}

  ///@{
  /**
   * Seed of the joint-angle curves and of the noise. Default 1.
   */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /**
   * Name of the ground-truth part array (int, one per point, shared by all outputs).
   * Default "TruePartId".
   */
  vtkSetStringMacro(TruePartIdArrayName);
  vtkGetStringMacro(TruePartIdArrayName);
  ///@}

  ///@{
  /**
   * Number of threads used to generate the frames; 0 (the default) uses the library-wide default.
   * The output is identical for any thread count.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 4096);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Stream the frames one at a time (see the class description). Default off: port 0 holds
   * every frame and reports no time steps.
   */
  vtkSetMacro(StreamPoses, bool);
  vtkGetMacro(StreamPoses, bool);
  vtkBooleanMacro(StreamPoses, bool);
  ///@}

  ///@{
  /// The rest pose (output port 1).
  vtkPolyData* GetRestPoseOutput();
  vtkAlgorithmOutput* GetRestPoseOutputPort() { return this->GetOutputPort(1); }
  ///@}

protected:
  vtkAnimSegSyntheticAnimationSource();
  ~vtkAnimSegSyntheticAnimationSource() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Shape = QUADRUPED;
  int NumberOfParts = 10;
  int NumberOfPoses = 24;
  int Resolution = 16;
  double NoiseAmplitude = 0.0;
  double BlendWidth = 0.15;
  unsigned int Seed = 1;
  char* TruePartIdArrayName = nullptr;
  int NumberOfThreads = 0;
  bool StreamPoses = false;

private:
  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;

  /// Makes the rig and its VTK arrays unless they are current; false (error reported) on failure.
  bool UpdateRig();
  /// True when output port 1 holds the rest pose of the current properties.
  bool RestPoseIsCurrent(vtkInformationVector* outputVector);

  vtkAnimSegSyntheticAnimationSource(const vtkAnimSegSyntheticAnimationSource&) = delete;
  void operator=(const vtkAnimSegSyntheticAnimationSource&) = delete;
};

#endif
