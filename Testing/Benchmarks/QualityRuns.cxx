#include "QualityRuns.h"

#include "BenchmarkClock.h"
#include "BenchmarkErrors.h"

#include "vtkAnimSegEigen.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include "animseg/BoundaryRefinement.h"
#include "animseg/GlobalSegmentation.h"
#include "animseg/MeshTopology.h"
#include "animseg/SkinningError.h"

#include <iomanip>
#include <set>
#include <sstream>

namespace animseg_benchmark
{
namespace
{
/// The note of a row of ours: the Faithful method's h and its nearest reachable count, the
/// over-segmentation of both.
std::string OursNote(int method, const PipelineRun& run, const QualityRow& row)
{
  if (method != vtkAnimSegSegmentation::FAITHFUL)
  {
    return "over-segmentation " + std::to_string(run.OverSegments) + " segments";
  }
  std::ostringstream note;
  note << "h = " << std::setprecision(6) << run.UsedH << ", over-segmentation "
       << run.OverSegments << " segments";
  if (!row.Exact)
  {
    note << "; " << row.Target << " unreachable, nearest reachable " << row.Reached;
  }
  return note.str();
}

/// One of our methods at `count`: its row, and the pipeline run.
PipelineRun RunOurs(const BenchmarkAnimation& animation, int method, int count, int threads,
  std::vector<QualityRow>& rows)
{
  QualityRow row;
  row.Method = method == vtkAnimSegSegmentation::DEFAULT ? "default" : "faithful";
  row.Target = count;
  PipelineRun run = RunPipeline(animation, method, count, threads);
  row.Seconds = run.Seconds;
  Score(animation, run.Labels, threads, row);
  row.Note = OursNote(method, run, row);
  rows.push_back(row);
  return run;
}

struct Baseline
{
  animseg::GlobalSegmentationMethod Method;
  std::string Key;
};

/// A global segmentation of the animation with `options`, timed into `seconds`.
animseg::Labels RunGlobal(const BenchmarkAnimation& animation,
  const animseg::GlobalSegmentationOptions& options, const std::string& what, double& seconds)
{
  animseg::Labels labels;
  Clock clock;
  Check(animseg::ComputeGlobalSegmentation(
          animation.Rest, animation.Frames, animation.Triangles, options, labels),
    animation.Name + ": " + what);
  seconds = clock.Ms() / 1000.0;
  return labels;
}

/// The fair baseline: `connected` (the connected baseline's labels, whose row is `row`) after
/// the same boundary refinement as the Default method (10 rounds).
QualityRow RunFairBaseline(const BenchmarkAnimation& animation, const Baseline& baseline,
  const animseg::Labels& connected, const QualityRow& row, int threads)
{
  animseg::BoundaryRefinementParameters refinement;
  refinement.MaximumIterations = 10;
  animseg::Labels refined;
  animseg::BoundaryRefinementResult result;
  Clock clock;
  Check(animseg::RefineBoundaries(animation.Rest, animation.Frames, animation.Triangles,
          connected, refinement, refined, result, threads),
    animation.Name + ": refinement of " + baseline.Key);
  QualityRow fair;
  fair.Method = baseline.Key + "-fair";
  fair.Target = row.Target;
  fair.Seconds = row.Seconds + clock.Ms() / 1000.0;
  Score(animation, refined, threads, fair);
  fair.Note = std::to_string(result.Iterations) + " rounds, " +
    std::to_string(result.MovedVertices) + " moves";
  return fair;
}

/// Raw k-means with the settings of the reference figures (k-means++ seeding, best of 10
/// restarts, not made connected; animseg/GlobalSegmentation.h).
QualityRow RunRawKMeans(const BenchmarkAnimation& animation,
  animseg::GlobalSegmentationOptions options, int threads)
{
  options.Connected = false;
  options.KMeansPlusPlus = true;
  options.Restarts = 10;
  QualityRow raw;
  raw.Method = "kmeans-raw";
  raw.Target = options.NumberOfSegments;
  const animseg::Labels labels = RunGlobal(animation, options, "k-means (raw)", raw.Seconds);
  Score(animation, labels, threads, raw);
  return raw;
}

/// A baseline at `count`: its connected and fair rows, and for k-means the raw one.
void RunBaseline(const BenchmarkAnimation& animation, const Baseline& baseline, int count,
  int threads, std::vector<QualityRow>& rows)
{
  animseg::GlobalSegmentationOptions global;
  global.Method = baseline.Method;
  global.NumberOfSegments = count;
  global.Connected = true;
  global.NumberOfThreads = threads;
  QualityRow row;
  row.Method = baseline.Key;
  row.Target = count;
  const animseg::Labels labels = RunGlobal(animation, global, baseline.Key, row.Seconds);
  Score(animation, labels, threads, row);
  rows.push_back(row);
  rows.push_back(RunFairBaseline(animation, baseline, labels, row, threads));
  if (baseline.Method == animseg::GlobalSegmentationMethod::KMeans)
  {
    rows.push_back(RunRawKMeans(animation, global, threads));
  }
}
} // namespace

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

int CountLabels(const animseg::Labels& labels)
{
  std::set<int> distinct(labels.data(), labels.data() + labels.size());
  return static_cast<int>(distinct.size());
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

const std::vector<QualityStep>& QualitySteps()
{
  static const std::vector<QualityStep> steps = { QualityStep::Default, QualityStep::Faithful,
    QualityStep::KMeans, QualityStep::Spectral, QualityStep::BottomUp };
  return steps;
}

std::string QualityStepName(QualityStep step)
{
  switch (step)
  {
    case QualityStep::Default:
      return "ours (Default)";
    case QualityStep::Faithful:
      return "ours (Faithful)";
    case QualityStep::KMeans:
      return "k-means";
    case QualityStep::Spectral:
      return "spectral";
    default:
      return "bottom-up";
  }
}

PipelineRun RunQualityStep(const BenchmarkAnimation& animation, QualityStep step, int count,
  int threads, std::vector<QualityRow>& rows)
{
  switch (step)
  {
    case QualityStep::Default:
      return RunOurs(animation, vtkAnimSegSegmentation::DEFAULT, count, threads, rows);
    case QualityStep::Faithful:
      return RunOurs(animation, vtkAnimSegSegmentation::FAITHFUL, count, threads, rows);
    case QualityStep::KMeans:
      RunBaseline(animation, { animseg::GlobalSegmentationMethod::KMeans, "kmeans" }, count,
        threads, rows);
      break;
    case QualityStep::Spectral:
      RunBaseline(animation, { animseg::GlobalSegmentationMethod::Spectral, "spectral" }, count,
        threads, rows);
      break;
    case QualityStep::BottomUp:
      RunBaseline(animation, { animseg::GlobalSegmentationMethod::BottomUp, "bottomup" }, count,
        threads, rows);
      break;
  }
  return PipelineRun();
}
} // namespace animseg_benchmark
