#include "animseg/OverSegmentation.h"

#include "animseg/Threads.h"

#include <algorithm>
#include <cstring>
#include <sstream>

namespace animseg
{
namespace
{
/// Components of the vertices joined by the edges (eu[i], ev[i]), numbered by smallest vertex.
int ComponentsOfEdges(int n, const std::vector<int>& eu, const std::vector<int>& ev, Labels& labels)
{
  UnionFind uf(n);
  for (size_t e = 0; e < eu.size(); ++e)
  {
    uf.Union(eu[e], ev[e]);
  }
  std::vector<int> id(static_cast<size_t>(n), -1);
  labels.resize(n);
  int count = 0;
  for (int v = 0; v < n; ++v)
  {
    const int r = uf.Find(v);
    if (id[static_cast<size_t>(r)] < 0)
    {
      id[static_cast<size_t>(r)] = count++;
    }
    labels[v] = id[static_cast<size_t>(r)];
  }
  return count;
}

Status CheckLabeling(const Labels& labels, int n, const char* what, size_t index)
{
  if (labels.size() != n)
  {
    std::ostringstream msg;
    msg << what << " " << index << " has " << labels.size() << " labels, the mesh has " << n
        << " vertices";
    return Status::Error(msg.str());
  }
  for (int v = 0; v < n; ++v)
  {
    if (labels[v] < 0)
    {
      std::ostringstream msg;
      msg << what << " " << index << " has a negative label (" << labels[v] << ") at vertex " << v;
      return Status::Error(msg.str());
    }
  }
  return Status::Ok();
}

void AllEdges(const VertexAdjacency& adjacency, std::vector<int>& eu, std::vector<int>& ev)
{
  const int n = adjacency.NumberOfVertices();
  eu.clear();
  ev.clear();
  eu.reserve(static_cast<size_t>(adjacency.NumberOfEdges()));
  ev.reserve(static_cast<size_t>(adjacency.NumberOfEdges()));
  for (int u = 0; u < n; ++u)
  {
    for (const int* it = adjacency.Begin(u); it != adjacency.End(u); ++it)
    {
      if (u < *it)
      {
        eu.push_back(u);
        ev.push_back(*it);
      }
    }
  }
}

/// Keeps the edges whose vertices share their label; stable (fixed order for any thread count).
void FilterEdges(const Labels& labels, std::vector<int>& eu, std::vector<int>& ev, int threads)
{
  const long m = static_cast<long>(eu.size());
  std::vector<unsigned char> keep(static_cast<size_t>(m));
  const int* l = labels.data();
#pragma omp parallel for num_threads(threads) schedule(static) if (m > 50000)
  for (long e = 0; e < m; ++e)
  {
    keep[static_cast<size_t>(e)] = l[eu[static_cast<size_t>(e)]] == l[ev[static_cast<size_t>(e)]];
  }
  size_t w = 0;
  for (size_t e = 0; e < static_cast<size_t>(m); ++e)
  {
    if (keep[e])
    {
      eu[w] = eu[e];
      ev[w] = ev[e];
      ++w;
    }
  }
  eu.resize(w);
  ev.resize(w);
}
} // namespace

//------------------------------------------------------------------------------
Status ComputeOverSegmentation(const VertexAdjacency& adjacency, const std::vector<Labels>& labelings,
  Labels& segments, int& numberOfSegments, int numberOfThreads)
{
  const int n = adjacency.NumberOfVertices();
  if (labelings.empty())
  {
    return Status::Error("the over-segmentation needs at least one labeling (pose)");
  }
  // Vertex-major packed label vectors (1, 2 or 4 bytes per label): an edge is kept when the two
  // rows are equal, one memcmp of k labels instead of k scattered reads.
  int maxLabel = 0;
  for (size_t p = 0; p < labelings.size(); ++p)
  {
    const Labels& labels = labelings[p];
    if (labels.size() != n || (n > 0 && labels.minCoeff() < 0))
    {
      return CheckLabeling(labels, n, "pose", p); // the error, with its vertex
    }
    maxLabel = std::max(maxLabel, n > 0 ? labels.maxCoeff() : 0);
  }
  const int threads = ResolveThreadCount(numberOfThreads);
  const size_t width = maxLabel < 256 ? 1 : (maxLabel < 65536 ? 2 : 4);
  const size_t k = labelings.size();
  const size_t row = k * width;
  std::vector<unsigned char> packed(static_cast<size_t>(n) * row);
#pragma omp parallel for num_threads(threads) schedule(static) if (n > 20000)
  for (int v = 0; v < n; ++v)
  {
    unsigned char* out = packed.data() + static_cast<size_t>(v) * row;
    for (size_t p = 0; p < k; ++p)
    {
      const std::uint32_t l = static_cast<std::uint32_t>(labelings[p][v]);
      if (width == 1)
      {
        out[p] = static_cast<unsigned char>(l);
      }
      else if (width == 2)
      {
        const std::uint16_t x = static_cast<std::uint16_t>(l);
        std::memcpy(out + 2 * p, &x, 2);
      }
      else
      {
        std::memcpy(out + 4 * p, &l, 4);
      }
    }
  }
  std::vector<int> eu, ev;
  AllEdges(adjacency, eu, ev);
  const long m = static_cast<long>(eu.size());
  std::vector<unsigned char> keep(static_cast<size_t>(m));
#pragma omp parallel for num_threads(threads) schedule(static) if (m > 50000)
  for (long e = 0; e < m; ++e)
  {
    keep[static_cast<size_t>(e)] =
      std::memcmp(packed.data() + static_cast<size_t>(eu[static_cast<size_t>(e)]) * row,
        packed.data() + static_cast<size_t>(ev[static_cast<size_t>(e)]) * row, row) == 0;
  }
  UnionFind uf(n);
  for (size_t e = 0; e < static_cast<size_t>(m); ++e)
  {
    if (keep[e])
    {
      uf.Union(eu[e], ev[e]);
    }
  }
  std::vector<int> id(static_cast<size_t>(n), -1);
  segments.resize(n);
  int count = 0;
  for (int v = 0; v < n; ++v)
  {
    const int r = uf.Find(v);
    if (id[static_cast<size_t>(r)] < 0)
    {
      id[static_cast<size_t>(r)] = count++;
    }
    segments[v] = id[static_cast<size_t>(r)];
  }
  numberOfSegments = count;
  return Status::Ok();
}

//------------------------------------------------------------------------------
Status CombineSegmentations(const VertexAdjacency& adjacency, const Labels& a, const Labels& b,
  Labels& combined, int& numberOfSegments, int numberOfThreads)
{
  const int n = adjacency.NumberOfVertices();
  Status s = CheckLabeling(a, n, "segmentation", 0);
  if (!s)
  {
    return s;
  }
  s = CheckLabeling(b, n, "segmentation", 1);
  if (!s)
  {
    return s;
  }
  const int threads = ResolveThreadCount(numberOfThreads);
  std::vector<int> eu, ev;
  AllEdges(adjacency, eu, ev);
  FilterEdges(a, eu, ev, threads);
  FilterEdges(b, eu, ev, threads);
  numberOfSegments = ComponentsOfEdges(n, eu, ev, combined);
  return Status::Ok();
}

//------------------------------------------------------------------------------
Status ComputeVariableSegmentation(const VertexAdjacency& adjacency,
  const std::vector<Labels>& labelings, std::vector<Labels>& segments,
  std::vector<int>& numberOfSegments, int numberOfThreads)
{
  const int n = adjacency.NumberOfVertices();
  if (labelings.empty())
  {
    return Status::Error("the variable segmentation needs at least one labeling (pose)");
  }
  for (size_t p = 0; p < labelings.size(); ++p)
  {
    Status s = CheckLabeling(labelings[p], n, "pose", p);
    if (!s)
    {
      return s;
    }
  }
  const int threads = ResolveThreadCount(numberOfThreads);
  const size_t k = labelings.size();
  segments.assign(k, Labels());
  numberOfSegments.assign(k, 0);
  std::vector<int> all_u, all_v;
  AllEdges(adjacency, all_u, all_v);
  for (size_t p = 0; p < k; ++p)
  {
    std::vector<int> eu = all_u, ev = all_v;
    FilterEdges(labelings[p], eu, ev, threads);
    if (p + 1 < k)
    {
      FilterEdges(labelings[p + 1], eu, ev, threads);
    }
    numberOfSegments[p] = ComponentsOfEdges(n, eu, ev, segments[p]);
  }
  return Status::Ok();
}

//------------------------------------------------------------------------------
void OverSegmentationBuilder::Initialize(const VertexAdjacency& adjacency)
{
  this->Adjacency = adjacency;
  AllEdges(this->Adjacency, this->EdgeU, this->EdgeV);
  this->CutCount.assign(this->EdgeU.size(), 0);
  this->Poses.clear();
  this->PoseCount = 0;
  this->UpToDate = false;
}

Status OverSegmentationBuilder::CheckLabels(const Labels& labels) const
{
  return CheckLabeling(
    labels, this->NumberOfVertices(), "pose", static_cast<size_t>(this->PoseCount));
}

Status OverSegmentationBuilder::CheckPoseKept(const char* operation, int index) const
{
  std::ostringstream msg;
  if (!this->KeepPoseLabels)
  {
    msg << "cannot " << operation << " pose " << index
        << ": the builder does not keep the poses' labels (KeepPoseLabels off)";
    return Status::Error(msg.str());
  }
  if (index < 0 || index >= this->NumberOfPoses())
  {
    msg << "cannot " << operation << " pose " << index << ": the builder has "
        << this->NumberOfPoses() << " poses";
    return Status::Error(msg.str());
  }
  return Status::Ok();
}

void OverSegmentationBuilder::Accumulate(const Labels& labels, int sign, int numberOfThreads)
{
  const int threads = ResolveThreadCount(numberOfThreads);
  const long m = static_cast<long>(this->EdgeU.size());
  const int* l = labels.data();
  const int* eu = this->EdgeU.data();
  const int* ev = this->EdgeV.data();
  std::int32_t* c = this->CutCount.data();
#pragma omp parallel for num_threads(threads) schedule(static) if (m > 50000)
  for (long e = 0; e < m; ++e)
  {
    c[e] += sign * static_cast<std::int32_t>(l[eu[e]] != l[ev[e]]);
  }
  this->UpToDate = false;
}

Status OverSegmentationBuilder::AddPose(const Labels& labels, int numberOfThreads)
{
  Status s = this->CheckLabels(labels);
  if (!s)
  {
    return s;
  }
  this->Accumulate(labels, +1, numberOfThreads);
  if (this->KeepPoseLabels)
  {
    this->Poses.push_back(labels);
  }
  ++this->PoseCount;
  return Status::Ok();
}

Status OverSegmentationBuilder::AddPoses(const std::vector<Labels>& labelings, int numberOfThreads)
{
  for (size_t p = 0; p < labelings.size(); ++p)
  {
    const Status s = CheckLabeling(labelings[p], this->NumberOfVertices(), "pose",
      static_cast<size_t>(this->PoseCount) + p);
    if (!s)
    {
      return s;
    }
  }
  for (const Labels& labels : labelings)
  {
    this->AddPose(labels, numberOfThreads);
  }
  return Status::Ok();
}

Status OverSegmentationBuilder::ReplacePose(int index, const Labels& labels, int numberOfThreads)
{
  Status s = this->CheckPoseKept("replace", index);
  if (!s)
  {
    return s;
  }
  s = CheckLabeling(labels, this->NumberOfVertices(), "pose", static_cast<size_t>(index));
  if (!s)
  {
    return s;
  }
  this->Accumulate(this->Poses[static_cast<size_t>(index)], -1, numberOfThreads);
  this->Accumulate(labels, +1, numberOfThreads);
  this->Poses[static_cast<size_t>(index)] = labels;
  return Status::Ok();
}

Status OverSegmentationBuilder::RemovePose(int index, int numberOfThreads)
{
  const Status s = this->CheckPoseKept("remove", index);
  if (!s)
  {
    return s;
  }
  this->Accumulate(this->Poses[static_cast<size_t>(index)], -1, numberOfThreads);
  this->Poses.erase(this->Poses.begin() + index);
  --this->PoseCount;
  return Status::Ok();
}

void OverSegmentationBuilder::Update()
{
  if (this->UpToDate)
  {
    return;
  }
  std::vector<int> eu, ev;
  eu.reserve(this->EdgeU.size());
  ev.reserve(this->EdgeU.size());
  for (size_t e = 0; e < this->EdgeU.size(); ++e)
  {
    if (this->CutCount[e] == 0)
    {
      eu.push_back(this->EdgeU[e]);
      ev.push_back(this->EdgeV[e]);
    }
  }
  this->CurrentCount = ComponentsOfEdges(this->NumberOfVertices(), eu, ev, this->Current);
  this->UpToDate = true;
}

const Labels& OverSegmentationBuilder::Segments()
{
  this->Update();
  return this->Current;
}

int OverSegmentationBuilder::NumberOfSegments()
{
  this->Update();
  return this->CurrentCount;
}
} // namespace animseg
