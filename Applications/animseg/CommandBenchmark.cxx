// animseg benchmark: the benchmark report, written by the benchmark program AnimSegBenchmark
// (Testing/Benchmarks), which lies beside animseg in the build tree and when installed. This
// process becomes that program (exec) in its report mode, with the arguments as given: the
// program checks them, prints the help and writes the report.
#include "CliInterrupts.h"
#include "CliProcess.h"
#include "Commands.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace animseg_cli
{
namespace
{
const char* const BenchmarkProgramName = "AnimSegBenchmark";

/// Replaces this process with `program`, run on `words` (words[0] is its name); returns only
/// when it cannot be started.
void ReplaceProcessWith(const std::string& program, const std::vector<std::string>& words)
{
  std::vector<char*> argv;
  for (const std::string& word : words)
  {
    argv.push_back(const_cast<char*>(word.c_str()));
  }
  argv.push_back(nullptr);
  UnblockInterrupts(); // the program handles them itself
  ::execv(program.c_str(), argv.data());
}
} // namespace

int RunBenchmark(const Arguments& arguments)
{
  const std::string program = ExecutableFolder() + "/" + BenchmarkProgramName;
  if (::access(program.c_str(), X_OK) != 0)
  {
    throw std::runtime_error("the benchmark program " + program +
      " is missing: `animseg benchmark` runs it from animseg's folder (build the target " +
      BenchmarkProgramName + ", or install AnimSeg, which installs it beside animseg)");
  }
  std::vector<std::string> words = { program, "report" };
  words.insert(words.end(), arguments.begin(), arguments.end());
  ReplaceProcessWith(program, words);
  throw std::runtime_error("cannot run the benchmark program " + program + ": " +
    std::strerror(errno));
}
} // namespace animseg_cli
