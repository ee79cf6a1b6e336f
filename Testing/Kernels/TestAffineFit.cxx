#include "animseg/AffineFit.h"

#include "KernelTestUtilities.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <random>

using namespace animseg;

namespace
{
/// Random rest positions and frames: each frame a random affine map of the rest pose plus noise.
void RandomAnimation(int n, int k, double noise, unsigned seed, Points& rest, PoseList& frames,
  double offset = 0.0)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  rest.resize(n, 3);
  for (int v = 0; v < n; ++v)
  {
    rest.row(v) << g(rng) + offset, g(rng) - offset, g(rng) + 0.5 * offset;
  }
  frames.assign(k, Points(n, 3));
  for (int f = 0; f < k; ++f)
  {
    Eigen::Matrix3d a;
    Eigen::Vector3d t;
    for (int i = 0; i < 3; ++i)
    {
      t[i] = g(rng);
      for (int j = 0; j < 3; ++j)
      {
        a(i, j) = (i == j ? 1.0 : 0.0) + 0.3 * g(rng);
      }
    }
    for (int v = 0; v < n; ++v)
    {
      const Eigen::Vector3d x = rest.row(v).transpose();
      Eigen::Vector3d y = a * x + t;
      for (int i = 0; i < 3; ++i)
      {
        y[i] += noise * g(rng);
      }
      frames[f].row(v) = y.transpose();
    }
  }
}

/// Direct least squares (minimum-norm, SVD) of the given vertices: residual and transforms.
double DirectResidual(const Points& rest, const PoseList& frames, const std::vector<int>& vertices,
  AffineTransforms* transforms = nullptr)
{
  const int m = static_cast<int>(vertices.size());
  Eigen::MatrixXd x(m, 4);
  for (int i = 0; i < m; ++i)
  {
    x.row(i) << rest.row(vertices[i]), 1.0;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(x, Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd.setThreshold(1e-10);
  double total = 0.0;
  if (transforms)
  {
    transforms->clear();
  }
  for (const Points& frame : frames)
  {
    Eigen::MatrixXd y(m, 3);
    for (int i = 0; i < m; ++i)
    {
      y.row(i) = frame.row(vertices[i]);
    }
    const Eigen::MatrixXd sol = svd.solve(y); // 4 x 3
    total += (x * sol - y).squaredNorm();
    if (transforms)
    {
      transforms->push_back(sol.transpose());
    }
  }
  return total;
}

/// Rigid motion: each frame a random rotation, after a mirror in every fifth frame (so that
/// the best rotation faces a negative determinant), plus a translation and noise.
void RandomRigidAnimation(const Points& rest, int k, double noise, unsigned seed, PoseList& frames)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  frames.assign(k, Points(rest.rows(), 3));
  for (int f = 0; f < k; ++f)
  {
    Eigen::Matrix3d rotation =
      Eigen::Quaterniond(Eigen::Vector4d(g(rng), g(rng), g(rng), g(rng)).normalized())
        .toRotationMatrix();
    if (f % 5 == 4)
    {
      rotation.col(0) = -rotation.col(0);
    }
    const Eigen::Vector3d t(g(rng), g(rng), g(rng));
    for (Eigen::Index v = 0; v < rest.rows(); ++v)
    {
      const Eigen::Vector3d y = rotation * rest.row(v).transpose() + t;
      frames[f].row(v) = (y + noise * Eigen::Vector3d(g(rng), g(rng), g(rng))).transpose();
    }
  }
}

/// Σ over frames of the residual of the best rotation and translation of the vertices (Kabsch,
/// from the SVD of the centred points' cross-covariance, the rotation applied to the points).
double DirectRigidResidual(
  const Points& rest, const PoseList& frames, const std::vector<int>& vertices)
{
  const int m = static_cast<int>(vertices.size());
  Eigen::MatrixXd x(m, 3);
  for (int i = 0; i < m; ++i)
  {
    x.row(i) = rest.row(vertices[i]);
  }
  x.rowwise() -= x.colwise().mean();
  double total = 0.0;
  for (const Points& frame : frames)
  {
    Eigen::MatrixXd y(m, 3);
    for (int i = 0; i < m; ++i)
    {
      y.row(i) = frame.row(vertices[i]);
    }
    y.rowwise() -= y.colwise().mean();
    const Eigen::Matrix3d h = x.transpose() * y;
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Vector3d d(1.0, 1.0, 1.0);
    d[2] = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
    const Eigen::Matrix3d rotation = svd.matrixV() * d.asDiagonal() * svd.matrixU().transpose();
    total += (x * rotation.transpose() - y).squaredNorm();
  }
  return total;
}

std::vector<int> Range(int first, int last)
{
  std::vector<int> r;
  for (int i = first; i < last; ++i)
  {
    r.push_back(i);
  }
  return r;
}
} // namespace

TEST(AffineFit, RawMomentsAreExactSums)
{
  Points rest;
  PoseList frames;
  RandomAnimation(30, 4, 0.1, 1, rest, frames);
  AffineFitStatistics s(4);
  for (int v = 0; v < 30; ++v)
  {
    s.AddVertex(v, rest, frames);
  }
  Eigen::Matrix4d xx = Eigen::Matrix4d::Zero();
  double yy = 0.0;
  for (int v = 0; v < 30; ++v)
  {
    Eigen::Vector4d xt;
    xt << rest.row(v).transpose(), 1.0;
    xx += xt * xt.transpose();
  }
  EXPECT_LT((s.HomogeneousMoment() - xx).norm(), 1e-10 * xx.norm());
  for (int f = 0; f < 4; ++f)
  {
    Eigen::Matrix<double, 4, 3> xy = Eigen::Matrix<double, 4, 3>::Zero();
    for (int v = 0; v < 30; ++v)
    {
      Eigen::Vector4d xt;
      xt << rest.row(v).transpose(), 1.0;
      xy += xt * frames[f].row(v);
      yy += frames[f].row(v).squaredNorm();
    }
    EXPECT_LT((s.CrossMoment(f) - xy).norm(), 1e-10 * xy.norm());
  }
  EXPECT_NEAR(s.SquaredNorm(), yy, 1e-10 * yy);
  EXPECT_DOUBLE_EQ(s.Weight(), 30.0);
}

TEST(AffineFit, ResidualAndTransformsMatchDirectLeastSquares)
{
  Points rest;
  PoseList frames;
  RandomAnimation(40, 6, 0.05, 2, rest, frames);
  AffineFitStatistics s(6);
  for (int v = 0; v < 40; ++v)
  {
    s.AddVertex(v, rest, frames);
  }
  AffineTransforms direct;
  const double expected = DirectResidual(rest, frames, Range(0, 40), &direct);
  ASSERT_GT(expected, 0.0);
  EXPECT_NEAR(s.Residual(), expected, 1e-9 * expected);
  EXPECT_NEAR(s.FrameResiduals().sum(), expected, 1e-9 * expected);
  AffineTransforms solved;
  s.Solve(solved);
  ASSERT_EQ(solved.size(), 6u);
  double fromTransforms = 0.0;
  for (int v = 0; v < 40; ++v)
  {
    fromTransforms += VertexResidual(v, rest, frames, solved);
  }
  EXPECT_NEAR(fromTransforms, expected, 1e-9 * expected);
  for (int f = 0; f < 6; ++f)
  {
    EXPECT_LT((solved[f] - direct[f]).norm(), 1e-9) << "frame " << f;
  }
}

TEST(AffineFit, MergeEqualsAccumulatingTheUnion)
{
  Points rest;
  PoseList frames;
  RandomAnimation(50, 5, 0.2, 3, rest, frames);
  AffineFitStatistics a(5), b(5), all(5);
  for (int v = 0; v < 50; ++v)
  {
    (v < 17 ? a : b).AddVertex(v, rest, frames);
    all.AddVertex(v, rest, frames);
  }
  const double merged = AffineFitStatistics::MergedResidual(a, b);
  AffineFitStatistics m = a;
  m.Merge(b);
  EXPECT_NEAR(merged, all.Residual(), 1e-10 * all.Residual());
  EXPECT_NEAR(m.Residual(), all.Residual(), 1e-10 * all.Residual());
  EXPECT_LT((m.HomogeneousMoment() - all.HomogeneousMoment()).norm(), 1e-10 * 50);
  EXPECT_LT((m.CrossMoment(3) - all.CrossMoment(3)).norm(), 1e-9 * all.CrossMoment(3).norm());
  EXPECT_NEAR(AffineFitStatistics::MergedResidual(a, b),
    AffineFitStatistics::MergedResidual(b, a), 1e-12 * merged);
  // Merging with an empty set changes nothing.
  AffineFitStatistics empty(5);
  EXPECT_DOUBLE_EQ(AffineFitStatistics::MergedResidual(a, empty), a.Residual());
  m = empty;
  m.Merge(a);
  EXPECT_DOUBLE_EQ(m.Residual(), a.Residual());
  // Merging never decreases the residual (sum of the parts' best fits is a lower bound).
  EXPECT_GE(merged, a.Residual() + b.Residual());
}

TEST(AffineFit, RemoveVertexInvertsAddVertex)
{
  Points rest;
  PoseList frames;
  RandomAnimation(40, 5, 0.2, 11, rest, frames);
  AffineFitStatistics all(5), kept(5);
  for (int v = 0; v < 40; ++v)
  {
    all.AddVertex(v, rest, frames);
    if (v % 3 != 0)
    {
      kept.AddVertex(v, rest, frames);
    }
  }
  for (int v = 0; v < 40; v += 3)
  {
    all.RemoveVertex(v, rest, frames);
  }
  EXPECT_DOUBLE_EQ(all.Weight(), kept.Weight());
  EXPECT_NEAR(all.Residual(), kept.Residual(), 1e-10 * kept.Residual());
  EXPECT_LT((all.HomogeneousMoment() - kept.HomogeneousMoment()).norm(), 1e-10 * 40);
  EXPECT_LT((all.CrossMoment(2) - kept.CrossMoment(2)).norm(), 1e-9 * kept.CrossMoment(2).norm());
  AffineFitStatistics one(5);
  one.AddVertex(7, rest, frames);
  one.RemoveVertex(7, rest, frames);
  EXPECT_TRUE(one.IsEmpty());
}

TEST(AffineFit, RankDeficientSetsUsePseudoInverse)
{
  Points rest;
  PoseList frames;
  RandomAnimation(10, 3, 0.3, 4, rest, frames);
  for (int count = 1; count <= 4; ++count)
  {
    AffineFitStatistics s(3);
    for (int v = 0; v < count; ++v)
    {
      s.AddVertex(v, rest, frames);
    }
    EXPECT_NEAR(s.Residual(), 0.0, 1e-10) << count << " vertices are fitted exactly";
    AffineTransforms t;
    s.Solve(t);
    for (int v = 0; v < count; ++v)
    {
      EXPECT_NEAR(VertexResidual(v, rest, frames, t), 0.0, 1e-10);
    }
  }
  // A planar set (grid in z = 0) with noisy motion: residual = minimum-norm least squares.
  Points grid;
  Triangles triangles;
  animseg_test::MakeGrid(5, 4, grid, triangles);
  PoseList moved;
  Points unused;
  RandomAnimation(20, 3, 0.1, 5, unused, moved);
  AffineFitStatistics planar(3);
  for (int v = 0; v < 20; ++v)
  {
    planar.AddVertex(v, grid, moved);
  }
  AffineTransforms direct;
  const double expected = DirectResidual(grid, moved, Range(0, 20), &direct);
  EXPECT_NEAR(planar.Residual(), expected, 1e-9 * expected);
  AffineTransforms solved;
  planar.Solve(solved);
  for (size_t f = 0; f < 3; ++f)
  {
    EXPECT_LT((solved[f] - direct[f]).norm(), 1e-8) << "minimum-norm solution, frame " << f;
  }
  // Collinear: 5 points on a line.
  Points line(5, 3);
  for (int v = 0; v < 5; ++v)
  {
    line.row(v) << v, 2.0 * v, 1.0;
  }
  AffineFitStatistics collinear(3);
  for (int v = 0; v < 5; ++v)
  {
    collinear.AddVertex(v, line, moved);
  }
  const double expectedLine = DirectResidual(line, moved, Range(0, 5));
  EXPECT_NEAR(collinear.Residual(), expectedLine, 1e-9 * std::max(1.0, expectedLine));
}

TEST(AffineFit, FarFromOriginStaysAccurate)
{
  // Exact affine motion of points 1e5 away from the origin: the residual must be ~0 relative to
  // the spread, which the naive Σyy − tr(XYᵀ XX⁻¹ XY) on raw moments would not give.
  Points rest;
  PoseList frames;
  RandomAnimation(25, 4, 0.0, 6, rest, frames, 1e5);
  AffineFitStatistics s(4);
  for (int v = 0; v < 25; ++v)
  {
    s.AddVertex(v, rest, frames);
  }
  EXPECT_LT(s.Residual(), 1e-12 * s.SquaredNorm());
  // And with noise the residual matches the direct (centred) least squares.
  RandomAnimation(25, 4, 0.01, 7, rest, frames, 1e3);
  AffineFitStatistics n(4);
  for (int v = 0; v < 25; ++v)
  {
    n.AddVertex(v, rest, frames);
  }
  const double expected = DirectResidual(rest, frames, Range(0, 25));
  EXPECT_NEAR(n.Residual(), expected, 1e-6 * expected);
}

TEST(AffineFit, RigidResidualIsTheKabschResidualOfEachFrame)
{
  // More frames than one batch of rotation traces (64), every fifth one mirrored; 40 vertices
  // in general position, then a planar set (rank-2 cross-covariances).
  constexpr int frameCount = 150;
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  Points rest(40, 3);
  for (int v = 0; v < 40; ++v)
  {
    rest.row(v) << g(rng), g(rng), v < 20 ? g(rng) : 0.0;
  }
  PoseList frames;
  RandomRigidAnimation(rest, frameCount, 0.05, 12, frames);
  AffineFitStatistics first(frameCount), second(frameCount), all(frameCount), planar(frameCount);
  for (int v = 0; v < 40; ++v)
  {
    (v < 13 ? first : second).AddVertex(v, rest, frames);
    all.AddVertex(v, rest, frames);
    if (v >= 20)
    {
      planar.AddVertex(v, rest, frames);
    }
  }
  const double expected = DirectRigidResidual(rest, frames, Range(0, 40));
  const double scale = all.SquaredNorm();
  EXPECT_NEAR(all.RigidResidual(), expected, 1e-10 * scale);
  EXPECT_NEAR(AffineFitStatistics::MergedRigidResidual(first, second), expected, 1e-10 * scale);
  EXPECT_NEAR(first.RigidResidual(), DirectRigidResidual(rest, frames, Range(0, 13)),
    1e-10 * first.SquaredNorm());
  EXPECT_NEAR(planar.RigidResidual(), DirectRigidResidual(rest, frames, Range(20, 40)),
    1e-10 * planar.SquaredNorm());
  // A rotation is an affine map: the rigid fit is never the better one. Without the noise and
  // the mirrored frames (each replaced by the frame before it), the motion fits exactly.
  EXPECT_GE(all.RigidResidual(), all.Residual());
  PoseList rotated;
  RandomRigidAnimation(rest, frameCount, 0.0, 13, rotated);
  for (int f = 4; f < frameCount; f += 5)
  {
    rotated[f] = rotated[f - 1];
  }
  AffineFitStatistics exact(frameCount);
  for (int v = 0; v < 40; ++v)
  {
    exact.AddVertex(v, rest, rotated);
  }
  EXPECT_LT(exact.RigidResidual(), 1e-10 * exact.SquaredNorm()) << "a rigid motion fits exactly";
  EXPECT_EQ(AffineFitStatistics::MergedRigidResidual(first, AffineFitStatistics(frameCount)),
    first.RigidResidual());
}

TEST(AffineFit, ComputeSegmentsMatchesIncrementalAndIsThreadIndependent)
{
  Points rest;
  PoseList frames;
  RandomAnimation(60, 7, 0.1, 8, rest, frames);
  Labels labels(60);
  for (int v = 0; v < 60; ++v)
  {
    labels[v] = (v * 7) % 4; // segment 4 stays empty
  }
  std::vector<AffineFitStatistics> one, two;
  ASSERT_TRUE(AffineFitStatistics::ComputeSegments(rest, frames, labels, 5, one, 1));
  ASSERT_TRUE(AffineFitStatistics::ComputeSegments(rest, frames, labels, 5, two, 2));
  ASSERT_EQ(one.size(), 5u);
  EXPECT_TRUE(one[4].IsEmpty());
  for (int s = 0; s < 4; ++s)
  {
    AffineFitStatistics inc(7);
    for (int v = 0; v < 60; ++v)
    {
      if (labels[v] == s)
      {
        inc.AddVertex(v, rest, frames);
      }
    }
    EXPECT_NEAR(one[s].Residual(), inc.Residual(), 1e-10 * inc.Residual());
    EXPECT_EQ(one[s].Residual(), two[s].Residual()) << "bitwise identical for 1 and 2 threads";
    EXPECT_EQ(one[s].HomogeneousMoment(), two[s].HomogeneousMoment());
  }
}

TEST(AffineFit, ComputeSegmentsRejectsBadInput)
{
  Points rest;
  PoseList frames;
  RandomAnimation(10, 2, 0.1, 9, rest, frames);
  std::vector<AffineFitStatistics> stats;
  Labels labels = Labels::Zero(10);
  EXPECT_FALSE(AffineFitStatistics::ComputeSegments(rest, frames, Labels::Zero(9), 1, stats));
  labels[3] = -1;
  Status s = AffineFitStatistics::ComputeSegments(rest, frames, labels, 1, stats);
  EXPECT_FALSE(s);
  EXPECT_NE(s.Message().find("vertex 3"), std::string::npos) << s.Message();
  labels[3] = 1;
  EXPECT_FALSE(AffineFitStatistics::ComputeSegments(rest, frames, labels, 1, stats));
  EXPECT_FALSE(AffineFitStatistics::ComputeSegments(rest, PoseList(), Labels::Zero(10), 1, stats));
  PoseList wrong = frames;
  wrong[1] = Points::Zero(9, 3);
  s = AffineFitStatistics::ComputeSegments(rest, wrong, Labels::Zero(10), 1, stats);
  EXPECT_FALSE(s);
  EXPECT_NE(s.Message().find("frame 1"), std::string::npos) << s.Message();
}
