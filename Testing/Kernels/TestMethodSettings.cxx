// MethodSettings: the defaults, the check of a choice (one message naming every fault), the word
// tables, and the resolution into each stage's parameters.
#include "animseg/MethodSettings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

using namespace animseg;

namespace
{
bool Contains(const Status& status, const std::string& text)
{
  return status.Message().find(text) != std::string::npos;
}

MethodStages Resolve(const MethodSettings& settings)
{
  MethodStages stages;
  const Status status = ResolveMethodSettings(settings, stages);
  EXPECT_TRUE(status) << status.Message();
  return stages;
}
} // namespace

TEST(MethodSettings, TheDefaultsAreValidAndResolveToTheDefaultMethod)
{
  const MethodSettings settings;
  EXPECT_TRUE(CheckMethodSettings(settings));
  const MethodStages stages = Resolve(settings);
  EXPECT_EQ(stages.Method, SegmentationMethod::Default);
  EXPECT_EQ(stages.Feature, ClusteringFeature::RotationVector);
  EXPECT_EQ(stages.Clustering.NumberOfClusters, 20);
  EXPECT_EQ(stages.Clustering.Method, PoseClusteringMethod::TopDown);
  EXPECT_EQ(stages.NumberOfSegments, MethodSettings::DefaultNumberOfSegments);
  EXPECT_EQ(stages.MergeCosts,
    (std::vector<MotionMergeCost>{ MotionMergeCost::Affine, MotionMergeCost::Rigid }));
  EXPECT_EQ(stages.Refinement.RefinementIterations, 10);
  EXPECT_EQ(stages.Refinement.TwoStageFactor, 2.0);
  EXPECT_EQ(stages.Refinement.MultiLevelFactor, 4.0);
  EXPECT_TRUE(stages.Refinement.MultiLevelRigidTreesOnly);
  EXPECT_TRUE(stages.Refinement.RegroupLastMerge);
  EXPECT_EQ(stages.Refinement.SpectralGroupingFactor, 8.0);
  EXPECT_EQ(stages.VertexTreeMemoryLimit, 64.0);
  EXPECT_FALSE(stages.Clean);
}

TEST(MethodSettings, TheFaithfulMethodCleansWithACountOrH)
{
  MethodSettings settings;
  settings.Method = SegmentationMethod::Faithful;
  MethodStages stages = Resolve(settings);
  EXPECT_EQ(stages.Feature, ClusteringFeature::RotationAngle);
  EXPECT_EQ(stages.Clustering.NumberOfClusters, 10);
  EXPECT_TRUE(stages.Clean);
  EXPECT_EQ(stages.NumberOfSegments, 18);
  EXPECT_TRUE(stages.MergeCosts.empty());
  settings.H = 0.3;
  stages = Resolve(settings);
  EXPECT_EQ(stages.NumberOfSegments, 0);
  EXPECT_EQ(stages.H, 0.3);
  settings.Mode = OverSegmentationMode::Variable;
  EXPECT_FALSE(Resolve(settings).Clean) << "variable mode: the per-pose segmentations";
  // Chosen values win over the method's.
  settings.Feature = ClusteringFeature::Stretch;
  settings.NumberOfClusters = 7;
  settings.ClusteringMethod = PoseClusteringMethod::RegionGrowing;
  stages = Resolve(settings);
  EXPECT_EQ(stages.Feature, ClusteringFeature::Stretch);
  EXPECT_EQ(stages.Clustering.NumberOfClusters, 7);
  EXPECT_EQ(stages.Clustering.Method, PoseClusteringMethod::RegionGrowing);
}

TEST(MethodSettings, TheMergeStageFollowsRefinementAndAlternatives)
{
  MethodSettings settings;
  settings.AlternativeGroupings = false;
  MethodStages stages = Resolve(settings);
  EXPECT_FALSE(stages.Refinement.MultiLevelRigidTreesOnly);
  EXPECT_FALSE(stages.Refinement.RegroupLastMerge);
  EXPECT_EQ(stages.Refinement.SpectralGroupingFactor, 1.0);
  EXPECT_EQ(stages.Refinement.MultiLevelFactor, 4.0);
  // Without refinement: the affine tree's cut, no trees from single vertices.
  settings.NumberOfRefinementIterations = 0;
  stages = Resolve(settings);
  EXPECT_EQ(stages.MergeCosts, std::vector<MotionMergeCost>{ MotionMergeCost::Affine });
  EXPECT_EQ(stages.VertexTreeMemoryLimit, 0.0);
  EXPECT_FALSE(stages.UsesVertexTrees(100, 48));
}

// The trees from single vertices: with refinement, when one tree's statistics fit the bound;
// without the pose stage the only initial segmentation is single vertices.
TEST(MethodSettings, TreesFromSingleVerticesOnSmallMeshesOnly)
{
  const double perVertex48 = VertexTreeStatisticsMiB(1, 48);
  MethodSettings settings;
  const MethodStages stages = Resolve(settings);
  const int largest48 = static_cast<int>(settings.VertexTreeMemoryLimit / perVertex48);
  EXPECT_TRUE(stages.UsesVertexTrees(8431, 48));   // horse-gallop
  EXPECT_FALSE(stages.UsesVertexTrees(42321, 48)); // elephant-gallop
  EXPECT_TRUE(stages.UsesVertexTrees(largest48, 48));
  EXPECT_FALSE(stages.UsesVertexTrees(largest48 + 1, 48));
  EXPECT_FALSE(stages.UsesVertexTrees(8431, 480)); // more poses, more memory
  const Labels initial = Labels::Constant(5, 3);
  const std::vector<Labels> initials = stages.InitialSegmentations(initial, 48);
  ASSERT_EQ(initials.size(), 2u);
  EXPECT_EQ(initials[0], initial);
  EXPECT_EQ(initials[1], SingleVertexLabels(5));

  settings.VertexTreeMemoryLimit = 0.0;
  EXPECT_EQ(Resolve(settings).InitialSegmentations(initial, 48).size(), 1u);
  settings.VertexTreeMemoryLimit = 256.0;
  EXPECT_TRUE(Resolve(settings).UsesVertexTrees(42321, 48));
  settings.UsePoseStage = false;
  const std::vector<Labels> fromVertices = Resolve(settings).InitialSegmentations(initial, 48);
  ASSERT_EQ(fromVertices.size(), 1u);
  EXPECT_EQ(fromVertices[0], SingleVertexLabels(5));
}

TEST(MethodSettings, ContradictionsAndRangesInOneMessage)
{
  MethodSettings settings;
  settings.H = 0.3;
  settings.NumberOfSegments = 10;
  settings.Mode = OverSegmentationMode::Variable;
  settings.NumberOfClusters = -1;
  settings.NumberOfRefinementIterations = -2;
  settings.VertexTreeMemoryLimit = std::numeric_limits<double>::quiet_NaN();
  const Status status = CheckMethodSettings(settings);
  ASSERT_FALSE(status);
  EXPECT_TRUE(Contains(status, "H is a parameter of the faithful method")) << status.Message();
  EXPECT_TRUE(Contains(status, "give either H or NumberOfSegments, not both"));
  EXPECT_TRUE(Contains(status, "OverSegmentationMode variable needs the faithful method"));
  EXPECT_TRUE(Contains(status, "NumberOfClusters must be 0 (by method) or positive, got -1"));
  EXPECT_TRUE(Contains(status, "NumberOfRefinementIterations must be in [0, 100000], got -2"));
  EXPECT_TRUE(Contains(status, "VertexTreeMemoryLimit must be 0 or more MiB, got nan"));
  EXPECT_EQ(status.Message().find('\n'), std::string::npos) << "one line";
  MethodStages stages;
  EXPECT_FALSE(ResolveMethodSettings(settings, stages));

  MethodSettings faithful;
  faithful.Method = SegmentationMethod::Faithful;
  faithful.H = 1.5;
  faithful.UsePoseStage = false;
  const Status faults = CheckMethodSettings(faithful);
  EXPECT_TRUE(Contains(faults, "H must be in [0, 1], got 1.5")) << faults.Message();
  EXPECT_TRUE(Contains(faults, "UsePoseStage: the faithful method always runs the pose stage"));
  faithful.H.reset();
  faithful.UsePoseStage = true;
  faithful.NumberOfSegments = 0;
  EXPECT_TRUE(Contains(CheckMethodSettings(faithful), "NumberOfSegments must be at least 1"));

  // Values cast from out-of-range ints name the setting and its words.
  MethodSettings cast;
  cast.Method = static_cast<SegmentationMethod>(7);
  EXPECT_TRUE(
    Contains(CheckMethodSettings(cast), "Method must be one of default, faithful, got 7"));
}

TEST(MethodSettings, MessagesUseTheFrontDoorsNames)
{
  MethodSettingNames names;
  names.H = "--h";
  names.Method = "--method";
  names.NumberOfSegments = "--segments";
  MethodSettings settings;
  settings.H = 0.5;
  const Status status = CheckMethodSettings(settings, names);
  EXPECT_EQ(status.Message(), "--h is a parameter of the faithful method (--method faithful); the "
                              "default method needs --segments >= 1");
}

TEST(MethodSettings, ThePoseAtATimePathTakesLessChoices)
{
  MethodSettings settings;
  EXPECT_TRUE(CheckStreamedMethodSettings(settings));
  settings.Feature = ClusteringFeature::RotationAngle;
  settings.Mode = OverSegmentationMode::RealTime;
  EXPECT_TRUE(CheckStreamedMethodSettings(settings));
  EXPECT_EQ(StreamedFeature(Resolve(settings).Feature), RealTimeFeature::RotationAngle);
  settings.Feature = ClusteringFeature::Displacement;
  settings.UsePoseStage = false;
  const Status status = CheckStreamedMethodSettings(settings);
  EXPECT_TRUE(Contains(status, "clusters the rotation angle or vector")) << status.Message();
  EXPECT_TRUE(Contains(status, "needs the pose stage"));
  MethodSettings variable;
  variable.Method = SegmentationMethod::Faithful;
  variable.Mode = OverSegmentationMode::Variable;
  EXPECT_TRUE(CheckMethodSettings(variable));
  EXPECT_TRUE(Contains(CheckStreamedMethodSettings(variable), "one over-segmentation"));
}

TEST(MethodSettings, WordTablesParseAndName)
{
  SegmentationMethod method = SegmentationMethod::Default;
  EXPECT_TRUE(MethodWords().Parse("--method", "faithful", method));
  EXPECT_EQ(method, SegmentationMethod::Faithful);
  const Status unknown = MethodWords().Parse("--method", "magic", method);
  EXPECT_EQ(unknown.Message(), "--method must be one of default, faithful, got 'magic'");
  EXPECT_EQ(FeatureWords().Join("|"), "auto|angle|vector|stretch|displacement");
  EXPECT_EQ(ClusteringWords().Join("|"), "topdown|region");
  EXPECT_EQ(ModeWords().Join("|"), "offline|realtime|variable");
  EXPECT_STREQ(FeatureWords().Word(ClusteringFeature::ByMethod), "auto");
  EXPECT_EQ(FeatureWords().Word(static_cast<ClusteringFeature>(9)), nullptr);
  int value = -1;
  EXPECT_TRUE(ParseSettingWord("mode", "variable", value));
  EXPECT_EQ(value, static_cast<int>(OverSegmentationMode::Variable));
  EXPECT_TRUE(ParseSettingWord("clustering", "region", value));
  EXPECT_EQ(value, static_cast<int>(PoseClusteringMethod::RegionGrowing));
  EXPECT_TRUE(Contains(ParseSettingWord("feature", "colour", value), "feature must be one of"));
  EXPECT_FALSE(ParseSettingWord("speed", "fast", value));
}
