#include "showme/infotheory/quantization.hpp"

#include <string>

#include "showme/core/error.hpp"

namespace showme::infotheory::detail {

void throw_unquantizable(double value, double quantum) {
  if (!std::isfinite(value)) {
    throw InvalidInputError("quantize: value is not a finite number (" + std::to_string(value) + ")");
  }
  throw InvalidInputError("quantize: value " + std::to_string(value) + " with quantum " + std::to_string(quantum) +
                          " has no 64-bit bin");
}

}  // namespace showme::infotheory::detail
