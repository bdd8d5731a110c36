// Sliding window of two elements' positions (SPEC §3): per frame pushed, O(1) updates of the
// per-axis entropies, so MI_ab and d_avg_ab of the window's centre frame are ready at once.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/quantization.hpp"
#include "showme/infotheory/sliding_entropy.hpp"

namespace showme::infotheory {

struct WindowMeasures {
  double average_distance = 0.0;          // d_avg_ab
  double mutual_information_bits = 0.0;   // MI_ab, summed over the axes
};

class PairWindow {
 public:
  // Throws showme::InvalidInputError for invalid parameters.
  explicit PairWindow(const InformationParameters& parameters);

  // Adds the next frame (positions after gap filling; nullopt = element missing) and drops the
  // frame that falls out of the window. Throws showme::InvalidInputError for a NaN coordinate.
  void push(const std::optional<Eigen::Vector3d>& a, const std::optional<Eigen::Vector3d>& b);
  void clear();

  // The window holds window_size frames and both elements exist in every one of them.
  [[nodiscard]] bool complete() const;
  // Measures of the window (whose centre frame is the last pushed minus window_after()), or
  // nullopt when the window is not complete.
  [[nodiscard]] std::optional<WindowMeasures> measures() const;

  [[nodiscard]] std::int64_t frames_pushed() const { return frames_pushed_; }

 private:
  struct Slot {
    bool present = false;
    std::array<Bin, 3> a_bins{};
    std::array<Bin, 3> b_bins{};
    double distance = 0.0;
  };
  struct AxisEntropies {
    SlidingEntropy a;
    SlidingEntropy b;
    SlidingJointEntropy joint;
  };

  void enter(const Slot& slot);
  void leave(const Slot& slot);

  InformationParameters parameters_;
  std::vector<Slot> slots_;  // ring buffer indexed by frame modulo window_size
  std::vector<AxisEntropies> axis_entropies_;  // one per parameters_.axes entry
  std::int64_t frames_pushed_ = 0;
  std::int64_t missing_in_window_ = 0;
};

}  // namespace showme::infotheory
