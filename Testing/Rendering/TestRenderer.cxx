#include "vtkAnimSegColorPropagation.h"
#include "vtkAnimSegRenderer.h"

#include "ColorTestUtilities.h"
#include "FilterTestUtilities.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include "RenderingTestUtilities.h"

#include <array>
#include <fstream>
#include <iterator>
#include <cstdio>
#include <cstdlib>
#include <set>

using animseg::Labels;
using animseg::Points;
using animseg::Triangles;

namespace
{
using animseg_test::DifferentPixels;
using animseg_test::OutputDirectory;

vtkSmartPointer<vtkIntArray> SegmentArray(const Labels& labels)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName("SegmentId");
  a->SetNumberOfValues(labels.size());
  for (Eigen::Index i = 0; i < labels.size(); ++i)
  {
    a->SetValue(i, labels[i]);
  }
  return a;
}

/// A coloured series: `poses` copies of a bumpy grid with k BFS regions, through the filter.
vtkSmartPointer<vtkMultiBlockDataSet> ColouredGrid(int poses, int k, Triangles* trianglesOut = nullptr)
{
  Points P;
  Triangles F;
  animseg_test::MakeGrid(40, 30, P, F);
  animseg::PoseList frames;
  for (int p = 0; p < poses; ++p)
  {
    Points q = P;
    for (Eigen::Index i = 0; i < q.rows(); ++i)
    {
      q(i, 2) = 2.0 * std::sin(0.2 * q(i, 0) + p) * std::cos(0.15 * q(i, 1));
    }
    frames.push_back(q);
  }
  auto series = animseg_test::MakeSeries(frames, F);
  auto labels = SegmentArray(animseg_test::BfsRegions(static_cast<int>(P.rows()), F, k, 5));
  for (int p = 0; p < poses; ++p)
  {
    vtkAnimSegPoseSeries::GetPose(series, p)->GetPointData()->AddArray(labels);
  }
  vtkNew<vtkAnimSegColorPropagation> colours;
  colours->SetInputData(series);
  colours->Update();
  auto out = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  out->ShallowCopy(colours->GetOutputDataObject(0));
  if (trianglesOut)
  {
    *trianglesOut = F;
  }
  return out;
}

using RGB = std::array<int, 3>;

std::set<RGB> PoseColors(vtkPolyData* pose)
{
  std::set<RGB> colors;
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(pose->GetPointData()->GetArray("SegmentColor"));
  for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
  {
    colors.insert({ rgb->GetTypedComponent(i, 0), rgb->GetTypedComponent(i, 1),
      rgb->GetTypedComponent(i, 2) });
  }
  return colors;
}

struct PixelStats
{
  long Foreground = 0;      // pixels differing from the background
  long SegmentColored = 0;  // foreground pixels equal (+-2) to a segment colour
  std::set<RGB> SeenSegmentColors;
};

PixelStats Analyse(vtkImageData* image, const std::set<RGB>& colors, RGB background,
  int x0 = 0, int y0 = 0, int x1 = -1, int y1 = -1)
{
  PixelStats stats;
  int dims[3];
  image->GetDimensions(dims);
  if (x1 < 0)
  {
    x1 = dims[0];
    y1 = dims[1];
  }
  const int nc = image->GetNumberOfScalarComponents();
  for (int y = y0; y < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      const auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
      const RGB c = { p[0], p[1], p[2] };
      (void)nc;
      if (std::abs(c[0] - background[0]) + std::abs(c[1] - background[1]) +
          std::abs(c[2] - background[2]) <= 3)
      {
        continue;
      }
      ++stats.Foreground;
      for (const RGB& s : colors)
      {
        if (std::abs(c[0] - s[0]) <= 2 && std::abs(c[1] - s[1]) <= 2 && std::abs(c[2] - s[2]) <= 2)
        {
          ++stats.SegmentColored;
          stats.SeenSegmentColors.insert(s);
          break;
        }
      }
    }
  }
  return stats;
}

void TopView(vtkAnimSegRenderer* r)
{
  r->SetViewDirection(0, 0, -1);
  r->SetViewUp(0, 1, 0);
}
} // namespace

TEST(Renderer, UnlitImageShowsOnlySegmentColours)
{
  auto series = ColouredGrid(1, 12);
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, 0);
  vtkNew<vtkAnimSegRenderer> renderer;
  TopView(renderer);
  renderer->LightingOff();
  renderer->ShowLegendOff();
  renderer->ShowCaptionsOff();
  renderer->SetPanelSize(300, 240);
  renderer->AddPanel(pose, "SegmentColor", "grid");
  ASSERT_EQ(renderer->Render(), 1);
  vtkImageData* image = renderer->GetImage();
  ASSERT_NE(image, nullptr);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 300);
  EXPECT_EQ(dims[1], 240);
  const std::set<RGB> colors = PoseColors(pose);
  const PixelStats stats = Analyse(image, colors, { 255, 255, 255 });
  EXPECT_GT(stats.Foreground, 300L * 240L / 5) << "not blank";
  // Boundary triangles blend the colours of their vertices; the rest is exactly a segment colour.
  EXPECT_GT(stats.SegmentColored, stats.Foreground * 7 / 10)
    << stats.SegmentColored << " of " << stats.Foreground;
  EXPECT_EQ(stats.SeenSegmentColors.size(), colors.size()) << "every segment colour is visible";
}

TEST(Renderer, PaletteIndexArrayLooksLikeTheRGBArray)
{
  auto series = ColouredGrid(1, 9);
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, 0);
  vtkSmartPointer<vtkImageData> images[2];
  const char* names[2] = { "SegmentColor", "SegmentColorIndex" };
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkAnimSegRenderer> renderer;
    TopView(renderer);
    renderer->LightingOff();
    renderer->ShowLegendOff();
    renderer->SetPanelSize(200, 160);
    renderer->AddPanel(pose, names[i], nullptr);
    ASSERT_EQ(renderer->Render(), 1);
    images[i] = renderer->GetImage();
  }
  const long different = DifferentPixels(images[0], images[1]);
  EXPECT_GE(different, 0);
  EXPECT_LT(different, 200L * 160L / 50) << "the palette LUT maps index i to colour i";
}

TEST(Renderer, LegendCaptionsAndScalarArraysRender)
{
  auto series = ColouredGrid(1, 15);
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, 0);
  vtkNew<vtkDoubleArray> height;
  height->SetName("Height");
  height->SetNumberOfValues(pose->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pose->GetNumberOfPoints(); ++i)
  {
    height->SetValue(i, pose->GetPoint(i)[2]);
  }
  pose->GetPointData()->AddArray(height);
  vtkSmartPointer<vtkImageData> plain, legend, scalar;
  for (int mode = 0; mode < 3; ++mode)
  {
    vtkNew<vtkAnimSegRenderer> renderer;
    TopView(renderer);
    renderer->SetShowLegend(mode > 0);
    renderer->SetShowCaptions(mode > 0);
    renderer->SetPanelSize(300, 300);
    renderer->AddPanel(pose, mode == 2 ? "Height" : "SegmentColor", "caption");
    ASSERT_EQ(renderer->Render(), 1);
    (mode == 0 ? plain : mode == 1 ? legend : scalar) = renderer->GetImage();
    const PixelStats stats = Analyse(renderer->GetImage(), {}, { 255, 255, 255 });
    EXPECT_GT(stats.Foreground, 300L * 300L / 10) << "mode " << mode;
  }
  EXPECT_GT(DifferentPixels(plain, legend), 200) << "the legend and caption add pixels";
  EXPECT_GT(DifferentPixels(legend, scalar), 1000) << "another array, another image";
}

TEST(Renderer, ContactSheetOfPoses)
{
  auto series = ColouredGrid(4, 10);
  vtkNew<vtkAnimSegRenderer> renderer;
  TopView(renderer);
  renderer->LightingOff();
  renderer->ShowLegendOff();
  renderer->SetPanelSize(160, 120);
  EXPECT_EQ(renderer->AddPosesOfSeries(series, "SegmentColor", 1, 0), 4);
  EXPECT_EQ(renderer->GetNumberOfPanels(), 4);
  const std::string file = OutputDirectory() + "/TestRendererContactSheet.png";
  std::remove(file.c_str());
  ASSERT_EQ(renderer->WritePNG(file.c_str()), 1);
  vtkImageData* image = renderer->GetImage();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 320) << "2 columns (ceil sqrt 4)";
  EXPECT_EQ(dims[1], 240);
  const std::set<RGB> colors = PoseColors(vtkAnimSegPoseSeries::GetPose(series, 0));
  for (int q = 0; q < 4; ++q)
  {
    const int x0 = (q % 2) * 160, y0 = (q / 2) * 120;
    const PixelStats stats = Analyse(image, colors, { 255, 255, 255 }, x0, y0, x0 + 160, y0 + 120);
    EXPECT_GT(stats.Foreground, 160L * 120L / 5) << "panel " << q << " not blank";
    EXPECT_GT(stats.SegmentColored, stats.Foreground / 2) << "panel " << q;
  }
  vtkNew<vtkPNGReader> reader;
  ASSERT_TRUE(reader->CanReadFile(file.c_str()));
  reader->SetFileName(file.c_str());
  reader->Update();
  reader->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 320);
  EXPECT_EQ(dims[1], 240);
  renderer->SetColumns(4);
  ASSERT_EQ(renderer->Render(), 1);
  renderer->GetImage()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 640);
  EXPECT_EQ(dims[1], 120);
}

TEST(Renderer, WritePNGReplacesOnlyAnimSegsImages)
{
  auto series = ColouredGrid(1, 4);
  vtkPolyData* pose = vtkAnimSegPoseSeries::GetPose(series, 0);
  vtkNew<vtkAnimSegRenderer> renderer;
  renderer->SetPanelSize(32, 32);
  renderer->AddPanel(pose, "SegmentColor", "pose");
  auto slurp = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const std::string ours = OutputDirectory() + "/TestRendererOwn.png";
  std::remove(ours.c_str());
  ASSERT_EQ(renderer->WritePNG(ours.c_str()), 1);
  EXPECT_NE(slurp(ours).find(std::string("tEXtSoftware\0AnimSeg ", 20)), std::string::npos);
  ASSERT_EQ(renderer->WritePNG(ours.c_str()), 1); // its own image: replaced
  const std::string foreign = OutputDirectory() + "/TestRendererForeign.png";
  std::ofstream(foreign, std::ios::binary) << "not AnimSeg's";
  renderer->GlobalWarningDisplayOff();
  EXPECT_EQ(renderer->WritePNG(foreign.c_str()), 0);
  EXPECT_EQ(slurp(foreign), "not AnimSeg's");
  // Nor a panel's source file, even one AnimSeg wrote.
  vtkAnimSegPoseSeries::SetPoseFileName(pose, ours);
  const std::string before = slurp(ours);
  EXPECT_EQ(renderer->WritePNG(ours.c_str()), 0);
  EXPECT_EQ(slurp(ours), before);
  renderer->GlobalWarningDisplayOn();
  std::remove(foreign.c_str());
  std::remove(ours.c_str());
}

TEST(Renderer, NoPanelIsAnError)
{
  vtkNew<vtkAnimSegRenderer> renderer;
  renderer->GlobalWarningDisplayOff();
  EXPECT_EQ(renderer->Render(), 0);
  EXPECT_EQ(renderer->WritePNG(""), 0);
  renderer->GlobalWarningDisplayOn();
}

TEST(Renderer, HorseAtThreeResolutions)
{
  const std::string dir = animseg_test::SharedDataDirectory();
  Points P;
  Triangles F;
  if (dir.empty() || !animseg_test::ReadObj(dir + "/horse-gallop/0001.obj", P, F))
  {
    GTEST_SKIP() << "horse-gallop/0001.obj not found (ANIMSEG_SHARED_DATA)";
  }
  auto series = animseg_test::MakeSeries({ P, P, P }, F);
  const int ks[3] = { 10, 18, 40 };
  for (int i = 0; i < 3; ++i)
  {
    vtkAnimSegPoseSeries::GetPose(series, i)->GetPointData()->AddArray(
      SegmentArray(animseg_test::BfsRegions(static_cast<int>(P.rows()), F, ks[i], 11u * ks[i])));
  }
  vtkNew<vtkAnimSegColorPropagation> colours;
  colours->SetInputData(series);
  colours->Update();
  vtkNew<vtkAnimSegRenderer> renderer;
  renderer->SetPanelSize(400, 300);
  renderer->SetColumns(3);
  for (int i = 0; i < 3; ++i)
  {
    const std::string caption = std::to_string(ks[i]) + " regions";
    renderer->AddPanel(vtkAnimSegPoseSeries::GetPose(colours->GetOutputDataObject(0), i),
      "SegmentColor", caption.c_str());
  }
  const std::string file = OutputDirectory() + "/TestRendererHorse.png";
  ASSERT_EQ(renderer->WritePNG(file.c_str()), 1);
  for (int q = 0; q < 3; ++q)
  {
    const PixelStats stats =
      Analyse(renderer->GetImage(), {}, { 255, 255, 255 }, q * 400, 0, q * 400 + 400, 300);
    EXPECT_GT(stats.Foreground, 400L * 300L / 20) << "panel " << q;
  }
}
