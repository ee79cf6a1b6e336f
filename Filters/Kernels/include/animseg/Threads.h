#ifndef animseg_Threads_h
#define animseg_Threads_h

namespace animseg
{
/// The library-wide default number of threads used by every kernel that is given a thread
/// count of 0. 0 (the initial value) means "all hardware threads" (omp_get_max_threads()).
void SetNumberOfThreads(int numberOfThreads);
int GetNumberOfThreads();

/// The most threads a kernel runs: larger counts are clamped to it (a runtime asked for
/// thousands of threads fails to create them).
constexpr int MaximumThreadCount = 256;

/// The thread count a kernel should use: `requested` when positive, else the global default,
/// else all hardware threads; at most MaximumThreadCount. Always >= 1.
int ResolveThreadCount(int requested);
} // namespace animseg

#endif
