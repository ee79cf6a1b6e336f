#include "BenchmarkClock.h"

#include <time.h>

namespace animseg_benchmark
{
double ProcessCpuMs()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1000.0 + t.tv_nsec / 1.0e6;
}

void Clock::Reset()
{
  this->Start = std::chrono::steady_clock::now();
  this->CpuStart = ProcessCpuMs();
}

double Clock::Ms() const
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - this->Start)
    .count();
}

double Clock::CpuMs() const
{
  return ProcessCpuMs() - this->CpuStart;
}
} // namespace animseg_benchmark
