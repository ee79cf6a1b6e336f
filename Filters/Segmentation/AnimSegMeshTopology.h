/**
 * Private helper of the segmentation filters (not wrapped, not installed): the topology of a
 * pose series' triangle mesh, built once and shared by every stage that needs it.
 *
 * The poses of a series share one connectivity, and the stages pass it along (each output leaf
 * is a shallow copy, so every stage sees the same vtkCellArray). AnimSegMeshTopology::Of gives
 * the one instance for a cell array as it is now (the cell array, its connectivity and offsets
 * arrays with their modification times, and the number of points): the first stage that asks
 * builds it, the others get the same object for as long as one of them holds it. Its triangles
 * are converted at once; the vertex adjacency and the clustering topology on first use.
 * Thread-safe.
 */
#ifndef AnimSegMeshTopology_h
#define AnimSegMeshTopology_h

#include "AnimSegSegmentationModule.h"
#include "vtkType.h"

#include "animseg/MeshTopology.h"
#include "animseg/PoseClustering.h"
#include "animseg/Status.h"

#include <memory>
#include <mutex>

class vtkCellArray;
class vtkPolyData;

class ANIMSEGSEGMENTATION_EXPORT AnimSegMeshTopology
{
public:
  using Pointer = std::shared_ptr<const AnimSegMeshTopology>;

  /// The shared topology of `mesh`'s triangles (a pose whose cells were validated as triangles).
  static Pointer Of(vtkPolyData* mesh);

  /// #F by 3 vertex indices (vtkAnimSegEigen::ToTriangles of the mesh).
  const animseg::Triangles& GetTriangles() const { return this->Triangles; }
  int GetNumberOfVertices() const { return this->NumberOfVertices; }

  /// The vertex adjacency of the triangles: the clustering topology's (so that a pipeline builds
  /// one), or, when that fails to build, BuildVertexAdjacency's own.
  const animseg::VertexAdjacency& GetAdjacency() const;

  /// The per-pose clustering's mesh part, or nullptr with `status` set to why it cannot be built.
  const animseg::PoseClusteringTopology* GetClusteringTopology(animseg::Status& status) const;

  /// Vertex adjacencies built in this process so far (for the tests of the sharing).
  static int GetNumberOfAdjacencyBuilds();

  AnimSegMeshTopology(int numberOfVertices, animseg::Triangles triangles);

private:
  void BuildClusteringTopology() const;

  int NumberOfVertices = 0;
  animseg::Triangles Triangles;
  mutable std::mutex Lock; // guards the parts built on first use
  mutable bool ClusteringTried = false;
  mutable animseg::Status ClusteringStatus = animseg::Status::Ok();
  mutable animseg::PoseClusteringTopology Clustering;
  mutable std::unique_ptr<animseg::VertexAdjacency> OwnAdjacency; // when Clustering failed
};

#endif
