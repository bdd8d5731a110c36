// Quantization of coordinates and distances into histogram bins (SPEC §3): bin = floor(v / q),
// evaluated in IEEE double exactly as written, so that every implementation finds the same bins.
#pragma once

#include <cstdint>

namespace showme::infotheory {

using Bin = std::int64_t;

// Throws showme::InvalidInputError for a NaN or infinite value, or one whose bin does not fit.
// The division is deliberately not replaced by a multiplication with 1 / q: the two differ in
// the last bit, and a bin edge is exactly where that bit matters (0.03 / 0.01 < 3 in double).
[[nodiscard]] Bin quantize(double value, double quantum);

}  // namespace showme::infotheory
