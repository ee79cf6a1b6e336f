#include "vtkAnimSegColorPropagation.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSequenceReader.h"

#include "ColorTestUtilities.h"
#include "FilterTestUtilities.h"
#include "vtkAnimSegEigen.h"

#include "vtkExecutive.h"
#include "vtkIntArray.h"
#include "vtkLookupTable.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <sys/stat.h>

using animseg::Labels;
using animseg::Points;
using animseg::Triangles;

namespace
{
struct Grid
{
  Points P;
  Triangles F;
  animseg::PoseList frames;
  Grid(int nx, int ny, int poses)
  {
    animseg_test::MakeGrid(nx, ny, P, F);
    for (int i = 0; i < poses; ++i)
    {
      Points q = P;
      q.col(2).array() += 0.1 * i;
      frames.push_back(q);
    }
  }
};

vtkSmartPointer<vtkIntArray> SegmentArray(const Labels& labels, const char* name = "SegmentId")
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(labels.size());
  for (Eigen::Index i = 0; i < labels.size(); ++i)
  {
    a->SetValue(i, labels[i]);
  }
  return a;
}

Labels IndexLabels(vtkPolyData* pose, const char* name = "SegmentColorIndex")
{
  vtkDataArray* a = pose->GetPointData()->GetArray(name);
  Labels l(a ? a->GetNumberOfTuples() : 0);
  for (Eigen::Index i = 0; i < l.size(); ++i)
  {
    l[i] = static_cast<int>(a->GetComponent(i, 0));
  }
  return l;
}

Labels SegmentLabels(vtkPolyData* pose)
{
  return IndexLabels(pose, "SegmentId");
}

/// Every vertex's RGB equals the palette colour of its index.
void ExpectRGBMatchesIndex(vtkPolyData* pose)
{
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(pose->GetPointData()->GetArray("SegmentColor"));
  auto* idx = vtkIntArray::SafeDownCast(pose->GetPointData()->GetArray("SegmentColorIndex"));
  ASSERT_NE(rgb, nullptr);
  ASSERT_NE(idx, nullptr);
  ASSERT_EQ(rgb->GetNumberOfComponents(), 3);
  ASSERT_EQ(rgb->GetNumberOfTuples(), pose->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pose->GetNumberOfPoints(); ++i)
  {
    unsigned char c[3];
    vtkAnimSegColorPropagation::GetPaletteColor(idx->GetValue(i), c);
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_EQ(rgb->GetTypedComponent(i, k), c[k]) << "point " << i;
    }
  }
}
} // namespace

TEST(ColorPropagationFilter, SharedSegmentationGivesOneSharedArray)
{
  Grid g(30, 20, 4);
  auto series = animseg_test::MakeSeries(g.frames, g.F);
  const Labels segments = animseg_test::BfsRegions(static_cast<int>(g.P.rows()), g.F, 18, 1);
  auto array = SegmentArray(segments);
  for (int p = 0; p < 4; ++p)
  {
    vtkAnimSegPoseSeries::GetPose(series, p)->GetPointData()->AddArray(array);
  }
  const std::vector<int> before = animseg_test::PointArrayCounts(series);
  vtkNew<vtkAnimSegColorPropagation> filter;
  filter->SetInputData(series);
  filter->Update();
  vtkDataObject* out = filter->GetOutputDataObject(0);
  ASSERT_EQ(vtkAnimSegPoseSeries::GetNumberOfPoses(out), 4);
  EXPECT_TRUE(filter->GetSharedSegmentation());
  EXPECT_EQ(filter->GetNumberOfDistinctSegmentations(), 1);
  EXPECT_GT(filter->GetNumberOfColors(), 1);
  EXPECT_LE(filter->GetNumberOfColors(), 12);
  vtkDataArray* first = vtkAnimSegPoseSeries::GetPose(out, 0)->GetPointData()->GetArray("SegmentColor");
  vtkDataArray* firstIndex =
    vtkAnimSegPoseSeries::GetPose(out, 0)->GetPointData()->GetArray("SegmentColorIndex");
  for (int p = 0; p < 4; ++p)
  {
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(out, p);
    EXPECT_EQ(pose->GetPointData()->GetArray("SegmentColor"), first) << "one shared object";
    EXPECT_EQ(pose->GetPointData()->GetArray("SegmentColorIndex"), firstIndex);
    ExpectRGBMatchesIndex(pose);
  }
  EXPECT_EQ(animseg_test::CountColorConflicts(
              g.F, segments, IndexLabels(vtkAnimSegPoseSeries::GetPose(out, 0))), 0);
  EXPECT_EQ(animseg_test::PointArrayCounts(series), before) << "input untouched";
}

TEST(ColorPropagationFilter, EqualValuesInDifferentObjectsCountAsShared)
{
  Grid g(20, 20, 3);
  auto series = animseg_test::MakeSeries(g.frames, g.F);
  const Labels segments = animseg_test::BfsRegions(static_cast<int>(g.P.rows()), g.F, 9, 2);
  for (int p = 0; p < 3; ++p)
  {
    vtkAnimSegPoseSeries::GetPose(series, p)->GetPointData()->AddArray(SegmentArray(segments));
  }
  vtkNew<vtkAnimSegColorPropagation> filter;
  filter->SetInputData(series);
  filter->Update();
  vtkDataObject* out = filter->GetOutputDataObject(0);
  EXPECT_TRUE(filter->GetSharedSegmentation());
  EXPECT_EQ(vtkAnimSegPoseSeries::GetPose(out, 0)->GetPointData()->GetArray("SegmentColor"),
    vtkAnimSegPoseSeries::GetPose(out, 2)->GetPointData()->GetArray("SegmentColor"));
}

TEST(ColorPropagationFilter, PerPoseSegmentationsArePropagated)
{
  const int nx = 20, ny = 10;
  Grid g(nx, ny, 3);
  auto series = animseg_test::MakeSeries(g.frames, g.F);
  // pose 0: 8 | 12 columns; pose 1: 8 | 7 | 5 (the right part splits); pose 2 = pose 1.
  Labels s0(nx * ny), s1(nx * ny);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      s0[j * nx + i] = i < 8 ? 0 : 1;
      s1[j * nx + i] = i < 8 ? 3 : (i < 15 ? 4 : 5);
    }
  }
  vtkAnimSegPoseSeries::GetPose(series, 0)->GetPointData()->AddArray(SegmentArray(s0));
  vtkAnimSegPoseSeries::GetPose(series, 1)->GetPointData()->AddArray(SegmentArray(s1));
  vtkAnimSegPoseSeries::GetPose(series, 2)->GetPointData()->AddArray(SegmentArray(s1));
  vtkNew<vtkAnimSegColorPropagation> filter;
  filter->SetInputData(series);
  filter->Update();
  vtkDataObject* out = filter->GetOutputDataObject(0);
  EXPECT_FALSE(filter->GetSharedSegmentation());
  EXPECT_EQ(filter->GetNumberOfDistinctSegmentations(), 2);
  const Labels c0 = IndexLabels(vtkAnimSegPoseSeries::GetPose(out, 0));
  const Labels c1 = IndexLabels(vtkAnimSegPoseSeries::GetPose(out, 1));
  EXPECT_EQ(c1[0], c0[0]);
  EXPECT_EQ(c1[10], c0[19]) << "the larger half keeps the colour";
  EXPECT_NE(c1[19], c0[19]);
  EXPECT_EQ(animseg_test::CountColorConflicts(g.F, s1, c1), 0);
  EXPECT_NE(vtkAnimSegPoseSeries::GetPose(out, 0)->GetPointData()->GetArray("SegmentColor"),
    vtkAnimSegPoseSeries::GetPose(out, 1)->GetPointData()->GetArray("SegmentColor"));
  EXPECT_EQ(vtkAnimSegPoseSeries::GetPose(out, 1)->GetPointData()->GetArray("SegmentColor"),
    vtkAnimSegPoseSeries::GetPose(out, 2)->GetPointData()->GetArray("SegmentColor"))
    << "consecutive equal segmentations share their arrays";
  for (int p = 0; p < 3; ++p)
  {
    ExpectRGBMatchesIndex(vtkAnimSegPoseSeries::GetPose(out, p));
  }

  // Without propagation, pose 1 is coloured on its own (its first segment, the 8 columns,
  // which is the largest, gets red, as does pose 0's 12-column segment).
  filter->PropagateColorsOff();
  filter->Update();
  out = filter->GetOutputDataObject(0);
  const Labels d1 = IndexLabels(vtkAnimSegPoseSeries::GetPose(out, 1));
  EXPECT_EQ(d1[0], 0);
  EXPECT_EQ(animseg_test::CountColorConflicts(g.F, s1, d1), 0);
}

TEST(ColorPropagationFilter, DeterministicForThreadCounts)
{
  Grid g(40, 30, 5);
  auto series = animseg_test::MakeSeries(g.frames, g.F);
  for (int p = 0; p < 5; ++p)
  {
    vtkAnimSegPoseSeries::GetPose(series, p)->GetPointData()->AddArray(SegmentArray(
      animseg_test::BfsRegions(static_cast<int>(g.P.rows()), g.F, 12 + 5 * p, 40 + p)));
  }
  std::vector<Labels> results[2];
  for (int t = 0; t < 2; ++t)
  {
    vtkNew<vtkAnimSegColorPropagation> filter;
    filter->SetNumberOfThreads(t + 1);
    filter->SetInputData(series);
    filter->Update();
    for (int p = 0; p < 5; ++p)
    {
      vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(filter->GetOutputDataObject(0), p);
      results[t].push_back(IndexLabels(pose));
      EXPECT_EQ(animseg_test::CountColorConflicts(g.F, SegmentLabels(pose), results[t].back()), 0);
    }
  }
  for (int p = 0; p < 5; ++p)
  {
    EXPECT_EQ(results[0][p], results[1][p]);
  }
}

TEST(ColorPropagationFilter, ArrayNamesAreProperties)
{
  Grid g(10, 10, 2);
  auto series = animseg_test::MakeSeries(g.frames, g.F);
  auto array = SegmentArray(animseg_test::BfsRegions(100, g.F, 4, 3), "Parts");
  for (int p = 0; p < 2; ++p)
  {
    vtkAnimSegPoseSeries::GetPose(series, p)->GetPointData()->AddArray(array);
  }
  vtkNew<vtkAnimSegColorPropagation> filter;
  filter->SetInputData(series);
  filter->SetSegmentArrayName("Parts");
  filter->SetColorArrayName("RGB");
  filter->SetColorIndexArrayName("Index");
  filter->Update();
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(filter->GetOutputDataObject(0), 1);
  EXPECT_NE(pose->GetPointData()->GetArray("RGB"), nullptr);
  EXPECT_NE(pose->GetPointData()->GetArray("Index"), nullptr);
}

TEST(ColorPropagationFilter, ErrorsNameThePose)
{
  Grid g(10, 10, 3);
  auto series = animseg_test::MakeSeries(g.frames, g.F);
  auto array = SegmentArray(animseg_test::BfsRegions(100, g.F, 4, 3));
  vtkAnimSegPoseSeries::GetPose(series, 0)->GetPointData()->AddArray(array);
  vtkAnimSegPoseSeries::GetPose(series, 1)->GetPointData()->AddArray(array);
  vtkNew<vtkAnimSegColorPropagation> filter;
  filter->SetInputData(series);
  filter->GlobalWarningDisplayOff();
  EXPECT_EQ(filter->GetExecutive()->Update(), 0) << "pose 2 has no SegmentId";
  vtkAnimSegPoseSeries::GetPose(series, 2)->GetPointData()->AddArray(array);
  filter->Modified();
  EXPECT_EQ(filter->GetExecutive()->Update(), 1);
  auto bad = SegmentArray(animseg_test::BfsRegions(100, g.F, 4, 3));
  bad->SetValue(7, -1);
  vtkAnimSegPoseSeries::GetPose(series, 2)->GetPointData()->AddArray(bad);
  filter->Modified();
  EXPECT_EQ(filter->GetExecutive()->Update(), 0) << "negative label";
  vtkAnimSegPoseSeries::GetPose(series, 2)->GetPointData()->AddArray(array);
  filter->SetColorIndexArrayName("SegmentColor");
  EXPECT_EQ(filter->GetExecutive()->Update(), 0) << "equal output names";
  filter->GlobalWarningDisplayOn();
}

TEST(ColorPropagationFilter, PaletteAndLookupTable)
{
  unsigned char rgb[3];
  vtkAnimSegColorPropagation::GetPaletteColor(2, rgb);
  EXPECT_EQ(rgb[0], 0);
  EXPECT_EQ(rgb[2], 255);
  vtkNew<vtkLookupTable> lut;
  vtkAnimSegColorPropagation::FillLookupTable(lut, 15);
  EXPECT_EQ(lut->GetNumberOfTableValues(), 15);
  for (int i = 0; i < 15; ++i)
  {
    double mapped[3], palette[3];
    lut->GetColor(static_cast<double>(i), mapped);
    vtkAnimSegColorPropagation::GetPaletteColorDouble(i, palette);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(mapped[c], palette[c], 1e-9) << "index " << i;
    }
  }
}

TEST(ColorPropagationFilter, HorseAtThreeResolutions)
{
  const std::string dir = animseg_test::SharedDataDirectory();
  Points P;
  Triangles F;
  if (dir.empty() || !animseg_test::ReadObj(dir + "/horse-gallop/0001.obj", P, F))
  {
    GTEST_SKIP() << "horse-gallop/0001.obj not found (ANIMSEG_SHARED_DATA)";
  }
  // One pose at 10, 18 and 40 generated segments, as three leaves.
  auto series = animseg_test::MakeSeries({ P, P, P }, F);
  std::vector<Labels> labels;
  int leaf = 0;
  for (int k : { 10, 18, 40 })
  {
    labels.push_back(animseg_test::BfsRegions(static_cast<int>(P.rows()), F, k, 11u * k));
    vtkAnimSegPoseSeries::GetPose(series, leaf++)->GetPointData()->AddArray(SegmentArray(labels.back()));
  }
  vtkNew<vtkAnimSegColorPropagation> filter;
  filter->SetInputData(series);
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfDistinctSegmentations(), 3);
  for (int p = 0; p < 3; ++p)
  {
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(filter->GetOutputDataObject(0), p);
    EXPECT_EQ(animseg_test::CountColorConflicts(F, labels[p], IndexLabels(pose)), 0) << p;
    ExpectRGBMatchesIndex(pose);
  }
}

TEST(ColorPropagationFilter, ReferenceColoringCarriesColoursAcrossResolutions)
{
  const int nx = 20, ny = 10;
  Grid g(nx, ny, 2);
  Labels coarse(nx * ny), fine(nx * ny);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      coarse[j * nx + i] = i < 8 ? 0 : 1;
      fine[j * nx + i] = i < 8 ? (j < 3 ? 2 : 3) : (i < 15 ? 4 : 5);
    }
  }
  auto colourOf = [&](const Labels& labels, vtkAnimSegColorPropagation* filter) {
    auto series = animseg_test::MakeSeries(g.frames, g.F);
    auto array = SegmentArray(labels);
    for (int p = 0; p < 2; ++p)
    {
      vtkAnimSegPoseSeries::GetPose(series, p)->GetPointData()->AddArray(array);
    }
    filter->SetInputData(series);
    filter->Update();
    return vtkSmartPointer<vtkPolyData>(vtkAnimSegPoseSeries::GetPose(filter->GetOutputDataObject(0), 0));
  };
  vtkNew<vtkAnimSegColorPropagation> filter;
  vtkSmartPointer<vtkPolyData> first = colourOf(coarse, filter);
  const Labels c0 = IndexLabels(first);
  filter->SetReferenceColoring(first->GetPointData()->GetArray("SegmentId"),
    first->GetPointData()->GetArray("SegmentColorIndex"));
  EXPECT_TRUE(filter->HasReferenceColoring());
  vtkSmartPointer<vtkPolyData> second = colourOf(fine, filter);
  const Labels c1 = IndexLabels(second);
  EXPECT_TRUE(filter->GetSharedSegmentation());
  EXPECT_EQ(c1[5 * nx], c0[0]) << "the larger piece of the left part keeps its colour";
  EXPECT_EQ(c1[10], c0[19]) << "the larger piece of the right part keeps its colour";
  EXPECT_EQ(animseg_test::CountColorConflicts(g.F, fine, c1), 0);
  EXPECT_EQ(vtkAnimSegPoseSeries::GetPose(filter->GetOutputDataObject(0), 1)
              ->GetPointData()->GetArray("SegmentColor"),
    second->GetPointData()->GetArray("SegmentColor"))
    << "still one shared array";
  // A reference of the wrong size is an error.
  vtkNew<vtkIntArray> small;
  small->SetNumberOfValues(3);
  small->FillValue(0);
  filter->SetReferenceColoring(small, small);
  filter->GlobalWarningDisplayOff();
  EXPECT_EQ(filter->GetExecutive()->Update(), 0);
  filter->GlobalWarningDisplayOn();
  filter->ClearReferenceColoring();
  EXPECT_FALSE(filter->HasReferenceColoring());
  EXPECT_EQ(filter->GetExecutive()->Update(), 1);
}

namespace
{
/// The real pipeline (default method) on every 4th frame of a shared animation, re-targeted to
/// 10, 18 and 40 segments; each result coloured with the previous one as reference: no two
/// adjacent segments alike, at most 12 colours, most colours kept from one count to the next.
void ExpectPipelineColoursAt10_18_40Segments(const std::string& animation)
{
  const std::string dir = animseg_test::SharedDataDirectory();
  struct stat info;
  if (dir.empty() || stat((dir + "/" + animation).c_str(), &info) != 0)
  {
    GTEST_SKIP() << animation << " not found (ANIMSEG_SHARED_DATA)";
  }
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName((dir + "/" + animation).c_str());
  reader->SetStride(4);
  vtkNew<vtkAnimSegSegmentation> segmentation;
  segmentation->SetInputConnection(reader->GetOutputPort(0));
  segmentation->SetRestPoseConnection(reader->GetOutputPort(1));
  vtkNew<vtkAnimSegColorPropagation> colours;
  colours->SetInputConnection(segmentation->GetOutputPort());
  Triangles F;
  Labels previousColors;
  for (int k : { 10, 18, 40 })
  {
    segmentation->SetNumberOfSegments(k);
    colours->Update();
    vtkDataObject* out = colours->GetOutputDataObject(0);
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(out, 0);
    ASSERT_NE(pose, nullptr);
    if (F.rows() == 0)
    {
      F = vtkAnimSegEigen::ToTriangles(pose);
    }
    EXPECT_TRUE(colours->GetSharedSegmentation());
    const Labels segments = SegmentLabels(pose);
    const Labels colors = IndexLabels(pose);
    std::set<int> distinct(segments.data(), segments.data() + segments.size());
    EXPECT_EQ(static_cast<int>(distinct.size()), k);
    int pairs = 0;
    EXPECT_EQ(animseg_test::CountColorConflicts(F, segments, colors, &pairs), 0) << k << " segments";
    EXPECT_GT(pairs, k - 2);
    EXPECT_LE(colours->GetNumberOfColors(), 12);
    ExpectRGBMatchesIndex(pose);
    if (previousColors.size() == colors.size())
    {
      const double kept = (previousColors.array() == colors.array()).cast<double>().mean();
      std::printf("%s %d segments: %.0f%% of the vertices keep their colour\n", animation.c_str(),
        k, 100 * kept);
      EXPECT_GT(kept, 0.5) << "refining keeps most colours";
    }
    previousColors = colors;
    colours->SetReferenceColoring(pose->GetPointData()->GetArray("SegmentId"),
      pose->GetPointData()->GetArray("SegmentColorIndex"));
  }
}
} // namespace

TEST(ColorPropagationFilter, HorsePipelineAt10_18_40Segments)
{
  ExpectPipelineColoursAt10_18_40Segments("horse-gallop");
}

TEST(ColorPropagationFilter, ElephantPipelineAt10_18_40Segments)
{
  ExpectPipelineColoursAt10_18_40Segments("elephant-gallop");
}

TEST(ColorPropagationFilter, HorseVariableModeIsPropagatedPoseToPose)
{
  const std::string dir = animseg_test::SharedDataDirectory();
  struct stat info;
  if (dir.empty() || stat((dir + "/horse-gallop/0001.obj").c_str(), &info) != 0)
  {
    GTEST_SKIP() << "horse-gallop not found (ANIMSEG_SHARED_DATA)";
  }
  // The paper's variable segmentation (one segmentation per pose) on every 6th frame.
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName((dir + "/horse-gallop").c_str());
  reader->SetStride(6);
  vtkNew<vtkAnimSegSegmentation> segmentation;
  segmentation->SetInputConnection(reader->GetOutputPort(0));
  segmentation->SetRestPoseConnection(reader->GetOutputPort(1));
  segmentation->SetMethodToFaithful();
  segmentation->SetOverSegmentationMode(2);
  vtkNew<vtkAnimSegColorPropagation> colours;
  colours->SetInputConnection(segmentation->GetOutputPort());
  colours->Update();
  vtkDataObject* out = colours->GetOutputDataObject(0);
  const int k = vtkAnimSegPoseSeries::GetNumberOfPoses(out);
  ASSERT_GE(k, 2);
  EXPECT_FALSE(colours->GetSharedSegmentation());
  EXPECT_GE(colours->GetNumberOfDistinctSegmentations(), 2);
  const Triangles F = vtkAnimSegEigen::ToTriangles(vtkAnimSegPoseSeries::GetPose(out, 0));
  Labels previous;
  double keptSum = 0.0;
  for (int p = 0; p < k; ++p)
  {
    vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(out, p);
    const Labels colors = IndexLabels(pose);
    EXPECT_EQ(animseg_test::CountColorConflicts(F, SegmentLabels(pose), colors), 0) << "pose " << p;
    ExpectRGBMatchesIndex(pose);
    if (p > 0)
    {
      keptSum += (previous.array() == colors.array()).cast<double>().mean();
    }
    previous = colors;
  }
  // Colouring every pose on its own keeps fewer colours.
  colours->PropagateColorsOff();
  colours->Update();
  out = colours->GetOutputDataObject(0);
  double independentSum = 0.0;
  for (int p = 0; p < k; ++p)
  {
    const Labels colors = IndexLabels(vtkAnimSegPoseSeries::GetPose(out, p));
    if (p > 0)
    {
      independentSum += (previous.array() == colors.array()).cast<double>().mean();
    }
    previous = colors;
  }
  std::printf("horse variable mode, %d poses: on average %.0f%% of the vertices keep their colour "
              "from one pose to the next (%.0f%% when each pose is coloured on its own)\n",
    k, 100 * keptSum / (k - 1), 100 * independentSum / (k - 1));
  EXPECT_GT(keptSum / (k - 1), 0.5);
  EXPECT_GE(keptSum, independentSum);
}
