#include "showme/infotheory/element_window.hpp"

#include <string>

#include "showme/core/error.hpp"

namespace showme::infotheory {

ElementWindow::ElementWindow(const InformationParameters& parameters)
    : parameters_((parameters.validate(), parameters)),
      slots_(static_cast<std::size_t>(parameters.window_size)),
      axis_entropies_(parameters.axes.size()) {}

void ElementWindow::push(const std::optional<Eigen::Vector3d>& position) {
  ElementSample sample;
  if (position) {
    if (!position->allFinite()) {
      throw InvalidInputError("element window: non-finite position at frame " + std::to_string(frames_pushed_));
    }
    sample.present = true;
    sample.position = *position;
    for (std::size_t i = 0; i < parameters_.axes.size(); ++i) {
      sample.bins[i] = quantize((*position)[static_cast<Eigen::Index>(parameters_.axes[i])], parameters_.quantum);
    }
  }
  const auto size = static_cast<std::int64_t>(slots_.size());
  ElementSample& place = slots_[static_cast<std::size_t>(frames_pushed_ % size)];
  if (frames_pushed_ >= size) {
    if (place.present) {
      for (std::size_t i = 0; i < axis_entropies_.size(); ++i) axis_entropies_[i].remove(place.bins[i]);
    } else {
      --missing_in_window_;
    }
  }
  place = sample;
  if (sample.present) {
    for (std::size_t i = 0; i < axis_entropies_.size(); ++i) axis_entropies_[i].add(sample.bins[i]);
  } else {
    ++missing_in_window_;
  }
  latest_ = sample;
  ++frames_pushed_;
}

void ElementWindow::clear() {
  for (ElementSample& slot : slots_) slot = ElementSample{};
  for (SlidingEntropy& entropy : axis_entropies_) entropy.clear();
  latest_ = ElementSample{};
  frames_pushed_ = 0;
  missing_in_window_ = 0;
}

bool ElementWindow::complete() const {
  return frames_pushed_ >= static_cast<std::int64_t>(slots_.size()) && missing_in_window_ == 0;
}

double ElementWindow::entropy_sum_bits() const {
  double sum = 0.0;
  for (const SlidingEntropy& entropy : axis_entropies_) sum += entropy.entropy_bits(parameters_.estimator);
  return sum;
}

}  // namespace showme::infotheory
