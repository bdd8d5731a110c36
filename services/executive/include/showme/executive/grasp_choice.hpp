// Which way round the fingers should take an object that is later brought against something: a
// top grasp whose fingers stay off the faces that meet the target (a glass clinked against
// another), so that the fingers do not come between the two. The executive asks the planner for
// that grasp through the move_to(o)'s relative_pose (docs/executive.md, "Grasps").
#pragma once

#include <optional>
#include <vector>

#include "showme/core/planning.hpp"
#include "showme/core/pose.hpp"

namespace showme::executive {

// A later primitive of the same hold that brings the held object to a target: the target as the
// planner sees it (base frame) and the held object's poses in the target's frame (a placement's
// relative_pose, a pattern's poses).
struct LaterContact {
  SceneObject target;
  std::vector<Pose> object_in_target;
};

// The hand pose w.r.t. `object` (its orientation alone counts) for a grasp whose fingers stay off
// the faces that a later primitive brings against its target: hand z down, hand x towards the
// target and the fingers' axis (hand y) across that direction. The direction is the horizontal one
// from the object to its target at the pose where the object is beside the target (below the
// target's top, its centre outside the target's footprint) and nearest to it. nullopt when no pose
// is beside its target (a placement on top or inside): either finger axis will do.
[[nodiscard]] std::optional<Pose> grasp_clear_of(const SceneObject& object, const std::vector<LaterContact>& later);

}  // namespace showme::executive
