// A batch of samples taken from a reader on loan from Cyclone (no copy of the buffers): its
// destructor returns the loan, so nobody calls dds_return_loan by hand, and take_converted is the
// layer's one loop from loaned C samples to values.
#pragma once

#include <dds/dds.h>

#include <array>
#include <cstddef>
#include <iterator>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <spdlog/spdlog.h>

#include "showme/core/error.hpp"
#include "showme/dds/error.hpp"

namespace showme::dds::detail {

// Up to N samples of the C type `CType`, taken or read from a reader. Move-only; a sample and its info
// are views into the batch, valid until the batch is moved from or destroyed. Not thread safe.
template <class CType, std::size_t N>
class LoanedSamples {
 public:
  struct Sample {
    const CType& data;
    const dds_sample_info_t& info;
  };

  class Iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Sample;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = Sample;

    Iterator() = default;
    Iterator(const LoanedSamples* batch, std::size_t index) : batch_(batch), index_(index) {}
    [[nodiscard]] Sample operator*() const { return (*batch_)[index_]; }
    Iterator& operator++() {
      ++index_;
      return *this;
    }
    Iterator operator++(int) {
      Iterator before = *this;
      ++index_;
      return before;
    }
    [[nodiscard]] bool operator==(const Iterator& other) const = default;

   private:
    const LoanedSamples* batch_{nullptr};
    std::size_t index_{0};
  };

  // Takes what `reader` (a reader or a read condition) holds, up to N samples, oldest first:
  // they leave the reader. Throws DdsError naming `operation` when Cyclone refuses.
  [[nodiscard]] static LoanedSamples take(dds_entity_t reader, std::string_view operation) {
    return LoanedSamples(reader, operation, &dds_take);
  }
  // As take, except that the samples stay in the reader, marked read.
  [[nodiscard]] static LoanedSamples read(dds_entity_t reader, std::string_view operation) {
    return LoanedSamples(reader, operation, &dds_read);
  }

  ~LoanedSamples() { release(); }

  LoanedSamples(LoanedSamples&& other) noexcept
      : reader_(other.reader_),
        count_(std::exchange(other.count_, 0)),
        buffers_(other.buffers_),
        infos_(other.infos_) {}

  LoanedSamples& operator=(LoanedSamples&& other) noexcept {
    if (this != &other) {
      release();
      reader_ = other.reader_;
      count_ = std::exchange(other.count_, 0);
      buffers_ = other.buffers_;
      infos_ = other.infos_;
    }
    return *this;
  }

  LoanedSamples(const LoanedSamples&) = delete;
  LoanedSamples& operator=(const LoanedSamples&) = delete;

  // Samples and their infos, some without data (an instance disposed or unregistered).
  [[nodiscard]] std::size_t size() const noexcept { return count_; }
  [[nodiscard]] bool empty() const noexcept { return count_ == 0; }
  [[nodiscard]] Sample operator[](std::size_t index) const {
    return Sample{*static_cast<const CType*>(buffers_[index]), infos_[index]};
  }
  [[nodiscard]] Iterator begin() const { return Iterator(this, 0); }
  [[nodiscard]] Iterator end() const { return Iterator(this, count_); }

 private:
  using Access = dds_return_t (*)(dds_entity_t, void**, dds_sample_info_t*, size_t, uint32_t);

  LoanedSamples(dds_entity_t reader, std::string_view operation, Access access) : reader_(reader) {
    count_ = static_cast<std::size_t>(check(access(reader, buffers_.data(), infos_.data(), N, N), operation));
  }

  // Called from the destructor, so it logs a failure rather than throwing.
  void release() noexcept {
    if (count_ == 0) return;
    const auto count = std::exchange(count_, 0);
    const dds_return_t status = dds_return_loan(reader_, buffers_.data(), static_cast<int32_t>(count));
    if (status < 0) spdlog::error("DDS: return a loan of {} samples failed: {}", count, dds_strretcode(status));
  }

  dds_entity_t reader_{0};
  std::size_t count_{0};
  std::array<void*, N> buffers_{};
  std::array<dds_sample_info_t, N> infos_{};
};

// The convert(data, info) of each sample of `batch` that carries data, oldest first. A sample
// whose conversion throws showme::Error is left out and passed to dropped(error), which may
// rethrow it (`throw;`); the loan goes back when `batch` goes out of scope, in every case before
// this returns.
template <class CType, std::size_t N, class Convert, class Dropped>
[[nodiscard]] auto convert_samples(LoanedSamples<CType, N> batch, Convert&& convert, Dropped&& dropped) {
  using Value = std::invoke_result_t<Convert&, const CType&, const dds_sample_info_t&>;
  std::vector<Value> values;
  for (const auto sample : batch) {
    if (!sample.info.valid_data) continue;
    try {
      values.push_back(convert(sample.data, sample.info));
    } catch (const Error& error) {
      dropped(error);
    }
  }
  return values;
}

// Takes up to N samples from `reader` and converts them as convert_samples does.
template <class CType, std::size_t N, class Convert, class Dropped>
[[nodiscard]] auto take_converted(dds_entity_t reader, std::string_view operation, Convert&& convert,
                                  Dropped&& dropped) {
  return convert_samples(LoanedSamples<CType, N>::take(reader, operation), std::forward<Convert>(convert),
                         std::forward<Dropped>(dropped));
}

// As above, for a conversion that handles its own errors: whatever it throws leaves here.
template <class CType, std::size_t N, class Convert>
[[nodiscard]] auto take_converted(dds_entity_t reader, std::string_view operation, Convert&& convert) {
  return take_converted<CType, N>(reader, operation, std::forward<Convert>(convert), [](const Error&) { throw; });
}

}  // namespace showme::dds::detail
