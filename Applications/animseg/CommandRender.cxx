// animseg render: a contact sheet of a segmentation, saved as PNG.
#include "CliInput.h"
#include "CliOutputs.h"
#include "CliSupport.h"
#include "Commands.h"

#include "vtkAnimSegColorPropagation.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegRenderer.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <iostream>

namespace animseg_cli
{
namespace
{
/// A private copy of a pose for a panel (the filters re-fill their outputs on the next update).
vtkSmartPointer<vtkPolyData> Keep(vtkPolyData* pose)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(pose);
  return copy;
}
} // namespace

int RunRender(const Arguments& arguments)
{
  CommandLine commandLine("render",
    "Renders a contact sheet as PNG: with --segments, one pose segmented at several resolutions "
    "side by side (colours carried from one resolution to the next, so a part keeps its colour); "
    "without, --poses poses of the series side by side, coloured by --array. Needs an X display "
    "(use xvfb-run on a headless machine).");
  AddInputArguments(commandLine);
  commandLine.AddOption("output", "FILE",
    "the PNG to write (replaced atomically, and only when AnimSeg wrote it; never an input)");
  commandLine.AddOption("segments", "N...", "segment counts, one panel each (e.g. 10 18 40)",
    std::string(), true);
  commandLine.AddOption("method", "default|faithful", "segmentation method for --segments", "default");
  commandLine.AddOption("clusters", "K", "clusters per pose for --segments (0: by method)", "0");
  commandLine.AddOption("pose", "P", "pose shown at every resolution", "0");
  commandLine.AddOption("poses", "N", "without --segments: number of poses shown", "4");
  commandLine.AddOption("array", "NAME",
    "without --segments: point array to colour by (RGB, integer labels or scalars)", "SegmentColor");
  commandLine.AddOption("columns", "C", "panels per row (0: all in one row)", "0");
  commandLine.AddOption("size", "W", "width and height of a panel in pixels", "400");
  AddCommonOptions(commandLine);
  if (!commandLine.Parse(arguments))
  {
    return 0;
  }
  ApplyCommonOptions(commandLine);
  if (!commandLine.Has("output"))
  {
    throw UsageError("--output FILE is required (see animseg render --help)");
  }
  const int size = commandLine.GetInt("size");
  if (size < 16 || size > vtkAnimSegRenderer::MAXIMUM_IMAGE_SIDE)
  {
    throw UsageError("--size must be 16 to " + std::to_string(vtkAnimSegRenderer::MAXIMUM_IMAGE_SIDE) +
      " pixels, got " + std::to_string(size));
  }
  OutputPlan(AnimationInputs(commandLine)).File("--output", "image", commandLine.Get("output"));
  vtkSmartPointer<vtkAnimSegSequenceReader> reader = OpenAnimation(commandLine);
  vtkNew<vtkAnimSegRenderer> renderer;
  renderer->SetPanelSize(size, size);
  renderer->SetColumns(commandLine.GetInt("columns"));

  if (commandLine.Has("segments"))
  {
    const int poses = vtkAnimSegPoseSeries::GetNumberOfPoses(reader->GetSeriesOutput());
    const int pose = commandLine.GetInt("pose");
    if (pose < 0 || pose >= poses)
    {
      throw UsageError("--pose " + std::to_string(pose) + " is out of range: the animation has " +
        std::to_string(poses) + " poses");
    }
    vtkNew<vtkAnimSegSegmentation> segmentation;
    segmentation->SetInputConnection(0, reader->GetOutputPort(0));
    segmentation->SetRestPoseConnection(reader->GetOutputPort(1));
    if (commandLine.Get("method") == "faithful")
    {
      segmentation->SetMethodToFaithful();
    }
    else if (commandLine.Get("method") != "default")
    {
      throw UsageError("--method must be default or faithful, got '" + commandLine.Get("method") + "'");
    }
    segmentation->SetNumberOfClusters(commandLine.GetInt("clusters"));
    vtkNew<vtkAnimSegColorPropagation> colors;
    colors->SetInputConnection(segmentation->GetOutputPort());
    for (int count : commandLine.GetInts("segments"))
    {
      if (count < 1)
      {
        throw UsageError("--segments must be at least 1, got " + std::to_string(count));
      }
      segmentation->SetNumberOfSegments(count);
      RunStage(colors, "segmenting to " + std::to_string(count));
      vtkPolyData* shown = vtkAnimSegPoseSeries::GetPose(colors->GetOutputDataObject(0), pose);
      // The next resolution inherits these colours by overlap.
      colors->SetReferenceColoring(shown->GetPointData()->GetArray("SegmentId"),
        shown->GetPointData()->GetArray("SegmentColorIndex"));
      renderer->AddPanel(Keep(shown), "SegmentColor",
        (std::to_string(segmentation->GetReachedSegments()) + " segments").c_str());
    }
  }
  else
  {
    const int wanted = commandLine.GetInt("poses");
    const int poses = vtkAnimSegPoseSeries::GetNumberOfPoses(reader->GetSeriesOutput());
    if (wanted < 1)
    {
      throw UsageError("--poses must be at least 1");
    }
    const std::string array = commandLine.Get("array");
    if (!vtkAnimSegPoseSeries::GetPose(reader->GetSeriesOutput(), 0)->GetPointData()->GetArray(array.c_str()))
    {
      throw UsageError("the poses have no point array '" + array +
        "' (segment the animation first, or pass --segments)");
    }
    const int step = std::max(1, poses / wanted);
    renderer->AddPosesOfSeries(reader->GetSeriesOutput(), array.c_str(), step, wanted);
  }
  if (!renderer->WritePNG(commandLine.Get("output").c_str()))
  {
    const std::string error = CollectedError();
    throw UsageError(
      error.empty() ? "could not render or write '" + commandLine.Get("output") + "'" : error);
  }
  std::cout << "written: " << commandLine.Get("output") << " (" << renderer->GetNumberOfPanels()
            << " panels)\n";
  return 0;
}
} // namespace animseg_cli
