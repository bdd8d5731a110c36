// Co-information of n >= 3 variables (docs/algorithm.md, "Co-information"): the alternating
// inclusion-exclusion sum of joint entropies, used to decide whether three or more objects move as
// one unity.
#pragma once

#include <span>

#include <Eigen/Core>

#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/quantization.hpp"

namespace showme::infotheory {

// sum over non-empty subsets T of (-1)^(|T|+1) H(T); for two variables this is I(X;Y), for
// three I(X;Y;Z) = I(X;Y) - I(X;Y|Z). Direct computation: 2^n - 1 joint entropies, n is small.
// Throws showme::InvalidInputError for fewer than two variables or spans of unequal length.
[[nodiscard]] double co_information_bits(std::span<const std::span<const Bin>> variables);

// Co-information of the positions of n elements over one window, per axis of
// parameters.axes and summed over them; each span holds one element's positions of the window.
[[nodiscard]] double co_information_bits(std::span<const std::span<const Eigen::Vector3d>> element_windows,
                                         const InformationParameters& parameters);

}  // namespace showme::infotheory
