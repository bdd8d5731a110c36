// Quantization of coordinates and distances into histogram bins
// (docs/algorithm.md, "Quantisation"): bin = floor(v / q),
// evaluated in IEEE double exactly as written, so that every implementation finds the same
// bins.
#pragma once

#include <cmath>
#include <cstdint>

namespace showme::infotheory {

using Bin = std::int64_t;

namespace detail {
// Throws showme::InvalidInputError naming the value: NaN, infinite, or a bin past int64.
[[noreturn]] void throw_unquantizable(double value, double quantum);
}  // namespace detail

// Throws showme::InvalidInputError for a NaN or infinite value, or one whose bin does not fit.
// The division is deliberately not replaced by a multiplication with 1 / q: the two differ in
// the last bit, and a bin edge is exactly where that bit matters (0.29 / 0.01 < 29 in double).
// Inline: it runs for every coordinate of every element in every frame.
[[nodiscard]] inline Bin quantize(double value, double quantum) {
  const double bin = std::floor(value / quantum);
  // 2^63 is exactly representable; anything at or beyond it does not fit an int64. NaN and
  // infinities fail the same test.
  constexpr double kLimit = 9223372036854775808.0;
  if (!(bin >= -kLimit && bin < kLimit)) detail::throw_unquantizable(value, quantum);
  return static_cast<Bin>(bin);
}

}  // namespace showme::infotheory
