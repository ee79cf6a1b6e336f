// animseg rig: segment an animation (the default pipeline) and export a skinning rig as .glb.
#include "CliInput.h"
#include "CliOutputs.h"
#include "CliSupport.h"
#include "Commands.h"

#include "vtkAnimSegGLTFRigWriter.h"
#include "vtkAnimSegRigFit.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkNew.h"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace animseg_cli
{
int RunRig(const Arguments& arguments)
{
  const auto start = std::chrono::steady_clock::now();
  CommandLine commandLine("rig",
    "Segments an animation into N near-rigid parts with the default pipeline, fits one rigid bone "
    "per part with smooth weights (at most --influences per vertex) and a bone hierarchy, and "
    "writes the rig as a glTF 2.0 binary (.glb): the rest mesh, JOINTS_0/WEIGHTS_0, the skin and "
    "one animation of the bones.");
  AddInputArguments(commandLine);
  commandLine.AddOption("bones", "N", "number of bones (= segments), at least 1");
  commandLine.AddOption("output", "FILE",
    ".glb file to write (replaced atomically, and only when AnimSeg wrote it; never an input)");
  commandLine.AddOption("influences", "K", "most bones per vertex, 1..4", "4");
  commandLine.AddOption(
    "iterations", "K", "bone/weight alternations after the initial fit (never worse)", "5");
  commandLine.AddOption("root", "S", "segment id of the root bone (-1: the largest segment)", "-1");
  commandLine.AddOption("fps", "F",
    "animation rate of the file (0: the series' time values in seconds; a frame folder's are "
    "the frame indices)",
    "0");
  commandLine.AddOption("clusters", "K",
    "segmentation: clusters per pose (0: the default pipeline's choice)", "0");
  commandLine.AddOption("refine-iters", "N",
    "segmentation: boundary refinement rounds (0: the merge tree's cut; the rig's weight fit "
    "re-decides the boundary vertices' influences: on the benchmark animations the rig's E_RMS "
    "without refinement was 2.5 % lower to 11 % higher than with 10 rounds, at about 40 % less "
    "time)",
    "0");
  commandLine.AddOption("json", "FILE",
    "also write a machine-readable report of figures and times (replacing only a report AnimSeg "
    "wrote)");
  AddCommonOptions(commandLine);
  if (!commandLine.Parse(arguments))
  {
    return 0;
  }
  ApplyCommonOptions(commandLine);
  if (!commandLine.Has("bones"))
  {
    throw UsageError("--bones N is required (see animseg rig --help)");
  }
  if (!commandLine.Has("output"))
  {
    throw UsageError("--output FILE is required (see animseg rig --help)");
  }
  const int bones = commandLine.GetInt("bones");
  if (bones < 1)
  {
    throw UsageError("--bones must be at least 1, got " + std::to_string(bones));
  }
  const int influences = commandLine.GetInt("influences");
  if (influences < 1 || influences > 4)
  {
    throw UsageError("--influences must be in 1..4, got " + std::to_string(influences));
  }
  const int iterations = commandLine.GetInt("iterations");
  if (iterations < 0)
  {
    throw UsageError("--iterations must be 0 or more, got " + std::to_string(iterations));
  }
  const int root = commandLine.GetInt("root");
  if (root < -1)
  {
    throw UsageError("--root must be -1 or a segment id, got " + std::to_string(root));
  }
  const double fps = commandLine.GetDouble("fps");
  if (!(fps == 0.0 || (fps >= 1e-3 && fps <= 1e6)))
  {
    throw UsageError("--fps must be 0 (the series' times) or 0.001 to 1000000, got " +
      commandLine.Get("fps"));
  }

  const int clusters = commandLine.GetInt("clusters");
  if (clusters < 0)
  {
    throw UsageError("--clusters must be 0 or positive, got " + std::to_string(clusters));
  }
  const int refine = commandLine.GetInt("refine-iters");
  if (refine < 0)
  {
    throw UsageError("--refine-iters must be 0 or more, got " + std::to_string(refine));
  }

  OutputPlan outputs(AnimationInputs(commandLine)); // every output checked before any work
  outputs.File("--output", "rig", commandLine.Get("output"));
  if (commandLine.Has("json"))
  {
    outputs.File("--json", "report", commandLine.Get("json"));
  }

  auto reading = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkAnimSegSequenceReader> reader = OpenAnimation(commandLine);
  const double readSeconds = SecondsSince(reading);

  vtkNew<vtkAnimSegSegmentation> segmentation;
  segmentation->SetNumberOfSegments(bones);
  segmentation->SetNumberOfClusters(clusters);
  segmentation->SetNumberOfRefinementIterations(refine);
  segmentation->SetInputConnection(0, reader->GetOutputPort(0));
  segmentation->SetRestPoseConnection(reader->GetOutputPort(1));
  const double segmentSeconds = RunStage(segmentation, "segmentation");
  for (int i = 0; i < segmentation->GetNumberOfStages(); ++i)
  {
    Progress("  " + std::string(segmentation->GetStageName(i)) + ": " +
      std::to_string(segmentation->GetStageSeconds(i)) + " s");
  }

  vtkNew<vtkAnimSegRigFit> rig;
  rig->SetNumberOfBones(bones);
  rig->SetMaxInfluences(influences);
  rig->SetNumberOfIterations(iterations);
  rig->SetRootSegment(root);
  rig->SetInputConnection(0, segmentation->GetOutputPort());
  rig->SetRestPoseConnection(reader->GetOutputPort(1));
  const double rigSeconds = RunStage(rig, "rig fit");

  vtkNew<vtkAnimSegGLTFRigWriter> writer;
  writer->SetRigConnection(rig);
  writer->SetFileName(commandLine.Get("output").c_str());
  writer->SetFramesPerSecond(fps);
  const double writeSeconds = RunStage(writer, "writing");
  const double totalSeconds = SecondsSince(start);

  std::ostringstream figures;
  figures << std::fixed << std::setprecision(4);
  figures << "bones:           " << rig->GetFittedNumberOfBones() << "\n";
  figures << "E_RMS:           " << rig->GetERMS() << " (scale-free " << rig->GetScaleFreeERMS()
          << "; before alternations " << rig->GetInitialERMS() << ")\n";
  figures << std::setprecision(3);
  figures << "seconds:         reading " << readSeconds << ", segmentation " << segmentSeconds
          << ", rig fit " << rigSeconds << ", writing " << writeSeconds << ", total "
          << totalSeconds << "\n";
  figures << "written:         " << commandLine.Get("output") << "\n";
  std::cout << figures.str();

  if (commandLine.Has("json"))
  {
    JsonObject report;
    report.Set("input", commandLine.Positional("INPUT"));
    report.Set("output", commandLine.Get("output"));
    report.Set("bones", rig->GetFittedNumberOfBones());
    report.Set("influences", influences);
    report.Set("iterations", iterations);
    report.Set("erms", rig->GetERMS());
    report.Set("scale_free_erms", rig->GetScaleFreeERMS());
    report.Set("initial_erms", rig->GetInitialERMS());
    report.Set("stage_seconds", StageTimes(segmentation));
    report.Set("read_seconds", readSeconds);
    report.Set("segmentation_seconds", segmentSeconds);
    report.Set("rig_seconds", rigSeconds);
    report.Set("write_seconds", writeSeconds);
    report.Set("total_seconds", totalSeconds);
    report.Write(commandLine.Get("json"));
  }
  return 0;
}
} // namespace animseg_cli
