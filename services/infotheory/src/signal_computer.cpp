#include "showme/infotheory/signal_computer.hpp"

#include <algorithm>
#include <iterator>
#include <set>
#include <string>
#include <utility>

#include "showme/core/error.hpp"
#include "showme/infotheory/element_measures.hpp"
#include "showme/infotheory/entropy.hpp"
#include "showme/infotheory/mutual_information.hpp"

namespace showme::infotheory {

namespace {

std::vector<std::string> names_of(std::span<const NamedTrack> tracks) {
  std::vector<std::string> names;
  names.reserve(tracks.size());
  for (const NamedTrack& track : tracks) {
    names.push_back(track.name);
  }
  return names;
}

std::size_t frame_count(std::span<const NamedTrack> hands, std::span<const NamedTrack> objects) {
  std::size_t count = 0;
  for (const auto tracks : {hands, objects}) {
    for (const NamedTrack& track : tracks) {
      count = std::max(count, track.track.size());
    }
  }
  return count;
}

std::optional<Eigen::Vector3d> position_at(const Track& track, std::size_t frame) {
  if (frame >= track.size() || !track[frame]) {
    return std::nullopt;
  }
  return track[frame]->position;
}

const NamedTrack& first_of(const ElementPair& pair, std::span<const NamedTrack> hands,
                           std::span<const NamedTrack> objects) {
  return pair.kind == PairKind::kHO ? hands[pair.a_index] : objects[pair.a_index];
}

}  // namespace

std::vector<ElementPair> signal_pairs(std::span<const std::string> hands, std::span<const std::string> objects) {
  std::vector<ElementPair> pairs;
  for (std::size_t h = 0; h < hands.size(); ++h) {
    for (std::size_t o = 0; o < objects.size(); ++o) {
      pairs.push_back(ElementPair{PairKind::kHO, h, o, hands[h], objects[o]});
    }
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    for (std::size_t j = i + 1; j < objects.size(); ++j) {
      // The measures are symmetric; only the written names follow the golden file's order.
      auto [a, b] = std::minmax(objects[i], objects[j]);
      pairs.push_back(ElementPair{PairKind::kOO, i, j, a, b});
    }
  }
  return pairs;
}

SignalComputer::SignalComputer(std::vector<std::string> hands, std::vector<std::string> objects,
                               const InformationParameters& parameters)
    : pairs_(signal_pairs(hands, objects)), hand_count_(hands.size()), object_count_(objects.size()) {
  parameters.validate();
  std::set<std::string> seen;
  for (const auto* names : {&hands, &objects}) {
    for (const std::string& name : *names) {
      if (!seen.insert(name).second) {
        throw InvalidInputError("signals: element name '" + name + "' appears twice");
      }
    }
  }
  hand_windows_.assign(hand_count_, ElementWindow(parameters));
  object_windows_.assign(object_count_, ElementWindow(parameters));
  joint_windows_.assign(pairs_.size(), JointWindow(parameters));
  streams_.assign(pairs_.size(), DistanceEntropyStream(parameters));
}

void SignalComputer::push(std::span<const std::optional<Eigen::Vector3d>> hand_positions,
                          std::span<const std::optional<Eigen::Vector3d>> object_positions) {
  if (hand_positions.size() != hand_count_ || object_positions.size() != object_count_) {
    throw InvalidInputError("signals: frame " + std::to_string(next_frame_) + " has " +
                            std::to_string(hand_positions.size()) + " hands and " +
                            std::to_string(object_positions.size()) + " objects, expected " +
                            std::to_string(hand_count_) + " and " + std::to_string(object_count_));
  }
  for (std::size_t h = 0; h < hand_count_; ++h) hand_windows_[h].push(hand_positions[h]);
  for (std::size_t o = 0; o < object_count_; ++o) object_windows_[o].push(object_positions[o]);
  for (std::size_t i = 0; i < pairs_.size(); ++i) {
    const ElementPair& pair = pairs_[i];
    const ElementWindow& a = pair.kind == PairKind::kHO ? hand_windows_[pair.a_index] : object_windows_[pair.a_index];
    const ElementWindow& b = object_windows_[pair.b_index];
    joint_windows_[i].push(a.latest(), b.latest());
    streams_[i].push(joint_windows_[i].measures(a, b));
  }
  ++next_frame_;
}

void SignalComputer::finish() {
  for (DistanceEntropyStream& stream : streams_) {
    stream.finish();
  }
}

std::vector<SignalRow> SignalComputer::take_ready() {
  std::vector<SignalRow> rows;
  take_ready(rows);
  return rows;
}

void SignalComputer::take_ready(std::vector<SignalRow>& rows) {
  const std::size_t first = rows.size();
  for (std::size_t i = 0; i < streams_.size(); ++i) {
    for (const PairSignal& signal : streams_[i].ready()) {
      rows.push_back(SignalRow{signal.frame, pairs_[i].a, pairs_[i].b, signal.average_distance,
                               signal.mutual_information_bits, signal.distance_entropy_bits});
    }
    streams_[i].clear_ready();
  }
  // Each pair's rows are already in frame order, so a stable sort keeps pairs() order per frame;
  // while streaming, every pair yields the same single frame and there is nothing to sort.
  const auto by_frame = [](const SignalRow& x, const SignalRow& y) { return x.frame < y.frame; };
  const auto begin = rows.begin() + static_cast<std::ptrdiff_t>(first);
  if (!std::is_sorted(begin, rows.end(), by_frame)) std::stable_sort(begin, rows.end(), by_frame);
}

std::optional<WindowMeasures> SignalComputer::latest_window(std::size_t pair_index) const {
  return streams_.at(pair_index).latest_window();
}

std::optional<Frame> SignalComputer::latest_window_frame() const {
  return streams_.empty() ? std::nullopt : streams_.front().latest_window_frame();
}

std::vector<SignalRow> compute_signals(std::span<const NamedTrack> hands, std::span<const NamedTrack> objects,
                                       const InformationParameters& parameters) {
  SignalComputer computer(names_of(hands), names_of(objects), parameters);
  const std::size_t frames = frame_count(hands, objects);
  std::vector<std::optional<Eigen::Vector3d>> hand_positions(hands.size());
  std::vector<std::optional<Eigen::Vector3d>> object_positions(objects.size());
  std::vector<SignalRow> rows;
  const auto collect = [&rows, &computer] { computer.take_ready(rows); };
  for (std::size_t frame = 0; frame < frames; ++frame) {
    for (std::size_t h = 0; h < hands.size(); ++h) {
      hand_positions[h] = position_at(hands[h].track, frame);
    }
    for (std::size_t o = 0; o < objects.size(); ++o) {
      object_positions[o] = position_at(objects[o].track, frame);
    }
    computer.push(hand_positions, object_positions);
    collect();
  }
  computer.finish();
  collect();
  return rows;
}

std::vector<SignalRow> compute_signals_direct(std::span<const NamedTrack> hands, std::span<const NamedTrack> objects,
                                              const InformationParameters& parameters) {
  parameters.validate();
  if (parameters.estimator != EntropyEstimator::kPlugIn) {
    throw InvalidInputError("signals: the direct recomputation is the plug-in estimate only");
  }
  const auto frames = static_cast<Frame>(frame_count(hands, objects));
  const Frame before = parameters.window_before;
  const Frame after = parameters.window_after();
  const std::vector<ElementPair> pairs = signal_pairs(names_of(hands), names_of(objects));

  // measures[p][k] for every pair p and frame k, each window gathered and measured afresh.
  std::vector<std::vector<std::optional<WindowMeasures>>> measures(pairs.size());
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const Track& a = first_of(pairs[p], hands, objects).track;
    const Track& b = objects[pairs[p].b_index].track;
    measures[p].resize(static_cast<std::size_t>(frames));
    for (Frame k = before; k + after < frames; ++k) {
      std::vector<Eigen::Vector3d> a_window;
      std::vector<Eigen::Vector3d> b_window;
      for (Frame j = k - before; j <= k + after; ++j) {
        const auto a_position = position_at(a, static_cast<std::size_t>(j));
        const auto b_position = position_at(b, static_cast<std::size_t>(j));
        if (!a_position || !b_position) {
          break;
        }
        a_window.push_back(*a_position);
        b_window.push_back(*b_position);
      }
      if (a_window.size() != static_cast<std::size_t>(parameters.window_size)) {
        continue;
      }
      measures[p][static_cast<std::size_t>(k)] = WindowMeasures{
          average_distance(a_window, b_window, parameters), mutual_information_bits(a_window, b_window, parameters)};
    }
  }

  std::vector<SignalRow> rows;
  for (Frame k = 0; k < frames; ++k) {
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const auto& own = measures[p][static_cast<std::size_t>(k)];
      if (!own) {
        continue;
      }
      std::vector<Bin> distance_bins;
      for (Frame j = std::max<Frame>(0, k - before); j <= std::min(frames - 1, k + after); ++j) {
        if (const auto& other = measures[p][static_cast<std::size_t>(j)]) {
          distance_bins.push_back(quantize(other->average_distance, parameters.quantum));
        }
      }
      rows.push_back(SignalRow{k, pairs[p].a, pairs[p].b, own->average_distance, own->mutual_information_bits,
                               entropy_bits(distance_bins)});
    }
  }
  return rows;
}

}  // namespace showme::infotheory
