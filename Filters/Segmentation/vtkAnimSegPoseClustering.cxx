#include "vtkAnimSegPoseClustering.h"

#include "AnimSegInputKey.h"
#include "AnimSegMeshTopology.h"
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
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkAnimSegPoseClustering);

namespace
{
struct PoseResult
{
  AnimSegCache::InputKey Source; // the pose's points and feature array
  vtkSmartPointer<vtkIntArray> Clusters;
  vtkSmartPointer<vtkIntArray> Count;
};
using CacheKey = std::pair<vtkPoints*, vtkDataArray*>;
using ResultCache = std::map<CacheKey, PoseResult>;

AnimSegCache::InputKey SourceOf(vtkPoints* points, vtkDataArray* feature)
{
  AnimSegCache::InputKey key;
  key.Add(points).Add(feature);
  return key;
}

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
  AnimSegCache::InputKey MeshKey;     // what Mesh was taken for: connectivity, point count
  AnimSegCache::InputKey SettingsKey; // what the cached results were computed with
  AnimSegMeshTopology::Pointer Mesh;
  const animseg::PoseClusteringTopology* Topology = nullptr; // Mesh's
  ResultCache Cache; // the results of the last execution's poses
  ResultCache Next;  // those of this execution
  std::vector<vtkDataArray*> Features; // this execution's, one per pose

  /// Moves the still valid entries of Cache into Next and returns the poses whose points or
  /// feature are new or modified since (their entries in Next still empty).
  std::vector<int> TakeCachedPoses(const std::vector<vtkPolyData*>& poses)
  {
    this->Next.clear();
    std::vector<int> todo;
    for (int p = 0; p < static_cast<int>(poses.size()); ++p)
    {
      vtkPoints* points = poses[static_cast<size_t>(p)]->GetPoints();
      vtkDataArray* feature = this->Features[static_cast<size_t>(p)];
      const CacheKey key(points, feature);
      if (this->Next.count(key))
      {
        continue;
      }
      AnimSegCache::InputKey source = SourceOf(points, feature);
      auto hit = this->Cache.find(key);
      if (hit != this->Cache.end() && hit->second.Source == source)
      {
        this->Next[key] = hit->second;
      }
      else
      {
        this->Next[key].Source = std::move(source);
        todo.push_back(p);
      }
    }
    this->Cache.clear();
    return todo;
  }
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
bool vtkAnimSegPoseClustering::CheckParameters(vtkIdType numberOfPoints)
{
  if (!this->FeatureArrayName || !*this->FeatureArrayName)
  {
    vtkErrorMacro(<< "FeatureArrayName is not set");
    return false;
  }
  if (!this->ClusterIdArrayName || !*this->ClusterIdArrayName)
  {
    vtkErrorMacro(<< "ClusterIdArrayName is not set");
    return false;
  }
  if (!this->NumberOfClustersArrayName || !*this->NumberOfClustersArrayName)
  {
    vtkErrorMacro(<< "NumberOfClustersArrayName is not set");
    return false;
  }
  if (this->NumberOfClusters > numberOfPoints)
  {
    vtkErrorMacro(<< "NumberOfClusters " << this->NumberOfClusters << " is more than the "
                  << numberOfPoints << " vertices of the mesh");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegPoseClustering::CollectFeatures(const std::vector<vtkPolyData*>& poses)
{
  const vtkIdType n = poses[0]->GetNumberOfPoints();
  std::vector<vtkDataArray*>& features = this->Internals->Features;
  features.assign(poses.size(), nullptr);
  for (int p = 0; p < static_cast<int>(poses.size()); ++p)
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
      return false;
    }
    const int components = feature->GetNumberOfComponents();
    if (components != 1 && components != 3)
    {
      vtkErrorMacro(<< vtkAnimSegPoseSeries::DescribePose(pose, p) << ": the feature array '"
                    << this->FeatureArrayName << "' has " << components
                    << " components, expected 1 (a scalar) or 3 (a vector)");
      return false;
    }
    if (feature->GetNumberOfTuples() != n)
    {
      vtkErrorMacro(<< vtkAnimSegPoseSeries::DescribePose(pose, p) << ": the feature array '"
                    << this->FeatureArrayName << "' has " << feature->GetNumberOfTuples()
                    << " tuples for " << n << " points");
      return false;
    }
    features[static_cast<size_t>(p)] = feature;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegPoseClustering::PrepareMesh(const std::vector<vtkPolyData*>& poses)
{
  vtkInternals& in = *this->Internals;
  AnimSegCache::InputKey mesh;
  mesh.Add(poses[0]->GetPolys()->GetConnectivityArray()).AddParameter(poses[0]->GetNumberOfPoints());
  if (mesh != in.MeshKey)
  {
    // Another mesh: nothing cached applies.
    in.Cache.clear();
    in.MeshKey.Clear();
    in.Mesh = AnimSegMeshTopology::Of(poses[0]);
    animseg::Status status = animseg::Status::Ok();
    in.Topology = in.Mesh->GetClusteringTopology(status);
    if (!in.Topology)
    {
      vtkErrorMacro(<< status.Message());
      return false;
    }
    in.MeshKey = mesh;
  }
  AnimSegCache::InputKey settings;
  settings.AddParameter(this->Method).AddParameter(this->NumberOfClusters);
  settings.AddParameter(this->NumberOfIterations).AddParameter(this->Seed);
  settings.AddParameterText(this->ClusterIdArrayName).AddParameterText(this->NumberOfClustersArrayName);
  if (settings != in.SettingsKey)
  {
    in.Cache.clear();
    in.SettingsKey = settings;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAnimSegPoseClustering::ClusterPoses(
  const std::vector<vtkPolyData*>& poses, const std::vector<int>& todo)
{
  vtkInternals& in = *this->Internals;
  const std::vector<vtkDataArray*>& features = in.Features;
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
  const animseg::Triangles& faces = in.Mesh->GetTriangles();
  const animseg::PoseClusteringTopology& topology = *in.Topology;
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
    const Eigen::VectorXd weights = animseg::VertexAreas(points, faces);
    statuses[j] = animseg::ClusterPose(topology, values, feature->GetNumberOfComponents(),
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
      return false;
    }
    PoseResult& entry = in.Next[CacheKey(pose->GetPoints(), features[static_cast<size_t>(todo[j])])];
    entry.Clusters = vtkAnimSegEigen::ToIntArray(labels[j], this->ClusterIdArrayName);
    entry.Count = vtkSmartPointer<vtkIntArray>::New();
    entry.Count->SetName(this->NumberOfClustersArrayName);
    entry.Count->InsertNextValue(clusterCounts[j]);
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkAnimSegPoseClustering::ExecuteSeries(
  const std::vector<vtkPolyData*>& poses, vtkPolyData*, vtkMultiBlockDataSet* output)
{
  this->NumberOfPosesComputed = 0;
  if (!this->CheckParameters(poses[0]->GetNumberOfPoints()) || !this->CollectFeatures(poses) ||
    !this->PrepareMesh(poses))
  {
    return 0;
  }
  // Only the poses whose points or feature are new or modified are clustered.
  vtkInternals& in = *this->Internals;
  const std::vector<int> todo = in.TakeCachedPoses(poses);
  if (!this->ClusterPoses(poses, todo))
  {
    in.Next.clear();
    return 0;
  }
  this->NumberOfPosesComputed = static_cast<int>(todo.size());

  const std::vector<vtkPolyData*> leaves = vtkAnimSegPoseSeries::CollectPoses(output);
  for (size_t p = 0; p < poses.size(); ++p)
  {
    const PoseResult& entry = in.Next[CacheKey(poses[p]->GetPoints(), in.Features[p])];
    leaves[p]->GetPointData()->AddArray(entry.Clusters);
    leaves[p]->GetFieldData()->AddArray(entry.Count);
  }
  in.Cache.swap(in.Next);
  in.Next.clear();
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
