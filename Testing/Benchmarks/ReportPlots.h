/**
 * The report's PNG plots, drawn with VTK's charts off-screen: per animation the scale-free
 * E_RMS of every method against the reached count (erms-NAME.png) and the Table 1 stage times
 * (stage-times-NAME.png), and the Default method's stage times at 18 segments of every animation
 * (default-stage-times.png). Debian's VTK renders only through X: run under `xvfb-run -a`.
 */
#ifndef AnimSegBenchmark_ReportPlots_h
#define AnimSegBenchmark_ReportPlots_h

#include "AnimationReport.h"

#include <functional>
#include <string>
#include <vector>

namespace animseg_benchmark
{
/// Whether there is an X display to draw on.
bool HaveDisplay();

/// Where a plot file is written: `output(name)` lists `name` in the report's folder and returns
/// the path to write it at.
using PlotOutput = std::function<std::string(const std::string&)>;

/// Writes the plots of `animations`; throws std::runtime_error when one cannot be written.
/// @return the file names written, in order.
std::vector<std::string> WritePlots(
  const std::vector<AnimationReport>& animations, const PlotOutput& output);
} // namespace animseg_benchmark

#endif
