#include "showme/infotheory/pair_window.hpp"

#include <string>

#include "showme/core/error.hpp"
#include "showme/infotheory/element_measures.hpp"

namespace showme::infotheory {

PairWindow::PairWindow(const InformationParameters& parameters)
    : parameters_((parameters.validate(), parameters)),
      slots_(static_cast<std::size_t>(parameters.window_size)),
      axis_entropies_(parameters.axes.size()) {}

void PairWindow::push(const std::optional<Eigen::Vector3d>& a,
                      const std::optional<Eigen::Vector3d>& b) {
  Slot slot;
  if (a && b) {
    if (!a->allFinite() || !b->allFinite()) {
      throw InvalidInputError("pair window: non-finite position at frame " +
                              std::to_string(frames_pushed_));
    }
    slot.present = true;
    for (std::size_t i = 0; i < parameters_.axes.size(); ++i) {
      const auto axis = static_cast<Eigen::Index>(parameters_.axes[i]);
      slot.a_bins[i] = quantize((*a)[axis], parameters_.quantum);
      slot.b_bins[i] = quantize((*b)[axis], parameters_.quantum);
    }
    slot.distance = axis_distance(*a, *b, parameters_.axes);
  }

  const auto size = static_cast<std::int64_t>(slots_.size());
  Slot& place = slots_[static_cast<std::size_t>(frames_pushed_ % size)];
  if (frames_pushed_ >= size) {
    leave(place);
  }
  place = slot;
  enter(place);
  ++frames_pushed_;
}

void PairWindow::enter(const Slot& slot) {
  if (!slot.present) {
    ++missing_in_window_;
    return;
  }
  for (std::size_t i = 0; i < axis_entropies_.size(); ++i) {
    axis_entropies_[i].a.add(slot.a_bins[i]);
    axis_entropies_[i].b.add(slot.b_bins[i]);
    axis_entropies_[i].joint.add(slot.a_bins[i], slot.b_bins[i]);
  }
}

void PairWindow::leave(const Slot& slot) {
  if (!slot.present) {
    --missing_in_window_;
    return;
  }
  for (std::size_t i = 0; i < axis_entropies_.size(); ++i) {
    axis_entropies_[i].a.remove(slot.a_bins[i]);
    axis_entropies_[i].b.remove(slot.b_bins[i]);
    axis_entropies_[i].joint.remove(slot.a_bins[i], slot.b_bins[i]);
  }
}

void PairWindow::clear() {
  for (Slot& slot : slots_) {
    slot = Slot{};
  }
  for (AxisEntropies& entropies : axis_entropies_) {
    entropies.a.clear();
    entropies.b.clear();
    entropies.joint.clear();
  }
  frames_pushed_ = 0;
  missing_in_window_ = 0;
}

bool PairWindow::complete() const {
  return frames_pushed_ >= static_cast<std::int64_t>(slots_.size()) && missing_in_window_ == 0;
}

std::optional<WindowMeasures> PairWindow::measures() const {
  if (!complete()) {
    return std::nullopt;
  }
  WindowMeasures measures;
  for (const AxisEntropies& entropies : axis_entropies_) {
    measures.mutual_information_bits +=
        entropies.a.entropy_bits() + entropies.b.entropy_bits() - entropies.joint.entropy_bits();
  }
  // Summed afresh, oldest frame first, rather than kept as a running sum: a running sum drifts
  // by ulps, and an ulp across a bin edge would change h_d. Forty additions are cheap.
  const auto size = static_cast<std::int64_t>(slots_.size());
  double sum = 0.0;
  for (std::int64_t frame = frames_pushed_ - size; frame < frames_pushed_; ++frame) {
    sum += slots_[static_cast<std::size_t>(frame % size)].distance;
  }
  measures.average_distance = sum / static_cast<double>(size);
  return measures;
}

}  // namespace showme::infotheory
