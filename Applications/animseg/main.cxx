// animseg: the command-line front end of the AnimSeg filters.
#include "CliInterrupts.h"
#include "CliModules.h"
#include "CliParallel.h"
#include "CliSupport.h"
#include "CommandLine.h"
#include "Commands.h"

#include <functional>
#include <iostream>
#include <map>

namespace
{
struct Subcommand
{
  std::function<int(const animseg_cli::Arguments&)> Run;
  const char* Summary;
};

/// A command of the module AnimSegCliRendering, by its C entry point (CliRenderingModule.cxx).
std::function<int(const animseg_cli::Arguments&)> RenderingCommand(const char* entry)
{
  return [entry](const animseg_cli::Arguments& arguments) {
    using Entry = int (*)(const animseg_cli::Arguments*);
    return reinterpret_cast<Entry>(animseg_cli::CliModuleSymbol("AnimSegCliRendering", entry))(
      &arguments);
  };
}

const std::map<std::string, Subcommand>& Subcommands()
{
  static const std::map<std::string, Subcommand> commands = {
    { "benchmark", { animseg_cli::RunBenchmark, "per-stage times and quality against the baselines" } },
    { "demo", { animseg_cli::RunDemo, "segment the built-in synthetic animation end to end" } },
    { "evaluate", { animseg_cli::RunEvaluate, "skinning error (E_RMS) of a segmentation" } },
    { "info", { animseg_cli::RunInfo, "describe and validate an animation" } },
    { "render", { RenderingCommand("AnimSegCliRunRender"), "contact sheet of poses or resolutions, as PNG" } },
    { "rig", { animseg_cli::RunRig, "segment, fit a skinning rig and write it as .glb" } },
    { "segment", { animseg_cli::RunSegment, "segment an animation and write the series" } },
    { "synth", { animseg_cli::RunSynth, "write a large synthetic animation, one pose at a time" } },
    { "view", { RenderingCommand("AnimSegCliRunView"), "interactive viewer with pose and resolution sliders" } },
  };
  return commands;
}

void PrintUsage(std::ostream& out)
{
  out << "usage: animseg <command> [arguments] [options]\n\n"
         "Segments mesh animations into near-rigid parts at any resolution.\n\ncommands:\n";
  for (const auto& entry : Subcommands())
  {
    out << "  " << entry.first << std::string(11 - entry.first.size(), ' ') << entry.second.Summary
        << "\n";
  }
  out << "\n'animseg <command> --help' describes a command's arguments and options.\n"
         "\nOutputs: every output is checked before any work and written atomically. A folder is "
         "replaced\nonly when absent, empty or written by AnimSeg (its .animseg-manifest lists "
         "everything in it),\na single file only when AnimSeg wrote it, and no output may be, "
         "lie inside or contain an input.\nExit codes: 0 done, 2 bad usage, input or output, 1 "
         "internal error; Ctrl-C (130) or SIGTERM\n(143) removes the unfinished output.\n";
}
} // namespace

int main(int argc, char* argv[])
{
  animseg_cli::HandleInterrupts(); // before any thread starts (MPI, OpenMP, VTK)
  const animseg_cli::ParallelSession parallel(&argc, &argv);
  if (argc < 2)
  {
    PrintUsage(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help")
  {
    PrintUsage(std::cout);
    return 0;
  }
  auto found = Subcommands().find(name);
  if (found == Subcommands().end())
  {
    std::cerr << "animseg: unknown command '" << name << "' (see animseg --help)\n";
    return 2;
  }
  const animseg_cli::Arguments arguments(argv + 2, argv + argc);
  try
  {
    if (animseg_cli::NumberOfProcesses() > 1 && name != "segment")
    {
      throw animseg_cli::UsageError("only 'segment' runs on several processes (mpirun); run '" +
        name + "' in one process");
    }
    return found->second.Run(arguments);
  }
  catch (const animseg_cli::UsageError& error)
  {
    std::cerr << "animseg: " << error.what() << "\n";
    return 2;
  }
  catch (const std::exception& error)
  {
    std::cerr << "animseg: internal error: " << error.what() << "\n";
    return 1;
  }
}
