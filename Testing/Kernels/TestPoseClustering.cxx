#include "animseg/PoseClustering.h"
#include "animseg/PoseFeatures.h"

#include "ArticulatedTestMeshes.h"
#include "KernelTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace animseg;

namespace
{
const PoseClusteringMethod Methods[] = { PoseClusteringMethod::TopDown,
  PoseClusteringMethod::RegionGrowing };

const char* Name(PoseClusteringMethod method)
{
  return method == PoseClusteringMethod::TopDown ? "TopDown" : "RegionGrowing";
}

PoseClusteringParameters Parameters(PoseClusteringMethod method, int k, std::uint32_t seed = 0)
{
  PoseClusteringParameters parameters;
  parameters.Method = method;
  parameters.NumberOfClusters = k;
  parameters.Seed = seed;
  return parameters;
}

/// Checks the contract: ids 0..m-1, m == expected, every cluster connected.
void ExpectValidClustering(const PoseClusteringTopology& topology, const Labels& labels,
  int reported, int expected, const std::string& what)
{
  int count = 0;
  std::string why;
  EXPECT_TRUE(animseg_test::AllClustersConnected(topology.GetAdjacency(), labels, count, &why))
    << what << ": " << why;
  EXPECT_EQ(count, reported) << what;
  EXPECT_EQ(reported, expected) << what;
}

/// A 4-part folded strip: rest, pose, angle feature and the true part per vertex (-1 on joints).
struct FoldedStrip
{
  Points Rest, Pose;
  Triangles F;
  Labels Part;
  PoseFeatureValues Values;
};

FoldedStrip MakeFoldedStrip(const std::vector<double>& angles)
{
  FoldedStrip strip;
  animseg_test::MakeGrid(48, 6, strip.Rest, strip.F);
  strip.Pose = animseg_test::FoldStrip(strip.Rest, { 11.0, 23.0, 35.0 }, angles, &strip.Part);
  PoseFeatureSelection selection;
  selection.RotationVector = true;
  EXPECT_TRUE(ComputePoseFeatures(strip.Rest, strip.Pose, strip.F, selection, strip.Values).IsOk());
  return strip;
}

/// Number of clusters that contain vertices of two or more true parts (joint vertices ignored).
int StraddlingClusters(const Labels& labels, const Labels& part)
{
  std::map<int, std::set<int>> parts;
  for (Eigen::Index v = 0; v < labels.size(); ++v)
  {
    if (part[v] >= 0)
    {
      parts[labels[v]].insert(part[v]);
    }
  }
  int straddling = 0;
  for (const auto& entry : parts)
  {
    straddling += entry.second.size() > 1 ? 1 : 0;
  }
  return straddling;
}
} // namespace

TEST(PoseClustering, TwoConstantHalvesAreRecovered)
{
  Points points;
  Triangles F;
  animseg_test::MakeGrid(20, 8, points, F);
  PoseClusteringTopology topology;
  ASSERT_TRUE(topology.Build(static_cast<int>(points.rows()), F).IsOk());
  Eigen::VectorXd feature(points.rows());
  for (Eigen::Index v = 0; v < points.rows(); ++v)
  {
    feature[v] = points(v, 0) < 10.0 ? 0.1 : 0.9;
  }
  const Eigen::VectorXd weights = VertexAreas(points, F);
  for (const PoseClusteringMethod method : Methods)
  {
    Labels labels;
    int m = 0;
    ASSERT_TRUE(ClusterPose(topology, feature, weights, Parameters(method, 2), labels, m).IsOk());
    ExpectValidClustering(topology, labels, m, 2, Name(method));
    for (Eigen::Index v = 0; v < points.rows(); ++v)
    {
      EXPECT_EQ(labels[v], points(v, 0) < 10.0 ? 0 : 1) << Name(method) << " vertex " << v;
    }
  }
}

TEST(PoseClustering, ClustersAreConnectedWithExactCount)
{
  Points points;
  Triangles F;
  animseg_test::MakeBumpyGrid(30, 20, points, F);
  PoseClusteringTopology topology;
  ASSERT_TRUE(topology.Build(static_cast<int>(points.rows()), F).IsOk());
  // A noisy feature: smooth trend plus a deterministic high-frequency term (islands galore).
  Eigen::MatrixXd feature(points.rows(), 3);
  for (Eigen::Index v = 0; v < points.rows(); ++v)
  {
    const double x = points(v, 0), y = points(v, 1);
    feature(v, 0) = std::sin(0.2 * x) + 0.3 * std::sin(37.0 * x * y + 1.0);
    feature(v, 1) = std::cos(0.15 * y) + 0.3 * std::cos(53.0 * x + 11.0 * y);
    feature(v, 2) = 0.1 * x * y / 600.0;
  }
  const Eigen::VectorXd weights = VertexAreas(points, F);
  for (const PoseClusteringMethod method : Methods)
  {
    for (const int k : { 1, 2, 3, 7, 10, 25, 60 })
    {
      for (const int d : { 1, 3 })
      {
        Labels labels;
        int m = 0;
        const Eigen::MatrixXd f = feature.leftCols(d);
        ASSERT_TRUE(ClusterPose(topology, f, weights, Parameters(method, k), labels, m).IsOk());
        ExpectValidClustering(topology, labels, m, k,
          std::string(Name(method)) + " k=" + std::to_string(k) + " d=" + std::to_string(d));
      }
    }
  }
}

TEST(PoseClustering, ConstantFeatureStillGivesConnectedClusters)
{
  Points points;
  Triangles F;
  animseg_test::MakeGrid(15, 10, points, F);
  PoseClusteringTopology topology;
  ASSERT_TRUE(topology.Build(static_cast<int>(points.rows()), F).IsOk());
  const Eigen::VectorXd feature = Eigen::VectorXd::Constant(points.rows(), 0.25);
  for (const PoseClusteringMethod method : Methods)
  {
    Labels labels;
    int m = 0;
    ASSERT_TRUE(ClusterPose(topology, feature, Eigen::VectorXd(), Parameters(method, 7), labels, m)
                  .IsOk());
    ExpectValidClustering(topology, labels, m, 7, Name(method));
  }
}

TEST(PoseClustering, EveryComponentGetsAtLeastOneCluster)
{
  Points points;
  Triangles F;
  animseg_test::MakeTwoGrids(6, 5, points, F);
  PoseClusteringTopology topology;
  ASSERT_TRUE(topology.Build(static_cast<int>(points.rows()), F).IsOk());
  ASSERT_EQ(topology.NumberOfComponents(), 2);
  Eigen::VectorXd feature(points.rows());
  for (Eigen::Index v = 0; v < points.rows(); ++v)
  {
    feature[v] = std::sin(points(v, 0)); // similar values on both grids
  }
  const Eigen::VectorXd weights = VertexAreas(points, F);
  for (const PoseClusteringMethod method : Methods)
  {
    for (const int k : { 1, 2, 5 })
    {
      Labels labels;
      int m = 0;
      ASSERT_TRUE(ClusterPose(topology, feature, weights, Parameters(method, k), labels, m).IsOk());
      ExpectValidClustering(topology, labels, m, std::max(k, 2),
        std::string(Name(method)) + " k=" + std::to_string(k));
      // No cluster spans both components (connectedness implies it; check it directly too).
      std::map<int, std::set<int>> components;
      for (Eigen::Index v = 0; v < points.rows(); ++v)
      {
        components[labels[v]].insert(topology.GetComponents()[v]);
      }
      for (const auto& entry : components)
      {
        EXPECT_EQ(entry.second.size(), 1u);
      }
    }
  }
}

TEST(PoseClustering, ClustersNeverStraddleDifferentlyMovingParts)
{
  // Parts rotate by 0, 0.5, 1.2 and 0.3 rad (cumulative folds 0.5, 0.7, -0.9).
  const FoldedStrip strip = MakeFoldedStrip({ 0.5, 0.7, -0.9 });
  PoseClusteringTopology topology;
  ASSERT_TRUE(topology.Build(static_cast<int>(strip.Rest.rows()), strip.F).IsOk());
  const Eigen::VectorXd weights = VertexAreas(strip.Pose, strip.F);
  for (const PoseClusteringMethod method : Methods)
  {
    for (const int k : { 4, 6, 10 })
    {
      for (const bool vector : { false, true })
      {
        Labels labels;
        int m = 0;
        const Eigen::MatrixXd feature = vector ? Eigen::MatrixXd(strip.Values.RotationVector)
                                               : Eigen::MatrixXd(strip.Values.RotationAngle);
        ASSERT_TRUE(
          ClusterPose(topology, feature, weights, Parameters(method, k), labels, m).IsOk());
        const std::string what = std::string(Name(method)) + " k=" + std::to_string(k) +
          (vector ? " vector" : " angle");
        ExpectValidClustering(topology, labels, m, k, what);
        EXPECT_EQ(StraddlingClusters(labels, strip.Part), 0) << what;
      }
    }
  }
}

TEST(PoseClustering, RotationVectorSeparatesEqualAnglesAboutDifferentAxes)
{
  // Fold +0.6 then -1.2: parts 1 and 2 both rotate by 0.6 rad, about +y and -y. The angle cannot
  // tell them apart, the rotation vector's principal direction can.
  const FoldedStrip strip = MakeFoldedStrip({ 0.6, -1.2, 0.0 });
  PoseClusteringTopology topology;
  ASSERT_TRUE(topology.Build(static_cast<int>(strip.Rest.rows()), strip.F).IsOk());
  const Eigen::VectorXd weights = VertexAreas(strip.Pose, strip.F);
  Labels labels;
  int m = 0;
  const Eigen::MatrixXd feature(strip.Values.RotationVector);
  ASSERT_TRUE(ClusterPose(topology, feature, weights,
    Parameters(PoseClusteringMethod::TopDown, 3), labels, m).IsOk());
  ExpectValidClustering(topology, labels, m, 3, "TopDown vector");
  // Parts 0 and 3 do not move (part 3's fold is 0, so parts 2 and 3 share a motion): relabel.
  Labels motion = strip.Part;
  for (Eigen::Index v = 0; v < motion.size(); ++v)
  {
    if (motion[v] == 3)
    {
      motion[v] = 2;
    }
  }
  EXPECT_EQ(StraddlingClusters(labels, motion), 0);
}

TEST(PoseClustering, DeterministicForSeedAndThreads)
{
  Points points;
  Triangles F;
  animseg_test::MakeBumpyGrid(40, 25, points, F);
  PoseClusteringTopology topology;
  ASSERT_TRUE(topology.Build(static_cast<int>(points.rows()), F).IsOk());
  std::vector<Eigen::MatrixXd> features;
  for (int p = 0; p < 6; ++p)
  {
    Eigen::MatrixXd f(points.rows(), 1);
    for (Eigen::Index v = 0; v < points.rows(); ++v)
    {
      f(v, 0) = std::sin(0.1 * (p + 1) * points(v, 0)) * std::cos(0.13 * points(v, 1) + p);
    }
    features.push_back(f);
  }
  const std::vector<Eigen::VectorXd> weights = { VertexAreas(points, F) };
  for (const PoseClusteringMethod method : Methods)
  {
    std::vector<Labels> a, b, c;
    std::vector<int> ma, mb, mc;
    ASSERT_TRUE(ClusterPoses(topology, features, weights, Parameters(method, 9, 7), a, ma, 1).IsOk());
    ASSERT_TRUE(ClusterPoses(topology, features, weights, Parameters(method, 9, 7), b, mb, 2).IsOk());
    ASSERT_TRUE(ClusterPoses(topology, features, weights, Parameters(method, 9, 8), c, mc, 2).IsOk());
    for (size_t p = 0; p < features.size(); ++p)
    {
      EXPECT_EQ(a[p], b[p]) << Name(method) << " pose " << p;
      EXPECT_EQ(ma[p], 9);
      ExpectValidClustering(topology, c[p], mc[p], 9, std::string(Name(method)) + " seed 8");
      Labels single;
      int m = 0;
      ASSERT_TRUE(
        ClusterPose(topology, features[p], weights[0], Parameters(method, 9, 7), single, m).IsOk());
      EXPECT_EQ(single, a[p]);
    }
  }
}

// The vertex-major overload (a VTK array's layout, read in place) gives the Eigen overload's
// clusters, for a scalar and a vector feature and both methods, and names bad input.
TEST(PoseClustering, VertexMajorFeatureGivesTheSameClusters)
{
  const FoldedStrip strip = MakeFoldedStrip({ 0.5, -0.8, 1.1 });
  PoseClusteringTopology topology;
  ASSERT_TRUE(topology.Build(static_cast<int>(strip.Rest.rows()), strip.F).IsOk());
  const Eigen::VectorXd weights = VertexAreas(strip.Pose, strip.F);
  const Eigen::MatrixXd vector = strip.Values.RotationVector; // #V by 3, column-major
  const Eigen::MatrixXd scalar = vector.rowwise().norm();
  for (const Eigen::MatrixXd* feature : { &scalar, &vector })
  {
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> vertexMajor =
      *feature;
    for (const PoseClusteringMethod method : Methods)
    {
      Labels expected, found;
      int expectedCount = 0, foundCount = 0;
      ASSERT_TRUE(ClusterPose(
        topology, *feature, weights, Parameters(method, 7), expected, expectedCount).IsOk());
      ASSERT_TRUE(ClusterPose(topology, vertexMajor.data(), static_cast<int>(feature->cols()),
        weights, Parameters(method, 7), found, foundCount).IsOk());
      EXPECT_EQ(found, expected) << Name(method) << ", d = " << feature->cols();
      EXPECT_EQ(foundCount, expectedCount);
    }
  }
  Labels labels;
  int m = 0;
  const PoseClusteringParameters parameters = Parameters(PoseClusteringMethod::TopDown, 2);
  EXPECT_FALSE(ClusterPose(topology, nullptr, 3, weights, parameters, labels, m).IsOk());
  EXPECT_FALSE(ClusterPose(topology, vector.data(), 0, weights, parameters, labels, m).IsOk());
  std::vector<double> withNan(static_cast<size_t>(vector.size()), 0.25);
  withNan[3 * 5 + 1] = std::nan("");
  const Status status = ClusterPose(topology, withNan.data(), 3, weights, parameters, labels, m);
  ASSERT_FALSE(status.IsOk());
  EXPECT_NE(status.Message().find("vertex 5 is not finite"), std::string::npos) << status.Message();
}

TEST(PoseClustering, Errors)
{
  Points points;
  Triangles F;
  animseg_test::MakeGrid(4, 3, points, F);
  PoseClusteringTopology topology;
  ASSERT_TRUE(topology.Build(12, F).IsOk());
  Eigen::VectorXd feature = Eigen::VectorXd::LinSpaced(12, 0.0, 1.0);
  Labels labels;
  int m = 0;
  auto message = [&](const Eigen::MatrixXd& f, const Eigen::VectorXd& w,
                   const PoseClusteringParameters& p) {
    const Status status = ClusterPose(topology, f, w, p, labels, m);
    EXPECT_FALSE(status.IsOk());
    return status.Message();
  };
  for (const PoseClusteringMethod method : Methods)
  {
    EXPECT_NE(message(feature, {}, Parameters(method, 0)).find("at least 1"), std::string::npos);
    EXPECT_NE(message(feature, {}, Parameters(method, 13)).find("more clusters (13) than vertices (12)"),
      std::string::npos);
    PoseClusteringParameters noIterations = Parameters(method, 2);
    noIterations.NumberOfIterations = 0;
    EXPECT_NE(message(feature, {}, noIterations).find("iterations"), std::string::npos);
    Eigen::VectorXd nan = feature;
    nan[5] = std::nan("");
    EXPECT_NE(message(nan, {}, Parameters(method, 2)).find("vertex 5 is not finite"),
      std::string::npos);
    EXPECT_NE(message(feature.head(5), {}, Parameters(method, 2)).find("5 by 1"), std::string::npos);
    Eigen::VectorXd badWeights = Eigen::VectorXd::Ones(12);
    badWeights[3] = 0.0;
    EXPECT_NE(message(feature, badWeights, Parameters(method, 2)).find("vertex 3"), std::string::npos);
    // K == #V is allowed: every vertex its own cluster.
    ASSERT_TRUE(ClusterPose(topology, feature, {}, Parameters(method, 12), labels, m).IsOk());
    EXPECT_EQ(m, 12);
  }
  std::vector<Labels> many;
  std::vector<int> counts;
  const Eigen::VectorXd nan = Eigen::VectorXd::Constant(12, std::nan(""));
  const Status named = ClusterPoses(topology, { feature, feature, nan }, {},
    Parameters(PoseClusteringMethod::TopDown, 2), many, counts, 2);
  ASSERT_FALSE(named.IsOk());
  EXPECT_EQ(named.Message().rfind("pose 2: ", 0), 0u) << named.Message();
}

TEST(PoseClustering, HorseGallopClustersAreConnected)
{
  const std::string dir = animseg_test::SharedDataDirectory();
  if (dir.empty())
  {
    GTEST_SKIP() << "shared data not found (ANIMSEG_SHARED_DATA)";
  }
  Points rest;
  Triangles F;
  if (!animseg_test::ReadObj(dir + "/horse-gallop/rest.obj", rest, F))
  {
    GTEST_SKIP() << "horse-gallop not found in " << dir;
  }
  PoseList poses;
  for (const char* name : { "0001.obj", "0013.obj", "0025.obj", "0037.obj" })
  {
    Points pose;
    Triangles F2;
    ASSERT_TRUE(animseg_test::ReadObj(dir + "/horse-gallop/" + name, pose, F2));
    poses.push_back(pose);
  }
  PoseFeatureRest restData;
  ASSERT_TRUE(restData.Build(rest, F).IsOk());
  PoseFeatureSelection selection;
  selection.RotationVector = true;
  std::vector<PoseFeatureValues> values;
  ASSERT_TRUE(ComputePoseFeaturesForPoses(restData, poses, selection, values, 2).IsOk());
  PoseClusteringTopology topology;
  ASSERT_TRUE(topology.Build(static_cast<int>(rest.rows()), F).IsOk());
  const int components = topology.NumberOfComponents();
  std::vector<Eigen::MatrixXd> angle, vector;
  std::vector<Eigen::VectorXd> weights;
  for (size_t p = 0; p < poses.size(); ++p)
  {
    angle.emplace_back(values[p].RotationAngle);
    vector.emplace_back(values[p].RotationVector);
    weights.push_back(VertexAreas(poses[p], F));
  }
  for (const PoseClusteringMethod method : Methods)
  {
    for (const auto* features : { &angle, &vector })
    {
      std::vector<Labels> labels;
      std::vector<int> counts;
      ASSERT_TRUE(
        ClusterPoses(topology, *features, weights, Parameters(method, 10), labels, counts, 2).IsOk());
      for (size_t p = 0; p < poses.size(); ++p)
      {
        ExpectValidClustering(topology, labels[p], counts[p], std::max(10, components),
          std::string(Name(method)) + " horse pose " + std::to_string(p));
        // No starved cluster (a seed that keeps only itself): every cluster has >= 10 vertices.
        std::vector<int> sizes(static_cast<size_t>(counts[p]), 0);
        for (Eigen::Index v = 0; v < labels[p].size(); ++v)
        {
          ++sizes[labels[p][v]];
        }
        EXPECT_GE(*std::min_element(sizes.begin(), sizes.end()), 10)
          << Name(method) << " horse pose " << p;
      }
    }
  }
}
