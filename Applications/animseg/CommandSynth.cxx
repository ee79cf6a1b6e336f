// animseg synth: a large synthetic animation written to disk one pose at a time.
#include "CliOutputs.h"
#include "CliSupport.h"
#include "Commands.h"

#include "vtkAnimSegSeriesWriter.h"
#include "vtkAnimSegSyntheticAnimationSource.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include "animseg/SyntheticAnimation.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace animseg_cli
{
namespace
{
/// Prints "pose i/K, elapsed" on stderr each time the source has made a pose, at most every two
/// seconds (so that short runs print nothing), and for the last pose of a run that printed.
class PoseProgress : public vtkCommand
{
public:
  static PoseProgress* New() { return new PoseProgress; }
  void Execute(vtkObject* caller, unsigned long, void*) override
  {
    auto* source = vtkAnimSegSyntheticAnimationSource::SafeDownCast(caller);
    vtkDataObject* frames = source ? source->GetOutputDataObject(0) : nullptr;
    if (!frames || !frames->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
    {
      return;
    }
    // The synthetic frames' times are their indices.
    const int pose = static_cast<int>(frames->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()));
    const int poses = source->GetNumberOfPoses();
    const double elapsed = SecondsSince(this->Start);
    const bool lastPose = pose + 1 == poses;
    if (elapsed - this->Printed < 2.0 && !(lastPose && this->Printed > 0.0))
    {
      return;
    }
    this->Printed = elapsed;
    std::ostringstream line;
    line << "pose " << pose + 1 << "/" << poses << ", " << std::fixed << std::setprecision(1)
         << elapsed << " s";
    if (!lastPose)
    {
      line << " (about " << elapsed / (pose + 1) * (poses - pose - 1) << " s to go)";
    }
    Progress(line.str());
  }
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
  double Printed = 0.0;
};

/// Number of files under `folder` and their total size in bytes.
std::pair<int, std::uintmax_t> FolderContents(const std::string& folder)
{
  std::pair<int, std::uintmax_t> contents(0, 0);
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder))
  {
    if (entry.is_regular_file())
    {
      ++contents.first;
      contents.second += entry.file_size();
    }
  }
  return contents;
}

std::string ReadableSize(std::uintmax_t bytes)
{
  const char* units[] = { "B", "kB", "MB", "GB", "TB" };
  double value = static_cast<double>(bytes);
  int unit = 0;
  while (value >= 1000.0 && unit < 4)
  {
    value /= 1000.0;
    ++unit;
  }
  std::ostringstream text;
  text << std::fixed << std::setprecision(unit == 0 ? 0 : 2) << value << " " << units[unit];
  return text.str();
}
} // namespace

int RunSynth(const Arguments& arguments)
{
  const auto start = std::chrono::steady_clock::now();
  CommandLine commandLine("synth",
    "Generates a synthetic articulated animation (limbs bending at their joints, the true part "
    "of every vertex in the TruePartId array) of about N vertices and K poses and writes it as "
    "DIR/series.pvd with one .vtp per pose. Poses are made and written one at a time, so memory "
    "stays proportional to N whatever K. The frames hold float32 points (rounded from the "
    "generated doubles) and point data, no cells: DIR/rest.vtp, the rest pose, holds the "
    "triangles.");
  commandLine.AddOption("vertices", "N",
    "target vertex count: the resolution whose mesh is nearest is used (the counts are printed)");
  commandLine.AddOption("poses", "K", "number of poses, 1..100000");
  commandLine.AddOption("output", "DIR",
    "folder to write (replaced atomically, and only when absent, empty or written by AnimSeg: "
    "its .animseg-manifest lists everything in it)");
  commandLine.AddOption("parts", "P", "rigid parts: 6..24 for the quadruped, 2..64 for the chain", "10");
  commandLine.AddOption("shape", "quadruped|chain", "the character", "quadruped");
  commandLine.AddOption("noise", "A", "per-vertex noise, relative to the limb radius, in [0, 1]", "0");
  commandLine.AddOption("seed", "S", "seed of the motion and the noise, 0 or more", "1");
  commandLine.AddOption("compressor", "none|lz4|zlib", "compression of the .vtp files", "lz4");
  AddCommonOptions(commandLine);
  if (!commandLine.Parse(arguments))
  {
    return 0;
  }
  ApplyCommonOptions(commandLine);
  for (const char* required : { "vertices", "poses", "output" })
  {
    if (!commandLine.Has(required))
    {
      throw UsageError("--vertices N, --poses K and --output DIR are required (see animseg synth "
                       "--help)");
    }
  }
  const int seed = commandLine.GetInt("seed");
  if (seed < 0)
  {
    throw UsageError("--seed must be 0 or more, got " + commandLine.Get("seed"));
  }
  animseg::SyntheticAnimationParameters parameters;
  parameters.Shape = commandLine.GetChoice("shape", { { "quadruped", 0 }, { "chain", 1 } }) == 0
    ? animseg::SyntheticShape::Quadruped
    : animseg::SyntheticShape::Chain;
  parameters.NumberOfParts = commandLine.GetInt("parts");
  parameters.NumberOfPoses = commandLine.GetInt("poses");
  parameters.NoiseAmplitude = commandLine.GetDouble("noise");
  parameters.Seed = static_cast<std::uint32_t>(seed);
  const int compressor = commandLine.GetChoice("compressor",
    { { "none", vtkAnimSegSeriesWriter::NONE }, { "lz4", vtkAnimSegSeriesWriter::LZ4 },
      { "zlib", vtkAnimSegSeriesWriter::ZLIB } });
  // Validates every parameter (the source would clamp them silently).
  const animseg::Status chosen = animseg::SyntheticResolutionForVertexCount(
    parameters, commandLine.GetInt("vertices"), parameters.Resolution);
  if (!chosen)
  {
    throw UsageError(chosen.Message());
  }

  OutputPlan(AnimSegOutput::InputPaths()).Folder("--output", "series", commandLine.Get("output"));

  vtkNew<vtkAnimSegSyntheticAnimationSource> source;
  source->SetShape(parameters.Shape == animseg::SyntheticShape::Chain
      ? vtkAnimSegSyntheticAnimationSource::CHAIN
      : vtkAnimSegSyntheticAnimationSource::QUADRUPED);
  source->SetNumberOfParts(parameters.NumberOfParts);
  source->SetNumberOfPoses(parameters.NumberOfPoses);
  source->SetResolution(parameters.Resolution);
  source->SetNoiseAmplitude(parameters.NoiseAmplitude);
  source->SetSeed(parameters.Seed);
  source->StreamPosesOn();
  RunStage(source, "rig and rest pose", 1);
  vtkPolyData* rest = source->GetRestPoseOutput();
  std::cout << "vertices:    " << rest->GetNumberOfPoints() << "\n"
            << "triangles:   " << rest->GetNumberOfPolys() << "\n"
            << "resolution:  " << parameters.Resolution << "\n"
            << "poses:       " << parameters.NumberOfPoses << "\n"
            << std::flush;

  vtkNew<vtkAnimSegSeriesWriter> writer;
  writer->SetInputConnection(0, source->GetOutputPort(0));
  writer->SetRestPoseConnection(source->GetRestPoseOutputPort());
  writer->SetFileName(commandLine.Get("output").c_str());
  writer->WriteFrameCellsOff();
  writer->SetPointPrecisionToFloat();
  writer->SetCompressor(compressor);
  vtkNew<PoseProgress> progress;
  source->AddObserver(vtkCommand::EndEvent, progress);
  RunStage(writer, "writing");

  const auto [files, bytes] = FolderContents(commandLine.Get("output"));
  std::cout << "written:     " << writer->GetWrittenCollectionFileName() << ", " << files
            << " files, " << ReadableSize(bytes) << " in " << std::fixed << std::setprecision(1)
            << SecondsSince(start) << " s\n";
  return 0;
}
} // namespace animseg_cli
