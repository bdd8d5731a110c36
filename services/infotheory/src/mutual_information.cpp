#include "showme/infotheory/mutual_information.hpp"

#include <string>
#include <vector>

#include "showme/core/error.hpp"
#include "showme/infotheory/element_measures.hpp"
#include "showme/infotheory/entropy.hpp"

namespace showme::infotheory {

double mutual_information_bits(std::span<const Bin> first, std::span<const Bin> second) {
  return mutual_information_of_entropies(entropy_bits(first), entropy_bits(second), joint_entropy_bits(first, second));
}

double mutual_information_bits(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b,
                               const InformationParameters& parameters) {
  if (a.size() != b.size()) {
    throw InvalidInputError("mutual information: windows of " + std::to_string(a.size()) + " and " +
                            std::to_string(b.size()) + " frames");
  }
  double sum = 0.0;
  for (const Axis axis : parameters.axes) {
    const std::vector<Bin> a_bins = axis_bins(a, axis, parameters.quantum);
    const std::vector<Bin> b_bins = axis_bins(b, axis, parameters.quantum);
    sum += mutual_information_bits(a_bins, b_bins);
  }
  return sum;
}

}  // namespace showme::infotheory
