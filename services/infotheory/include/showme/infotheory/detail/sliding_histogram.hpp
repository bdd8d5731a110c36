// Histogram of a sliding window that keeps S = sum of c log2 c over its bins up to date, so that
// the plug-in entropy H = log2 N - S / N costs O(1) per sample entering or leaving.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "showme/infotheory/detail/compensated_sum.hpp"

namespace showme::infotheory::detail {

// Counts up to here (a window holds 40 samples by default) come from tables filled with the very
// expressions below, so the values are bit-identical to computing them each time.
inline constexpr std::int64_t kLog2TableSize = 256;

struct Log2Tables {
  std::array<double, kLog2TableSize> log2{};
  std::array<double, kLog2TableSize> count_log2_count{};
  Log2Tables() {
    for (std::int64_t c = 1; c < kLog2TableSize; ++c) {
      log2[c] = std::log2(static_cast<double>(c));
      count_log2_count[c] = c <= 1 ? 0.0 : static_cast<double>(c) * std::log2(static_cast<double>(c));
    }
  }
};

// Namespace scope rather than a function-local static: it is read on every histogram update,
// and a function-local static costs a guard check each time.
inline const Log2Tables kLog2Tables{};

inline const Log2Tables& log2_tables() { return kLog2Tables; }

// c log2 c, with 0 log2 0 = 0.
[[nodiscard]] inline double count_log2_count(std::int64_t count) {
  if (count <= 1) {
    return 0.0;
  }
  if (count < kLog2TableSize) {
    return log2_tables().count_log2_count[static_cast<std::size_t>(count)];
  }
  const auto c = static_cast<double>(count);
  return c * std::log2(c);
}

[[nodiscard]] inline double log2_of_count(std::int64_t count) {
  if (count > 0 && count < kLog2TableSize) {
    return log2_tables().log2[static_cast<std::size_t>(count)];
  }
  return std::log2(static_cast<double>(count));
}

template <typename Key, typename Hash = std::hash<Key>>
class SlidingHistogram {
 public:
  void add(const Key& key) {
    if (2 * (distinct_ + 1) > slots_.size()) {
      grow();
    }
    Slot& slot = slots_[find(key)];
    if (slot.count == 0) {
      slot.key = key;
      ++distinct_;
    }
    // S is kept as the compensated sum of the per-bin terms themselves (not of their
    // differences), so it stays within an ulp or two of the exact sum of today's terms.
    sum_count_log2_count_.add(-count_log2_count(slot.count));
    ++slot.count;
    sum_count_log2_count_.add(count_log2_count(slot.count));
    ++total_;
  }

  // Returns false, changing nothing, when key has no sample in the window.
  bool remove(const Key& key) {
    if (slots_.empty()) {
      return false;
    }
    const std::size_t index = find(key);
    Slot& slot = slots_[index];
    if (slot.count == 0) {
      return false;
    }
    sum_count_log2_count_.add(-count_log2_count(slot.count));
    --slot.count;
    sum_count_log2_count_.add(count_log2_count(slot.count));
    if (slot.count == 0) {
      erase(index);
      --distinct_;
    }
    --total_;
    if (total_ == 0) {
      // Nothing left to remember: start again from an exact zero.
      sum_count_log2_count_.reset();
    }
    return true;
  }

  void clear() {
    for (Slot& slot : slots_) {
      slot.count = 0;
    }
    distinct_ = 0;
    total_ = 0;
    sum_count_log2_count_.reset();
  }

  [[nodiscard]] double entropy_bits() const {
    // One bin (or none) is exactly 0 bits; the formula would leave a rounding residue.
    if (distinct_ <= 1) {
      return 0.0;
    }
    const auto n = static_cast<double>(total_);
    const double entropy = log2_of_count(total_) - sum_count_log2_count_.value() / n;
    return entropy > 0.0 ? entropy : 0.0;
  }

  // The plug-in entropy plus Miller and Madow's bias correction (K - 1) / (2 N ln 2).
  [[nodiscard]] double miller_madow_entropy_bits() const {
    if (total_ == 0) {
      return 0.0;
    }
    constexpr double kTwoLn2 = 2.0 * 0.69314718055994530942;
    return entropy_bits() + static_cast<double>(distinct_ - 1) / (kTwoLn2 * static_cast<double>(total_));
  }

  [[nodiscard]] std::int64_t total() const { return total_; }
  [[nodiscard]] std::size_t distinct() const { return distinct_; }
  [[nodiscard]] std::int64_t count(const Key& key) const { return slots_.empty() ? 0 : slots_[find(key)].count; }

 private:
  // Open addressing with linear probing: a window holds a few dozen bins, and a flat table of
  // them costs no allocation per sample, unlike the nodes of a std::unordered_map.
  struct Slot {
    Key key{};
    std::int64_t count = 0;  // 0: empty
  };

  [[nodiscard]] std::size_t home(const Key& key) const {
    // Fibonacci hashing spreads std::hash's identity on integers over the table.
    const auto mixed = static_cast<std::uint64_t>(Hash{}(key)) * 0x9E3779B97F4A7C15ULL;
    return static_cast<std::size_t>(mixed >> shift_);
  }

  // Slot holding key, or the empty slot where it would go.
  [[nodiscard]] std::size_t find(const Key& key) const {
    const std::size_t mask = slots_.size() - 1;
    std::size_t index = home(key);
    while (slots_[index].count != 0 && !(slots_[index].key == key)) {
      index = (index + 1) & mask;
    }
    return index;
  }

  // Backward-shift deletion: keeps every probe sequence unbroken without tombstones.
  void erase(std::size_t hole) {
    const std::size_t mask = slots_.size() - 1;
    std::size_t next = hole;
    while (true) {
      next = (next + 1) & mask;
      if (slots_[next].count == 0) {
        break;
      }
      const std::size_t wanted = home(slots_[next].key);
      const bool stays = hole <= next ? (hole < wanted && wanted <= next) : (hole < wanted || wanted <= next);
      if (!stays) {
        slots_[hole] = slots_[next];
        hole = next;
      }
    }
    slots_[hole].count = 0;
  }

  void grow() {
    std::vector<Slot> old = std::move(slots_);
    const std::size_t capacity = old.empty() ? kInitialCapacity : 2 * old.size();
    slots_.assign(capacity, Slot{});
    shift_ = 64U - static_cast<unsigned>(std::countr_zero(capacity));
    for (const Slot& slot : old) {
      if (slot.count != 0) {
        slots_[find(slot.key)] = slot;
      }
    }
  }

  static constexpr std::size_t kInitialCapacity = 16;

  std::vector<Slot> slots_;
  unsigned shift_ = 64;
  std::size_t distinct_ = 0;
  std::int64_t total_ = 0;
  CompensatedSum sum_count_log2_count_;
};

}  // namespace showme::infotheory::detail
