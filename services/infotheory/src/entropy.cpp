#include "showme/infotheory/entropy.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "showme/core/error.hpp"

namespace showme::infotheory {

namespace {

// Counts are summed in sorted order so that two windows with the same multiset of counts give
// bit-identical entropies: then MI of independent-looking windows is exactly 0, not +-1e-16.
double entropy_of_counts(std::vector<std::int64_t> counts, std::size_t total) {
  if (counts.size() <= 1) {
    return 0.0;
  }
  std::sort(counts.begin(), counts.end());
  const auto n = static_cast<double>(total);
  double entropy = 0.0;
  for (const std::int64_t count : counts) {
    const double p = static_cast<double>(count) / n;
    entropy -= p * std::log2(p);
  }
  return entropy;
}

template <typename Key>
std::vector<std::int64_t> counts_of(const std::map<Key, std::int64_t>& histogram) {
  std::vector<std::int64_t> counts;
  counts.reserve(histogram.size());
  for (const auto& [key, count] : histogram) {
    counts.push_back(count);
  }
  return counts;
}

}  // namespace

double entropy_bits(std::span<const Bin> samples) {
  std::map<Bin, std::int64_t> histogram;
  for (const Bin bin : samples) {
    ++histogram[bin];
  }
  return entropy_of_counts(counts_of(histogram), samples.size());
}

double joint_entropy_bits(std::span<const Bin> first, std::span<const Bin> second) {
  const std::array<std::span<const Bin>, 2> variables{first, second};
  return joint_entropy_bits(variables);
}

double joint_entropy_bits(std::span<const std::span<const Bin>> variables) {
  if (variables.empty()) {
    return 0.0;
  }
  const std::size_t length = variables.front().size();
  for (const auto& variable : variables) {
    if (variable.size() != length) {
      throw InvalidInputError("joint entropy: variables of " + std::to_string(length) + " and " +
                              std::to_string(variable.size()) + " samples");
    }
  }
  std::map<std::vector<Bin>, std::int64_t> histogram;
  std::vector<Bin> tuple(variables.size());
  for (std::size_t i = 0; i < length; ++i) {
    for (std::size_t v = 0; v < variables.size(); ++v) {
      tuple[v] = variables[v][i];
    }
    ++histogram[tuple];
  }
  return entropy_of_counts(counts_of(histogram), length);
}

}  // namespace showme::infotheory
