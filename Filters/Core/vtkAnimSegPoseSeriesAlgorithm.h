/**
 * @class   vtkAnimSegPoseSeriesAlgorithm
 * @brief   Base class of the AnimSeg stages: a pose series in, a new pose series out.
 *
 * Input port 0 takes a pose series (vtkMultiBlockDataSet or vtkPartitionedDataSetCollection of
 * vtkPolyData poses, see vtkAnimSegPoseSeries). Subclasses that need a rest pose call
 * UseRestPosePort() in their constructor: port 1 then takes an optional vtkPolyData rest pose,
 * and when it is not connected the pose RestPoseIndex of the series is the rest pose.
 *
 * RequestData validates the input with vtkAnimSegPoseSeries::Validate (failing with one error
 * that names the pose and the fault), makes the output with vtkAnimSegPoseSeries::CopySeries so
 * that the input is never modified, and hands both to ExecuteSeries().
 */
#ifndef vtkAnimSegPoseSeriesAlgorithm_h
#define vtkAnimSegPoseSeriesAlgorithm_h

#include "AnimSegCoreModule.h"
#include "vtkMultiBlockDataSetAlgorithm.h"
#include "vtkWrappingHints.h"

#include <string>
#include <vector>

class vtkPolyData;

class ANIMSEGCORE_EXPORT vtkAnimSegPoseSeriesAlgorithm : public vtkMultiBlockDataSetAlgorithm
{
public:
  vtkTypeMacro(vtkAnimSegPoseSeriesAlgorithm, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of threads of this filter's kernels; 0 (the default) uses the library-wide default
   * (animseg::SetNumberOfThreads, the command line's --threads), which defaults to all cores.
   * Counts above GetMaximumNumberOfThreads() run that many. Results are identical for any
   * thread count.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 4096);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Index of the pose used as the rest pose when no rest pose is connected to port 1 (only for
   * stages that use one). Default 0, the first pose. Out of range is an error.
   */
  vtkSetClampMacro(RestPoseIndex, int, 0, VTK_INT_MAX);
  vtkGetMacro(RestPoseIndex, int);
  ///@}

  ///@{
  /**
   * The library-wide default thread count (animseg::SetNumberOfThreads) used by every filter
   * whose NumberOfThreads is 0; 0 (the initial value) means all cores.
   */
  static void SetGlobalNumberOfThreads(int numberOfThreads);
  static int GetGlobalNumberOfThreads();
  ///@}

  /// The most threads a kernel runs (animseg::MaximumThreadCount); larger counts are clamped.
  static int GetMaximumNumberOfThreads();

  /// Connects a rest pose (a vtkPolyData producer) to port 1, for stages that use one.
  void SetRestPoseConnection(vtkAlgorithmOutput* output);

  /// Sets a rest pose without a pipeline, for stages that use one.
  void SetRestPoseData(vtkPolyData* rest);

  /// Number of times RequestData ran to completion (for tests of the pipeline's laziness).
  vtkGetMacro(ExecutionCount, int);

protected:
  vtkAnimSegPoseSeriesAlgorithm();
  ~vtkAnimSegPoseSeriesAlgorithm() override;

  /// Called by subclasses that read a rest pose: adds the optional input port 1.
  void UseRestPosePort();

  /// Minimum number of poses this stage needs (default 1).
  virtual int GetMinimumNumberOfPoses() { return 1; }

  /// Whether validation checks coordinates (NaN/Inf, zero-area triangles): stages that compute
  /// from coordinates say yes (default); stages that only read labels say no.
  virtual bool NeedsGeometry() { return true; }

  /**
   * The stage itself. `poses` are the input leaves in order, `rest` the rest pose (nullptr for
   * stages without a rest port), `output` the copied series whose leaves the stage decorates.
   * Return 1 on success; on failure report with vtkErrorMacro and return 0.
   */
  VTK_WRAPEXCLUDE virtual int ExecuteSeries(const std::vector<vtkPolyData*>& poses,
    vtkPolyData* rest, vtkMultiBlockDataSet* output) = 0;

  /**
   * Validates input port 0 (and the rest pose on port 1) and collects the poses and the rest pose
   * as RequestData does; for subclasses whose output is not a pose series and that override
   * RequestData. Returns 0 after vtkErrorMacro on a fault.
   */
  VTK_WRAPEXCLUDE int PrepareInput(
    vtkInformationVector** inputVector, std::vector<vtkPolyData*>& poses, vtkPolyData*& rest);

  /// The thread count to hand to kernels (resolves 0 to the library default).
  int GetResolvedNumberOfThreads() const;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int NumberOfThreads = 0;
  int RestPoseIndex = 0;
  int ExecutionCount = 0;

private:
  /// The last input that passed validation: re-executing on the same, unmodified input (a new
  /// h, a new segment count) skips the checks, which cost milliseconds per 40k-vertex series.
  /// Modification times only grow, so a changed or replaced object never matches.
  struct ValidatedInput
  {
    const vtkDataObject* Input = nullptr;
    std::vector<vtkPolyData*> Poses; ///< the leaves themselves (a nested block may be swapped)
    const vtkPolyData* Rest = nullptr;
    vtkMTimeType Time = 0;
    int MinimumNumberOfPoses = 0;
    bool Geometry = false;
  };
  ValidatedInput LastValidated;

  vtkAnimSegPoseSeriesAlgorithm(const vtkAnimSegPoseSeriesAlgorithm&) = delete;
  void operator=(const vtkAnimSegPoseSeriesAlgorithm&) = delete;
};

#endif
