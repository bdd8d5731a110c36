// The per-element pose track the information measures work on: one optional pose per frame,
// where an empty entry means the element was not detected (and not filled) in that frame.
#pragma once

#include <optional>
#include <vector>

#include "showme/core/pose.hpp"
#include "showme/infotheory/information_parameters.hpp"

namespace showme::infotheory {

// The shared domain pose (position in metres, unit quaternion), camera/table frame here.
using Pose = showme::Pose;

// Index = frame number, starting at frame 0; frames past the end are missing.
using Track = std::vector<std::optional<Pose>>;

struct TrackSample {
  Frame frame = 0;
  std::optional<Pose> pose;
};

}  // namespace showme::infotheory
