// Streaming computation of one pair's signals.csv values (d_avg, MI, h_d per frame: docs/algorithm.md,
// "Distances"),
// for consumers that see the pose stream frame by frame, in order.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/pair_window.hpp"
#include "showme/infotheory/quantization.hpp"
#include "showme/infotheory/sliding_entropy.hpp"

namespace showme::infotheory {

struct PairSignal {
  Frame frame = 0;
  double average_distance = 0.0;         // d_avg_ab(frame)
  double mutual_information_bits = 0.0;  // MI_ab(frame)
  double distance_entropy_bits = 0.0;    // h_d_ab(frame)
};

// From each frame's window measures to complete rows: h_d is the entropy of the d_avg values of
// a window of frames. Latency: d_avg and MI of frame k are known when frame k + window_after()
// arrives (see latest_window()); h_d(k) needs d_avg up to frame k + window_after(), whose own
// window ends at frame k + 2 * window_after(), so complete rows come out that much later, or at
// finish().
class DistanceEntropyStream {
 public:
  // Throws showme::InvalidInputError for invalid parameters.
  explicit DistanceEntropyStream(const InformationParameters& parameters);

  // Frame next_frame() has arrived; `measures` are those of the window that closed with it
  // (nullopt when it is not complete, or no window has closed yet). Throws
  // showme::InvalidInputError after finish().
  void push(const std::optional<WindowMeasures>& measures);
  // End of the stream: windows reaching past the last frame do not exist.
  void finish();

  // Frame whose window closed with the last push and its measures (nullopt if it has none).
  [[nodiscard]] std::optional<Frame> latest_window_frame() const;
  [[nodiscard]] std::optional<WindowMeasures> latest_window() const { return latest_window_; }

  // Rows that became final since the last call, oldest first.
  [[nodiscard]] std::vector<PairSignal> take_ready();
  // The same rows without handing over the buffer: read ready(), then clear_ready(), so that a
  // caller draining every frame reuses one allocation.
  [[nodiscard]] std::span<const PairSignal> ready() const { return ready_; }
  void clear_ready() { ready_.clear(); }

  [[nodiscard]] Frame next_frame() const { return next_frame_; }

 private:
  void decide(std::optional<WindowMeasures> measures);
  void advance_distance_window(Frame centre);

  InformationParameters parameters_;
  Frame next_frame_ = 0;
  bool finished_ = false;
  std::optional<WindowMeasures> latest_window_;
  struct Decided {
    std::optional<WindowMeasures> measures;
    Bin distance_bin = 0;  // of measures->average_distance, kept for when it leaves the h_d window
  };
  // Decided measures of frames first_decided_frame_ ... (kept as long as an h_d window needs them)
  std::deque<Decided> decided_;
  Frame first_decided_frame_ = 0;
  SlidingEntropy distance_entropy_;
  std::vector<PairSignal> ready_;
};

// One pair on its own: its windows and its rows.
class PairSignalStream {
 public:
  // Throws showme::InvalidInputError for invalid parameters.
  explicit PairSignalStream(const InformationParameters& parameters);

  // Adds frame next_frame(); nullopt = element missing after gap filling. Throws
  // showme::InvalidInputError for a NaN coordinate or a push after finish().
  void push(const std::optional<Eigen::Vector3d>& a, const std::optional<Eigen::Vector3d>& b);
  void finish() { signals_.finish(); }

  [[nodiscard]] std::optional<Frame> latest_window_frame() const { return signals_.latest_window_frame(); }
  [[nodiscard]] std::optional<WindowMeasures> latest_window() const { return signals_.latest_window(); }
  [[nodiscard]] std::vector<PairSignal> take_ready() { return signals_.take_ready(); }
  [[nodiscard]] std::span<const PairSignal> ready() const { return signals_.ready(); }
  void clear_ready() { signals_.clear_ready(); }
  [[nodiscard]] Frame next_frame() const { return signals_.next_frame(); }

 private:
  PairWindow window_;
  DistanceEntropyStream signals_;
};

}  // namespace showme::infotheory
