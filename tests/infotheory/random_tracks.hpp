// Reproducible random pose tracks for the property tests: random walks through negative and
// positive coordinates, with runs of missing detections both shorter and longer than max_gap.
#pragma once

#include <cstdint>
#include <random>

#include "showme/infotheory/gap_filler.hpp"
#include "showme/infotheory/track.hpp"

namespace showme::infotheory::testing {

struct RandomTrackShape {
  std::size_t frames = 3000;
  double step_metres = 0.004;  // per-axis standard deviation of one frame's move
  double gap_start_probability = 0.01;
  int longest_gap = 15;
};

inline Track random_detections(std::uint64_t seed, const RandomTrackShape& shape) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> step(0.0, shape.step_metres);
  std::uniform_real_distribution<double> start(-0.3, 0.3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> gap_length(1, shape.longest_gap);
  Track track(shape.frames);
  Eigen::Vector3d position(start(random), start(random), start(random) / 3.0);
  for (std::size_t frame = 0; frame < shape.frames;) {
    if (unit(random) < shape.gap_start_probability) {
      frame += static_cast<std::size_t>(gap_length(random));  // these frames stay missing
      continue;
    }
    position += Eigen::Vector3d(step(random), step(random), step(random));
    const Eigen::Quaterniond orientation =
        Eigen::Quaterniond(unit(random), unit(random), unit(random), unit(random)).normalized();
    track[frame] = Pose{position, orientation};
    ++frame;
  }
  return track;
}

inline Track random_track(std::uint64_t seed, const RandomTrackShape& shape, int max_gap) {
  return fill_gaps(random_detections(seed, shape), max_gap);
}

}  // namespace showme::infotheory::testing
