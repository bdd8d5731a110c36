#include "showme/infotheory/co_information.hpp"

#include <cstdint>
#include <string>
#include <vector>

#include "showme/core/error.hpp"
#include "showme/infotheory/element_measures.hpp"
#include "showme/infotheory/entropy.hpp"

namespace showme::infotheory {

namespace {

constexpr std::size_t kMaxVariables = 20;  // 2^20 joint entropies is already far too many

}  // namespace

double co_information_bits(std::span<const std::span<const Bin>> variables) {
  const std::size_t n = variables.size();
  if (n < 2 || n > kMaxVariables) {
    throw InvalidInputError("co-information: needs 2 ... " + std::to_string(kMaxVariables) + " variables, got " +
                            std::to_string(n));
  }
  double sum = 0.0;
  std::vector<std::span<const Bin>> subset;
  for (std::uint64_t mask = 1; mask < (std::uint64_t{1} << n); ++mask) {
    subset.clear();
    for (std::size_t v = 0; v < n; ++v) {
      if ((mask >> v) & 1U) {
        subset.push_back(variables[v]);
      }
    }
    const double entropy = joint_entropy_bits(subset);
    // Odd subsets add, even subsets subtract: H(X)+H(Y)-H(X,Y) = I(X;Y) for two variables.
    sum += (subset.size() % 2 == 1) ? entropy : -entropy;
  }
  return sum;
}

double co_information_bits(std::span<const std::span<const Eigen::Vector3d>> element_windows,
                           const InformationParameters& parameters) {
  parameters.validate();
  double sum = 0.0;
  for (const Axis axis : parameters.axes) {
    std::vector<std::vector<Bin>> bins;
    bins.reserve(element_windows.size());
    for (const auto& window : element_windows) {
      bins.push_back(axis_bins(window, axis, parameters.quantum));
    }
    const std::vector<std::span<const Bin>> variables(bins.begin(), bins.end());
    sum += co_information_bits(variables);
  }
  return sum;
}

}  // namespace showme::infotheory
