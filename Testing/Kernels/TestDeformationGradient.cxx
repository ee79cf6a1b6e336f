#include "animseg/DeformationGradient.h"

#include "ArticulatedTestMeshes.h"
#include "KernelTestUtilities.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <random>

using namespace animseg;

namespace
{
/// Sumner & Popović's deformation gradient computed literally: Q = V' V^-1.
Eigen::Matrix3d LiteralGradient(const Points& rest, const Points& pose, const Triangles& F, int f)
{
  auto frame = [&](const Points& X) {
    const Eigen::Vector3d v1 = X.row(F(f, 0)), v2 = X.row(F(f, 1)), v3 = X.row(F(f, 2));
    const Eigen::Vector3d n = (v2 - v1).cross(v3 - v1);
    const Eigen::Vector3d v4 = v1 + n / std::sqrt(n.norm());
    Eigen::Matrix3d V;
    V << v2 - v1, v3 - v1, v4 - v1;
    return V;
  };
  return frame(pose) * frame(rest).inverse();
}

/// A random smooth non-rigid deformation of the points (deterministic).
Points Deformed(const Points& rest, unsigned seed, double amount)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix3d A;
  for (int i = 0; i < 9; ++i)
  {
    A(i / 3, i % 3) = u(rng) * amount;
  }
  const Eigen::Matrix3d R =
    Eigen::AngleAxisd(2.0 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
      .toRotationMatrix();
  Points pose(rest.rows(), 3);
  for (Eigen::Index v = 0; v < rest.rows(); ++v)
  {
    const Eigen::Vector3d x = rest.row(v);
    const Eigen::Vector3d bend(0.0, 0.0, amount * std::sin(x.x()) * std::cos(0.5 * x.y()));
    pose.row(v) = (R * ((Eigen::Matrix3d::Identity() + A) * x + bend)).transpose();
  }
  return pose;
}
} // namespace

TEST(DeformationGradient, MatchesSumnerPopovicFormula)
{
  Points rest;
  Triangles F;
  animseg_test::MakeBumpyGrid(7, 5, rest, F);
  const Points pose = Deformed(rest, 3, 0.3);
  DeformationGradientRest gradients;
  ASSERT_TRUE(gradients.Build(rest, F).IsOk());
  for (int f = 0; f < F.rows(); ++f)
  {
    const Eigen::Matrix3d expected = LiteralGradient(rest, pose, F, f);
    EXPECT_LT((gradients.Gradient(pose, f) - expected).norm(), 1e-10 * (1.0 + expected.norm()))
      << "triangle " << f;
  }
}

TEST(DeformationGradient, ClosedFormPolarMatchesSVD)
{
  Points rest;
  Triangles F;
  animseg_test::MakeBumpyGrid(6, 6, rest, F);
  DeformationGradientRest gradients;
  ASSERT_TRUE(gradients.Build(rest, F).IsOk());
  for (unsigned seed = 1; seed <= 5; ++seed)
  {
    const Points pose = Deformed(rest, seed, 0.2 * seed);
    for (int f = 0; f < F.rows(); ++f)
    {
      Eigen::Matrix3d R, S, Rsvd, Ssvd;
      gradients.Decompose(pose, f, R, S);
      const Eigen::Matrix3d Q = gradients.Gradient(pose, f);
      PolarDecomposition(Q, Rsvd, Ssvd);
      EXPECT_GT(Q.determinant(), 0.0) << "a triangle's gradient is never a reflection";
      EXPECT_LT((R - Rsvd).norm(), 1e-9) << "triangle " << f << " seed " << seed;
      EXPECT_LT((S - Ssvd).norm(), 1e-9 * (1.0 + S.norm()));
      EXPECT_LT((R * S - Q).norm(), 1e-10 * (1.0 + Q.norm()));
      EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
      EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      double stretch;
      Eigen::Matrix3d R2;
      gradients.Decompose(pose, f, R2, stretch);
      EXPECT_NEAR(stretch, (S - Eigen::Matrix3d::Identity()).norm(), 1e-10);
      EXPECT_EQ(R2, R);
    }
  }
}

TEST(DeformationGradient, PolarDecompositionHandlesReflection)
{
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::Matrix3d stretch;
  stretch << 2.0, 0.1, 0.0, 0.1, 1.5, 0.2, 0.0, 0.2, 0.8;
  const Eigen::Matrix3d Q = rotation * stretch * Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
  ASSERT_LT(Q.determinant(), 0.0);
  Eigen::Matrix3d R, S;
  PolarDecomposition(Q, R, S);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_LT((R * S - Q).norm(), 1e-12);
  EXPECT_LT((S - S.transpose()).norm(), 1e-12);
  // Without reflection: the classic factors are recovered.
  PolarDecomposition(rotation * stretch, R, S);
  EXPECT_LT((R - rotation).norm(), 1e-12);
  EXPECT_LT((S - stretch).norm(), 1e-12);
}

TEST(DeformationGradient, RotationAngleAndVectorOfKnownRotations)
{
  const Eigen::Vector3d axis = Eigen::Vector3d(-1.0, 0.5, 2.0).normalized();
  for (const double theta : { 0.0, 1e-7, 0.3, 1.0, 2.5, 3.1, 3.14159 })
  {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
    EXPECT_NEAR(RotationAngle(R), theta, 1e-12) << theta;
    EXPECT_LT((RotationVector(R) - theta * axis).norm(), 1e-10) << theta;
  }
  EXPECT_EQ(RotationVector(Eigen::Matrix3d::Identity()), Eigen::Vector3d::Zero());
}

TEST(DeformationGradient, RigidMotionAndUniformScale)
{
  Points rest;
  Triangles F;
  animseg_test::MakeBumpyGrid(6, 4, rest, F);
  DeformationGradientRest gradients;
  ASSERT_TRUE(gradients.Build(rest, F).IsOk());
  const double theta = 0.9;
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -1.0, 0.4).normalized();
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
  const Points moved = animseg_test::RigidlyMoved(rest, rotation, Eigen::Vector3d(4, -2, 7));
  const Points scaled = animseg_test::RigidlyMoved(rest, 2.0 * rotation, Eigen::Vector3d(1, 1, 1));
  for (int f = 0; f < F.rows(); ++f)
  {
    Eigen::Matrix3d R;
    double stretch;
    gradients.Decompose(moved, f, R, stretch);
    EXPECT_LT((R - rotation).norm(), 1e-12);
    EXPECT_NEAR(RotationAngle(R), theta, 1e-12);
    EXPECT_NEAR(stretch, 0.0, 1e-12);
    gradients.Decompose(scaled, f, R, stretch);
    EXPECT_LT((R - rotation).norm(), 1e-12);
    EXPECT_NEAR(stretch, std::sqrt(3.0), 1e-12) << "S = 2 I, ||S - I||_F = sqrt(3)";
  }
}

TEST(DeformationGradient, ZeroAreaRestTriangleIsAnError)
{
  Points rest;
  Triangles F;
  animseg_test::MakeGrid(4, 3, rest, F);
  // Triangle 3 is (1, 6, 5) on the flat grid: move vertex 6 onto the segment 1-5 (triangles
  // 0..2 stay non-degenerate).
  ASSERT_EQ(F(3, 1), 6);
  Points bad = rest;
  bad.row(F(3, 1)) = 0.5 * (rest.row(F(3, 0)) + rest.row(F(3, 2)));
  DeformationGradientRest gradients;
  const Status status = gradients.Build(bad, F);
  ASSERT_FALSE(status.IsOk());
  EXPECT_NE(status.Message().find("triangle 3 "), std::string::npos) << status.Message();
  EXPECT_NE(status.Message().find("zero area"), std::string::npos) << status.Message();

  Points nan = rest;
  nan(2, 1) = std::nan("");
  const Status nanStatus = gradients.Build(nan, F);
  ASSERT_FALSE(nanStatus.IsOk());
  EXPECT_NE(nanStatus.Message().find("vertex 2 "), std::string::npos) << nanStatus.Message();

  Triangles outOfRange = F;
  outOfRange(1, 1) = 99;
  EXPECT_FALSE(gradients.Build(rest, outOfRange).IsOk());
}

TEST(DeformationGradient, ZeroAreaIsRelativeToTheTriangle)
{
  // A vertex 1e7 away, reached by one triangle: the unit triangles of the grid keep their area
  // (a tolerance relative to the mesh's extent, 1e-14 * 2e14, would call them zero area).
  Points grid;
  Triangles gridFaces;
  animseg_test::MakeGrid(4, 3, grid, gridFaces);
  Points rest(grid.rows() + 1, 3);
  rest << grid, Eigen::RowVector3d(1e7, 1e7, 3e6);
  Triangles F(gridFaces.rows() + 1, 3);
  F << gridFaces, Eigen::RowVector3i(3, 7, 12);
  DeformationGradientRest gradients;
  const Status status = gradients.Build(rest, F);
  EXPECT_TRUE(status.IsOk()) << status.Message();
  // Coincident or collinear corners have zero area at any scale.
  for (const double scale : { 1e-9, 1.0, 1e9 })
  {
    const Eigen::Vector3d e1(scale, 0, 0);
    EXPECT_TRUE(HasZeroArea(e1, 2.0 * e1)) << scale;
    EXPECT_TRUE(HasZeroArea(e1, Eigen::Vector3d::Zero())) << scale;
    EXPECT_TRUE(HasZeroArea(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero())) << scale;
    EXPECT_FALSE(HasZeroArea(e1, Eigen::Vector3d(0, 1e-3 * scale, 0))) << scale;
  }
  EXPECT_TRUE(HasZeroArea(Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d(0, 1, 0)));
}

TEST(DeformationGradient, DegeneratePoseTriangleDoesNotCrash)
{
  Points rest;
  Triangles F;
  animseg_test::MakeBumpyGrid(3, 3, rest, F);
  DeformationGradientRest gradients;
  ASSERT_TRUE(gradients.Build(rest, F).IsOk());
  Points pose = rest;
  pose.row(F(0, 1)) = pose.row(F(0, 0)); // collapse an edge of triangle 0
  Eigen::Matrix3d R;
  double stretch;
  gradients.Decompose(pose, 0, R, stretch);
  EXPECT_TRUE(R.allFinite());
  EXPECT_TRUE(std::isfinite(stretch));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-9);
}

TEST(DeformationGradient, RotationMeasuresMatchThePerTriangleFunctions)
{
  // 140 triangles: two whole batches and a partial one. Some rotations above 120 degrees (the
  // quaternion path), and two degenerate pose triangles (a collapsed edge, a collapsed triangle).
  Points rest;
  Triangles F;
  animseg_test::MakeBumpyGrid(11, 8, rest, F);
  DeformationGradientRest gradients;
  ASSERT_TRUE(gradients.Build(rest, F).IsOk());
  Points pose = Deformed(rest, 5, 0.3);
  const Eigen::Matrix3d flip = Eigen::AngleAxisd(2.9, Eigen::Vector3d(0.3, -0.5, 0.8).normalized())
                                 .toRotationMatrix();
  for (Eigen::Index v = 0; v < pose.rows(); v += 3)
  {
    pose.row(v) = (flip * Eigen::Vector3d(pose.row(v))).transpose();
  }
  pose.row(F(70, 1)) = pose.row(F(70, 0));
  pose.row(F(100, 1)) = pose.row(F(100, 0));
  pose.row(F(100, 2)) = pose.row(F(100, 0));
  const int nf = static_cast<int>(F.rows());
  int largeAngles = 0;
  for (const auto& [first, last] : { std::pair<int, int>(0, nf), { 37, 101 }, { 64, 65 },
         { nf - 3, nf } })
  {
    const int count = last - first;
    std::vector<double> vectors(3 * count), angles(count), stretches(count);
    DeformationGradientRest::MeasureOutput all;
    all.Vector = vectors.data();
    all.Angle = angles.data();
    all.Stretch = stretches.data();
    gradients.RotationMeasures(pose, first, last, all);
    std::vector<double> vectorsOnly(3 * count), anglesOnly(count);
    DeformationGradientRest::MeasureOutput vectorOutput, angleOutput;
    vectorOutput.Vector = vectorsOnly.data();
    angleOutput.Angle = anglesOnly.data();
    gradients.RotationMeasures(pose, first, last, vectorOutput);
    gradients.RotationMeasures(pose, first, last, angleOutput);
    for (int f = first; f < last; ++f)
    {
      Eigen::Matrix3d R;
      double stretch;
      gradients.Decompose(pose, f, R, stretch);
      const Eigen::Vector3d expected = RotationVector(R);
      const int i = f - first;
      const Eigen::Map<const Eigen::Vector3d> vector(vectors.data() + 3 * i);
      EXPECT_LT((vector - expected).norm(), 1e-12) << "triangle " << f;
      EXPECT_EQ(vector, Eigen::Map<const Eigen::Vector3d>(vectorsOnly.data() + 3 * i));
      EXPECT_NEAR(angles[i], RotationAngle(R), 1e-12) << "triangle " << f;
      EXPECT_EQ(angles[i], anglesOnly[i]);
      EXPECT_NEAR(stretches[i], stretch, 1e-12 * (1.0 + stretch)) << "triangle " << f;
      largeAngles += RotationAngle(R) > 2.0 * M_PI / 3.0 ? 1 : 0;
    }
  }
  EXPECT_GT(largeAngles, 0); // the quaternion path was taken
}

TEST(DeformationGradient, RotationMeasuresOfRigidRotationsAreTheirAngleAndAxis)
{
  // Rotations from 0 to 179 degrees (both sides of the arctangent's reduction at 45 degrees and
  // of the quaternion path above 120): every triangle measures the rotation itself.
  Points rest;
  Triangles F;
  animseg_test::MakeBumpyGrid(5, 4, rest, F);
  DeformationGradientRest gradients;
  ASSERT_TRUE(gradients.Build(rest, F).IsOk());
  const int nf = static_cast<int>(F.rows());
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, -0.7, 0.4).normalized();
  std::vector<double> vectors(3 * nf), angles(nf);
  DeformationGradientRest::MeasureOutput out;
  out.Vector = vectors.data();
  out.Angle = angles.data();
  for (int degrees = 0; degrees < 180; ++degrees)
  {
    const double theta = degrees * M_PI / 180.0;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
    const Points pose = (rest * R.transpose()).rowwise() + Eigen::RowVector3d(0.3, 1.0, -2.0);
    gradients.RotationMeasures(pose, 0, nf, out);
    for (int f = 0; f < nf; ++f)
    {
      EXPECT_NEAR(angles[f], theta, 1e-13) << degrees << " degrees, triangle " << f;
      EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(vectors.data() + 3 * f) - theta * axis).norm(),
        1e-13)
        << degrees << " degrees, triangle " << f;
    }
  }
}
