#include "ReferenceFigures.h"

namespace animseg_benchmark
{
const PaperRow PaperElephant[2] = {
  { 5, 0.483, 3.327, 0.0053, 0.012, 0.0041, 0.735, 743, 0.07, 18, 3.844, 92.25 },
  { 10, 0.483, 6.463, 0.0053, 0.012, 0.0041, 1.475, 1729, 0.09, 18, 7.281, 174.7 },
};

const int ReferenceCounts[3] = { 10, 18, 30 };

namespace
{
const ReferenceFigures References[2] = {
  { "horse-gallop", { 11.63, 6.01, 3.55 }, { 13.46, 7.17, 4.21 }, { 21.4, 11.5, 7.3 } },
  { "elephant-gallop", { 7.44, 3.82, 2.60 }, { 10.90, 5.78, 4.51 }, { 19.4, 12.3, 6.9 } },
};
} // namespace

const ReferenceFigures* FindReference(const std::string& name)
{
  for (const ReferenceFigures& r : References)
  {
    if (name == r.Animation)
    {
      return &r;
    }
  }
  return nullptr;
}
} // namespace animseg_benchmark
