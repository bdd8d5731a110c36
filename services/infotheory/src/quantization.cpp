#include "showme/infotheory/quantization.hpp"

#include <cmath>
#include <string>

#include "showme/core/error.hpp"

namespace showme::infotheory {

Bin quantize(double value, double quantum) {
  if (!std::isfinite(value)) {
    throw InvalidInputError("quantize: value is not a finite number (" + std::to_string(value) +
                            ")");
  }
  const double bin = std::floor(value / quantum);
  // 2^63 is exactly representable; anything at or beyond it does not fit an int64.
  constexpr double kLimit = 9223372036854775808.0;
  if (!(bin >= -kLimit && bin < kLimit)) {
    throw InvalidInputError("quantize: value " + std::to_string(value) + " with quantum " +
                            std::to_string(quantum) + " has no 64-bit bin");
  }
  return static_cast<Bin>(bin);
}

}  // namespace showme::infotheory
