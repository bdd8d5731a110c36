#include "showme/scene/interaction_signals.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <unordered_map>

#include "showme/core/error.hpp"
#include "showme/infotheory/co_information.hpp"

namespace showme::scene {
namespace {

Frame longest_track(const std::vector<infotheory::NamedTrack>& hands,
                    const std::vector<infotheory::NamedTrack>& objects) {
  std::size_t length = 0;
  for (const auto& track : hands) length = std::max(length, track.track.size());
  for (const auto& track : objects) length = std::max(length, track.track.size());
  return static_cast<Frame>(length);
}

std::optional<Pose> pose_at(const infotheory::Track& track, Frame frame) {
  if (frame < 0 || static_cast<std::size_t>(frame) >= track.size() || !track[static_cast<std::size_t>(frame)]) {
    return std::nullopt;
  }
  const auto& pose = *track[static_cast<std::size_t>(frame)];
  return Pose{pose.position, pose.orientation};
}

}  // namespace

InteractionSignals::InteractionSignals(std::vector<infotheory::NamedTrack> hands,
                                       std::vector<infotheory::NamedTrack> objects,
                                       const infotheory::InformationParameters& parameters)
    : parameters_(parameters), hands_(std::move(hands)), objects_(std::move(objects)) {
  frame_count_ = longest_track(hands_, objects_);
  rows_ = infotheory::compute_signals(hands_, objects_, parameters_);
  const auto frames = static_cast<std::size_t>(frame_count_);
  hand_object_.assign(hands_.size() * objects_.size(), Series(frames));
  object_object_.assign(objects_.size() * objects_.size(), Series(frames));
  std::unordered_map<std::string, std::size_t> hand_index;
  std::unordered_map<std::string, std::size_t> object_index;
  for (std::size_t i = 0; i < hands_.size(); ++i) hand_index[hands_[i].name] = i;
  for (std::size_t i = 0; i < objects_.size(); ++i) object_index[objects_[i].name] = i;
  for (const auto& row : rows_) {
    const PairMeasures measures{row.average_distance, row.mutual_information_bits, row.distance_entropy_bits};
    const auto frame = static_cast<std::size_t>(row.frame);
    if (const auto hand = hand_index.find(row.a); hand != hand_index.end()) {
      hand_object_[hand->second * objects_.size() + object_index.at(row.b)][frame] = measures;
    } else {
      object_object_[object_pair_index(object_index.at(row.a), object_index.at(row.b))][frame] = measures;
    }
  }
}

std::size_t InteractionSignals::object_pair_index(std::size_t a, std::size_t b) const {
  return std::min(a, b) * objects_.size() + std::max(a, b);
}

const std::optional<PairMeasures>& InteractionSignals::hand_object(std::size_t hand, std::size_t object,
                                                                   Frame frame) const {
  static const std::optional<PairMeasures> kNone;
  if (frame < 0 || frame >= frame_count_) return kNone;
  return hand_object_[hand * objects_.size() + object][static_cast<std::size_t>(frame)];
}

const std::optional<PairMeasures>& InteractionSignals::object_object(std::size_t a, std::size_t b, Frame frame) const {
  static const std::optional<PairMeasures> kNone;
  if (frame < 0 || frame >= frame_count_ || a == b) return kNone;
  return object_object_[object_pair_index(a, b)][static_cast<std::size_t>(frame)];
}

template <class Value>
Trend InteractionSignals::trend_of_series(const Series& series, Frame frame, Value value) const {
  const Frame length = parameters_.trend_length;
  std::vector<std::optional<double>> history;
  for (Frame j = std::max<Frame>(0, frame - length + 1); j <= frame && j < frame_count_; ++j) {
    const auto& measures = series[static_cast<std::size_t>(j)];
    history.push_back(measures ? std::optional<double>(value(*measures)) : std::nullopt);
  }
  return infotheory::trend_of(history, parameters_.trend_length);
}

Trend InteractionSignals::hand_object_mi_trend(std::size_t hand, std::size_t object, Frame frame) const {
  return trend_of_series(hand_object_[hand * objects_.size() + object], frame,
                         [](const PairMeasures& measures) { return measures.mutual_information_bits; });
}

Trend InteractionSignals::object_object_distance_entropy_trend(std::size_t a, std::size_t b, Frame frame) const {
  return trend_of_series(object_object_[object_pair_index(a, b)], frame,
                         [](const PairMeasures& measures) { return measures.distance_entropy_bits; });
}

std::optional<Eigen::Vector3d> InteractionSignals::object_displacement(std::size_t object, Frame frame) const {
  const auto start = object_pose(object, frame);
  const auto end = object_pose(object, frame + parameters_.window_after());
  if (!start || !end) return std::nullopt;
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
  for (const auto axis : parameters_.axes) {
    const auto i = static_cast<int>(axis);
    displacement[i] = end->position[i] - start->position[i];
  }
  return displacement;
}

std::optional<double> InteractionSignals::object_motion_extent(std::size_t object, Frame frame) const {
  const auto first = object_pose(object, frame - parameters_.window_before);
  if (!first) return std::nullopt;
  double extent = 0.0;
  for (Frame j = frame - parameters_.window_before; j <= frame + parameters_.window_after(); ++j) {
    const auto pose = object_pose(object, j);
    if (!pose) return std::nullopt;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    for (const auto axis : parameters_.axes) {
      const auto i = static_cast<int>(axis);
      offset[i] = pose->position[i] - first->position[i];
    }
    extent = std::max(extent, offset.norm());
  }
  return extent;
}

std::optional<double> InteractionSignals::co_information(std::span<const std::size_t> objects, Frame frame) const {
  std::vector<std::vector<Eigen::Vector3d>> windows(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    for (Frame j = frame - parameters_.window_before; j <= frame + parameters_.window_after(); ++j) {
      const auto pose = object_pose(objects[i], j);
      if (!pose) return std::nullopt;
      windows[i].push_back(pose->position);
    }
  }
  std::vector<std::span<const Eigen::Vector3d>> spans(windows.begin(), windows.end());
  return infotheory::co_information_bits(spans, parameters_);
}

std::optional<Pose> InteractionSignals::hand_pose(std::size_t hand, Frame frame) const {
  return pose_at(hands_[hand].track, frame);
}

std::optional<Pose> InteractionSignals::object_pose(std::size_t object, Frame frame) const {
  return pose_at(objects_[object].track, frame);
}

std::optional<Pose> InteractionSignals::pose_of(const std::string& element, Frame frame) const {
  for (const auto& hand : hands_) {
    if (hand.name == element) return pose_at(hand.track, frame);
  }
  for (const auto& object : objects_) {
    if (object.name == element) return pose_at(object.track, frame);
  }
  throw InvalidInputError(fmt::format("no element named '{}' in the scene", element));
}

}  // namespace showme::scene
