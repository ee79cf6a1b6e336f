/**
 * Helpers of the colour-propagation tests (kernel, filter and rendering): generated labelings
 * (k BFS regions grown from deterministic seeds), a complete-graph mesh, and the neighbour-rule
 * check.
 */
#ifndef animseg_ColorTestUtilities_h
#define animseg_ColorTestUtilities_h

#include "animseg/ColorPropagation.h"
#include "animseg/MeshTopology.h"
#include "animseg/Types.h"

#include <cmath>
#include <cstdint>
#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace animseg_test
{
/// k regions grown by a simultaneous breadth-first search from k seed vertices chosen by a
/// fixed LCG (seed `seed`); vertices the search cannot reach get one extra label per component.
inline animseg::Labels BfsRegions(
  int numberOfVertices, const animseg::Triangles& triangles, int k, std::uint32_t seed)
{
  const animseg::VertexAdjacency adjacency =
    animseg::BuildVertexAdjacency(numberOfVertices, triangles);
  animseg::Labels labels = animseg::Labels::Constant(numberOfVertices, -1);
  std::deque<int> queue;
  std::uint32_t state = seed * 2654435761u + 12345u;
  int placed = 0;
  for (int attempt = 0; placed < k && attempt < 100 * k; ++attempt)
  {
    state = state * 1664525u + 1013904223u;
    const int v = static_cast<int>((state >> 8) % static_cast<std::uint32_t>(numberOfVertices));
    if (labels[v] < 0)
    {
      labels[v] = placed++;
      queue.push_back(v);
    }
  }
  int next = placed;
  for (int root = 0;; ++root)
  {
    while (!queue.empty())
    {
      const int u = queue.front();
      queue.pop_front();
      for (const int* it = adjacency.Begin(u); it != adjacency.End(u); ++it)
      {
        if (labels[*it] < 0)
        {
          labels[*it] = labels[u];
          queue.push_back(*it);
        }
      }
    }
    while (root < numberOfVertices && labels[root] >= 0)
    {
      ++root;
    }
    if (root >= numberOfVertices)
    {
      break;
    }
    labels[root] = next++;
    queue.push_back(root);
  }
  return labels;
}

/// The number of adjacent segment pairs whose vertices have the same colour index (must be 0),
/// and the number of adjacent pairs (out).
inline int CountColorConflicts(const animseg::Triangles& triangles, const animseg::Labels& segments,
  const animseg::Labels& vertexColor, int* numberOfPairs = nullptr)
{
  std::vector<std::pair<int, int>> pairs;
  // Adjacent vertex pairs in different segments with equal colours.
  int conflicts = 0;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = triangles(f, c), b = triangles(f, (c + 1) % 3);
      if (segments[a] != segments[b] && vertexColor[a] == vertexColor[b])
      {
        ++conflicts;
      }
    }
  }
  if (numberOfPairs)
  {
    animseg::SegmentAdjacencyPairs(triangles, segments, pairs, 1);
    *numberOfPairs = static_cast<int>(pairs.size());
  }
  return conflicts;
}

/// A mesh whose n segments are pairwise adjacent (the segment graph is the complete graph K_n):
/// vertex i (i < n) is segment i, and for every pair i < j a triangle (i, j, e) with an extra
/// vertex e labelled i. Points are placed on a helix (only the labels matter).
inline void MakeCompleteSegmentGraph(
  int n, animseg::Points& points, animseg::Triangles& triangles, animseg::Labels& segments)
{
  const int pairs = n * (n - 1) / 2;
  points.resize(n + pairs, 3);
  triangles.resize(pairs, 3);
  segments.resize(n + pairs);
  for (int i = 0; i < n + pairs; ++i)
  {
    points.row(i) << std::cos(0.1 * i), std::sin(0.1 * i), 0.01 * i;
  }
  for (int i = 0; i < n; ++i)
  {
    segments[i] = i;
  }
  int f = 0;
  for (int i = 0; i < n; ++i)
  {
    for (int j = i + 1; j < n; ++j)
    {
      const int e = n + f;
      segments[e] = i;
      triangles.row(f++) << i, j, e;
    }
  }
}
} // namespace animseg_test

#endif
