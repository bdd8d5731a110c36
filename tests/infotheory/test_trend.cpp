// Trend of a signal (docs/algorithm.md, "Trends") over its last 20 values, with and without missing values.
#include <limits>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "showme/core/error.hpp"
#include "showme/infotheory/trend.hpp"

namespace showme::infotheory {
namespace {

TEST(Trend, MoreThanHalfNegativeIsDecreasing) {
  // 19 differences: 10 negative, 9 positive.
  std::vector<double> values{0.0};
  for (int i = 0; i < 19; ++i) {
    values.push_back(values.back() + (i % 2 == 0 ? -1.0 : 0.5));
  }
  EXPECT_EQ(trend_of(std::span<const double>(values)), Trend::kDecreasing);
}

TEST(Trend, ExactlyHalfIsNeither) {
  // Only the last 20 values count; before them a long rise that must be ignored. Within: 19
  // differences, 9 positive, 9 negative, 1 zero: neither has more than half.
  std::vector<double> values;
  for (int i = 0; i < 30; ++i) {
    values.push_back(static_cast<double>(i));
  }
  double value = 100.0;
  values.push_back(value);
  for (int i = 0; i < 18; ++i) {
    value += i % 2 == 0 ? 1.0 : -1.0;
    values.push_back(value);
  }
  values.push_back(value);  // the zero difference
  EXPECT_EQ(trend_of(std::span<const double>(values)), Trend::kNeither);
}

TEST(Trend, MoreThanHalfPositiveIsIncreasing) {
  const std::vector<double> values{0.1, 0.2, 0.3, 0.25, 0.4};  // 3 of 4 positive
  EXPECT_EQ(trend_of(std::span<const double>(values)), Trend::kIncreasing);
}

TEST(Trend, FewerValuesAtTheStart) {
  EXPECT_EQ(trend_of(std::span<const double>(std::vector<double>{0.5, 0.4})), Trend::kDecreasing);
  // One value: no difference yet.
  EXPECT_EQ(trend_of(std::span<const double>(std::vector<double>{0.5})), Trend::kNeither);
  EXPECT_EQ(trend_of(std::span<const double>(std::vector<double>{})), Trend::kNeither);
}

TEST(Trend, MissingValuesBreakDifferences) {
  // s(j) - s(j-1) counts only where both frames have a value. Counted here: 1 -> 2 and
  // -1 -> -0.5, both positive: increasing. Bridging the holes (2 -> 0, 0 -> -1) would count
  // 2 negative of 4 and say neither.
  const std::vector<std::optional<double>> split{1.0, 2.0, std::nullopt, 0.0, std::nullopt, -1.0, -0.5};
  EXPECT_EQ(trend_of(split), Trend::kIncreasing);
  // No two consecutive values: no difference, so neither (bridging would say decreasing).
  const std::vector<std::optional<double>> isolated{std::nullopt, 5.0, std::nullopt, 4.0, std::nullopt, 3.0};
  EXPECT_EQ(trend_of(isolated), Trend::kNeither);
}

TEST(Trend, TrackerMatchesTheFunction) {
  TrendTracker tracker;
  std::vector<std::optional<double>> history;
  for (int i = 0; i < 60; ++i) {
    const std::optional<double> value = i % 7 == 3 ? std::nullopt : std::optional<double>((i % 5) * 0.1 - i * 0.01);
    tracker.push(value);
    history.push_back(value);
    ASSERT_EQ(tracker.trend(), trend_of(history)) << "value " << i;
  }
}

TEST(Trend, RejectsNaN) {
  const std::vector<double> values{0.0, std::numeric_limits<double>::quiet_NaN()};
  EXPECT_THROW((void)trend_of(std::span<const double>(values)), InvalidInputError);
  TrendTracker tracker;
  EXPECT_THROW(tracker.push(std::numeric_limits<double>::quiet_NaN()), InvalidInputError);
  EXPECT_THROW(TrendTracker(1), InvalidInputError);
}

}  // namespace
}  // namespace showme::infotheory
