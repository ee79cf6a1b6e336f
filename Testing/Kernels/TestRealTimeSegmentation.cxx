// The streaming real-time mode: the same over-segmentation and per-pose clusters as the offline
// kernels, for any batch size and thread count; bad input is an error and adds nothing.
#include "animseg/RealTimeSegmentation.h"
#include "animseg/SyntheticAnimation.h"

#include "KernelTestUtilities.h"

#include <gtest/gtest.h>

#include <limits>

using namespace animseg;

namespace
{
/// The offline stages on all poses at once: features, clusterings, over-segmentation.
void Offline(const Points& rest, const Triangles& faces, const PoseList& poses,
  RealTimeFeature feature, const PoseClusteringParameters& parameters,
  std::vector<Labels>& clusters, Labels& segments)
{
  PoseFeatureRest featureRest;
  ASSERT_TRUE(featureRest.Build(rest, faces));
  PoseFeatureSelection selection;
  selection.RotationAngle = feature == RealTimeFeature::RotationAngle;
  selection.RotationVector = feature == RealTimeFeature::RotationVector;
  std::vector<PoseFeatureValues> values;
  ASSERT_TRUE(ComputePoseFeaturesForPoses(featureRest, poses, selection, values));
  std::vector<Eigen::MatrixXd> features;
  std::vector<Eigen::VectorXd> weights;
  for (size_t p = 0; p < poses.size(); ++p)
  {
    features.push_back(feature == RealTimeFeature::RotationAngle
        ? Eigen::MatrixXd(values[p].RotationAngle)
        : Eigen::MatrixXd(values[p].RotationVector));
    weights.push_back(VertexAreas(poses[p], faces));
  }
  PoseClusteringTopology topology;
  ASSERT_TRUE(topology.Build(static_cast<int>(rest.rows()), faces));
  std::vector<int> counts;
  ASSERT_TRUE(ClusterPoses(topology, features, weights, parameters, clusters, counts));
  int count = 0;
  ASSERT_TRUE(ComputeOverSegmentation(topology.GetAdjacency(), clusters, segments, count));
}

SyntheticAnimation Quadruped()
{
  SyntheticAnimationParameters parameters;
  parameters.NumberOfPoses = 7;
  parameters.Resolution = 10;
  parameters.NoiseAmplitude = 0.02;
  SyntheticAnimation animation;
  EXPECT_TRUE(GenerateSyntheticAnimation(parameters, animation));
  return animation;
}
} // namespace

TEST(RealTimeSegmentation, EqualsTheOfflineStagesForAnyBatchAndThreadCount)
{
  const SyntheticAnimation a = Quadruped();
  for (const RealTimeFeature feature :
    { RealTimeFeature::RotationAngle, RealTimeFeature::RotationVector })
  {
    for (const PoseClusteringMethod method :
      { PoseClusteringMethod::TopDown, PoseClusteringMethod::RegionGrowing })
    {
      PoseClusteringParameters parameters;
      parameters.Method = method;
      parameters.NumberOfClusters = 8;
      std::vector<Labels> clusters;
      Labels segments;
      Offline(a.Rest, a.Faces, a.Poses, feature, parameters, clusters, segments);
      for (const int batch : { 1, 2, 3 })
      {
        for (const int threads : { 1, 2 })
        {
          SCOPED_TRACE("batch " + std::to_string(batch) + ", threads " + std::to_string(threads));
          RealTimeSegmentation stream;
          ASSERT_TRUE(stream.Initialize(a.Rest, a.Faces, feature, parameters));
          for (size_t p = 0; p < a.Poses.size(); p += static_cast<size_t>(batch))
          {
            if (batch == 1)
            {
              ASSERT_TRUE(stream.AddPose(a.Poses[p], threads));
              continue;
            }
            const size_t end = std::min(a.Poses.size(), p + static_cast<size_t>(batch));
            const PoseList arrived(a.Poses.begin() + static_cast<std::ptrdiff_t>(p),
              a.Poses.begin() + static_cast<std::ptrdiff_t>(end));
            ASSERT_TRUE(stream.AddPoses(arrived, threads));
          }
          ASSERT_EQ(stream.NumberOfPoses(), static_cast<int>(a.Poses.size()));
          for (int p = 0; p < stream.NumberOfPoses(); ++p)
          {
            EXPECT_EQ(stream.PoseClusters(p), clusters[static_cast<size_t>(p)]) << "pose " << p;
          }
          EXPECT_EQ(stream.Segments(), segments);
        }
      }
    }
  }
}

TEST(RealTimeSegmentation, EachPoseOnlyRefinesTheSegmentation)
{
  // Adding a pose can only split segments: every new segment lies inside one earlier segment.
  const SyntheticAnimation a = Quadruped();
  PoseClusteringParameters parameters;
  RealTimeSegmentation stream;
  ASSERT_TRUE(stream.Initialize(a.Rest, a.Faces, RealTimeFeature::RotationAngle, parameters));
  Labels previous = Labels::Zero(a.Rest.rows());
  int previousCount = 1;
  for (const Points& pose : a.Poses)
  {
    ASSERT_TRUE(stream.AddPose(pose));
    const Labels& now = stream.Segments();
    std::map<int, int> parent;
    for (Eigen::Index v = 0; v < now.size(); ++v)
    {
      const auto [it, inserted] = parent.emplace(now[v], previous[v]);
      EXPECT_EQ(it->second, previous[v]) << "segment " << now[v] << " straddles two earlier ones";
    }
    EXPECT_GE(stream.NumberOfSegments(), previousCount);
    previous = now;
    previousCount = stream.NumberOfSegments();
  }
}

TEST(RealTimeSegmentation, BadInputIsAnErrorAndAddsNothing)
{
  const SyntheticAnimation a = Quadruped();
  RealTimeSegmentation stream;
  EXPECT_FALSE(stream.AddPose(a.Poses[0]));
  PoseClusteringParameters parameters;
  parameters.NumberOfClusters = 0;
  EXPECT_FALSE(stream.Initialize(a.Rest, a.Faces, RealTimeFeature::RotationAngle, parameters));
  parameters.NumberOfClusters = 6;
  ASSERT_TRUE(stream.Initialize(a.Rest, a.Faces, RealTimeFeature::RotationAngle, parameters));
  ASSERT_TRUE(stream.AddPose(a.Poses[0]));
  Points broken = a.Poses[1];
  broken(4, 1) = std::numeric_limits<double>::quiet_NaN();
  const Status status = stream.AddPoses({ a.Poses[1], broken, a.Poses[2] });
  ASSERT_FALSE(status);
  EXPECT_NE(status.Message().find("pose 1: vertex 4 has a non-finite coordinate"),
    std::string::npos)
    << status.Message();
  EXPECT_EQ(stream.NumberOfPoses(), 1) << "all or none";
  Points small = a.Poses[1].topRows(10);
  EXPECT_FALSE(stream.AddPose(small));
  EXPECT_EQ(stream.NumberOfPoses(), 1);
}

TEST(RealTimeSegmentation, HorseGallopEqualsOffline)
{
  Points rest;
  Triangles faces;
  PoseList frames;
  if (!animseg_test::ReadHorseGallop(rest, faces, frames))
  {
    GTEST_SKIP() << "ANIMSEG_SHARED_DATA is not set or horse-gallop is absent";
  }
  PoseClusteringParameters parameters;
  std::vector<Labels> clusters;
  Labels segments;
  Offline(rest, faces, frames, RealTimeFeature::RotationAngle, parameters, clusters, segments);
  RealTimeSegmentation stream;
  ASSERT_TRUE(stream.Initialize(rest, faces, RealTimeFeature::RotationAngle, parameters));
  for (size_t p = 0; p < frames.size(); p += 2)
  {
    ASSERT_TRUE(stream.AddPoses({ frames[p], frames[p + 1] }, 2));
  }
  EXPECT_EQ(stream.Segments(), segments);
  // The paper's horse configuration over-segments into hundreds of pieces (816 measured by the
  // benchmark with 10 clusters per pose and 48 poses).
  EXPECT_GT(stream.NumberOfSegments(), 100);
}
