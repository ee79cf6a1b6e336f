/**
 * Facts about this process and its machine: where its executable is, and what the reports of
 * the command line and of the benchmark program (Testing/Benchmarks) say about the machine.
 */
#ifndef animseg_CliProcess_h
#define animseg_CliProcess_h

#include <string>

namespace animseg_cli
{
/// The first three fields of /proc/loadavg ("" when unknown): how busy the machine was.
std::string LoadAverage();

/// The folder of this process's executable (/proc/self/exe). Throws std::runtime_error when it
/// cannot be known.
std::string ExecutableFolder();

/// Peak resident memory of this process in MiB (VmHWM of /proc/self/status; -1 when unknown).
double PeakMemoryMiB();
} // namespace animseg_cli

#endif
