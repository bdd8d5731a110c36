// Inverse kinematics of a RobotModel's tip: Levenberg-Marquardt (damped least squares) from the
// seed state and then from seeded random starts, every iterate clamped into the joint limits, so
// no answer is ever outside them. Several distinct solutions on request, ranked by a cost.
#pragma once

#include "showme/planner/robot_model.hpp"

#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace showme::planner {

struct IkOptions {
  double position_tolerance{1e-6};      // m, |p_target - p|
  double orientation_tolerance{1e-6};   // rad, angle of R_target R^T
  std::size_t max_attempts{200};        // descents: the first from the seed, the others from random starts
  std::size_t max_iterations{50};       // per descent
  double timeout_seconds{0.0};          // wall-clock budget per call; 0: attempts only (deterministic)
  std::uint64_t random_seed{20240611};  // the random starts, the same for every call
  double distinct_distance{0.1};        // rad: solutions nearer than this (Euclidean) count as one
};

struct IkSolution {
  Eigen::VectorXd q;
  double distance{0.0};  // Euclidean joint distance from the seed, rad
  double cost{0.0};      // what the solutions are ranked by (lowest first): the cost callback or distance
};

// A solution's cost (lower ranks first; e.g. distance minus a weight times clearance), or nullopt
// to refuse the solution (e.g. in collision) and keep searching.
using IkCost = std::function<std::optional<double>(const Eigen::VectorXd& q, double distance_from_seed)>;

class InverseKinematics {
 public:
  // Keeps its own copy of the model. Const calls are safe from several threads at once.
  explicit InverseKinematics(RobotModel model, IkOptions options = {});

  // The first solution found for T_base_tip = target (from the seed first, so usually near it) that
  // cost does not refuse, or nullopt when the attempts or the time run out. Throws
  // InvalidInputError for a seed of the wrong size or a non-finite seed or target.
  [[nodiscard]] std::optional<Eigen::VectorXd> solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                                     const IkCost& cost = {}) const;
  // Up to max_solutions distinct solutions, lowest cost first (distance from the seed without a
  // cost); empty when none is found within the budget. Stops as soon as max_solutions are found.
  [[nodiscard]] std::vector<IkSolution> solve_many(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                                   std::size_t max_solutions, const IkCost& cost = {}) const;

  [[nodiscard]] const RobotModel& model() const { return model_; }
  [[nodiscard]] const IkOptions& options() const { return options_; }

 private:
  RobotModel model_;
  IkOptions options_;
};

}  // namespace showme::planner
