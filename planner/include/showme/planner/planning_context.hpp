// What the planner holds for every request, and one request answered with it. The context is the
// robot: its model and its self-collision model, built once (the sampling is too slow for every
// request). plan_request checks the request, builds a collision world for its scene and held
// object, turns the goal into joint positions (inverse kinematics for a pose goal, ranked by
// distance from the start and by clearance; the base link may touch what it stands on), plans and
// simplifies a path and times it for the 1 kHz controller; a primitive goal goes to plan_primitive
// (primitive_planner.hpp). Each request builds its own worlds, so concurrent requests share
// nothing but the context, which they only read.
#pragma once

#include "showme/core/planning.hpp"
#include "showme/planner/collision_world.hpp"
#include "showme/planner/robot_model.hpp"
#include "showme/planner/self_collision_model.hpp"

namespace showme::planner {

// Built once per robot by whoever plans for it (the planner service, `showme run`, a bench, a
// test program) and held for as long as it plans. Immutable: its const members are safe to call
// from several threads at once.
class PlanningContext {
 public:
  // Samples the robot's self-collision model with the default sampling.
  explicit PlanningContext(RobotModel model);
  // Throws InvalidInputError when `self_collision` was sampled for another robot model.
  PlanningContext(RobotModel model, SelfCollisionModel self_collision);

  [[nodiscard]] const RobotModel& model() const { return model_; }
  [[nodiscard]] const SelfCollisionModel& self_collision() const { return self_collision_; }
  // A collision world of this robot with its self-collision exclusions (unless `options` gives others).
  [[nodiscard]] CollisionWorld collision_world(CollisionWorldOptions options = {}) const;

 private:
  RobotModel model_;
  SelfCollisionModel self_collision_;
};

// Never throws for a request it cannot serve: the reply's status and message say why
// (kInvalidRequest for NaNs, wrong sizes, unknown planner names, out-of-range scaling; kNoIkSolution,
// kStartInCollision/kGoalInCollision, kTimeout as they happen). The reply's gripper_width is the
// start width for joint and pose goals, the primitive's own for a primitive.
[[nodiscard]] PlanReply plan_request(const PlanningContext& context, const PlanRequest& request);

}  // namespace showme::planner
