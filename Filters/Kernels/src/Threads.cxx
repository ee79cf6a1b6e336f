#include "animseg/Threads.h"

#include <atomic>

#include <omp.h>

namespace animseg
{
namespace
{
std::atomic<int> GlobalNumberOfThreads{ 0 };
}

void SetNumberOfThreads(int numberOfThreads)
{
  GlobalNumberOfThreads = numberOfThreads > 0 ? numberOfThreads : 0;
}

int GetNumberOfThreads()
{
  return GlobalNumberOfThreads;
}

int ResolveThreadCount(int requested)
{
  if (requested > 0)
  {
    return requested;
  }
  const int global = GlobalNumberOfThreads;
  if (global > 0)
  {
    return global;
  }
  const int hardware = omp_get_max_threads();
  return hardware > 0 ? hardware : 1;
}
} // namespace animseg
