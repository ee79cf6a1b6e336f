// animseg demo: the built-in synthetic animation through the whole default pipeline.
#include "CliOutputs.h"
#include "CliSupport.h"
#include "Commands.h"

#include "vtkAnimSegColorPropagation.h"
#include "vtkAnimSegPoseSeries.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSeriesWriter.h"
#include "vtkAnimSegSkinningError.h"
#include "vtkAnimSegSyntheticAnimationSource.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "animseg/PartitionComparison.h"

#include <iomanip>
#include <iostream>

namespace animseg_cli
{
namespace
{
/// The integer point array `name` of `pose` (one the pipeline wrote) as labels.
animseg::Labels LabelsOf(vtkPolyData* pose, const char* name)
{
  auto* array = vtkIntArray::SafeDownCast(pose->GetPointData()->GetArray(name));
  if (!array || array->GetNumberOfComponents() != 1)
  {
    throw UsageError(std::string("demo: the result has no integer point array ") + name);
  }
  return Eigen::Map<const animseg::Labels>(array->GetPointer(0), array->GetNumberOfValues());
}
} // namespace

int RunDemo(const Arguments& arguments)
{
  CommandLine commandLine("demo",
    "Generates the built-in synthetic animation (a quadruped of rigid parts bending at its "
    "joints, with known parts), segments it with the default method at its true number of parts, "
    "colours the segments, writes DIR/series.pvd (+ one .vtp per pose and rest.vtp; open it in "
    "ParaView) and prints how well the known parts were recovered.");
  commandLine.AddOption("output", "DIR",
    "folder to write (replaced atomically, and only when absent, empty or written by AnimSeg: "
    "its .animseg-manifest lists everything in it)",
    "demo-output");
  commandLine.AddOption("parts", "P", "rigid parts of the synthetic animation", "10");
  commandLine.AddOption("poses", "K", "frames of the synthetic animation", "24");
  commandLine.AddOption("resolution", "R", "vertices around each limb", "16");
  commandLine.AddOption("seed", "S", "seed of the motion", "1");
  AddCommonOptions(commandLine);
  if (!commandLine.Parse(arguments))
  {
    return 0;
  }
  ApplyCommonOptions(commandLine);
  OutputPlan(AnimSegOutput::InputPaths()).Folder("--output", "series", commandLine.Get("output"));
  const auto start = std::chrono::steady_clock::now();

  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->SetNumberOfParts(commandLine.GetInt("parts"));
  source->SetNumberOfPoses(commandLine.GetInt("poses"));
  source->SetResolution(commandLine.GetInt("resolution"));
  source->SetSeed(static_cast<unsigned int>(commandLine.GetInt("seed")));
  RunStage(source, "synthetic animation");

  vtkNew<vtkAnimSegSegmentation> segmentation;
  segmentation->SetInputConnection(0, source->GetOutputPort(0));
  segmentation->SetRestPoseConnection(source->GetOutputPort(1));
  segmentation->SetNumberOfSegments(source->GetNumberOfParts());
  RunStage(segmentation, "segmentation");

  vtkNew<vtkAnimSegColorPropagation> colors;
  colors->SetInputConnection(segmentation->GetOutputPort());
  RunStage(colors, "colours");

  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetInputConnection(0, colors->GetOutputPort());
  writer->SetInputConnection(1, source->GetOutputPort(1));
  writer->SetFileName(commandLine.Get("output").c_str());
  RunStage(writer, "writing");

  // How well the known parts were recovered, and the skinning error of the result.
  vtkNew<vtkAnimSegSkinningError> error;
  error->SetInputConnection(0, colors->GetOutputPort());
  error->SetInputConnection(1, source->GetOutputPort(1));
  RunStage(error, "skinning error");
  auto* result = vtkMultiBlockDataSet::SafeDownCast(colors->GetOutputDataObject(0));
  vtkPolyData* first = vtkAnimSegPoseSeries::GetPose(result, 0);
  const double rand =
    animseg::AdjustedRandIndex(LabelsOf(first, "SegmentId"), LabelsOf(first, "TruePartId"));

  std::cout << std::fixed << std::setprecision(3);
  std::cout << "synthetic animation: " << first->GetNumberOfPoints() << " vertices, "
            << first->GetNumberOfPolys() << " triangles, "
            << vtkAnimSegPoseSeries::GetNumberOfPoses(result) << " poses, "
            << source->GetNumberOfParts() << " rigid parts\n";
  std::cout << "over-segmentation:   " << segmentation->GetNumberOfOverSegments() << " segments\n";
  std::cout << "segmentation:        " << segmentation->GetReachedSegments() << " segments\n";
  std::cout << "adjusted Rand index: " << rand
            << " against the true parts (1 = recovered exactly)\n";
  std::cout << "skinning error:      E_RMS " << error->GetERMS() << ", scale-free "
            << error->GetScaleFreeERMS() << "\n";
  std::cout << "written:             " << commandLine.Get("output")
            << "/series.pvd (SegmentId, SegmentColor, PoseClusterId, TruePartId)\n";
  std::cout << "total time:          " << SecondsSince(start) << " s\n";
  return 0;
}
} // namespace animseg_cli
