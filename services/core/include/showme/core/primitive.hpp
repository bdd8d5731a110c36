// A primitive: one robot action of an activity — move_to, grasp, release, move_pattern or
// move_away (docs/algorithm.md, "Primitives"); services/segmentation maps activities to them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "showme/core/pose.hpp"

namespace showme {

enum class PrimitiveType { kMoveTo, kGrasp, kRelease, kMovePattern, kMoveAway };

// `object` is the held object (empty for a move_to that approaches a grasp target); `target` the
// object moved to; `relative_pose` the demonstrated transform the action needs; `pattern` the
// demonstrated path of the held object relative to the target (move_pattern).
struct Primitive {
  PrimitiveType type{PrimitiveType::kMoveTo};
  std::string object;
  std::string target;
  std::optional<Pose> relative_pose;
  std::vector<Pose> pattern;
  friend bool operator==(const Primitive&, const Primitive&) = default;
};

// The paper's notation: move_to(o), move_to(o, bg), grasp(o), release(o), move_pattern(o, bg),
// move_away(o) — for messages, explanations and tests.
[[nodiscard]] std::string primitive_notation(const Primitive& primitive);

}  // namespace showme
