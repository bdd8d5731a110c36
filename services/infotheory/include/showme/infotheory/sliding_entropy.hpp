// Entropies of a sliding window updated in O(1) as samples enter and leave (docs/algorithm.md,
// "Sliding windows"), for the per-frame MI and h_d of every pair; tests check them against
// entropy.hpp's direct values.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

#include "showme/infotheory/detail/sliding_histogram.hpp"
#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/quantization.hpp"

namespace showme::infotheory {

class SlidingEntropy {
 public:
  void add(Bin bin) { histogram_.add(bin); }
  // Throws showme::InvalidInputError when no sample of that bin is in the window: removing a
  // sample that never entered would corrupt every later value.
  void remove(Bin bin);
  void clear() { histogram_.clear(); }

  [[nodiscard]] double entropy_bits() const { return histogram_.entropy_bits(); }
  [[nodiscard]] double entropy_bits(EntropyEstimator estimator) const {
    return estimator == EntropyEstimator::kMillerMadow ? histogram_.miller_madow_entropy_bits()
                                                       : histogram_.entropy_bits();
  }
  [[nodiscard]] std::int64_t size() const { return histogram_.total(); }
  [[nodiscard]] std::int64_t count(Bin bin) const { return histogram_.count(bin); }

 private:
  detail::SlidingHistogram<Bin> histogram_;
};

struct BinPair {
  Bin first = 0;
  Bin second = 0;
  friend bool operator==(const BinPair&, const BinPair&) = default;
};

struct BinPairHash {
  [[nodiscard]] std::size_t operator()(const BinPair& pair) const noexcept {
    // Mixes the two halves so that pairs along a diagonal (a carried object) do not collide.
    const auto first = static_cast<std::uint64_t>(pair.first);
    const auto second = static_cast<std::uint64_t>(pair.second);
    std::uint64_t mixed = first * 0x9E3779B97F4A7C15ULL ^ (second + 0x632BE59BD9B4E019ULL);
    mixed ^= mixed >> 29U;
    return static_cast<std::size_t>(mixed * 0xBF58476D1CE4E5B9ULL);
  }
};

// Joint entropy H(X, Y) of the pairs of bins in the window.
class SlidingJointEntropy {
 public:
  void add(Bin first, Bin second) { histogram_.add(BinPair{first, second}); }
  [[nodiscard]] double entropy_bits(EntropyEstimator estimator) const {
    return estimator == EntropyEstimator::kMillerMadow ? histogram_.miller_madow_entropy_bits()
                                                       : histogram_.entropy_bits();
  }
  // Throws showme::InvalidInputError when that pair has no sample in the window.
  void remove(Bin first, Bin second);
  void clear() { histogram_.clear(); }

  [[nodiscard]] double entropy_bits() const { return histogram_.entropy_bits(); }
  [[nodiscard]] std::int64_t size() const { return histogram_.total(); }

 private:
  detail::SlidingHistogram<BinPair, BinPairHash> histogram_;
};

}  // namespace showme::infotheory
