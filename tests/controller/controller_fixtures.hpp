// What the controller tests share: the project's Panda and its planning context built once, its
// ready pose, the hand fully open, a trajectory from the real planner (a joint goal from the ready
// pose) and trajectories timed under any limits.
#pragma once

#include <Eigen/Core>

#include <stdexcept>
#include <vector>

#include "showme/core/planning.hpp"
#include "showme/planner/planning_context.hpp"
#include "showme/planner/primitive_planner.hpp"
#include "showme/planner/robot_model.hpp"
#include "showme/planner/time_parameterization.hpp"

namespace showme::controller::testing {

inline const planner::RobotModel& panda() {
  static const planner::RobotModel model = planner::RobotModel::panda();
  return model;
}

inline const planner::PlanningContext& panda_context() {
  static const planner::PlanningContext context(panda());
  return context;
}

// The fingers fully open, as the URDF's limits give them.
inline double open_hand() { return panda().hand().max_opening(); }

// (0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4).
inline Eigen::VectorXd ready() { return planner::ready_positions(); }

// A goal a long way from the ready pose in every joint, in free space.
inline Eigen::VectorXd far_goal() {
  Eigen::VectorXd q(7);
  q << 0.9, -0.2, -0.6, -2.1, 0.5, 2.1, -0.3;
  return q;
}

inline Eigen::VectorXd to_vector(const std::vector<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// plan_request with a joint goal and no scene; throws when the planner fails (test set-up).
inline JointTrajectory planned(const Eigen::VectorXd& start, const Eigen::VectorXd& goal) {
  PlanRequest request;
  request.goal_kind = GoalKind::kJoints;
  request.start_positions.assign(start.data(), start.data() + start.size());
  request.goal_positions.assign(goal.data(), goal.data() + goal.size());
  request.time_limit_s = 5.0;
  const PlanReply reply = planner::plan_request(panda_context(), request);
  if (reply.status != PlanStatus::kSuccess) throw std::runtime_error("test set-up: planning failed: " + reply.message);
  return reply.trajectory;
}

// The ready pose to far_goal(), planned once per test program.
inline const JointTrajectory& planned_from_ready() {
  static const JointTrajectory trajectory = planned(ready(), far_goal());
  return trajectory;
}

// A rest-to-rest 1 kHz trajectory through the waypoints, timed with the model's limits times the
// given factors (above 1: a trajectory that really breaks them).
inline JointTrajectory timed(const std::vector<Eigen::VectorXd>& waypoints, double velocity_factor = 1.0,
                             double acceleration_factor = 1.0) {
  Eigen::VectorXd velocity(7);
  Eigen::VectorXd acceleration(7);
  for (Eigen::Index j = 0; j < 7; ++j) {
    velocity[j] = panda().limits()[static_cast<std::size_t>(j)].velocity * velocity_factor;
    acceleration[j] = panda().limits()[static_cast<std::size_t>(j)].acceleration * acceleration_factor;
  }
  const auto trajectory = planner::parameterize_time_optimal(waypoints, velocity, acceleration);
  return planner::sample_joint_trajectory(trajectory, panda().joint_names());
}

}  // namespace showme::controller::testing
