// One planning request answered, as the planner service does it: the request checked, a collision
// world built for its scene and held object, the goal turned into joint positions (inverse
// kinematics for a pose goal, ranked by distance from the start and by clearance; the base link may
// touch what it stands on), a path planned and simplified, and the path timed for the 1 kHz
// controller; a primitive goal goes to plan_primitive (primitive_planner.hpp). A fresh context per
// request, so concurrent requests share nothing but the robot model.
#pragma once

#include "showme/core/planning.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme::planner {

// Never throws for a request it cannot serve: the reply's status and message say why
// (kInvalidRequest for NaNs, wrong sizes, unknown planner names, out-of-range scaling; kNoIkSolution,
// kStartInCollision/kGoalInCollision, kTimeout as they happen). The reply's gripper_width is the
// start width for joint and pose goals, the primitive's own for a primitive.
[[nodiscard]] PlanReply plan_request(const RobotModel& model, const PlanRequest& request);

}  // namespace showme::planner
