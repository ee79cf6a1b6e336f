/**
 * @class   vtkAnimSegPoseSeriesToTimeSteps
 * @brief   Shows a pose series as a temporal source again: one pose per time step.
 *
 * The AnimSeg stages work on a whole animation at once (a pose series, see vtkAnimSegPoseSeries),
 * while a temporal pipeline (ParaView's animation controls, a temporal reader of a `.pvd`) works
 * one time step at a time. vtkGroupTimeStepsFilter turns a temporal input into a pose series
 * (a vtkPartitionedDataSetCollection with one partitioned data set per time step); this filter
 * is the way back: its output is a vtkPolyData, the pose of the requested time step, with all
 * the arrays the stages attached (SegmentId, SegmentColor, ...).
 *
 * Time steps: the output reports one time step per pose (TIME_STEPS / TIME_RANGE). The time of
 * pose i is its time value (the one-tuple field-data array vtkAnimSegPoseSeries::TimeArrayName(),
 * "TimeValue", which AnimSeg's readers set) when every pose has one and they increase strictly;
 * otherwise it is i (vtkGroupTimeStepsFilter keeps the order of the time steps but not their
 * values). A request for time t gets the pose with the largest time <= t (the first pose for t
 * below the first time), as VTK's readers snap; without a time request the pose
 * DefaultPoseIndex is given.
 *
 * Since the number of poses is known only from the data, RequestInformation brings the input up
 * to date (it updates the upstream pipeline once); a change of time afterwards only picks another
 * pose from that data: the upstream stages do not re-execute.
 */
#ifndef vtkAnimSegPoseSeriesToTimeSteps_h
#define vtkAnimSegPoseSeriesToTimeSteps_h

#include "AnimSegCoreModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <vector>

class ANIMSEGCORE_EXPORT vtkAnimSegPoseSeriesToTimeSteps : public vtkPolyDataAlgorithm
{
public:
  static vtkAnimSegPoseSeriesToTimeSteps* New();
  vtkTypeMacro(vtkAnimSegPoseSeriesToTimeSteps, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The pose given when the request has no time step. Default 0. Out of range is an error.
  vtkSetClampMacro(DefaultPoseIndex, int, 0, VTK_INT_MAX);
  vtkGetMacro(DefaultPoseIndex, int);
  ///@}

  /// Number of time steps (poses) reported by the last RequestInformation.
  int GetNumberOfTimeSteps() const { return static_cast<int>(this->TimeValues.size()); }

  /// Time value of time step `index` reported by the last RequestInformation (0 out of range).
  double GetTimeValue(int index) const;

  /// Index of the pose given by the last execution (-1 before any).
  vtkGetMacro(PoseIndex, int);

protected:
  vtkAnimSegPoseSeriesToTimeSteps();
  ~vtkAnimSegPoseSeriesToTimeSteps() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int DefaultPoseIndex = 0;
  int PoseIndex = -1;
  std::vector<double> TimeValues;

private:
  vtkAnimSegPoseSeriesToTimeSteps(const vtkAnimSegPoseSeriesToTimeSteps&) = delete;
  void operator=(const vtkAnimSegPoseSeriesToTimeSteps&) = delete;
};

#endif
