// Histogram of a sliding window that keeps S = sum of c log2 c over its bins up to date, so that
// the plug-in entropy H = log2 N - S / N costs O(1) per sample entering or leaving.
#pragma once

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "showme/infotheory/detail/compensated_sum.hpp"

namespace showme::infotheory::detail {

// c log2 c, with 0 log2 0 = 0.
[[nodiscard]] inline double count_log2_count(std::int64_t count) {
  if (count <= 1) {
    return 0.0;
  }
  const auto c = static_cast<double>(count);
  return c * std::log2(c);
}

template <typename Key, typename Hash = std::hash<Key>>
class SlidingHistogram {
 public:
  void add(const Key& key) {
    std::int64_t& count = counts_[key];
    // S is kept as the compensated sum of the per-bin terms themselves (not of their
    // differences), so it stays within an ulp or two of the exact sum of today's terms.
    sum_count_log2_count_.add(-count_log2_count(count));
    ++count;
    sum_count_log2_count_.add(count_log2_count(count));
    ++total_;
  }

  // Returns false, changing nothing, when key has no sample in the window.
  bool remove(const Key& key) {
    const auto found = counts_.find(key);
    if (found == counts_.end()) {
      return false;
    }
    std::int64_t& count = found->second;
    sum_count_log2_count_.add(-count_log2_count(count));
    --count;
    sum_count_log2_count_.add(count_log2_count(count));
    if (count == 0) {
      counts_.erase(found);
    }
    --total_;
    if (total_ == 0) {
      // Nothing left to remember: start again from an exact zero.
      sum_count_log2_count_.reset();
    }
    return true;
  }

  void clear() {
    counts_.clear();
    total_ = 0;
    sum_count_log2_count_.reset();
  }

  [[nodiscard]] double entropy_bits() const {
    // One bin (or none) is exactly 0 bits; the formula would leave a rounding residue.
    if (counts_.size() <= 1) {
      return 0.0;
    }
    const auto n = static_cast<double>(total_);
    const double entropy = std::log2(n) - sum_count_log2_count_.value() / n;
    return entropy > 0.0 ? entropy : 0.0;
  }

  [[nodiscard]] std::int64_t total() const { return total_; }
  [[nodiscard]] std::size_t distinct() const { return counts_.size(); }
  [[nodiscard]] std::int64_t count(const Key& key) const {
    const auto found = counts_.find(key);
    return found == counts_.end() ? 0 : found->second;
  }

 private:
  std::unordered_map<Key, std::int64_t, Hash> counts_;
  std::int64_t total_ = 0;
  CompensatedSum sum_count_log2_count_;
};

}  // namespace showme::infotheory::detail
