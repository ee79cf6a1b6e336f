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

void ReportProgress::Plan(const std::string& animation, const std::string& kind, double weight)
{
  this->FinishStep();
  this->Steps.push_back(PlannedStep{ animation, kind, weight, false, -1.0 });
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

void ReportProgress::Step(const std::string& animation, const std::string& kind,
  const std::string& what)
{
  this->FinishStep();
  auto next = std::find_if(this->Steps.begin(), this->Steps.end(), [&](const PlannedStep& step) {
    return !step.Started && step.Animation == animation && step.Kind == kind;
  });
  if (next == this->Steps.end()) // not planned: counted from now on
  {
    this->Steps.push_back(PlannedStep{ animation, kind, 0.0, false, -1.0 });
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

double ReportProgress::SecondsPerWeight(const std::string& kind) const
{
  double seconds = 0.0, weight = 0.0, allSeconds = 0.0, allWeight = 0.0;
  for (const PlannedStep& step : this->Steps)
  {
    if (step.Seconds >= 0.0)
    {
      allSeconds += step.Seconds;
      allWeight += step.Weight;
      if (step.Kind == kind)
      {
        seconds += step.Seconds;
        weight += step.Weight;
      }
    }
  }
  if (weight > 0.0)
  {
    return seconds / weight;
  }
  return allWeight > 0.0 ? allSeconds / allWeight : -1.0;
}

double ReportProgress::SecondsLeft() const
{
  double left = 0.0;
  for (const PlannedStep& step : this->Steps)
  {
    if (step.Seconds < 0.0)
    {
      left += std::max(0.0, this->SecondsPerWeight(step.Kind)) * step.Weight;
    }
  }
  return left;
}
} // namespace animseg_benchmark
