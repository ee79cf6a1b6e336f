#include "SpeedViewer.h"

#include "BenchmarkErrors.h"

#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegViewer.h"
#include "vtkNew.h"

#include <cstdlib>
#include <iostream>

namespace animseg_benchmark
{
namespace
{
/// Slider steps and pose steps measured per method.
const int Changes = 6;

/// Slider steps as a user makes them: one count at a time, down from 18 (a re-cleaning for the
/// Faithful method, a preview for the Default one).
void MeasureSliderSteps(vtkAnimSegViewer* viewer, bool faithful, SpeedTable& table,
  const SpeedTargets& target)
{
  std::vector<double> total, upstream, colour, render;
  for (int c = 0; c < Changes; ++c)
  {
    const int count = 17 - c;
    const int ok = faithful ? viewer->SetResolution(count) : viewer->PreviewResolution(count);
    Check(ok ? animseg::Status::Ok() : animseg::Status::Error("the viewer update failed"),
      "viewer");
    total.push_back(viewer->GetLastChangeSeconds() * 1000.0);
    upstream.push_back(viewer->GetLastUpstreamSeconds() * 1000.0);
    colour.push_back(viewer->GetLastColorSeconds() * 1000.0);
    render.push_back(viewer->GetLastRenderSeconds() * 1000.0);
  }
  const std::string what = faithful ? "viewer: slider step (faithful)"
                                    : "viewer: slider drag step (default)";
  const std::string how = faithful ? "re-cleaning" : "preview: merge-tree cut";
  table.Add(what, how + ", median of " + std::to_string(Changes), Median(total), "ms",
    target(50), false, "#5");
  table.Add("  pipeline update", "median, in those steps", Median(upstream), "ms");
  table.Add("  colouring", "median, in those steps", Median(colour), "ms");
  table.Add("  render", "median, in those steps", Median(render), "ms");
}

/// The Default method's release of the slider (the refinement of the previewed count) and a
/// return to a count refined before.
void MeasureSliderRelease(vtkAnimSegViewer* viewer, SpeedTable& table)
{
  Clock clock;
  viewer->SetResolution(17 - Changes + 1);
  table.Add("viewer: slider release (default)", "refinement of the previewed count",
    table.Timed(clock), "ms");
  clock.Reset();
  viewer->SetResolution(18); // refined when the viewer opened
  table.Add("viewer: back to a refined count", "remembered result (18)", table.Timed(clock), "ms");
}

void MeasurePoseSteps(vtkAnimSegViewer* viewer, SpeedTable& table)
{
  std::vector<double> poses;
  for (int p = 1; p <= Changes; ++p)
  {
    viewer->SetPose(p);
    poses.push_back(viewer->GetLastChangeSeconds() * 1000.0);
  }
  table.Add("viewer: pose step", "median of " + std::to_string(Changes), Median(poses), "ms");
}

/// The viewer of one method at 18 segments. @return false when the render window cannot start.
bool MeasureViewerOf(const BenchmarkAnimation& a, bool faithful, SpeedTable& table)
{
  vtkNew<vtkAnimSegSegmentation> pipeline;
  pipeline->SetInputData(a.Series);
  pipeline->SetRestPoseData(a.RestPose);
  if (faithful)
  {
    pipeline->SetMethodToFaithful();
  }
  pipeline->SetNumberOfSegments(18);
  pipeline->Update();
  vtkNew<vtkAnimSegViewer> viewer;
  viewer->SetInputConnection(pipeline->GetOutputPort());
  viewer->SetResolutionAlgorithm(pipeline);
  viewer->SetResolutionParameterToNumberOfSegments();
  viewer->SetResolutionRange(1, 60);
  viewer->SetResolution(18);
  viewer->OffScreenOn();
  if (!viewer->Initialize())
  {
    return false;
  }
  MeasureSliderSteps(viewer, faithful, table, SpeedTargets(a.Name));
  if (faithful)
  {
    MeasurePoseSteps(viewer, table);
  }
  else
  {
    MeasureSliderRelease(viewer, table);
  }
  return true;
}
} // namespace

void MeasureViewer(const BenchmarkAnimation& a, SpeedTable& table)
{
  if (!std::getenv("DISPLAY"))
  {
    std::cout << "viewer: skipped (no X display; run under xvfb-run -a)\n";
    return;
  }
  for (const bool faithful : { true, false })
  {
    if (!MeasureViewerOf(a, faithful, table))
    {
      std::cout << "viewer: skipped (the render window could not start)\n";
      return;
    }
  }
}
} // namespace animseg_benchmark
