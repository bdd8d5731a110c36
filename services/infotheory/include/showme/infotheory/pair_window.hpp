// Sliding windows of two elements' positions (docs/algorithm.md, "Sliding windows"): per frame
// pushed, O(1) updates of the per-axis joint entropies and the distances, so MI_ab and d_avg_ab of
// the window's centre frame are ready at once. The elements' own entropies come from their
// ElementWindows, which several pairs share.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "showme/infotheory/element_window.hpp"
#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/quantization.hpp"
#include "showme/infotheory/sliding_entropy.hpp"

namespace showme::infotheory {

struct WindowMeasures {
  double average_distance = 0.0;         // d_avg_ab
  double mutual_information_bits = 0.0;  // MI_ab, summed over the axes
};

// What a pair keeps of its own: the joint histograms and the distances of its window.
class JointWindow {
 public:
  // Throws showme::InvalidInputError for invalid parameters.
  explicit JointWindow(const InformationParameters& parameters);

  // Adds the frame both elements' windows took last and drops the one that falls out.
  void push(const ElementSample& a, const ElementSample& b);
  void clear();

  // The window holds window_size frames and both elements exist in every one of them.
  [[nodiscard]] bool complete() const;
  // Measures of the window (centre: the last frame pushed minus window_after()), with the
  // elements' windows `a` and `b` that were pushed alongside; nullopt when not complete.
  [[nodiscard]] std::optional<WindowMeasures> measures(const ElementWindow& a, const ElementWindow& b) const;

 private:
  struct Slot {
    bool present = false;
    std::array<Bin, 3> a_bins{};
    std::array<Bin, 3> b_bins{};
    double distance = 0.0;
  };

  InformationParameters parameters_;
  std::vector<Slot> slots_;                          // ring buffer indexed by frame modulo window_size
  std::vector<SlidingJointEntropy> axis_entropies_;  // one per parameters_.axes entry
  std::int64_t frames_pushed_ = 0;
  std::int64_t missing_in_window_ = 0;
};

// A pair on its own: the two elements' windows and their joint window.
class PairWindow {
 public:
  // Throws showme::InvalidInputError for invalid parameters.
  explicit PairWindow(const InformationParameters& parameters);

  // Adds the next frame (positions after gap filling; nullopt = element missing) and drops the
  // frame that falls out of the window. Throws showme::InvalidInputError for a NaN coordinate.
  void push(const std::optional<Eigen::Vector3d>& a, const std::optional<Eigen::Vector3d>& b);
  void clear();

  [[nodiscard]] bool complete() const { return joint_.complete(); }
  // Measures of the window (whose centre frame is the last pushed minus window_after()), or
  // nullopt when the window is not complete.
  [[nodiscard]] std::optional<WindowMeasures> measures() const { return joint_.measures(a_, b_); }

 private:
  ElementWindow a_;
  ElementWindow b_;
  JointWindow joint_;
};

}  // namespace showme::infotheory
