/**
 * @class   vtkAnimSegCombineSegmentations
 * @brief   Combines the segmentations of two animations of the same mesh (paper §4.5).
 *
 * Input ports 0 and 1: two pose series of the same mesh (same number of points, same triangles;
 * anything else is an error that says what differs), each carrying one segmentation shared by its
 * poses (SegmentArrayName, default "SegmentId": an over-segmentation, a cleaned segmentation, or
 * any other per-vertex partition such as a global segmentation's labels).
 *
 * The combined segmentation is the label intersection of the two followed by connected
 * components: the segments are the connected components of the mesh edges whose vertices share
 * their segment in both inputs, numbered by smallest vertex (animseg::CombineSegmentations). When
 * both inputs are over-segmentations this is the over-segmentation of all poses of both.
 *
 * Output: the concatenated series (the poses of input 0, then those of input 1, each copied with
 * its arrays, e.g. its clusters), with ONE combined SegmentArrayName array shared by all leaves and
 * field data "NumberOfSegments". The cleaning filter can follow directly when the inputs carry
 * their per-pose clusters.
 */
#ifndef vtkAnimSegCombineSegmentations_h
#define vtkAnimSegCombineSegmentations_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegPoseSeriesAlgorithm.h"

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegCombineSegmentations
  : public vtkAnimSegPoseSeriesAlgorithm
{
public:
  static vtkAnimSegCombineSegmentations* New();
  vtkTypeMacro(vtkAnimSegCombineSegmentations, vtkAnimSegPoseSeriesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Name of the segment point array read from both inputs and written. Default "SegmentId". */
  vtkSetStringMacro(SegmentArrayName);
  vtkGetStringMacro(SegmentArrayName);
  ///@}

  /// Connects the second animation (port 1).
  void SetSecondInputConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSecondInputData(vtkDataObject* series) { this->SetInputDataObject(1, series); }

  /// Number of segments of the last execution.
  vtkGetMacro(NumberOfSegments, int);

protected:
  vtkAnimSegCombineSegmentations();
  ~vtkAnimSegCombineSegmentations() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int ExecuteSeries(const std::vector<vtkPolyData*>&, vtkPolyData*, vtkMultiBlockDataSet*) override
  {
    return 0; // unused: RequestData handles the two series
  }

  char* SegmentArrayName = nullptr;
  int NumberOfSegments = 0;

private:
  vtkAnimSegCombineSegmentations(const vtkAnimSegCombineSegmentations&) = delete;
  void operator=(const vtkAnimSegCombineSegmentations&) = delete;
};

#endif
