// What the camera adds to the true poses: Gaussian position noise and missed detections, drawn
// from a random stream of their own so the noise-free demonstration is the same at every level.
#pragma once

#include <cstdint>

#include "showme/core/pose_stream.hpp"

namespace showme::dataset {

struct SensorNoise {
  double sigma_m{0.0};
  double dropout_rate{0.0};
  std::uint64_t seed{0};
  // Long occlusions (a marker under a hand or an arm): per element and frame, the chance that one
  // starts, and its length in frames.
  double occlusion_rate{0.0};
  int occlusion_min_frames{15};
  int occlusion_max_frames{40};
};

// Each coordinate of each kept row gets N(0, sigma²). Rows are removed per element by a process
// whose long-run fraction is the dropout rate: half the losses single frames, half bursts of
// 2–8 frames (a marker turned away or occluded for a moment). Occlusions, when asked for, come
// from a random stream of their own, so that they leave the noise and dropouts as they were.
[[nodiscard]] PoseStream apply_sensor_noise(const PoseStream& stream, const SensorNoise& noise);

}  // namespace showme::dataset
