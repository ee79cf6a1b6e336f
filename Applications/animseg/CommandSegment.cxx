// animseg segment: the whole pipeline on an animation, written as a .pvd series.
#include "CliInput.h"
#include "CliMethodSettings.h"
#include "CliOutputs.h"
#include "CliParallel.h"
#include "CliProcess.h"
#include "CliSupport.h"
#include "Commands.h"

#include "AnimSegStagedFolder.h"
#include "vtkAnimSegSegmentation.h"
#include "vtkAnimSegSequenceReader.h"
#include "vtkAnimSegSeriesWriter.h"
#include "vtkAnimSegStreamedSegmentation.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace animseg_cli
{
JsonObject StageTimes(vtkAnimSegSegmentation* segmentation)
{
  JsonObject times;
  for (int i = 0; i < segmentation->GetNumberOfStages(); ++i)
  {
    times.Set(segmentation->GetStageName(i), segmentation->GetStageSeconds(i));
  }
  return times;
}

/// Prints the progress of a long streamed run: the poses done, every 10 % or 30 s.
class PoseProgress : public vtkCommand
{
public:
  static PoseProgress* New() { return new PoseProgress; }
  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    // The filter reports pose i of K in pass p of P as (p K + i) / (P K + 1).
    auto* filter = vtkAnimSegStreamedSegmentation::SafeDownCast(caller);
    const int passes = filter ? filter->GetNumberOfPasses() : 1;
    const int pass = filter ? filter->GetCurrentPass() : 0;
    const double fraction = *static_cast<double*>(data);
    const long done = std::max<long>(0, std::min<long>(this->Poses,
      std::lround(fraction * (passes * this->Poses + 1)) - static_cast<long>(pass) * this->Poses));
    const double seconds = SecondsSince(this->Start);
    if (pass != this->Pass)
    {
      this->Pass = pass;
      this->Printed = -1;
      this->NextFraction = 0.0;
    }
    if (done == this->Printed ||
      (done < this->Poses && fraction < this->NextFraction && seconds < this->NextSeconds))
    {
      return;
    }
    this->Printed = done;
    this->NextFraction = fraction + 0.1 / passes;
    this->NextSeconds = seconds + 30.0;
    // Default: per-pose stages, a statistics pass per merge cost, the trajectories.
    const std::string name = pass == 0 ? "poses"
      : pass + 1 == passes            ? "trajectories: poses"
                                      : "fit statistics " + std::to_string(pass) + ": poses";
    std::ostringstream line;
    line << "  " << name << " " << done << "/" << this->Poses << ", "
         << std::fixed << std::setprecision(1) << seconds << " s";
    Progress(line.str());
  }
  int Poses = 0;
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();

private:
  int Pass = 0;
  double NextFraction = 0.1;
  double NextSeconds = 30.0;
  long Printed = -1;
};

/// Checks --output (a folder of `what`) and --json before any work (CliOutputs.h); returns the
/// inputs, against which the writers check again.
AnimSegOutput::InputPaths CheckSegmentOutputs(const CommandLine& commandLine, const char* what)
{
  OutputPlan outputs(AnimationInputs(commandLine));
  outputs.Folder("--output", what, commandLine.Get("output"));
  if (commandLine.Has("json"))
  {
    outputs.File("--json", "report", commandLine.Get("json"));
  }
  return outputs.GetInputs();
}

/// Writes the streamed result as DIR/segmentation.vtp (AnimSegStagedFolder.h); returns the
/// seconds taken, throws UsageError when it cannot.
double WriteSegmentationFolder(vtkAlgorithm* segmentation, const std::string& folder,
  const AnimSegOutput::InputPaths& inputs)
{
  const auto start = std::chrono::steady_clock::now();
  AnimSegStagedFolder staged("segmentation");
  std::string error = staged.CheckTarget(folder, inputs);
  if (error.empty())
  {
    error = staged.Create();
  }
  if (error.empty())
  {
    error = staged.Declare({ "segmentation.vtp" });
  }
  if (error.empty())
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputConnection(segmentation->GetOutputPort());
    writer->SetFileName(staged.StagedPath("segmentation.vtp").c_str());
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToLZ4();
    error = writer->Write() == 1
      ? std::string()
      : "cannot write segmentation '" + folder + "': the .vtp writer failed";
  }
  std::string warning;
  if (error.empty())
  {
    error = staged.Commit(warning);
  }
  if (!error.empty())
  {
    throw UsageError(error);
  }
  if (!warning.empty())
  {
    Progress("warning: " + warning);
  }
  return SecondsSince(start);
}

/// `animseg segment --stream`: the poses are read one at a time (vtkAnimSegStreamedSegmentation);
/// the result is the rest pose with its SegmentId, written as DIR/segmentation.vtp.
int RunStreamedSegment(const CommandLine& commandLine)
{
  const animseg::MethodSettings settings = SegmentationSettings(commandLine);
  const animseg::Status streamable =
    animseg::CheckStreamedMethodSettings(settings, SegmentationOptionNames());
  if (!streamable)
  {
    throw UsageError("--stream: " + streamable.Message());
  }
  const AnimSegOutput::InputPaths inputs = CheckSegmentOutputs(commandLine, "segmentation");
  vtkNew<vtkAnimSegStreamedSegmentation> segmentation;
  segmentation->SetSettings(settings);

  // Under mpirun every process reads its share of the poses; process 0 reports and writes.
  const int processes = NumberOfProcesses();
  const bool reporting = ProcessRank() == 0;
  if (!reporting)
  {
    SetQuiet(true);
  }
  vtkSmartPointer<vtkAnimSegSequenceReader> reader = OpenAnimation(commandLine, true);
  vtkNew<PoseProgress> progress;
  progress->Poses = reader->GetNumberOfSelectedFrames();
  segmentation->AddObserver(vtkCommand::ProgressEvent, progress);
  segmentation->SetInputConnection(0, reader->GetOutputPort(0));
  segmentation->SetRestPoseConnection(reader->GetOutputPort(1));
  Progress("streaming " + std::to_string(progress->Poses) + " poses" +
    (processes > 1 ? " over " + std::to_string(processes) + " processes" : std::string()));
  const double segmentSeconds = RunStage(segmentation, "streamed segmentation");
  Progress("  per-pose stages: " + std::to_string(segmentation->GetPoseStageSeconds()) + " s");
  const bool faithful = settings.Method == animseg::SegmentationMethod::Faithful;
  if (!faithful)
  {
    Progress("  statistics and trajectories passes: " +
      std::to_string(segmentation->GetLaterPassesSeconds()) + " s");
  }
  Progress(std::string("  ") + (faithful ? "cleaning: " : "motion merge and refinement: ") +
    std::to_string(segmentation->GetFinalStageSeconds()) + " s");

  if (!reporting)
  {
    return 0;
  }
  const fs::path file = fs::path(commandLine.Get("output")) / "segmentation.vtp";
  const double writeSeconds =
    WriteSegmentationFolder(segmentation, commandLine.Get("output"), inputs);
  std::cout << "segments:        " << segmentation->GetReachedSegments() << "\n";
  std::cout << "over-segments:   " << segmentation->GetNumberOfOverSegments() << "\n";
  if (segmentation->GetUsedH() >= 0.0)
  {
    std::cout << "used h:          " << segmentation->GetUsedH() << "\n";
  }
  Progress("writing " + file.string() + ": " + std::to_string(writeSeconds) + " s");
  const double peakMiB = PeakMemoryMiB();
  std::cout << "poses:           " << segmentation->GetNumberOfPosesDone() << "\n";
  std::cout << "peak memory:     " << std::fixed << std::setprecision(0) << peakMiB << " MiB\n";
  std::cout << "written:         " << file.string() << "\n";
  if (commandLine.Has("json"))
  {
    JsonObject report;
    report.Set("input", commandLine.Positional("INPUT"));
    report.Set("method", commandLine.Get("method"));
    report.Set("streamed", 1);
    report.Set("processes", processes);
    report.Set("poses", segmentation->GetNumberOfPosesDone());
    report.Set("requested_segments", segmentation->GetNumberOfSegments());
    report.Set("reached_segments", segmentation->GetReachedSegments());
    report.Set("over_segments", segmentation->GetNumberOfOverSegments());
    report.Set("used_h", segmentation->GetUsedH());
    report.Set("pose_stage_seconds", segmentation->GetPoseStageSeconds());
    report.Set("later_passes_seconds", segmentation->GetLaterPassesSeconds());
    report.Set("final_stage_seconds", segmentation->GetFinalStageSeconds());
    report.Set("segmentation_seconds", segmentSeconds);
    report.Set("write_seconds", writeSeconds);
    report.Set("peak_memory_mib", peakMiB);
    report.Write(commandLine.Get("json"));
  }
  return 0;
}

int RunSegment(const Arguments& arguments)
{
  CommandLine commandLine("segment",
    "Segments an animation into near-rigid parts and writes DIR/series.pvd with one .vtp per "
    "pose carrying PoseClusterId (per pose) and SegmentId, plus DIR/rest.vtp. With --stream, "
    "reads one pose at a time and writes DIR/segmentation.vtp (the rest pose with SegmentId).");
  AddInputArguments(commandLine);
  commandLine.AddOption("output", "DIR",
    "folder to write (replaced atomically, and only when absent, empty or written by AnimSeg: "
    "its .animseg-manifest lists everything in it; never an input or inside an input folder)");
  commandLine.AddOption("stream", "",
    "read the poses one at a time and drop each after its per-pose stages: the faithful method "
    "keeps 4 bytes per vertex per pose (cluster labels), the default method each pose's points "
    "for its motion merge (12 bytes per vertex per pose for float32 files); automatic under "
    "mpirun");
  AddSegmentationOptions(commandLine);
  commandLine.AddOption("json", "FILE",
    "also write a machine-readable report of counts and times (replacing only a report AnimSeg "
    "wrote)");
  AddCommonOptions(commandLine);
  if (!commandLine.Parse(arguments))
  {
    return 0;
  }
  ApplyCommonOptions(commandLine);
  if (!commandLine.Has("output"))
  {
    throw UsageError("--output DIR is required (see animseg segment --help)");
  }
  if (commandLine.Has("stream") || NumberOfProcesses() > 1)
  {
    return RunStreamedSegment(commandLine);
  }
  vtkNew<vtkAnimSegSegmentation> segmentation;
  segmentation->SetSettings(SegmentationSettings(commandLine));
  CheckSegmentOutputs(commandLine, "series");

  vtkSmartPointer<vtkAnimSegSequenceReader> reader = OpenAnimation(commandLine);
  segmentation->SetInputConnection(0, reader->GetOutputPort(0));
  segmentation->SetRestPoseConnection(reader->GetOutputPort(1));
  const double segmentSeconds = RunStage(segmentation, "segmentation");
  for (int i = 0; i < segmentation->GetNumberOfStages(); ++i)
  {
    Progress("  " + std::string(segmentation->GetStageName(i)) + ": " +
      std::to_string(segmentation->GetStageSeconds(i)) + " s");
  }

  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetInputConnection(0, segmentation->GetOutputPort());
  writer->SetInputConnection(1, reader->GetOutputPort(1));
  writer->SetFileName(commandLine.Get("output").c_str());
  const double writeSeconds = RunStage(writer, "writing");

  std::cout << "segments:        " << segmentation->GetReachedSegments() << "\n";
  if (segmentation->GetNumberOfOverSegments() >= 0)
  {
    std::cout << "over-segments:   " << segmentation->GetNumberOfOverSegments() << "\n";
  }
  if (segmentation->GetUsedH() >= 0.0)
  {
    std::cout << "used h:          " << segmentation->GetUsedH() << "\n";
  }
  std::cout << "written:         " << commandLine.Get("output") << "\n";

  if (commandLine.Has("json"))
  {
    JsonObject report;
    report.Set("input", commandLine.Positional("INPUT"));
    report.Set("method", commandLine.Get("method"));
    report.Set("clusters", segmentation->GetUsedNumberOfClusters());
    report.Set("requested_segments", segmentation->GetNumberOfSegments());
    report.Set("reached_segments", segmentation->GetReachedSegments());
    report.Set("over_segments", segmentation->GetNumberOfOverSegments());
    report.Set("used_h", segmentation->GetUsedH());
    report.Set("stage_seconds", StageTimes(segmentation));
    report.Set("segmentation_seconds", segmentSeconds);
    report.Set("write_seconds", writeSeconds);
    report.Write(commandLine.Get("json"));
  }
  return 0;
}
} // namespace animseg_cli
