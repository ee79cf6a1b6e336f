/**
 * Filter tests of vtkAnimSegMotionMerge and vtkAnimSegBoundaryRefinement, plus the quality
 * figures of the default pipeline's kernels on elephant-gallop (skips when the data is absent).
 */
#include "vtkAnimSegBoundaryRefinement.h"
#include "vtkAnimSegMotionMerge.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkAnimSegSyntheticAnimationSource.h"

#include "FilterTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "vtkAnimSegEigen.h"

#include "animseg/AffineFit.h"
#include "animseg/BoundaryRefinement.h"
#include "animseg/MeshTopology.h"
#include "animseg/MethodSettings.h"
#include "animseg/MotionMerge.h"
#include "animseg/OverSegmentation.h"
#include "animseg/PoseClustering.h"
#include "animseg/PoseFeatures.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>

namespace
{
struct ErrorCatcher
{
  std::string Text;
  vtkNew<vtkCallbackCommand> Callback;
  explicit ErrorCatcher(vtkObject* object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
      static_cast<ErrorCatcher*>(clientData)->Text += static_cast<const char*>(callData);
    });
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  }
};

/// Adjusted Rand index of two labelings.
double AdjustedRandIndex(const animseg::Labels& a, const animseg::Labels& b)
{
  std::map<std::pair<int, int>, double> joint;
  std::map<int, double> ca, cb;
  for (Eigen::Index v = 0; v < a.size(); ++v)
  {
    joint[{ a[v], b[v] }] += 1.0;
    ca[a[v]] += 1.0;
    cb[b[v]] += 1.0;
  }
  auto c2 = [](double x) { return x * (x - 1.0) / 2.0; };
  double index = 0.0, sa = 0.0, sb = 0.0;
  for (const auto& j : joint)
  {
    index += c2(j.second);
  }
  for (const auto& c : ca)
  {
    sa += c2(c.second);
  }
  for (const auto& c : cb)
  {
    sb += c2(c.second);
  }
  const double expected = sa * sb / c2(static_cast<double>(a.size()));
  const double maximum = 0.5 * (sa + sb);
  return (index - expected) / (maximum - expected);
}

animseg::Labels PointLabels(vtkDataObject* series, int pose, const char* name)
{
  vtkPolyData* p = vtkAnimSegPoseSeries::GetPose(series, pose);
  vtkDataArray* array = p ? p->GetPointData()->GetArray(name) : nullptr;
  return array ? vtkAnimSegEigen::ToLabels(array) : animseg::Labels();
}

int FieldInt(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a ? static_cast<int>(a->GetComponent(0, 0)) : -1;
}

double FieldDouble(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a ? a->GetComponent(0, 0) : -1.0;
}

int CountDisconnected(const animseg::Labels& labels, const animseg::Triangles& faces)
{
  const animseg::VertexAdjacency adjacency =
    animseg::BuildVertexAdjacency(static_cast<int>(labels.size()), faces);
  animseg::Labels components;
  const int count = animseg::ConnectedComponents(
    adjacency, [&labels](int u, int v) { return labels[u] == labels[v]; }, components);
  return count - static_cast<int>(std::set<int>(labels.data(), labels.data() + labels.size()).size());
}

/// A small synthetic chain with rigid parts (no blend) for exact tests.
vtkSmartPointer<vtkAnimSegSyntheticAnimationSource> MakeSource(int parts, double blend = 0.0)
{
  auto source = vtkSmartPointer<vtkAnimSegSyntheticAnimationSource>::New();
  source->SetShape(vtkAnimSegSyntheticAnimationSource::CHAIN);
  source->SetNumberOfParts(parts);
  source->SetNumberOfPoses(12);
  source->SetResolution(8);
  source->SetBlendWidth(blend);
  source->Update();
  return source;
}
} // namespace

TEST(MotionMergeFilter, FromVerticesRecoversSyntheticPartsAndSharesOneArray)
{
  auto source = MakeSource(4, 0.1);
  vtkMultiBlockDataSet* input = source->GetOutput();
  const auto snapshot = animseg_test::SnapshotCoordinates(input);
  const auto arrays = animseg_test::PointArrayCounts(input);
  vtkNew<vtkAnimSegMotionMerge> merge;
  merge->SetInputConnection(source->GetOutputPort(0));
  merge->SetRestPoseConnection(source->GetOutputPort(1));
  merge->StartFromVerticesOn();
  merge->SetNumberOfRefinementIterations(0); // the merge tree's cut, refined by the next filter
  merge->SetNumberOfSegments(4);
  vtkNew<vtkAnimSegBoundaryRefinement> refine;
  refine->SetInputConnection(merge->GetOutputPort());
  refine->SetRestPoseConnection(source->GetOutputPort(1));
  refine->Update();
  vtkMultiBlockDataSet* merged = merge->GetOutput();
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(merged), 12);
  vtkDataArray* first = vtkAnimSegPoseSeries::GetPose(merged, 0)->GetPointData()->GetArray("SegmentId");
  ASSERT_NE(first, nullptr);
  for (int p = 1; p < 12; ++p)
  {
    EXPECT_EQ(vtkAnimSegPoseSeries::GetPose(merged, p)->GetPointData()->GetArray("SegmentId"), first)
      << "one shared array";
  }
  EXPECT_EQ(FieldInt(merged, "NumberOfSegments"), 4);
  const animseg::Labels labels = vtkAnimSegEigen::ToLabels(first);
  EXPECT_EQ(labels.minCoeff(), 0);
  EXPECT_EQ(labels.maxCoeff(), 3);
  const animseg::Labels truth = PointLabels(input, 0, "TruePartId");
  const animseg::Labels refined = PointLabels(refine->GetOutput(), 0, "SegmentId");
  const double ariMerged = AdjustedRandIndex(labels, truth);
  const double ariRefined = AdjustedRandIndex(refined, truth);
  std::printf("synthetic chain, 4 parts: ARI merged %.4f, refined %.4f\n", ariMerged, ariRefined);
  EXPECT_GE(ariRefined, 0.95);
  EXPECT_LE(refine->GetErrorAfter(), refine->GetErrorBefore());
  EXPECT_EQ(FieldInt(refine->GetOutput(), "RefinementIterations"), refine->GetIterationsRun());
  EXPECT_DOUBLE_EQ(FieldDouble(refine->GetOutput(), "RefinementErrorAfter"), refine->GetErrorAfter());
  EXPECT_EQ(FieldInt(refine->GetOutput(), "NumberOfSegments"), 4);
  EXPECT_EQ(animseg_test::SnapshotCoordinates(input), snapshot) << "input left untouched";
  EXPECT_EQ(animseg_test::PointArrayCounts(input), arrays);
}

TEST(MotionMergeFilter, QuadrupedAtItsTruePartCount)
{
  auto source = vtkSmartPointer<vtkAnimSegSyntheticAnimationSource>::New();
  source->SetNumberOfPoses(16);
  source->SetResolution(8);
  source->Update();
  const int parts = source->GetNumberOfParts();
  vtkNew<vtkAnimSegMotionMerge> merge;
  merge->SetInputConnection(source->GetOutputPort(0));
  merge->SetRestPoseConnection(source->GetOutputPort(1));
  merge->StartFromVerticesOn();
  merge->SetNumberOfRefinementIterations(0);
  merge->SetNumberOfSegments(parts);
  vtkNew<vtkAnimSegBoundaryRefinement> refine;
  refine->SetInputConnection(merge->GetOutputPort());
  refine->SetRestPoseConnection(source->GetOutputPort(1));
  refine->Update();
  const animseg::Labels truth = PointLabels(source->GetOutput(), 0, "TruePartId");
  const double ari =
    AdjustedRandIndex(PointLabels(refine->GetOutput(), 0, "SegmentId"), truth);
  std::printf("synthetic quadruped, %d parts: ARI merged %.4f, refined %.4f\n", parts,
    AdjustedRandIndex(PointLabels(merge->GetOutput(), 0, "SegmentId"), truth), ari);
  EXPECT_GE(ari, 0.95);
}

TEST(MotionMergeFilter, RetargetingReusesTheTreeAndEqualsRerunning)
{
  auto source = MakeSource(5, 0.1);
  vtkNew<vtkAnimSegMotionMerge> merge;
  merge->SetInputConnection(source->GetOutputPort(0));
  merge->SetRestPoseConnection(source->GetOutputPort(1));
  merge->StartFromVerticesOn();
  merge->SetNumberOfRefinementIterations(0);
  for (int count : { 5, 2, 9, 1, 30 })
  {
    merge->SetNumberOfSegments(count);
    merge->Update();
    EXPECT_EQ(merge->GetTreeBuildCount(), 1) << "re-targeting must not rebuild the tree";
    const animseg::Labels cut = PointLabels(merge->GetOutput(), 0, "SegmentId");
    EXPECT_EQ(static_cast<int>(std::set<int>(cut.data(), cut.data() + cut.size()).size()), count);
    vtkNew<vtkAnimSegMotionMerge> fresh;
    fresh->SetInputConnection(source->GetOutputPort(0));
    fresh->SetRestPoseConnection(source->GetOutputPort(1));
    fresh->StartFromVerticesOn();
    fresh->SetNumberOfRefinementIterations(0);
    fresh->SetNumberOfSegments(count);
    fresh->SetNumberOfThreads(1);
    fresh->Update();
    EXPECT_EQ(PointLabels(fresh->GetOutput(), 0, "SegmentId"), cut) << count;
  }
  // A change of the input rebuilds.
  source->SetSeed(7);
  merge->Update();
  EXPECT_EQ(merge->GetTreeBuildCount(), 2);
  EXPECT_EQ(merge->GetExecutionCount(), 6);
}

TEST(MotionMergeFilter, RefinedResultIsAtLeastAsGoodAsMergeThenRefinement)
{
  auto source = MakeSource(5, 0.2);
  vtkNew<vtkAnimSegMotionMerge> merge;
  merge->SetInputConnection(source->GetOutputPort(0));
  merge->SetRestPoseConnection(source->GetOutputPort(1));
  merge->StartFromVerticesOn();
  merge->SetNumberOfRefinementIterations(0);
  vtkNew<vtkAnimSegBoundaryRefinement> refine;
  refine->SetInputConnection(merge->GetOutputPort());
  refine->SetRestPoseConnection(source->GetOutputPort(1));
  vtkNew<vtkAnimSegMotionMerge> refined;
  refined->SetInputConnection(source->GetOutputPort(0));
  refined->SetRestPoseConnection(source->GetOutputPort(1));
  refined->StartFromVerticesOn(); // refined by default
  const animseg::Triangles faces =
    vtkAnimSegEigen::ToTriangles(vtkAnimSegPoseSeries::GetPose(source->GetOutput(), 0));
  for (int count : { 3, 5, 8, 13 })
  {
    merge->SetNumberOfSegments(count);
    refine->Update();
    refined->SetNumberOfSegments(count);
    refined->Update();
    const animseg::Labels labels = PointLabels(refined->GetOutput(), 0, "SegmentId");
    EXPECT_EQ(FieldInt(refined->GetOutput(), "NumberOfSegments"), count);
    EXPECT_EQ(labels.maxCoeff(), count - 1);
    EXPECT_EQ(static_cast<int>(std::set<int>(labels.data(), labels.data() + labels.size()).size()),
      count);
    EXPECT_EQ(CountDisconnected(labels, faces), 0);
    EXPECT_GE(FieldInt(refined->GetOutput(), "MotionMergeUsedTwoStage"), 0);
    EXPECT_LE(FieldDouble(refined->GetOutput(), "MotionMergeResidual"),
      refine->GetErrorAfter() * (1.0 + 1e-9) + 1e-15)
      << count;
  }
  EXPECT_EQ(refined->GetTreeBuildCount(), 1);
}

TEST(MotionMergeFilter, RefinedResultsOfVisitedCountsAreRemembered)
{
  auto source = MakeSource(5, 0.2);
  vtkNew<vtkAnimSegMotionMerge> merge;
  merge->SetInputConnection(source->GetOutputPort(0));
  merge->SetRestPoseConnection(source->GetOutputPort(1));
  merge->StartFromVerticesOn();
  merge->SetNumberOfSegments(6);
  merge->Update();
  const animseg::Labels first = PointLabels(merge->GetOutput(), 0, "SegmentId");
  const double firstResidual = FieldDouble(merge->GetOutput(), "MotionMergeResidual");
  merge->SetNumberOfSegments(9);
  merge->Update();
  EXPECT_EQ(merge->GetRememberedResultCount(), 0);
  merge->SetNumberOfSegments(6);
  merge->Update();
  EXPECT_EQ(merge->GetRememberedResultCount(), 1) << "6 was refined before";
  EXPECT_EQ(PointLabels(merge->GetOutput(), 0, "SegmentId"), first);
  EXPECT_EQ(FieldDouble(merge->GetOutput(), "MotionMergeResidual"), firstResidual);
  // Another refinement setting is another result; a new input forgets them all.
  merge->SetNumberOfRefinementIterations(1);
  merge->Update();
  EXPECT_EQ(merge->GetRememberedResultCount(), 1);
  EXPECT_EQ(merge->GetTreeBuildCount(), 1) << "the same trees for any rounds of refinement";
  source->SetSeed(11);
  merge->SetNumberOfRefinementIterations(10);
  merge->Update();
  EXPECT_EQ(merge->GetRememberedResultCount(), 1) << "the input changed: refined again";
  EXPECT_EQ(merge->GetTreeBuildCount(), 2);
}

// The refined result (the trees of both costs, several variants) is never above the affine tree's
// refined alone, reaches the count exactly with connected segments, is the same for 1 and 2
// threads, and re-targeting reuses the trees; without refinement only the affine tree is built.
TEST(MotionMergeFilter, BothTreesKeepTheLowerError)
{
  auto source = MakeSource(5, 0.2);
  auto makeMerge = [&](int threads) {
    auto merge = vtkSmartPointer<vtkAnimSegMotionMerge>::New();
    merge->SetInputConnection(source->GetOutputPort(0));
    merge->SetRestPoseConnection(source->GetOutputPort(1));
    merge->StartFromVerticesOn();
    merge->SetNumberOfThreads(threads);
    return merge;
  };
  auto both = makeMerge(1);
  auto both2 = makeMerge(2);
  vtkPolyData* rest = source->GetRestPoseOutput();
  const std::vector<vtkPolyData*> poses = vtkAnimSegPoseSeries::CollectPoses(source->GetOutput());
  const animseg::Triangles faces = vtkAnimSegEigen::ToTriangles(poses[0]);
  animseg::PoseList frames;
  for (vtkPolyData* pose : poses)
  {
    frames.push_back(vtkAnimSegEigen::ToPoints(pose->GetPoints()));
  }
  const animseg::Points restPoints = vtkAnimSegEigen::ToPoints(rest->GetPoints());
  animseg::MotionMergeTree affine;
  ASSERT_TRUE(animseg::BuildMotionMergeTree(restPoints, frames, faces,
    animseg::SingleVertexLabels(static_cast<int>(restPoints.rows())), affine));
  for (int count : { 3, 5, 8 })
  {
    for (vtkAnimSegMotionMerge* m : { both.Get(), both2.Get() })
    {
      m->SetNumberOfSegments(count);
      m->Update();
    }
    const animseg::Labels labels = PointLabels(both->GetOutput(), 0, "SegmentId");
    EXPECT_EQ(labels, PointLabels(both2->GetOutput(), 0, "SegmentId")) << "thread independent";
    EXPECT_EQ(labels.maxCoeff(), count - 1);
    EXPECT_EQ(static_cast<int>(std::set<int>(labels.data(), labels.data() + labels.size()).size()),
      count);
    EXPECT_EQ(CountDisconnected(labels, faces), 0);
    animseg::MethodSettings settings;
    settings.NumberOfSegments = count;
    animseg::MethodStages stages;
    ASSERT_TRUE(animseg::ResolveMethodSettings(settings, stages));
    animseg::Labels affineLabels;
    animseg::MotionMergeRefineResult affineResult;
    ASSERT_TRUE(animseg::CutAndRefine(
      affine, restPoints, frames, faces, count, stages.Refinement, affineLabels, affineResult));
    EXPECT_LE(FieldDouble(both->GetOutput(), "MotionMergeResidual"), affineResult.Error)
      << count;
  }
  EXPECT_EQ(both->GetTreeBuildCount(), 1) << "re-targeting must not rebuild the trees";
  both->SetNumberOfRefinementIterations(0);
  both->Update();
  EXPECT_EQ(both->GetTreeBuildCount(), 2) << "without refinement: the affine tree alone";
  animseg::Labels cut;
  ASSERT_TRUE(affine.Cut(8, cut));
  EXPECT_EQ(PointLabels(both->GetOutput(), 0, "SegmentId"), cut);
  EXPECT_EQ(FieldDouble(both->GetOutput(), "MotionMergeResidual"), affine.TotalResidual(8));
  EXPECT_EQ(both->GetOutput()->GetFieldData()->GetArray("MotionMergeUsedTwoStage"), nullptr);
}

// Preview: the cut of the refined settings' trees without refinement; the refined execution
// that follows reuses the trees.
TEST(MotionMergeFilter, PreviewCutsTheTreesOfTheRefinedSettings)
{
  auto source = MakeSource(5, 0.2);
  vtkNew<vtkAnimSegMotionMerge> merge;
  merge->SetInputConnection(source->GetOutputPort(0));
  merge->SetRestPoseConnection(source->GetOutputPort(1));
  merge->StartFromVerticesOn();
  merge->SetNumberOfSegments(6);
  merge->PreviewOn();
  merge->Update();
  const animseg::Labels preview = PointLabels(merge->GetOutput(), 0, "SegmentId");
  vtkNew<vtkAnimSegMotionMerge> cut;
  cut->SetInputConnection(source->GetOutputPort(0));
  cut->SetRestPoseConnection(source->GetOutputPort(1));
  cut->StartFromVerticesOn();
  cut->SetNumberOfSegments(6);
  cut->SetNumberOfRefinementIterations(0);
  cut->Update();
  EXPECT_EQ(preview, PointLabels(cut->GetOutput(), 0, "SegmentId")) << "the affine tree's cut";
  merge->PreviewOff();
  merge->Update();
  EXPECT_EQ(merge->GetTreeBuildCount(), 1) << "the refined result reuses the preview's trees";
  EXPECT_GE(FieldInt(merge->GetOutput(), "MotionMergeUsedTwoStage"), 0);
  EXPECT_LE(FieldDouble(merge->GetOutput(), "MotionMergeResidual"),
    FieldDouble(cut->GetOutput(), "MotionMergeResidual"));
}

// With VertexTreeMemoryLimit the trees from single vertices join those of the input
// segmentation: the result is the lower of the two filters' that have either alone.
TEST(MotionMergeFilter, TreesFromSingleVerticesTooWithinTheMemoryLimit)
{
  auto source = MakeSource(4, 0.2);
  vtkSmartPointer<vtkMultiBlockDataSet> series = source->GetOutput();
  const int poses = static_cast<int>(vtkAnimSegPoseSeries::CollectPoses(series).size());
  // Atoms of 7 consecutive vertices: they straddle the parts' boundaries.
  const int n = static_cast<int>(vtkAnimSegPoseSeries::GetPose(series, 0)->GetNumberOfPoints());
  animseg::Labels atoms(n);
  for (int v = 0; v < n; ++v)
  {
    atoms[v] = v / 7;
  }
  vtkSmartPointer<vtkIntArray> array = vtkAnimSegEigen::ToIntArray(atoms, "Atoms");
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(series))
  {
    pose->GetPointData()->AddArray(array);
  }
  const double needed = animseg::VertexTreeStatisticsMiB(n, poses);
  auto makeMerge = [&](double limit, bool fromVertices) {
    auto merge = vtkSmartPointer<vtkAnimSegMotionMerge>::New();
    merge->SetInputData(series);
    merge->SetRestPoseData(source->GetRestPoseOutput());
    merge->SetInputArrayName("Atoms");
    merge->SetStartFromVertices(fromVertices);
    merge->SetAlternativeGroupings(false);
    merge->SetVertexTreeMemoryLimit(limit);
    return merge;
  };
  auto atomsOnly = makeMerge(0.0, false);
  auto verticesOnly = makeMerge(0.0, true);
  auto both = makeMerge(needed, false);
  auto belowTheLimit = makeMerge(std::nextafter(needed, 0.0), false);
  int lowerFromVertices = 0;
  for (int count : { 3, 4, 6 })
  {
    for (vtkAnimSegMotionMerge* m :
      { atomsOnly.Get(), verticesOnly.Get(), both.Get(), belowTheLimit.Get() })
    {
      m->SetNumberOfSegments(count);
      m->Update();
    }
    const double fromAtoms = FieldDouble(atomsOnly->GetOutput(), "MotionMergeResidual");
    const double fromVertices = FieldDouble(verticesOnly->GetOutput(), "MotionMergeResidual");
    EXPECT_EQ(FieldDouble(both->GetOutput(), "MotionMergeResidual"),
      std::min(fromAtoms, fromVertices))
      << count;
    const bool vertices = fromVertices < fromAtoms;
    lowerFromVertices += vertices ? 1 : 0;
    EXPECT_EQ(PointLabels(both->GetOutput(), 0, "SegmentId"),
      PointLabels((vertices ? verticesOnly : atomsOnly)->GetOutput(), 0, "SegmentId"))
      << count;
    EXPECT_EQ(PointLabels(belowTheLimit->GetOutput(), 0, "SegmentId"),
      PointLabels(atomsOnly->GetOutput(), 0, "SegmentId"))
      << "no trees from vertices above the limit, " << count;
  }
  EXPECT_GT(lowerFromVertices, 0) << "the atoms straddle the parts: vertices must win somewhere";
  EXPECT_EQ(both->GetTreeBuildCount(), 1) << "re-targeting must not rebuild the trees";
  both->SetVertexTreeMemoryLimit(0.0);
  both->Update();
  EXPECT_EQ(both->GetTreeBuildCount(), 2) << "without the trees from vertices: a new build";
  EXPECT_EQ(PointLabels(both->GetOutput(), 0, "SegmentId"),
    PointLabels(atomsOnly->GetOutput(), 0, "SegmentId"));
}

// AlternativeGroupings (on by default) never raises the refined result's error, says in the field
// data where the result came from, and switching it re-refines (or recalls) without rebuilding
// the trees.
TEST(MotionMergeFilter, AlternativeGroupingsWithoutRebuildingTheTrees)
{
  auto source = MakeSource(8, 0.3);
  auto makeMerge = [&](bool alternatives) {
    auto merge = vtkSmartPointer<vtkAnimSegMotionMerge>::New();
    merge->SetInputConnection(source->GetOutputPort(0));
    merge->SetRestPoseConnection(source->GetOutputPort(1));
    merge->StartFromVerticesOn();
    merge->SetAlternativeGroupings(alternatives);
    return merge;
  };
  EXPECT_TRUE(vtkSmartPointer<vtkAnimSegMotionMerge>::New()->GetAlternativeGroupings());
  auto plain = makeMerge(false);
  auto alternative = makeMerge(true);
  auto switched = makeMerge(false);
  int lower = 0;
  for (int count : { 2, 3, 4, 5, 6, 8 })
  {
    for (vtkAnimSegMotionMerge* m : { plain.Get(), alternative.Get(), switched.Get() })
    {
      m->SetNumberOfSegments(count);
      m->Update();
    }
    const double without = FieldDouble(plain->GetOutput(), "MotionMergeResidual");
    const double with = FieldDouble(alternative->GetOutput(), "MotionMergeResidual");
    // Both may reach one partition along chains of different rounding (1e-15 relative).
    EXPECT_LE(with, without * (1.0 + 1e-12)) << count;
    const bool lowered = with < without * (1.0 - 1e-9);
    lower += lowered ? 1 : 0;
    EXPECT_EQ(FieldInt(plain->GetOutput(), "MotionMergeUsedRegrouping"), 0);
    EXPECT_EQ(FieldInt(plain->GetOutput(), "MotionMergeUsedSpectralGrouping"), 0);
    const int used = FieldInt(alternative->GetOutput(), "MotionMergeUsedRegrouping") +
      FieldInt(alternative->GetOutput(), "MotionMergeUsedSpectralGrouping");
    if (lowered)
    {
      EXPECT_GT(used, 0) << count << ": without the alternatives the chains are a superset";
    }
    switched->AlternativeGroupingsOn();
    switched->Update();
    EXPECT_EQ(PointLabels(switched->GetOutput(), 0, "SegmentId"),
      PointLabels(alternative->GetOutput(), 0, "SegmentId"))
      << count;
    switched->AlternativeGroupingsOff();
    switched->Update();
    EXPECT_EQ(PointLabels(switched->GetOutput(), 0, "SegmentId"),
      PointLabels(plain->GetOutput(), 0, "SegmentId"))
      << count;
  }
  EXPECT_GT(lower, 0) << "an alternative grouping must win somewhere, or the test tests nothing";
  EXPECT_EQ(switched->GetTreeBuildCount(), 1) << "switching the alternatives must not rebuild";
  EXPECT_GT(switched->GetRememberedResultCount(), 0);
}

TEST(MotionMergeFilter, FromAnInputSegmentationAndErrors)
{
  auto source = MakeSource(3);
  // Initial segmentation: TruePartId refined into 4 stripes per part (by vertex index).
  vtkSmartPointer<vtkMultiBlockDataSet> series = source->GetOutput();
  const animseg::Labels truth = PointLabels(series, 0, "TruePartId");
  animseg::Labels initial(truth.size());
  for (Eigen::Index v = 0; v < truth.size(); ++v)
  {
    initial[v] = 4 * truth[v] + static_cast<int>(v % 4);
  }
  vtkSmartPointer<vtkIntArray> array = vtkAnimSegEigen::ToIntArray(initial, "Initial");
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(series))
  {
    pose->GetPointData()->AddArray(array);
  }
  vtkNew<vtkAnimSegMotionMerge> merge;
  merge->SetInputData(series);
  merge->SetRestPoseData(source->GetRestPoseOutput());
  merge->SetInputArrayName("Initial");
  merge->SetNumberOfSegments(3);
  merge->Update();
  EXPECT_EQ(merge->GetNumberOfInitialSegments(), 12);
  EXPECT_EQ(merge->GetMinimumNumberOfSegments(), 1);
  const animseg::Labels result = PointLabels(merge->GetOutput(), 0, "SegmentId");
  EXPECT_NEAR(AdjustedRandIndex(result, truth), 1.0, 1e-12);

  ErrorCatcher errors(merge);
  merge->SetNumberOfSegments(13);
  merge->Update();
  EXPECT_NE(errors.Text.find("12 segments"), std::string::npos) << errors.Text;
  errors.Text.clear();
  merge->SetNumberOfSegments(3);
  merge->SetInputArrayName("Missing");
  merge->Update();
  EXPECT_NE(errors.Text.find("Missing"), std::string::npos) << errors.Text;
  // Negative ids.
  animseg::Labels negative = initial;
  negative[3] = -1;
  vtkSmartPointer<vtkIntArray> bad = vtkAnimSegEigen::ToIntArray(negative, "Bad");
  vtkAnimSegPoseSeries::GetPose(series, 0)->GetPointData()->AddArray(bad);
  errors.Text.clear();
  merge->SetInputArrayName("Bad");
  merge->Update();
  EXPECT_NE(errors.Text.find("negative"), std::string::npos) << errors.Text;
  // Wrong length.
  vtkNew<vtkIntArray> shortArray;
  shortArray->SetName("Short");
  shortArray->SetNumberOfValues(5);
  vtkAnimSegPoseSeries::GetPose(series, 0)->GetPointData()->AddArray(shortArray);
  errors.Text.clear();
  merge->SetInputArrayName("Short");
  merge->Update();
  EXPECT_NE(errors.Text.find("5 values"), std::string::npos) << errors.Text;

  vtkNew<vtkAnimSegBoundaryRefinement> refine;
  ErrorCatcher refineErrors(refine);
  refine->SetInputData(series);
  refine->SetRestPoseData(source->GetRestPoseOutput());
  refine->SetInputArrayName("Bad");
  refine->Update();
  EXPECT_NE(refineErrors.Text.find("negative"), std::string::npos) << refineErrors.Text;
  refineErrors.Text.clear();
  refine->SetInputArrayName("Missing");
  refine->Update();
  EXPECT_NE(refineErrors.Text.find("Missing"), std::string::npos) << refineErrors.Text;
}

TEST(MotionMergeFilter, RefinementKeepsSegmentsAndIsThreadIndependent)
{
  auto source = MakeSource(4, 0.2);
  vtkNew<vtkAnimSegMotionMerge> merge;
  merge->SetInputConnection(source->GetOutputPort(0));
  merge->SetRestPoseConnection(source->GetOutputPort(1));
  merge->StartFromVerticesOn();
  merge->SetNumberOfRefinementIterations(0);
  merge->SetNumberOfSegments(12);
  merge->Update();
  const animseg::Labels before = PointLabels(merge->GetOutput(), 0, "SegmentId");
  const animseg::Triangles faces =
    vtkAnimSegEigen::ToTriangles(vtkAnimSegPoseSeries::GetPose(merge->GetOutput(), 0));
  animseg::Labels results[2];
  for (int threads : { 1, 2 })
  {
    vtkNew<vtkAnimSegBoundaryRefinement> refine;
    refine->SetInputConnection(merge->GetOutputPort());
    refine->SetRestPoseConnection(source->GetOutputPort(1));
    refine->SetNumberOfThreads(threads);
    refine->Update();
    results[threads - 1] = PointLabels(refine->GetOutput(), 0, "SegmentId");
    EXPECT_LE(refine->GetErrorAfter(), refine->GetErrorBefore());
    EXPECT_EQ(std::set<int>(before.data(), before.data() + before.size()),
      std::set<int>(results[threads - 1].data(),
        results[threads - 1].data() + results[threads - 1].size()));
    EXPECT_EQ(CountDisconnected(results[threads - 1], faces), 0);
  }
  EXPECT_EQ(results[0], results[1]);
  vtkNew<vtkAnimSegMotionMerge> merge2;
  merge2->SetInputConnection(source->GetOutputPort(0));
  merge2->SetRestPoseConnection(source->GetOutputPort(1));
  merge2->StartFromVerticesOn();
  merge2->SetNumberOfRefinementIterations(0);
  merge2->SetNumberOfSegments(12);
  merge2->SetNumberOfThreads(2);
  merge2->Update();
  EXPECT_EQ(PointLabels(merge2->GetOutput(), 0, "SegmentId"), before);
}

// -------------------------------------------------------------------------------------------
// Quality and timing of the default pipeline's kernels on the shared animations (printed only).
namespace
{
double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void RunDefaultPipeline(const std::string& name, const std::string& path, double referenceDiagonal,
  const std::map<int, double>& targets, const std::map<int, double>& prototype)
{
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  const std::vector<vtkPolyData*> poses =
    vtkAnimSegPoseSeries::CollectPoses(reader->GetSeriesOutput());
  ASSERT_EQ(poses.size(), 48u);
  const animseg::Points rest = vtkAnimSegEigen::ToPoints(reader->GetRestPoseOutput()->GetPoints());
  animseg::PoseList frames;
  for (vtkPolyData* p : poses)
  {
    frames.push_back(vtkAnimSegEigen::ToPoints(p->GetPoints()));
  }
  const animseg::Triangles faces = vtkAnimSegEigen::ToTriangles(poses[0]);
  const int n = static_cast<int>(rest.rows()), k = 48;
  const double diagonal = (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm();
  EXPECT_NEAR(diagonal, referenceDiagonal, 0.001);
  auto erms = [&](double squared) {
    return 1000.0 * std::sqrt(squared / (3.0 * n * k)) * 2.0 / diagonal;
  };

  std::map<int, double> best;
  for (int clusters : { 20 })
  {
    auto start = std::chrono::steady_clock::now();
    animseg::PoseFeatureRest featureRest;
    ASSERT_TRUE(featureRest.Build(rest, faces));
    animseg::PoseFeatureSelection selection;
    selection.RotationAngle = false;
    selection.RotationVector = true;
    std::vector<animseg::PoseFeatureValues> values;
    ASSERT_TRUE(animseg::ComputePoseFeaturesForPoses(featureRest, frames, selection, values));
    std::vector<Eigen::MatrixXd> features;
    for (const auto& v : values)
    {
      features.emplace_back(v.RotationVector);
    }
    const double featureTime = Seconds(start);
    start = std::chrono::steady_clock::now();
    animseg::PoseClusteringTopology topology;
    ASSERT_TRUE(topology.Build(n, faces));
    animseg::PoseClusteringParameters parameters;
    parameters.NumberOfClusters = clusters;
    std::vector<animseg::Labels> labelings;
    std::vector<int> counts;
    ASSERT_TRUE(animseg::ClusterPoses(topology, features, { animseg::VertexAreas(rest, faces) },
      parameters, labelings, counts));
    const double clusterTime = Seconds(start);
    start = std::chrono::steady_clock::now();
    animseg::Labels overSegmentation;
    int segments = 0;
    ASSERT_TRUE(animseg::ComputeOverSegmentation(
      topology.GetAdjacency(), labelings, overSegmentation, segments));
    const double overTime = Seconds(start);
    start = std::chrono::steady_clock::now();
    animseg::MotionMergeTree tree;
    ASSERT_TRUE(animseg::BuildMotionMergeTree(rest, frames, faces, overSegmentation, tree));
    const double mergeTime = Seconds(start);
    std::printf("%s (%d vertices), %d clusters per pose -> %d over-segments. features %.3f s, "
                "clustering %.3f s, over-segmentation %.3f s, merge tree %.3f s\n",
      name.c_str(), n, clusters, segments, featureTime, clusterTime, overTime, mergeTime);
    for (int count : { 10, 14, 18, 24, 30, 40 })
    {
      start = std::chrono::steady_clock::now();
      animseg::Labels merged, refined;
      ASSERT_TRUE(tree.Cut(count, merged));
      const double cutTime = Seconds(start);
      start = std::chrono::steady_clock::now();
      animseg::MotionMergeRefineResult result;
      ASSERT_TRUE(animseg::CutAndRefine(tree, rest, frames, faces, count,
        animseg::MotionMergeRefineParameters(), refined, result));
      const double refineTime = Seconds(start);
      const double e = erms(result.Error);
      std::printf("  %2d segments: E_RMS merged %6.3f one-stage %6.3f two-stage %6.3f -> %6.3f; "
                  "cut %.2f ms, cut and refine %.3f s\n",
        count, erms(tree.TotalResidual(count)), erms(result.OneStageError),
        erms(result.TwoStageError), e, 1000.0 * cutTime, refineTime);
      EXPECT_EQ(CountDisconnected(refined, faces), 0);
      best[count] = best.count(count) ? std::min(best[count], e) : e;
    }
  }
  std::printf("%s default (K = 20, CutAndRefine):", name.c_str());
  for (const auto& b : best)
  {
    std::printf("  %d: %.3f", b.first, b.second);
    auto target = targets.find(b.first);
    if (target != targets.end())
    {
      EXPECT_LT(b.second, target->second) << "k-means reference at " << b.first;
      std::printf(" (prototype %.2f)", prototype.at(b.first));
    }
  }
  std::printf("\n");
}
} // namespace

TEST(MotionMergeQuality, ElephantGallopDefaultPipeline)
{
  const std::string dir = animseg_test::SharedDataDirectory();
  if (dir.empty())
  {
    GTEST_SKIP() << "ANIMSEG_SHARED_DATA not set or absent";
  }
  // Checked against the k-means reference figures of issue 6 (19.4 / 12.3 / 6.9).
  RunDefaultPipeline("elephant-gallop", dir + "/elephant-gallop/elephant-gallop.pvd", 2.477,
    { { 10, 19.4 }, { 18, 12.3 }, { 30, 6.9 } }, { { 10, 7.44 }, { 18, 3.82 }, { 30, 2.60 } });
}
