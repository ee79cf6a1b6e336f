/**
 * @class   vtkAnimSegPoseClustering
 * @brief   Per-pose partition of the vertices into connected clusters of similar feature
 *          (paper §3.1, §4).
 *
 * Input: a pose series whose every pose carries a per-vertex feature array (FeatureArrayName,
 * default "RotationAngle", e.g. from vtkAnimSegPoseFeature) with 1 or 3 components. Output: the
 * copied series with, on every pose, an int point array (ClusterIdArrayName, default
 * "PoseClusterId") of cluster ids 0..m-1, numbered in the order of each cluster's smallest vertex,
 * and a one-tuple int field-data array (NumberOfClustersArrayName, default "NumberOfClusters")
 * holding m. Every cluster is connected on the mesh and each connected component of the mesh has
 * at least one cluster; m = NumberOfClusters unless the mesh has more components than that
 * (then one cluster per component). Each vertex is weighted by its area in that pose (one third of
 * its incident triangles' areas).
 *
 * Methods (see animseg/PoseClustering.h for the exact definitions):
 * - TopDown (default, the paper's choice after [GFW*06]): repeatedly split the cluster with the
 *   largest area-weighted squared deviation, by 2-means on the projection of the features onto
 *   their weighted principal direction; leftover pieces of a split are merged into a neighbour.
 * - RegionGrowing (the paper's real-time choice after [KSO10]): uniform farthest-point seeds,
 *   priority-queue growth by feature similarity, NumberOfIterations passes re-centring the seeds.
 *
 * Per-pose caching: when the filter re-executes with the same settings and connectivity, a pose
 * whose feature array and points are the same objects with the same modification times as before
 * keeps its cluster array (vtkAnimSegPoseFeature reuses its arrays for unchanged poses, so an
 * edit of one pose upstream recomputes one pose here); GetNumberOfPosesComputed() counts the
 * poses clustered by the last execution. Poses run in parallel (NumberOfThreads) with identical
 * results for any thread count.
 */
#ifndef vtkAnimSegPoseClustering_h
#define vtkAnimSegPoseClustering_h

#include "AnimSegSegmentationModule.h"
#include "vtkAnimSegPoseSeriesAlgorithm.h"

#include <memory>

class ANIMSEGSEGMENTATION_EXPORT vtkAnimSegPoseClustering : public vtkAnimSegPoseSeriesAlgorithm
{
public:
  static vtkAnimSegPoseClustering* New();
  vtkTypeMacro(vtkAnimSegPoseClustering, vtkAnimSegPoseSeriesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MethodType
  {
    TOP_DOWN = 0,
    REGION_GROWING = 1
  };

  ///@{
  /** TopDown (default) or RegionGrowing; see the class description. */
  vtkSetClampMacro(Method, int, TOP_DOWN, REGION_GROWING);
  vtkGetMacro(Method, int);
  void SetMethodToTopDown() { this->SetMethod(TOP_DOWN); }
  void SetMethodToRegionGrowing() { this->SetMethod(REGION_GROWING); }
  ///@}

  ///@{
  /** Requested clusters per pose, >= 1 and at most the number of vertices. Default 10. */
  vtkSetClampMacro(NumberOfClusters, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfClusters, int);
  ///@}

  ///@{
  /**
   * Iterations, >= 1: growth passes of RegionGrowing, at most that many Lloyd steps per 2-means
   * split of TopDown. Default 5 (the paper's count).
   */
  vtkSetClampMacro(NumberOfIterations, int, 1, 1000);
  vtkGetMacro(NumberOfIterations, int);
  ///@}

  ///@{
  /** Seed of the region-growing seeding (TopDown does not use it). Default 0. */
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /** Name of the per-vertex feature array read from every pose. Default "RotationAngle". */
  vtkSetStringMacro(FeatureArrayName);
  vtkGetStringMacro(FeatureArrayName);
  ///@}

  ///@{
  /** Name of the output cluster-id point array. Default "PoseClusterId". */
  vtkSetStringMacro(ClusterIdArrayName);
  vtkGetStringMacro(ClusterIdArrayName);
  ///@}

  ///@{
  /** Name of the per-pose field-data cluster count. Default "NumberOfClusters". */
  vtkSetStringMacro(NumberOfClustersArrayName);
  vtkGetStringMacro(NumberOfClustersArrayName);
  ///@}

  /// Number of poses clustered by the last execution (the others came from the per-pose cache).
  vtkGetMacro(NumberOfPosesComputed, int);

protected:
  vtkAnimSegPoseClustering();
  ~vtkAnimSegPoseClustering() override;

  int ExecuteSeries(const std::vector<vtkPolyData*>& poses, vtkPolyData* rest,
    vtkMultiBlockDataSet* output) override;

  int Method = TOP_DOWN;
  int NumberOfClusters = 10;
  int NumberOfIterations = 5;
  int Seed = 0;
  char* FeatureArrayName = nullptr;
  char* ClusterIdArrayName = nullptr;
  char* NumberOfClustersArrayName = nullptr;
  int NumberOfPosesComputed = 0;

private:
  /// The array names and NumberOfClusters against the mesh; false with an error.
  bool CheckParameters(vtkIdType numberOfPoints);
  /// Finds and checks each pose's feature array; false with an error naming the pose.
  bool CollectFeatures(const std::vector<vtkPolyData*>& poses);
  /// Takes the mesh's shared topology when the mesh changed, and forgets the cached results
  /// when the mesh or the settings changed; false with an error.
  bool PrepareMesh(const std::vector<vtkPolyData*>& poses);
  /// Clusters the poses `todo` (in parallel) into the internal next cache; false with an error.
  bool ClusterPoses(const std::vector<vtkPolyData*>& poses, const std::vector<int>& todo);

  vtkAnimSegPoseClustering(const vtkAnimSegPoseClustering&) = delete;
  void operator=(const vtkAnimSegPoseClustering&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
