// What the controller tests share: the project's Panda and its planning context built once, its
// ready pose, the hand fully open, a trajectory from the real planner (a joint goal from the ready
// pose) and trajectories timed under any limits.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "showme/controller/robot_simulation.hpp"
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

inline TrajectoryCommand command(std::uint64_t id, JointTrajectory trajectory) {
  return {"panda", id, std::move(trajectory)};
}

// Steps until nothing runs (bounded, so a stuck simulation fails instead of hanging); the ticks taken.
inline std::size_t run_until_idle(RobotSimulation& robot, std::size_t limit = 60000) {
  std::size_t ticks = 0;
  while ((robot.executing() || robot.gripper_moving()) && ticks < limit) {
    robot.step();
    ++ticks;
  }
  return ticks;
}

// As the executive does it: the fingers to the reply's width first (a grasp for grasp(o), a move
// when they are more than `width_tolerance` from it), then the trajectory. "" or what went wrong.
inline std::string run_reply(RobotSimulation& robot, const PlanReply& reply, bool grasp, std::uint64_t id,
                             double width_tolerance) {
  if (reply.status != PlanStatus::kSuccess) return "planning: " + reply.message;
  if (grasp || std::abs(reply.gripper_width - robot.gripper_width()) > width_tolerance) {
    const GripperResult accepted = robot.move_gripper(
        {"panda", id, grasp ? GripperAction::kGrasp : GripperAction::kMove, reply.gripper_width, 0.1, 20.0});
    if (accepted.outcome != TrajectoryOutcome::kAccepted) return "gripper: " + accepted.message;
    run_until_idle(robot);
    const auto results = robot.take_gripper_results();
    if (results.size() != 1 || results[0].outcome != TrajectoryOutcome::kSucceeded) {
      return "gripper: " + (results.empty() ? std::string("no result") : results.back().message);
    }
  }
  const TrajectoryResult accepted = robot.execute(command(id, reply.trajectory));
  if (accepted.outcome != TrajectoryOutcome::kAccepted) return "trajectory: " + accepted.message;
  run_until_idle(robot);
  const auto results = robot.take_results();
  if (results.size() != 1 || results[0].outcome != TrajectoryOutcome::kSucceeded) {
    return "trajectory: " + (results.empty() ? std::string("no result") : results.back().message);
  }
  return "";
}

}  // namespace showme::controller::testing
