// The rows of signals.csv (docs/formats.md; docs/algorithm.md, "Distances") for a whole stream:
// d_avg, MI and h_d of every hand–object (HO) and object–object (OO) pair at every frame whose
// window is complete.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/pair_signal_stream.hpp"
#include "showme/infotheory/pair_window.hpp"
#include "showme/infotheory/track.hpp"

namespace showme::infotheory {

enum class PairKind : std::uint8_t { kHO, kOO };

struct ElementPair {
  PairKind kind = PairKind::kHO;
  std::size_t a_index = 0;  // into the hands (HO) or objects (OO)
  std::size_t b_index = 0;  // into the objects
  std::string a;
  std::string b;
};

// HO pairs: every hand with every object, hand first, in scene order. OO pairs: every unordered
// pair of objects in scene order (i < j), each written with the name that sorts first as a, as
// the golden signals.csv does.
[[nodiscard]] std::vector<ElementPair> signal_pairs(std::span<const std::string> hands,
                                                    std::span<const std::string> objects);

struct NamedTrack {
  std::string name;
  Track track;  // after gap filling
};

struct SignalRow {
  Frame frame = 0;
  std::string a;
  std::string b;
  double average_distance = 0.0;
  double mutual_information_bits = 0.0;
  double distance_entropy_bits = 0.0;
};

// Streaming form over every pair of a scene: push all elements' positions frame by frame.
class SignalComputer {
 public:
  // Throws showme::InvalidInputError for invalid parameters or duplicate element names.
  SignalComputer(std::vector<std::string> hands, std::vector<std::string> objects,
                 const InformationParameters& parameters);

  // Positions (after gap filling) of frame next_frame(), in the constructor's element order;
  // nullopt = missing. Throws showme::InvalidInputError for wrong sizes or NaN coordinates.
  void push(std::span<const std::optional<Eigen::Vector3d>> hand_positions,
            std::span<const std::optional<Eigen::Vector3d>> object_positions);
  void finish();

  // Rows that became final since the last call, ordered by frame, then in pairs() order.
  [[nodiscard]] std::vector<SignalRow> take_ready();
  // The same rows appended to `rows`, so that a caller draining every frame allocates nothing.
  void take_ready(std::vector<SignalRow>& rows);
  // d_avg and MI of the frame whose window closed with the last push, per pair.
  [[nodiscard]] std::optional<WindowMeasures> latest_window(std::size_t pair_index) const;
  [[nodiscard]] std::optional<Frame> latest_window_frame() const;

  [[nodiscard]] const std::vector<ElementPair>& pairs() const { return pairs_; }
  [[nodiscard]] Frame next_frame() const { return next_frame_; }

 private:
  std::vector<ElementPair> pairs_;
  // Each element's window is shared by all its pairs: its coordinates are quantized and its
  // entropies updated once per frame, not once per pair.
  std::vector<ElementWindow> hand_windows_;
  std::vector<ElementWindow> object_windows_;
  std::vector<JointWindow> joint_windows_;
  std::vector<DistanceEntropyStream> streams_;
  std::size_t hand_count_;
  std::size_t object_count_;
  Frame next_frame_ = 0;
};

// All rows ordered by frame, then in signal_pairs order; built on PairSignalStream. The stream
// spans frames 0 ... (longest track length - 1). Throws showme::InvalidInputError for invalid
// parameters or a non-finite position.
[[nodiscard]] std::vector<SignalRow> compute_signals(std::span<const NamedTrack> hands,
                                                     std::span<const NamedTrack> objects,
                                                     const InformationParameters& parameters);

// The same rows computed from scratch for every frame (no sliding state): the reference.
[[nodiscard]] std::vector<SignalRow> compute_signals_direct(std::span<const NamedTrack> hands,
                                                            std::span<const NamedTrack> objects,
                                                            const InformationParameters& parameters);

}  // namespace showme::infotheory
