#include "showme/infotheory/pair_signal_stream.hpp"

#include "showme/core/error.hpp"

namespace showme::infotheory {

DistanceEntropyStream::DistanceEntropyStream(const InformationParameters& parameters)
    : parameters_((parameters.validate(), parameters)) {}

void DistanceEntropyStream::push(const std::optional<WindowMeasures>& measures) {
  if (finished_) {
    throw InvalidInputError("pair signals: frame pushed after the end of the stream");
  }
  const Frame frame = next_frame_++;
  latest_window_.reset();
  if (frame < parameters_.window_after()) {
    return;  // no window has closed yet
  }
  // The window now holds frames frame - window_size + 1 ... frame, i.e. it belongs to the
  // centre frame - window_after(); it exists only if it starts at frame 0 or later.
  latest_window_ = measures;
  decide(latest_window_);
}

PairSignalStream::PairSignalStream(const InformationParameters& parameters)
    : window_(parameters), signals_(parameters) {}

void PairSignalStream::push(const std::optional<Eigen::Vector3d>& a, const std::optional<Eigen::Vector3d>& b) {
  window_.push(a, b);
  signals_.push(window_.measures());
}

std::optional<Frame> DistanceEntropyStream::latest_window_frame() const {
  if (next_frame_ <= parameters_.window_after()) {
    return std::nullopt;
  }
  return next_frame_ - 1 - parameters_.window_after();
}

void DistanceEntropyStream::decide(std::optional<WindowMeasures> measures) {
  Decided decided{measures, 0};
  if (measures) {
    decided.distance_bin = quantize(measures->average_distance, parameters_.quantum);
    distance_entropy_.add(decided.distance_bin);
  }
  decided_.push_back(decided);
  const Frame decided_frame = first_decided_frame_ + static_cast<Frame>(decided_.size()) - 1;
  // The h_d window of centre c ends at c + window_after(); it is complete now.
  const Frame centre = decided_frame - parameters_.window_after();
  if (centre >= 0) {
    advance_distance_window(centre);
  }
}

void DistanceEntropyStream::advance_distance_window(Frame centre) {
  // Drop the frame just before the h_d window of centre, and everything older that no window
  // needs any more.
  const Frame window_start = centre - parameters_.window_before;
  while (first_decided_frame_ < window_start) {
    if (decided_.front().measures) distance_entropy_.remove(decided_.front().distance_bin);
    decided_.pop_front();
    ++first_decided_frame_;
  }
  const auto& own = decided_[static_cast<std::size_t>(centre - first_decided_frame_)].measures;
  if (own) {
    ready_.push_back(PairSignal{centre, own->average_distance, own->mutual_information_bits,
                                distance_entropy_.entropy_bits(parameters_.estimator)});
  }
}

void DistanceEntropyStream::finish() {
  if (finished_) {
    return;
  }
  finished_ = true;
  // Frames whose window would reach past the last frame have no measures; the h_d windows of
  // the remaining centres simply lack them.
  while (first_decided_frame_ + static_cast<Frame>(decided_.size()) < next_frame_) {
    decided_.push_back(Decided{});
    const Frame decided_frame = first_decided_frame_ + static_cast<Frame>(decided_.size()) - 1;
    const Frame centre = decided_frame - parameters_.window_after();
    if (centre >= 0) {
      advance_distance_window(centre);
    }
  }
  latest_window_.reset();
}

std::vector<PairSignal> DistanceEntropyStream::take_ready() {
  std::vector<PairSignal> ready;
  ready.swap(ready_);
  return ready;
}

}  // namespace showme::infotheory
