#include "vtkAnimSegPoseClustering.h"
#include "vtkAnimSegPoseFeature.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegEigen.h"
#include "vtkAnimSegSequenceReader.h"

#include "FilterTestUtilities.h"
#include "ArticulatedTestMeshes.h"
#include "KernelTestUtilities.h"

#include "animseg/MeshTopology.h"
#include "animseg/SyntheticAnimation.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <sys/stat.h>

namespace
{
struct MessageCatcher
{
  std::string Errors;
  vtkNew<vtkCallbackCommand> Callback;
  explicit MessageCatcher(vtkObject* object)
  {
    this->Callback->SetClientData(&this->Errors);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
      *static_cast<std::string*>(clientData) += static_cast<const char*>(callData);
    });
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  }
};

/// A small animation: a bumpy grid moved by a different rigid motion in each pose (pose 0 is
/// the rest pose itself).
struct RigidAnimation
{
  animseg::Points Rest;
  animseg::Triangles F;
  animseg::PoseList Frames;
  std::vector<double> Angles;
  vtkSmartPointer<vtkMultiBlockDataSet> Series;
};

RigidAnimation MakeRigidAnimation(int poses)
{
  RigidAnimation a;
  animseg_test::MakeGrid(12, 9, a.Rest, a.F);
  for (Eigen::Index v = 0; v < a.Rest.rows(); ++v)
  {
    a.Rest(v, 2) = 0.3 * std::sin(0.7 * a.Rest(v, 0)) * std::cos(0.5 * a.Rest(v, 1));
  }
  for (int p = 0; p < poses; ++p)
  {
    const double angle = 0.15 * p;
    const Eigen::Matrix3d R =
      Eigen::AngleAxisd(angle, Eigen::Vector3d(1.0, p, 2.0).normalized()).toRotationMatrix();
    a.Frames.push_back(
      animseg_test::RigidlyMoved(a.Rest, R, Eigen::Vector3d(0.1 * p, -0.2 * p, 0.3)));
    a.Angles.push_back(angle);
  }
  a.Series = animseg_test::MakeSeries(a.Frames, a.F);
  return a;
}

vtkMultiBlockDataSet* Execute(vtkAnimSegPoseSeriesAlgorithm* filter, vtkDataObject* input)
{
  filter->SetInputDataObject(0, input);
  filter->Update();
  return vtkMultiBlockDataSet::SafeDownCast(filter->GetOutputDataObject(0));
}

/// Number of connected pieces of the labels minus the number of labels (0 when all connected).
int ExtraPieces(const animseg::VertexAdjacency& adjacency, const animseg::Labels& labels)
{
  animseg::Labels pieces;
  const int count = animseg::ConnectedComponents(
    adjacency, [&](int u, int v) { return labels[u] == labels[v]; }, pieces);
  return count - (labels.maxCoeff() + 1);
}
} // namespace

TEST(PoseFeatureFilter, ArraysOnEveryPoseAndInputUntouched)
{
  RigidAnimation a = MakeRigidAnimation(5);
  const auto before = animseg_test::SnapshotCoordinates(a.Series);
  const auto arraysBefore = animseg_test::PointArrayCounts(a.Series);
  vtkNew<vtkAnimSegPoseFeature> feature;
  EXPECT_TRUE(feature->GetComputeRotationAngle());
  EXPECT_FALSE(feature->GetComputeRotationVector());
  EXPECT_STREQ(feature->GetRotationAngleArrayName(), "RotationAngle");
  vtkMultiBlockDataSet* out = Execute(feature, a.Series);
  ASSERT_NE(out, nullptr);
  std::vector<vtkPolyData*> leaves = vtkAnimSegPoseSeries::CollectPoses(out);
  ASSERT_EQ(leaves.size(), 5u);
  for (size_t p = 0; p < leaves.size(); ++p)
  {
    vtkDataArray* angle = leaves[p]->GetPointData()->GetArray("RotationAngle");
    ASSERT_NE(angle, nullptr) << "pose " << p;
    EXPECT_EQ(angle->GetNumberOfComponents(), 1);
    EXPECT_EQ(angle->GetNumberOfTuples(), a.Rest.rows());
    EXPECT_EQ(leaves[p]->GetPointData()->GetArray("RotationVector"), nullptr);
    EXPECT_EQ(leaves[p]->GetCellData()->GetArray("RotationAngle"), nullptr);
    for (vtkIdType v = 0; v < angle->GetNumberOfTuples(); ++v)
    {
      EXPECT_NEAR(angle->GetComponent(v, 0), a.Angles[p], 1e-9) << "rest = pose 0";
    }
  }
  // All features, with cell arrays and custom names.
  feature->ComputeRotationVectorOn();
  feature->ComputeStretchOn();
  feature->ComputeDisplacementOn();
  feature->ComputeCellFeaturesOn();
  feature->SetStretchArrayName("MyStretch");
  out = Execute(feature, a.Series);
  leaves = vtkAnimSegPoseSeries::CollectPoses(out);
  ASSERT_EQ(leaves.size(), 5u);
  const struct
  {
    const char* Name;
    int Components;
    bool Cell;
  } expected[] = { { "RotationAngle", 1, true }, { "RotationVector", 3, true },
    { "MyStretch", 1, true }, { "Displacement", 3, false } };
  for (size_t p = 0; p < leaves.size(); ++p)
  {
    for (const auto& e : expected)
    {
      vtkDataArray* array = leaves[p]->GetPointData()->GetArray(e.Name);
      ASSERT_NE(array, nullptr) << e.Name;
      EXPECT_EQ(array->GetNumberOfComponents(), e.Components) << e.Name;
      EXPECT_EQ(array->GetNumberOfTuples(), a.Rest.rows()) << e.Name;
      vtkDataArray* cells = leaves[p]->GetCellData()->GetArray(e.Name);
      EXPECT_EQ(cells != nullptr, e.Cell) << e.Name;
      if (cells)
      {
        EXPECT_EQ(cells->GetNumberOfTuples(), a.F.rows());
        EXPECT_EQ(cells->GetNumberOfComponents(), e.Components);
      }
    }
    vtkDataArray* stretch = leaves[p]->GetPointData()->GetArray("MyStretch");
    for (vtkIdType v = 0; v < stretch->GetNumberOfTuples(); ++v)
    {
      EXPECT_NEAR(stretch->GetComponent(v, 0), 0.0, 1e-9) << "rigid motion";
    }
  }
  EXPECT_EQ(animseg_test::SnapshotCoordinates(a.Series), before);
  EXPECT_EQ(animseg_test::PointArrayCounts(a.Series), arraysBefore);
}

TEST(PoseFeatureFilter, RestPoseChoice)
{
  RigidAnimation a = MakeRigidAnimation(4);
  vtkNew<vtkAnimSegPoseFeature> feature;
  feature->SetRestPoseIndex(2);
  vtkMultiBlockDataSet* out = Execute(feature, a.Series);
  ASSERT_NE(out, nullptr);
  vtkDataArray* own = vtkAnimSegPoseSeries::GetPose(out, 2)->GetPointData()->GetArray("RotationAngle");
  EXPECT_LT(own->GetRange(0)[1], 1e-9) << "the rest pose against itself";
  // A separate rest pose on port 1 (the unmoved grid).
  vtkSmartPointer<vtkPolyData> rest = animseg_test::MakePose(a.Rest, a.F);
  feature->SetRestPoseData(rest);
  out = Execute(feature, a.Series);
  ASSERT_NE(out, nullptr);
  vtkDataArray* angle = vtkAnimSegPoseSeries::GetPose(out, 3)->GetPointData()->GetArray("RotationAngle");
  EXPECT_NEAR(angle->GetComponent(7, 0), a.Angles[3], 1e-9);
  // Out-of-range index without a port-1 rest pose: an error.
  vtkNew<vtkAnimSegPoseFeature> bad;
  MessageCatcher catcher(bad);
  bad->SetRestPoseIndex(9);
  Execute(bad, a.Series);
  EXPECT_NE(catcher.Errors.find("RestPoseIndex 9 is out of range"), std::string::npos) << catcher.Errors;
}

TEST(PoseFeatureFilter, Errors)
{
  RigidAnimation a = MakeRigidAnimation(3);
  {
    vtkNew<vtkAnimSegPoseFeature> feature;
    MessageCatcher catcher(feature);
    feature->ComputeRotationAngleOff();
    Execute(feature, a.Series);
    EXPECT_NE(catcher.Errors.find("no feature selected"), std::string::npos) << catcher.Errors;
  }
  {
    // A degenerate rest triangle: the validation names the rest pose and the triangle.
    animseg::Points degenerate = a.Rest;
    degenerate.row(a.F(4, 2)) = degenerate.row(a.F(4, 0));
    vtkNew<vtkAnimSegPoseFeature> feature;
    MessageCatcher catcher(feature);
    feature->SetRestPoseData(animseg_test::MakePose(degenerate, a.F));
    Execute(feature, a.Series);
    EXPECT_NE(catcher.Errors.find("rest pose"), std::string::npos) << catcher.Errors;
    EXPECT_NE(catcher.Errors.find("zero area"), std::string::npos) << catcher.Errors;
  }
  {
    vtkNew<vtkAnimSegPoseFeature> feature;
    MessageCatcher catcher(feature);
    feature->SetRotationAngleArrayName(nullptr);
    Execute(feature, a.Series);
    EXPECT_NE(catcher.Errors.find("RotationAngleArrayName is not set"), std::string::npos)
      << catcher.Errors;
  }
}

TEST(PoseFeatureFilter, PerPoseCaching)
{
  RigidAnimation a = MakeRigidAnimation(6);
  vtkNew<vtkAnimSegPoseFeature> feature;
  feature->SetNumberOfThreads(2);
  feature->SetInputDataObject(0, a.Series);
  feature->Update();
  EXPECT_EQ(feature->GetNumberOfPosesComputed(), 6);
  vtkSmartPointer<vtkDataArray> first3 = vtkAnimSegPoseSeries::GetPose(feature->GetOutputDataObject(0), 3)
                           ->GetPointData()
                           ->GetArray("RotationAngle");
  vtkSmartPointer<vtkDataArray> first4 = vtkAnimSegPoseSeries::GetPose(feature->GetOutputDataObject(0), 4)
                           ->GetPointData()
                           ->GetArray("RotationAngle");
  // Re-execution with nothing changed: nothing computed, the same arrays.
  feature->Modified();
  feature->Update();
  EXPECT_EQ(feature->GetNumberOfPosesComputed(), 0);
  EXPECT_EQ(vtkAnimSegPoseSeries::GetPose(feature->GetOutputDataObject(0), 3)
              ->GetPointData()
              ->GetArray("RotationAngle"),
    first3.Get());
  // Edit pose 4: only that pose is recomputed.
  vtkPolyData* pose4 = vtkAnimSegPoseSeries::GetPose(a.Series, 4);
  pose4->GetPoints()->SetPoint(0, 5.0, 5.0, 5.0);
  pose4->GetPoints()->Modified();
  a.Series->Modified();
  feature->Update();
  EXPECT_EQ(feature->GetNumberOfPosesComputed(), 1);
  vtkDataArray* after4 = vtkAnimSegPoseSeries::GetPose(feature->GetOutputDataObject(0), 4)
                           ->GetPointData()
                           ->GetArray("RotationAngle");
  EXPECT_NE(after4, first4.Get());
  EXPECT_GT(std::abs(after4->GetComponent(0, 0) - a.Angles[4]), 1e-3) << "vertex 0 moved";
  // Append two poses (the old leaves stay): two computed.
  vtkNew<vtkMultiBlockDataSet> longer;
  longer->SetNumberOfBlocks(8);
  for (unsigned int b = 0; b < 6; ++b)
  {
    longer->SetBlock(b, a.Series->GetBlock(b));
  }
  for (unsigned int b = 6; b < 8; ++b)
  {
    vtkSmartPointer<vtkPolyData> pose = animseg_test::MakePose(a.Frames[b - 5], a.F);
    pose->SetPolys(vtkAnimSegPoseSeries::GetPose(a.Series, 0)->GetPolys());
    longer->SetBlock(b, pose);
  }
  feature->SetInputDataObject(0, longer);
  feature->Update();
  EXPECT_EQ(feature->GetNumberOfPosesComputed(), 2);
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(feature->GetOutputDataObject(0)), 8);
  // A new setting invalidates everything.
  feature->ComputeStretchOn();
  feature->Update();
  EXPECT_EQ(feature->GetNumberOfPosesComputed(), 8);
  // A different rest pose too.
  feature->SetRestPoseIndex(1);
  feature->Update();
  EXPECT_EQ(feature->GetNumberOfPosesComputed(), 8);
}

TEST(PoseFeatureFilter, ThreadCountDoesNotChangeResults)
{
  animseg::SyntheticAnimationParameters parameters;
  parameters.NumberOfPoses = 6;
  parameters.Resolution = 12;
  animseg::SyntheticAnimation animation;
  ASSERT_TRUE(animseg::GenerateSyntheticAnimation(parameters, animation).IsOk());
  auto series = animseg_test::MakeSeries(animation.Poses, animation.Faces);
  auto rest = animseg_test::MakePose(animation.Rest, animation.Faces);
  std::vector<std::vector<double>> results[2];
  for (int t = 0; t < 2; ++t)
  {
    vtkNew<vtkAnimSegPoseFeature> feature;
    feature->SetNumberOfThreads(t + 1);
    feature->ComputeRotationVectorOn();
    feature->SetRestPoseData(rest);
    vtkMultiBlockDataSet* out = Execute(feature, series);
    ASSERT_NE(out, nullptr);
    for (vtkPolyData* leaf : vtkAnimSegPoseSeries::CollectPoses(out))
    {
      vtkDataArray* array = leaf->GetPointData()->GetArray("RotationVector");
      std::vector<double> values(static_cast<size_t>(3 * array->GetNumberOfTuples()));
      for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
      {
        array->GetTuple(i, values.data() + 3 * i);
      }
      results[t].push_back(values);
    }
  }
  EXPECT_EQ(results[0], results[1]);
}

TEST(PoseClusteringFilter, ClustersOnEveryPose)
{
  RigidAnimation a = MakeRigidAnimation(4);
  // Make the features vary: fold the strip instead of moving it rigidly.
  animseg::Points flat;
  animseg::Triangles F;
  animseg_test::MakeGrid(30, 5, flat, F);
  animseg::PoseList frames;
  for (int p = 0; p < 4; ++p)
  {
    frames.push_back(animseg_test::FoldStrip(flat, { 9.0, 19.0 }, { 0.3 * (p + 1), -0.2 * p }));
  }
  auto series = animseg_test::MakeSeries(frames, F);
  vtkNew<vtkAnimSegPoseFeature> feature;
  feature->SetRestPoseData(animseg_test::MakePose(flat, F));
  feature->ComputeRotationVectorOn();
  vtkNew<vtkAnimSegPoseClustering> clustering;
  EXPECT_EQ(clustering->GetNumberOfClusters(), 10);
  EXPECT_EQ(clustering->GetNumberOfIterations(), 5);
  EXPECT_EQ(clustering->GetMethod(), vtkAnimSegPoseClustering::TOP_DOWN);
  EXPECT_STREQ(clustering->GetFeatureArrayName(), "RotationAngle");
  EXPECT_STREQ(clustering->GetClusterIdArrayName(), "PoseClusterId");
  clustering->SetInputConnection(feature->GetOutputPort());
  feature->SetInputDataObject(0, series);
  const animseg::VertexAdjacency adjacency =
    animseg::BuildVertexAdjacency(static_cast<int>(flat.rows()), F);
  for (const int method : { 0, 1 })
  {
    for (const char* name : { "RotationAngle", "RotationVector" })
    {
      clustering->SetMethod(method);
      clustering->SetFeatureArrayName(name);
      clustering->SetNumberOfClusters(6);
      clustering->Update();
      auto* out = vtkMultiBlockDataSet::SafeDownCast(clustering->GetOutputDataObject(0));
      ASSERT_NE(out, nullptr);
      const std::vector<vtkPolyData*> leaves = vtkAnimSegPoseSeries::CollectPoses(out);
      ASSERT_EQ(leaves.size(), 4u);
      for (size_t p = 0; p < leaves.size(); ++p)
      {
        auto* ids = vtkIntArray::SafeDownCast(leaves[p]->GetPointData()->GetArray("PoseClusterId"));
        ASSERT_NE(ids, nullptr);
        ASSERT_EQ(ids->GetNumberOfTuples(), flat.rows());
        EXPECT_NE(leaves[p]->GetPointData()->GetArray(name), nullptr) << "the feature passes through";
        vtkDataArray* count = leaves[p]->GetFieldData()->GetArray("NumberOfClusters");
        ASSERT_NE(count, nullptr);
        EXPECT_EQ(count->GetComponent(0, 0), 6.0);
        animseg::Labels labels = vtkAnimSegEigen::ToLabels(ids);
        EXPECT_EQ(labels.minCoeff(), 0);
        EXPECT_EQ(labels.maxCoeff(), 5);
        EXPECT_EQ(ExtraPieces(adjacency, labels), 0) << "method " << method << " pose " << p;
      }
    }
  }
  // The input series of the clustering (the feature output) is not modified.
  auto* featureOut = vtkMultiBlockDataSet::SafeDownCast(feature->GetOutputDataObject(0));
  EXPECT_EQ(vtkAnimSegPoseSeries::GetPose(featureOut, 0)->GetPointData()->GetArray("PoseClusterId"),
    nullptr);
  (void)a;
}

TEST(PoseClusteringFilter, ThreadCountDoesNotChangeResults)
{
  animseg::SyntheticAnimationParameters parameters;
  parameters.NumberOfPoses = 5;
  parameters.Resolution = 12;
  animseg::SyntheticAnimation animation;
  ASSERT_TRUE(animseg::GenerateSyntheticAnimation(parameters, animation).IsOk());
  auto series = animseg_test::MakeSeries(animation.Poses, animation.Faces);
  vtkNew<vtkAnimSegPoseFeature> feature;
  feature->SetRestPoseData(animseg_test::MakePose(animation.Rest, animation.Faces));
  feature->SetInputDataObject(0, series);
  for (const int method : { 0, 1 })
  {
    std::vector<animseg::Labels> results[2];
    for (int t = 0; t < 2; ++t)
    {
      vtkNew<vtkAnimSegPoseClustering> clustering;
      clustering->SetInputConnection(feature->GetOutputPort());
      clustering->SetMethod(method);
      clustering->SetSeed(3);
      clustering->SetNumberOfThreads(t + 1);
      clustering->Update();
      for (vtkPolyData* leaf :
        vtkAnimSegPoseSeries::CollectPoses(clustering->GetOutputDataObject(0)))
      {
        results[t].push_back(
          vtkAnimSegEigen::ToLabels(leaf->GetPointData()->GetArray("PoseClusterId")));
      }
    }
    ASSERT_EQ(results[0].size(), 5u);
    EXPECT_EQ(results[0], results[1]) << "method " << method;
  }
}

TEST(PoseClusteringFilter, Errors)
{
  RigidAnimation a = MakeRigidAnimation(3);
  {
    vtkNew<vtkAnimSegPoseClustering> clustering;
    MessageCatcher catcher(clustering);
    Execute(clustering, a.Series);
    EXPECT_NE(catcher.Errors.find("pose 0"), std::string::npos) << catcher.Errors;
    EXPECT_NE(catcher.Errors.find("no point array 'RotationAngle'"), std::string::npos)
      << catcher.Errors;
  }
  vtkNew<vtkAnimSegPoseFeature> feature;
  feature->ComputeDisplacementOn();
  feature->ComputeCellFeaturesOn();
  vtkMultiBlockDataSet* withFeatures = Execute(feature, a.Series);
  ASSERT_NE(withFeatures, nullptr);
  {
    // A 2-component array on pose 1.
    vtkNew<vtkMultiBlockDataSet> copy;
    copy->ShallowCopy(withFeatures);
    vtkNew<vtkDoubleArray> two;
    two->SetName("Two");
    two->SetNumberOfComponents(2);
    two->SetNumberOfTuples(a.Rest.rows());
    two->Fill(0.0);
    for (int p = 0; p < 3; ++p)
    {
      vtkAnimSegPoseSeries::GetPose(copy, p)->GetPointData()->AddArray(two);
    }
    vtkNew<vtkAnimSegPoseClustering> clustering;
    MessageCatcher catcher(clustering);
    clustering->SetFeatureArrayName("Two");
    Execute(clustering, copy);
    EXPECT_NE(catcher.Errors.find("has 2 components, expected 1"), std::string::npos)
      << catcher.Errors;
  }
  {
    vtkNew<vtkAnimSegPoseClustering> clustering;
    MessageCatcher catcher(clustering);
    clustering->SetNumberOfClusters(100000);
    Execute(clustering, withFeatures);
    EXPECT_NE(catcher.Errors.find("more than the 108 vertices"), std::string::npos)
      << catcher.Errors;
  }
  {
    // A non-finite feature value.
    vtkNew<vtkMultiBlockDataSet> copy;
    copy->ShallowCopy(withFeatures);
    vtkNew<vtkDoubleArray> nan;
    nan->SetName("Nan");
    nan->SetNumberOfTuples(a.Rest.rows());
    nan->Fill(1.0);
    nan->SetValue(17, std::nan(""));
    vtkAnimSegPoseSeries::GetPose(copy, 2)->GetPointData()->AddArray(nan);
    vtkNew<vtkDoubleArray> ok;
    ok->DeepCopy(nan);
    ok->SetValue(17, 1.0);
    vtkAnimSegPoseSeries::GetPose(copy, 0)->GetPointData()->AddArray(ok);
    vtkAnimSegPoseSeries::GetPose(copy, 1)->GetPointData()->AddArray(ok);
    vtkNew<vtkAnimSegPoseClustering> clustering;
    MessageCatcher catcher(clustering);
    clustering->SetFeatureArrayName("Nan");
    Execute(clustering, copy);
    EXPECT_NE(catcher.Errors.find("pose 2"), std::string::npos) << catcher.Errors;
    EXPECT_NE(catcher.Errors.find("vertex 17 is not finite"), std::string::npos) << catcher.Errors;
  }
}

TEST(PoseClusteringFilter, PerPoseCachingThroughThePipeline)
{
  RigidAnimation a = MakeRigidAnimation(5);
  // Add a non-rigid bump to every pose so that features vary over the mesh.
  for (int p = 0; p < 5; ++p)
  {
    vtkPoints* points = vtkAnimSegPoseSeries::GetPose(a.Series, p)->GetPoints();
    for (vtkIdType v = 0; v < points->GetNumberOfPoints(); ++v)
    {
      double x[3];
      points->GetPoint(v, x);
      x[2] += 0.2 * std::sin(0.5 * v + p);
      points->SetPoint(v, x);
    }
    points->Modified();
  }
  vtkNew<vtkAnimSegPoseFeature> feature;
  feature->SetInputDataObject(0, a.Series);
  vtkNew<vtkAnimSegPoseClustering> clustering;
  clustering->SetInputConnection(feature->GetOutputPort());
  clustering->SetNumberOfClusters(4);
  clustering->Update();
  EXPECT_EQ(feature->GetNumberOfPosesComputed(), 5);
  EXPECT_EQ(clustering->GetNumberOfPosesComputed(), 5);
  // Editing pose 3 upstream recomputes one pose in each stage.
  vtkPoints* points = vtkAnimSegPoseSeries::GetPose(a.Series, 3)->GetPoints();
  points->SetPoint(10, 1.0, 2.0, 3.0);
  points->Modified();
  a.Series->Modified();
  clustering->Update();
  EXPECT_EQ(feature->GetNumberOfPosesComputed(), 1);
  EXPECT_EQ(clustering->GetNumberOfPosesComputed(), 1);
  // A clustering parameter recomputes every pose of the clustering only.
  const int featureRuns = feature->GetExecutionCount();
  clustering->SetNumberOfClusters(5);
  clustering->Update();
  EXPECT_EQ(feature->GetExecutionCount(), featureRuns);
  EXPECT_EQ(clustering->GetNumberOfPosesComputed(), 5);
  clustering->SetMethodToRegionGrowing();
  clustering->Update();
  EXPECT_EQ(clustering->GetNumberOfPosesComputed(), 5);
  clustering->Modified();
  clustering->Update();
  EXPECT_EQ(clustering->GetNumberOfPosesComputed(), 0);
}

class SyntheticStraddle : public ::testing::TestWithParam<animseg::SyntheticShape>
{
};

TEST_P(SyntheticStraddle, ClustersDoNotStraddleDifferentlyMovingParts)
{
  const bool chain = GetParam() == animseg::SyntheticShape::Chain;
  animseg::SyntheticAnimationParameters parameters;
  parameters.Shape = GetParam();
  parameters.NumberOfParts = chain ? 5 : 10;
  parameters.NumberOfPoses = 6;
  parameters.Resolution = 16;
  parameters.BlendWidth = 0.0;
  animseg::SyntheticAnimation animation;
  ASSERT_TRUE(animseg::GenerateSyntheticAnimation(parameters, animation).IsOk());
  auto series = animseg_test::MakeSeries(animation.Poses, animation.Faces);
  vtkNew<vtkAnimSegPoseFeature> feature;
  feature->SetRestPoseData(animseg_test::MakePose(animation.Rest, animation.Faces));
  feature->ComputeRotationVectorOn();
  feature->SetInputDataObject(0, series);
  vtkNew<vtkAnimSegPoseClustering> clustering;
  clustering->SetInputConnection(feature->GetOutputPort());
  clustering->SetFeatureArrayName("RotationVector");
  clustering->SetNumberOfClusters(2 * parameters.NumberOfParts);
  const int n = static_cast<int>(animation.Rest.rows());
  const animseg::VertexAdjacency adjacency = animseg::BuildVertexAdjacency(n, animation.Faces);
  const animseg::Labels& part = animation.TruePartId;
  // Vertices next to another part carry blended features (their triangles straddle the joint).
  std::vector<char> jointVertex(static_cast<size_t>(n), 0);
  for (int v = 0; v < n; ++v)
  {
    for (const int* it = adjacency.Begin(v); it != adjacency.End(v); ++it)
    {
      jointVertex[v] = jointVertex[v] || part[*it] != part[v];
    }
  }
  for (const int method : { 0, 1 })
  {
    clustering->SetMethod(method);
    clustering->Update();
    auto* out = vtkMultiBlockDataSet::SafeDownCast(clustering->GetOutputDataObject(0));
    ASSERT_NE(out, nullptr);
    const std::vector<vtkPolyData*> leaves = vtkAnimSegPoseSeries::CollectPoses(out);
    for (size_t p = 0; p < leaves.size(); ++p)
    {
      const animseg::Labels labels =
        vtkAnimSegEigen::ToLabels(leaves[p]->GetPointData()->GetArray("PoseClusterId"));
      EXPECT_EQ(ExtraPieces(adjacency, labels), 0);
      vtkDataArray* vectors = leaves[p]->GetPointData()->GetArray("RotationVector");
      // The rotation vector of each part in this pose (any non-joint vertex: parts are rigid).
      std::map<int, Eigen::Vector3d> motion;
      for (int v = 0; v < n; ++v)
      {
        if (!jointVertex[v] && !motion.count(part[v]))
        {
          double w[3];
          vectors->GetTuple(v, w);
          motion[part[v]] = Eigen::Vector3d(w[0], w[1], w[2]);
        }
      }
      std::map<int, std::set<int>> partsOf;
      for (int v = 0; v < n; ++v)
      {
        if (!jointVertex[v])
        {
          partsOf[labels[v]].insert(part[v]);
        }
      }
      for (const auto& entry : partsOf)
      {
        for (const int i : entry.second)
        {
          for (const int j : entry.second)
          {
            // Two parts in one cluster must have moved alike (rotation vectors within 0.1 rad).
            EXPECT_LT((motion[i] - motion[j]).norm(), 0.1)
              << "method " << method << " pose " << p << " cluster " << entry.first
              << " holds parts " << i << " and " << j;
          }
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(PoseClusteringFilter, SyntheticStraddle,
  ::testing::Values(animseg::SyntheticShape::Chain, animseg::SyntheticShape::Quadruped));

TEST(PoseClusteringFilter, RealAnimationsClustersConnected)
{
  const std::string dir = animseg_test::SharedDataDirectory();
  if (dir.empty())
  {
    GTEST_SKIP() << "shared data not found (ANIMSEG_SHARED_DATA)";
  }
  const struct
  {
    const char* Folder;
    int Vertices;
  } animations[] = { { "horse-gallop", 8431 }, { "elephant-gallop/elephant-gallop.pvd", 42321 } };
  int tested = 0;
  for (const auto& animation : animations)
  {
    const std::string path = dir + "/" + animation.Folder;
    struct stat info;
    if (stat(path.c_str(), &info) != 0)
    {
      continue;
    }
    vtkNew<vtkAnimSegSequenceReader> reader;
    reader->SetFileName(path.c_str());
    reader->SetStride(8);
    vtkNew<vtkAnimSegPoseFeature> feature;
    feature->SetInputConnection(0, reader->GetOutputPort(0));
    feature->SetRestPoseConnection(reader->GetOutputPort(1));
    feature->ComputeRotationVectorOn();
    vtkNew<vtkAnimSegPoseClustering> clustering;
    clustering->SetInputConnection(feature->GetOutputPort());
    clustering->Update();
    vtkPolyData* first = vtkAnimSegPoseSeries::GetPose(clustering->GetOutputDataObject(0), 0);
    ASSERT_NE(first, nullptr) << path;
    ASSERT_EQ(first->GetNumberOfPoints(), animation.Vertices);
    const animseg::Triangles F = vtkAnimSegEigen::ToTriangles(first);
    const animseg::VertexAdjacency adjacency = animseg::BuildVertexAdjacency(animation.Vertices, F);
    animseg::Labels components;
    const int componentCount = animseg::ConnectedComponents(adjacency, components);
    for (const int method : { 0, 1 })
    {
      for (const char* name : { "RotationAngle", "RotationVector" })
      {
        clustering->SetMethod(method);
        clustering->SetFeatureArrayName(name);
        clustering->Update();
        const std::vector<vtkPolyData*> leaves =
          vtkAnimSegPoseSeries::CollectPoses(clustering->GetOutputDataObject(0));
        ASSERT_EQ(leaves.size(), 6u) << "48 frames, stride 8";
        for (size_t p = 0; p < leaves.size(); ++p)
        {
          const animseg::Labels labels =
            vtkAnimSegEigen::ToLabels(leaves[p]->GetPointData()->GetArray("PoseClusterId"));
          EXPECT_EQ(labels.maxCoeff() + 1, std::max(10, componentCount)) << path;
          EXPECT_EQ(ExtraPieces(adjacency, labels), 0) << path << " method " << method << " " << name;
        }
      }
    }
    ++tested;
  }
  if (tested == 0)
  {
    GTEST_SKIP() << "neither horse-gallop nor elephant-gallop in " << dir;
  }
}
