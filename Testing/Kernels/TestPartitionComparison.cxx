#include "animseg/PartitionComparison.h"

#include <gtest/gtest.h>

#include <cmath>

using animseg::AdjustedRandIndex;
using animseg::Labels;

TEST(PartitionComparison, IdenticalUpToRenumberingIsOne)
{
  Labels a(6), b(6);
  a << 0, 0, 1, 1, 2, 2;
  b << 5, 5, 3, 3, 9, 9;
  EXPECT_DOUBLE_EQ(AdjustedRandIndex(a, b), 1.0);
}

TEST(PartitionComparison, KnownValue)
{
  // Contingency [[2,1],[0,2]] of a = {0,0,0,1,1}, b = {0,0,1,1,1}: index 2, row and column pair
  // sums 4, expected 4*4/10 = 1.6, maximum 4: ARI = (2-1.6)/(4-1.6) = 1/6.
  Labels a(5), b(5);
  a << 0, 0, 0, 1, 1;
  b << 0, 0, 1, 1, 1;
  EXPECT_NEAR(AdjustedRandIndex(a, b), 1.0 / 6.0, 1e-12);
}

TEST(PartitionComparison, RejectsMismatchedInput)
{
  Labels a(3), b(2), c(3);
  a << 0, 1, 2;
  b << 0, 1;
  c << 0, -1, 2;
  EXPECT_TRUE(std::isnan(AdjustedRandIndex(a, b)));
  EXPECT_TRUE(std::isnan(AdjustedRandIndex(a, c)));
}
