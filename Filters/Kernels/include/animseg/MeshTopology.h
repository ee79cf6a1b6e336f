#ifndef animseg_MeshTopology_h
#define animseg_MeshTopology_h

#include "animseg/Types.h"

#include <vector>

namespace animseg
{
/// Vertex adjacency of a triangle mesh in compressed (CSR) form: the neighbours of vertex v are
/// Neighbors[Offsets[v] .. Offsets[v+1]), sorted ascending, without duplicates or v itself.
struct VertexAdjacency
{
  std::vector<int> Offsets;   ///< #V+1 offsets into Neighbors
  std::vector<int> Neighbors; ///< 2 * #E neighbour indices

  int NumberOfVertices() const { return static_cast<int>(this->Offsets.size()) - 1; }
  int NumberOfEdges() const { return static_cast<int>(this->Neighbors.size()) / 2; }
  int Degree(int v) const { return this->Offsets[v + 1] - this->Offsets[v]; }
  const int* Begin(int v) const { return this->Neighbors.data() + this->Offsets[v]; }
  const int* End(int v) const { return this->Neighbors.data() + this->Offsets[v + 1]; }
};

/// @param[in] numberOfVertices  #V
/// @param[in] triangles         #F by 3 vertex indices, each in [0, #V)
/// @return the undirected vertex adjacency of the triangles' edges
VertexAdjacency BuildVertexAdjacency(int numberOfVertices, const Triangles& triangles);

/// Unique undirected edges (u < v), sorted lexicographically: #E by 2.
Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> UniqueEdges(const VertexAdjacency& adjacency);

/// Connected components of the vertex graph, keeping only the edges for which
/// `keepEdge(u, v)` is true (called once per edge with u < v).
/// Component ids are 0..C-1, numbered in the order of each component's smallest vertex.
/// @return the number of components C
template <class KeepEdge>
int ConnectedComponents(const VertexAdjacency& adjacency, KeepEdge keepEdge, Labels& components);

/// Connected components of the whole mesh graph.
int ConnectedComponents(const VertexAdjacency& adjacency, Labels& components);

/// Renumbers arbitrary non-negative labels to 0..N-1 in the order of first appearance by vertex
/// index. @return N
int CompactLabels(Labels& labels);

/// Area of each triangle: #F vector.
Eigen::VectorXd TriangleAreas(const Points& points, const Triangles& triangles);

/// Per-vertex area: one third of the area of each incident triangle (sums to the mesh area).
Eigen::VectorXd VertexAreas(const Points& points, const Triangles& triangles);

/// Triangles incident to each vertex in CSR form (like VertexAdjacency, but triangle ids).
struct VertexTriangles
{
  std::vector<int> Offsets;
  std::vector<int> Triangles;
};
VertexTriangles BuildVertexTriangles(int numberOfVertices, const Triangles& triangles);

/// Disjoint-set forest with path halving and union by size. Deterministic: the root of a union
/// is the root of the larger set, ties broken by the smaller root index.
class UnionFind
{
public:
  explicit UnionFind(int size);
  int Find(int x);
  /// @return true when x and y were in different sets
  bool Union(int x, int y);
  int Size() const { return static_cast<int>(this->Parent.size()); }

private:
  std::vector<int> Parent;
  std::vector<int> SetSize;
};

// ---------------------------------------------------------------------------------------------
template <class KeepEdge>
int ConnectedComponents(const VertexAdjacency& adjacency, KeepEdge keepEdge, Labels& components)
{
  const int n = adjacency.NumberOfVertices();
  components.setConstant(n, -1);
  std::vector<int> stack;
  int count = 0;
  for (int seed = 0; seed < n; ++seed)
  {
    if (components[seed] >= 0)
    {
      continue;
    }
    components[seed] = count;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int u = stack.back();
      stack.pop_back();
      for (const int* it = adjacency.Begin(u); it != adjacency.End(u); ++it)
      {
        const int v = *it;
        if (components[v] < 0 && (u < v ? keepEdge(u, v) : keepEdge(v, u)))
        {
          components[v] = count;
          stack.push_back(v);
        }
      }
    }
    ++count;
  }
  return count;
}
} // namespace animseg

#endif
