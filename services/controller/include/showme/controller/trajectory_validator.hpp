// The controller's gate (docs/controller.md): a joint trajectory runs only if it fits the model's joints, starts
// at rest at the current state, keeps to the position, velocity and acceleration limits (declared and
// between its samples) and ends at rest. A refusal names the sample and the joint.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <string>

#include "showme/core/trajectory.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme::controller {

// What is wrong with a refused trajectory; kNone for an accepted one.
enum class TrajectoryFault {
  kNone,
  kEmpty,              // no points
  kJointNames,         // names missing, extra or out of the model's order
  kSizes,              // a point without one position, velocity and acceleration per joint
  kNonFinite,          // a NaN or infinity anywhere
  kTime,               // time_from_start negative or not strictly increasing
  kArmMoving,          // the arm itself is not at rest
  kStartAway,          // the first point is not at the current positions
  kStartMoving,        // the first point has a velocity
  kPositionLimit,      // a sample outside a joint's range
  kVelocityLimit,      // a declared velocity over its limit
  kAccelerationLimit,  // a declared acceleration over its limit
  kStepTooFast,        // positions of consecutive samples further apart than the velocity limit allows
  kStepAcceleration,   // positions of three consecutive samples bending faster than the acceleration limit allows
  kVelocityMismatch,   // declared velocities that do not agree with the positions' motion
  kEndMoving,          // the last point has a velocity
};

[[nodiscard]] const char* fault_name(TrajectoryFault fault);

// The verdict; `message` names the sample (index and time) and the joint for a refusal.
struct TrajectoryCheck {
  TrajectoryFault fault{TrajectoryFault::kNone};
  std::string message;
  [[nodiscard]] bool accepted() const { return fault == TrajectoryFault::kNone; }
};

struct ValidationTolerances {
  // rad: how far the first point may be from the current positions.
  double start_position{1e-3};
  // rad/s: the largest speed that counts as at rest (the first and last points, the arm itself).
  double rest_velocity{1e-3};
  // rad: how far a sample may lie outside a joint's range (rounding only).
  double position_limit{1e-9};
  // Relative excess allowed over the velocity and acceleration limits: the time parameterization
  // samples at exactly the limits, and finite differences of such samples round.
  double limit_fraction{0.01};
  // rad: the rounding assumed in each sampled position when differences are taken (matters only
  // for the last interval of a sampled trajectory, which can be a tiny fraction of a period).
  double position_rounding{1e-12};
};

class TrajectoryValidator {
 public:
  // Throws InvalidInputError for tolerances that are negative or not finite.
  explicit TrajectoryValidator(planner::RobotModel model, ValidationTolerances tolerances = {});

  // current_positions / current_velocities: the arm's state now (size dof()). Never throws for a
  // bad trajectory: the check says why it is refused. Throws InvalidInputError when the current
  // state has the wrong size.
  [[nodiscard]] TrajectoryCheck check(const JointTrajectory& trajectory, const Eigen::VectorXd& current_positions,
                                      const Eigen::VectorXd& current_velocities) const;

  [[nodiscard]] const planner::RobotModel& model() const { return model_; }
  [[nodiscard]] const ValidationTolerances& tolerances() const { return tolerances_; }

 private:
  planner::RobotModel model_;
  ValidationTolerances tolerances_;
};

}  // namespace showme::controller
