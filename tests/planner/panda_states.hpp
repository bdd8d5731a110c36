// What the planner tests share: the project's Panda and its planning context built once, its ready
// pose and uniform random states within a model's limits.
#pragma once

#include <Eigen/Core>

#include <numbers>
#include <random>

#include "showme/planner/planning_context.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme::planner::testing {

// The project's Panda, parsed from its URDF once per test program.
inline const RobotModel& panda() {
  static const RobotModel model = RobotModel::panda();
  return model;
}

// Its planning context (the model and its sampled self-collision model), built once per test program.
inline const PlanningContext& panda_context() {
  static const PlanningContext context(panda());
  return context;
}

inline const SelfCollisionModel& panda_self_collision() { return panda_context().self_collision(); }

// (0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4): the start state of every MotionBenchMaker problem.
inline Eigen::VectorXd ready() {
  constexpr double kPi = std::numbers::pi;
  Eigen::VectorXd q(7);
  q << 0.0, -kPi / 4, 0.0, -3 * kPi / 4, 0.0, kPi / 2, kPi / 4;
  return q;
}

inline Eigen::VectorXd random_state(const RobotModel& model, std::mt19937_64& rng) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(model.dof()));
  for (std::size_t i = 0; i < model.dof(); ++i) {
    std::uniform_real_distribution<double> u(model.limits()[i].lower, model.limits()[i].upper);
    q[static_cast<Eigen::Index>(i)] = u(rng);
  }
  return q;
}

}  // namespace showme::planner::testing
