#include "animseg/AffineFit.h"

#include "animseg/Threads.h"
#include "animseg/Trajectories.h"

#include "RotationTrace.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>
#include <string>

namespace animseg
{
namespace
{
/// Rows of P = Λ^{-1/2} Uᵀ for the kept eigenpairs of a symmetric positive semi-definite 3x3
/// matrix, so that Sxyᵀ Sxx⁺ Sxy = (P Sxy)ᵀ (P Sxy) and Sxx⁺ = Pᵀ P. Returns the rank.
int PseudoInverseFactor(const Eigen::Matrix3d& sxx, Eigen::Matrix3d& factor)
{
  factor.setZero();
  const double scale = sxx.diagonal().maxCoeff();
  if (!(scale > 0.0))
  {
    return 0;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(sxx);
  const Eigen::Vector3d& values = solver.eigenvalues(); // ascending
  const double threshold = AffineFitStatistics::RelativeRankTolerance() * values[2];
  int rank = 0;
  for (int i = 0; i < 3; ++i)
  {
    if (values[i] > threshold && values[i] > 0.0)
    {
      factor.row(i) = solver.eigenvectors().col(i).transpose() / std::sqrt(values[i]);
      ++rank;
    }
  }
  return rank;
}

/// Σ over frames f = 0..frames−1, in order, of the rigid residual
/// max(0, syy + restSpread − 2 max_R trace(Rᵀ Sxy)) of the centred moments that
/// `moments(f, Sxy)` writes (returning syy): the traces in batches (MaxRotationTraces).
template <class Moments>
double SumOfRigidResiduals(int frames, double restSpread, Moments&& moments)
{
  constexpr int capacity = RotationTraceBatch::Capacity;
  RotationTraceBatch batch;
  double syy[capacity];
  double total = 0.0;
  for (int first = 0; first < frames; first += capacity)
  {
    const int count = std::min(capacity, frames - first);
    for (int i = 0; i < count; ++i)
    {
      Eigen::Matrix3d sxy;
      syy[i] = moments(first + i, sxy);
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          batch.H[3 * r + c][i] = sxy(r, c);
        }
      }
    }
    MaxRotationTraces(batch, count);
    for (int i = 0; i < count; ++i)
    {
      total += std::max(0.0, syy[i] + restSpread - 2.0 * batch.Trace[i]);
    }
  }
  return total;
}
} // namespace

/// Internal access for the bulk builder.
struct AffineFitAccess
{
  static double& W(AffineFitStatistics& s) { return s.W; }
  static Eigen::Vector3d& MeanX(AffineFitStatistics& s) { return s.MeanX; }
  static Eigen::Matrix3d& Sxx(AffineFitStatistics& s) { return s.Sxx; }
  static std::vector<double>& Data(AffineFitStatistics& s) { return s.Data; }

  /// The pairwise merge (Chan et al.) of two non-empty sets: c = W_a W_b / (W_a + W_b) and
  /// dx = x̄_b − x̄_a.
  static void MergeWeights(
    const AffineFitStatistics& a, const AffineFitStatistics& b, double& c, Eigen::Vector3d& dx)
  {
    c = a.W * b.W / (a.W + b.W);
    dx = b.MeanX - a.MeanX;
  }

  /// Σ over the common frames of term(da, db, dy), in frame order: da and db the frame's entries
  /// of a and b, dy = ȳ_b − ȳ_a.
  template <class Term>
  static double SumOverFrames(
    const AffineFitStatistics& a, const AffineFitStatistics& b, Term&& term)
  {
    double sum = 0.0;
    const int frames = std::min(a.Frames, b.Frames);
    for (int f = 0; f < frames; ++f)
    {
      const double* da = a.Data.data() + AffineFitStatistics::Stride * f;
      const double* db = b.Data.data() + AffineFitStatistics::Stride * f;
      const Eigen::Vector3d dy =
        Eigen::Map<const Eigen::Vector3d>(db) - Eigen::Map<const Eigen::Vector3d>(da);
      sum += term(da, db, dy);
    }
    return sum;
  }
};

AffineFitStatistics::AffineFitStatistics(int numberOfFrames)
  : Frames(std::max(0, numberOfFrames))
  , Data(static_cast<size_t>(Stride) * static_cast<size_t>(std::max(0, numberOfFrames)), 0.0)
{
}

void AffineFitStatistics::Clear()
{
  this->W = 0.0;
  this->MeanX.setZero();
  this->Sxx.setZero();
  std::fill(this->Data.begin(), this->Data.end(), 0.0);
}

namespace
{
/// Vertex `vertex`'s positions in every frame, frame after frame (#frames × 3).
std::vector<double> GatherTrajectory(int vertex, const PoseList& frames)
{
  std::vector<double> positions(3 * frames.size());
  for (size_t f = 0; f < frames.size(); ++f)
  {
    positions[3 * f + 0] = frames[f](vertex, 0);
    positions[3 * f + 1] = frames[f](vertex, 1);
    positions[3 * f + 2] = frames[f](vertex, 2);
  }
  return positions;
}
} // namespace

void AffineFitStatistics::AddVertex(
  int vertex, const Points& rest, const PoseList& frames, double weight)
{
  if (static_cast<int>(frames.size()) >= this->Frames)
  {
    this->AddTrajectory(rest.row(vertex).transpose(), GatherTrajectory(vertex, frames).data(), weight);
  }
}

void AffineFitStatistics::RemoveVertex(
  int vertex, const Points& rest, const PoseList& frames, double weight)
{
  if (static_cast<int>(frames.size()) >= this->Frames)
  {
    this->RemoveTrajectory(
      rest.row(vertex).transpose(), GatherTrajectory(vertex, frames).data(), weight);
  }
}

void AffineFitStatistics::AddVertex(
  int vertex, const Trajectories& trajectories, std::vector<double>& scratch, double weight)
{
  this->AddTrajectory(
    trajectories.RestPosition(vertex), trajectories.Of(vertex, scratch), weight);
}

void AffineFitStatistics::RemoveVertex(
  int vertex, const Trajectories& trajectories, std::vector<double>& scratch, double weight)
{
  this->RemoveTrajectory(
    trajectories.RestPosition(vertex), trajectories.Of(vertex, scratch), weight);
}

void AffineFitStatistics::AddTrajectory(
  const Eigen::Vector3d& x, const double* positions, double weight)
{
  if (!(weight > 0.0))
  {
    return;
  }
  const double total = this->W + weight;
  const double c = weight * this->W / total;
  const Eigen::Vector3d dx = x - this->MeanX;
  this->Sxx.noalias() += c * dx * dx.transpose();
  for (int f = 0; f < this->Frames; ++f)
  {
    double* d = this->Data.data() + Stride * f;
    const Eigen::Map<const Eigen::Vector3d> y(positions + 3 * f);
    const Eigen::Vector3d dy = y - Eigen::Map<const Eigen::Vector3d>(d);
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> sxy(d + 3);
    sxy.noalias() += c * dx * dy.transpose();
    d[12] += c * dy.squaredNorm();
    Eigen::Map<Eigen::Vector3d>(d) += (weight / total) * dy;
  }
  this->MeanX += (weight / total) * dx;
  this->W = total;
}

void AffineFitStatistics::RemoveTrajectory(
  const Eigen::Vector3d& x, const double* positions, double weight)
{
  if (!(weight > 0.0))
  {
    return;
  }
  const double remaining = this->W - weight;
  if (!(remaining > 1e-12 * weight))
  {
    this->Clear();
    return;
  }
  // Inverse of AddTrajectory: with δ = x − x̄ (x̄ the mean with the vertex),
  // S' = S − (w W / W') δ δᵀ and x̄' = x̄ − (w / W') δ.
  const double c = weight * this->W / remaining;
  const Eigen::Vector3d dx = x - this->MeanX;
  this->Sxx.noalias() -= c * dx * dx.transpose();
  for (int f = 0; f < this->Frames; ++f)
  {
    double* d = this->Data.data() + Stride * f;
    const Eigen::Map<const Eigen::Vector3d> y(positions + 3 * f);
    const Eigen::Vector3d dy = y - Eigen::Map<const Eigen::Vector3d>(d);
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> sxy(d + 3);
    sxy.noalias() -= c * dx * dy.transpose();
    d[12] = std::max(0.0, d[12] - c * dy.squaredNorm());
    Eigen::Map<Eigen::Vector3d>(d) -= (weight / remaining) * dy;
  }
  this->MeanX -= (weight / remaining) * dx;
  this->W = remaining;
}

void AffineFitStatistics::Merge(const AffineFitStatistics& other)
{
  if (other.IsEmpty())
  {
    return;
  }
  if (this->IsEmpty())
  {
    *this = other;
    return;
  }
  const double total = this->W + other.W;
  const double c = this->W * other.W / total;
  const double t = other.W / total;
  const Eigen::Vector3d dx = other.MeanX - this->MeanX;
  this->Sxx += other.Sxx;
  this->Sxx.noalias() += c * dx * dx.transpose();
  for (int f = 0; f < this->Frames; ++f)
  {
    double* d = this->Data.data() + Stride * f;
    const double* o = other.Data.data() + Stride * f;
    const Eigen::Vector3d dy =
      Eigen::Map<const Eigen::Vector3d>(o) - Eigen::Map<const Eigen::Vector3d>(d);
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> sxy(d + 3);
    sxy += Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(o + 3);
    sxy.noalias() += c * dx * dy.transpose();
    d[12] += o[12] + c * dy.squaredNorm();
    Eigen::Map<Eigen::Vector3d>(d) += t * dy;
  }
  this->MeanX += t * dx;
  this->W = total;
}

Eigen::VectorXd AffineFitStatistics::FrameResiduals() const
{
  Eigen::VectorXd residuals = Eigen::VectorXd::Zero(this->Frames);
  if (this->IsEmpty())
  {
    return residuals;
  }
  Eigen::Matrix3d factor;
  PseudoInverseFactor(this->Sxx, factor);
  for (int f = 0; f < this->Frames; ++f)
  {
    const double* d = this->Data.data() + Stride * f;
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> sxy(d + 3);
    const double explained = (factor * sxy).squaredNorm();
    residuals[f] = std::max(0.0, d[12] - explained);
  }
  return residuals;
}

double AffineFitStatistics::Residual() const
{
  if (this->IsEmpty())
  {
    return 0.0;
  }
  Eigen::Matrix3d factor;
  PseudoInverseFactor(this->Sxx, factor);
  double total = 0.0;
  for (int f = 0; f < this->Frames; ++f)
  {
    const double* d = this->Data.data() + Stride * f;
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> sxy(d + 3);
    total += std::max(0.0, d[12] - (factor * sxy).squaredNorm());
  }
  return total;
}

double AffineFitStatistics::MergedResidual(
  const AffineFitStatistics& a, const AffineFitStatistics& b)
{
  if (a.IsEmpty())
  {
    return b.Residual();
  }
  if (b.IsEmpty())
  {
    return a.Residual();
  }
  double c;
  Eigen::Vector3d dx;
  AffineFitAccess::MergeWeights(a, b, c, dx);
  Eigen::Matrix3d sxx = a.Sxx + b.Sxx;
  sxx.noalias() += c * dx * dx.transpose();
  Eigen::Matrix3d factor;
  PseudoInverseFactor(sxx, factor);
  const Eigen::Vector3d pdx = factor * dx;
  return AffineFitAccess::SumOverFrames(
    a, b, [&](const double* da, const double* db, const Eigen::Vector3d& dy) {
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> sa(da + 3);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> sb(db + 3);
      // P (Sa + Sb + c dx dyᵀ) = P Sa + P Sb + c (P dx) dyᵀ
      Eigen::Matrix3d projected = factor * sa;
      projected.noalias() += factor * sb;
      projected.noalias() += c * pdx * dy.transpose();
      const double syy = da[12] + db[12] + c * dy.squaredNorm();
      return std::max(0.0, syy - projected.squaredNorm());
    });
}

double AffineFitStatistics::RigidResidual() const
{
  if (this->IsEmpty())
  {
    return 0.0;
  }
  return SumOfRigidResiduals(this->Frames, this->Sxx.trace(), [this](int f, Eigen::Matrix3d& sxy) {
    const double* d = this->Data.data() + Stride * f;
    sxy = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d + 3);
    return d[12];
  });
}

double AffineFitStatistics::MergedRigidResidual(
  const AffineFitStatistics& a, const AffineFitStatistics& b)
{
  if (a.IsEmpty())
  {
    return b.RigidResidual();
  }
  if (b.IsEmpty())
  {
    return a.RigidResidual();
  }
  // The union's centred moments (as Merge forms them), one frame at a time.
  double c;
  Eigen::Vector3d dx;
  AffineFitAccess::MergeWeights(a, b, c, dx);
  const double restSpread = a.Sxx.trace() + b.Sxx.trace() + c * dx.squaredNorm();
  return SumOfRigidResiduals(
    std::min(a.Frames, b.Frames), restSpread, [&](int f, Eigen::Matrix3d& sxy) {
      const double* da = a.Data.data() + Stride * f;
      const double* db = b.Data.data() + Stride * f;
      const Eigen::Vector3d dy =
        Eigen::Map<const Eigen::Vector3d>(db) - Eigen::Map<const Eigen::Vector3d>(da);
      sxy = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(da + 3);
      sxy += Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(db + 3);
      sxy.noalias() += c * dx * dy.transpose();
      return da[12] + db[12] + c * dy.squaredNorm();
    });
}

void AffineFitStatistics::Solve(AffineTransforms& transforms) const
{
  transforms.assign(static_cast<size_t>(this->Frames), Eigen::Matrix<double, 3, 4>::Zero());
  if (this->IsEmpty())
  {
    for (auto& t : transforms)
    {
      t.leftCols<3>().setIdentity();
    }
    return;
  }
  Eigen::Matrix3d factor;
  PseudoInverseFactor(this->Sxx, factor);
  const Eigen::Matrix3d pinv = factor.transpose() * factor;
  for (int f = 0; f < this->Frames; ++f)
  {
    const double* d = this->Data.data() + Stride * f;
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> sxy(d + 3);
    const Eigen::Matrix3d a = sxy.transpose() * pinv; // A = Sxyᵀ Sxx⁺
    transforms[f].leftCols<3>() = a;
    transforms[f].col(3) = Eigen::Map<const Eigen::Vector3d>(d) - a * this->MeanX;
  }
}

Eigen::Matrix4d AffineFitStatistics::HomogeneousMoment() const
{
  Eigen::Matrix4d m;
  m.topLeftCorner<3, 3>() = this->Sxx + this->W * this->MeanX * this->MeanX.transpose();
  m.topRightCorner<3, 1>() = this->W * this->MeanX;
  m.bottomLeftCorner<1, 3>() = this->W * this->MeanX.transpose();
  m(3, 3) = this->W;
  return m;
}

Eigen::Matrix<double, 4, 3> AffineFitStatistics::CrossMoment(int frame) const
{
  const double* d = this->Data.data() + Stride * frame;
  const Eigen::Map<const Eigen::Vector3d> mean(d);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> sxy(d + 3);
  Eigen::Matrix<double, 4, 3> m;
  m.topRows<3>() = sxy + this->W * this->MeanX * mean.transpose();
  m.row(3) = this->W * mean.transpose();
  return m;
}

double AffineFitStatistics::SquaredNorm() const
{
  double total = 0.0;
  for (int f = 0; f < this->Frames; ++f)
  {
    const double* d = this->Data.data() + Stride * f;
    total += d[12] + this->W * Eigen::Map<const Eigen::Vector3d>(d).squaredNorm();
  }
  return total;
}

Status CheckTrajectories(const Points& rest, const PoseList& frames)
{
  if (frames.empty())
  {
    return Status::Error("no frames: the affine fits need at least one frame");
  }
  for (size_t f = 0; f < frames.size(); ++f)
  {
    if (frames[f].rows() != rest.rows())
    {
      return Status::Error("frame " + std::to_string(f) + " has " +
        std::to_string(frames[f].rows()) + " vertices but the rest pose has " +
        std::to_string(rest.rows()));
    }
  }
  return Status::Ok();
}

Status AffineFitStatistics::BeginSegments(const Points& rest, const Labels& labels,
  int numberOfSegments, int numberOfFrames, std::vector<AffineFitStatistics>& statistics)
{
  const int n = static_cast<int>(rest.rows());
  if (labels.size() != n)
  {
    return Status::Error("the labels have " + std::to_string(labels.size()) +
      " entries but the mesh has " + std::to_string(n) + " vertices");
  }
  if (numberOfSegments < 0)
  {
    return Status::Error("negative number of segments");
  }
  if (numberOfFrames < 1)
  {
    return Status::Error("no frames: the affine fits need at least one frame");
  }
  for (int v = 0; v < n; ++v)
  {
    if (labels[v] < 0 || labels[v] >= numberOfSegments)
    {
      return Status::Error("vertex " + std::to_string(v) + " has segment id " +
        std::to_string(labels[v]) + " outside [0, " + std::to_string(numberOfSegments) + ")");
    }
  }
  statistics.assign(static_cast<size_t>(numberOfSegments), AffineFitStatistics(numberOfFrames));
  // Weights and means (sums in vertex order, then divided).
  std::vector<Eigen::Vector3d> sumX(static_cast<size_t>(numberOfSegments), Eigen::Vector3d::Zero());
  for (int v = 0; v < n; ++v)
  {
    AffineFitAccess::W(statistics[labels[v]]) += 1.0;
    sumX[labels[v]] += rest.row(v).transpose();
  }
  for (int s = 0; s < numberOfSegments; ++s)
  {
    const double w = statistics[s].W;
    if (w > 0.0)
    {
      statistics[s].MeanX = sumX[s] / w;
    }
  }
  // Sxx: centred products in vertex order.
  for (int v = 0; v < n; ++v)
  {
    AffineFitStatistics& s = statistics[labels[v]];
    const Eigen::Vector3d dx = rest.row(v).transpose() - s.MeanX;
    s.Sxx.noalias() += dx * dx.transpose();
  }
  return Status::Ok();
}

void AffineFitStatistics::AddSegmentsFrame(int frame, const Points& pose, const Points& rest,
  const Labels& labels, std::vector<AffineFitStatistics>& statistics, std::vector<double>& buffer)
{
  // Mean, then centred cross products and squared norms, each a sum in vertex order. The frame
  // accumulates into a compact buffer of all segments (13 doubles each), so that the scattered
  // per-vertex updates stay in cache, and is then copied to the segments.
  const int n = static_cast<int>(rest.rows());
  const int segments = static_cast<int>(statistics.size());
  buffer.assign(static_cast<size_t>(Stride) * segments, 0.0);
  for (int v = 0; v < n; ++v)
  {
    double* d = buffer.data() + Stride * labels[v];
    d[0] += pose(v, 0);
    d[1] += pose(v, 1);
    d[2] += pose(v, 2);
  }
  for (int s = 0; s < segments; ++s)
  {
    const double w = statistics[s].W;
    if (w > 0.0)
    {
      double* d = buffer.data() + Stride * s;
      d[0] /= w;
      d[1] /= w;
      d[2] /= w;
    }
  }
  for (int v = 0; v < n; ++v)
  {
    const int s = labels[v];
    double* d = buffer.data() + Stride * s;
    const Eigen::Vector3d dx = rest.row(v).transpose() - statistics[s].MeanX;
    const Eigen::Vector3d dy = pose.row(v).transpose() - Eigen::Map<const Eigen::Vector3d>(d);
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> sxy(d + 3);
    sxy.noalias() += dx * dy.transpose();
    d[12] += dy.squaredNorm();
  }
  for (int s = 0; s < segments; ++s)
  {
    std::copy(buffer.data() + Stride * s, buffer.data() + Stride * (s + 1),
      statistics[s].Data.data() + Stride * static_cast<size_t>(frame));
  }
}

Status AffineFitStatistics::ComputeSegments(const Points& rest, const PoseList& frames,
  const Labels& labels, int numberOfSegments, std::vector<AffineFitStatistics>& statistics,
  int numberOfThreads)
{
  Status status = CheckTrajectories(rest, frames);
  if (status)
  {
    status = BeginSegments(rest, labels, numberOfSegments, static_cast<int>(frames.size()), statistics);
  }
  if (!status)
  {
    return status;
  }
  const int k = static_cast<int>(frames.size());
  const int threads = ResolveThreadCount(numberOfThreads);
  // Each frame independently (identical for any thread count).
#pragma omp parallel num_threads(threads)
  {
    std::vector<double> buffer;
#pragma omp for schedule(static)
    for (int f = 0; f < k; ++f)
    {
      AddSegmentsFrame(f, frames[f], rest, labels, statistics, buffer);
    }
  }
  return Status::Ok();
}

Status AffineFitStatistics::ComputeSegments(const Trajectories& trajectories, const Labels& labels,
  int numberOfSegments, std::vector<AffineFitStatistics>& statistics, int numberOfThreads)
{
  const Points& rest = trajectories.RestPose();
  const int k = trajectories.NumberOfFrames();
  Status status = BeginSegments(rest, labels, numberOfSegments, k, statistics);
  if (!status)
  {
    return status;
  }
  AddSegmentsTrajectories(trajectories, labels, statistics, numberOfThreads);
  return Status::Ok();
}

void AffineFitStatistics::AddSegmentsTrajectories(const Trajectories& trajectories,
  const Labels& labels, std::vector<AffineFitStatistics>& statistics, int numberOfThreads)
{
  // AddSegmentsFrame's sums (each (segment, frame) entry in vertex order, the same operations),
  // read vertex by vertex from the stored trajectories instead of gathering every frame: each
  // thread takes a range of frames.
  const Points& rest = trajectories.RestPose();
  const int n = trajectories.NumberOfVertices();
  const int k = trajectories.NumberOfFrames();
  const int segments = static_cast<int>(statistics.size());
  const int threads = std::max(1, std::min(ResolveThreadCount(numberOfThreads), k));
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int t = 0; t < threads; ++t)
  {
    const int first = static_cast<int>(static_cast<long long>(k) * t / threads);
    const int last = static_cast<int>(static_cast<long long>(k) * (t + 1) / threads);
    // The trajectories in their stored precision (Read): each thread converts only its frames.
    for (int v = 0; v < n; ++v)
    {
      double* d = statistics[labels[v]].Data.data();
      trajectories.Read(v, [&](const auto* y) {
        for (int f = first; f < last; ++f)
        {
          d[Stride * f] += static_cast<double>(y[3 * f]);
          d[Stride * f + 1] += static_cast<double>(y[3 * f + 1]);
          d[Stride * f + 2] += static_cast<double>(y[3 * f + 2]);
        }
      });
    }
    for (int s = 0; s < segments; ++s)
    {
      const double w = statistics[s].W;
      if (w > 0.0)
      {
        double* d = statistics[s].Data.data();
        for (int f = first; f < last; ++f)
        {
          d[Stride * f] /= w;
          d[Stride * f + 1] /= w;
          d[Stride * f + 2] /= w;
        }
      }
    }
    for (int v = 0; v < n; ++v)
    {
      AffineFitStatistics& segment = statistics[labels[v]];
      const Eigen::Vector3d dx = rest.row(v).transpose() - segment.MeanX;
      trajectories.Read(v, [&](const auto* y) {
        for (int f = first; f < last; ++f)
        {
          double* d = segment.Data.data() + Stride * f;
          const Eigen::Vector3d position(static_cast<double>(y[3 * f]),
            static_cast<double>(y[3 * f + 1]), static_cast<double>(y[3 * f + 2]));
          const Eigen::Vector3d dy = position - Eigen::Map<const Eigen::Vector3d>(d);
          Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> sxy(d + 3);
          sxy.noalias() += dx * dy.transpose();
          d[12] += dy.squaredNorm();
        }
      });
    }
  }
}

double VertexResidual(
  int vertex, const Points& rest, const PoseList& frames, const AffineTransforms& transforms)
{
  const std::vector<double> positions = GatherTrajectory(vertex, frames);
  return VertexResidual(rest.row(vertex).transpose(), positions.data(),
    std::min(frames.size(), transforms.size()), transforms);
}

namespace
{
template <class Scalar>
double BoundedVertexResidual(const Eigen::Vector3d& x, const Scalar* trajectory,
  size_t numberOfFrames, const AffineTransforms& transforms, double bound)
{
  double total = 0.0;
  for (size_t f = 0; f < numberOfFrames && total < bound; ++f)
  {
    const Eigen::Vector3d y =
      Eigen::Map<const Eigen::Matrix<Scalar, 3, 1>>(trajectory + 3 * f).template cast<double>();
    const Eigen::Vector3d r = y - transforms[f].leftCols<3>() * x - transforms[f].col(3);
    total += r.squaredNorm();
  }
  return total;
}
} // namespace

double VertexResidual(const Eigen::Vector3d& x, const double* trajectory, size_t numberOfFrames,
  const AffineTransforms& transforms)
{
  return BoundedVertexResidual(
    x, trajectory, numberOfFrames, transforms, std::numeric_limits<double>::infinity());
}

double VertexResidual(const Eigen::Vector3d& x, const double* trajectory, size_t numberOfFrames,
  const AffineTransforms& transforms, double bound)
{
  return BoundedVertexResidual(x, trajectory, numberOfFrames, transforms, bound);
}

double VertexResidual(const Eigen::Vector3d& x, const float* trajectory, size_t numberOfFrames,
  const AffineTransforms& transforms, double bound)
{
  return BoundedVertexResidual(x, trajectory, numberOfFrames, transforms, bound);
}
} // namespace animseg
