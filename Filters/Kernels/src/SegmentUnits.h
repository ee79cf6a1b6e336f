/**
 * @file   SegmentUnits.h
 * @brief  Segments as the units of a grouping (Regrouping.h, SpectralGrouping.h): the checks of
 *         their labels and statistics, and their adjacency graph. Internal header.
 */
#ifndef animseg_SegmentUnits_h
#define animseg_SegmentUnits_h

#include "animseg/AffineFit.h"
#include "animseg/MeshTopology.h"
#include "animseg/Status.h"
#include "animseg/Types.h"

#include <algorithm>
#include <string>
#include <vector>

namespace animseg
{
/// Ok when `segments` labels every vertex of the mesh with an id in 0..S−1 (S the number of
/// statistics, at least 1), every id has a vertex and the statistics have one frame count.
inline Status CheckSegmentUnits(const VertexAdjacency& adjacency, const Labels& segments,
  const std::vector<AffineFitStatistics>& statistics)
{
  const int n = adjacency.NumberOfVertices();
  const int count = static_cast<int>(statistics.size());
  if (segments.size() != n)
  {
    return Status::Error("the segmentation has " + std::to_string(segments.size()) +
      " labels but the mesh has " + std::to_string(n) + " vertices");
  }
  if (count < 1)
  {
    return Status::Error("no segment statistics");
  }
  std::vector<char> present(static_cast<size_t>(count), 0);
  for (int v = 0; v < n; ++v)
  {
    if (segments[v] < 0 || segments[v] >= count)
    {
      return Status::Error("vertex " + std::to_string(v) + " has segment id " +
        std::to_string(segments[v]) + ", outside 0.." + std::to_string(count - 1));
    }
    present[segments[v]] = 1;
  }
  for (int s = 0; s < count; ++s)
  {
    if (!present[s])
    {
      return Status::Error("segment " + std::to_string(s) + " has no vertex");
    }
    if (statistics[s].NumberOfFrames() != statistics.front().NumberOfFrames())
    {
      return Status::Error("the segments' statistics have different frame counts");
    }
  }
  return Status::Ok();
}

/// The adjacency graph of the segments (ids 0..count−1): two are adjacent when a mesh edge joins
/// them. CSR, neighbours sorted and unique.
inline VertexAdjacency BuildSegmentAdjacency(
  const VertexAdjacency& adjacency, const Labels& segments, int count)
{
  std::vector<std::vector<int>> lists(static_cast<size_t>(count));
  for (int u = 0; u < adjacency.NumberOfVertices(); ++u)
  {
    for (const int* it = adjacency.Begin(u); it != adjacency.End(u); ++it)
    {
      if (segments[u] != segments[*it])
      {
        lists[segments[u]].push_back(segments[*it]);
      }
    }
  }
  VertexAdjacency graph;
  graph.Offsets.assign(1, 0);
  for (std::vector<int>& list : lists)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    graph.Neighbors.insert(graph.Neighbors.end(), list.begin(), list.end());
    graph.Offsets.push_back(static_cast<int>(graph.Neighbors.size()));
  }
  return graph;
}
} // namespace animseg

#endif
