#include "showme/dataset/sensor_noise.hpp"

#include <fmt/format.h>

#include <bit>
#include <map>
#include <string>

#include "random_stream.hpp"
#include "showme/core/error.hpp"

namespace showme::dataset {
namespace {

constexpr int kLongestBurst = 8;
// Mean loss length: half single frames, half uniform over 2..kLongestBurst.
constexpr double kMeanLossLength = 0.5 * 1.0 + 0.5 * (2.0 + kLongestBurst) / 2.0;

}  // namespace

PoseStream apply_sensor_noise(const PoseStream& stream, const SensorNoise& noise) {
  if (noise.sigma_m == 0.0 && noise.dropout_rate == 0.0 && noise.occlusion_rate == 0.0) return stream;
  if (noise.occlusion_rate > 0.0 &&
      (noise.occlusion_min_frames < 1 || noise.occlusion_max_frames < noise.occlusion_min_frames)) {
    throw InvalidInputError(fmt::format("sensor noise: occlusions of {} to {} frames", noise.occlusion_min_frames,
                                        noise.occlusion_max_frames));
  }
  RandomStream occlusions(mix_seed({noise.seed, std::bit_cast<std::uint64_t>(noise.occlusion_rate), 0x0CC1ULL}));
  std::map<std::string, int> frames_left_occluded;
  RandomStream random(mix_seed({noise.seed, std::bit_cast<std::uint64_t>(noise.sigma_m),
                                std::bit_cast<std::uint64_t>(noise.dropout_rate), 0x7015EULL}));
  // A loss starts in a detected frame with this probability, so that on average
  // p * L / (1 + p * L) of the rows are lost.
  const double start_probability =
      noise.dropout_rate <= 0.0 ? 0.0 : noise.dropout_rate / (kMeanLossLength * (1.0 - noise.dropout_rate));
  std::map<std::string, int> frames_left_lost;
  PoseStream noisy;
  noisy.samples.reserve(stream.samples.size());
  for (const auto& sample : stream.samples) {
    // Every row draws the same numbers whatever happens to it, so that one row's fate does not
    // shift the noise of all the rows after it.
    const double loss = random.uniform();
    const double burst = random.uniform();
    const double length = random.uniform();
    const double dx = random.normal();
    const double dy = random.normal();
    const double dz = random.normal();
    int& lost = frames_left_lost[sample.element];
    if (lost == 0 && loss < start_probability) {
      lost = burst < 0.5 ? 1 : 2 + static_cast<int>(length * (kLongestBurst - 1));
    }
    if (noise.occlusion_rate > 0.0) {
      int& occluded = frames_left_occluded[sample.element];
      const double start = occlusions.uniform();
      const int frames = occlusions.integer(noise.occlusion_min_frames, noise.occlusion_max_frames);
      if (occluded == 0 && start < noise.occlusion_rate) occluded = frames;
      if (occluded > 0) {
        --occluded;
        if (lost > 0) --lost;
        continue;
      }
    }
    if (lost > 0) {
      --lost;
      continue;
    }
    PoseSample kept = sample;
    kept.pose.position += noise.sigma_m * Eigen::Vector3d(dx, dy, dz);
    noisy.samples.push_back(std::move(kept));
  }
  return noisy;
}

}  // namespace showme::dataset
