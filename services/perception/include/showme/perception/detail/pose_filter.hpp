// The temporal filter of perception (TemporalFilterOptions): a one-euro filter (Casiez, Roussel
// and Vogel, CHI 2012) on an element's position and orientation. The cut-off frequency follows
// the filtered speed, so a still marker's jitter is smoothed hard and a moving one lags little.
#pragma once

#include <cstdint>
#include <optional>

#include "showme/core/pose.hpp"

namespace showme::perception {
struct TemporalFilterOptions;
}

namespace showme::perception::detail {

class PoseFilter {
 public:
  explicit PoseFilter(const TemporalFilterOptions& options);

  // The filtered pose of a detection at `frame`, `time_s`. A gap of more than max_gap_frames
  // since the last detection (or time going backwards) restarts the filter at this pose.
  [[nodiscard]] Pose filter(const Pose& measured, std::int64_t frame, double time_s);

 private:
  double min_cutoff_hz_;
  double position_beta_;
  double orientation_beta_;
  double derivative_cutoff_hz_;
  int max_gap_frames_;
  std::optional<std::int64_t> last_frame_;
  double last_time_s_{0.0};
  Pose pose_;                                                  // filtered
  Eigen::Vector3d velocity_{Eigen::Vector3d::Zero()};          // filtered, m/s
  Eigen::Vector3d angular_velocity_{Eigen::Vector3d::Zero()};  // filtered, rad/s
};

}  // namespace showme::perception::detail
