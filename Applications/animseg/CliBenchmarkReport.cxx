#include "CliBenchmarkReport.h"

#include "AnimSegStagedFolder.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkAnimSegSyntheticAnimationSource.h"

#include "vtkAxis.h"
#include "vtkChart.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include "animseg/BoundaryRefinement.h"
#include "animseg/ColorPropagation.h"
#include "animseg/GlobalSegmentation.h"
#include "animseg/MeshTopology.h"
#include "animseg/OverSegmentation.h"
#include "animseg/P2PCleaning.h"
#include "animseg/PartitionComparison.h"
#include "animseg/PoseClustering.h"
#include "animseg/PoseFeatures.h"
#include "animseg/SegmentGraph.h"
#include "animseg/SkinningError.h"
#include "animseg/Threads.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <time.h>

namespace animseg_cli
{
namespace
{
//------------------------------------------------------------------------------
double ProcessCpuMs()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1000.0 + t.tv_nsec / 1.0e6;
}

class Clock
{
public:
  Clock() { this->Reset(); }
  void Reset()
  {
    this->Start = std::chrono::steady_clock::now();
    this->CpuStart = ProcessCpuMs();
  }
  double Ms() const
  {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - this->Start)
      .count();
  }
  /// Process CPU time (all threads) since Reset, in ms.
  double CpuMs() const { return ProcessCpuMs() - this->CpuStart; }

private:
  std::chrono::steady_clock::time_point Start;
  double CpuStart = 0.0;
};

void Check(const animseg::Status& status, const std::string& what)
{
  if (!status.IsOk())
  {
    throw std::runtime_error(what + ": " + status.Message());
  }
}

/// Throws the one-line `error` of a writer step, if any.
void ThrowIfError(const std::string& error)
{
  if (!error.empty())
  {
    throw std::runtime_error(error);
  }
}

/// The best (smallest) wall time in ms of `repeats` runs of `run` (short stages are repeated so
/// that one preemption by another job does not decide the figure).
template <class Run>
double BestOf(int repeats, Run run)
{
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < repeats; ++r)
  {
    Clock clock;
    run();
    best = std::min(best, clock.Ms());
  }
  return best;
}

std::string Fixed(double value, int digits)
{
  if (!std::isfinite(value))
  {
    return "n/a";
  }
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

/// A small ordered JSON value (objects keep their insertion order).
class Json
{
public:
  static Json Object() { Json j; j.Kind = 'o'; return j; }
  static Json Array() { Json j; j.Kind = 'a'; return j; }
  static Json Number(double v) { Json j; j.Kind = 'n'; j.Value = v; return j; }
  static Json String(const std::string& s) { Json j; j.Kind = 's'; j.Text = s; return j; }
  static Json Bool(bool b) { Json j; j.Kind = 'b'; j.Value = b ? 1 : 0; return j; }

  Json& Set(const std::string& key, const Json& value)
  {
    this->Members.emplace_back(key, value);
    return *this;
  }
  Json& Set(const std::string& key, double value) { return this->Set(key, Number(value)); }
  Json& Set(const std::string& key, int value) { return this->Set(key, Number(value)); }
  Json& Set(const std::string& key, bool value) { return this->Set(key, Bool(value)); }
  Json& Set(const std::string& key, const std::string& value) { return this->Set(key, String(value)); }
  Json& Set(const std::string& key, const char* value) { return this->Set(key, String(value)); }
  Json& Push(const Json& value)
  {
    this->Items.push_back(value);
    return *this;
  }

  void Write(std::ostream& out, int indent = 0) const
  {
    const std::string pad(static_cast<size_t>(indent + 2), ' ');
    switch (this->Kind)
    {
      case 'n':
        if (std::isfinite(this->Value))
        {
          std::ostringstream s;
          s << std::setprecision(10) << this->Value;
          out << s.str();
        }
        else
        {
          out << "null";
        }
        break;
      case 'b':
        out << (this->Value != 0 ? "true" : "false");
        break;
      case 's':
        out << '"';
        for (char c : this->Text)
        {
          if (c == '"' || c == '\\')
          {
            out << '\\' << c;
          }
          else if (c == '\n')
          {
            out << "\\n";
          }
          else
          {
            out << c;
          }
        }
        out << '"';
        break;
      case 'a':
      {
        bool numbers = std::all_of(this->Items.begin(), this->Items.end(),
          [](const Json& j) { return j.Kind == 'n' || j.Kind == 's' || j.Kind == 'b'; });
        out << "[";
        for (size_t i = 0; i < this->Items.size(); ++i)
        {
          out << (i ? "," : "");
          if (!numbers)
          {
            out << "\n" << pad;
          }
          else if (i)
          {
            out << " ";
          }
          this->Items[i].Write(out, indent + 2);
        }
        if (!numbers && !this->Items.empty())
        {
          out << "\n" << std::string(static_cast<size_t>(indent), ' ');
        }
        out << "]";
        break;
      }
      default:
        out << "{";
        for (size_t i = 0; i < this->Members.size(); ++i)
        {
          out << (i ? "," : "") << "\n" << pad << '"' << this->Members[i].first << "\": ";
          this->Members[i].second.Write(out, indent + 2);
        }
        if (!this->Members.empty())
        {
          out << "\n" << std::string(static_cast<size_t>(indent), ' ');
        }
        out << "}";
    }
  }

private:
  char Kind = 'o';
  double Value = 0.0;
  std::string Text;
  std::vector<std::pair<std::string, Json>> Members;
  std::vector<Json> Items;
};

bool PathExists(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0;
}

int CountLabels(const animseg::Labels& labels)
{
  std::set<int> distinct(labels.data(), labels.data() + labels.size());
  return static_cast<int>(distinct.size());
}

//------------------------------------------------------------------------------
// The quality table.
struct MethodInfo
{
  std::string Key;
  std::string Label;
  double Color[3];
};

const std::vector<MethodInfo>& Methods()
{
  static const std::vector<MethodInfo> methods = {
    { "default", "ours (Default)", { 0.85, 0.10, 0.10 } },
    { "faithful", "ours (Faithful)", { 0.95, 0.55, 0.10 } },
    { "kmeans", "k-means (connected)", { 0.15, 0.35, 0.85 } },
    { "spectral", "spectral (connected)", { 0.10, 0.65, 0.25 } },
    { "bottomup", "bottom-up (connected)", { 0.55, 0.25, 0.70 } },
    { "kmeans-fair", "k-means (fair: connected + refinement)", { 0.45, 0.65, 1.00 } },
    { "spectral-fair", "spectral (fair: connected + refinement)", { 0.50, 0.85, 0.50 } },
    { "bottomup-fair", "bottom-up (fair: connected + refinement)", { 0.80, 0.60, 0.90 } },
    { "kmeans-raw", "k-means++, 10 restarts (raw, not connected; reference check)", { 0.40, 0.40, 0.40 } },
  };
  return methods;
}

struct QualityRow
{
  std::string Method;
  int Target = 0;
  int Reached = 0;
  bool Exact = false;
  int Disconnected = 0; ///< segments that are not connected
  double ERMS = std::numeric_limits<double>::quiet_NaN();
  double ScaleFree = std::numeric_limits<double>::quiet_NaN();
  double Seconds = 0.0;
  std::string Note;
};

/// One run of vtkAnimSegSegmentation (a fresh filter: the time is from scratch, after reading).
struct PipelineRun
{
  animseg::Labels Labels;
  double Seconds = 0.0;
  double CpuSeconds = 0.0; ///< process CPU time of all threads
  int Reached = 0;
  double UsedH = -1.0;
  int OverSegments = -1;
  std::vector<std::pair<std::string, double>> Stages;
};

PipelineRun RunPipeline(const BenchmarkAnimation& animation, int method, int count, int threads)
{
  vtkNew<vtkAnimSegSegmentation> filter;
  filter->SetInputData(animation.Series);
  filter->SetRestPoseData(animation.RestPose);
  filter->SetMethod(method);
  filter->SetNumberOfSegments(count);
  filter->SetNumberOfThreads(threads);
  Clock clock;
  filter->Update();
  PipelineRun run;
  run.Seconds = clock.Ms() / 1000.0;
  run.CpuSeconds = clock.CpuMs() / 1000.0;
  auto* output = vtkMultiBlockDataSet::SafeDownCast(filter->GetOutputDataObject(0));
  vtkPolyData* first = output ? vtkAnimSegPoseSeries::GetPose(output, 0) : nullptr;
  vtkDataArray* segments = first ? first->GetPointData()->GetArray("SegmentId") : nullptr;
  if (!segments)
  {
    throw std::runtime_error(animation.Name + ": the " +
      std::string(method == vtkAnimSegSegmentation::DEFAULT ? "Default" : "Faithful") +
      " pipeline failed at " + std::to_string(count) + " segments (no SegmentId output)");
  }
  run.Labels = vtkAnimSegEigen::ToLabels(segments);
  run.Reached = filter->GetReachedSegments();
  run.UsedH = filter->GetUsedH();
  run.OverSegments = filter->GetNumberOfOverSegments();
  for (int s = 0; s < filter->GetNumberOfStages(); ++s)
  {
    run.Stages.emplace_back(filter->GetStageName(s), filter->GetStageSeconds(s));
  }
  return run;
}

void Score(const BenchmarkAnimation& animation, const animseg::Labels& labels, int threads,
  QualityRow& row)
{
  animseg::SkinningErrorOptions options;
  options.NumberOfThreads = threads;
  animseg::SkinningErrorResult result;
  Check(animseg::ComputeSkinningError(animation.Rest, animation.Frames, labels, options, result),
    animation.Name + ": skinning error of " + row.Method);
  row.ERMS = result.ERMS;
  row.ScaleFree = result.ScaleFreeERMS;
  row.Reached = CountLabels(labels);
  row.Exact = row.Reached == row.Target;
  row.Disconnected =
    animseg::CountDisconnectedSegments(animation.NumberOfVertices(), animation.Triangles, labels);
}

//------------------------------------------------------------------------------
// Plots (VTK charts, off-screen).
bool HaveDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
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
    std::vector<std::pair<int, double>> points;
    for (const QualityRow& row : rows)
    {
      if (row.Method == method.Key && std::isfinite(row.ScaleFree))
      {
        points.emplace_back(row.Reached, row.ScaleFree);
      }
    }
    if (points.empty())
    {
      continue;
    }
    std::sort(points.begin(), points.end());
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkDoubleArray> xs;
    xs->SetName("segments");
    vtkNew<vtkDoubleArray> ys;
    ys->SetName(method.Label.c_str());
    for (const auto& p : points)
    {
      xs->InsertNextValue(p.first);
      ys->InsertNextValue(p.second);
      xmin = std::min(xmin, double(p.first));
      xmax = std::max(xmax, double(p.first));
      ymax = std::max(ymax, p.second);
    }
    table->AddColumn(xs);
    table->AddColumn(ys);
    tables.push_back(table);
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

/// Grouped bars: categories on x, one series per entry of `series`.
void PlotBars(const std::string& title, const std::string& yTitle,
  const std::vector<std::string>& categories, const std::vector<std::string>& seriesNames,
  const std::vector<std::vector<double>>& values, const std::string& path)
{
  vtkNew<vtkChartXY> chart;
  StyleChart(chart, title, "", yTitle);
  vtkNew<vtkTable> table;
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
  WriteChartPNG(chart, path, 1100, 650);
}

//------------------------------------------------------------------------------
// The paper's reference figures.
struct PaperRow
{
  int Clusters;
  double Feature, Clustering, Colors, Variable, VariableColors, OverSegmentation;
  int OverSegments;
  double Cleaning;
  int Cleaned;
  double RealTime, Offline;
};
/// The paper's Table 1, elephant gallop (42,321 vertices, 24 poses), seconds on an i7-870.
const PaperRow PaperElephant[2] = {
  { 5, 0.483, 3.327, 0.0053, 0.012, 0.0041, 0.735, 743, 0.07, 18, 3.844, 92.25 },
  { 10, 0.483, 6.463, 0.0053, 0.012, 0.0041, 1.475, 1729, 0.09, 18, 7.281, 174.7 },
};

/// The prototype's and the fair baseline's figures of issue 7, and the k-means reference of
/// issue 6 (scale-free E_RMS at 10 / 18 / 30 segments).
struct ReferenceFigures
{
  const char* Animation;
  double Prototype[3];
  double FairBaseline[3];
  double KMeans[3];
};
const ReferenceFigures References[2] = {
  { "horse-gallop", { 11.63, 6.01, 3.55 }, { 13.46, 7.17, 4.21 }, { 21.4, 11.5, 7.3 } },
  { "elephant-gallop", { 7.44, 3.82, 2.60 }, { 10.90, 5.78, 4.51 }, { 19.4, 12.3, 6.9 } },
};
const int ReferenceCounts[3] = { 10, 18, 30 };

const ReferenceFigures* FindReference(const std::string& name)
{
  for (const ReferenceFigures& r : References)
  {
    if (name == r.Animation)
    {
      return &r;
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
struct AnimationReport
{
  std::string Name;
  int Vertices = 0, Triangles = 0, Frames = 0;
  double Diagonal = 0.0;
  std::string RestSource;
  double ReadSeconds = 0.0;
  std::vector<PaperStageTimes> Stages;
  std::vector<QualityRow> Quality;
  PipelineRun Default18;
  double PeakMiB = -1.0;
};

const QualityRow* FindRow(const AnimationReport& report, const std::string& method, int target)
{
  for (const QualityRow& row : report.Quality)
  {
    if (row.Method == method && row.Target == target)
    {
      return &row;
    }
  }
  return nullptr;
}

void Log(const BenchmarkReportOptions& options, const std::string& text)
{
  if (options.Log)
  {
    options.Log(text);
  }
}

AnimationReport RunAnimation(const BenchmarkAnimation& animation,
  const BenchmarkReportOptions& options)
{
  const int threads = options.NumberOfThreads;
  AnimationReport report;
  report.Name = animation.Name;
  report.Vertices = animation.NumberOfVertices();
  report.Triangles = static_cast<int>(animation.Triangles.rows());
  report.Frames = static_cast<int>(animation.Frames.size());
  report.Diagonal = animation.BoundingBoxDiagonal;
  // The rest file relative to the animation's folder (the report is machine-independent).
  report.RestSource = animation.RestSource;
  if (report.RestSource.compare(0, animation.Path.size() + 1, animation.Path + "/") == 0)
  {
    report.RestSource = report.RestSource.substr(animation.Path.size() + 1);
  }
  report.ReadSeconds = animation.ReadSeconds;

  // The paper's Table 1 configurations.
  for (int poses : { 24, 48 })
  {
    if (poses > report.Frames)
    {
      continue;
    }
    for (int clusters : { 5, 10 })
    {
      Log(options, animation.Name + ": stage times, " + std::to_string(poses) + " poses, " +
          std::to_string(clusters) + " clusters");
      report.Stages.push_back(MeasurePaperStages(animation, poses, clusters, threads));
    }
  }

  // The quality table.
  for (int count : options.Counts)
  {
    if (count < 1 || count > report.Vertices)
    {
      continue;
    }
    Log(options, animation.Name + ": quality at " + std::to_string(count) + " segments");
    for (int method : { int(vtkAnimSegSegmentation::DEFAULT), int(vtkAnimSegSegmentation::FAITHFUL) })
    {
      QualityRow row;
      row.Method = method == vtkAnimSegSegmentation::DEFAULT ? "default" : "faithful";
      row.Target = count;
      PipelineRun run = RunPipeline(animation, method, count, threads);
      row.Seconds = run.Seconds;
      Score(animation, run.Labels, threads, row);
      if (method == vtkAnimSegSegmentation::FAITHFUL)
      {
        std::ostringstream note;
        note << "h = " << std::setprecision(6) << run.UsedH << ", over-segmentation "
             << run.OverSegments << " segments";
        if (!row.Exact)
        {
          note << "; " << count << " unreachable, nearest reachable " << row.Reached;
        }
        row.Note = note.str();
      }
      else
      {
        row.Note = "over-segmentation " + std::to_string(run.OverSegments) + " segments";
        if (count == 18)
        {
          report.Default18 = run;
        }
      }
      report.Quality.push_back(row);
    }
    const std::pair<animseg::GlobalSegmentationMethod, std::string> baselines[] = {
      { animseg::GlobalSegmentationMethod::KMeans, "kmeans" },
      { animseg::GlobalSegmentationMethod::Spectral, "spectral" },
      { animseg::GlobalSegmentationMethod::BottomUp, "bottomup" },
    };
    for (const auto& baseline : baselines)
    {
      animseg::GlobalSegmentationOptions global;
      global.Method = baseline.first;
      global.NumberOfSegments = count;
      global.Connected = true;
      global.NumberOfThreads = threads;
      animseg::Labels labels;
      Clock clock;
      Check(animseg::ComputeGlobalSegmentation(
              animation.Rest, animation.Frames, animation.Triangles, global, labels),
        animation.Name + ": " + baseline.second);
      QualityRow row;
      row.Method = baseline.second;
      row.Target = count;
      row.Seconds = clock.Ms() / 1000.0;
      Score(animation, labels, threads, row);
      report.Quality.push_back(row);

      // The fair baseline: the same boundary refinement as the Default method (10 rounds).
      animseg::BoundaryRefinementParameters refinement;
      refinement.MaximumIterations = 10;
      animseg::Labels refined;
      animseg::BoundaryRefinementResult refineResult;
      clock.Reset();
      Check(animseg::RefineBoundaries(animation.Rest, animation.Frames, animation.Triangles, labels,
              refinement, refined, refineResult, threads),
        animation.Name + ": refinement of " + baseline.second);
      QualityRow fair;
      fair.Method = baseline.second + "-fair";
      fair.Target = count;
      fair.Seconds = row.Seconds + clock.Ms() / 1000.0;
      Score(animation, refined, threads, fair);
      fair.Note = std::to_string(refineResult.Iterations) + " rounds, " +
        std::to_string(refineResult.MovedVertices) + " moves";
      report.Quality.push_back(fair);

      if (baseline.first == animseg::GlobalSegmentationMethod::KMeans)
      {
        // The reference figures were measured with the usual library settings: k-means++ seeding,
        // best of 10 restarts (animseg/GlobalSegmentation.h).
        global.Connected = false;
        global.KMeansPlusPlus = true;
        global.Restarts = 10;
        clock.Reset();
        Check(animseg::ComputeGlobalSegmentation(
                animation.Rest, animation.Frames, animation.Triangles, global, labels),
          animation.Name + ": k-means (raw)");
        QualityRow raw;
        raw.Method = "kmeans-raw";
        raw.Target = count;
        raw.Seconds = clock.Ms() / 1000.0;
        Score(animation, labels, threads, raw);
        report.Quality.push_back(raw);
      }
    }
  }
  report.PeakMiB = PeakMemoryMiB();
  return report;
}

//------------------------------------------------------------------------------
/// Ground-truth recovery on the synthetic animation (issue 7): both methods at the true part
/// count, adjusted Rand index against TruePartId.
struct SyntheticResult
{
  bool Ran = false;
  int Parts = 0, Vertices = 0, Poses = 0;
  double DefaultARI = 0.0, FaithfulARI = 0.0;
  int DefaultReached = 0, FaithfulReached = 0;
  double DefaultScaleFree = 0.0, FaithfulScaleFree = 0.0;
  std::string Error;
};

SyntheticResult RunSynthetic(int threads)
{
  SyntheticResult result;
  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->Update();
  auto* series = vtkMultiBlockDataSet::SafeDownCast(source->GetOutputDataObject(0));
  vtkPolyData* rest = source->GetRestPoseOutput();
  vtkPolyData* first = series ? vtkAnimSegPoseSeries::GetPose(series, 0) : nullptr;
  vtkDataArray* truth =
    first ? first->GetPointData()->GetArray(source->GetTruePartIdArrayName()) : nullptr;
  if (!truth || !rest)
  {
    result.Error = "the synthetic animation source produced no TruePartId";
    return result;
  }
  BenchmarkAnimation animation;
  animation.Name = "synthetic";
  animation.Series = series;
  animation.RestPose = rest;
  animation.Rest = vtkAnimSegEigen::ToPoints(rest->GetPoints());
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(series))
  {
    animation.Frames.push_back(vtkAnimSegEigen::ToPoints(pose->GetPoints()));
  }
  animation.Triangles = vtkAnimSegEigen::ToTriangles(first);
  const animseg::Labels parts = vtkAnimSegEigen::ToLabels(truth);
  result.Parts = CountLabels(parts);
  result.Vertices = animation.NumberOfVertices();
  result.Poses = static_cast<int>(animation.Frames.size());
  for (int method : { int(vtkAnimSegSegmentation::DEFAULT), int(vtkAnimSegSegmentation::FAITHFUL) })
  {
    PipelineRun run = RunPipeline(animation, method, result.Parts, threads);
    QualityRow row;
    row.Method = "synthetic";
    row.Target = result.Parts;
    Score(animation, run.Labels, threads, row);
    const double ari = animseg::AdjustedRandIndex(run.Labels, parts);
    if (method == vtkAnimSegSegmentation::DEFAULT)
    {
      result.DefaultARI = ari;
      result.DefaultReached = row.Reached;
      result.DefaultScaleFree = row.ScaleFree;
    }
    else
    {
      result.FaithfulARI = ari;
      result.FaithfulReached = row.Reached;
      result.FaithfulScaleFree = row.ScaleFree;
    }
  }
  result.Ran = true;
  return result;
}

//------------------------------------------------------------------------------
Json StagesJson(const PaperStageTimes& t)
{
  Json j = Json::Object();
  j.Set("poses", t.Poses)
    .Set("clusters", t.Clusters)
    .Set("feature_ms_per_pose", t.FeatureMsPerPose)
    .Set("feature_cpu_ms_per_pose", t.FeatureCpuMsPerPose)
    .Set("clustering_ms_per_pose", t.ClusteringMsPerPose)
    .Set("clustering_cpu_ms_per_pose", t.ClusteringCpuMsPerPose)
    .Set("propagate_colors_ms_per_pose", t.PropagateColorsMsPerPose)
    .Set("variable_segmentation_ms_per_pose", t.VariableMsPerPose)
    .Set("variable_colors_ms_per_pose", t.VariableColorsMsPerPose)
    .Set("over_segmentation_ms", t.OverSegmentationMs)
    .Set("over_segments", t.OverSegments)
    .Set("segment_graph_ms", t.SegmentGraphMs)
    .Set("cleaning_ms", t.CleaningMs)
    .Set("solve_target_ms", t.SolveTargetMs)
    .Set("cleaning_target", t.CleaningTarget)
    .Set("cleaned_segments", t.CleanedSegments)
    .Set("real_time_total_ms_per_pose", t.RealTimeMsPerPose)
    .Set("off_line_total_ms", t.OfflineMs);
  return j;
}

std::string MethodLabel(const std::string& key)
{
  for (const MethodInfo& m : Methods())
  {
    if (m.Key == key)
    {
      return m.Label;
    }
  }
  return key;
}

void WriteMarkdown(const std::vector<AnimationReport>& reports,
  const BenchmarkReportOptions& options, const std::vector<std::string>& plots,
  const std::string& loadAtStart, const SyntheticResult& synthetic, const std::string& path)
{
  std::ofstream md(path);
  if (!md)
  {
    throw std::runtime_error("cannot write '" + path + "'");
  }
  std::string animations;
  for (const AnimationReport& r : reports)
  {
    animations += (animations.empty() ? "" : ", ") + r.Name;
  }
  md << "# AnimSeg benchmark report\n\n"
     << "Generated by `animseg benchmark` / `AnimSegBenchmark --report` on "
     << (options.Animations.empty()
            ? std::string("the shared animations (Sumner & Popović 2004, converted; see the "
                          "data README)")
            : "the animations " + animations + " (given by --animations)")
     << ". Threads: " << animseg::ResolveThreadCount(options.NumberOfThreads)
     << ". Times are wall-clock on this machine (shared with other jobs while measured; "
        "treat them as upper bounds; load average (1, 5, 15 min) at the start "
     << loadAtStart << ", at the end " << LoadAverage() << "). E_RMS = 1000·‖A − A′‖_F / √(3nk) over all n vertices and "
        "k frames, rigid assignment with a least-squares affine transform per segment and frame "
        "(Kavan et al. 2010); scale-free = raw × 2 / d, d the rest pose's bounding-box "
        "diagonal.\n\n";

  md << "## Animations\n\n| animation | vertices | triangles | frames | diagonal d | rest pose | "
        "read (48 frames) |\n|---|---|---|---|---|---|---|\n";
  for (const AnimationReport& r : reports)
  {
    md << "| " << r.Name << " | " << r.Vertices << " | " << r.Triangles << " | " << r.Frames
       << " | " << Fixed(r.Diagonal, 3) << " | " << r.RestSource << " | "
       << Fixed(r.ReadSeconds * 1000, 0) << " ms |\n";
  }

  md << "\n## Per-stage times: the paper's Table 1 side by side\n\n"
        "The paper's method (rotation-angle feature, top-down per-pose clustering, offline "
        "over-segmentation, p2p-cleaning to 18 segments), measured on the kernels. All times in "
        "**milliseconds**; per-pose columns are ms per pose. The paper's rows (i7-870, "
        "multi-threaded, elephant gallop, 24 poses) are converted from seconds. \"real-time\" is "
        "the sum of the per-pose columns (ms per pose), \"off-line\" is poses × (feature + "
        "clustering) + over-segmentation + segment graph + one cleaning. Feature and clustering "
        "are timed once (all poses), with the process CPU time of all threads in brackets (on a "
        "machine shared with other jobs the better estimate of the work); the shorter stages are "
        "the best of 3 runs.\n\n"
        "| animation | poses | clusters | feature /pose | clustering /pose | propagate colours "
        "/pose | variable seg. /pose | variable colours /pose | over-segmentation (segments) | "
        "p2p-cleaning (segments) | solve target 18 | real-time /pose | off-line |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const AnimationReport& r : reports)
  {
    for (const PaperStageTimes& t : r.Stages)
    {
      md << "| " << r.Name << " (ours) | " << t.Poses << " | " << t.Clusters << " | "
         << Fixed(t.FeatureMsPerPose, 2) << " (cpu " << Fixed(t.FeatureCpuMsPerPose, 2) << ") | "
         << Fixed(t.ClusteringMsPerPose, 2) << " (cpu " << Fixed(t.ClusteringCpuMsPerPose, 2)
         << ") | "
         << Fixed(t.PropagateColorsMsPerPose, 2) << " | " << Fixed(t.VariableMsPerPose, 2)
         << " | " << Fixed(t.VariableColorsMsPerPose, 2) << " | "
         << Fixed(t.OverSegmentationMs, 2) << " (" << t.OverSegments << ") | "
         << Fixed(t.CleaningMs, 3) << " (" << t.CleanedSegments << ") | "
         << Fixed(t.SolveTargetMs, 2) << " | " << Fixed(t.RealTimeMsPerPose, 2) << " | "
         << Fixed(t.OfflineMs, 1) << " |\n";
      if (r.Name == "elephant-gallop" && t.Poses == 24)
      {
        for (const PaperRow& p : PaperElephant)
        {
          if (p.Clusters == t.Clusters)
          {
            md << "| elephant gallop (paper) | 24 | " << p.Clusters << " | " << Fixed(p.Feature * 1000, 0)
               << " | " << Fixed(p.Clustering * 1000, 0) << " | " << Fixed(p.Colors * 1000, 1)
               << " | " << Fixed(p.Variable * 1000, 1) << " | "
               << Fixed(p.VariableColors * 1000, 1) << " | "
               << Fixed(p.OverSegmentation * 1000, 0) << " (" << p.OverSegments << ") | "
               << Fixed(p.Cleaning * 1000, 0) << " (" << p.Cleaned << ") | – | "
               << Fixed(p.RealTime * 1000, 0) << " | " << Fixed(p.Offline * 1000, 0) << " |\n";
          }
        }
      }
    }
  }
  md << "\nThe paper reports no horse-gallop row; its over-segmentation counts differ from ours "
        "because its Algorithm 1 is not the connected-components definition we implement (see "
        "PAPER-NOTES).\n";

  md << "\n## Default method: stages at 18 segments\n\n"
        "One run of `vtkAnimSegSegmentation` (Method Default) from the read series, in seconds "
        "(stage times as the filter reports them; the total includes the filter's copies).\n\n"
        "| animation | stages | total | peak memory (VmHWM: this process's high-water mark so far, everything it ran before included) |\n|---|---|---|---|\n";
  for (const AnimationReport& r : reports)
  {
    md << "| " << r.Name << " | ";
    for (size_t i = 0; i < r.Default18.Stages.size(); ++i)
    {
      md << (i ? ", " : "") << r.Default18.Stages[i].first << " "
         << Fixed(r.Default18.Stages[i].second, 3) << " s";
    }
    md << " | " << Fixed(r.Default18.Seconds, 3) << " s (cpu " << Fixed(r.Default18.CpuSeconds, 3)
       << " s) | " << Fixed(r.PeakMiB, 0) << " MiB |\n";
  }

  md << "\n## Quality: scale-free E_RMS by method and segment count\n\n"
        "Lower is better. A cell shows the scale-free E_RMS; `*` marks a segmentation with a "
        "segment that is not connected, `(n)` a count other than the target (the nearest "
        "reachable one). The Default method's target (issue 7) is to beat every baseline, "
        "connected and fair, at every count.\n\n";
  for (const AnimationReport& r : reports)
  {
    md << "### " << r.Name << "\n\n| method |";
    for (int c : options.Counts)
    {
      md << " " << c << " |";
    }
    md << "\n|---|";
    for (size_t i = 0; i < options.Counts.size(); ++i)
    {
      md << "---|";
    }
    md << "\n";
    for (const MethodInfo& m : Methods())
    {
      md << "| " << m.Label << " |";
      for (int c : options.Counts)
      {
        const QualityRow* row = FindRow(r, m.Key, c);
        if (!row)
        {
          md << " – |";
          continue;
        }
        md << " " << (m.Key == "default" ? "**" : "") << Fixed(row->ScaleFree, 2)
           << (m.Key == "default" ? "**" : "") << (row->Disconnected ? "*" : "");
        if (!row->Exact)
        {
          md << " (" << row->Reached << ")";
        }
        md << " |";
      }
      md << "\n";
    }
    md << "\n";
  }

  md << "## Quality: every run\n\n| animation | method | target | reached | exact | connected "
        "| E_RMS raw | E_RMS scale-free | time (s) | note |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const AnimationReport& r : reports)
  {
    for (const QualityRow& row : r.Quality)
    {
      md << "| " << r.Name << " | " << MethodLabel(row.Method) << " | " << row.Target << " | "
         << row.Reached << " | " << (row.Exact ? "yes" : "no") << " | "
         << (row.Disconnected == 0 ? std::string("yes")
                                   : "no (" + std::to_string(row.Disconnected) + ")")
         << " | " << Fixed(row.ERMS, 3) << " | " << Fixed(row.ScaleFree, 3) << " | "
         << Fixed(row.Seconds, 3) << " | " << row.Note << " |\n";
    }
  }
  md << "\nTimes: the ours rows run the whole `vtkAnimSegSegmentation` pipeline from the read "
        "series (a fresh filter per count); the baselines time `ComputeGlobalSegmentation` "
        "(connected option), the fair baselines add `RefineBoundaries` (10 rounds, the Default "
        "method's setting).\n";

  md << "\n## Targets\n\n";
  for (const AnimationReport& r : reports)
  {
    int wins = 0, total = 0, exact = 0, connected = 0;
    std::ostringstream misses;
    for (int c : options.Counts)
    {
      const QualityRow* ours = FindRow(r, "default", c);
      if (!ours)
      {
        continue;
      }
      ++total;
      exact += ours->Exact ? 1 : 0;
      connected += ours->Disconnected == 0 ? 1 : 0;
      bool best = true;
      for (const char* b : { "kmeans", "spectral", "bottomup", "kmeans-fair", "spectral-fair",
             "bottomup-fair" })
      {
        const QualityRow* other = FindRow(r, b, c);
        if (other && !(ours->ScaleFree < other->ScaleFree))
        {
          best = false;
          misses << " at " << c << ": " << MethodLabel(b) << " " << Fixed(other->ScaleFree, 2)
                 << " ≤ ours " << Fixed(ours->ScaleFree, 2) << ";";
        }
      }
      wins += best ? 1 : 0;
    }
    md << "- **" << r.Name << "**: Default method exact count at " << exact << "/" << total
       << " counts, every segment connected at " << connected << "/" << total
       << " counts, lower scale-free E_RMS than every baseline (connected and fair) at " << wins
       << "/" << total << " counts." << (misses.str().empty() ? "" : " Missed") << misses.str()
       << "\n";
    if (const ReferenceFigures* ref = FindReference(r.Name))
    {
      md << "  - against the prototype (10 / 18 / 30):";
      for (int i = 0; i < 3; ++i)
      {
        const QualityRow* ours = FindRow(r, "default", ReferenceCounts[i]);
        md << " " << ReferenceCounts[i] << ": " << (ours ? Fixed(ours->ScaleFree, 2) : "n/a")
           << " vs " << Fixed(ref->Prototype[i], 2)
           << (ours && ours->ScaleFree <= ref->Prototype[i] ? " (met)" : " (missed)") << ";";
      }
      md << "\n  - fair baselines as measured by the prototype (10 / 18 / 30): "
         << Fixed(ref->FairBaseline[0], 2) << " / " << Fixed(ref->FairBaseline[1], 2) << " / "
         << Fixed(ref->FairBaseline[2], 2) << "; the best fair baseline measured here:";
      for (int i = 0; i < 3; ++i)
      {
        double best = std::numeric_limits<double>::infinity();
        for (const char* b : { "kmeans-fair", "spectral-fair", "bottomup-fair" })
        {
          const QualityRow* other = FindRow(r, b, ReferenceCounts[i]);
          if (other)
          {
            best = std::min(best, other->ScaleFree);
          }
        }
        md << " " << Fixed(best, 2);
      }
      md << "\n  - k-means reference check (raw k-means, 10 / 18 / 30): measured";
      for (int i = 0; i < 3; ++i)
      {
        const QualityRow* raw = FindRow(r, "kmeans-raw", ReferenceCounts[i]);
        md << " " << (raw ? Fixed(raw->ScaleFree, 2) : "n/a");
      }
      md << " vs reference " << Fixed(ref->KMeans[0], 1) << " / " << Fixed(ref->KMeans[1], 1)
         << " / " << Fixed(ref->KMeans[2], 1) << "\n";
    }
    if (r.Name == "elephant-gallop")
    {
      for (const PaperStageTimes& t : r.Stages)
      {
        if (t.Poses == 48 && t.Clusters == 10)
        {
          md << "  - speed (48 poses, 10 clusters): feature " << Fixed(t.FeatureMsPerPose, 2)
             << " ms/pose (target ≤ 5), clustering " << Fixed(t.ClusteringMsPerPose, 2)
             << " ms/pose (≤ 25), over-segmentation " << Fixed(t.OverSegmentationMs, 2)
             << " ms (≤ 10), one cleaning " << Fixed(t.CleaningMs, 3) << " ms (≤ 5), solving "
             << "the target " << Fixed(t.SolveTargetMs, 2) << " ms (≤ 50)\n";
        }
      }
      md << "  - whole Default pipeline at 18 segments: " << Fixed(r.Default18.Seconds, 3)
         << " s wall, " << Fixed(r.Default18.CpuSeconds, 3)
         << " s process CPU over both threads (target < 1 s wall)\n";
    }
  }
  if (synthetic.Ran)
  {
    md << "- **synthetic animation** (vtkAnimSegSyntheticAnimationSource defaults: "
       << synthetic.Vertices << " vertices, " << synthetic.Poses << " poses, " << synthetic.Parts
       << " parts) at its true part count: adjusted Rand index against TruePartId "
       << Fixed(synthetic.DefaultARI, 4) << " for the Default method (target ≥ 0.95: "
       << (synthetic.DefaultARI >= 0.95 ? "met" : "missed") << "; " << synthetic.DefaultReached
       << " segments, scale-free E_RMS " << Fixed(synthetic.DefaultScaleFree, 2) << "), "
       << Fixed(synthetic.FaithfulARI, 4) << " for the Faithful method ("
       << synthetic.FaithfulReached << " segments, scale-free E_RMS "
       << Fixed(synthetic.FaithfulScaleFree, 2) << ")\n";
  }
  else if (!synthetic.Error.empty())
  {
    md << "- synthetic animation: not measured (" << synthetic.Error << ")\n";
  }
  md << "\nSee `AnimSegBenchmark` for the finer speed table (threads, real-time mode, "
        "re-targeting, evaluation time).\n";

  if (!plots.empty())
  {
    md << "\n## Plots\n\n";
    for (const std::string& p : plots)
    {
      md << "![" << p << "](" << p << ")\n\n";
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
const std::vector<std::string>& SharedAnimationNames()
{
  static const std::vector<std::string> names = { "horse-gallop", "elephant-gallop" };
  return names;
}

std::string FindSharedDataDirectory(const std::string& requested)
{
  if (!requested.empty())
  {
    return requested;
  }
  const char* environment = std::getenv("ANIMSEG_SHARED_DATA");
  if (environment && *environment)
  {
    return environment;
  }
  return "../shared/data";
}

std::string LoadBenchmarkAnimation(
  const std::string& name, const std::string& path, int numberOfThreads, BenchmarkAnimation& animation)
{
  vtkNew<vtkAnimSegSequenceReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetNumberOfThreads(numberOfThreads);
  Clock clock;
  reader->Update();
  const double ms = clock.Ms();
  vtkMultiBlockDataSet* series = reader->GetSeriesOutput();
  vtkPolyData* rest = reader->GetRestPoseOutput();
  if (!series || vtkAnimSegPoseSeries::GetNumberOfPoses(series) == 0 || !rest ||
    rest->GetNumberOfPoints() == 0)
  {
    return "could not read '" + path + "'";
  }
  const std::string fault = vtkAnimSegPoseSeries::Validate(series, rest, 1, true);
  if (!fault.empty())
  {
    return path + ": " + fault;
  }
  animation.Name = name;
  animation.Path = path;
  animation.RestSource = reader->GetRestPoseSource();
  animation.ReadSeconds = ms / 1000.0;
  animation.Series = series;
  animation.RestPose = rest;
  animation.Rest = vtkAnimSegEigen::ToPoints(rest->GetPoints());
  animation.Frames.clear();
  for (vtkPolyData* pose : vtkAnimSegPoseSeries::CollectPoses(series))
  {
    animation.Frames.push_back(vtkAnimSegEigen::ToPoints(pose->GetPoints()));
  }
  animation.Triangles = vtkAnimSegEigen::ToTriangles(vtkAnimSegPoseSeries::GetPose(series, 0));
  animation.BoundingBoxDiagonal = animseg::BoundingBoxDiagonal(animation.Rest);
  return "";
}

vtkSmartPointer<vtkMultiBlockDataSet> FirstFrames(vtkMultiBlockDataSet* series, int poses)
{
  auto result = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  std::vector<vtkPolyData*> leaves = vtkAnimSegPoseSeries::CollectPoses(series);
  const int n = std::min(poses, static_cast<int>(leaves.size()));
  result->SetNumberOfBlocks(static_cast<unsigned int>(n));
  for (int i = 0; i < n; ++i)
  {
    result->SetBlock(static_cast<unsigned int>(i), leaves[static_cast<size_t>(i)]);
  }
  return result;
}

PaperStageTimes MeasurePaperStages(
  const BenchmarkAnimation& animation, int poses, int clusters, int numberOfThreads)
{
  PaperStageTimes t;
  poses = std::min(poses, static_cast<int>(animation.Frames.size()));
  t.Poses = poses;
  t.Clusters = clusters;
  const int n = animation.NumberOfVertices();
  const animseg::PoseList frames(animation.Frames.begin(), animation.Frames.begin() + poses);
  const int threads = animseg::ResolveThreadCount(numberOfThreads);

  animseg::PoseFeatureRest featureRest;
  Check(featureRest.Build(animation.Rest, animation.Triangles), "feature rest");
  animseg::PoseClusteringTopology topology;
  Check(topology.Build(n, animation.Triangles), "clustering topology");
  const animseg::VertexAdjacency& adjacency = topology.GetAdjacency();

  // Feature (rotation angle), all poses.
  animseg::PoseFeatureSelection selection;
  std::vector<animseg::PoseFeatureValues> values;
  Clock clock;
  Check(animseg::ComputePoseFeaturesForPoses(featureRest, frames, selection, values, threads),
    "features");
  t.FeatureMsPerPose = clock.Ms() / poses;
  t.FeatureCpuMsPerPose = clock.CpuMs() / poses;
  std::vector<Eigen::MatrixXd> features(static_cast<size_t>(poses));
  for (int p = 0; p < poses; ++p)
  {
    features[static_cast<size_t>(p)] = values[static_cast<size_t>(p)].RotationAngle;
  }

  // Clustering (top-down), with the per-pose vertex-area weights.
  animseg::PoseClusteringParameters parameters;
  parameters.Method = animseg::PoseClusteringMethod::TopDown;
  parameters.NumberOfClusters = clusters;
  std::vector<animseg::Labels> labels;
  std::vector<int> counts;
  clock.Reset();
  std::vector<Eigen::VectorXd> weights(static_cast<size_t>(poses));
#pragma omp parallel for num_threads(threads) schedule(dynamic)
  for (int p = 0; p < poses; ++p)
  {
    weights[static_cast<size_t>(p)] =
      animseg::VertexAreas(frames[static_cast<size_t>(p)], animation.Triangles);
  }
  Check(animseg::ClusterPoses(topology, features, weights, parameters, labels, counts, threads),
    "clustering");
  t.ClusteringMsPerPose = clock.Ms() / poses;
  t.ClusteringCpuMsPerPose = clock.CpuMs() / poses;

  // Colour propagation between consecutive pose clusterings.
  std::vector<animseg::SegmentColoring> colorings;
  t.PropagateColorsMsPerPose = BestOf(3, [&]() {
    Check(animseg::ColorSegmentationSequence(animation.Triangles, labels, colorings,
            animseg::ColoringOptions(), threads),
      "colour propagation");
  }) / poses;

  // Variable segmentation and its colours.
  std::vector<animseg::Labels> variable;
  std::vector<int> variableCounts;
  t.VariableMsPerPose = BestOf(3, [&]() {
    Check(animseg::ComputeVariableSegmentation(adjacency, labels, variable, variableCounts, threads),
      "variable segmentation");
  }) / poses;
  t.VariableColorsMsPerPose = BestOf(3, [&]() {
    Check(animseg::ColorSegmentationSequence(animation.Triangles, variable, colorings,
            animseg::ColoringOptions(), threads),
      "variable colours");
  }) / poses;

  // Offline over-segmentation.
  animseg::Labels segments;
  t.OverSegmentationMs = BestOf(3, [&]() {
    Check(animseg::ComputeOverSegmentation(adjacency, labels, segments, t.OverSegments, threads),
      "over-segmentation");
  });

  // p2p-cleaning: the segment graph, solving the target, one cleaning at the solved h.
  animseg::SegmentGraph graph;
  t.SegmentGraphMs = BestOf(3, [&]() {
    const Eigen::VectorXd restAreas = animseg::VertexAreas(animation.Rest, animation.Triangles);
    Check(animseg::BuildSegmentGraph(adjacency, labels, segments, restAreas, graph, threads),
      "segment graph");
  });
  animseg::TargetSolution solution;
  t.SolveTargetMs = BestOf(3, [&]() {
    Check(animseg::SolveTargetNumberOfSegments(graph, t.CleaningTarget, solution), "solve target");
  });
  animseg::CleaningResult cleaned;
  t.CleaningMs = BestOf(3, [&]() {
    Check(animseg::CleanSegmentGraph(graph, solution.H, cleaned), "cleaning");
  });
  t.CleanedSegments = cleaned.NumberOfSegments;

  t.RealTimeMsPerPose = t.FeatureMsPerPose + t.ClusteringMsPerPose + t.PropagateColorsMsPerPose +
    t.VariableMsPerPose + t.VariableColorsMsPerPose;
  t.OfflineMs = poses * (t.FeatureMsPerPose + t.ClusteringMsPerPose) + t.OverSegmentationMs +
    t.SegmentGraphMs + t.CleaningMs;
  return t;
}

/// The PNG plots of the report (none without a display), written where `output` says; their
/// file names.
std::vector<std::string> WritePlots(const std::vector<AnimationReport>& reports,
  const BenchmarkReportOptions& options,
  const std::function<std::string(const std::string&)>& output)
{
  std::vector<std::string> plots;
  if (options.Plots && !HaveDisplay())
  {
    Log(options, "no X display: the PNG plots are skipped (run under `xvfb-run -a`)");
  }
  else if (options.Plots)
  {
    for (const AnimationReport& r : reports)
    {
      const std::string quality = "erms-" + r.Name + ".png";
      PlotQuality(r.Name, r.Quality, output(quality));
      plots.push_back(quality);
    }
    for (const AnimationReport& r : reports)
    {
      const std::vector<std::string> categories = { "feature /pose", "clustering /pose",
        "over-segmentation", "segment graph", "one cleaning", "solve target" };
      std::vector<std::string> series;
      std::vector<std::vector<double>> values;
      for (const PaperStageTimes& t : r.Stages)
      {
        series.push_back(std::to_string(t.Poses) + " poses, " + std::to_string(t.Clusters) +
          " clusters");
        values.push_back({ t.FeatureMsPerPose, t.ClusteringMsPerPose, t.OverSegmentationMs,
          t.SegmentGraphMs, t.CleaningMs, t.SolveTargetMs });
      }
      if (!series.empty())
      {
        const std::string file = "stage-times-" + r.Name + ".png";
        PlotBars(r.Name + ": per-stage times of the paper's method (ms)", "milliseconds",
          categories, series, values, output(file));
        plots.push_back(file);
      }
    }
    {
      std::vector<std::string> categories;
      for (const AnimationReport& r : reports)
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
      std::vector<std::string> series;
      std::vector<std::vector<double>> values;
      for (const AnimationReport& r : reports)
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
  }

  return plots;
}

/// The figures of report.json.
Json ReportJson(const std::vector<AnimationReport>& reports, const BenchmarkReportOptions& options,
  const std::vector<std::string>& plots, const std::string& loadAtStart,
  const SyntheticResult& synthetic)
{
  Json root = Json::Object();
  root.Set("threads", animseg::ResolveThreadCount(options.NumberOfThreads));
  root.Set("load_average_at_start", loadAtStart);
  root.Set("load_average_at_end", LoadAverage());
  Json countsJson = Json::Array();
  for (int c : options.Counts)
  {
    countsJson.Push(Json::Number(c));
  }
  root.Set("counts", countsJson);
  Json animations = Json::Array();
  for (const AnimationReport& r : reports)
  {
    Json a = Json::Object();
    a.Set("name", r.Name)
      .Set("vertices", r.Vertices)
      .Set("triangles", r.Triangles)
      .Set("frames", r.Frames)
      .Set("bounding_box_diagonal", r.Diagonal)
      .Set("rest_pose", r.RestSource)
      .Set("read_seconds", r.ReadSeconds)
      .Set("peak_memory_mib", r.PeakMiB);
    Json stages = Json::Array();
    for (const PaperStageTimes& t : r.Stages)
    {
      stages.Push(StagesJson(t));
    }
    a.Set("paper_table1_ms", stages);
    Json def = Json::Object();
    def.Set("seconds", r.Default18.Seconds).Set("cpu_seconds", r.Default18.CpuSeconds).Set("segments", 18);
    Json defStages = Json::Object();
    for (const auto& stage : r.Default18.Stages)
    {
      defStages.Set(stage.first, stage.second);
    }
    def.Set("stage_seconds", defStages);
    a.Set("default_pipeline_18", def);
    Json quality = Json::Array();
    for (const QualityRow& row : r.Quality)
    {
      Json q = Json::Object();
      q.Set("method", row.Method)
        .Set("label", MethodLabel(row.Method))
        .Set("target", row.Target)
        .Set("reached", row.Reached)
        .Set("exact", row.Exact)
        .Set("connected", row.Disconnected == 0)
        .Set("disconnected_segments", row.Disconnected)
        .Set("erms", row.ERMS)
        .Set("erms_scale_free", row.ScaleFree)
        .Set("seconds", row.Seconds)
        .Set("note", row.Note);
      quality.Push(q);
    }
    a.Set("quality", quality);
    animations.Push(a);
  }
  root.Set("animations", animations);
  if (synthetic.Ran)
  {
    Json syn = Json::Object();
    syn.Set("vertices", synthetic.Vertices)
      .Set("poses", synthetic.Poses)
      .Set("parts", synthetic.Parts)
      .Set("default_adjusted_rand_index", synthetic.DefaultARI)
      .Set("default_reached", synthetic.DefaultReached)
      .Set("default_erms_scale_free", synthetic.DefaultScaleFree)
      .Set("faithful_adjusted_rand_index", synthetic.FaithfulARI)
      .Set("faithful_reached", synthetic.FaithfulReached)
      .Set("faithful_erms_scale_free", synthetic.FaithfulScaleFree);
    root.Set("synthetic", syn);
  }
  Json plotList = Json::Array();
  for (const std::string& p : plots)
  {
    plotList.Push(Json::String(p));
  }
  root.Set("plots", plotList);
  return root;
}

/// The animations the report reads: each one's folder (or .pvd) and what it lists.
AnimSegOutput::InputPaths ReportInputs(
  const std::string& data, const std::vector<std::string>& names)
{
  AnimSegOutput::InputPaths inputs;
  for (const std::string& name : names)
  {
    const std::string path = data + "/" + name;
    inputs.AddFolder(path);
    std::vector<std::string> frames;
    if (vtkAnimSegSequenceReader::ListFrameFiles(path, frames).empty())
    {
      for (const std::string& frame : frames)
      {
        inputs.AddFileAndFolder(frame);
      }
    }
  }
  return inputs;
}

int WriteBenchmarkReport(const BenchmarkReportOptions& options)
{
  if (options.OutputDirectory.empty())
  {
    throw std::runtime_error("no output folder given for the report");
  }
  const std::string data = FindSharedDataDirectory(options.DataDirectory);
  const std::string loadAtStart = LoadAverage();
  std::vector<AnimationReport> reports;
  const std::vector<std::string>& names =
    options.Animations.empty() ? SharedAnimationNames() : options.Animations;
  // The folder is checked before any measurement and written atomically (AnimSegStagedFolder.h).
  AnimSegStagedFolder folder("report");
  ThrowIfError(folder.CheckTarget(options.OutputDirectory, ReportInputs(data, names)));
  for (const std::string& name : names)
  {
    const std::string path = data + "/" + name;
    if (!PathExists(path))
    {
      Log(options, "skipping " + name + ": '" + path + "' not found");
      continue;
    }
    Log(options, "reading " + path);
    BenchmarkAnimation animation;
    const std::string error =
      LoadBenchmarkAnimation(name, path, options.NumberOfThreads, animation);
    if (!error.empty())
    {
      throw std::runtime_error(error);
    }
    reports.push_back(RunAnimation(animation, options));
  }
  if (reports.empty())
  {
    std::string expected;
    for (const std::string& name : names)
    {
      expected += (expected.empty() ? "" : " and ") + name + "/";
    }
    throw std::runtime_error("no animation found in '" + data + "' (expected " + expected +
      "; set --data or ANIMSEG_SHARED_DATA, or --animations)");
  }
  Log(options, "synthetic animation: ground-truth recovery");
  const SyntheticResult synthetic = RunSynthetic(options.NumberOfThreads);
  ThrowIfError(folder.Create());
  auto output = [&folder](const std::string& name) { // listed in the manifest, then written
    ThrowIfError(folder.Declare({ name }));
    return folder.StagedPath(name);
  };

  const std::vector<std::string> plots = WritePlots(reports, options, output);
  WriteMarkdown(reports, options, plots, loadAtStart, synthetic, output("report.md"));
  std::ofstream json(output("report.json"));
  ReportJson(reports, options, plots, loadAtStart, synthetic).Write(json);
  json << "\n";
  json.close();
  if (!json)
  {
    throw std::runtime_error("cannot write '" + options.OutputDirectory + "/report.json'");
  }
  std::string warning;
  ThrowIfError(folder.Commit(warning));
  if (!warning.empty())
  {
    Log(options, warning);
  }
  Log(options, "wrote " + options.OutputDirectory + "/report.md, report.json and " +
      std::to_string(plots.size()) + " plots");
  return static_cast<int>(reports.size());
}
} // namespace animseg_cli
