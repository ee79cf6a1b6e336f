#include "animseg/SkinningError.h"

#include "AnimationChecks.h"
#include "SkinningEvaluation.h"
#include "animseg/AffineFit.h"
#include "animseg/MeshTopology.h"
#include "animseg/Threads.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace animseg
{
namespace
{
using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

/// Fills the error figures of `result` from the #V by k squared reconstruction distances and the
/// per-frame maxima (value, vertex).
void FillErrors(const Eigen::MatrixXd& errorSquared, const std::vector<double>& frameMax,
  const std::vector<int>& frameMaxVertex, const Labels& segments, int numberOfSegments,
  double diagonal, int threads, SkinningErrorResult& result)
{
  const Eigen::Index n = errorSquared.rows();
  const Eigen::Index k = errorSquared.cols();
  result.NumberOfSegments = numberOfSegments;
  result.BoundingBoxDiagonal = diagonal;
  result.FrameERMS.resize(k);
  result.PointERMS.resize(n);
  Eigen::VectorXd frameSum(k);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (Eigen::Index f = 0; f < k; ++f)
  {
    double s = 0.0;
    for (Eigen::Index v = 0; v < n; ++v)
    {
      s += errorSquared(v, f);
    }
    frameSum[f] = s;
    result.FrameERMS[f] = 1000.0 * std::sqrt(s / (3.0 * static_cast<double>(n)));
  }
  // Per vertex, summed frame by frame for blocks of vertices: errorSquared is column-major, and
  // a vertex's k terms one after the other were a cache miss each (same sums, same order).
  constexpr Eigen::Index blockSize = 1024;
  const Eigen::Index numberOfBlocks = (n + blockSize - 1) / blockSize;
  Eigen::VectorXd pointSum = Eigen::VectorXd::Zero(n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (Eigen::Index block = 0; block < numberOfBlocks; ++block)
  {
    const Eigen::Index first = block * blockSize, size = std::min(blockSize, n - first);
    for (Eigen::Index f = 0; f < k; ++f)
    {
      pointSum.segment(first, size) += errorSquared.col(f).segment(first, size);
    }
    result.PointERMS.segment(first, size) =
      1000.0 * (pointSum.segment(first, size) / (3.0 * static_cast<double>(k))).cwiseSqrt();
  }
  double total = 0.0;
  for (Eigen::Index f = 0; f < k; ++f)
  {
    total += frameSum[f];
  }
  result.ERMS = 1000.0 * std::sqrt(total / (3.0 * static_cast<double>(n) * static_cast<double>(k)));
  result.ScaleFreeERMS = diagonal > 0.0 ? result.ERMS * 2.0 / diagonal : 0.0;

  Eigen::VectorXd segmentSum = Eigen::VectorXd::Zero(numberOfSegments);
  result.SegmentSize = Eigen::VectorXi::Zero(numberOfSegments);
  for (Eigen::Index v = 0; v < n; ++v)
  {
    segmentSum[segments[v]] += pointSum[v];
    ++result.SegmentSize[segments[v]];
  }
  result.SegmentERMS.resize(numberOfSegments);
  for (int s = 0; s < numberOfSegments; ++s)
  {
    const int size = result.SegmentSize[s];
    result.SegmentERMS[s] = size > 0
      ? 1000.0 * std::sqrt(segmentSum[s] / (3.0 * size * static_cast<double>(k)))
      : 0.0;
  }
  result.MaxError = 0.0;
  result.MaxErrorVertex = -1;
  result.MaxErrorFrame = -1;
  for (Eigen::Index f = 0; f < k; ++f)
  {
    if (result.MaxErrorFrame < 0 || frameMax[f] > result.MaxError)
    {
      result.MaxError = frameMax[f];
      result.MaxErrorVertex = frameMaxVertex[f];
      result.MaxErrorFrame = static_cast<int>(f);
    }
  }
}

/// Rigid-assignment fit and residuals. Also returns the squared errors (#V by k).
/// Residuals are direct.
Status FitAndEvaluate(const Points& rest, const PoseList& frames, const Labels& segments,
  SkinningFit fit, int threads, SkinningErrorResult& result, Eigen::MatrixXd& errorSquared)
{
  const int n = static_cast<int>(rest.rows());
  const int k = static_cast<int>(frames.size());
  const int numberOfSegments = segments.size() > 0 ? segments.maxCoeff() + 1 : 0;
  Status status = FitSegmentTransforms(rest, frames, segments, fit, threads, result.Transforms);
  if (!status)
  {
    return status;
  }
  errorSquared.resize(n, k);
  std::vector<double> frameMax(k, 0.0);
  std::vector<int> frameMaxVertex(k, -1);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int f = 0; f < k; ++f)
  {
    const Points& a = frames[f];
    double maxValue = -1.0;
    int maxVertex = -1;
    for (int v = 0; v < n; ++v)
    {
      const Transform34& t = result.Transforms[static_cast<size_t>(segments[v]) * k + f];
      const Vector3 e = a.row(v).transpose() - t.leftCols<3>() * rest.row(v).transpose() - t.col(3);
      const double e2 = e.squaredNorm();
      errorSquared(v, f) = e2;
      if (e2 > maxValue)
      {
        maxValue = e2;
        maxVertex = v;
      }
    }
    frameMax[f] = std::sqrt(std::max(maxValue, 0.0));
    frameMaxVertex[f] = maxVertex;
  }
  FillErrors(errorSquared, frameMax, frameMaxVertex, segments, numberOfSegments,
    BoundingBoxDiagonal(rest), threads, result);
  return Status::Ok();
}

/// Scratch buffers of SimplexLeastSquares, kept by one thread from vertex to vertex so that the
/// per-vertex solves allocate only when a system is larger than any before.
struct SimplexWorkspace
{
  std::vector<char> Free;
  std::vector<int> Index;
  std::vector<double> Cholesky; ///< p by p, row-major: the lower factor of G on the free set
  std::vector<double> ForH, ForOnes; ///< p: G^-1 h and G^-1 1 on the free set
  Eigen::VectorXd Solution; ///< p + 1: the free weights, then the multiplier of sum w = 1
  Eigen::VectorXd Gradient;
};

/// Solves G_FF x + nu 1 = h_F, 1^T x = 1 on the free set F = `index` (p entries) into
/// work.Solution = [x; nu]: x = G^-1 h - nu G^-1 1 with nu = (1^T G^-1 h - 1) / (1^T G^-1 1),
/// through a Cholesky factor of G_FF (a fully pivoted LU of the (p + 1)-square system took most
/// of the weight fit). G is regularised: its smallest eigenvalue is at least the ridge,
/// 1e-12 of its largest diagonal entry, a thousand times the rounding of its entries, so every
/// pivot is positive and the factorisation backward stable however alike two bones move.
void SolveEqualityConstrained(const Eigen::MatrixXd& g, const Eigen::VectorXd& h,
  const std::vector<int>& index, SimplexWorkspace& work)
{
  const int p = static_cast<int>(index.size());
  work.Cholesky.resize(static_cast<size_t>(p) * p);
  work.ForH.resize(p);
  work.ForOnes.resize(p);
  double* l = work.Cholesky.data();
  for (int j = 0; j < p; ++j)
  {
    double pivot = g(index[j], index[j]);
    for (int k = 0; k < j; ++k)
    {
      pivot -= l[j * p + k] * l[j * p + k];
    }
    const double root = std::sqrt(std::max(pivot, std::numeric_limits<double>::min()));
    l[j * p + j] = root;
    for (int i = j + 1; i < p; ++i)
    {
      double entry = g(index[i], index[j]);
      for (int k = 0; k < j; ++k)
      {
        entry -= l[i * p + k] * l[j * p + k];
      }
      l[i * p + j] = entry / root;
    }
  }
  // Forward then back substitution, for h and for the ones together.
  double* y = work.ForH.data();
  double* z = work.ForOnes.data();
  for (int i = 0; i < p; ++i)
  {
    double a = h[index[i]], b = 1.0;
    for (int k = 0; k < i; ++k)
    {
      a -= l[i * p + k] * y[k];
      b -= l[i * p + k] * z[k];
    }
    y[i] = a / l[i * p + i];
    z[i] = b / l[i * p + i];
  }
  for (int i = p - 1; i >= 0; --i)
  {
    double a = y[i], b = z[i];
    for (int k = i + 1; k < p; ++k)
    {
      a -= l[k * p + i] * y[k];
      b -= l[k * p + i] * z[k];
    }
    y[i] = a / l[i * p + i];
    z[i] = b / l[i * p + i];
  }
  double sumY = 0.0, sumZ = 0.0;
  for (int i = 0; i < p; ++i)
  {
    sumY += y[i];
    sumZ += z[i];
  }
  const double nu = (sumY - 1.0) / sumZ;
  Eigen::VectorXd& solution = work.Solution;
  solution.resize(p + 1);
  for (int i = 0; i < p; ++i)
  {
    solution[i] = y[i] - nu * z[i];
  }
  solution[p] = nu;
}

/**
 * min 1/2 w^T G w - h^T w  subject to  w >= 0, sum w = 1, over the `allowed` entries (others 0).
 * Primal active-set method started from the vertex e_start of the simplex. `g` is already
 * regularised (positive definite). Writes w (size m).
 */
void SimplexLeastSquares(const Eigen::MatrixXd& g, const Eigen::VectorXd& h,
  const std::vector<char>& allowed, int start, SimplexWorkspace& work, Eigen::VectorXd& w)
{
  const int m = static_cast<int>(h.size());
  w.setZero(m);
  w[start] = 1.0;
  std::vector<char>& free = work.Free;
  free.assign(m, 0);
  free[start] = 1;
  const double scale = std::max({ g.diagonal().cwiseAbs().maxCoeff(), h.cwiseAbs().maxCoeff(),
    std::numeric_limits<double>::min() });
  const double tolerance = 1e-12 * scale;
  for (int iteration = 0; iteration < 10 * m + 20; ++iteration)
  {
    std::vector<int>& index = work.Index;
    index.clear();
    for (int i = 0; i < m; ++i)
    {
      if (free[i])
      {
        index.push_back(i);
      }
    }
    const int p = static_cast<int>(index.size());
    SolveEqualityConstrained(g, h, index, work);
    const Eigen::VectorXd& solution = work.Solution;
    bool feasible = true;
    for (int i = 0; i < p; ++i)
    {
      if (!(solution[i] > 0.0))
      {
        feasible = false;
      }
    }
    if (feasible)
    {
      for (int i = 0; i < p; ++i)
      {
        w[index[i]] = solution[i];
      }
      const double nu = solution[p];
      Eigen::VectorXd& gradient = work.Gradient;
      gradient.noalias() = g * w; // into the kept buffer: `g * w - h` allocated a temporary
      gradient -= h;
      int entering = -1;
      double most = -tolerance;
      for (int j = 0; j < m; ++j)
      {
        if (!free[j] && allowed[j])
        {
          const double lambda = gradient[j] + nu;
          if (lambda < most)
          {
            most = lambda;
            entering = j;
          }
        }
      }
      if (entering < 0)
      {
        break;
      }
      free[entering] = 1;
      continue;
    }
    // Step from w toward the solution until the first weight reaches 0.
    double alpha = 1.0;
    int leaving = -1;
    for (int i = 0; i < p; ++i)
    {
      const double wi = w[index[i]], zi = solution[i];
      if (zi <= 0.0 && wi - zi > 0.0)
      {
        const double step = wi / (wi - zi);
        if (step < alpha)
        {
          alpha = step;
          leaving = index[i];
        }
      }
    }
    for (int i = 0; i < p; ++i)
    {
      w[index[i]] += alpha * (solution[i] - w[index[i]]);
    }
    if (leaving >= 0)
    {
      w[leaving] = 0.0;
      free[leaving] = 0;
    }
    for (int i = 0; i < p; ++i)
    {
      if (free[index[i]] && w[index[i]] <= 0.0)
      {
        w[index[i]] = 0.0;
        free[index[i]] = 0;
      }
    }
    if (std::count(free.begin(), free.end(), 1) == 0)
    {
      // Cannot happen with exact arithmetic; restart from the start vertex.
      w.setZero();
      w[start] = 1.0;
      break;
    }
  }
  w = w.cwiseMax(0.0);
  const double sum = w.sum();
  if (sum > 0.0)
  {
    w /= sum;
  }
  else
  {
    w.setZero();
    w[start] = 1.0;
  }
}

/// The candidate bones of a vertex depend only on its segment s: s and the segments adjacent to
/// it on the mesh (sharing an edge), sorted. One list per segment id (max id + 1).
std::vector<std::vector<int>> SegmentCandidates(const Labels& segments, const Triangles& triangles)
{
  const int numberOfSegments = segments.size() > 0 ? segments.maxCoeff() + 1 : 0;
  std::vector<std::vector<int>> candidates(numberOfSegments);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = segments[triangles(t, c)], b = segments[triangles(t, (c + 1) % 3)];
      if (a != b)
      {
        candidates[a].push_back(b);
        candidates[b].push_back(a);
      }
    }
  }
  for (int s = 0; s < numberOfSegments; ++s)
  {
    std::vector<int>& list = candidates[s];
    list.push_back(s);
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return candidates;
}

/// Columns 0..count-1 of `targets` (3k rows): the positions over the frames of the vertices
/// vertexOf(0..count-1), gathered frame by frame (one vertex's k positions lie in k different
/// frames, which a vertex-by-vertex read would fetch cache line by cache line).
template <class VertexOf>
void GatherTargets(const PoseList& frames, int count, VertexOf&& vertexOf, Eigen::MatrixXd& targets)
{
  for (size_t f = 0; f < frames.size(); ++f)
  {
    for (int i = 0; i < count; ++i)
    {
      targets.block<3, 1>(3 * static_cast<Eigen::Index>(f), i) =
        frames[f].row(vertexOf(i)).transpose();
    }
  }
}

/// The weights of one vertex from its normal equations over its candidate bones (see
/// FitSkinningWeights): g = P^T P and h = P^T a, P the candidates' predictions over the frames
/// (3k by m), a the vertex's positions. Keeps its buffers from vertex to vertex.
class VertexWeightSolver
{
public:
  /// Writes row v of `fitted`. `candidates` sorted, `own` among them, m = #candidates >= 2.
  void Solve(int v, const std::vector<int>& candidates, int own, const Eigen::MatrixXd& g,
    const Eigen::VectorXd& h, int maxInfluences, const SkinningWeights* previous,
    SkinningWeights& fitted)
  {
    const int m = static_cast<int>(candidates.size());
    const int ownIndex = static_cast<int>(
      std::lower_bound(candidates.begin(), candidates.end(), own) - candidates.begin());
    Eigen::VectorXd& w = this->W;
    this->GRegular = g;
    const double ridge = 1e-12 * std::max(g.diagonal().maxCoeff(), 1e-300);
    this->GRegular.diagonal().array() += ridge;

    std::vector<char>& allowed = this->Allowed;
    allowed.assign(m, 1);
    SimplexLeastSquares(this->GRegular, h, allowed, ownIndex, this->Work, w);
    std::vector<int>& order = this->Order;
    order.resize(m);
    std::iota(order.begin(), order.end(), 0);
    auto byWeight = [&](int x, int y) { return w[x] > w[y] || (w[x] == w[y] && x < y); };
    if ((w.array() > 0.0).count() > maxInfluences)
    {
      std::sort(order.begin(), order.end(), byWeight);
      std::fill(allowed.begin(), allowed.end(), 0);
      for (int i = 0; i < maxInfluences; ++i)
      {
        allowed[order[i]] = 1;
      }
      const int start = allowed[ownIndex] ? ownIndex : order[0];
      SimplexLeastSquares(this->GRegular, h, allowed, start, this->Work, w);
    }
    // Never worse than the vertex's own bone alone, nor than the previous weights.
    // The products g w into a kept buffer: inside dot() they allocated a temporary each time.
    Eigen::VectorXd& gw = this->GW;
    gw.noalias() = g * w;
    double blended = w.dot(gw) - 2.0 * h.dot(w);
    const double single = g(ownIndex, ownIndex) - 2.0 * h[ownIndex];
    if (!(blended <= single))
    {
      w.setZero();
      w[ownIndex] = 1.0;
      blended = single;
    }
    if (previous)
    {
      Eigen::VectorXd& old = this->Old;
      old.setZero(m);
      bool representable = true;
      for (int i = 0; i < previous->Bones.cols() && previous->Bones(v, i) >= 0; ++i)
      {
        const auto it =
          std::lower_bound(candidates.begin(), candidates.end(), previous->Bones(v, i));
        if (it == candidates.end() || *it != previous->Bones(v, i))
        {
          representable = false;
          break;
        }
        old[it - candidates.begin()] = previous->Weights(v, i);
      }
      if (representable)
      {
        gw.noalias() = g * old;
        if (old.dot(gw) - 2.0 * h.dot(old) < blended)
        {
          w = old;
        }
      }
    }
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), byWeight);
    for (int i = 0; i < maxInfluences && i < m && w[order[i]] > 0.0; ++i)
    {
      fitted.Bones(v, i) = candidates[order[i]];
      fitted.Weights(v, i) = w[order[i]];
    }
  }

private:
  Eigen::MatrixXd GRegular;
  Eigen::VectorXd W, Old, GW;
  std::vector<char> Allowed;
  std::vector<int> Order;
  SimplexWorkspace Work;
};
} // namespace

// The per-segment sufficient statistics and the affine solve are AffineFitStatistics'
// (AffineFit.h); the Kabsch solve uses its centred cross-covariance.
Status FitSegmentTransforms(const Points& rest, const PoseList& frames, const Labels& segments,
  SkinningFit fit, int threads, std::vector<Transform34>& transforms)
{
  const int k = static_cast<int>(frames.size());
  const int numberOfSegments = segments.size() > 0 ? segments.maxCoeff() + 1 : 0;
  std::vector<AffineFitStatistics> statistics;
  Status status = AffineFitStatistics::ComputeSegments(
    rest, frames, segments, numberOfSegments, statistics, threads);
  if (!status)
  {
    return status;
  }
  transforms.assign(static_cast<size_t>(numberOfSegments) * k, Transform34::Zero());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int s = 0; s < numberOfSegments; ++s)
  {
    const AffineFitStatistics& stats = statistics[s];
    AffineTransforms fitted;
    stats.Solve(fitted); // identity for an empty id
    if (fit == SkinningFit::Rigid && !stats.IsEmpty())
    {
      const double w = stats.Weight();
      const Eigen::Matrix4d moment = stats.HomogeneousMoment();
      const Vector3 meanX = moment.topRightCorner<3, 1>() / w;
      for (int f = 0; f < k; ++f)
      {
        const Eigen::Matrix<double, 4, 3> cross = stats.CrossMoment(f);
        const Vector3 meanY = cross.row(3).transpose() / w;
        // X = sum (y - mean y)(x - mean x)^T
        const Matrix3 x = cross.topRows<3>().transpose() - w * meanY * meanX.transpose();
        const Matrix3 r = KabschRotation(x);
        fitted[f].leftCols<3>() = r;
        fitted[f].col(3) = meanY - r * meanX;
      }
    }
    std::copy(
      fitted.begin(), fitted.end(), transforms.begin() + static_cast<std::ptrdiff_t>(s) * k);
  }
  return Status::Ok();
}

// ---------------------------------------------------------------------------------------------
// X = U S V^T: R = U diag(1, 1, det(U V^T)) V^T.
Eigen::Matrix3d KabschRotation(const Eigen::Matrix3d& x)
{
  Eigen::JacobiSVD<Matrix3> svd(x, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3 d = Matrix3::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0)
  {
    d(2, 2) = -1.0;
  }
  return svd.matrixU() * d * svd.matrixV().transpose();
}

double BoundingBoxDiagonal(const Points& rest)
{
  if (rest.rows() == 0)
  {
    return 0.0;
  }
  return (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm();
}

Status ValidateSkinningInput(const Points& rest, const PoseList& frames, const Labels& segments)
{
  if (rest.rows() == 0)
  {
    return Status::Error("the rest pose has no vertices");
  }
  if (frames.empty())
  {
    return Status::Error("the animation has no frames");
  }
  if (Status status = CheckFrames(rest, frames); !status)
  {
    return status;
  }
  if (!rest.allFinite())
  {
    return Status::Error("the rest pose has NaN or infinite coordinates");
  }
  if (segments.size() != rest.rows())
  {
    return Status::Error("the segmentation has " + std::to_string(segments.size()) +
      " labels for " + std::to_string(rest.rows()) + " vertices");
  }
  for (Eigen::Index v = 0; v < segments.size(); ++v)
  {
    if (segments[v] < 0)
    {
      return Status::Error("the segment id of vertex " + std::to_string(v) + " is negative (" +
        std::to_string(segments[v]) + ")");
    }
  }
  return Status::Ok();
}

Status ComputeSkinningError(const Points& rest, const PoseList& frames, const Labels& segments,
  const SkinningErrorOptions& options, SkinningErrorResult& result)
{
  Status status = ValidateSkinningInput(rest, frames, segments);
  if (!status)
  {
    return status;
  }
  const int threads = ResolveThreadCount(options.NumberOfThreads);
  Eigen::MatrixXd errorSquared;
  return FitAndEvaluate(rest, frames, segments, options.Fit, threads, result, errorSquared);
}

Status ComputeSmoothSkinningError(const Points& rest, const PoseList& frames,
  const Labels& segments, const Triangles& triangles, const SmoothSkinningOptions& options,
  SkinningErrorResult& result, SkinningWeights& weights)
{
  Status status = ValidateSkinningInput(rest, frames, segments);
  if (!status)
  {
    return status;
  }
  if (options.MaxInfluences < 1 || options.MaxInfluences > 16)
  {
    return Status::Error("MaxInfluences must be in 1..16, got " +
      std::to_string(options.MaxInfluences));
  }
  const int n = static_cast<int>(rest.rows());
  const Status indices = CheckTriangleIndices(triangles, n);
  if (!indices)
  {
    return indices;
  }
  const int threads = ResolveThreadCount(options.NumberOfThreads);
  SkinningErrorResult rigid;
  Eigen::MatrixXd errorSquared;
  status = FitAndEvaluate(rest, frames, segments, options.Fit, threads, rigid, errorSquared);
  if (!status)
  {
    return status;
  }
  FitSkinningWeights(rest, frames, segments, triangles, rigid.Transforms, options.MaxInfluences,
    nullptr, threads, weights);
  status =
    EvaluateLinearBlendSkinning(rest, frames, segments, rigid.Transforms, weights, threads, result);
  result.Transforms = std::move(rigid.Transforms);
  return status;
}

void FitSkinningWeights(const Points& rest, const PoseList& frames, const Labels& segments,
  const Triangles& triangles, const std::vector<Transform34>& bones, int maxInfluences,
  const SkinningWeights* previous, int numberOfThreads, SkinningWeights& weights)
{
  const int threads = ResolveThreadCount(numberOfThreads);
  const int n = static_cast<int>(rest.rows());
  const int k = static_cast<int>(frames.size());
  const std::vector<std::vector<int>> candidatesOf = SegmentCandidates(segments, triangles);

  SkinningWeights fitted;
  fitted.Bones.setConstant(n, maxInfluences, -1);
  fitted.Weights.setZero(n, maxInfluences);

  // Vertices are solved in blocks whose frame positions are first gathered (GatherTargets).
  constexpr int blockSize = 256;
  const int numberOfBlocks = (n + blockSize - 1) / blockSize;
#pragma omp parallel num_threads(threads)
  {
    // Per-thread buffers, reused from vertex to vertex (resized only when m changes).
    Eigen::MatrixXd p, g;
    Eigen::MatrixXd blockTargets(3 * k, blockSize); // column: a vertex's positions, frame by frame
    Eigen::VectorXd target(3 * k), h;
    VertexWeightSolver solver;
#pragma omp for schedule(dynamic, 1)
    for (int block = 0; block < numberOfBlocks; ++block)
    {
      const int first = block * blockSize, last = std::min(first + blockSize, n);
      GatherTargets(frames, last - first, [first](int i) { return first + i; }, blockTargets);
      for (int v = first; v < last; ++v)
      {
        const int own = segments[v];
        const std::vector<int>& candidates = candidatesOf[own];
        const int m = static_cast<int>(candidates.size());
        if (m == 1)
        {
          fitted.Bones(v, 0) = own;
          fitted.Weights(v, 0) = 1.0;
          continue;
        }
        // Predictions of every candidate bone over all frames: 3k by m.
        const Eigen::Vector4d r(rest(v, 0), rest(v, 1), rest(v, 2), 1.0);
        target = blockTargets.col(v - first);
        p.resize(3 * k, m);
        for (int f = 0; f < k; ++f)
        {
          for (int b = 0; b < m; ++b)
          {
            p.block<3, 1>(3 * f, b) = bones[static_cast<size_t>(candidates[b]) * k + f] * r;
          }
        }
        g.noalias() = p.transpose() * p;
        h.noalias() = p.transpose() * target;
        solver.Solve(v, candidates, own, g, h, maxInfluences, previous, fitted);
      }
    }
  }
  weights = std::move(fitted);
}

void PrepareMomentWeightFit(const PoseList& frames, const Labels& segments,
  const Triangles& triangles, int threads, MomentWeightFitLayout& layout)
{
  const int n = static_cast<int>(segments.size());
  const int k = static_cast<int>(frames.size());
  layout.NumberOfFrames = k;
  layout.Candidates = SegmentCandidates(segments, triangles);

  // Blocks of up to blockSize vertices of one segment, in vertex order within the segment (the
  // order of a stable sort by segment, by counting).
  constexpr int blockSize = 128;
  const int numberOfSegments = static_cast<int>(layout.Candidates.size());
  std::vector<int> next(static_cast<size_t>(numberOfSegments) + 1, 0);
  for (int v = 0; v < n; ++v)
  {
    ++next[segments[v] + 1];
  }
  std::partial_sum(next.begin(), next.end(), next.begin());
  std::vector<int>& order = layout.Order;
  order.resize(n);
  for (int v = 0; v < n; ++v)
  {
    order[next[segments[v]]++] = v;
  }
  std::vector<int>& blockStart = layout.BlockStart;
  blockStart.clear();
  for (int i = 0; i < n; ++i)
  {
    if (i == 0 || segments[order[i]] != segments[order[i - 1]] ||
      i - blockStart.back() == blockSize)
    {
      blockStart.push_back(i);
    }
  }
  blockStart.push_back(n);
  const int numberOfBlocks = static_cast<int>(blockStart.size()) - 1;
  layout.Targets.assign(numberOfBlocks, Eigen::MatrixXd());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int block = 0; block < numberOfBlocks; ++block)
  {
    const int first = blockStart[block], last = blockStart[block + 1];
    if (layout.Candidates[segments[order[first]]].size() > 1)
    {
      layout.Targets[block].resize(3 * k, last - first);
      GatherTargets(
        frames, last - first, [&](int i) { return order[first + i]; }, layout.Targets[block]);
    }
  }
}

void FitSkinningWeightsByMoments(const Points& rest, const Labels& segments,
  const MomentWeightFitLayout& layout, const std::vector<Transform34>& bones, int maxInfluences,
  const SkinningWeights* previous, int threads, SkinningWeights& weights)
{
  const int n = static_cast<int>(rest.rows());
  const int k = layout.NumberOfFrames;
  const std::vector<std::vector<int>>& candidatesOf = layout.Candidates;
  const int numberOfSegments = static_cast<int>(candidatesOf.size());

  // Per segment: its candidates' transforms stacked over the frames (3k by 4m, bone c's columns
  // 4c..4c+3) and the frame moments M_cd = sum_f T_cf^T T_df (4 by 4, c <= d, row-major pairs).
  std::vector<Eigen::MatrixXd> stacked(numberOfSegments);
  std::vector<std::vector<Eigen::Matrix4d>> moments(numberOfSegments);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int s = 0; s < numberOfSegments; ++s)
  {
    const std::vector<int>& candidates = candidatesOf[s];
    const int m = static_cast<int>(candidates.size());
    stacked[s].resize(3 * k, 4 * m);
    for (int c = 0; c < m; ++c)
    {
      for (int f = 0; f < k; ++f)
      {
        stacked[s].block<3, 4>(3 * f, 4 * c) = bones[static_cast<size_t>(candidates[c]) * k + f];
      }
    }
    moments[s].resize(static_cast<size_t>(m) * m);
    for (int c = 0; c < m; ++c)
    {
      for (int d = c; d < m; ++d)
      {
        moments[s][static_cast<size_t>(c) * m + d].noalias() =
          stacked[s].middleCols<4>(4 * c).transpose().lazyProduct(
            stacked[s].middleCols<4>(4 * d));
      }
    }
  }

  const std::vector<int>& order = layout.Order;
  const std::vector<int>& blockStart = layout.BlockStart;
  const int numberOfBlocks = static_cast<int>(blockStart.size()) - 1;
  SkinningWeights fitted;
  fitted.Bones.setConstant(n, maxInfluences, -1);
  fitted.Weights.setZero(n, maxInfluences);
#pragma omp parallel num_threads(threads)
  {
    Eigen::MatrixXd projected, g;
    Eigen::VectorXd h;
    VertexWeightSolver solver;
#pragma omp for schedule(dynamic, 1)
    for (int block = 0; block < numberOfBlocks; ++block)
    {
      const int first = blockStart[block], last = blockStart[block + 1];
      const int own = segments[order[first]];
      const std::vector<int>& candidates = candidatesOf[own];
      const int m = static_cast<int>(candidates.size());
      if (m == 1)
      {
        for (int i = first; i < last; ++i)
        {
          fitted.Bones(order[i], 0) = own;
          fitted.Weights(order[i], 0) = 1.0;
        }
        continue;
      }
      // Column i - first: sum_f T_cf^T a_vf for every candidate c (4m), one product per block.
      // Coefficient-wise (lazyProduct): Eigen's blocked product would start its own threads here.
      projected.noalias() = stacked[own].transpose().lazyProduct(layout.Targets[block]);
      g.resize(m, m);
      h.resize(m);
      for (int i = first; i < last; ++i)
      {
        const int v = order[i];
        const Eigen::Vector4d r(rest(v, 0), rest(v, 1), rest(v, 2), 1.0);
        for (int c = 0; c < m; ++c)
        {
          h[c] = r.dot(projected.col(i - first).segment<4>(4 * c));
          for (int d = c; d < m; ++d)
          {
            g(c, d) = g(d, c) = r.dot(moments[own][static_cast<size_t>(c) * m + d] * r);
          }
        }
        solver.Solve(v, candidates, own, g, h, maxInfluences, previous, fitted);
      }
    }
  }
  weights = std::move(fitted);
}

Status EvaluateLinearBlendSkinning(const Points& rest, const PoseList& frames,
  const Labels& segments, const std::vector<Transform34>& bones, const SkinningWeights& weights,
  int numberOfThreads, SkinningErrorResult& result)
{
  Status status = ValidateSkinningInput(rest, frames, segments);
  if (!status)
  {
    return status;
  }
  const int n = static_cast<int>(rest.rows());
  const int k = static_cast<int>(frames.size());
  if (bones.size() % static_cast<size_t>(k) != 0)
  {
    return Status::Error("the bones hold " + std::to_string(bones.size()) +
      " transforms, not a multiple of the " + std::to_string(k) + " frames");
  }
  const int numberOfBones = static_cast<int>(bones.size() / static_cast<size_t>(k));
  if (weights.Bones.rows() != n || weights.Weights.rows() != n ||
    weights.Bones.cols() != weights.Weights.cols())
  {
    return Status::Error("the skinning weights do not have one row per vertex");
  }
  if (weights.Bones.size() > 0 && weights.Bones.maxCoeff() >= numberOfBones)
  {
    return Status::Error("a skinning weight names bone " + std::to_string(weights.Bones.maxCoeff()) +
      " but there are " + std::to_string(numberOfBones) + " bones");
  }
  EvaluateCheckedLinearBlendSkinning(
    rest, frames, segments, bones, weights, ResolveThreadCount(numberOfThreads), result);
  return Status::Ok();
}

void EvaluateCheckedLinearBlendSkinning(const Points& rest, const PoseList& frames,
  const Labels& segments, const std::vector<Transform34>& bones, const SkinningWeights& weights,
  int threads, SkinningErrorResult& result)
{
  const int n = static_cast<int>(rest.rows());
  const int k = static_cast<int>(frames.size());
  const int influences = static_cast<int>(weights.Bones.cols());
  // Blocks of vertices, each over all the frames: a block's rest positions and weights stay in
  // cache from frame to frame, where a frame-by-frame pass re-read them from memory every frame.
  // A frame's maximum is the first of its largest errors, over the blocks in vertex order, so it
  // does not depend on the number of threads.
  constexpr int blockSize = 512;
  const int numberOfBlocks = (n + blockSize - 1) / blockSize;
  Eigen::MatrixXd errorSquared(n, k);
  std::vector<double> blockMax(static_cast<size_t>(numberOfBlocks) * k);
  std::vector<int> blockMaxVertex(static_cast<size_t>(numberOfBlocks) * k);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int block = 0; block < numberOfBlocks; ++block)
  {
    const int first = block * blockSize, last = std::min(first + blockSize, n);
    for (int f = 0; f < k; ++f)
    {
      double maxValue = -1.0;
      int maxVertex = -1;
      const Points& frame = frames[f];
      for (int v = first; v < last; ++v)
      {
        // Plain arithmetic on the transforms' entries (column-major 3 by 4): the expression
        // templates of the weighted 3x4 products cost twice as much at these sizes.
        const double x = rest(v, 0), y = rest(v, 1), z = rest(v, 2);
        double r0 = 0.0, r1 = 0.0, r2 = 0.0;
        for (int i = 0; i < influences && weights.Bones(v, i) >= 0; ++i)
        {
          const double* t = bones[static_cast<size_t>(weights.Bones(v, i)) * k + f].data();
          const double w = weights.Weights(v, i);
          r0 += w * (t[0] * x + t[3] * y + t[6] * z + t[9]);
          r1 += w * (t[1] * x + t[4] * y + t[7] * z + t[10]);
          r2 += w * (t[2] * x + t[5] * y + t[8] * z + t[11]);
        }
        const double d0 = frame(v, 0) - r0, d1 = frame(v, 1) - r1, d2 = frame(v, 2) - r2;
        const double e2 = d0 * d0 + d1 * d1 + d2 * d2;
        errorSquared(v, f) = e2;
        if (e2 > maxValue)
        {
          maxValue = e2;
          maxVertex = v;
        }
      }
      blockMax[static_cast<size_t>(block) * k + f] = maxValue;
      blockMaxVertex[static_cast<size_t>(block) * k + f] = maxVertex;
    }
  }
  std::vector<double> frameMax(k, 0.0);
  std::vector<int> frameMaxVertex(k, -1);
  for (int f = 0; f < k; ++f)
  {
    double maxValue = -1.0;
    int maxVertex = -1;
    for (int block = 0; block < numberOfBlocks; ++block)
    {
      if (blockMax[static_cast<size_t>(block) * k + f] > maxValue)
      {
        maxValue = blockMax[static_cast<size_t>(block) * k + f];
        maxVertex = blockMaxVertex[static_cast<size_t>(block) * k + f];
      }
    }
    frameMax[f] = std::sqrt(std::max(maxValue, 0.0));
    frameMaxVertex[f] = maxVertex;
  }
  FillErrors(errorSquared, frameMax, frameMaxVertex, segments, segments.maxCoeff() + 1,
    BoundingBoxDiagonal(rest), threads, result);
}
} // namespace animseg
