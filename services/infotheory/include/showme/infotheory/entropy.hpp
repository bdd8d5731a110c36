// Plug-in (maximum-likelihood histogram) entropies in bits, computed from scratch over a window
// of bins: the reference against which the sliding versions are checked (docs/algorithm.md, "Entropy").
#pragma once

#include <span>

#include "showme/infotheory/quantization.hpp"

namespace showme::infotheory {

// H = -sum p log2 p of the empirical distribution of the samples; 0 for an empty window.
[[nodiscard]] double entropy_bits(std::span<const Bin> samples);

// Entropy of the pairs (first[i], second[i]); the spans must have the same length.
[[nodiscard]] double joint_entropy_bits(std::span<const Bin> first, std::span<const Bin> second);

// Entropy of the tuples (variables[0][i], variables[1][i], ...); all spans the same length.
[[nodiscard]] double joint_entropy_bits(std::span<const std::span<const Bin>> variables);

}  // namespace showme::infotheory
