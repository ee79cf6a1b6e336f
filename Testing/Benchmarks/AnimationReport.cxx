#include "AnimationReport.h"

#include "CliProcess.h"

namespace animseg_benchmark
{
namespace
{
const char* const StageTimesStep = "stage times";

/// The animation's description: sizes, rest pose, read time.
AnimationReport DescribeAnimation(const BenchmarkAnimation& animation)
{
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
  return report;
}

void MeasureStageTimes(const BenchmarkAnimation& animation, int threads,
  ReportProgress& progress, AnimationReport& report)
{
  for (const auto& configuration : PaperConfigurations(report.Frames))
  {
    progress.Step(animation.Name, StageTimesStep, 0,
      std::string(StageTimesStep) + ", " + std::to_string(configuration.first) + " poses, " +
        std::to_string(configuration.second) + " clusters");
    report.Stages.push_back(
      MeasurePaperStages(animation, configuration.first, configuration.second, threads));
  }
}

void RunQualityTable(const BenchmarkAnimation& animation, const std::vector<int>& counts,
  int threads, ReportProgress& progress, AnimationReport& report)
{
  for (int count : QualityCounts(counts, report.Vertices))
  {
    for (QualityStep step : QualitySteps())
    {
      progress.Step(animation.Name, QualityStepName(step), count,
        QualityStepName(step) + " at " + std::to_string(count) + " segments");
      PipelineRun run = RunQualityStep(animation, step, count, threads, report.Quality);
      if (step == QualityStep::Default && count == 18)
      {
        report.Default18 = std::move(run);
      }
    }
  }
}
} // namespace

std::vector<int> QualityCounts(const std::vector<int>& counts, int vertices)
{
  std::vector<int> reachable;
  for (int count : counts)
  {
    if (count >= 1 && count <= vertices)
    {
      reachable.push_back(count);
    }
  }
  return reachable;
}

void PlanAnimation(const std::string& name, int frames, int vertices,
  const std::vector<int>& counts, ReportProgress& progress)
{
  const double weight = static_cast<double>(vertices) * frames;
  for (size_t c = 0; c < PaperConfigurations(frames).size(); ++c)
  {
    progress.Plan(name, StageTimesStep, 0, weight);
  }
  for (int count : QualityCounts(counts, vertices))
  {
    for (QualityStep step : QualitySteps())
    {
      progress.Plan(name, QualityStepName(step), count, weight);
    }
  }
}

AnimationReport RunAnimation(const BenchmarkAnimation& animation, const std::vector<int>& counts,
  int threads, ReportProgress& progress)
{
  AnimationReport report = DescribeAnimation(animation);
  MeasureStageTimes(animation, threads, progress, report);
  RunQualityTable(animation, counts, threads, progress, report);
  report.PeakMiB = animseg_cli::PeakMemoryMiB();
  return report;
}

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
} // namespace animseg_benchmark
