#include "ReportProgress.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace animseg_benchmark
{
ReportProgress::ReportProgress(std::function<void(const std::string&)> log)
  : Output(std::move(log))
{
}

void ReportProgress::Plan(
  const std::string& animation, const std::string& kind, int count, double weight)
{
  this->FinishStep();
  this->Steps.push_back(PlannedStep{ animation, kind, count, weight, false, -1.0 });
}

void ReportProgress::Drop(const std::string& animation)
{
  this->FinishStep();
  this->Steps.erase(std::remove_if(this->Steps.begin(), this->Steps.end(),
                      [&](const PlannedStep& step) {
                        return step.Animation == animation && !step.Started;
                      }),
    this->Steps.end());
}

void ReportProgress::Step(const std::string& animation, const std::string& kind, int count,
  const std::string& what)
{
  this->FinishStep();
  auto next = std::find_if(this->Steps.begin(), this->Steps.end(), [&](const PlannedStep& step) {
    return !step.Started && step.Animation == animation && step.Kind == kind &&
      step.Count == count;
  });
  if (next == this->Steps.end()) // not planned: counted from now on
  {
    this->Steps.push_back(PlannedStep{ animation, kind, count, 0.0, false, -1.0 });
    next = this->Steps.end() - 1;
  }
  const int index = static_cast<int>(std::count_if(this->Steps.begin(), this->Steps.end(),
                      [](const PlannedStep& step) { return step.Started; })) + 1;
  std::string counter = std::to_string(index) + "/" + std::to_string(this->Steps.size());
  if (index > 1)
  {
    counter += ", " + DescribeTimeLeft(this->SecondsLeft());
  }
  next->Started = true;
  this->Running = static_cast<size_t>(next - this->Steps.begin());
  this->StepClock.Reset();
  this->Log(animation + ", " + what + " (" + counter + ")");
}

void ReportProgress::Log(const std::string& text) const
{
  if (this->Output)
  {
    this->Output(text);
  }
}

std::string ReportProgress::DescribeTimeLeft(double seconds)
{
  if (seconds >= 90.0)
  {
    return "about " + std::to_string(static_cast<int>(std::lround(seconds / 60.0))) + " min left";
  }
  if (seconds >= 10.0)
  {
    return "about " + std::to_string(10 * static_cast<int>(std::lround(seconds / 10.0))) +
      " s left";
  }
  return "a few seconds left";
}

void ReportProgress::FinishStep()
{
  if (this->Running != NotRunning)
  {
    this->Steps[this->Running].Seconds = this->StepClock.Ms() / 1000.0;
    this->Running = NotRunning;
  }
}

double ReportProgress::SecondsPerWeight(const std::string& kind, int count) const
{
  // Least squares of seconds per weight against the count over the finished steps of `kind`.
  double n = 0.0, x = 0.0, y = 0.0, xx = 0.0, xy = 0.0, allSeconds = 0.0, allWeight = 0.0;
  for (const PlannedStep& step : this->Steps)
  {
    if (step.Seconds < 0.0 || step.Weight <= 0.0)
    {
      continue;
    }
    allSeconds += step.Seconds;
    allWeight += step.Weight;
    if (step.Kind == kind)
    {
      const double rate = step.Seconds / step.Weight;
      n += 1.0;
      x += step.Count;
      y += rate;
      xx += double(step.Count) * step.Count;
      xy += step.Count * rate;
    }
  }
  if (n == 0.0)
  {
    return allWeight > 0.0 ? allSeconds / allWeight : 0.0;
  }
  const double spread = n * xx - x * x; // 0 while every finished step has the same count
  const double slope = spread > 0.0 ? std::max(0.0, (n * xy - x * y) / spread) : 0.0;
  return std::max(0.0, (y - slope * x) / n + slope * count);
}

double ReportProgress::SecondsLeft() const
{
  double left = 0.0;
  for (const PlannedStep& step : this->Steps)
  {
    if (step.Seconds < 0.0)
    {
      left += this->SecondsPerWeight(step.Kind, step.Count) * step.Weight;
    }
  }
  return left;
}
} // namespace animseg_benchmark
