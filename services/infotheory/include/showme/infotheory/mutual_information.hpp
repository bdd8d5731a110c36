// Mutual information: how much knowing one element's position over a window tells about
// another's, I(X;Y) = H(X) + H(Y) - H(X,Y) in bits, per axis and summed over the axes
// (docs/algorithm.md, "Mutual information"). The sliding per-frame version is PairWindow's.
#pragma once

#include <span>

#include <Eigen/Core>

#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/quantization.hpp"

namespace showme::infotheory {

// I = H(X) + H(Y) - H(X,Y) from the three entropies, evaluated in this order: the one formula
// both the from-scratch and the sliding computations use.
[[nodiscard]] inline double mutual_information_of_entropies(double first_bits, double second_bits, double joint_bits) {
  return first_bits + second_bits - joint_bits;
}

// I(X;Y) of two bin sequences; the spans must have the same length.
[[nodiscard]] double mutual_information_bits(std::span<const Bin> first, std::span<const Bin> second);

// MI_ab = sum over axes of [H(a_axis) + H(b_axis) - H(a_axis, b_axis)]; spans of equal length.
// Throws showme::InvalidInputError for windows of unequal length.
[[nodiscard]] double mutual_information_bits(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b,
                                             const InformationParameters& parameters);

}  // namespace showme::infotheory
