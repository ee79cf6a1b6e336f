#include "QualityMethods.h"

namespace animseg_benchmark
{
const std::vector<MethodInfo>& Methods()
{
  static const std::vector<MethodInfo> methods = {
    { "default", "ours (Default)", { 0.85, 0.10, 0.10 } },
    { "faithful", "ours (Faithful)", { 0.95, 0.55, 0.10 } },
    { "kmeans", "k-means (connected)", { 0.15, 0.35, 0.85 } },
    { "spectral", "spectral (connected)", { 0.10, 0.65, 0.25 } },
    { "bottomup", "bottom-up (connected)", { 0.55, 0.25, 0.70 } },
    { "kmeans-fair", "k-means (fair: connected + refinement)", { 0.45, 0.65, 1.00 } },
    { "spectral-fair", "spectral (fair: connected + refinement)", { 0.50, 0.85, 0.50 } },
    { "bottomup-fair", "bottom-up (fair: connected + refinement)", { 0.80, 0.60, 0.90 } },
    { "kmeans-raw", "k-means++, 10 restarts (raw, not connected; reference check)", { 0.40, 0.40, 0.40 } },
  };
  return methods;
}

std::string MethodLabel(const std::string& key)
{
  for (const MethodInfo& m : Methods())
  {
    if (m.Key == key)
    {
      return m.Label;
    }
  }
  return key;
}
} // namespace animseg_benchmark
