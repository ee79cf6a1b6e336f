/**
 * The interactive viewer in the speed table (off-screen, the window size of `animseg view`):
 * what one change of the resolution slider or of the pose costs, pipeline update, colouring and
 * render included, for the Faithful method (re-cleaning) and the Default one (a merge-tree cut
 * while dragging, the refinement on release). Needs an X display (run under xvfb-run); skipped
 * with a message without one.
 */
#ifndef AnimSegBenchmark_SpeedViewer_h
#define AnimSegBenchmark_SpeedViewer_h

#include "BenchmarkAnimation.h"
#include "SpeedTable.h"

namespace animseg_benchmark
{
void MeasureViewer(const BenchmarkAnimation& animation, SpeedTable& table);
} // namespace animseg_benchmark

#endif
