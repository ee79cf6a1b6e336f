// animseg view: the interactive viewer of a segmentation.
#include "CliInput.h"
#include "CliMethodSettings.h"
#include "CliOutputs.h"
#include "CliSupport.h"
#include "Commands.h"

#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkAnimSegViewer.h"
#include "vtkNew.h"

#include <iostream>

namespace animseg_cli
{
int RunView(const Arguments& arguments)
{
  CommandLine commandLine("view",
    "Opens a render window on a segmentation: a pose slider (or play/pause with space), a "
    "resolution slider (the segment count; only the last stages re-run), the count on screen, "
    "the key bindings on h or ?, and a screenshot key (s).");
  AddInputArguments(commandLine);
  AddSegmentationOptions(commandLine);
  commandLine.AddOption("max-segments", "N", "upper end of the resolution slider", "60");
  commandLine.AddOption("screenshot", "FILE",
    "render once off-screen, save FILE (a PNG; replaced only when AnimSeg wrote it, never an "
    "input) and exit (for scripts and tests)");
  AddCommonOptions(commandLine);
  if (!commandLine.Parse(arguments))
  {
    return 0;
  }
  ApplyCommonOptions(commandLine);
  vtkNew<vtkAnimSegSegmentation> segmentation;
  segmentation->SetSettings(SegmentationSettings(commandLine));
  if (commandLine.Has("screenshot"))
  {
    OutputPlan(AnimationInputs(commandLine))
      .File("--screenshot", "image", commandLine.Get("screenshot"));
  }
  vtkSmartPointer<vtkAnimSegSequenceReader> reader = OpenAnimation(commandLine);
  segmentation->SetInputConnection(0, reader->GetOutputPort(0));
  segmentation->SetRestPoseConnection(reader->GetOutputPort(1));
  RunStage(segmentation, "segmentation");

  vtkNew<vtkAnimSegViewer> viewer;
  viewer->SetInputConnection(segmentation->GetOutputPort());
  viewer->SetResolutionAlgorithm(segmentation);
  const bool faithfulH = segmentation->GetNumberOfSegments() == 0;
  if (faithfulH)
  {
    viewer->SetResolutionParameterToH();
    viewer->SetResolutionRange(0.0, 1.0);
    viewer->SetResolutionStep(0.01);
  }
  else
  {
    const int maximum = commandLine.GetInt("max-segments");
    if (maximum < 2)
    {
      throw UsageError("--max-segments must be at least 2");
    }
    viewer->SetResolutionParameterToNumberOfSegments();
    viewer->SetResolutionRange(1.0, maximum);
    viewer->SetResolutionStep(1.0);
  }
  const bool screenshot = commandLine.Has("screenshot");
  viewer->SetOffScreen(screenshot);
  if (!viewer->Initialize())
  {
    throw UsageError("the viewer could not start (is an X display available? try xvfb-run)");
  }
  viewer->SetResolution(faithfulH ? segmentation->GetH() : segmentation->GetNumberOfSegments());
  if (screenshot)
  {
    if (!viewer->SaveScreenshot(commandLine.Get("screenshot").c_str()))
    {
      const std::string error = CollectedError();
      throw UsageError(
        error.empty() ? "cannot write '" + commandLine.Get("screenshot") + "'" : error);
    }
    std::cout << viewer->GetStatusText() << "\nwritten: " << commandLine.Get("screenshot") << "\n";
    return 0;
  }
  Progress("viewer open: h or ? lists the keys");
  viewer->Start();
  return 0;
}
} // namespace animseg_cli
