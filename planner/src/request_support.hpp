// What plan_request and the primitive planner share: the checks every request passes whatever its
// goal, the collision world a request describes, the start check, the choice among IK solutions
// and joint-space planning with its outcome as a PlanReply status. Private to the library.
#pragma once

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

#include "showme/core/planning.hpp"
#include "showme/planner/collision_world.hpp"
#include "showme/planner/inverse_kinematics.hpp"
#include "showme/planner/motion_planner.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme::planner::detail {

[[nodiscard]] PlanReply refused(PlanStatus status, std::string message);
[[nodiscard]] bool finite(const Pose& pose);
// Finite, with a quaternion of unit length (within 1e-3): a pose the planner can take as a rigid
// transform (Eigen scales by a quaternion's norm squared).
[[nodiscard]] bool unit_pose(const Pose& pose);
[[nodiscard]] Eigen::VectorXd to_vector(const std::vector<double>& values);

// The first thing wrong with the request apart from its goal (start, gripper width, planner,
// time limit, scaling, scene and attached poses), or "" when there is none.
[[nodiscard]] std::string common_problem(const RobotModel& model, const PlanRequest& request);

// The scene, the base link allowed against every object (it is bolted to what it stands on), the
// attached object if any and the scene objects it may touch (names the scene lacks are ignored).
void populate_world(CollisionWorld& world, const std::vector<SceneObject>& scene,
                    const std::optional<SceneObject>& attached, const std::vector<std::string>& attached_contacts);

// The refusal when the start is outside the limits or collides (naming the pair), else nothing.
[[nodiscard]] std::optional<PlanReply> start_refusal(const CollisionWorld& world, const Eigen::VectorXd& start,
                                                     double gripper_width);

// "a with b" for the first colliding pair at q, or why else q is invalid.
[[nodiscard]] std::string collision_text(const CollisionWorld& world, const Eigen::VectorXd& q, double gripper_width);

struct GoalStates {
  PlanStatus status{PlanStatus::kSuccess};
  std::string message;                  // for anything but kSuccess
  std::vector<Eigen::VectorXd> states;  // best first
};

// Up to max_solutions joint states reaching target that do not collide in world, ranked by joint
// distance from the seed less a credit for clearance. kNoIkSolution when no state within the limits
// reaches target, kGoalInCollision when every one collides.
[[nodiscard]] GoalStates goal_states(const InverseKinematics& ik, const CollisionWorld& world,
                                     const Eigen::Isometry3d& target, const Eigen::VectorXd& seed, double gripper_width,
                                     std::size_t max_solutions = 4);

struct JointMotion {
  PlanStatus status{PlanStatus::kSuccess};
  std::string message;
  std::vector<Eigen::VectorXd> path;
  double planning_time_s{0.0};
  double simplification_time_s{0.0};
};

// plan_joint_motion with the request's planner and the time given (and the certificate, when
// given, that proves the path), its outcome as a PlanStatus.
[[nodiscard]] JointMotion joint_motion(const RobotModel& model, const StateValidity& valid,
                                       const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                       const std::string& planner, double time_limit_s,
                                       const PathValidity& certified = {});

}  // namespace showme::planner::detail
