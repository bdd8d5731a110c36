// Time-optimal time parameterization of a joint-space waypoint path (Kunz & Stilman, RSS 2012):
// straight segments whose corners are blended by circular arcs, then phase-plane integration under
// per-joint velocity and acceleration limits, and the 1 kHz sampling the controller takes.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

#include "showme/core/trajectory.hpp"

namespace showme::planner {

struct TimeParameterizationOptions {
  // Largest joint-space (Euclidean, rad) distance between a corner waypoint and its blend; 0 stops
  // at every corner instead of blending.
  double max_deviation{0.01};
  // Fractions in (0, 1] of the velocity and acceleration limits the trajectory may use.
  double velocity_scaling{1.0};
  double acceleration_scaling{1.0};
};

struct TrajectoryState {
  Eigen::VectorXd position;      // rad
  Eigen::VectorXd velocity;      // rad/s
  Eigen::VectorXd acceleration;  // rad/s^2
};

// A rest-to-rest trajectory through (or, at blended corners, near) the waypoints; cheap to copy.
class TimeOptimalTrajectory {
 public:
  struct Impl;
  explicit TimeOptimalTrajectory(std::shared_ptr<const Impl> impl);

  [[nodiscard]] double duration() const;  // s
  [[nodiscard]] Eigen::Index dof() const;
  // The state at time t (s), clamped to [0, duration()]: the first waypoint at 0, the last at the end.
  [[nodiscard]] TrajectoryState sample(double t) const;

 private:
  std::shared_ptr<const Impl> impl_;
};

// Throws showme::InvalidInputError for no waypoints, a waypoint or limit vector of another size
// than the first waypoint, a non-finite value, a non-positive limit, a scaling outside (0, 1] or a
// negative or non-finite max_deviation. One waypoint, or all equal, gives a zero-duration trajectory.
[[nodiscard]] TimeOptimalTrajectory parameterize_time_optimal(const std::vector<Eigen::VectorXd>& waypoints,
                                                              const Eigen::VectorXd& max_velocity,
                                                              const Eigen::VectorXd& max_acceleration,
                                                              const TimeParameterizationOptions& options = {});

// Samples at 0, period, 2 period, ... and at duration() (so the last point is the last waypoint,
// at rest). Throws showme::InvalidInputError when joint_names does not match dof() or period <= 0.
[[nodiscard]] JointTrajectory sample_joint_trajectory(const TimeOptimalTrajectory& trajectory,
                                                      const std::vector<std::string>& joint_names,
                                                      double period = 0.001);

}  // namespace showme::planner
