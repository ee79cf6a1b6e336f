#include "CliProcess.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace animseg_cli
{
std::string LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  if (!(in >> a >> b >> c))
  {
    return "";
  }
  return a + " " + b + " " + c;
}

std::string ExecutableFolder()
{
  std::error_code ec;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec)
  {
    throw std::runtime_error(
      "cannot find the folder of this program (/proc/self/exe): " + ec.message());
  }
  return executable.parent_path().string();
}

double PeakMemoryMiB()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.compare(0, 6, "VmHWM:") == 0)
    {
      std::istringstream in(line.substr(6));
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
  }
  return -1.0;
}
} // namespace animseg_cli
