#include "animseg/PoseFeatures.h"

#include "ArticulatedTestMeshes.h"
#include "KernelTestUtilities.h"

#include <Eigen/Geometry>

#include <cmath>

using namespace animseg;

namespace
{
PoseFeatureSelection All()
{
  PoseFeatureSelection selection;
  selection.RotationAngle = true;
  selection.RotationVector = true;
  selection.Stretch = true;
  selection.Displacement = true;
  selection.PerTriangle = true;
  return selection;
}

void ExpectIdentical(const PoseFeatureValues& a, const PoseFeatureValues& b)
{
  EXPECT_EQ(a.RotationAngle, b.RotationAngle);
  EXPECT_EQ(a.RotationVector, b.RotationVector);
  EXPECT_EQ(a.Stretch, b.Stretch);
  EXPECT_EQ(a.Displacement, b.Displacement);
  EXPECT_EQ(a.TriangleRotationAngle, b.TriangleRotationAngle);
  EXPECT_EQ(a.TriangleRotationVector, b.TriangleRotationVector);
  EXPECT_EQ(a.TriangleStretch, b.TriangleStretch);
}
} // namespace

TEST(PoseFeatures, RigidMotionGivesOneAngleAndNoStretch)
{
  Points rest;
  Triangles F;
  animseg_test::MakeBumpyGrid(8, 6, rest, F);
  const double theta = 0.6;
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
  const Eigen::Vector3d t(0.5, -3.0, 2.0);
  const Points pose = animseg_test::RigidlyMoved(rest, R, t);
  PoseFeatureValues values;
  ASSERT_TRUE(ComputePoseFeatures(rest, pose, F, All(), values).IsOk());
  ASSERT_EQ(values.RotationAngle.size(), rest.rows());
  ASSERT_EQ(values.TriangleRotationAngle.size(), F.rows());
  for (int f = 0; f < F.rows(); ++f)
  {
    EXPECT_NEAR(values.TriangleRotationAngle[f], theta, 1e-12);
    EXPECT_NEAR(values.TriangleStretch[f], 0.0, 1e-12);
  }
  for (int v = 0; v < rest.rows(); ++v)
  {
    EXPECT_NEAR(values.RotationAngle[v], theta, 1e-12);
    EXPECT_NEAR(values.Stretch[v], 0.0, 1e-12);
    EXPECT_LT((values.RotationVector.row(v).transpose() - theta * axis).norm(), 1e-12);
    const Eigen::Vector3d x = rest.row(v);
    EXPECT_LT((values.Displacement.row(v).transpose() - (R * x + t - x)).norm(), 1e-12);
  }
}

TEST(PoseFeatures, ArticulatedStripGivesTheJointAnglePerPart)
{
  Points rest;
  Triangles F;
  animseg_test::MakeGrid(30, 5, rest, F);
  const std::vector<double> joints = { 9.0, 19.0 };
  const std::vector<double> angles = { 0.4, -1.1 }; // parts: 0, 0.4, |0.4 - 1.1| = 0.7 rad
  Labels part;
  const Points pose = animseg_test::FoldStrip(rest, joints, angles, &part);
  PoseFeatureSelection selection = All();
  PoseFeatureValues values;
  ASSERT_TRUE(ComputePoseFeatures(rest, pose, F, selection, values).IsOk());
  const double expected[3] = { 0.0, 0.4, 0.7 };
  const double sign[3] = { 0.0, 1.0, -1.0 };
  for (int v = 0; v < rest.rows(); ++v)
  {
    if (part[v] < 0)
    {
      // On a joint line: an area-weighted blend of the two parts.
      continue;
    }
    EXPECT_NEAR(values.RotationAngle[v], expected[part[v]], 1e-12) << "vertex " << v;
    EXPECT_NEAR(values.Stretch[v], 0.0, 1e-12);
    const Eigen::Vector3d w = values.RotationVector.row(v).transpose();
    EXPECT_LT((w - sign[part[v]] * expected[part[v]] * Eigen::Vector3d::UnitY()).norm(), 1e-12);
  }
  // A joint vertex lies strictly between the angles of its two parts.
  for (int v = 0; v < rest.rows(); ++v)
  {
    if (rest(v, 0) == 9.0)
    {
      EXPECT_GT(values.RotationAngle[v], 0.0);
      EXPECT_LT(values.RotationAngle[v], 0.4);
    }
  }
}

TEST(PoseFeatures, PerVertexIsTheRestAreaWeightedMean)
{
  Points rest;
  Triangles F;
  animseg_test::MakeBumpyGrid(5, 5, rest, F);
  Points pose = rest;
  for (Eigen::Index v = 0; v < pose.rows(); ++v)
  {
    pose(v, 2) += 0.2 * pose(v, 0) * pose(v, 0) - 0.1 * pose(v, 1);
  }
  PoseFeatureValues values;
  ASSERT_TRUE(ComputePoseFeatures(rest, pose, F, All(), values).IsOk());
  const Eigen::VectorXd areas = TriangleAreas(rest, F);
  for (int v = 0; v < rest.rows(); ++v)
  {
    double sum = 0.0, weight = 0.0;
    for (int f = 0; f < F.rows(); ++f)
    {
      if (F(f, 0) == v || F(f, 1) == v || F(f, 2) == v)
      {
        sum += areas[f] * values.TriangleStretch[f];
        weight += areas[f];
      }
    }
    EXPECT_NEAR(values.Stretch[v], sum / weight, 1e-12);
  }
}

TEST(PoseFeatures, SelectionControlsOutputs)
{
  Points rest;
  Triangles F;
  animseg_test::MakeBumpyGrid(4, 4, rest, F);
  PoseFeatureValues values;
  PoseFeatureSelection selection; // defaults: angle only, no per-triangle values
  ASSERT_TRUE(ComputePoseFeatures(rest, rest, F, selection, values).IsOk());
  EXPECT_EQ(values.RotationAngle.size(), rest.rows());
  EXPECT_EQ(values.RotationVector.rows(), 0);
  EXPECT_EQ(values.Stretch.size(), 0);
  EXPECT_EQ(values.Displacement.rows(), 0);
  EXPECT_EQ(values.TriangleRotationAngle.size(), 0);
  EXPECT_LT(values.RotationAngle.cwiseAbs().maxCoeff(), 1e-12) << "rest against itself";
}

TEST(PoseFeatures, ThreadCountDoesNotChangeResults)
{
  Points rest;
  Triangles F;
  animseg_test::MakeBumpyGrid(40, 30, rest, F);
  PoseList poses;
  for (int p = 0; p < 5; ++p)
  {
    Points pose = rest;
    for (Eigen::Index v = 0; v < pose.rows(); ++v)
    {
      pose(v, 2) += 0.05 * (p + 1) * std::sin(0.3 * pose(v, 0) * (p + 1));
      pose(v, 1) += 0.02 * p * pose(v, 0);
    }
    poses.push_back(pose);
  }
  PoseFeatureRest restData;
  ASSERT_TRUE(restData.Build(rest, F).IsOk());
  PoseFeatureValues one, two;
  ASSERT_TRUE(ComputePoseFeatures(restData, poses[3], All(), one, 1).IsOk());
  ASSERT_TRUE(ComputePoseFeatures(restData, poses[3], All(), two, 2).IsOk());
  ExpectIdentical(one, two);
  std::vector<PoseFeatureValues> many1, many2;
  ASSERT_TRUE(ComputePoseFeaturesForPoses(restData, poses, All(), many1, 1).IsOk());
  ASSERT_TRUE(ComputePoseFeaturesForPoses(restData, poses, All(), many2, 2).IsOk());
  ASSERT_EQ(many1.size(), poses.size());
  for (size_t p = 0; p < poses.size(); ++p)
  {
    ExpectIdentical(many1[p], many2[p]);
  }
  ExpectIdentical(many1[3], one);
}

TEST(PoseFeatures, Errors)
{
  Points rest;
  Triangles F;
  animseg_test::MakeBumpyGrid(4, 4, rest, F);
  PoseFeatureRest restData;
  ASSERT_TRUE(restData.Build(rest, F).IsOk());
  PoseFeatureValues values;
  const Status wrongCount =
    ComputePoseFeatures(restData, rest.topRows(10), PoseFeatureSelection(), values);
  ASSERT_FALSE(wrongCount.IsOk());
  EXPECT_NE(wrongCount.Message().find("10 vertices"), std::string::npos) << wrongCount.Message();

  Points nan = rest;
  nan(7, 0) = std::numeric_limits<double>::infinity();
  const Status nonFinite = ComputePoseFeatures(restData, nan, PoseFeatureSelection(), values);
  ASSERT_FALSE(nonFinite.IsOk());
  EXPECT_NE(nonFinite.Message().find("vertex 7 "), std::string::npos) << nonFinite.Message();

  PoseList poses = { rest, rest, nan };
  std::vector<PoseFeatureValues> many;
  const Status named = ComputePoseFeaturesForPoses(restData, poses, PoseFeatureSelection(), many, 2);
  ASSERT_FALSE(named.IsOk());
  EXPECT_EQ(named.Message().rfind("pose 2: ", 0), 0u) << named.Message();

  Points extra(rest.rows() + 1, 3);
  extra.topRows(rest.rows()) = rest;
  extra.row(rest.rows()) << 100.0, 100.0, 0.0;
  PoseFeatureRest unused;
  const Status unusedVertex = unused.Build(extra, F);
  ASSERT_FALSE(unusedVertex.IsOk());
  EXPECT_NE(unusedVertex.Message().find("used by no triangle"), std::string::npos);

  Points degenerate = rest;
  degenerate.row(F(0, 2)) = degenerate.row(F(0, 0));
  const Status zeroArea = ComputePoseFeatures(degenerate, rest, F, PoseFeatureSelection(), values);
  ASSERT_FALSE(zeroArea.IsOk());
  EXPECT_NE(zeroArea.Message().find("triangle 0 "), std::string::npos) << zeroArea.Message();
}

TEST(PoseFeatures, HorseGallopAnglesAreSane)
{
  const std::string dir = animseg_test::SharedDataDirectory();
  if (dir.empty())
  {
    GTEST_SKIP() << "shared data not found (ANIMSEG_SHARED_DATA)";
  }
  Points rest, frame;
  Triangles F, F2;
  if (!animseg_test::ReadObj(dir + "/horse-gallop/rest.obj", rest, F) ||
    !animseg_test::ReadObj(dir + "/horse-gallop/0001.obj", frame, F2))
  {
    GTEST_SKIP() << "horse-gallop not found in " << dir;
  }
  ASSERT_EQ(rest.rows(), 8431);
  ASSERT_EQ(F, F2);
  PoseFeatureValues values;
  ASSERT_TRUE(ComputePoseFeatures(rest, frame, F, All(), values, 2).IsOk());
  EXPECT_TRUE(values.RotationAngle.allFinite());
  EXPECT_GE(values.TriangleRotationAngle.minCoeff(), 0.0);
  EXPECT_LE(values.TriangleRotationAngle.maxCoeff(), M_PI + 1e-12);
  // PAPER-NOTES: rest.obj is far from every frame (median per-triangle rotation about 42 deg).
  std::vector<double> angles(values.TriangleRotationAngle.data(),
    values.TriangleRotationAngle.data() + values.TriangleRotationAngle.size());
  std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
  const double median = angles[angles.size() / 2] * 180.0 / M_PI;
  EXPECT_GT(median, 20.0);
  EXPECT_LT(median, 70.0);
  std::cout << "horse frame 1 vs rest: median triangle rotation " << median << " deg\n";
}
