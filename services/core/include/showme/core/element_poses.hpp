// One frame of the pose stream (docs/formats.md): the 6D poses of the elements detected in that frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "showme/core/pose.hpp"

namespace showme {

struct ElementPose {
  std::string name;
  Pose pose;
  friend bool operator==(const ElementPose&, const ElementPose&) = default;
};

// An element absent from `elements` was not detected in this frame.
struct FramePoses {
  std::string demonstration;
  std::uint64_t frame{0};
  double time_s{0.0};
  bool end_of_stream{false};
  std::vector<ElementPose> elements;
  friend bool operator==(const FramePoses&, const FramePoses&) = default;
};

}  // namespace showme
