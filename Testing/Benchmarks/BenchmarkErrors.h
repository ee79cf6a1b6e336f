/**
 * Failures of the benchmark program are exceptions (std::runtime_error): a kernel's status and a
 * writer's one-line error become one, so that a measurement reads as a sequence of calls.
 */
#ifndef AnimSegBenchmark_BenchmarkErrors_h
#define AnimSegBenchmark_BenchmarkErrors_h

#include "animseg/Status.h"

#include <stdexcept>
#include <string>

namespace animseg_benchmark
{
/// Throws "`what`: the status's message" when `status` is an error.
inline void Check(const animseg::Status& status, const std::string& what)
{
  if (!status.IsOk())
  {
    throw std::runtime_error(what + ": " + status.Message());
  }
}

/// Throws the one-line `error` of a writer step, if any ("" is success).
inline void ThrowIfError(const std::string& error)
{
  if (!error.empty())
  {
    throw std::runtime_error(error);
  }
}
} // namespace animseg_benchmark

#endif
