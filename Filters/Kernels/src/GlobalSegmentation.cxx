#include "animseg/GlobalSegmentation.h"

#include "AnimationChecks.h"
#include "animseg/MeshTopology.h"
#include "animseg/RigidFitStatistics.h"
#include "animseg/Threads.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <random>
#include <string>
#include <vector>

namespace animseg
{
namespace
{
/// Uniform integer in [0, range) from a 32-bit engine (portable, unlike std distributions).
inline std::uint32_t UniformBelow(std::mt19937& rng, std::uint32_t range)
{
  return static_cast<std::uint32_t>((static_cast<std::uint64_t>(rng()) * range) >> 32);
}

/// Seed of run `run` derived from `seed` (run 0 uses `seed` itself).
inline std::uint32_t DerivedSeed(std::uint32_t seed, int run)
{
  return run == 0 ? seed : seed + 0x9E3779B9u * static_cast<std::uint32_t>(run);
}

inline double UniformUnit(std::mt19937& rng)
{
  return (static_cast<double>(rng()) + 0.5) / 4294967296.0;
}

/// `count` distinct indices of [0, n) drawn uniformly (partial Fisher-Yates), in draw order.
std::vector<int> DrawDistinct(int n, int count, std::mt19937& rng)
{
  std::vector<int> pool(n);
  std::iota(pool.begin(), pool.end(), 0);
  for (int i = 0; i < count; ++i)
  {
    const int j = i + static_cast<int>(UniformBelow(rng, static_cast<std::uint32_t>(n - i)));
    std::swap(pool[i], pool[j]);
  }
  pool.resize(count);
  return pool;
}

/// Squared distances of every row of `x` (n by D, with squared norms `xNorm`) to every centre
/// (rows of c): n by K, computed in fixed row blocks (identical for any thread count).
void SquaredDistances(const Eigen::MatrixXd& x, const Eigen::VectorXd& xNorm,
  const Eigen::MatrixXd& c, int threads, Eigen::MatrixXd& d)
{
  const Eigen::Index n = x.rows();
  const Eigen::VectorXd cNorm = c.rowwise().squaredNorm();
  d.resize(n, c.rows());
  const Eigen::Index block = 512;
  const Eigen::Index blocks = (n + block - 1) / block;
  const Eigen::MatrixXd ct = c.transpose();
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (Eigen::Index b = 0; b < blocks; ++b)
  {
    const Eigen::Index begin = b * block;
    const Eigen::Index len = std::min(block, n - begin);
    Eigen::MatrixXd product = x.middleRows(begin, len) * ct;
    for (Eigen::Index i = 0; i < len; ++i)
    {
      for (Eigen::Index j = 0; j < c.rows(); ++j)
      {
        d(begin + i, j) = std::max(0.0, xNorm[begin + i] - 2.0 * product(i, j) + cNorm[j]);
      }
    }
  }
}

/// Trajectory features: n by 3k (positions, or displacements from the rest pose).
Eigen::MatrixXd TrajectoryFeatures(
  const Points& rest, const PoseList& frames, bool displacements, int threads)
{
  const int n = static_cast<int>(rest.rows());
  const int k = static_cast<int>(frames.size());
  Eigen::MatrixXd x(n, 3 * k);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int f = 0; f < k; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      for (int v = 0; v < n; ++v)
      {
        x(v, 3 * f + c) = frames[f](v, c) - (displacements ? rest(v, c) : 0.0);
      }
    }
  }
  return x;
}

// ---------------------------------------------------------------------------------------------
/// The rigid-fit statistics (RigidFitStatistics.h) of `count` vertex clusters.
RigidFitStatistics RigidClusterStatistics(
  const Points& rest, const PoseList& frames, int count, const Labels& clusterOfVertex)
{
  RigidFitStatistics statistics;
  statistics.Begin(rest, clusterOfVertex, count, static_cast<int>(frames.size()));
  for (size_t f = 0; f < frames.size(); ++f)
  {
    statistics.AddFrame(static_cast<int>(f), frames[f], clusterOfVertex);
  }
  statistics.Finish();
  return statistics;
}

/// Sorted unique neighbour lists of the clusters (clusters adjacent along a mesh edge).
std::vector<std::vector<int>> ClusterNeighbours(
  const VertexAdjacency& adjacency, const Labels& cluster, int numberOfClusters)
{
  std::vector<std::vector<int>> neighbours(numberOfClusters);
  const int n = adjacency.NumberOfVertices();
  for (int u = 0; u < n; ++u)
  {
    for (const int* it = adjacency.Begin(u); it != adjacency.End(u); ++it)
    {
      const int a = cluster[u], b = cluster[*it];
      if (a != b)
      {
        neighbours[a].push_back(b);
      }
    }
  }
  for (auto& list : neighbours)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return neighbours;
}

Status CheckTriangles(int n, const Triangles& triangles)
{
  return CheckTriangleIndices(triangles, n);
}

Status CheckInput(const Points& rest, const PoseList& frames, const Triangles& triangles)
{
  if (rest.rows() == 0)
  {
    return Status::Error("the rest pose has no vertices");
  }
  if (frames.empty())
  {
    return Status::Error("the animation has no frames");
  }
  if (!rest.allFinite())
  {
    return Status::Error("the rest pose has NaN or infinite coordinates");
  }
  if (Status status = CheckFrames(rest, frames); !status)
  {
    return status;
  }
  return CheckTriangles(static_cast<int>(rest.rows()), triangles);
}

/// [SY07]-style bottom-up merging of vertex clusters (see the header).
Status BottomUpMerging(const Points& rest, const PoseList& frames,
  const VertexAdjacency& adjacency, int target, int threads, Labels& segments)
{
  const int n = static_cast<int>(rest.rows());
  Labels identity(n);
  std::iota(identity.data(), identity.data() + n, 0);
  RigidFitStatistics stats = RigidClusterStatistics(rest, frames, n, identity);
  std::vector<double> error(n, 0.0);
  // An Eigen vector: a std::vector<int> here trips GCC 12's false -Wfree-nonheap-object.
  Eigen::VectorXi stamp = Eigen::VectorXi::Zero(n);
  UnionFind sets(n);

  struct Candidate
  {
    double Cost;
    int A, B, StampA, StampB;
    bool operator>(const Candidate& o) const
    {
      if (this->Cost != o.Cost)
      {
        return this->Cost > o.Cost;
      }
      if (this->A != o.A)
      {
        return this->A > o.A;
      }
      return this->B > o.B;
    }
  };
  const auto edges = UniqueEdges(adjacency);
  std::vector<Candidate> initial(edges.rows());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
  {
    const int a = edges(e, 0), b = edges(e, 1);
    initial[e] = Candidate{ stats.Residual(a, b), a, b, 0, 0 };
  }
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue(
    std::greater<Candidate>(), std::move(initial));

  int count = n;
  while (count > target && !queue.empty())
  {
    const Candidate top = queue.top();
    queue.pop();
    const int ra = sets.Find(top.A), rb = sets.Find(top.B);
    if (ra == rb)
    {
      continue;
    }
    if (ra != top.A || rb != top.B || stamp[ra] != top.StampA || stamp[rb] != top.StampB)
    {
      // A cluster changed since this pair was scored: score it again (lazy re-evaluation).
      const int x = std::min(ra, rb), y = std::max(ra, rb);
      queue.push(Candidate{ stats.Residual(x, y) - error[x] - error[y], x, y, stamp[x], stamp[y] });
      continue;
    }
    sets.Union(ra, rb);
    const int root = sets.Find(ra);
    const int other = root == ra ? rb : ra;
    stats.Merge(root, other);
    error[root] = stats.Residual(root);
    ++stamp[root];
    --count;
  }
  if (count > target)
  {
    return Status::Error("BottomUp: the mesh has " + std::to_string(count) +
      " separate pieces, more than the target number of segments (" + std::to_string(target) +
      ")");
  }
  segments.resize(n);
  for (int v = 0; v < n; ++v)
  {
    segments[v] = sets.Find(v);
  }
  CompactLabels(segments);
  return Status::Ok();
}

/// k-means++ seeding: each centre is drawn with probability proportional to the squared
/// distance to the nearest centre so far (uniformly when every row is on a centre).
void PlusPlusCentres(const Eigen::MatrixXd& features, std::mt19937& rng, Eigen::MatrixXd& centres)
{
  const int n = static_cast<int>(features.rows());
  const int k = static_cast<int>(centres.rows());
  Eigen::VectorXd nearest = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  int chosen = static_cast<int>(UniformBelow(rng, static_cast<std::uint32_t>(n)));
  for (int c = 0; c < k; ++c)
  {
    centres.row(c) = features.row(chosen);
    double total = 0.0;
    for (int v = 0; v < n; ++v)
    {
      nearest[v] = std::min(nearest[v], (features.row(v) - centres.row(c)).squaredNorm());
      total += nearest[v];
    }
    if (c + 1 == k)
    {
      break;
    }
    if (!(total > 0.0))
    {
      chosen = static_cast<int>(UniformBelow(rng, static_cast<std::uint32_t>(n)));
      continue;
    }
    const double pick = UniformUnit(rng) * total;
    double running = 0.0;
    chosen = n - 1;
    for (int v = 0; v < n; ++v)
    {
      running += nearest[v];
      if (running >= pick && nearest[v] > 0.0)
      {
        chosen = v;
        break;
      }
    }
  }
}

/// The Lloyd iterations of KMeansClustering: the assignments, the centres and the distances of
/// the rows to the centres.
class LloydIterations
{
public:
  LloydIterations(const Eigen::MatrixXd& features, Eigen::MatrixXd& centres, int threads,
    Labels& labels)
    : Features(features)
    , Norms(features.rowwise().squaredNorm())
    , Centres(centres)
    , Threads(threads)
    , Assignment(labels)
    , Best(features.rows())
  {
    this->Assignment.setConstant(features.rows(), -1);
  }

  /// One iteration; false when it changed no assignment (the centres are then left as they
  /// are).
  bool Step(bool first)
  {
    SquaredDistances(this->Features, this->Norms, this->Centres, this->Threads, this->Distances);
    int changed = this->AssignNearest();
    std::vector<int> size(this->Centres.rows(), 0);
    for (Eigen::Index v = 0; v < this->Assignment.size(); ++v)
    {
      ++size[this->Assignment[v]];
    }
    changed += this->ReseedEmptyClusters(size);
    if (changed == 0 && !first)
    {
      return false;
    }
    this->UpdateCentres(size);
    return true;
  }

  /// The sum of the squared distances of the rows to their centres.
  double Inertia()
  {
    SquaredDistances(this->Features, this->Norms, this->Centres, this->Threads, this->Distances);
    double total = 0.0;
    for (Eigen::Index v = 0; v < this->Assignment.size(); ++v)
    {
      total += this->Distances(v, this->Assignment[v]);
    }
    return total;
  }

private:
  /// Each row to its nearest centre; returns the number of changed assignments.
  int AssignNearest()
  {
    const int n = static_cast<int>(this->Assignment.size());
    int changed = 0;
#pragma omp parallel for num_threads(this->Threads) schedule(static) reduction(+ : changed)
    for (int v = 0; v < n; ++v)
    {
      Eigen::Index j;
      this->Best[v] = this->Distances.row(v).minCoeff(&j);
      if (this->Assignment[v] != static_cast<int>(j))
      {
        this->Assignment[v] = static_cast<int>(j);
        ++changed;
      }
    }
    return changed;
  }

  /// Re-seeds empty clusters with the rows farthest from their centres; returns their number.
  int ReseedEmptyClusters(std::vector<int>& size)
  {
    const int n = static_cast<int>(this->Assignment.size());
    const int k = static_cast<int>(size.size());
    int reseeded = 0;
    for (int c = 0; c < k; ++c)
    {
      if (size[c] > 0)
      {
        continue;
      }
      int far = -1;
      for (int v = 0; v < n; ++v)
      {
        if (size[this->Assignment[v]] > 1 && (far < 0 || this->Best[v] > this->Best[far]))
        {
          far = v;
        }
      }
      if (far < 0)
      {
        break;
      }
      --size[this->Assignment[far]];
      this->Assignment[far] = c;
      size[c] = 1;
      this->Best[far] = 0.0;
      ++reseeded;
    }
    return reseeded;
  }

  /// Each centre to the mean of its rows.
  void UpdateCentres(const std::vector<int>& size)
  {
    this->Centres.setZero();
    for (Eigen::Index v = 0; v < this->Assignment.size(); ++v)
    {
      this->Centres.row(this->Assignment[v]) += this->Features.row(v);
    }
    for (Eigen::Index c = 0; c < this->Centres.rows(); ++c)
    {
      this->Centres.row(c) /= static_cast<double>(std::max(size[c], 1));
    }
  }

  const Eigen::MatrixXd& Features;
  const Eigen::VectorXd Norms; ///< the squared norms of the rows
  Eigen::MatrixXd& Centres;
  const int Threads;
  Labels& Assignment;
  Eigen::VectorXd Best;       ///< each row's squared distance to its centre
  Eigen::MatrixXd Distances;  ///< rows by centres, squared
};

/// The standard deviation over the frames of the distance between vertices a and b.
double DistanceDeviation(const PoseList& frames, int a, int b)
{
  const int k = static_cast<int>(frames.size());
  double sum = 0.0, sum2 = 0.0;
  for (int f = 0; f < k; ++f)
  {
    const double d = (frames[f].row(a) - frames[f].row(b)).norm();
    sum += d;
    sum2 += d * d;
  }
  const double mean = sum / k;
  return std::sqrt(std::max(0.0, sum2 / k - mean * mean));
}

/// The nth smallest of `values`.
double NthSmallest(std::vector<double> values, int nth)
{
  std::nth_element(values.begin(), values.begin() + nth, values.end());
  return values[nth];
}

/// s_ij: the distance deviation (DistanceDeviation) between samples i and j (symmetric, 0 on the
/// diagonal); `sigma` is its mean over the pairs (1 when that is not positive).
Eigen::MatrixXd SampleSpread(
  const PoseList& frames, const std::vector<int>& samples, int threads, double& sigma)
{
  const int m = static_cast<int>(samples.size());
  Eigen::MatrixXd spread = Eigen::MatrixXd::Zero(m, m);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4)
  for (int i = 0; i < m; ++i)
  {
    for (int j = i + 1; j < m; ++j)
    {
      spread(i, j) = DistanceDeviation(frames, samples[i], samples[j]);
    }
  }
  sigma = 0.0;
  for (int i = 0; i < m; ++i)
  {
    for (int j = i + 1; j < m; ++j)
    {
      spread(j, i) = spread(i, j);
      sigma += spread(i, j);
    }
  }
  sigma = m > 1 ? sigma / (0.5 * m * (m - 1.0)) : 1.0;
  if (!(sigma > 0.0))
  {
    sigma = 1.0;
  }
  return spread;
}

/// The affinity of the samples by their distance variation `spread` (SampleSpread).
Eigen::MatrixXd DistanceVariationAffinity(const Eigen::MatrixXd& spread, double sigma)
{
  const int m = static_cast<int>(spread.rows());
  // Self-tuning local scales: the distance variation to the 7th nearest sample, floored at
  // 1e-3 sigma (samples on one rigid part have variation 0).
  const int neighbour = std::min(7, m - 1);
  Eigen::VectorXd scale(m);
  for (int i = 0; i < m; ++i)
  {
    const double* row = spread.row(i).data();
    scale[i] = std::max(NthSmallest(std::vector<double>(row, row + m), neighbour), 1e-3 * sigma);
  }
  Eigen::MatrixXd affinity(m, m);
  for (int i = 0; i < m; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      affinity(i, j) =
        i == j ? 0.0 : std::exp(-spread(i, j) * spread(i, j) / (scale[i] * scale[j]));
    }
  }
  return affinity;
}

/// The affinity of the samples by their squared trajectory distances, with self-tuning scales
/// (the distance to the 7th nearest sample).
Eigen::MatrixXd TrajectoryDistanceAffinity(const PoseList& frames, const std::vector<int>& samples)
{
  const int m = static_cast<int>(samples.size());
  const int k = static_cast<int>(frames.size());
  Eigen::MatrixXd distance2(m, m);
  for (int i = 0; i < m; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      double d2 = 0.0;
      for (int f = 0; f < k; ++f)
      {
        d2 += (frames[f].row(samples[i]) - frames[f].row(samples[j])).squaredNorm();
      }
      distance2(i, j) = d2;
    }
  }
  const int neighbour = std::min(7, m - 1);
  Eigen::VectorXd scale(m);
  for (int i = 0; i < m; ++i)
  {
    std::vector<double> row(m);
    for (int j = 0; j < m; ++j)
    {
      row[j] = distance2(i, j);
    }
    scale[i] = std::sqrt(NthSmallest(std::move(row), neighbour));
  }
  Eigen::MatrixXd affinity(m, m);
  for (int i = 0; i < m; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const double denominator = scale[i] * scale[j];
      affinity(i, j) = i == j ? 0.0
                              : (denominator > 0.0 ? std::exp(-distance2(i, j) / denominator)
                                                   : (distance2(i, j) > 0.0 ? 0.0 : 1.0));
    }
  }
  return affinity;
}

/// The `target` leading eigenvectors (largest eigenvalues) of the normalised affinity
/// D^-1/2 W D^-1/2, one row per sample, rows normalised.
Status SpectralEmbedding(const Eigen::MatrixXd& affinity, int target, Eigen::MatrixXd& embedding)
{
  const int m = static_cast<int>(affinity.rows());
  Eigen::VectorXd degree = affinity.rowwise().sum();
  for (int i = 0; i < m; ++i)
  {
    degree[i] = degree[i] > 0.0 ? 1.0 / std::sqrt(degree[i]) : 0.0;
  }
  const Eigen::MatrixXd normalised = degree.asDiagonal() * affinity * degree.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(normalised);
  if (eig.info() != Eigen::Success)
  {
    return Status::Error("the spectral embedding's eigen-decomposition failed");
  }
  // The last columns: the eigenvalues are ascending.
  embedding = eig.eigenvectors().rightCols(target);
  for (int i = 0; i < m; ++i)
  {
    const double norm = embedding.row(i).norm();
    if (norm > 0.0)
    {
      embedding.row(i) /= norm;
    }
  }
  return Status::Ok();
}

/// The best (least inertia) of 10 k-means++ clusterings of the embedded samples.
Status ClusterEmbedding(const Eigen::MatrixXd& embedding, const GlobalSegmentationOptions& options,
  int threads, Labels& sampleLabels)
{
  double best = std::numeric_limits<double>::infinity();
  for (int restart = 0; restart < 10; ++restart)
  {
    Labels candidate;
    double inertia = 0.0;
    Status status = KMeansClustering(embedding, options.NumberOfSegments,
      DerivedSeed(options.Seed, restart + 1000), options.MaxIterations, true, threads, candidate,
      &inertia);
    if (!status)
    {
      return status;
    }
    if (inertia < best)
    {
      best = inertia;
      sampleLabels = candidate;
    }
  }
  return Status::Ok();
}

/// Every vertex: the cluster whose samples' distances to it vary least over the frames (mean
/// standard deviation over the cluster's samples).
void AssignByDistanceVariation(const PoseList& frames, const std::vector<int>& samples,
  const Labels& sampleLabels, int target, int threads, Labels& segments)
{
  const int n = static_cast<int>(segments.size());
  const int m = static_cast<int>(samples.size());
  std::vector<int> clusterSize(target, 0);
  for (int i = 0; i < m; ++i)
  {
    ++clusterSize[sampleLabels[i]];
  }
#pragma omp parallel for num_threads(threads) schedule(dynamic, 64)
  for (int v = 0; v < n; ++v)
  {
    std::vector<double> total(target, 0.0);
    for (int i = 0; i < m; ++i)
    {
      total[sampleLabels[i]] += DistanceDeviation(frames, v, samples[i]);
    }
    int best = 0;
    double bestValue = std::numeric_limits<double>::infinity();
    for (int c = 0; c < target; ++c)
    {
      if (clusterSize[c] > 0 && total[c] / clusterSize[c] < bestValue)
      {
        bestValue = total[c] / clusterSize[c];
        best = c;
      }
    }
    segments[v] = best;
  }
}

/// Every vertex: the cluster of its nearest sample in trajectory space.
void AssignByNearestSample(const Points& rest, const PoseList& frames,
  const std::vector<int>& samples, const Labels& sampleLabels, int threads, Labels& segments)
{
  const int n = static_cast<int>(segments.size());
  const int m = static_cast<int>(samples.size());
  const Eigen::MatrixXd x = TrajectoryFeatures(rest, frames, false, threads);
  const Eigen::VectorXd xNorm = x.rowwise().squaredNorm();
  Eigen::MatrixXd centres(m, x.cols());
  for (int i = 0; i < m; ++i)
  {
    centres.row(i) = x.row(samples[i]);
  }
  Eigen::MatrixXd d;
  SquaredDistances(x, xNorm, centres, threads, d);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int v = 0; v < n; ++v)
  {
    Eigen::Index j;
    d.row(v).minCoeff(&j);
    segments[v] = sampleLabels[j];
  }
}

/// Nearest-sample assignment and the [DATTS08]-style spectral clustering of the samples.
Status SpectralSegmentation(const Points& rest, const PoseList& frames,
  const GlobalSegmentationOptions& options, int threads, Labels& segments)
{
  const int n = static_cast<int>(rest.rows());
  const int target = options.NumberOfSegments;
  int sampleCount = static_cast<int>(std::ceil(options.SampleFraction * n));
  sampleCount = std::min(n, std::max(sampleCount, 2 * target));
  std::mt19937 rng(options.Seed);
  std::vector<int> samples = DrawDistinct(n, sampleCount, rng);
  std::sort(samples.begin(), samples.end());

  double sigma = 0.0;
  const Eigen::MatrixXd spread = SampleSpread(frames, samples, threads, sigma);
  const bool byVariation = options.Affinity == SpectralAffinity::DistanceVariation;
  const Eigen::MatrixXd affinity = byVariation ? DistanceVariationAffinity(spread, sigma)
                                               : TrajectoryDistanceAffinity(frames, samples);
  Eigen::MatrixXd embedding;
  Status status = SpectralEmbedding(affinity, target, embedding);
  if (!status)
  {
    return status;
  }
  Labels sampleLabels;
  status = ClusterEmbedding(embedding, options, threads, sampleLabels);
  if (!status)
  {
    return status;
  }
  segments.resize(n);
  if (byVariation)
  {
    AssignByDistanceVariation(frames, samples, sampleLabels, target, threads, segments);
  }
  else
  {
    AssignByNearestSample(rest, frames, samples, sampleLabels, threads, segments);
  }
  for (int i = 0; i < sampleCount; ++i)
  {
    segments[samples[i]] = sampleLabels[i];
  }
  CompactLabels(segments);
  return Status::Ok();
}
} // namespace

// ---------------------------------------------------------------------------------------------
Status KMeansClustering(const Eigen::MatrixXd& features, int numberOfClusters, std::uint32_t seed,
  int maxIterations, bool plusPlus, int numberOfThreads, Labels& labels, double* inertia,
  int* iterations)
{
  const int n = static_cast<int>(features.rows());
  const int k = numberOfClusters;
  if (k < 1 || k > n)
  {
    return Status::Error("the number of clusters must be in [1, " + std::to_string(n) +
      "], got " + std::to_string(k));
  }
  if (maxIterations < 1)
  {
    return Status::Error("the number of iterations must be at least 1");
  }
  const int threads = ResolveThreadCount(numberOfThreads);
  std::mt19937 rng(seed);
  Eigen::MatrixXd centres(k, features.cols());
  if (!plusPlus)
  {
    const std::vector<int> seeds = DrawDistinct(n, k, rng);
    for (int c = 0; c < k; ++c)
    {
      centres.row(c) = features.row(seeds[c]);
    }
  }
  else
  {
    PlusPlusCentres(features, rng, centres);
  }

  LloydIterations lloyd(features, centres, threads, labels);
  int iteration = 0;
  for (; iteration < maxIterations; ++iteration)
  {
    if (!lloyd.Step(iteration == 0))
    {
      break;
    }
  }
  if (inertia)
  {
    *inertia = lloyd.Inertia();
  }
  if (iterations)
  {
    *iterations = std::min(iteration + 1, maxIterations);
  }
  return Status::Ok();
}

Status MakeSegmentsConnected(const Points& rest, const PoseList& frames, const Triangles& triangles,
  int target, int numberOfThreads, Labels& segments)
{
  Status status = CheckInput(rest, frames, triangles);
  if (!status)
  {
    return status;
  }
  const int n = static_cast<int>(rest.rows());
  if (segments.size() != n || (n > 0 && segments.minCoeff() < 0))
  {
    return Status::Error("the segmentation must have one id >= 0 per vertex");
  }
  if (target < 1)
  {
    return Status::Error("the target number of segments must be at least 1");
  }
  (void)numberOfThreads;
  const VertexAdjacency adjacency = BuildVertexAdjacency(n, triangles);
  Labels components;
  const int count0 = ConnectedComponents(
    adjacency, [&](int u, int v) { return segments[u] == segments[v]; }, components);
  int count = count0;
  if (count > target)
  {
    RigidFitStatistics stats = RigidClusterStatistics(rest, frames, count0, components);
    auto neighbours = ClusterNeighbours(adjacency, components, count0);
    std::vector<double> error(count0);
    for (int c = 0; c < count0; ++c)
    {
      error[c] = stats.Residual(c);
    }
    std::vector<int> parent(count0);
    std::iota(parent.begin(), parent.end(), 0);
    using Entry = std::pair<double, int>; // (size, id), smallest first
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    for (int c = 0; c < count0; ++c)
    {
      queue.push({ stats.NumberOfVertices(c), c });
    }
    std::vector<char> alive(count0, 1);
    while (count > target && !queue.empty())
    {
      const Entry top = queue.top();
      queue.pop();
      const int c = top.second;
      if (!alive[c] || top.first != stats.NumberOfVertices(c))
      {
        continue;
      }
      int bestNeighbour = -1;
      double bestCost = std::numeric_limits<double>::infinity();
      for (int b : neighbours[c])
      {
        const double cost = stats.Residual(b, c) - error[b] - error[c];
        if (cost < bestCost)
        {
          bestCost = cost;
          bestNeighbour = b;
        }
      }
      if (bestNeighbour < 0)
      {
        continue; // a separate piece of the mesh: never merged
      }
      const int b = bestNeighbour;
      stats.Merge(b, c);
      error[b] = stats.Residual(b);
      alive[c] = 0;
      parent[c] = b;
      std::vector<int> merged;
      std::set_union(neighbours[b].begin(), neighbours[b].end(), neighbours[c].begin(),
        neighbours[c].end(), std::back_inserter(merged));
      merged.erase(std::remove_if(merged.begin(), merged.end(),
                     [&](int x) { return x == b || x == c; }),
        merged.end());
      neighbours[b] = std::move(merged);
      for (int x : neighbours[c])
      {
        if (x == b)
        {
          continue;
        }
        auto& list = neighbours[x];
        list.erase(std::remove(list.begin(), list.end(), c), list.end());
        auto it = std::lower_bound(list.begin(), list.end(), b);
        if (it == list.end() || *it != b)
        {
          list.insert(it, b);
        }
      }
      std::vector<int>().swap(neighbours[c]);
      queue.push({ stats.NumberOfVertices(b), b });
      --count;
    }
    if (count > target)
    {
      return Status::Error("the mesh has more separate pieces than the target number of "
                           "segments (" +
        std::to_string(target) + "): connected segments cannot reach it");
    }
    for (int v = 0; v < n; ++v)
    {
      int c = components[v];
      while (parent[c] != c)
      {
        c = parent[c];
      }
      components[v] = c;
    }
  }
  segments = components;
  CompactLabels(segments);
  return Status::Ok();
}

int CountDisconnectedSegments(int numberOfVertices, const Triangles& triangles,
  const Labels& segments)
{
  if (segments.size() != numberOfVertices || numberOfVertices == 0)
  {
    return 0;
  }
  const VertexAdjacency adjacency = BuildVertexAdjacency(numberOfVertices, triangles);
  Labels components;
  const int count = ConnectedComponents(
    adjacency, [&](int u, int v) { return segments[u] == segments[v]; }, components);
  // A segment is disconnected when it holds more than one component.
  std::vector<int> firstComponent(segments.maxCoeff() + 1, -1);
  std::vector<char> disconnected(segments.maxCoeff() + 1, 0);
  (void)count;
  for (int v = 0; v < numberOfVertices; ++v)
  {
    int& first = firstComponent[segments[v]];
    if (first < 0)
    {
      first = components[v];
    }
    else if (first != components[v])
    {
      disconnected[segments[v]] = 1;
    }
  }
  return static_cast<int>(std::count(disconnected.begin(), disconnected.end(), 1));
}

Status ComputeGlobalSegmentation(const Points& rest, const PoseList& frames,
  const Triangles& triangles, const GlobalSegmentationOptions& options, Labels& segments)
{
  Status status = CheckInput(rest, frames, triangles);
  if (!status)
  {
    return status;
  }
  const int n = static_cast<int>(rest.rows());
  if (options.NumberOfSegments < 1 || options.NumberOfSegments > n)
  {
    return Status::Error("NumberOfSegments must be in [1, " + std::to_string(n) + "], got " +
      std::to_string(options.NumberOfSegments));
  }
  if (options.MaxIterations < 1)
  {
    return Status::Error("MaxIterations must be at least 1");
  }
  if (options.Restarts < 1)
  {
    return Status::Error("Restarts must be at least 1");
  }
  if (!(options.SampleFraction > 0.0 && options.SampleFraction <= 1.0))
  {
    return Status::Error("SampleFraction must be in (0, 1]");
  }
  if ((options.Method == GlobalSegmentationMethod::BottomUp || options.Connected) &&
    triangles.rows() == 0)
  {
    return Status::Error("BottomUp and the Connected option need the mesh triangles");
  }
  const int threads = ResolveThreadCount(options.NumberOfThreads);
  Labels result;
  switch (options.Method)
  {
    case GlobalSegmentationMethod::KMeans:
    {
      const Eigen::MatrixXd x = TrajectoryFeatures(
        rest, frames, options.Feature == TrajectoryFeature::Displacements, threads);
      double best = std::numeric_limits<double>::infinity();
      for (int run = 0; run < options.Restarts && status; ++run)
      {
        Labels candidate;
        double inertia = 0.0;
        status = KMeansClustering(x, options.NumberOfSegments, DerivedSeed(options.Seed, run),
          options.MaxIterations, options.KMeansPlusPlus, threads, candidate, &inertia);
        if (status && inertia < best)
        {
          best = inertia;
          result = std::move(candidate);
        }
      }
      break;
    }
    case GlobalSegmentationMethod::Spectral:
      status = SpectralSegmentation(rest, frames, options, threads, result);
      break;
    case GlobalSegmentationMethod::BottomUp:
    {
      const VertexAdjacency adjacency = BuildVertexAdjacency(n, triangles);
      status = BottomUpMerging(rest, frames, adjacency, options.NumberOfSegments, threads, result);
      break;
    }
  }
  if (!status)
  {
    return status;
  }
  if (options.Connected)
  {
    status = MakeSegmentsConnected(rest, frames, triangles, options.NumberOfSegments, threads, result);
    if (!status)
    {
      return status;
    }
  }
  segments = std::move(result);
  return Status::Ok();
}
} // namespace animseg
