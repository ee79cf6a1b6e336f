#include "CliProcess.h"

#include <fstream>
#include <sstream>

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
