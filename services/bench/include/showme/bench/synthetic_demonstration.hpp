// A synthetic demonstration for the benches that time the signals, written on the dataset's motion
// script and camera model: hands that reach for objects, carry them across a 1 m x 1 m table and
// wander in between, at 30 Hz; detections carry noise, drop out now and then and are occluded for
// longer now and again, and the tracks come gap filled, as the analysis sees them. The same seed
// gives the same demonstration.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/signal_computer.hpp"
#include "showme/infotheory/track.hpp"

namespace showme::bench {

struct SyntheticDemonstration {
  std::vector<infotheory::NamedTrack> hands;    // gap filled
  std::vector<infotheory::NamedTrack> objects;  // gap filled
  std::size_t detections_missing = 0;           // before gap filling
  std::size_t frames_absent = 0;                // after gap filling
};

// `hands` hands and `objects` objects over `frames` frames, named hand1.. and object1..; gaps
// are filled up to parameters.max_gap.
[[nodiscard]] SyntheticDemonstration synthetic_demonstration(int hands, int objects, std::uint64_t seed, int frames,
                                                             const infotheory::InformationParameters& parameters);

}  // namespace showme::bench
