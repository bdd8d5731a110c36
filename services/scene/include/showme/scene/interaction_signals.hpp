// Everything the scene-graph decisions look at (docs/algorithm.md, "Scene graphs"), for one whole
// demonstration: the measures of every pair at every frame, their trends, the objects' displacements over
// the window's second half, co-information of several objects, and every element's pose.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "showme/core/pose.hpp"
#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/signal_computer.hpp"
#include "showme/infotheory/trend.hpp"

namespace showme::scene {

using infotheory::Frame;
using infotheory::Trend;

struct PairMeasures {
  double average_distance{0.0};
  double mutual_information_bits{0.0};
  double distance_entropy_bits{0.0};
};

class InteractionSignals {
 public:
  // Tracks are after gap filling, indexed by frame; hands and objects in scene order.
  InteractionSignals(std::vector<infotheory::NamedTrack> hands, std::vector<infotheory::NamedTrack> objects,
                     const infotheory::InformationParameters& parameters);

  [[nodiscard]] Frame frame_count() const noexcept { return frame_count_; }
  [[nodiscard]] std::size_t hand_count() const noexcept { return hands_.size(); }
  [[nodiscard]] std::size_t object_count() const noexcept { return objects_.size(); }
  [[nodiscard]] const std::string& hand_name(std::size_t hand) const { return hands_[hand].name; }
  [[nodiscard]] const std::string& object_name(std::size_t object) const { return objects_[object].name; }

  [[nodiscard]] const std::optional<PairMeasures>& hand_object(std::size_t hand, std::size_t object, Frame frame) const;
  [[nodiscard]] const std::optional<PairMeasures>& object_object(std::size_t a, std::size_t b, Frame frame) const;
  // Trend of MI_ho and of h_d_oo at `frame` over the last trend_length values
  // (docs/algorithm.md, "Trends").
  [[nodiscard]] Trend hand_object_mi_trend(std::size_t hand, std::size_t object, Frame frame) const;
  [[nodiscard]] Trend object_object_distance_entropy_trend(std::size_t a, std::size_t b, Frame frame) const;

  // p(k + window_after) - p(k) over the axes A, when both positions exist.
  [[nodiscard]] std::optional<Eigen::Vector3d> object_displacement(std::size_t object, Frame frame) const;
  // Largest distance (axes A) of the object's positions over the window of `frame` from their
  // first one: how far it moved, if it did.
  [[nodiscard]] std::optional<double> object_motion_extent(std::size_t object, Frame frame) const;
  // Co-information of the objects' positions over the window of `frame`, when it is complete.
  [[nodiscard]] std::optional<double> co_information(std::span<const std::size_t> objects, Frame frame) const;

  [[nodiscard]] std::optional<Pose> hand_pose(std::size_t hand, Frame frame) const;
  [[nodiscard]] std::optional<Pose> object_pose(std::size_t object, Frame frame) const;
  [[nodiscard]] std::optional<Pose> pose_of(const std::string& element, Frame frame) const;

  // The rows of signals.csv, ordered by frame, then by pair.
  [[nodiscard]] const std::vector<infotheory::SignalRow>& rows() const noexcept { return rows_; }
  [[nodiscard]] const infotheory::InformationParameters& parameters() const noexcept { return parameters_; }

 private:
  using Series = std::vector<std::optional<PairMeasures>>;  // indexed by frame
  [[nodiscard]] std::size_t object_pair_index(std::size_t a, std::size_t b) const;
  template <class Value>
  [[nodiscard]] Trend trend_of_series(const Series& series, Frame frame, Value value) const;

  infotheory::InformationParameters parameters_;
  std::vector<infotheory::NamedTrack> hands_;
  std::vector<infotheory::NamedTrack> objects_;
  Frame frame_count_{0};
  std::vector<infotheory::SignalRow> rows_;
  std::vector<Series> hand_object_;    // hand * object_count + object
  std::vector<Series> object_object_;  // upper triangle, see object_pair_index
};

}  // namespace showme::scene
