#include "showme/infotheory/trend.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "showme/core/error.hpp"

namespace showme::infotheory {

namespace {

void require_length(int length) {
  if (length < 2) {
    throw InvalidInputError("trend: needs at least 2 values, length is " + std::to_string(length));
  }
}

template <typename Range>
Trend trend_of_last(const Range& history, int length) {
  require_length(length);
  const std::size_t size = history.size();
  const std::size_t used = std::min(size, static_cast<std::size_t>(length));
  int negative = 0;
  int positive = 0;
  int differences = 0;
  for (std::size_t i = size - used; i < size; ++i) {
    if (history[i] && std::isnan(*history[i])) {
      throw InvalidInputError("trend: NaN value in the history");
    }
    if (i == size - used || !history[i] || !history[i - 1]) {
      continue;
    }
    const double difference = *history[i] - *history[i - 1];
    ++differences;
    if (difference < 0.0) {
      ++negative;
    } else if (difference > 0.0) {
      ++positive;
    }
  }
  if (2 * negative > differences) {
    return Trend::kDecreasing;
  }
  if (2 * positive > differences) {
    return Trend::kIncreasing;
  }
  return Trend::kNeither;
}

}  // namespace

Trend trend_of(std::span<const std::optional<double>> history, int length) { return trend_of_last(history, length); }

Trend trend_of(std::span<const double> history, int length) {
  const std::size_t used = std::min(history.size(), static_cast<std::size_t>(std::max(length, 0)));
  std::vector<std::optional<double>> values(history.end() - static_cast<std::ptrdiff_t>(used), history.end());
  return trend_of_last(values, length);
}

TrendTracker::TrendTracker(int length) : length_(length) { require_length(length); }

void TrendTracker::push(std::optional<double> value) {
  if (value && std::isnan(*value)) {
    throw InvalidInputError("trend: NaN value pushed");
  }
  history_.push_back(value);
  if (history_.size() > static_cast<std::size_t>(length_)) {
    history_.pop_front();
  }
}

Trend TrendTracker::trend() const { return trend_of_last(history_, length_); }

const char* to_string(Trend trend) {
  switch (trend) {
    case Trend::kDecreasing:
      return "decreasing";
    case Trend::kIncreasing:
      return "increasing";
    case Trend::kNeither:
      return "neither";
  }
  return "unknown";
}

}  // namespace showme::infotheory
