#include "AnimSegMeshTopology.h"

#include "vtkAnimSegEigen.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkPolyData.h"
#include "vtkWeakPointer.h"

#include <atomic>
#include <map>
#include <tuple>

namespace
{
std::atomic<int> AdjacencyBuilds{ 0 };

/// What a topology was built from; equal identities give equal topologies.
struct Identity
{
  vtkCellArray* Cells = nullptr;
  vtkMTimeType CellsTime = 0;
  vtkDataArray* Connectivity = nullptr;
  vtkMTimeType ConnectivityTime = 0;
  vtkDataArray* Offsets = nullptr;
  vtkMTimeType OffsetsTime = 0;
  vtkIdType NumberOfPoints = 0;

  explicit Identity(vtkPolyData* mesh)
    : Cells(mesh->GetPolys())
    , CellsTime(Cells->GetMTime())
    , Connectivity(Cells->GetConnectivityArray())
    , ConnectivityTime(Connectivity->GetMTime())
    , Offsets(Cells->GetOffsetsArray())
    , OffsetsTime(Offsets->GetMTime())
    , NumberOfPoints(mesh->GetNumberOfPoints())
  {
  }
  bool operator<(const Identity& o) const
  {
    return std::tie(this->Cells, this->CellsTime, this->Connectivity, this->ConnectivityTime,
             this->Offsets, this->OffsetsTime, this->NumberOfPoints) <
      std::tie(o.Cells, o.CellsTime, o.Connectivity, o.ConnectivityTime, o.Offsets, o.OffsetsTime,
        o.NumberOfPoints);
  }
};

/// A registered topology; the weak pointer tells whether the cell array still lives (a new
/// array at a freed address is another mesh).
struct Entry
{
  vtkWeakPointer<vtkCellArray> Cells;
  std::weak_ptr<const AnimSegMeshTopology> Topology;
};

std::mutex RegistryLock;
std::map<Identity, Entry>& Registry()
{
  static std::map<Identity, Entry> registry;
  return registry;
}
} // namespace

//------------------------------------------------------------------------------
AnimSegMeshTopology::AnimSegMeshTopology(int numberOfVertices, animseg::Triangles triangles)
  : NumberOfVertices(numberOfVertices)
  , Triangles(std::move(triangles))
{
}

//------------------------------------------------------------------------------
AnimSegMeshTopology::Pointer AnimSegMeshTopology::Of(vtkPolyData* mesh)
{
  const Identity identity(mesh);
  std::lock_guard<std::mutex> guard(RegistryLock);
  auto& registry = Registry();
  for (auto it = registry.begin(); it != registry.end();)
  {
    it = (it->second.Topology.expired() || !it->second.Cells) ? registry.erase(it) : std::next(it);
  }
  auto found = registry.find(identity);
  if (found != registry.end())
  {
    if (Pointer shared = found->second.Topology.lock())
    {
      return shared;
    }
  }
  auto topology = std::make_shared<const AnimSegMeshTopology>(
    static_cast<int>(identity.NumberOfPoints), vtkAnimSegEigen::ToTriangles(mesh));
  Entry& entry = registry[identity];
  entry.Cells = identity.Cells;
  entry.Topology = topology;
  return topology;
}

//------------------------------------------------------------------------------
void AnimSegMeshTopology::BuildClusteringTopology() const
{
  if (!this->ClusteringTried)
  {
    this->ClusteringTried = true;
    this->ClusteringStatus = this->Clustering.Build(this->NumberOfVertices, this->Triangles);
    ++AdjacencyBuilds;
  }
}

//------------------------------------------------------------------------------
const animseg::PoseClusteringTopology* AnimSegMeshTopology::GetClusteringTopology(
  animseg::Status& status) const
{
  std::lock_guard<std::mutex> guard(this->Lock);
  this->BuildClusteringTopology();
  status = this->ClusteringStatus;
  return status ? &this->Clustering : nullptr;
}

//------------------------------------------------------------------------------
const animseg::VertexAdjacency& AnimSegMeshTopology::GetAdjacency() const
{
  std::lock_guard<std::mutex> guard(this->Lock);
  this->BuildClusteringTopology();
  if (this->ClusteringStatus)
  {
    return this->Clustering.GetAdjacency();
  }
  if (!this->OwnAdjacency)
  {
    this->OwnAdjacency.reset(new animseg::VertexAdjacency(
      animseg::BuildVertexAdjacency(this->NumberOfVertices, this->Triangles)));
    ++AdjacencyBuilds;
  }
  return *this->OwnAdjacency;
}

//------------------------------------------------------------------------------
int AnimSegMeshTopology::GetNumberOfAdjacencyBuilds()
{
  return AdjacencyBuilds.load();
}
