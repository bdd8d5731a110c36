// The one place where the parameters of the information measures live, with their defaults:
// bin width, window geometry, gap filling, axes and trend length (docs/algorithm.md,
// "Parameters").
#pragma once

#include <cstdint>
#include <vector>

namespace showme::infotheory {

// Frame index of the 30 Hz pose stream; the first frame is 0.
using Frame = std::int64_t;

enum class Axis : std::uint8_t { kX = 0, kY = 1, kZ = 2 };

// kPlugIn is the maximum-likelihood estimate of docs/algorithm.md, "Entropy"; kMillerMadow adds
// (K - 1) / (2 N ln 2) for K occupied bins of N samples, removing most of the plug-in's downward
// bias, which otherwise makes two independent jittering signals look like they share information
// (the robust mode).
enum class EntropyEstimator : std::uint8_t { kPlugIn, kMillerMadow };

inline constexpr double kDefaultQuantum = 0.01;
inline constexpr int kDefaultWindowSize = 40;
inline constexpr int kDefaultWindowBefore = 20;
inline constexpr int kDefaultMaxGap = 10;
inline constexpr int kDefaultTrendLength = 20;

struct InformationParameters {
  // Bin width q in metres: value v falls in bin floor(v / q).
  double quantum = kDefaultQuantum;
  // w samples; the window of frame k holds frames k - window_before ... k + window_after().
  int window_size = kDefaultWindowSize;
  int window_before = kDefaultWindowBefore;
  // Longest run of missing frames between two detections that is interpolated.
  int max_gap = kDefaultMaxGap;
  // The paper worked in the table plane, hence {x, y}; {x, y, z} is the other sensible choice.
  std::vector<Axis> axes{Axis::kX, Axis::kY};
  // A trend looks at the last trend_length values, i.e. trend_length - 1 differences.
  int trend_length = kDefaultTrendLength;
  EntropyEstimator estimator = EntropyEstimator::kPlugIn;

  [[nodiscard]] int window_after() const { return window_size - window_before - 1; }

  // Throws showme::InvalidInputError naming the first unusable parameter.
  void validate() const;
};

}  // namespace showme::infotheory
