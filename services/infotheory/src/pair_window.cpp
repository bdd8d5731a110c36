#include "showme/infotheory/pair_window.hpp"

#include "showme/infotheory/element_measures.hpp"
#include "showme/infotheory/mutual_information.hpp"

namespace showme::infotheory {

JointWindow::JointWindow(const InformationParameters& parameters)
    : parameters_((parameters.validate(), parameters)),
      slots_(static_cast<std::size_t>(parameters.window_size)),
      axis_entropies_(parameters.axes.size()) {}

void JointWindow::push(const ElementSample& a, const ElementSample& b) {
  Slot slot;
  if (a.present && b.present) {
    slot.present = true;
    slot.a_bins = a.bins;
    slot.b_bins = b.bins;
    slot.distance = axis_distance(a.position, b.position, parameters_.axes);
  }
  const auto size = static_cast<std::int64_t>(slots_.size());
  Slot& place = slots_[static_cast<std::size_t>(frames_pushed_ % size)];
  if (frames_pushed_ >= size) {
    if (place.present) {
      for (std::size_t i = 0; i < axis_entropies_.size(); ++i)
        axis_entropies_[i].remove(place.a_bins[i], place.b_bins[i]);
    } else {
      --missing_in_window_;
    }
  }
  place = slot;
  if (slot.present) {
    for (std::size_t i = 0; i < axis_entropies_.size(); ++i) axis_entropies_[i].add(slot.a_bins[i], slot.b_bins[i]);
  } else {
    ++missing_in_window_;
  }
  ++frames_pushed_;
}

void JointWindow::clear() {
  for (Slot& slot : slots_) slot = Slot{};
  for (SlidingJointEntropy& entropy : axis_entropies_) entropy.clear();
  frames_pushed_ = 0;
  missing_in_window_ = 0;
}

bool JointWindow::complete() const {
  return frames_pushed_ >= static_cast<std::int64_t>(slots_.size()) && missing_in_window_ == 0;
}

std::optional<WindowMeasures> JointWindow::measures(const ElementWindow& a, const ElementWindow& b) const {
  if (!complete()) return std::nullopt;
  WindowMeasures measures;
  double joint = 0.0;
  for (const SlidingJointEntropy& entropy : axis_entropies_) joint += entropy.entropy_bits(parameters_.estimator);
  // Both elements exist in every frame of a complete joint window, so their own windows hold
  // exactly these frames and their entropies are the marginals of this pair.
  measures.mutual_information_bits = mutual_information_of_entropies(a.entropy_sum_bits(), b.entropy_sum_bits(), joint);
  // Summed afresh, oldest frame first, rather than kept as a running sum: a running sum drifts
  // by ulps, and an ulp across a bin edge would change h_d (measured: a compensated running sum
  // is no faster here). The oldest frame sits where the next push will go; walking the ring from
  // there in two runs keeps the order without a division.
  const auto oldest = static_cast<std::size_t>(frames_pushed_ % static_cast<std::int64_t>(slots_.size()));
  double sum = 0.0;
  for (std::size_t i = oldest; i < slots_.size(); ++i) sum += slots_[i].distance;
  for (std::size_t i = 0; i < oldest; ++i) sum += slots_[i].distance;
  measures.average_distance = sum / static_cast<double>(slots_.size());
  return measures;
}

PairWindow::PairWindow(const InformationParameters& parameters) : a_(parameters), b_(parameters), joint_(parameters) {}

void PairWindow::push(const std::optional<Eigen::Vector3d>& a, const std::optional<Eigen::Vector3d>& b) {
  a_.push(a);
  b_.push(b);
  joint_.push(a_.latest(), b_.latest());
}

void PairWindow::clear() {
  a_.clear();
  b_.clear();
  joint_.clear();
}

}  // namespace showme::infotheory
