#include "animseg/Threads.h"

#include <algorithm>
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
  const int global = GlobalNumberOfThreads;
  const int hardware = omp_get_max_threads();
  const int chosen = requested > 0 ? requested : global > 0 ? global : hardware;
  return std::max(1, std::min(chosen, MaximumThreadCount));
}
} // namespace animseg
