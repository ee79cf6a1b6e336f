#include "SpeedTable.h"

#include "CliProcess.h"

#include "animseg/Threads.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace animseg_benchmark
{
double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

void SpeedTable::BeginAnimation(const BenchmarkAnimation& a)
{
  this->Animation = a.Name;
  std::cout << "\n=== " << a.Name << ": " << a.Frames.size() << " frames, "
            << a.NumberOfVertices() << " vertices, " << a.Triangles.rows()
            << " triangles, rest pose " << a.RestSource << "\n";
  std::cout << std::left << std::setw(36) << "stage" << std::setw(50) << "configuration"
            << std::right << std::setw(10) << "value" << " " << std::left << std::setw(9)
            << "unit" << std::right << std::setw(10) << "cpu" << "  " << std::left << std::setw(30)
            << "target (issue)" << "verdict\n";
}

double SpeedTable::Timed(const Clock& clock)
{
  const double wall = clock.Ms();
  this->CpuRatio = wall > 0 ? clock.CpuMs() / wall : 0.0;
  return wall;
}

void SpeedTable::Add(const std::string& stage, const std::string& config, double value,
  const std::string& unit, double target, bool atLeast, const std::string& issue)
{
  // A rate (poses/s) per CPU second is value / ratio; a time is value * ratio.
  const double ratio = this->CpuRatio;
  const double cpu = !(std::isfinite(ratio) && ratio > 0) ? NoTarget
    : (unit == "poses/s" ? value / ratio : value * ratio);
  this->CpuRatio = NoTarget;
  this->Records.push_back(
    { this->Animation, stage, config, value, unit, target, atLeast, issue, cpu });
  Print(this->Records.back());
}

void SpeedTable::Print(const Record& r)
{
  std::ostringstream line;
  const bool integral = r.Unit == "segments" || r.Value >= 1000;
  line << std::left << std::setw(36) << r.Stage << std::setw(50) << r.Config << std::right
       << std::setw(10) << std::fixed
       << std::setprecision(integral ? 0 : (r.Value >= 10 ? 2 : 3)) << r.Value << " "
       << std::left << std::setw(9) << r.Unit;
  std::ostringstream cpu;
  if (std::isfinite(r.Cpu))
  {
    cpu << std::fixed << std::setprecision(r.Cpu >= 1000 ? 0 : (r.Cpu >= 10 ? 2 : 3)) << r.Cpu;
  }
  line << std::right << std::setw(10) << cpu.str() << "  " << std::left;
  if (std::isfinite(r.Target))
  {
    std::ostringstream t;
    t << (r.AtLeast ? ">= " : "<= ") << r.Target << " " << r.Unit << " (" << r.Issue << ")";
    line << std::setw(30) << t.str() << (r.Met() ? "met" : "MISSED");
  }
  std::cout << line.str() << "\n" << std::flush;
}

void SpeedTable::WriteJson(const std::string& path) const
{
  std::ofstream out(path);
  if (!out)
  {
    throw std::runtime_error("cannot write '" + path + "'");
  }
  out << "{\n  \"threads\": " << animseg::ResolveThreadCount(0)
      << ",\n  \"load_average_at_end\": \"" << animseg_cli::LoadAverage()
      << "\",\n  \"records\": [";
  for (size_t i = 0; i < this->Records.size(); ++i)
  {
    const Record& r = this->Records[i];
    out << (i ? "," : "") << "\n    {\"animation\": \"" << r.Animation << "\", \"stage\": \""
        << r.Stage << "\", \"configuration\": \"" << r.Config << "\", \"value\": "
        << std::setprecision(8) << r.Value << ", \"unit\": \"" << r.Unit << "\"";
    if (std::isfinite(r.Cpu))
    {
      out << ", \"process_cpu\": " << r.Cpu;
    }
    if (std::isfinite(r.Target))
    {
      out << ", \"target\": " << r.Target << ", \"target_is_minimum\": "
          << (r.AtLeast ? "true" : "false") << ", \"issue\": \"" << r.Issue
          << "\", \"met\": " << (r.Met() ? "true" : "false");
    }
    out << "}";
  }
  out << "\n  ]\n}\n";
}
} // namespace animseg_benchmark
