#include "showme/infotheory/information_parameters.hpp"

#include <array>
#include <cmath>
#include <string>

#include "showme/core/error.hpp"

namespace showme::infotheory {

namespace {

[[noreturn]] void reject(const std::string& problem) { throw InvalidInputError("information parameters: " + problem); }

}  // namespace

void InformationParameters::validate() const {
  if (!std::isfinite(quantum) || quantum <= 0.0) {
    reject("quantum must be a positive finite number of metres, got " + std::to_string(quantum));
  }
  if (window_size < 1) {
    reject("window_size must be at least 1, got " + std::to_string(window_size));
  }
  if (window_before < 0 || window_before >= window_size) {
    reject("window_before must lie in [0, window_size), got " + std::to_string(window_before));
  }
  if (max_gap < 0) {
    reject("max_gap must not be negative, got " + std::to_string(max_gap));
  }
  if (trend_length < 2) {
    reject("trend_length must be at least 2, got " + std::to_string(trend_length));
  }
  if (axes.empty()) {
    reject("at least one axis is needed");
  }
  std::array<bool, 3> seen{};
  for (const Axis axis : axes) {
    const auto index = static_cast<std::size_t>(axis);
    if (index >= seen.size()) {
      reject("unknown axis " + std::to_string(index));
    }
    if (seen[index]) {
      reject("axis " + std::to_string(index) + " listed twice");
    }
    seen[index] = true;
  }
}

}  // namespace showme::infotheory
