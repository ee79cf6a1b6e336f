#include "animseg/PartitionComparison.h"

#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace animseg
{
namespace
{
double Pairs(double count)
{
  return 0.5 * count * (count - 1.0);
}
} // namespace

double AdjustedRandIndex(const Labels& a, const Labels& b)
{
  if (a.size() != b.size() || (a.size() > 0 && (a.minCoeff() < 0 || b.minCoeff() < 0)))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::map<std::pair<int, int>, double> contingency;
  std::map<int, double> rows;
  std::map<int, double> columns;
  for (Eigen::Index i = 0; i < a.size(); ++i)
  {
    contingency[{ a[i], b[i] }] += 1.0;
    rows[a[i]] += 1.0;
    columns[b[i]] += 1.0;
  }
  double index = 0.0, rowSum = 0.0, columnSum = 0.0;
  for (const auto& cell : contingency)
  {
    index += Pairs(cell.second);
  }
  for (const auto& row : rows)
  {
    rowSum += Pairs(row.second);
  }
  for (const auto& column : columns)
  {
    columnSum += Pairs(column.second);
  }
  const double expected = rowSum * columnSum / Pairs(static_cast<double>(a.size()));
  const double maximum = 0.5 * (rowSum + columnSum);
  if (maximum == expected)
  {
    return 1.0; // both partitions trivial (all one set, or all singletons) and equal in kind
  }
  return (index - expected) / (maximum - expected);
}
} // namespace animseg
