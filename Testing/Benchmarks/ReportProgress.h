/**
 * The progress lines of the report, with an estimate of the time left: "horse-gallop, k-means
 * at 18 segments (12/96, about 3 min left)".
 *
 * The report's steps are planned before the work starts, in the order they run, each with a
 * kind (the stage times, one method of the quality table, ...), a segment count (0 when it has
 * none) and a weight (the size of its work: its animation's vertices times frames). A step that
 * has not finished is estimated at the seconds per weight of the finished steps of its kind, as
 * a straight line in the segment count once they have two counts (k-means takes twice as long at
 * twice the count, ours about as long), or of all finished steps while its kind has none. The
 * first step has no estimate.
 */
#ifndef AnimSegBenchmark_ReportProgress_h
#define AnimSegBenchmark_ReportProgress_h

#include "BenchmarkClock.h"

#include <functional>
#include <string>
#include <vector>

namespace animseg_benchmark
{
class ReportProgress
{
public:
  /// `log` prints a line (may be empty: nothing is printed).
  explicit ReportProgress(std::function<void(const std::string&)> log);

  /// Plans the next step: one of kind `kind` of `animation` at `count` segments (0: none), of
  /// weight `weight`.
  void Plan(const std::string& animation, const std::string& kind, int count, double weight);
  /// Removes the steps of `animation` that have not started (it is skipped).
  void Drop(const std::string& animation);

  /// Starts the next planned step of `animation`, `kind` and `count` (the one before it has
  /// finished) and prints "`animation`, `what` (i/n, about ... left)".
  void Step(const std::string& animation, const std::string& kind, int count,
    const std::string& what);
  /// Prints `text` as it is.
  void Log(const std::string& text) const;

  /// "about 3 min left", "about 40 s left" or "a few seconds left".
  static std::string DescribeTimeLeft(double seconds);

private:
  struct PlannedStep
  {
    std::string Animation;
    std::string Kind;
    int Count = 0;
    double Weight = 0.0;
    bool Started = false;
    double Seconds = -1.0; ///< once finished
  };
  /// Finishes the running step, if any.
  void FinishStep();
  /// The seconds per weight of a step of `kind` at `count` segments, from the finished steps
  /// (see the class description); 0 when nothing has finished.
  double SecondsPerWeight(const std::string& kind, int count) const;
  /// The estimate of the steps that have not finished.
  double SecondsLeft() const;

  std::function<void(const std::string&)> Output;
  std::vector<PlannedStep> Steps;
  size_t Running = NotRunning; ///< the index of the running step
  static constexpr size_t NotRunning = static_cast<size_t>(-1);
  Clock StepClock;
};
} // namespace animseg_benchmark

#endif
