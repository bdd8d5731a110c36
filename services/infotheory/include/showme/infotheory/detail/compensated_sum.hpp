// Neumaier-compensated running sum: lets the sliding entropies add and subtract terms for
// millions of updates without the rounding drift of a plain double accumulator.
#pragma once

#include <cmath>

namespace showme::infotheory::detail {

class CompensatedSum {
 public:
  void add(double term) {
    const double sum = sum_ + term;
    // The rounding error of sum_ + term is recovered exactly from the larger operand.
    if (std::abs(sum_) >= std::abs(term)) {
      compensation_ += (sum_ - sum) + term;
    } else {
      compensation_ += (term - sum) + sum_;
    }
    sum_ = sum;
  }

  void reset() {
    sum_ = 0.0;
    compensation_ = 0.0;
  }

  [[nodiscard]] double value() const { return sum_ + compensation_; }

 private:
  double sum_ = 0.0;
  double compensation_ = 0.0;
};

}  // namespace showme::infotheory::detail
