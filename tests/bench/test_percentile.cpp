// The nearest-rank percentile on hand-worked values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "showme/bench/percentile.hpp"

namespace showme::testing {
namespace {

using showme::bench::percentile;

TEST(Percentile, NearestRankPercentiles) {
  EXPECT_EQ(percentile({}, 50.0), std::nullopt);
  EXPECT_EQ(percentile({7}, 95.0), 7.0);
  EXPECT_EQ(percentile({5, 1, 4, 2, 3}, 50.0), 3.0);
  std::vector<double> hundred;
  for (std::uint64_t i = 1; i <= 100; ++i) hundred.push_back(static_cast<double>(i));
  EXPECT_EQ(percentile(hundred, 95.0), 95.0);
}

// Four values: rank ceil(p / 100 * 4) of 1, 2, 3, 4 (here given unsorted).
TEST(Percentile, RanksOfFourValues) {
  const std::vector<double> four{0.4, 0.1, 0.3, 0.2};
  EXPECT_EQ(percentile(four, 0.0), 0.1);    // rank 0, taken as 1
  EXPECT_EQ(percentile(four, 25.0), 0.1);   // rank 1
  EXPECT_EQ(percentile(four, 26.0), 0.2);   // ceil(1.04) = 2
  EXPECT_EQ(percentile(four, 50.0), 0.2);   // rank 2: the lower middle, never their mean
  EXPECT_EQ(percentile(four, 95.0), 0.4);   // ceil(3.8) = 4
  EXPECT_EQ(percentile(four, 100.0), 0.4);  // the maximum
}

// Repeated values each hold a rank: three 1s and a 10 put the 10 above the 75th percentile only.
TEST(Percentile, RepeatedValuesEachHoldARank) {
  const std::vector<double> values{10.0, 1.0, 1.0, 1.0};
  EXPECT_EQ(percentile(values, 75.0), 1.0);   // rank 3
  EXPECT_EQ(percentile(values, 76.0), 10.0);  // ceil(3.04) = 4
}

}  // namespace
}  // namespace showme::testing
