#include "vtkAnimSegCleaning.h"
#include "vtkAnimSegCombineSegmentations.h"
#include "vtkAnimSegOverSegmentation.h"
#include "vtkAnimSegPoseClustering.h"
#include "vtkAnimSegPoseFeature.h"

#include "FilterTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTrivialProducer.h"

#include "animseg/MeshTopology.h"
#include "animseg/OverSegmentation.h"
#include "animseg/P2PCleaning.h"
#include "animseg/SegmentGraph.h"
#include "animseg/SyntheticAnimation.h"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <set>
#include <string>

namespace
{
/// Collects the error and warning messages an object reports.
struct MessageCatcher
{
  std::string Errors, Warnings;
  vtkNew<vtkCallbackCommand> ErrorCallback, WarningCallback;
  explicit MessageCatcher(vtkObject* object)
  {
    this->ErrorCallback->SetClientData(&this->Errors);
    this->WarningCallback->SetClientData(&this->Warnings);
    auto append = [](vtkObject*, unsigned long, void* clientData, void* callData) {
      *static_cast<std::string*>(clientData) += static_cast<const char*>(callData);
    };
    this->ErrorCallback->SetCallback(append);
    this->WarningCallback->SetCallback(append);
    object->AddObserver(vtkCommand::ErrorEvent, this->ErrorCallback);
    object->AddObserver(vtkCommand::WarningEvent, this->WarningCallback);
  }
};

struct Animation
{
  animseg::Points Rest;
  animseg::Triangles F;
  std::vector<animseg::Labels> Clusters;
  vtkSmartPointer<vtkMultiBlockDataSet> Series;
};

/// A perturbed grid, `poses` poses (all the same coordinates: only the labels matter here), with
/// Voronoi-like per-pose clusters attached as "PoseClusterId".
Animation MakeAnimation(int nx, int ny, int poses, int clusters, unsigned seed)
{
  Animation a;
  animseg_test::MakeGrid(nx, ny, a.Rest, a.F);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int v = 0; v < a.Rest.rows(); ++v)
  {
    a.Rest(v, 0) += 0.3 * (u(rng) - 0.5);
    a.Rest(v, 1) += 0.3 * (u(rng) - 0.5);
  }
  const int n = static_cast<int>(a.Rest.rows());
  for (int p = 0; p < poses; ++p)
  {
    std::vector<std::pair<double, double>> centres;
    for (int j = 0; j < clusters; ++j)
    {
      centres.emplace_back(u(rng) * nx, u(rng) * ny);
    }
    animseg::Labels l(n);
    for (int v = 0; v < n; ++v)
    {
      double best = 1e300;
      for (int j = 0; j < clusters; ++j)
      {
        const double dx = a.Rest(v, 0) - centres[static_cast<size_t>(j)].first;
        const double dy = a.Rest(v, 1) - centres[static_cast<size_t>(j)].second;
        if (dx * dx + dy * dy < best)
        {
          best = dx * dx + dy * dy;
          l[v] = j;
        }
      }
    }
    a.Clusters.push_back(l);
  }
  a.Series = animseg_test::MakeSeries(animseg::PoseList(static_cast<size_t>(poses), a.Rest), a.F);
  for (int p = 0; p < poses; ++p)
  {
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(a.Series, p);
    auto array = vtkSmartPointer<vtkIntArray>::New();
    array->SetName("PoseClusterId");
    array->SetNumberOfValues(n);
    for (int v = 0; v < n; ++v)
    {
      array->SetValue(v, a.Clusters[static_cast<size_t>(p)][v]);
    }
    pose->GetPointData()->AddArray(array);
  }
  return a;
}

vtkDataArray* Segments(vtkDataObject* series, int pose, const char* name = "SegmentId")
{
  vtkPolyData* leaf = vtkAnimSegPoseSeries::GetPose(series, pose);
  return leaf ? leaf->GetPointData()->GetArray(name) : nullptr;
}

animseg::Labels ToLabels(vtkDataArray* a)
{
  animseg::Labels l(a->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    l[i] = static_cast<int>(a->GetComponent(i, 0));
  }
  return l;
}

animseg::VertexAdjacency Adjacency(const Animation& a)
{
  return animseg::BuildVertexAdjacency(static_cast<int>(a.Rest.rows()), a.F);
}
} // namespace

TEST(OverSegmentationFilter, OfflineSharesOneArrayAndMatchesTheKernel)
{
  Animation a = MakeAnimation(30, 20, 6, 5, 1);
  const auto before = animseg_test::PointArrayCounts(a.Series);
  vtkNew<vtkAnimSegOverSegmentation> os;
  os->SetInputData(a.Series);
  os->Update();
  vtkMultiBlockDataSet* out = os->GetOutput();
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(out), 6);
  vtkDataArray* s0 = Segments(out, 0);
  ASSERT_NE(s0, nullptr);
  for (int p = 1; p < 6; ++p)
  {
    EXPECT_EQ(Segments(out, p), s0) << "one shared array object";
  }
  animseg::Labels expected;
  int count = 0;
  ASSERT_TRUE(animseg::ComputeOverSegmentation(Adjacency(a), a.Clusters, expected, count));
  EXPECT_EQ(os->GetNumberOfSegments(), count);
  EXPECT_GT(count, 10);
  EXPECT_TRUE((ToLabels(s0).array() == expected.array()).all());
  auto* fd = vtkIntArray::SafeDownCast(out->GetFieldData()->GetArray("NumberOfSegments"));
  ASSERT_NE(fd, nullptr);
  EXPECT_EQ(fd->GetValue(0), count);
  EXPECT_EQ(animseg_test::PointArrayCounts(a.Series), before) << "input untouched";
}

TEST(OverSegmentationFilter, RealTimeEqualsOfflineAndUpdatesOnlyChangedPoses)
{
  Animation a = MakeAnimation(30, 20, 6, 5, 2);
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(a.Series);
  vtkNew<vtkAnimSegOverSegmentation> rt;
  rt->SetModeToRealTime();
  rt->SetInputConnection(producer->GetOutputPort());
  rt->Update();
  EXPECT_EQ(rt->GetNumberOfPoseUpdates(), 6);
  vtkNew<vtkAnimSegOverSegmentation> off;
  off->SetInputConnection(producer->GetOutputPort());
  off->Update();
  EXPECT_EQ(rt->GetNumberOfSegments(), off->GetNumberOfSegments());
  EXPECT_TRUE((ToLabels(Segments(rt->GetOutput(), 0)).array() ==
    ToLabels(Segments(off->GetOutput(), 0)).array()).all());
  EXPECT_EQ(Segments(rt->GetOutput(), 0), Segments(rt->GetOutput(), 5));

  // Edit pose 2: replace its cluster array with another clustering.
  Animation b = MakeAnimation(30, 20, 1, 7, 99);
  auto edited = vtkSmartPointer<vtkIntArray>::New();
  edited->DeepCopy(Segments(b.Series, 0, "PoseClusterId"));
  edited->SetName("PoseClusterId");
  vtkAnimSegPoseSeries::GetPose(a.Series, 2)->GetPointData()->AddArray(edited);
  a.Series->Modified();
  rt->Update();
  off->Update();
  EXPECT_EQ(rt->GetNumberOfPoseUpdates(), 1) << "only the edited pose is processed";
  EXPECT_TRUE((ToLabels(Segments(rt->GetOutput(), 0)).array() ==
    ToLabels(Segments(off->GetOutput(), 0)).array()).all());

  // Append a pose: one update, same as offline.
  vtkSmartPointer<vtkPolyData> extra = vtkSmartPointer<vtkPolyData>::New();
  extra->DeepCopy(vtkAnimSegPoseSeries::GetPose(b.Series, 0));
  a.Series->SetBlock(6, extra);
  a.Series->Modified();
  rt->Update();
  off->Update();
  EXPECT_EQ(rt->GetNumberOfPoseUpdates(), 1);
  EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(rt->GetOutput()), 7);
  EXPECT_EQ(rt->GetNumberOfSegments(), off->GetNumberOfSegments());
  EXPECT_TRUE((ToLabels(Segments(rt->GetOutput(), 0)).array() ==
    ToLabels(Segments(off->GetOutput(), 0)).array()).all());
}

TEST(OverSegmentationFilter, VariableModeHasOneSegmentationPerPose)
{
  Animation a = MakeAnimation(25, 25, 4, 4, 3);
  vtkNew<vtkAnimSegOverSegmentation> os;
  os->SetModeToVariable();
  os->SetInputData(a.Series);
  os->Update();
  const animseg::VertexAdjacency adj = Adjacency(a);
  for (int p = 0; p < 4; ++p)
  {
    std::vector<animseg::Labels> pair{ a.Clusters[static_cast<size_t>(p)] };
    if (p < 3)
    {
      pair.push_back(a.Clusters[static_cast<size_t>(p) + 1]);
    }
    animseg::Labels expected;
    int count = 0;
    ASSERT_TRUE(animseg::ComputeOverSegmentation(adj, pair, expected, count));
    EXPECT_TRUE((ToLabels(Segments(os->GetOutput(), p)).array() == expected.array()).all());
    auto* fd = vtkIntArray::SafeDownCast(
      vtkAnimSegPoseSeries::GetPose(os->GetOutput(), p)->GetFieldData()->GetArray("NumberOfSegments"));
    ASSERT_NE(fd, nullptr);
    EXPECT_EQ(fd->GetValue(0), count);
  }
  EXPECT_NE(Segments(os->GetOutput(), 0), Segments(os->GetOutput(), 1));

  // The cleaning refuses a per-pose segmentation.
  vtkNew<vtkAnimSegCleaning> clean;
  MessageCatcher catcher(clean);
  clean->SetInputConnection(os->GetOutputPort());
  clean->Update();
  EXPECT_NE(catcher.Errors.find("shared by all poses"), std::string::npos) << catcher.Errors;
}

TEST(OverSegmentationFilter, ClearErrors)
{
  Animation a = MakeAnimation(10, 10, 3, 3, 4);
  {
    vtkNew<vtkAnimSegOverSegmentation> os;
    MessageCatcher catcher(os);
    os->SetClusterArrayName("Missing");
    os->SetInputData(a.Series);
    os->Update();
    EXPECT_NE(catcher.Errors.find("pose 0"), std::string::npos) << catcher.Errors;
    EXPECT_NE(catcher.Errors.find("no point array 'Missing'"), std::string::npos) << catcher.Errors;
  }
  {
    // A label array of the wrong length on pose 1.
    auto shortArray = vtkSmartPointer<vtkIntArray>::New();
    shortArray->SetName("PoseClusterId");
    shortArray->SetNumberOfValues(50);
    shortArray->FillValue(0);
    vtkAnimSegPoseSeries::GetPose(a.Series, 1)->GetPointData()->AddArray(shortArray);
    vtkNew<vtkAnimSegOverSegmentation> os;
    MessageCatcher catcher(os);
    os->SetInputData(a.Series);
    os->Update();
    EXPECT_NE(catcher.Errors.find("pose 1"), std::string::npos) << catcher.Errors;
    EXPECT_NE(catcher.Errors.find("50 values for 100 points"), std::string::npos) << catcher.Errors;
    EXPECT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(os->GetOutput()), 0);
  }
  {
    auto negative = vtkSmartPointer<vtkDoubleArray>::New();
    negative->SetName("PoseClusterId");
    negative->SetNumberOfValues(100);
    negative->FillValue(0.0);
    negative->SetValue(17, 1.5);
    vtkAnimSegPoseSeries::GetPose(a.Series, 1)->GetPointData()->AddArray(negative);
    vtkNew<vtkAnimSegOverSegmentation> os;
    MessageCatcher catcher(os);
    os->SetModeToRealTime();
    os->SetInputData(a.Series);
    os->Update();
    EXPECT_NE(catcher.Errors.find("point 17"), std::string::npos) << catcher.Errors;
  }
  {
    // The same check on an int array (read directly rather than value by value).
    auto negative = vtkSmartPointer<vtkIntArray>::New();
    negative->SetName("PoseClusterId");
    negative->SetNumberOfValues(100);
    negative->FillValue(0);
    negative->SetValue(23, -4);
    vtkAnimSegPoseSeries::GetPose(a.Series, 1)->GetPointData()->AddArray(negative);
    vtkNew<vtkAnimSegOverSegmentation> os;
    MessageCatcher catcher(os);
    os->SetInputData(a.Series);
    os->Update();
    EXPECT_NE(catcher.Errors.find("the value -4 at point 23"), std::string::npos) << catcher.Errors;
  }
  vtkNew<vtkAnimSegCleaning> clean;
  clean->SetH(1.5);
  EXPECT_EQ(clean->GetH(), 1.0);
  clean->SetH(-1.0);
  EXPECT_EQ(clean->GetH(), 0.0);
}

TEST(CleaningFilter, MatchesTheKernelAndRenumbersByArea)
{
  Animation a = MakeAnimation(40, 30, 8, 6, 5);
  vtkNew<vtkAnimSegOverSegmentation> os;
  os->SetInputData(a.Series);
  vtkNew<vtkAnimSegCleaning> clean;
  clean->SetInputConnection(os->GetOutputPort());
  clean->SetH(0.3);
  clean->Update();
  vtkMultiBlockDataSet* out = clean->GetOutput();
  vtkDataArray* s0 = Segments(out, 0);
  ASSERT_NE(s0, nullptr);
  EXPECT_EQ(Segments(out, 7), s0);

  animseg::Labels over;
  int count = 0;
  const animseg::VertexAdjacency adj = Adjacency(a);
  ASSERT_TRUE(animseg::ComputeOverSegmentation(adj, a.Clusters, over, count));
  animseg::SegmentGraph g;
  ASSERT_TRUE(animseg::BuildSegmentGraph(adj, a.Clusters, over, animseg::VertexAreas(a.Rest, a.F), g));
  animseg::CleaningResult res;
  ASSERT_TRUE(animseg::CleanSegmentGraph(g, 0.3, res));
  EXPECT_EQ(clean->GetReachedSegments(), res.NumberOfSegments);
  EXPECT_LT(res.NumberOfSegments, count);
  EXPECT_TRUE((ToLabels(s0).array() == res.VertexLabels.array()).all());
  auto* reached = vtkIntArray::SafeDownCast(out->GetFieldData()->GetArray("ReachedSegments"));
  auto* usedH = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("UsedH"));
  ASSERT_NE(reached, nullptr);
  ASSERT_NE(usedH, nullptr);
  EXPECT_EQ(reached->GetValue(0), res.NumberOfSegments);
  EXPECT_EQ(usedH->GetValue(0), 0.3);
  // Connected segments.
  animseg::Labels l = ToLabels(s0), comp;
  EXPECT_EQ(animseg::ConnectedComponents(adj, [&](int u, int v) { return l[u] == l[v]; }, comp),
    res.NumberOfSegments);
}

TEST(CleaningFilter, ChangingHOrTheTargetReExecutesOnlyTheCleaning)
{
  Animation a = MakeAnimation(40, 30, 8, 6, 6);
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(a.Series);
  vtkNew<vtkAnimSegOverSegmentation> os;
  os->SetInputConnection(producer->GetOutputPort());
  vtkNew<vtkAnimSegCleaning> clean;
  clean->SetInputConnection(os->GetOutputPort());
  clean->Update();
  EXPECT_EQ(os->GetExecutionCount(), 1);
  EXPECT_EQ(clean->GetExecutionCount(), 1);
  const int atHalf = clean->GetReachedSegments();
  clean->SetH(0.05);
  clean->Update();
  EXPECT_EQ(os->GetExecutionCount(), 1);
  EXPECT_EQ(clean->GetExecutionCount(), 2);
  EXPECT_GE(clean->GetReachedSegments(), atHalf);
  clean->SetTargetNumberOfSegments(atHalf);
  clean->Update();
  EXPECT_EQ(os->GetExecutionCount(), 1);
  EXPECT_EQ(clean->GetExecutionCount(), 3);
  EXPECT_EQ(clean->GetReachedSegments(), atHalf);
  EXPECT_EQ(clean->GetTargetReached(), 1);
  clean->Update(); // nothing changed: nothing runs
  EXPECT_EQ(clean->GetExecutionCount(), 3);
  // Changing the clusters re-executes both.
  a.Series->Modified();
  clean->Update();
  EXPECT_EQ(os->GetExecutionCount(), 2);
  EXPECT_EQ(clean->GetExecutionCount(), 4);
}

TEST(CleaningFilter, TargetsCriticalHAndUnreachableCounts)
{
  Animation a = MakeAnimation(45, 35, 10, 6, 7);
  vtkNew<vtkAnimSegOverSegmentation> os;
  os->SetInputData(a.Series);
  vtkNew<vtkAnimSegCleaning> clean;
  MessageCatcher catcher(clean);
  clean->SetInputConnection(os->GetOutputPort());
  vtkDoubleArray* critical = clean->ComputeCriticalH();
  ASSERT_NE(critical, nullptr);
  ASSERT_GE(critical->GetNumberOfTuples(), 3);
  EXPECT_EQ(critical->GetNumberOfComponents(), 2);
  EXPECT_EQ(critical->GetComponent(0, 0), 0.0);
  std::set<int> reachable;
  for (vtkIdType i = 0; i < critical->GetNumberOfTuples(); ++i)
  {
    reachable.insert(static_cast<int>(critical->GetComponent(i, 1)));
    // Direct runs agree with the list.
    clean->SetTargetNumberOfSegments(0);
    clean->SetH(critical->GetComponent(i, 0));
    clean->Update();
    EXPECT_EQ(clean->GetReachedSegments(), static_cast<int>(critical->GetComponent(i, 1)));
  }
  int unreachable = 0;
  for (int target = 2; target < *reachable.rbegin(); ++target)
  {
    catcher.Warnings.clear();
    clean->SetTargetNumberOfSegments(target);
    clean->Update();
    if (reachable.count(target))
    {
      EXPECT_EQ(clean->GetReachedSegments(), target);
      EXPECT_EQ(clean->GetTargetReached(), 1);
      EXPECT_TRUE(catcher.Warnings.empty());
    }
    else
    {
      ++unreachable;
      EXPECT_NE(clean->GetReachedSegments(), target);
      EXPECT_EQ(clean->GetTargetReached(), 0);
      EXPECT_NE(catcher.Warnings.find("no value of h gives exactly"), std::string::npos);
    }
    auto* usedH = vtkDoubleArray::SafeDownCast(clean->GetOutput()->GetFieldData()->GetArray("UsedH"));
    ASSERT_NE(usedH, nullptr);
    EXPECT_EQ(usedH->GetValue(0), clean->GetUsedH());
  }
  EXPECT_TRUE(catcher.Errors.empty()) << catcher.Errors;
  std::cout << reachable.size() << " reachable counts, " << unreachable
            << " unreachable targets below " << *reachable.rbegin() << std::endl;
  vtkNew<vtkAnimSegCleaning> unconnected;
  MessageCatcher c2(unconnected);
  EXPECT_EQ(unconnected->ComputeCriticalH(), nullptr);
  EXPECT_FALSE(c2.Errors.empty());
}

TEST(CleaningFilter, RestPoseOnPortOneGivesTheAreas)
{
  Animation a = MakeAnimation(30, 20, 5, 5, 8);
  // Stretch the rest pose's left half: areas, hence results, differ from the first pose's.
  animseg::Points rest = a.Rest;
  for (int v = 0; v < rest.rows(); ++v)
  {
    if (rest(v, 0) < 10)
    {
      rest(v, 0) *= 4.0;
    }
  }
  vtkSmartPointer<vtkPolyData> restPose = animseg_test::MakePose(rest, a.F);
  vtkNew<vtkAnimSegOverSegmentation> os;
  os->SetInputData(a.Series);
  vtkNew<vtkAnimSegCleaning> first, withRest;
  first->SetInputConnection(os->GetOutputPort());
  withRest->SetInputConnection(os->GetOutputPort());
  withRest->SetRestPoseData(restPose);
  vtkDoubleArray* c1 = first->ComputeCriticalH();
  ASSERT_NE(c1, nullptr);
  const vtkIdType n1 = c1->GetNumberOfTuples();
  const double h1 = c1->GetComponent(1, 0);
  vtkDoubleArray* c2 = withRest->ComputeCriticalH();
  ASSERT_NE(c2, nullptr);
  EXPECT_TRUE(n1 != c2->GetNumberOfTuples() || h1 != c2->GetComponent(1, 0));
}

TEST(CombineFilter, CombinesTwoAnimationsOfOneMesh)
{
  Animation a = MakeAnimation(30, 20, 4, 5, 9);
  Animation b = MakeAnimation(30, 20, 3, 5, 10);
  vtkNew<vtkAnimSegOverSegmentation> osa, osb;
  osa->SetInputData(a.Series);
  osb->SetInputData(b.Series);
  vtkNew<vtkAnimSegCombineSegmentations> combine;
  combine->SetInputConnection(osa->GetOutputPort());
  combine->SetSecondInputConnection(osb->GetOutputPort());
  combine->Update();
  vtkMultiBlockDataSet* out = combine->GetOutput();
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(out), 7);
  std::vector<animseg::Labels> all = a.Clusters;
  all.insert(all.end(), b.Clusters.begin(), b.Clusters.end());
  animseg::Labels expected;
  int count = 0;
  ASSERT_TRUE(animseg::ComputeOverSegmentation(Adjacency(a), all, expected, count));
  EXPECT_EQ(combine->GetNumberOfSegments(), count);
  EXPECT_TRUE((ToLabels(Segments(out, 0)).array() == expected.array()).all());
  EXPECT_EQ(Segments(out, 6), Segments(out, 0));
  // The cleaning can follow (each pose kept its clusters).
  vtkNew<vtkAnimSegCleaning> clean;
  clean->SetInputConnection(combine->GetOutputPort());
  clean->Update();
  EXPECT_GT(clean->GetReachedSegments(), 0);
  EXPECT_EQ(clean->GetNumberOfInputSegments(), count);

  // A different mesh is a clear error.
  Animation c = MakeAnimation(20, 30, 2, 5, 11); // same point count, other triangles
  vtkNew<vtkAnimSegOverSegmentation> osc;
  osc->SetInputData(c.Series);
  vtkNew<vtkAnimSegCombineSegmentations> bad;
  MessageCatcher catcher(bad);
  bad->SetInputConnection(osa->GetOutputPort());
  bad->SetSecondInputConnection(osc->GetOutputPort());
  bad->Update();
  EXPECT_NE(catcher.Errors.find("not of the same mesh"), std::string::npos) << catcher.Errors;
  Animation d = MakeAnimation(10, 10, 2, 5, 12);
  vtkNew<vtkAnimSegOverSegmentation> osd;
  osd->SetInputData(d.Series);
  bad->SetSecondInputConnection(osd->GetOutputPort());
  catcher.Errors.clear();
  bad->Update();
  EXPECT_NE(catcher.Errors.find("input 1 has 100 points"), std::string::npos) << catcher.Errors;
}

TEST(SegmentationPipeline, EditingAPoseUpdatesOnlyThatPoseAndHOnlyTheCleaning)
{
  animseg::SyntheticAnimationParameters parameters;
  parameters.NumberOfPoses = 8;
  parameters.NumberOfParts = 6;
  parameters.Resolution = 10;
  animseg::SyntheticAnimation animation;
  ASSERT_TRUE(animseg::GenerateSyntheticAnimation(parameters, animation));
  vtkSmartPointer<vtkMultiBlockDataSet> series =
    animseg_test::MakeSeries(animation.Poses, animation.Faces);
  vtkSmartPointer<vtkPolyData> rest = animseg_test::MakePose(animation.Rest, animation.Faces);
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(series);
  vtkNew<vtkAnimSegPoseFeature> feature;
  feature->SetInputConnection(producer->GetOutputPort());
  feature->SetRestPoseData(rest);
  vtkNew<vtkAnimSegPoseClustering> clustering;
  clustering->SetInputConnection(feature->GetOutputPort());
  clustering->SetNumberOfClusters(6);
  vtkNew<vtkAnimSegOverSegmentation> realTime, offline;
  realTime->SetModeToRealTime();
  realTime->SetInputConnection(clustering->GetOutputPort());
  offline->SetInputConnection(clustering->GetOutputPort());
  vtkNew<vtkAnimSegCleaning> clean;
  clean->SetInputConnection(realTime->GetOutputPort());
  clean->SetTargetNumberOfSegments(6);
  clean->Update();
  offline->Update();
  EXPECT_EQ(realTime->GetNumberOfPoseUpdates(), 8);
  EXPECT_EQ(realTime->GetNumberOfSegments(), offline->GetNumberOfSegments());
  EXPECT_GT(realTime->GetNumberOfSegments(), 6);
  std::cout << "synthetic 6-part animation, 8 poses x 6 clusters: " << realTime->GetNumberOfSegments()
            << " segments; target 6 -> " << clean->GetReachedSegments() << " at h = "
            << clean->GetUsedH() << std::endl;

  // Changing H or the target runs only the cleaning.
  const int featureRuns = feature->GetExecutionCount(), clusteringRuns = clustering->GetExecutionCount();
  const int osRuns = realTime->GetExecutionCount(), cleanRuns = clean->GetExecutionCount();
  clean->SetTargetNumberOfSegments(0);
  clean->SetH(0.2);
  clean->Update();
  clean->SetTargetNumberOfSegments(4);
  clean->Update();
  EXPECT_EQ(feature->GetExecutionCount(), featureRuns);
  EXPECT_EQ(clustering->GetExecutionCount(), clusteringRuns);
  EXPECT_EQ(realTime->GetExecutionCount(), osRuns);
  EXPECT_EQ(clean->GetExecutionCount(), cleanRuns + 2);

  // Edit pose 3 (new coordinates): one pose recomputed by every stage, same as from scratch.
  vtkPolyData* pose3 = vtkAnimSegPoseSeries::GetPose(series, 3);
  vtkNew<vtkPoints> moved;
  moved->DeepCopy(vtkAnimSegPoseSeries::GetPose(series, 6)->GetPoints());
  pose3->SetPoints(moved);
  series->Modified();
  clean->Update();
  offline->Update();
  EXPECT_EQ(feature->GetNumberOfPosesComputed(), 1);
  EXPECT_EQ(clustering->GetNumberOfPosesComputed(), 1);
  EXPECT_LE(realTime->GetNumberOfPoseUpdates(), 1);
  EXPECT_TRUE((ToLabels(Segments(realTime->GetOutput(), 0)).array() ==
    ToLabels(Segments(offline->GetOutput(), 0)).array()).all());
}
