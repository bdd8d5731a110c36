// What the planner is asked and what it answers: start state, goal (joints, pose or primitive),
// the scene, limits; a status with an explanation, the trajectory and timings.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "showme/core/pose.hpp"
#include "showme/core/segmentation.hpp"
#include "showme/core/trajectory.hpp"

namespace showme {

enum class ShapeType { kBox, kCylinder, kSphere };

// dimensions: box {dx, dy, dz}; cylinder {radius, length, 0}; sphere {radius, 0, 0}; metres.
struct SceneObject {
  std::string name;
  ShapeType shape{ShapeType::kBox};
  std::array<double, 3> dimensions{0.0, 0.0, 0.0};
  Pose pose;
  friend bool operator==(const SceneObject&, const SceneObject&) = default;
};

enum class GoalKind { kJoints, kPose, kPrimitive };

struct PlanRequest {
  std::vector<double> start_positions;
  double start_gripper_width{kHandFullOpening};
  GoalKind goal_kind{GoalKind::kJoints};
  std::vector<double> goal_positions;
  Pose goal_pose;
  Primitive goal_primitive;
  std::vector<SceneObject> scene;
  std::optional<SceneObject> attached_object;  // pose in the hand frame
  std::vector<std::string> allowed_contacts;
  std::string planner{"RRTConnect"};
  double time_limit_s{1.0};
  double velocity_scaling{1.0};
  double acceleration_scaling{1.0};
  friend bool operator==(const PlanRequest&, const PlanRequest&) = default;
};

enum class PlanStatus {
  kSuccess,
  kNoIkSolution,
  kStartInCollision,
  kGoalInCollision,
  kTimeout,
  kInvalidRequest,
  kPlanningFailed
};

// "success", "no IK solution", "start in collision", "goal in collision", "timeout",
// "invalid request", "planning failed".
[[nodiscard]] std::string_view to_string(PlanStatus status);

struct PlanReply {
  PlanStatus status{PlanStatus::kPlanningFailed};
  std::string message;
  JointTrajectory trajectory;
  // The finger opening (m) the gripper is to move to before the trajectory starts, and keep while
  // it runs: the trajectory was checked with the fingers there. The start width for joint and
  // pose goals; a primitive's own (open for a grasp approach, the object's width for grasp(o)).
  double gripper_width{kHandFullOpening};
  double planning_time_s{0.0};
  double simplification_time_s{0.0};
  double parameterization_time_s{0.0};
  friend bool operator==(const PlanReply&, const PlanReply&) = default;
};

}  // namespace showme
