// An activity: what one hand does with one held object between two idle periods — its
// interaction units and the primitives they map to (docs/algorithm.md, "Activities").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "showme/core/interaction_unit.hpp"
#include "showme/core/primitive.hpp"

namespace showme {

struct Activity {
  std::uint64_t start_frame{0};
  std::uint64_t end_frame{0};
  std::string hand;
  std::string object;
  std::vector<InteractionUnit> units;
  std::vector<Primitive> primitives;
  friend bool operator==(const Activity&, const Activity&) = default;
};

}  // namespace showme
