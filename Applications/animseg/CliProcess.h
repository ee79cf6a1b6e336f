/**
 * Facts about this process and its machine for the reports of the command line (and of
 * Testing/Benchmarks/AnimSegBenchmark.cxx, which compiles CliProcess.cxx into itself).
 */
#ifndef animseg_CliProcess_h
#define animseg_CliProcess_h

#include <string>

namespace animseg_cli
{
/// The first three fields of /proc/loadavg ("" when unknown): how busy the machine was.
std::string LoadAverage();

/// Peak resident memory of this process in MiB (VmHWM of /proc/self/status; -1 when unknown).
double PeakMemoryMiB();
} // namespace animseg_cli

#endif
