#include "vtkAnimSegPoseClustering.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "animseg/MeshTopology.h"
#include "animseg/PoseClustering.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkAnimSegPoseClustering);

namespace
{
struct PoseResult
{
  vtkSmartPointer<vtkPoints> Points; ///< held so that the key's addresses stay unique
  vtkSmartPointer<vtkDataArray> Feature;
  vtkMTimeType PointsTime = 0;
  vtkMTimeType FeatureTime = 0;
  vtkSmartPointer<vtkIntArray> Clusters;
  vtkSmartPointer<vtkIntArray> Count;
};
using CacheKey = std::pair<vtkPoints*, vtkDataArray*>;

/// Whether ToVertexMajor reads `feature` through its pointer (safe on any thread).
bool IsReadDirectly(vtkDataArray* feature)
{
  return vtkDoubleArray::SafeDownCast(feature) || vtkFloatArray::SafeDownCast(feature);
}

/// A feature array's values as doubles, vertex after vertex (its own layout): a pointer to a
/// vtkDoubleArray's values, else `copy` filled.
const double* ToVertexMajor(vtkDataArray* feature, std::vector<double>& copy)
{
  if (auto* doubles = vtkDoubleArray::SafeDownCast(feature))
  {
    return doubles->GetPointer(0);
  }
  const vtkIdType n = feature->GetNumberOfTuples();
  const int d = feature->GetNumberOfComponents();
  copy.resize(static_cast<size_t>(n) * d);
  if (auto* floats = vtkFloatArray::SafeDownCast(feature))
  {
    std::copy(floats->GetPointer(0), floats->GetPointer(0) + copy.size(), copy.begin());
  }
  else
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (int c = 0; c < d; ++c)
      {
        copy[static_cast<size_t>(i) * d + c] = feature->GetComponent(i, c);
      }
    }
  }
  return copy.data();
}
} // namespace

struct vtkAnimSegPoseClustering::vtkInternals
{
  vtkSmartPointer<vtkDataArray> Connectivity;
  vtkMTimeType ConnectivityTime = 0;
  vtkIdType NumberOfPoints = -1;
  std::string Settings;
  animseg::PoseClusteringTopology Topology;
  animseg::Triangles Faces;
  std::map<CacheKey, PoseResult> Cache;
};

//------------------------------------------------------------------------------
vtkAnimSegPoseClustering::vtkAnimSegPoseClustering()
  : Internals(new vtkInternals)
{
  this->SetFeatureArrayName("RotationAngle");
  this->SetClusterIdArrayName("PoseClusterId");
  this->SetNumberOfClustersArrayName("NumberOfClusters");
}

//------------------------------------------------------------------------------
vtkAnimSegPoseClustering::~vtkAnimSegPoseClustering()
{
  this->SetFeatureArrayName(nullptr);
  this->SetClusterIdArrayName(nullptr);
  this->SetNumberOfClustersArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseClustering::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData*, vtkMultiBlockDataSet* output)
{
  this->NumberOfPosesComputed = 0;
  if (!this->FeatureArrayName || !*this->FeatureArrayName)
  {
    vtkErrorMacro(<< "FeatureArrayName is not set");
    return 0;
  }
  if (!this->ClusterIdArrayName || !*this->ClusterIdArrayName)
  {
    vtkErrorMacro(<< "ClusterIdArrayName is not set");
    return 0;
  }
  if (!this->NumberOfClustersArrayName || !*this->NumberOfClustersArrayName)
  {
    vtkErrorMacro(<< "NumberOfClustersArrayName is not set");
    return 0;
  }
  const vtkIdType n = poses[0]->GetNumberOfPoints();
  if (this->NumberOfClusters > n)
  {
    vtkErrorMacro(<< "NumberOfClusters " << this->NumberOfClusters << " is more than the "
                  << n << " vertices of the mesh");
    return 0;
  }
  const int count = static_cast<int>(poses.size());
  // The feature array of each pose, checked.
  std::vector<vtkDataArray*> features(poses.size(), nullptr);
  for (int p = 0; p < count; ++p)
  {
    vtkPolyData* pose = poses[static_cast<size_t>(p)];
    vtkAbstractArray* abstract = pose->GetPointData()->GetAbstractArray(this->FeatureArrayName);
    vtkDataArray* feature = vtkDataArray::SafeDownCast(abstract);
    if (!feature)
    {
      vtkErrorMacro(<< vtkAnimSegPoseSeries::DescribePose(pose, p) << ": "
                    << (abstract ? "the point array '" : "no point array '")
                    << this->FeatureArrayName
                    << (abstract ? "' is not numeric" : "' (compute it with vtkAnimSegPoseFeature, or set FeatureArrayName)"));
      return 0;
    }
    const int components = feature->GetNumberOfComponents();
    if (components != 1 && components != 3)
    {
      vtkErrorMacro(<< vtkAnimSegPoseSeries::DescribePose(pose, p) << ": the feature array '"
                    << this->FeatureArrayName << "' has " << components
                    << " components, expected 1 (a scalar) or 3 (a vector)");
      return 0;
    }
    if (feature->GetNumberOfTuples() != n)
    {
      vtkErrorMacro(<< vtkAnimSegPoseSeries::DescribePose(pose, p) << ": the feature array '"
                    << this->FeatureArrayName << "' has " << feature->GetNumberOfTuples()
                    << " tuples for " << n << " points");
      return 0;
    }
    features[static_cast<size_t>(p)] = feature;
  }

  vtkInternals& in = *this->Internals;
  std::ostringstream settings;
  settings << this->Method << ' ' << this->NumberOfClusters << ' ' << this->NumberOfIterations
           << ' ' << this->Seed << ' ' << this->ClusterIdArrayName << '\n'
           << this->NumberOfClustersArrayName;
  vtkDataArray* connectivity = poses[0]->GetPolys()->GetConnectivityArray();
  const bool sameMesh = in.Connectivity == connectivity &&
    in.ConnectivityTime == connectivity->GetMTime() && in.NumberOfPoints == n;
  if (!sameMesh)
  {
    in.Cache.clear();
    in.Connectivity = nullptr;
    in.Faces = vtkAnimSegEigen::ToTriangles(poses[0]);
    const animseg::Status status = in.Topology.Build(static_cast<int>(n), in.Faces);
    if (!status)
    {
      vtkErrorMacro(<< status.Message());
      return 0;
    }
    in.Connectivity = connectivity;
    in.ConnectivityTime = connectivity->GetMTime();
    in.NumberOfPoints = n;
  }
  if (settings.str() != in.Settings)
  {
    in.Cache.clear();
    in.Settings = settings.str();
  }

  std::vector<int> todo;
  std::map<CacheKey, PoseResult> cache;
  for (int p = 0; p < count; ++p)
  {
    vtkPoints* points = poses[static_cast<size_t>(p)]->GetPoints();
    vtkDataArray* feature = features[static_cast<size_t>(p)];
    const CacheKey key(points, feature);
    if (cache.count(key))
    {
      continue;
    }
    auto hit = in.Cache.find(key);
    if (hit != in.Cache.end() && hit->second.PointsTime == points->GetMTime() &&
      hit->second.FeatureTime == feature->GetMTime())
    {
      cache[key] = hit->second;
    }
    else
    {
      PoseResult& entry = cache[key];
      entry.Points = points;
      entry.Feature = feature;
      entry.PointsTime = points->GetMTime();
      entry.FeatureTime = feature->GetMTime();
      todo.push_back(p);
    }
  }
  in.Cache.clear();

  // Features as vertex-major doubles: double arrays read in place, float arrays converted by
  // each pose's thread, other arrays here, serially (generic vtkDataArray reads); then cluster in
  // parallel.
  const int jobs = static_cast<int>(todo.size());
  std::vector<std::vector<double>> copies(todo.size());
  for (int j = 0; j < jobs; ++j)
  {
    vtkDataArray* feature = features[static_cast<size_t>(todo[j])];
    if (!IsReadDirectly(feature))
    {
      ToVertexMajor(feature, copies[static_cast<size_t>(j)]);
    }
  }
  this->UpdateProgress(0.1);
  animseg::PoseClusteringParameters parameters;
  parameters.Method = this->Method == REGION_GROWING ? animseg::PoseClusteringMethod::RegionGrowing
                                                     : animseg::PoseClusteringMethod::TopDown;
  parameters.NumberOfClusters = this->NumberOfClusters;
  parameters.NumberOfIterations = this->NumberOfIterations;
  parameters.Seed = static_cast<std::uint32_t>(this->Seed);
  const int threads = this->GetResolvedNumberOfThreads();
  std::vector<animseg::Labels> labels(todo.size());
  std::vector<int> clusterCounts(todo.size(), 0);
  std::vector<animseg::Status> statuses(todo.size(), animseg::Status::Ok());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) if (threads > 1 && jobs > 1)
  for (int j = 0; j < jobs; ++j)
  {
    vtkDataArray* feature = features[static_cast<size_t>(todo[j])];
    const double* values =
      IsReadDirectly(feature) ? ToVertexMajor(feature, copies[j]) : copies[j].data();
    const animseg::Points points =
      vtkAnimSegEigen::ToPoints(poses[static_cast<size_t>(todo[j])]->GetPoints());
    const Eigen::VectorXd weights = animseg::VertexAreas(points, in.Faces);
    statuses[j] = animseg::ClusterPose(in.Topology, values, feature->GetNumberOfComponents(),
      weights, parameters, labels[j], clusterCounts[j]);
    std::vector<double>().swap(copies[j]); // its memory back before the next pose's
  }
  this->UpdateProgress(0.9);
  for (int j = 0; j < jobs; ++j)
  {
    vtkPolyData* pose = poses[static_cast<size_t>(todo[j])];
    if (!statuses[j])
    {
      vtkErrorMacro(<< vtkAnimSegPoseSeries::DescribePose(pose, todo[j]) << ": "
                    << statuses[j].Message());
      return 0;
    }
    PoseResult& entry = cache[CacheKey(pose->GetPoints(), features[static_cast<size_t>(todo[j])])];
    entry.Clusters = vtkAnimSegEigen::ToIntArray(labels[j], this->ClusterIdArrayName);
    entry.Count = vtkSmartPointer<vtkIntArray>::New();
    entry.Count->SetName(this->NumberOfClustersArrayName);
    entry.Count->InsertNextValue(clusterCounts[j]);
  }
  this->NumberOfPosesComputed = jobs;

  const std::vector<vtkPolyData*> leaves = vtkAnimSegPoseSeries::CollectPoses(output);
  for (int p = 0; p < count; ++p)
  {
    const PoseResult& entry =
      cache[CacheKey(poses[static_cast<size_t>(p)]->GetPoints(), features[static_cast<size_t>(p)])];
    leaves[static_cast<size_t>(p)]->GetPointData()->AddArray(entry.Clusters);
    leaves[static_cast<size_t>(p)]->GetFieldData()->AddArray(entry.Count);
  }
  in.Cache.swap(cache);
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnimSegPoseClustering::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto name = [](const char* s) { return s ? s : "(none)"; };
  os << indent << "Method: " << (this->Method == REGION_GROWING ? "RegionGrowing" : "TopDown")
     << "\n";
  os << indent << "NumberOfClusters: " << this->NumberOfClusters << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "FeatureArrayName: " << name(this->FeatureArrayName) << "\n";
  os << indent << "ClusterIdArrayName: " << name(this->ClusterIdArrayName) << "\n";
  os << indent << "NumberOfClustersArrayName: " << name(this->NumberOfClustersArrayName) << "\n";
  os << indent << "NumberOfPosesComputed: " << this->NumberOfPosesComputed << "\n";
}
