// The sliding window of one element's positions (docs/algorithm.md, "Sliding windows"): its
// coordinates quantized once per frame and its per-axis entropies, shared by every pair the
// element is part of.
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

// One frame of an element: absent, or its position and its bins along parameters.axes.
struct ElementSample {
  bool present = false;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::array<Bin, 3> bins{};
};

class ElementWindow {
 public:
  // Throws showme::InvalidInputError for invalid parameters.
  explicit ElementWindow(const InformationParameters& parameters);

  // Adds the next frame (after gap filling; nullopt = missing) and drops the one that falls out.
  // Throws showme::InvalidInputError for a non-finite coordinate.
  void push(const std::optional<Eigen::Vector3d>& position);
  void clear();

  // The frame pushed last.
  [[nodiscard]] const ElementSample& latest() const { return latest_; }
  // The window holds window_size frames and the element exists in every one of them.
  [[nodiscard]] bool complete() const;
  // Sum over the axes of the entropy of the window's positions (meaningful when complete()).
  [[nodiscard]] double entropy_sum_bits() const;

 private:
  InformationParameters parameters_;
  std::vector<ElementSample> slots_;  // ring buffer indexed by frame modulo window_size
  std::vector<SlidingEntropy> axis_entropies_;
  ElementSample latest_;
  std::int64_t frames_pushed_ = 0;
  std::int64_t missing_in_window_ = 0;
};

}  // namespace showme::infotheory
