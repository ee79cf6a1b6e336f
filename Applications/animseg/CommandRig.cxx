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
namespace
{
void DescribeRigCommand(CommandLine& commandLine)
{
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
}

/// The command's settings, checked (a UsageError names the first bad one).
struct RigSettings
{
  int Bones = 0;
  int Influences = 4;
  int Iterations = 5;
  int Root = -1;
  double FramesPerSecond = 0.0;
  int Clusters = 0;
  int RefinementIterations = 0;

  explicit RigSettings(const CommandLine& commandLine)
  {
    if (!commandLine.Has("bones"))
    {
      throw UsageError("--bones N is required (see animseg rig --help)");
    }
    if (!commandLine.Has("output"))
    {
      throw UsageError("--output FILE is required (see animseg rig --help)");
    }
    this->Bones = AtLeast(commandLine, "bones", 1, "--bones must be at least 1, got ");
    this->Influences = commandLine.GetInt("influences");
    if (this->Influences < 1 || this->Influences > 4)
    {
      throw UsageError("--influences must be in 1..4, got " + std::to_string(this->Influences));
    }
    this->Iterations =
      AtLeast(commandLine, "iterations", 0, "--iterations must be 0 or more, got ");
    this->Root = AtLeast(commandLine, "root", -1, "--root must be -1 or a segment id, got ");
    this->FramesPerSecond = commandLine.GetDouble("fps");
    const double fps = this->FramesPerSecond;
    if (!(fps == 0.0 || (fps >= 1e-3 && fps <= 1e6)))
    {
      throw UsageError("--fps must be 0 (the series' times) or 0.001 to 1000000, got " +
        commandLine.Get("fps"));
    }
    this->Clusters =
      AtLeast(commandLine, "clusters", 0, "--clusters must be 0 or positive, got ");
    this->RefinementIterations =
      AtLeast(commandLine, "refine-iters", 0, "--refine-iters must be 0 or more, got ");
  }

private:
  static int AtLeast(
    const CommandLine& commandLine, const char* name, int minimum, const std::string& complaint)
  {
    const int value = commandLine.GetInt(name);
    if (value < minimum)
    {
      throw UsageError(complaint + std::to_string(value));
    }
    return value;
  }
};

/// Wall times of the command's steps, in seconds.
struct RigTimes
{
  double Read = 0.0, Segment = 0.0, Rig = 0.0, Write = 0.0, Total = 0.0;
};

void PrintRigFigures(vtkAnimSegRigFit* rig, const RigTimes& times, const std::string& output)
{
  std::ostringstream figures;
  figures << std::fixed << std::setprecision(4);
  figures << "bones:           " << rig->GetFittedNumberOfBones() << "\n";
  figures << "E_RMS:           " << rig->GetERMS() << " (scale-free " << rig->GetScaleFreeERMS()
          << "; before alternations " << rig->GetInitialERMS() << ")\n";
  figures << std::setprecision(3);
  figures << "seconds:         reading " << times.Read << ", segmentation " << times.Segment
          << ", rig fit " << times.Rig << ", writing " << times.Write << ", total "
          << times.Total << "\n";
  figures << "written:         " << output << "\n";
  std::cout << figures.str();
}

void WriteRigReport(const CommandLine& commandLine, const RigSettings& settings,
  vtkAnimSegRigFit* rig, vtkAnimSegSegmentation* segmentation, const RigTimes& times)
{
  JsonObject report;
  report.Set("input", commandLine.Positional("INPUT"));
  report.Set("output", commandLine.Get("output"));
  report.Set("bones", rig->GetFittedNumberOfBones());
  report.Set("influences", settings.Influences);
  report.Set("iterations", settings.Iterations);
  report.Set("erms", rig->GetERMS());
  report.Set("scale_free_erms", rig->GetScaleFreeERMS());
  report.Set("initial_erms", rig->GetInitialERMS());
  report.Set("stage_seconds", StageTimes(segmentation));
  report.Set("read_seconds", times.Read);
  report.Set("segmentation_seconds", times.Segment);
  report.Set("rig_seconds", times.Rig);
  report.Set("write_seconds", times.Write);
  report.Set("total_seconds", times.Total);
  report.Write(commandLine.Get("json"));
}
} // namespace

int RunRig(const Arguments& arguments)
{
  const auto start = std::chrono::steady_clock::now();
  CommandLine commandLine("rig",
    "Segments an animation into N near-rigid parts with the default pipeline, fits one rigid bone "
    "per part with smooth weights (at most --influences per vertex) and a bone hierarchy, and "
    "writes the rig as a glTF 2.0 binary (.glb): the rest mesh, JOINTS_0/WEIGHTS_0, the skin and "
    "one animation of the bones.");
  DescribeRigCommand(commandLine);
  if (!commandLine.Parse(arguments))
  {
    return 0;
  }
  ApplyCommonOptions(commandLine);
  const RigSettings settings(commandLine);

  OutputPlan outputs(AnimationInputs(commandLine)); // every output checked before any work
  outputs.File("--output", "rig", commandLine.Get("output"));
  if (commandLine.Has("json"))
  {
    outputs.File("--json", "report", commandLine.Get("json"));
  }

  RigTimes times;
  auto reading = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkAnimSegSequenceReader> reader = OpenAnimation(commandLine);
  times.Read = SecondsSince(reading);

  vtkNew<vtkAnimSegSegmentation> segmentation;
  segmentation->SetNumberOfSegments(settings.Bones);
  segmentation->SetNumberOfClusters(settings.Clusters);
  segmentation->SetNumberOfRefinementIterations(settings.RefinementIterations);
  segmentation->SetInputConnection(0, reader->GetOutputPort(0));
  segmentation->SetRestPoseConnection(reader->GetOutputPort(1));
  times.Segment = RunStage(segmentation, "segmentation");
  for (int i = 0; i < segmentation->GetNumberOfStages(); ++i)
  {
    Progress("  " + std::string(segmentation->GetStageName(i)) + ": " +
      std::to_string(segmentation->GetStageSeconds(i)) + " s");
  }

  vtkNew<vtkAnimSegRigFit> rig;
  rig->SetNumberOfBones(settings.Bones);
  rig->SetMaxInfluences(settings.Influences);
  rig->SetNumberOfIterations(settings.Iterations);
  rig->SetRootSegment(settings.Root);
  rig->SetInputConnection(0, segmentation->GetOutputPort());
  rig->SetRestPoseConnection(reader->GetOutputPort(1));
  times.Rig = RunStage(rig, "rig fit");

  vtkNew<vtkAnimSegGLTFRigWriter> writer;
  writer->SetRigConnection(rig);
  writer->SetFileName(commandLine.Get("output").c_str());
  writer->SetFramesPerSecond(settings.FramesPerSecond);
  times.Write = RunStage(writer, "writing");
  times.Total = SecondsSince(start);

  PrintRigFigures(rig, times, commandLine.Get("output"));
  if (commandLine.Has("json"))
  {
    WriteRigReport(commandLine, settings, rig, segmentation, times);
  }
  return 0;
}
} // namespace animseg_cli
