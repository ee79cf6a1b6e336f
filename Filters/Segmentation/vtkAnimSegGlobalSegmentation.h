/**
 * @class   vtkAnimSegGlobalSegmentation
 * @brief   The global segmentations the paper compares against: k-means on vertex
 *          trajectories ([LD12]), spectral clustering of samples ([DATTS08]) and bottom-up
 *          merging by rigid-fit error ([SY07]).
 *
 * Input port 0: a pose series (every pose is a frame); port 1: the rest pose (optional; else the
 * pose RestPoseIndex), used by BottomUp and the Connected option (rigid fits from the rest pose)
 * and by the KMeans displacement feature. See animseg/GlobalSegmentation.h for the methods,
 * their parameters and the Connected rule (split into connected components, then merge the
 * smallest component into the neighbour whose union increases the rigid-fit error least, until
 * exactly NumberOfSegments remain).
 *
 * Output: the copied series with ONE integer point array SegmentArrayName (default "SegmentId",
 * compact ids 0..N-1) shared by all poses, and field data "NumberOfSegments" and
 * "NumberOfDisconnectedSegments" (segments made of more than one mesh component).
 */
#ifndef vtkAnimSegGlobalSegmentation_h
#define vtkAnimSegGlobalSegmentation_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegPoseSeriesAlgorithm.h"

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegGlobalSegmentation : public vtkAnimSegPoseSeriesAlgorithm
{
public:
  static vtkAnimSegGlobalSegmentation* New();
  vtkTypeMacro(vtkAnimSegGlobalSegmentation, vtkAnimSegPoseSeriesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MethodType
  {
    KMEANS = 0,
    SPECTRAL = 1,
    BOTTOM_UP = 2
  };

  ///@{
  /** The method: KMEANS (default), SPECTRAL or BOTTOM_UP. */
  vtkSetClampMacro(Method, int, KMEANS, BOTTOM_UP);
  vtkGetMacro(Method, int);
  void SetMethodToKMeans() { this->SetMethod(KMEANS); }
  void SetMethodToSpectral() { this->SetMethod(SPECTRAL); }
  void SetMethodToBottomUp() { this->SetMethod(BOTTOM_UP); }
  ///@}

  ///@{
  /** Target number of segments, >= 1 (at most the point count). Default 10. */
  vtkSetClampMacro(NumberOfSegments, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfSegments, int);
  ///@}

  ///@{
  /** Make every segment connected with exactly NumberOfSegments segments. Default off. */
  vtkSetMacro(Connected, bool);
  vtkGetMacro(Connected, bool);
  vtkBooleanMacro(Connected, bool);
  ///@}

  ///@{
  /** Seed of the k-means seeding and the spectral samples. Default 1. */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /** Most Lloyd iterations (stops earlier when converged), >= 1. Default 100 (the paper: 5). */
  vtkSetClampMacro(MaxIterations, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /** KMeans: k-means++ seeding instead of uniform seeding. Default off. */
  vtkSetMacro(KMeansPlusPlus, bool);
  vtkGetMacro(KMeansPlusPlus, bool);
  vtkBooleanMacro(KMeansPlusPlus, bool);
  ///@}

  ///@{
  /** KMeans: independent runs, the lowest inertia wins, >= 1. Default 1. */
  vtkSetClampMacro(Restarts, int, 1, 1000);
  vtkGetMacro(Restarts, int);
  ///@}

  ///@{
  /** KMeans: the feature is the displacements from the rest pose instead of the positions
   *  (concatenated over the frames). Default off. */
  vtkSetMacro(UseDisplacements, bool);
  vtkGetMacro(UseDisplacements, bool);
  vtkBooleanMacro(UseDisplacements, bool);
  ///@}

  ///@{
  /** Spectral: fraction of the vertices used as samples, (0, 1]. Default 0.01. */
  vtkSetClampMacro(SampleFraction, double, 1e-6, 1.0);
  vtkGetMacro(SampleFraction, double);
  ///@}

  ///@{
  /** Spectral: affinity from the variation of the samples' distances over the frames (rigidity)
   *  instead of their trajectory distance. Default off. */
  vtkSetMacro(RigidityAffinity, bool);
  vtkGetMacro(RigidityAffinity, bool);
  vtkBooleanMacro(RigidityAffinity, bool);
  ///@}

  ///@{
  /** Name of the output segment point array. Default "SegmentId". */
  vtkSetStringMacro(SegmentArrayName);
  vtkGetStringMacro(SegmentArrayName);
  ///@}

protected:
  vtkAnimSegGlobalSegmentation();
  ~vtkAnimSegGlobalSegmentation() override;

  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;

  int Method = KMEANS;
  int NumberOfSegments = 10;
  bool Connected = false;
  unsigned int Seed = 1;
  int MaxIterations = 100;
  bool KMeansPlusPlus = false;
  int Restarts = 1;
  bool UseDisplacements = false;
  double SampleFraction = 0.01;
  bool RigidityAffinity = false;
  char* SegmentArrayName = nullptr;

private:
  vtkAnimSegGlobalSegmentation(const vtkAnimSegGlobalSegmentation&) = delete;
  void operator=(const vtkAnimSegGlobalSegmentation&) = delete;
};

#endif
