#include "AnimSegStagedNames.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <sstream>
#include <string>

#include <signal.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace AnimSegOutput
{
namespace
{
/// kill(pid, 0) fails with ESRCH only when no such process exists (EPERM: it exists).
bool ProcessIsRunning(long pid)
{
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH);
}

/// The process id in `name` when it is ".NAME.tmp-PID-..." or ".NAME.old-PID-..." for the
/// target named `target`, else -1.
long StagedNameProcess(const std::string& name, const std::string& target)
{
  for (const char* tag : { ".tmp-", ".old-" })
  {
    const std::string prefix = "." + target + tag;
    if (name.compare(0, prefix.size(), prefix) != 0)
    {
      continue;
    }
    const char* digits = name.c_str() + prefix.size();
    char* end = nullptr;
    const long pid = std::strtol(digits, &end, 10);
    if (end != digits && *end == '-')
    {
      return pid;
    }
  }
  return -1;
}
} // namespace

fs::path StagedSibling(const fs::path& target, const char* tag)
{
  static std::atomic<unsigned long> counter(0);
  const auto stamp = static_cast<unsigned long long>(
    std::chrono::steady_clock::now().time_since_epoch().count());
  for (int attempt = 0;; ++attempt)
  {
    std::ostringstream name;
    name << "." << target.filename().string() << "." << tag << "-" << ::getpid() << "-"
         << std::hex << stamp << "-" << counter++;
    fs::path candidate = target.parent_path() / name.str();
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(candidate, ec)) || attempt > 100)
    {
      return candidate;
    }
  }
}

std::vector<fs::path> SiblingsOfDeadRuns(const fs::path& target)
{
  std::vector<fs::path> found;
  const std::string name = target.filename().string();
  std::error_code ec;
  for (fs::directory_iterator it(target.parent_path(), ec), end; !ec && it != end;
       it.increment(ec))
  {
    const long pid = StagedNameProcess(it->path().filename().string(), name);
    if (pid > 0 && pid != static_cast<long>(::getpid()) && !ProcessIsRunning(pid))
    {
      found.push_back(it->path());
    }
  }
  return found;
}
} // namespace AnimSegOutput
