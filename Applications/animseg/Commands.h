/**
 * The animseg subcommands. Each takes the arguments after its name and returns the exit code
 * (0 success); usage errors and bad input are thrown as UsageError (exit code 2).
 */
#ifndef animseg_Commands_h
#define animseg_Commands_h

#include <string>
#include <vector>

class vtkAnimSegSegmentation;

namespace animseg_cli
{
using Arguments = std::vector<std::string>;

int RunInfo(const Arguments& arguments);
int RunSegment(const Arguments& arguments);
int RunDemo(const Arguments& arguments);
int RunEvaluate(const Arguments& arguments);
/// Runs the benchmark program AnimSegBenchmark in its report mode (CommandBenchmark.cxx).
int RunBenchmark(const Arguments& arguments);
// These two are in the module AnimSegCliRendering (CliRenderingModule.cxx, CliModules.h).
int RunRender(const Arguments& arguments);
int RunView(const Arguments& arguments);
int RunRig(const Arguments& arguments);
int RunSynth(const Arguments& arguments);

class JsonObject;
/// The per-stage seconds of a run of the composite segmentation, for JSON reports.
JsonObject StageTimes(vtkAnimSegSegmentation* segmentation);
} // namespace animseg_cli

#endif
