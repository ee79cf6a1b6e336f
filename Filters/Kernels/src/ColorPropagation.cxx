#include "animseg/ColorPropagation.h"

#include "animseg/Threads.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>

#include <omp.h>

namespace animseg
{
namespace
{
// The 12-hue wheel in traversal order (see the header's table).
const unsigned char WheelColors[ColorWheelSize][3] = {
  { 255, 0, 0 },     // red
  { 0, 255, 0 },     // green
  { 0, 0, 255 },     // blue
  { 255, 255, 0 },   // yellow
  { 0, 255, 255 },   // cyan
  { 255, 0, 255 },   // magenta
  { 255, 128, 0 },   // orange
  { 0, 255, 128 },   // spring green
  { 128, 0, 255 },   // violet
  { 128, 255, 0 },   // chartreuse
  { 0, 128, 255 },   // azure
  { 255, 0, 128 },   // rose
};

constexpr int HandMadeRings = 5;

// Below this many vertices (or triangles) a loop runs on one thread: the work is a few
// microseconds per thousand items, less than what waking a thread team costs on a busy machine.
constexpr Eigen::Index ParallelThreshold = Eigen::Index(1) << 18;

void HsvToRgb(double h, double s, double v, unsigned char rgb[3])
{
  const double c = v * s;
  const double hp = h / 60.0;
  const double x = c * (1.0 - std::fabs(std::fmod(hp, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  if (hp < 1)
  {
    r = c, g = x;
  }
  else if (hp < 2)
  {
    r = x, g = c;
  }
  else if (hp < 3)
  {
    g = c, b = x;
  }
  else if (hp < 4)
  {
    g = x, b = c;
  }
  else if (hp < 5)
  {
    r = x, b = c;
  }
  else
  {
    r = c, b = x;
  }
  const double m = v - c;
  rgb[0] = static_cast<unsigned char>(std::lround(255.0 * (r + m)));
  rgb[1] = static_cast<unsigned char>(std::lround(255.0 * (g + m)));
  rgb[2] = static_cast<unsigned char>(std::lround(255.0 * (b + m)));
}

/// A segmentation with compact ids: segment s = 0..r-1 numbered by smallest vertex.
struct CompactSegmentation
{
  std::vector<int> Vertex;    // #V compact id
  std::vector<int> Label;     // r original label
  std::vector<int> Size;      // r vertex count
  std::vector<int> MinVertex; // r smallest vertex
  std::vector<int> Offsets;   // r+1 CSR adjacency
  std::vector<int> Neighbors;
  int Count() const { return static_cast<int>(this->Label.size()); }
};

Status CheckTriangles(const Triangles& triangles, Eigen::Index numberOfVertices)
{
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int v = triangles(f, c);
      if (v < 0 || v >= numberOfVertices)
      {
        return Status::Error("triangle " + std::to_string(f) + " has vertex index " +
          std::to_string(v) + " outside [0, " + std::to_string(numberOfVertices) + ")");
      }
    }
  }
  return Status::Ok();
}

Status CheckLabels(const Labels& labels, const char* what)
{
  for (Eigen::Index v = 0; v < labels.size(); ++v)
  {
    if (labels[v] < 0)
    {
      return Status::Error(std::string(what) + ": vertex " + std::to_string(v) +
        " has negative label " + std::to_string(labels[v]));
    }
  }
  return Status::Ok();
}

/// Unique sorted pairs (a < b) of compact ids joined by a triangle edge.
std::vector<std::pair<int, int>> AdjacentPairs(
  const Triangles& triangles, const std::vector<int>& vertexSegment, int threads)
{
  const Eigen::Index nf = triangles.rows();
  std::vector<std::vector<std::pair<int, int>>> local(static_cast<size_t>(threads));
#pragma omp parallel num_threads(threads) if (nf >= ParallelThreshold)
  {
    int t = 0;
#ifdef _OPENMP
    t = omp_get_thread_num();
#endif
    auto& out = local[static_cast<size_t>(t)];
#pragma omp for schedule(static)
    for (Eigen::Index f = 0; f < nf; ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        const int a = vertexSegment[static_cast<size_t>(triangles(f, c))];
        const int b = vertexSegment[static_cast<size_t>(triangles(f, (c + 1) % 3))];
        if (a != b)
        {
          out.emplace_back(std::min(a, b), std::max(a, b));
        }
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  std::vector<std::pair<int, int>> pairs;
  for (const auto& l : local)
  {
    pairs.insert(pairs.end(), l.begin(), l.end());
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

CompactSegmentation Compact(const Triangles& triangles, const Labels& segments, int threads)
{
  CompactSegmentation cs;
  const Eigen::Index n = segments.size();
  cs.Vertex.resize(static_cast<size_t>(n));
  const int maxLabel = n > 0 ? segments.maxCoeff() : -1;
  const bool dense = static_cast<std::int64_t>(maxLabel) <= 16 * static_cast<std::int64_t>(n) + 1024;
  std::vector<int> denseMap(dense ? static_cast<size_t>(maxLabel + 1) : 0, -1);
  std::unordered_map<int, int> sparseMap;
  for (Eigen::Index v = 0; v < n; ++v)
  {
    const int label = segments[v];
    int* slot = nullptr;
    if (dense)
    {
      slot = &denseMap[static_cast<size_t>(label)];
    }
    else
    {
      auto it = sparseMap.emplace(label, -1).first;
      slot = &it->second;
    }
    if (*slot < 0)
    {
      *slot = cs.Count();
      cs.Label.push_back(label);
      cs.Size.push_back(0);
      cs.MinVertex.push_back(static_cast<int>(v));
    }
    cs.Vertex[static_cast<size_t>(v)] = *slot;
    ++cs.Size[static_cast<size_t>(*slot)];
  }
  const int r = cs.Count();
  const auto pairs = AdjacentPairs(triangles, cs.Vertex, threads);
  cs.Offsets.assign(static_cast<size_t>(r + 1), 0);
  for (const auto& p : pairs)
  {
    ++cs.Offsets[static_cast<size_t>(p.first + 1)];
    ++cs.Offsets[static_cast<size_t>(p.second + 1)];
  }
  for (int s = 0; s < r; ++s)
  {
    cs.Offsets[static_cast<size_t>(s + 1)] += cs.Offsets[static_cast<size_t>(s)];
  }
  cs.Neighbors.resize(static_cast<size_t>(cs.Offsets.back()));
  std::vector<int> fill(cs.Offsets.begin(), cs.Offsets.end() - 1);
  for (const auto& p : pairs)
  {
    cs.Neighbors[static_cast<size_t>(fill[static_cast<size_t>(p.first)]++)] = p.second;
    cs.Neighbors[static_cast<size_t>(fill[static_cast<size_t>(p.second)]++)] = p.first;
  }
  // Neighbours in traversal order: larger first, ties by smaller id (= smaller smallest vertex).
  for (int s = 0; s < r; ++s)
  {
    std::sort(cs.Neighbors.begin() + cs.Offsets[static_cast<size_t>(s)],
      cs.Neighbors.begin() + cs.Offsets[static_cast<size_t>(s + 1)], [&cs](int a, int b) {
        const int sa = cs.Size[static_cast<size_t>(a)], sb = cs.Size[static_cast<size_t>(b)];
        return sa != sb ? sa > sb : a < b;
      });
  }
  return cs;
}

/// Greedy BFS colouring of the segments whose colour is < 0 (see the header).
void GreedyColor(const CompactSegmentation& cs, std::vector<int>& color, bool avoidSecondRing)
{
  const int r = cs.Count();
  std::vector<int> order(static_cast<size_t>(r));
  for (int s = 0; s < r; ++s)
  {
    order[static_cast<size_t>(s)] = s;
  }
  std::sort(order.begin(), order.end(), [&cs](int a, int b) {
    const int sa = cs.Size[static_cast<size_t>(a)], sb = cs.Size[static_cast<size_t>(b)];
    return sa != sb ? sa > sb : a < b;
  });
  std::vector<char> visited(static_cast<size_t>(r), 0);
  // Stamps per colour: forbidden (neighbour) and second-ring marks for the current segment.
  std::vector<int> forbidden, secondRing;
  auto mark = [](std::vector<int>& stamps, int c, int stamp) {
    if (c < 0)
    {
      return;
    }
    if (static_cast<size_t>(c) >= stamps.size())
    {
      stamps.resize(static_cast<size_t>(c) + 1, -1);
    }
    stamps[static_cast<size_t>(c)] = stamp;
  };
  auto marked = [](const std::vector<int>& stamps, int c, int stamp) {
    return static_cast<size_t>(c) < stamps.size() && stamps[static_cast<size_t>(c)] == stamp;
  };
  int cursor = 0;
  std::deque<int> queue;
  for (const int root : order)
  {
    if (visited[static_cast<size_t>(root)])
    {
      continue;
    }
    visited[static_cast<size_t>(root)] = 1;
    queue.push_back(root);
    while (!queue.empty())
    {
      const int s = queue.front();
      queue.pop_front();
      const int* nb = cs.Neighbors.data() + cs.Offsets[static_cast<size_t>(s)];
      const int* ne = cs.Neighbors.data() + cs.Offsets[static_cast<size_t>(s + 1)];
      if (color[static_cast<size_t>(s)] < 0)
      {
        for (const int* it = nb; it != ne; ++it)
        {
          mark(forbidden, color[static_cast<size_t>(*it)], s);
          if (avoidSecondRing)
          {
            const int* mb = cs.Neighbors.data() + cs.Offsets[static_cast<size_t>(*it)];
            const int* me = cs.Neighbors.data() + cs.Offsets[static_cast<size_t>(*it + 1)];
            for (const int* jt = mb; jt != me; ++jt)
            {
              if (*jt != s)
              {
                mark(secondRing, color[static_cast<size_t>(*jt)], s);
              }
            }
          }
        }
        int chosen = -1;
        for (int pass = avoidSecondRing ? 0 : 1; pass < 2 && chosen < 0; ++pass)
        {
          for (int k = 0; k < ColorWheelSize; ++k)
          {
            const int c = (cursor + k) % ColorWheelSize;
            if (!marked(forbidden, c, s) && (pass == 1 || !marked(secondRing, c, s)))
            {
              chosen = c;
              break;
            }
          }
        }
        if (chosen < 0)
        {
          chosen = ColorWheelSize;
          while (marked(forbidden, chosen, s))
          {
            ++chosen;
          }
        }
        else
        {
          cursor = (chosen + 1) % ColorWheelSize;
        }
        color[static_cast<size_t>(s)] = chosen;
      }
      for (const int* it = nb; it != ne; ++it)
      {
        if (!visited[static_cast<size_t>(*it)])
        {
          visited[static_cast<size_t>(*it)] = 1;
          queue.push_back(*it);
        }
      }
    }
  }
}

void Finish(const CompactSegmentation& cs, const std::vector<int>& color, int inherited,
  SegmentColoring& coloring, int threads)
{
  const Eigen::Index n = static_cast<Eigen::Index>(cs.Vertex.size());
  coloring.SegmentLabel = cs.Label;
  coloring.SegmentSize = cs.Size;
  coloring.SegmentColorIndex = color;
  coloring.VertexColorIndex.resize(n);
#pragma omp parallel for num_threads(threads) schedule(static) if (n >= ParallelThreshold)
  for (Eigen::Index v = 0; v < n; ++v)
  {
    coloring.VertexColorIndex[v] = color[static_cast<size_t>(cs.Vertex[static_cast<size_t>(v)])];
  }
  int maximum = -1;
  for (const int c : color)
  {
    maximum = std::max(maximum, c);
  }
  coloring.NumberOfColors = maximum + 1;
  coloring.NumberOfInherited = inherited;
}
} // namespace

void PaletteColor(int index, unsigned char rgb[3])
{
  if (index < 0)
  {
    rgb[0] = rgb[1] = rgb[2] = 128;
    return;
  }
  const int ring = index / ColorWheelSize;
  const unsigned char* base = WheelColors[index % ColorWheelSize];
  if (ring >= HandMadeRings)
  {
    const double hue = std::fmod(static_cast<double>(index) * 137.50776405003785, 360.0);
    const double saturation = (index % 2 == 0) ? 1.0 : 0.55;
    const double value = ((index / 2) % 2 == 0) ? 0.8 : 0.55;
    HsvToRgb(hue, saturation, value, rgb);
    return;
  }
  for (int c = 0; c < 3; ++c)
  {
    const int x = base[c];
    int y = x;
    switch (ring)
    {
      case 1:
        y = x * 5 / 9;
        break;
      case 2:
        y = x + (255 - x) / 2;
        break;
      case 3:
        y = x / 3;
        break;
      case 4:
        y = x + 3 * (255 - x) / 4;
        break;
      default:
        break;
    }
    rgb[c] = static_cast<unsigned char>(y);
  }
}

Status ColorSegments(const Triangles& triangles, const Labels& segments, SegmentColoring& coloring,
  const ColoringOptions& options, int numberOfThreads)
{
  const int threads = ResolveThreadCount(numberOfThreads);
  Status status = CheckTriangles(triangles, segments.size());
  if (!status)
  {
    return status;
  }
  status = CheckLabels(segments, "segments");
  if (!status)
  {
    return status;
  }
  const CompactSegmentation cs = Compact(triangles, segments, threads);
  std::vector<int> color(static_cast<size_t>(cs.Count()), -1);
  GreedyColor(cs, color, options.AvoidSecondRing);
  Finish(cs, color, 0, coloring, threads);
  return Status::Ok();
}

Status PropagateSegmentColors(const Triangles& triangles, const Labels& previousSegments,
  const Labels& previousColorIndex, const Labels& segments, SegmentColoring& coloring,
  const ColoringOptions& options, int numberOfThreads)
{
  const int threads = ResolveThreadCount(numberOfThreads);
  const Eigen::Index n = segments.size();
  if (previousSegments.size() != n || previousColorIndex.size() != n)
  {
    return Status::Error("propagation: the previous segmentation has " +
      std::to_string(previousSegments.size()) + " labels and " +
      std::to_string(previousColorIndex.size()) + " colour indices, the segmentation " +
      std::to_string(n) + " labels");
  }
  Status status = CheckTriangles(triangles, n);
  if (!status)
  {
    return status;
  }
  status = CheckLabels(segments, "segments");
  if (!status)
  {
    return status;
  }
  status = CheckLabels(previousSegments, "previous segments");
  if (!status)
  {
    return status;
  }
  const CompactSegmentation cs = Compact(triangles, segments, threads);
  // The previous segments only need compact ids, sizes and colours (no adjacency).
  Triangles noTriangles(0, 3);
  const CompactSegmentation past = Compact(noTriangles, previousSegments, 1);
  const int r = cs.Count();
  const int q = past.Count();
  std::vector<int> pastColor(static_cast<size_t>(q));
  for (int p = 0; p < q; ++p)
  {
    pastColor[static_cast<size_t>(p)] = previousColorIndex[past.MinVertex[static_cast<size_t>(p)]];
  }

  // Overlaps: sorted (f, p) keys, counted.
  std::vector<std::int64_t> keys(static_cast<size_t>(n));
#pragma omp parallel for num_threads(threads) schedule(static) if (n >= ParallelThreshold)
  for (Eigen::Index v = 0; v < n; ++v)
  {
    keys[static_cast<size_t>(v)] =
      static_cast<std::int64_t>(cs.Vertex[static_cast<size_t>(v)]) * q +
      past.Vertex[static_cast<size_t>(v)];
  }
  std::sort(keys.begin(), keys.end());
  struct Claim
  {
    int Strength, F, P;
  };
  std::vector<Claim> claims;
  for (size_t i = 0; i < keys.size();)
  {
    size_t j = i;
    while (j < keys.size() && keys[j] == keys[i])
    {
      ++j;
    }
    const int f = static_cast<int>(keys[i] / q);
    const int p = static_cast<int>(keys[i] % q);
    if (pastColor[static_cast<size_t>(p)] >= 0)
    {
      claims.push_back({ static_cast<int>(j - i), f, p });
    }
    i = j;
  }
  std::sort(claims.begin(), claims.end(), [&cs](const Claim& a, const Claim& b) {
    if (a.Strength != b.Strength)
    {
      return a.Strength > b.Strength;
    }
    const int sa = cs.Size[static_cast<size_t>(a.F)], sb = cs.Size[static_cast<size_t>(b.F)];
    if (sa != sb)
    {
      return sa > sb;
    }
    if (a.F != b.F)
    {
      return a.F < b.F;
    }
    return a.P < b.P;
  });

  std::vector<int> color(static_cast<size_t>(r), -1);
  std::vector<char> consumed(static_cast<size_t>(q), 0);
  int inherited = 0;
  for (const Claim& claim : claims)
  {
    if (color[static_cast<size_t>(claim.F)] >= 0 || consumed[static_cast<size_t>(claim.P)])
    {
      continue;
    }
    const int c = pastColor[static_cast<size_t>(claim.P)];
    bool conflict = false;
    for (int k = cs.Offsets[static_cast<size_t>(claim.F)];
         k < cs.Offsets[static_cast<size_t>(claim.F + 1)]; ++k)
    {
      if (color[static_cast<size_t>(cs.Neighbors[static_cast<size_t>(k)])] == c)
      {
        conflict = true;
        break;
      }
    }
    if (conflict)
    {
      continue;
    }
    color[static_cast<size_t>(claim.F)] = c;
    consumed[static_cast<size_t>(claim.P)] = 1;
    ++inherited;
  }
  GreedyColor(cs, color, options.AvoidSecondRing);
  Finish(cs, color, inherited, coloring, threads);
  return Status::Ok();
}

Status ColorSegmentationSequence(const Triangles& triangles,
  const std::vector<Labels>& segmentations, std::vector<SegmentColoring>& colorings,
  const ColoringOptions& options, int numberOfThreads)
{
  if (segmentations.empty())
  {
    return Status::Error("colour sequence: no segmentation given");
  }
  colorings.assign(segmentations.size(), SegmentColoring());
  for (size_t i = 0; i < segmentations.size(); ++i)
  {
    if (segmentations[i].size() != segmentations[0].size())
    {
      return Status::Error("colour sequence: segmentation " + std::to_string(i) + " has " +
        std::to_string(segmentations[i].size()) + " labels, segmentation 0 has " +
        std::to_string(segmentations[0].size()));
    }
    Status status = i == 0
      ? ColorSegments(triangles, segmentations[0], colorings[0], options, numberOfThreads)
      : PropagateSegmentColors(triangles, segmentations[i - 1], colorings[i - 1].VertexColorIndex,
          segmentations[i], colorings[i], options, numberOfThreads);
    if (!status)
    {
      return Status::Error("segmentation " + std::to_string(i) + ": " + status.Message());
    }
  }
  return Status::Ok();
}

Colors ColorIndicesToRGB(const Labels& colorIndex, int numberOfThreads)
{
  const int threads = ResolveThreadCount(numberOfThreads);
  const Eigen::Index n = colorIndex.size();
  Colors rgb(n, 3);
#pragma omp parallel for num_threads(threads) schedule(static) if (n >= ParallelThreshold)
  for (Eigen::Index v = 0; v < n; ++v)
  {
    PaletteColor(colorIndex[v], rgb.data() + 3 * v);
  }
  return rgb;
}

Status SegmentAdjacencyPairs(const Triangles& triangles, const Labels& segments,
  std::vector<std::pair<int, int>>& pairs, int numberOfThreads)
{
  const int threads = ResolveThreadCount(numberOfThreads);
  Status status = CheckTriangles(triangles, segments.size());
  if (!status)
  {
    return status;
  }
  std::vector<int> labels(segments.data(), segments.data() + segments.size());
  pairs = AdjacentPairs(triangles, labels, threads);
  return Status::Ok();
}
} // namespace animseg
