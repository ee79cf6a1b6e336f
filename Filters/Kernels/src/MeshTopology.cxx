#include "animseg/MeshTopology.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace animseg
{
VertexAdjacency BuildVertexAdjacency(int numberOfVertices, const Triangles& triangles)
{
  // Count directed half-edges per vertex, fill, then sort and deduplicate each row.
  std::vector<int> degree(static_cast<size_t>(numberOfVertices) + 1, 0);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      degree[triangles(f, c)] += 2;
    }
  }
  std::vector<int> start(static_cast<size_t>(numberOfVertices) + 1, 0);
  for (int v = 0; v < numberOfVertices; ++v)
  {
    start[v + 1] = start[v] + degree[v];
  }
  std::vector<int> raw(static_cast<size_t>(start[numberOfVertices]));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int v = triangles(f, c);
      raw[fill[v]++] = triangles(f, (c + 1) % 3);
      raw[fill[v]++] = triangles(f, (c + 2) % 3);
    }
  }
  VertexAdjacency adjacency;
  adjacency.Offsets.assign(static_cast<size_t>(numberOfVertices) + 1, 0);
  adjacency.Neighbors.reserve(raw.size() / 2);
  for (int v = 0; v < numberOfVertices; ++v)
  {
    auto first = raw.begin() + start[v];
    auto last = raw.begin() + start[v + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    for (auto it = first; it != last; ++it)
    {
      if (*it != v)
      {
        adjacency.Neighbors.push_back(*it);
      }
    }
    adjacency.Offsets[v + 1] = static_cast<int>(adjacency.Neighbors.size());
  }
  return adjacency;
}

Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> UniqueEdges(const VertexAdjacency& adjacency)
{
  Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> edges(adjacency.NumberOfEdges(), 2);
  Eigen::Index row = 0;
  for (int u = 0; u < adjacency.NumberOfVertices(); ++u)
  {
    for (const int* it = adjacency.Begin(u); it != adjacency.End(u); ++it)
    {
      if (u < *it)
      {
        edges(row, 0) = u;
        edges(row, 1) = *it;
        ++row;
      }
    }
  }
  return edges;
}

int ConnectedComponents(const VertexAdjacency& adjacency, Labels& components)
{
  return ConnectedComponents(adjacency, [](int, int) { return true; }, components);
}

int CompactLabels(Labels& labels)
{
  const Eigen::Index n = labels.size();
  const int largest = n > 0 ? labels.maxCoeff() : -1;
  if (n > 0 && labels.minCoeff() >= 0 && largest < 4 * n)
  {
    // Ids of at most a few times the count (every stage's own labels): a table, not a hash map.
    std::vector<int> renumber(static_cast<size_t>(largest) + 1, -1);
    int count = 0;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      int& id = renumber[static_cast<size_t>(labels[i])];
      if (id < 0)
      {
        id = count++;
      }
      labels[i] = id;
    }
    return count;
  }
  std::unordered_map<int, int> renumber;
  for (Eigen::Index i = 0; i < labels.size(); ++i)
  {
    auto inserted = renumber.emplace(labels[i], static_cast<int>(renumber.size()));
    labels[i] = inserted.first->second;
  }
  return static_cast<int>(renumber.size());
}

Eigen::VectorXd TriangleAreas(const Points& points, const Triangles& triangles)
{
  Eigen::VectorXd areas(triangles.rows());
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const Eigen::Vector3d a = points.row(triangles(f, 0));
    const Eigen::Vector3d b = points.row(triangles(f, 1));
    const Eigen::Vector3d c = points.row(triangles(f, 2));
    areas[f] = 0.5 * (b - a).cross(c - a).norm();
  }
  return areas;
}

Eigen::VectorXd VertexAreas(const Points& points, const Triangles& triangles)
{
  const Eigen::VectorXd triangleAreas = TriangleAreas(points, triangles);
  Eigen::VectorXd areas = Eigen::VectorXd::Zero(points.rows());
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      areas[triangles(f, c)] += triangleAreas[f] / 3.0;
    }
  }
  return areas;
}

VertexTriangles BuildVertexTriangles(int numberOfVertices, const Triangles& triangles)
{
  VertexTriangles result;
  result.Offsets.assign(static_cast<size_t>(numberOfVertices) + 1, 0);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++result.Offsets[triangles(f, c) + 1];
    }
  }
  std::partial_sum(result.Offsets.begin(), result.Offsets.end(), result.Offsets.begin());
  result.Triangles.resize(static_cast<size_t>(result.Offsets.back()));
  std::vector<int> fill(result.Offsets.begin(), result.Offsets.end() - 1);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      result.Triangles[fill[triangles(f, c)]++] = static_cast<int>(f);
    }
  }
  return result;
}

UnionFind::UnionFind(int size)
  : Parent(static_cast<size_t>(size))
  , SetSize(static_cast<size_t>(size), 1)
{
  std::iota(this->Parent.begin(), this->Parent.end(), 0);
}

int UnionFind::Find(int x)
{
  while (this->Parent[x] != x)
  {
    this->Parent[x] = this->Parent[this->Parent[x]];
    x = this->Parent[x];
  }
  return x;
}

bool UnionFind::Union(int x, int y)
{
  int rx = this->Find(x);
  int ry = this->Find(y);
  if (rx == ry)
  {
    return false;
  }
  if (this->SetSize[rx] < this->SetSize[ry] || (this->SetSize[rx] == this->SetSize[ry] && ry < rx))
  {
    std::swap(rx, ry);
  }
  this->Parent[ry] = rx;
  this->SetSize[rx] += this->SetSize[ry];
  return true;
}
} // namespace animseg
