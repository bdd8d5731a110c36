// Trend of a per-frame signal (docs/algorithm.md, "Trends"): whether MI_ho or h_d has mostly
// been falling or rising over its last 20 values, for the contact-only and significant-OO
// decisions of the scene graph.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <span>

#include "showme/infotheory/information_parameters.hpp"

namespace showme::infotheory {

enum class Trend : std::uint8_t { kDecreasing, kIncreasing, kNeither };

// history holds s for consecutive frames ending at frame k (last element = s(k)); nullopt where
// s does not exist. Only the last `length` entries are used. A difference s(j) - s(j-1) counts
// only when both s(j) and s(j-1) exist — a value across a hole is not a per-frame difference.
// Decreasing if more than half of the counted differences are negative, increasing if more
// than half are positive, else neither (also when no difference can be formed).
// Throws showme::InvalidInputError for a NaN value or a length below 2.
[[nodiscard]] Trend trend_of(std::span<const std::optional<double>> history, int length = kDefaultTrendLength);
[[nodiscard]] Trend trend_of(std::span<const double> history, int length = kDefaultTrendLength);

// Streaming form: push one value (or nullopt) per frame; trend() is trend_of the last values.
class TrendTracker {
 public:
  // Throws showme::InvalidInputError for a length below 2.
  explicit TrendTracker(int length = kDefaultTrendLength);

  void push(std::optional<double> value);
  void clear() { history_.clear(); }
  [[nodiscard]] Trend trend() const;

 private:
  int length_;
  std::deque<std::optional<double>> history_;
};

[[nodiscard]] const char* to_string(Trend trend);

}  // namespace showme::infotheory
