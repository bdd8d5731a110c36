#include "showme/controller/trajectory_validator.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "showme/core/error.hpp"

namespace showme::controller {
namespace {

TrajectoryCheck refuse(TrajectoryFault fault, std::string message) { return {fault, std::move(message)}; }

// "sample 12 (t = 0.012000 s)": the index and time every refusal starts with.
std::string sample_text(const JointTrajectory& trajectory, std::size_t i) {
  return fmt::format("sample {} (t = {:.6f} s)", i, trajectory.points[i].time_from_start);
}

}  // namespace

const char* fault_name(TrajectoryFault fault) {
  switch (fault) {
    case TrajectoryFault::kNone:
      return "none";
    case TrajectoryFault::kEmpty:
      return "empty";
    case TrajectoryFault::kJointNames:
      return "joint names";
    case TrajectoryFault::kSizes:
      return "sizes";
    case TrajectoryFault::kNonFinite:
      return "non-finite value";
    case TrajectoryFault::kTime:
      return "time";
    case TrajectoryFault::kArmMoving:
      return "arm moving";
    case TrajectoryFault::kStartAway:
      return "start away from the current state";
    case TrajectoryFault::kStartMoving:
      return "start not at rest";
    case TrajectoryFault::kPositionLimit:
      return "position limit";
    case TrajectoryFault::kVelocityLimit:
      return "velocity limit";
    case TrajectoryFault::kAccelerationLimit:
      return "acceleration limit";
    case TrajectoryFault::kStepTooFast:
      return "step faster than the velocity limit";
    case TrajectoryFault::kStepAcceleration:
      return "steps accelerating faster than the limit";
    case TrajectoryFault::kVelocityMismatch:
      return "velocities disagree with positions";
    case TrajectoryFault::kEndMoving:
      return "end not at rest";
  }
  return "unknown";
}

TrajectoryValidator::TrajectoryValidator(planner::RobotModel model, ValidationTolerances tolerances)
    : model_(std::move(model)), tolerances_(tolerances) {
  for (const double value : {tolerances_.start_position, tolerances_.rest_velocity, tolerances_.position_limit,
                             tolerances_.limit_fraction, tolerances_.position_rounding}) {
    if (!std::isfinite(value) || value < 0.0) {
      throw InvalidInputError(fmt::format("trajectory validator: tolerance {} must be finite and not negative", value));
    }
  }
}

TrajectoryCheck TrajectoryValidator::check(const JointTrajectory& trajectory, const Eigen::VectorXd& current_positions,
                                           const Eigen::VectorXd& current_velocities) const {
  const std::size_t dof = model_.dof();
  const auto& names = model_.joint_names();
  const auto& limits = model_.limits();
  if (static_cast<std::size_t>(current_positions.size()) != dof ||
      static_cast<std::size_t>(current_velocities.size()) != dof) {
    throw InvalidInputError(
        fmt::format("trajectory validator: the current state has {} positions and {} velocities, the arm {} joints",
                    current_positions.size(), current_velocities.size(), dof));
  }
  const auto& points = trajectory.points;
  const double grow = 1.0 + tolerances_.limit_fraction;
  const double rounding = tolerances_.position_rounding;

  // Structure first: nothing below may index past a vector or meet a NaN.
  if (points.empty()) return refuse(TrajectoryFault::kEmpty, "the trajectory has no points");
  if (trajectory.joint_names.size() != dof) {
    return refuse(TrajectoryFault::kJointNames,
                  fmt::format("the trajectory names {} joints, the arm has {} ({})", trajectory.joint_names.size(), dof,
                              fmt::join(names, ", ")));
  }
  for (std::size_t j = 0; j < dof; ++j) {
    if (trajectory.joint_names[j] != names[j]) {
      return refuse(TrajectoryFault::kJointNames, fmt::format("joint {} of the trajectory is '{}', expected '{}'", j,
                                                              trajectory.joint_names[j], names[j]));
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (p.positions.size() != dof || p.velocities.size() != dof || p.accelerations.size() != dof) {
      return refuse(
          TrajectoryFault::kSizes,
          fmt::format("{}: {} positions, {} velocities, {} accelerations for {} joints", sample_text(trajectory, i),
                      p.positions.size(), p.velocities.size(), p.accelerations.size(), dof));
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (!std::isfinite(p.time_from_start)) {
      return refuse(TrajectoryFault::kNonFinite, fmt::format("sample {}: time_from_start is {}", i, p.time_from_start));
    }
    for (std::size_t j = 0; j < dof; ++j) {
      for (const auto& [what, values] : {std::pair{"position", &p.positions}, std::pair{"velocity", &p.velocities},
                                         std::pair{"acceleration", &p.accelerations}}) {
        if (!std::isfinite((*values)[j])) {
          return refuse(TrajectoryFault::kNonFinite,
                        fmt::format("{}, {}: {} is {}", sample_text(trajectory, i), names[j], what, (*values)[j]));
        }
      }
    }
  }
  if (points.front().time_from_start < 0.0) {
    return refuse(TrajectoryFault::kTime, fmt::format("{}: time_from_start is negative", sample_text(trajectory, 0)));
  }
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!(points[i].time_from_start > points[i - 1].time_from_start)) {
      return refuse(TrajectoryFault::kTime,
                    fmt::format("{}: time_from_start does not increase (sample {} is at {:.6f} s)",
                                sample_text(trajectory, i), i - 1, points[i - 1].time_from_start));
    }
  }

  // The start: a trajectory must continue the arm's state, not jump to its first point.
  for (std::size_t j = 0; j < dof; ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    if (std::abs(current_velocities[jj]) > tolerances_.rest_velocity) {
      return refuse(TrajectoryFault::kArmMoving,
                    fmt::format("the arm is moving: {} at {:.6f} rad/s (at rest below {} rad/s)", names[j],
                                current_velocities[jj], tolerances_.rest_velocity));
    }
  }
  for (std::size_t j = 0; j < dof; ++j) {
    const double away = points.front().positions[j] - current_positions[static_cast<Eigen::Index>(j)];
    if (std::abs(away) > tolerances_.start_position) {
      return refuse(
          TrajectoryFault::kStartAway,
          fmt::format("{}, {}: starts at {:.6f} rad, {:.6f} rad from the current {:.6f} rad (tolerance {} rad)",
                      sample_text(trajectory, 0), names[j], points.front().positions[j], away,
                      current_positions[static_cast<Eigen::Index>(j)], tolerances_.start_position));
    }
  }
  for (std::size_t j = 0; j < dof; ++j) {
    if (std::abs(points.front().velocities[j]) > tolerances_.rest_velocity) {
      return refuse(TrajectoryFault::kStartMoving,
                    fmt::format("{}, {}: starts at {:.6f} rad/s, not at rest", sample_text(trajectory, 0), names[j],
                                points.front().velocities[j]));
    }
  }

  // Every sample within the limits as declared.
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    for (std::size_t j = 0; j < dof; ++j) {
      const auto& limit = limits[j];
      if (p.positions[j] < limit.lower - tolerances_.position_limit ||
          p.positions[j] > limit.upper + tolerances_.position_limit) {
        return refuse(TrajectoryFault::kPositionLimit,
                      fmt::format("{}, {}: position {:.6f} rad outside [{:.4f}, {:.4f}] rad",
                                  sample_text(trajectory, i), names[j], p.positions[j], limit.lower, limit.upper));
      }
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = 0; j < dof; ++j) {
      const double v = points[i].velocities[j];
      if (std::abs(v) > limits[j].velocity * grow) {
        return refuse(TrajectoryFault::kVelocityLimit,
                      fmt::format("{}, {}: velocity {:.4f} rad/s over the limit {:.4f} rad/s",
                                  sample_text(trajectory, i), names[j], v, limits[j].velocity));
      }
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = 0; j < dof; ++j) {
      const double a = points[i].accelerations[j];
      if (std::abs(a) > limits[j].acceleration * grow) {
        return refuse(TrajectoryFault::kAccelerationLimit,
                      fmt::format("{}, {}: acceleration {:.4f} rad/s^2 over the limit {:.4f} rad/s^2",
                                  sample_text(trajectory, i), names[j], a, limits[j].acceleration));
      }
    }
  }

  // The positions themselves, whatever the velocities and accelerations say. A difference
  // quotient is a mean of the true velocity over the interval (and the second difference a
  // weighted mean of the acceleration over two), so a feasible motion passes however it is
  // sampled; the rounding term only matters for a tiny last interval.
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double h = points[i].time_from_start - points[i - 1].time_from_start;
    for (std::size_t j = 0; j < dof; ++j) {
      const double step = points[i].positions[j] - points[i - 1].positions[j];
      if (std::abs(step) > limits[j].velocity * grow * h + 2.0 * rounding) {
        return refuse(
            TrajectoryFault::kStepTooFast,
            fmt::format("{}, {}: moves {:.6f} rad in {:.6f} s from sample {}, {:.4f} rad/s over the limit {:.4f} rad/s",
                        sample_text(trajectory, i), names[j], step, h, i - 1, step / h, limits[j].velocity));
      }
    }
  }
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const double h1 = points[i].time_from_start - points[i - 1].time_from_start;
    const double h2 = points[i + 1].time_from_start - points[i].time_from_start;
    for (std::size_t j = 0; j < dof; ++j) {
      const double d1 = (points[i].positions[j] - points[i - 1].positions[j]) / h1;
      const double d2 = (points[i + 1].positions[j] - points[i].positions[j]) / h2;
      const double a = 2.0 * (d2 - d1) / (h1 + h2);
      const double slack = 2.0 * (2.0 * rounding / h1 + 2.0 * rounding / h2) / (h1 + h2);
      if (std::abs(a) > limits[j].acceleration * grow + slack) {
        return refuse(
            TrajectoryFault::kStepAcceleration,
            fmt::format(
                "{}, {}: samples {}-{} bend at {:.4f} rad/s^2 by their positions, over the limit {:.4f} rad/s^2",
                sample_text(trajectory, i), names[j], i - 1, i + 1, a, limits[j].acceleration));
      }
    }
  }
  // The declared velocities must describe the motion the positions make, since the controller
  // interpolates with both: the mean of the endpoints' velocities differs from the difference
  // quotient by at most a quarter of the interval times the largest acceleration (trapezoid rule).
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double h = points[i].time_from_start - points[i - 1].time_from_start;
    for (std::size_t j = 0; j < dof; ++j) {
      const double quotient = (points[i].positions[j] - points[i - 1].positions[j]) / h;
      const double mean = 0.5 * (points[i].velocities[j] + points[i - 1].velocities[j]);
      const double allowed = 0.5 * limits[j].acceleration * grow * h + tolerances_.limit_fraction * limits[j].velocity +
                             2.0 * rounding / h;
      if (std::abs(quotient - mean) > allowed) {
        return refuse(TrajectoryFault::kVelocityMismatch,
                      fmt::format("{}, {}: declared velocities {:.4f} and {:.4f} rad/s (from sample {}) but the "
                                  "positions move at {:.4f} rad/s",
                                  sample_text(trajectory, i), names[j], points[i - 1].velocities[j],
                                  points[i].velocities[j], i - 1, quotient));
      }
    }
  }

  const std::size_t last = points.size() - 1;
  for (std::size_t j = 0; j < dof; ++j) {
    if (std::abs(points[last].velocities[j]) > tolerances_.rest_velocity) {
      return refuse(TrajectoryFault::kEndMoving,
                    fmt::format("{}, {}: ends at {:.6f} rad/s, not at rest", sample_text(trajectory, last), names[j],
                                points[last].velocities[j]));
    }
  }
  return {};
}

}  // namespace showme::controller
