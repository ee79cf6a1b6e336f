// vtkAnimSegSegmentation: the whole pipeline with its two presets, on the synthetic animation.
#include "FilterTestUtilities.h"

#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSyntheticAnimationSource.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include "animseg/MeshTopology.h"
#include "animseg/MethodSettings.h"
#include "animseg/PartitionComparison.h"
#include "vtkAnimSegEigen.h"

#include <set>

namespace
{
animseg::Labels PointLabels(vtkDataObject* series, int pose, const char* name)
{
  vtkPolyData* p = vtkAnimSegPoseSeries::GetPose(series, pose);
  vtkDataArray* array = p ? p->GetPointData()->GetArray(name) : nullptr;
  return array ? vtkAnimSegEigen::ToLabels(array) : animseg::Labels();
}

/// Number of segments, checking that each is connected on the mesh.
int CountConnectedSegments(vtkDataObject* series, const animseg::Labels& labels)
{
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, 0);
  const animseg::VertexAdjacency adjacency = animseg::BuildVertexAdjacency(
    static_cast<int>(pose->GetNumberOfPoints()), vtkAnimSegEigen::ToTriangles(pose));
  animseg::Labels components;
  const int pieces = animseg::ConnectedComponents(
    adjacency, [&](int u, int v) { return labels[u] == labels[v]; }, components);
  const int segments = static_cast<int>(std::set<int>(labels.data(), labels.data() + labels.size()).size());
  EXPECT_EQ(pieces, segments) << "a segment is not connected";
  return segments;
}

struct Fixture
{
  vtkNew<vtkAnimSegSyntheticAnimationSource> Source;
  vtkNew<vtkAnimSegSegmentation> Segmentation;
  Fixture()
  {
    this->Source->SetNumberOfPoses(12);
    this->Segmentation->SetInputConnection(0, this->Source->GetOutputPort(0));
    this->Segmentation->SetRestPoseConnection(this->Source->GetOutputPort(1));
  }
  vtkDataObject* Output() { return this->Segmentation->GetOutputDataObject(0); }
};

double StageSeconds(vtkAnimSegSegmentation* segmentation, const std::string& name)
{
  for (int i = 0; i < segmentation->GetNumberOfStages(); ++i)
  {
    if (name == segmentation->GetStageName(i))
    {
      return segmentation->GetStageSeconds(i);
    }
  }
  return -1.0;
}
} // namespace

TEST(Segmentation, DefaultMethodRecoversTheTruePartsExactly)
{
  Fixture f;
  f.Segmentation->SetNumberOfSegments(f.Source->GetNumberOfParts());
  f.Segmentation->Update();
  const animseg::Labels segments = PointLabels(f.Output(), 0, "SegmentId");
  const animseg::Labels truth = PointLabels(f.Output(), 0, "TruePartId");
  ASSERT_EQ(segments.size(), truth.size());
  EXPECT_EQ(CountConnectedSegments(f.Output(), segments), f.Source->GetNumberOfParts());
  EXPECT_GE(animseg::AdjustedRandIndex(segments, truth), 0.95);
  EXPECT_EQ(f.Segmentation->GetReachedSegments(), f.Source->GetNumberOfParts());
  // One SegmentId array object shared by every pose; PoseClusterId per pose.
  vtkPolyData* first = vtkAnimSegPoseSeries::GetPose(f.Output(), 0);
  vtkPolyData* last = vtkAnimSegPoseSeries::GetPose(f.Output(), 11);
  EXPECT_EQ(first->GetPointData()->GetArray("SegmentId"), last->GetPointData()->GetArray("SegmentId"));
  EXPECT_NE(first->GetPointData()->GetArray("PoseClusterId"), nullptr);
}

TEST(Segmentation, ChangingTheCountReExecutesOnlyTheLastStages)
{
  Fixture f;
  f.Segmentation->SetNumberOfSegments(8);
  f.Segmentation->Update();
  EXPECT_GT(StageSeconds(f.Segmentation, "clustering"), 0.0);
  for (int count : { 12, 5, 8 })
  {
    f.Segmentation->SetNumberOfSegments(count);
    f.Segmentation->Update();
    EXPECT_EQ(StageSeconds(f.Segmentation, "feature"), 0.0) << count;
    EXPECT_EQ(StageSeconds(f.Segmentation, "clustering"), 0.0) << count;
    EXPECT_EQ(StageSeconds(f.Segmentation, "over-segmentation"), 0.0) << count;
    EXPECT_EQ(CountConnectedSegments(f.Output(), PointLabels(f.Output(), 0, "SegmentId")), count);
  }
}

TEST(Segmentation, FaithfulMethodUsesHOrTheNearestCount)
{
  Fixture f;
  f.Segmentation->SetMethodToFaithful();
  f.Segmentation->SetNumberOfSegments(0);
  f.Segmentation->SetH(0.3);
  f.Segmentation->Update();
  EXPECT_DOUBLE_EQ(f.Segmentation->GetUsedH(), 0.3);
  const int atH = CountConnectedSegments(f.Output(), PointLabels(f.Output(), 0, "SegmentId"));
  EXPECT_EQ(atH, f.Segmentation->GetReachedSegments());
  EXPECT_LE(atH, f.Segmentation->GetNumberOfOverSegments());

  f.Segmentation->SetNumberOfSegments(atH);
  f.Segmentation->Update();
  EXPECT_EQ(f.Segmentation->GetReachedSegments(), atH);
  EXPECT_EQ(StageSeconds(f.Segmentation, "clustering"), 0.0);
}

TEST(Segmentation, VariableModeGivesOneSegmentationPerPose)
{
  Fixture f;
  f.Segmentation->SetMethodToFaithful();
  f.Segmentation->SetOverSegmentationModeToVariable();
  f.Segmentation->Update();
  vtkPolyData* first = vtkAnimSegPoseSeries::GetPose(f.Output(), 0);
  vtkPolyData* second = vtkAnimSegPoseSeries::GetPose(f.Output(), 1);
  ASSERT_NE(first->GetPointData()->GetArray("SegmentId"), nullptr);
  EXPECT_NE(first->GetPointData()->GetArray("SegmentId"), second->GetPointData()->GetArray("SegmentId"));
}

TEST(Segmentation, SameResultForOneAndTwoThreads)
{
  animseg::Labels results[2];
  for (int threads : { 1, 2 })
  {
    Fixture f;
    f.Segmentation->SetNumberOfThreads(threads);
    f.Segmentation->SetNumberOfSegments(9);
    f.Segmentation->Update();
    results[threads - 1] = PointLabels(f.Output(), 0, "SegmentId");
  }
  EXPECT_EQ(results[0], results[1]);
}

TEST(Segmentation, MergesFromSingleVerticesWithoutThePoseStage)
{
  Fixture f;
  f.Source->SetResolution(8);
  f.Segmentation->SetUsePoseStage(false);
  f.Segmentation->SetNumberOfSegments(f.Source->GetNumberOfParts());
  f.Segmentation->Update();
  const animseg::Labels segments = PointLabels(f.Output(), 0, "SegmentId");
  EXPECT_EQ(CountConnectedSegments(f.Output(), segments), f.Source->GetNumberOfParts());
  EXPECT_EQ(f.Segmentation->GetNumberOfOverSegments(), -1);
  EXPECT_GE(animseg::AdjustedRandIndex(segments, PointLabels(f.Output(), 0, "TruePartId")), 0.9);
}

TEST(Segmentation, ReportsAStageErrorOnce)
{
  Fixture f;
  f.Segmentation->SetNumberOfClusters(100000); // more clusters than vertices
  animseg_test::ErrorCatcher errors(f.Segmentation);
  f.Segmentation->Update();
  EXPECT_NE(errors.Message().find("clustering"), std::string::npos) << errors.Message();
}

TEST(Segmentation, ContradictorySettingsFailWithOneMessage)
{
  Fixture f;
  f.Segmentation->SetOverSegmentationModeToVariable(); // with the Default method
  f.Segmentation->SetNumberOfRefinementIterations(-1);
  animseg_test::ErrorCatcher errors(f.Segmentation);
  f.Segmentation->Update();
  const std::string message = errors.Message();
  EXPECT_NE(message.find("OverSegmentationMode variable needs the faithful method"),
    std::string::npos)
    << message;
  EXPECT_NE(message.find("NumberOfRefinementIterations must be in [0, 100000], got -1"),
    std::string::npos)
    << message;
  EXPECT_NE(message.find(f.Segmentation->CheckSettings()), std::string::npos) << "one message";
  f.Segmentation->SetMethodToFaithful();
  f.Segmentation->SetNumberOfRefinementIterations(10);
  EXPECT_EQ(f.Segmentation->CheckSettings(), "");
}

TEST(Segmentation, SettingsAsTheKernelStruct)
{
  vtkNew<vtkAnimSegSegmentation> segmentation;
  const animseg::MethodSettings defaults = segmentation->GetSettings();
  EXPECT_EQ(defaults.Method, animseg::SegmentationMethod::Default);
  EXPECT_EQ(
    defaults.NumberOfSegments.value_or(0), animseg::MethodSettings::DefaultNumberOfSegments);
  EXPECT_FALSE(defaults.H.has_value());
  animseg::MethodSettings faithful;
  faithful.Method = animseg::SegmentationMethod::Faithful;
  faithful.H = 0.25;
  faithful.Mode = animseg::OverSegmentationMode::RealTime;
  faithful.ClusteringMethod = animseg::PoseClusteringMethod::RegionGrowing;
  segmentation->SetSettings(faithful);
  EXPECT_EQ(segmentation->GetMethod(), vtkAnimSegSegmentation::FAITHFUL);
  EXPECT_EQ(segmentation->GetNumberOfSegments(), 0) << "h chosen: the cleaning uses H";
  EXPECT_EQ(segmentation->GetH(), 0.25);
  EXPECT_EQ(segmentation->GetOverSegmentationMode(), vtkAnimSegSegmentation::REAL_TIME);
  EXPECT_EQ(segmentation->GetClusteringMethod(), vtkAnimSegSegmentation::REGION_GROWING);
  const animseg::MethodSettings back = segmentation->GetSettings();
  EXPECT_EQ(back.H.value_or(-1.0), 0.25);
  EXPECT_FALSE(back.NumberOfSegments.has_value());
  EXPECT_EQ(back.Mode, faithful.Mode);
}
