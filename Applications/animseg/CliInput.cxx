#include "CliInput.h"

#include "CliSupport.h"

#include "vtkAnimSegSequenceReader.h"

namespace animseg_cli
{
void AddInputArguments(CommandLine& commandLine)
{
  commandLine.AddPositional("INPUT",
    "a folder of frames (.obj .ply .stl .vtp .vtk, natural numeric order) or a .pvd file; a "
    "rest.<ext> file beside the frames is the rest pose, not a frame");
  commandLine.AddOption("rest", "FILE", "rest pose file (instead of rest.<ext> or the first frame)");
  commandLine.AddOption(
    "first-frame-rest", "", "use the first frame as the rest pose even where a rest file exists");
}

vtkSmartPointer<vtkAnimSegSequenceReader> OpenAnimation(const CommandLine& commandLine, bool stream)
{
  auto reader = vtkSmartPointer<vtkAnimSegSequenceReader>::New();
  reader->SetFileName(commandLine.Positional("INPUT").c_str());
  if (commandLine.Has("rest"))
  {
    if (commandLine.Has("first-frame-rest"))
    {
      throw UsageError("--rest and --first-frame-rest exclude each other");
    }
    reader->SetRestPoseFileName(commandLine.Get("rest").c_str());
  }
  reader->SetUseFirstFrameAsRest(commandLine.Has("first-frame-rest"));
  reader->SetStreamPoses(stream);
  RunStage(reader, stream ? "reading first pose" : "reading");
  Progress(std::string("rest pose: ") + reader->GetRestPoseSource());
  return reader;
}
} // namespace animseg_cli
