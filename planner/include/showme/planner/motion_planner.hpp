// Collision-free joint-space motion with OMPL: any geometric planner by name (RRTConnect by
// default), motions sampled at a fixed joint step while planning and every returned path checked
// again (proven free by a certificate when one is given, so no collision hides between checked
// states), and bounded shortcutting. It knows the robot only through its limits, a validity test
// and the certificate.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "showme/planner/robot_model.hpp"

namespace showme::planner {

// True when the arm at q is within its limits and collides with nothing.
using StateValidity = std::function<bool(const Eigen::VectorXd& q)>;
// True when every state along the piecewise-linear waypoint path is valid, proven rather than
// sampled (CollisionWorld::path_validity_function).
using PathValidity = std::function<bool(const std::vector<Eigen::VectorXd>& path)>;

struct MotionPlanningOptions {
  std::string planner{"RRTConnect"};  // see planner_names()
  double time_limit_s{1.0};           // planning and simplification together
  // Largest joint-space step (radians, L2, so no joint moves more) between two states the planner
  // checks along a motion; a quarter of it for the second pass when no certificate is given.
  double check_step_rad{0.01};
  // The planner's step instead when a certificate proves every returned path: sampling is then
  // only a filter, and a coarser one finds paths sooner (a path it let graze is proven wrong and
  // planned again).
  double certified_check_step_rad{0.08};
  // RRTConnect's (and the other planners') "range", the longest extension; 0: OMPL's default
  // (a fifth of the space's extent, 2.5 rad here). Shorter extensions waste fewer checks on
  // motions into obstacles.
  double range_rad{0.5};
  // The first attempt gets this long, a restart with a fresh tree twice as long, and so on until
  // the time limit; 0: one attempt with all of it.
  double restart_after_s{0.1};
  // Refuse a path that fails the second check (a certificate or the quarter-step samples); off
  // only for a plain-OMPL baseline.
  bool second_check{true};
  bool simplify{true};
  // At most this long simplifying (OMPL's shortcutting and vertex reduction), within the time limit.
  double simplification_time_s{0.02};
};

enum class MotionPlanStatus { kSolved, kStartInvalid, kGoalInvalid, kTimeout, kUnknownPlanner, kInvalidInput };
[[nodiscard]] const char* to_string(MotionPlanStatus status);

struct MotionPlan {
  MotionPlanStatus status{MotionPlanStatus::kTimeout};
  std::string message;                // why, for anything but kSolved
  std::vector<Eigen::VectorXd> path;  // waypoints from start to goal, start and goal included
  double planning_time_s{0.0};
  double simplification_time_s{0.0};
};

// The OMPL geometric planners this build offers, by the name of their class.
[[nodiscard]] std::vector<std::string> planner_names();

// Plans from start to goal (sizes = limits.size()). The planner samples motions every
// check_step_rad; every path returned has then passed a second, independent check of each of its
// segments: `certified` when given (a proof that nothing collides anywhere along it), otherwise
// samples at a quarter of check_step_rad. A path that fails it is planned again while time is
// left, a simplified one that fails it is dropped for the path before simplification. Never throws
// for a problem that has no solution: the status says why. Throws InvalidInputError only for
// sizes that do not match.
[[nodiscard]] MotionPlan plan_joint_motion(const std::vector<JointLimits>& limits, const StateValidity& valid,
                                           const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                           const MotionPlanningOptions& options = {},
                                           const PathValidity& certified = {});

// The first state along the piecewise-linear path, sampled at steps of at most max_step_rad in
// every joint, that is not valid; nothing when all are valid.
[[nodiscard]] std::optional<Eigen::VectorXd> first_invalid_state(const std::vector<Eigen::VectorXd>& path,
                                                                 const StateValidity& valid, double max_step_rad);

// Sum over the segments of their joint-space Euclidean length, radians.
[[nodiscard]] double path_length(const std::vector<Eigen::VectorXd>& path);

}  // namespace showme::planner
