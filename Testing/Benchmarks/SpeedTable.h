/**
 * The speed table of AnimSegBenchmark: one line per measured figure (stage, configuration,
 * value, unit, the process CPU time of the same figure, the issue's target where there is one
 * and whether this run met it), printed as it is measured, and the same records as JSON.
 *
 * The CPU column: a figure timed with Timed(clock) gets the process CPU time of all threads
 * over the same interval (for a rate, poses per CPU second), which on a machine shared with
 * other jobs is the better estimate of the work (for one thread, of the unloaded time).
 */
#ifndef AnimSegBenchmark_SpeedTable_h
#define AnimSegBenchmark_SpeedTable_h

#include "BenchmarkAnimation.h"
#include "BenchmarkClock.h"

#include <limits>
#include <string>
#include <vector>

namespace animseg_benchmark
{
const double NoTarget = std::numeric_limits<double>::quiet_NaN();

/// The issues' targets are set on the elephant gallop (the paper's Table 1 animation): a target
/// of another animation is NoTarget.
class SpeedTargets
{
public:
  explicit SpeedTargets(const std::string& animation)
    : Elephant(animation == "elephant-gallop")
  {
  }
  double operator()(double value) const { return this->Elephant ? value : NoTarget; }

private:
  bool Elephant;
};

/// The median of `values` (not empty).
double Median(std::vector<double> values);

class SpeedTable
{
public:
  /// Prints the heading of `animation`'s table; the next figures are the animation's.
  void BeginAnimation(const BenchmarkAnimation& animation);

  /// The wall-clock ms of `clock` now; the next Add() reports the clock's CPU time with it.
  double Timed(const Clock& clock);

  /// Adds and prints one figure. `target` (NoTarget: none) is a maximum, or a minimum when
  /// `atLeast`; `issue` says where it comes from.
  void Add(const std::string& stage, const std::string& config, double value,
    const std::string& unit, double target = NoTarget, bool atLeast = false,
    const std::string& issue = std::string());

  /// Writes every record as JSON at `path`; throws std::runtime_error when it cannot.
  void WriteJson(const std::string& path) const;

private:
  struct Record
  {
    std::string Animation;
    std::string Stage;
    std::string Config;
    double Value = 0.0;
    std::string Unit;
    double Target = NoTarget; ///< the issue's target (NaN: none)
    bool AtLeast = false;     ///< the target is a minimum (poses/s) instead of a maximum
    std::string Issue;        ///< where the target comes from
    double Cpu = NoTarget;    ///< process CPU time of the figure, same unit (NaN: not measured)
    bool Met() const
    {
      return this->AtLeast ? this->Value >= this->Target : this->Value <= this->Target;
    }
  };
  static void Print(const Record& r);

  std::string Animation;
  std::vector<Record> Records;
  double CpuRatio = NoTarget; ///< CPU time / wall time of the last Timed() clock
};
} // namespace animseg_benchmark

#endif
