// A demonstration cut into activities, each with its interaction units and the primitives it
// maps to (docs/algorithm.md, "Segmentation"). Includes the headers of those three concepts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "showme/core/activity.hpp"
#include "showme/core/interaction_unit.hpp"
#include "showme/core/primitive.hpp"

namespace showme {

struct Segmentation {
  std::string demonstration;
  double fps{30.0};
  std::uint64_t frames{0};
  std::vector<Activity> activities;
  friend bool operator==(const Segmentation&, const Segmentation&) = default;
};

}  // namespace showme
