/**
 * The clocks of the benchmark program: wall-clock time (std::chrono::steady_clock) and the
 * process CPU time of all threads, which on a machine shared with other jobs is the better
 * estimate of the work done.
 */
#ifndef AnimSegBenchmark_BenchmarkClock_h
#define AnimSegBenchmark_BenchmarkClock_h

#include <algorithm>
#include <chrono>
#include <limits>

namespace animseg_benchmark
{
/// Process CPU time (all threads) in ms since an arbitrary start.
double ProcessCpuMs();

/// Wall and process CPU time since construction or the last Reset().
class Clock
{
public:
  Clock() { this->Reset(); }
  void Reset();
  /// Wall-clock ms since Reset.
  double Ms() const;
  /// Process CPU ms (all threads) since Reset.
  double CpuMs() const;

private:
  std::chrono::steady_clock::time_point Start;
  double CpuStart = 0.0;
};

/// The best (smallest) wall time in ms of `repeats` runs of `run` (short stages are repeated so
/// that one preemption by another job does not decide the figure).
template <class Run>
double BestOf(int repeats, Run run)
{
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < repeats; ++r)
  {
    Clock clock;
    run();
    best = std::min(best, clock.Ms());
  }
  return best;
}
} // namespace animseg_benchmark

#endif
