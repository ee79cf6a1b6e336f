#include "ReportPlots.h"

#include "QualityMethods.h"

#include "vtkAxis.h"
#include "vtkChart.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <sys/stat.h>

namespace animseg_benchmark
{
namespace
{
bool PathExists(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0;
}

void WriteChartPNG(vtkChartXY* chart, const std::string& path, int width, int height)
{
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view->GetScene()->AddItem(chart);
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (!PathExists(path))
  {
    throw std::runtime_error("could not write the plot '" + path + "'");
  }
}

void StyleChart(vtkChartXY* chart, const std::string& title, const std::string& x,
  const std::string& y)
{
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(18);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(x);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(y);
  chart->GetAxis(vtkAxis::BOTTOM)->GetTitleProperties()->SetFontSize(15);
  chart->GetAxis(vtkAxis::LEFT)->GetTitleProperties()->SetFontSize(15);
  chart->GetAxis(vtkAxis::BOTTOM)->GetLabelProperties()->SetFontSize(13);
  chart->GetAxis(vtkAxis::LEFT)->GetLabelProperties()->SetFontSize(13);
  chart->SetShowLegend(true);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(13);
}

/// The (reached count, scale-free E_RMS) points of `method`, by count.
std::vector<std::pair<int, double>> QualityPoints(
  const std::vector<QualityRow>& rows, const std::string& method)
{
  std::vector<std::pair<int, double>> points;
  for (const QualityRow& row : rows)
  {
    if (row.Method == method && std::isfinite(row.ScaleFree))
    {
      points.emplace_back(row.Reached, row.ScaleFree);
    }
  }
  std::sort(points.begin(), points.end());
  return points;
}

/// The curve of `method` through `points` (its table is returned: the chart only refers to it).
vtkSmartPointer<vtkTable> AddQualityCurve(
  vtkChartXY* chart, const MethodInfo& method, const std::vector<std::pair<int, double>>& points)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> xs;
  xs->SetName("segments");
  vtkNew<vtkDoubleArray> ys;
  ys->SetName(method.Label.c_str());
  for (const auto& p : points)
  {
    xs->InsertNextValue(p.first);
    ys->InsertNextValue(p.second);
  }
  table->AddColumn(xs);
  table->AddColumn(ys);
  vtkPlot* line = chart->AddPlot(vtkChart::LINE);
  line->SetInputData(table, 0, 1);
  line->SetColor(static_cast<unsigned char>(255 * method.Color[0]),
    static_cast<unsigned char>(255 * method.Color[1]),
    static_cast<unsigned char>(255 * method.Color[2]), 255);
  line->SetWidth(method.Key == "default" ? 4.0f : 2.0f);
  if (method.Key.find("-fair") != std::string::npos)
  {
    line->GetPen()->SetLineType(vtkPen::DASH_LINE);
  }
  if (auto* marks = vtkPlotPoints::SafeDownCast(line))
  {
    marks->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    marks->SetMarkerSize(7.0f);
  }
  return table;
}

/// E_RMS (scale-free) against the reached segment count, one curve per method.
void PlotQuality(const std::string& animation, const std::vector<QualityRow>& rows,
  const std::string& path)
{
  vtkNew<vtkChartXY> chart;
  StyleChart(chart, animation + ": skinning error (rigid assignment, affine fit)",
    "number of segments", "scale-free E_RMS");
  std::vector<vtkSmartPointer<vtkTable>> tables;
  double xmin = 1e9, xmax = 0, ymax = 0;
  for (const MethodInfo& method : Methods())
  {
    const std::vector<std::pair<int, double>> points = QualityPoints(rows, method.Key);
    if (points.empty())
    {
      continue;
    }
    for (const auto& p : points)
    {
      xmin = std::min(xmin, double(p.first));
      xmax = std::max(xmax, double(p.first));
      ymax = std::max(ymax, p.second);
    }
    tables.push_back(AddQualityCurve(chart, method, points));
  }
  if (tables.empty())
  {
    return;
  }
  chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::BOTTOM)->SetRange(std::max(0.0, xmin - 2), xmax + 2);
  chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::LEFT)->SetRange(0.0, ymax * 1.08);
  WriteChartPNG(chart, path, 1100, 750);
}

/// A bar chart's values: categories on x (column 0), one column per series; the largest value.
double FillBarTable(vtkTable* table, const std::vector<std::string>& categories,
  const std::vector<std::string>& seriesNames, const std::vector<std::vector<double>>& values)
{
  vtkNew<vtkDoubleArray> xs;
  xs->SetName("stage");
  for (size_t c = 0; c < categories.size(); ++c)
  {
    xs->InsertNextValue(static_cast<double>(c));
  }
  table->AddColumn(xs);
  double ymax = 0.0;
  for (size_t s = 0; s < seriesNames.size(); ++s)
  {
    vtkNew<vtkDoubleArray> ys;
    ys->SetName(seriesNames[s].c_str());
    for (size_t c = 0; c < categories.size(); ++c)
    {
      const double v = values[s][c];
      ys->InsertNextValue(std::isfinite(v) ? v : 0.0);
      ymax = std::max(ymax, std::isfinite(v) ? v : 0.0);
    }
    table->AddColumn(ys);
  }
  return ymax;
}

/// The categories as the labels of the bottom axis, and both axes' ranges.
void SetBarAxes(vtkChartXY* chart, const std::vector<std::string>& categories, double ymax)
{
  vtkNew<vtkDoubleArray> ticks;
  vtkNew<vtkStringArray> labels;
  for (size_t c = 0; c < categories.size(); ++c)
  {
    ticks->InsertNextValue(static_cast<double>(c));
    labels->InsertNextValue(categories[c]);
  }
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  bottom->SetCustomTickPositions(ticks, labels);
  bottom->SetBehavior(vtkAxis::FIXED);
  bottom->SetRange(-0.6, static_cast<double>(categories.size()) - 0.4);
  chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::LEFT)->SetRange(0.0, ymax > 0 ? ymax * 1.1 : 1.0);
}

/// Grouped bars: categories on x, one series per entry of `seriesNames`.
void PlotBars(const std::string& title, const std::string& yTitle,
  const std::vector<std::string>& categories, const std::vector<std::string>& seriesNames,
  const std::vector<std::vector<double>>& values, const std::string& path)
{
  vtkNew<vtkChartXY> chart;
  StyleChart(chart, title, "", yTitle);
  vtkNew<vtkTable> table;
  const double ymax = FillBarTable(table, categories, seriesNames, values);
  static const double palette[][3] = { { 0.20, 0.40, 0.80 }, { 0.90, 0.45, 0.10 },
    { 0.20, 0.65, 0.30 }, { 0.75, 0.15, 0.20 }, { 0.55, 0.35, 0.70 }, { 0.45, 0.45, 0.45 } };
  for (size_t s = 0; s < seriesNames.size(); ++s)
  {
    vtkPlot* bar = chart->AddPlot(vtkChart::BAR);
    bar->SetInputData(table, 0, static_cast<vtkIdType>(s + 1));
    const double* c = palette[s % 6];
    bar->SetColor(static_cast<unsigned char>(255 * c[0]), static_cast<unsigned char>(255 * c[1]),
      static_cast<unsigned char>(255 * c[2]), 255);
  }
  chart->SetBarWidthFraction(0.8f);
  SetBarAxes(chart, categories, ymax);
  WriteChartPNG(chart, path, 1100, 650);
}

/// stage-times-NAME.png: the Table 1 stage times of one animation, one series per configuration.
void PlotPaperStages(const AnimationReport& r, const PlotOutput& output,
  std::vector<std::string>& plots)
{
  const std::vector<std::string> categories = { "feature /pose", "clustering /pose",
    "over-segmentation", "segment graph", "one cleaning", "solve target" };
  std::vector<std::string> series;
  std::vector<std::vector<double>> values;
  for (const PaperStageTimes& t : r.Stages)
  {
    series.push_back(
      std::to_string(t.Poses) + " poses, " + std::to_string(t.Clusters) + " clusters");
    values.push_back({ t.FeatureMsPerPose, t.ClusteringMsPerPose, t.OverSegmentationMs,
      t.SegmentGraphMs, t.CleaningMs, t.SolveTargetMs });
  }
  if (!series.empty())
  {
    const std::string file = "stage-times-" + r.Name + ".png";
    PlotBars(r.Name + ": per-stage times of the paper's method (ms)", "milliseconds", categories,
      series, values, output(file));
    plots.push_back(file);
  }
}

/// The stage names of the Default runs at 18 segments of every animation, in order of first
/// appearance, and "total".
std::vector<std::string> DefaultStageNames(const std::vector<AnimationReport>& animations)
{
  std::vector<std::string> categories;
  for (const AnimationReport& r : animations)
  {
    for (const auto& stage : r.Default18.Stages)
    {
      if (std::find(categories.begin(), categories.end(), stage.first) == categories.end())
      {
        categories.push_back(stage.first);
      }
    }
  }
  categories.push_back("total");
  return categories;
}

/// default-stage-times.png: the Default method's stages at 18 segments, one series per animation.
void PlotDefaultStages(const std::vector<AnimationReport>& animations, const PlotOutput& output,
  std::vector<std::string>& plots)
{
  const std::vector<std::string> categories = DefaultStageNames(animations);
  std::vector<std::string> series;
  std::vector<std::vector<double>> values;
  for (const AnimationReport& r : animations)
  {
    series.push_back(r.Name);
    std::vector<double> row(categories.size(), 0.0);
    for (const auto& stage : r.Default18.Stages)
    {
      const size_t i = static_cast<size_t>(
        std::find(categories.begin(), categories.end(), stage.first) - categories.begin());
      row[i] = stage.second * 1000.0;
    }
    row.back() = r.Default18.Seconds * 1000.0;
    values.push_back(row);
  }
  if (categories.size() > 1)
  {
    const std::string file = "default-stage-times.png";
    PlotBars("Default method at 18 segments: stage times (ms)", "milliseconds", categories,
      series, values, output(file));
    plots.push_back(file);
  }
}
} // namespace

bool HaveDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

std::vector<std::string> WritePlots(
  const std::vector<AnimationReport>& animations, const PlotOutput& output)
{
  std::vector<std::string> plots;
  for (const AnimationReport& r : animations)
  {
    const std::string quality = "erms-" + r.Name + ".png";
    PlotQuality(r.Name, r.Quality, output(quality));
    plots.push_back(quality);
  }
  for (const AnimationReport& r : animations)
  {
    PlotPaperStages(r, output, plots);
  }
  PlotDefaultStages(animations, output, plots);
  return plots;
}
} // namespace animseg_benchmark
