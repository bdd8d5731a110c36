#include "showme/planner/cartesian_path.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "showme/core/error.hpp"

namespace showme::planner {
namespace {

// Percent of the line reached, for messages: whole percents, but never 100 before the end.
int percent(double fraction) {
  return fraction >= 1.0 ? 100 : std::min(99, static_cast<int>(std::floor(fraction * 100.0)));
}

Eigen::Isometry3d interpolated(const Eigen::Isometry3d& from, const Eigen::Quaterniond& from_rotation,
                               const Eigen::Isometry3d& to, const Eigen::Quaterniond& to_rotation, double t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = from.translation() + t * (to.translation() - from.translation());
  pose.linear() = from_rotation.slerp(t, to_rotation).toRotationMatrix();
  return pose;
}

}  // namespace

const char* to_string(CartesianPathStatus status) {
  switch (status) {
    case CartesianPathStatus::kSuccess:
      return "success";
    case CartesianPathStatus::kUnreachable:
      return "unreachable";
    case CartesianPathStatus::kCollision:
      return "collision";
    case CartesianPathStatus::kJointJump:
      return "joint jump";
  }
  return "unknown";
}

CartesianPath plan_cartesian_path(const InverseKinematics& ik, const StateValidity& valid, const Eigen::VectorXd& start,
                                  const Eigen::Isometry3d& target, const CartesianPathOptions& options,
                                  const InvalidityExplanation& explain) {
  const RobotModel& model = ik.model();
  if (static_cast<std::size_t>(start.size()) != model.dof()) {
    throw InvalidInputError(
        fmt::format("Cartesian path: a start of {} joint positions for {} joints", start.size(), model.dof()));
  }
  if (!start.allFinite() || !target.matrix().allFinite())
    throw InvalidInputError("Cartesian path: a non-finite start or target");
  if (!(options.max_position_step_m > 0.0) || !(options.max_rotation_step_rad > 0.0) ||
      !(options.check_step_rad > 0.0) || !(options.max_joint_jump_rad > 0.0) || !(options.max_line_deviation_m > 0.0)) {
    throw InvalidInputError("Cartesian path: steps, jump threshold and deviation must be positive");
  }
  CartesianPath path;
  const auto why = [&](const Eigen::VectorXd& q) {
    const std::string text = explain ? explain(q) : "";
    return text.empty() ? std::string() : ": " + text;
  };
  path.waypoints.push_back(start);
  if (!valid(start)) {
    path.status = CartesianPathStatus::kCollision;
    path.message = fmt::format("the start state is invalid{}", why(start));
    return path;
  }

  const Eigen::Isometry3d from = model.tip_pose(start);
  const Eigen::Quaterniond from_rotation(from.linear());
  Eigen::Quaterniond to_rotation(target.linear());
  to_rotation.normalize();
  const double distance = (target.translation() - from.translation()).norm();
  const double angle = from_rotation.angularDistance(to_rotation);
  const auto steps = static_cast<std::size_t>(std::max({1.0, std::ceil(distance / options.max_position_step_m - 1e-9),
                                                        std::ceil(angle / options.max_rotation_step_rad - 1e-9)}));

  for (std::size_t i = 1; i <= steps; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(steps);
    const double reached = static_cast<double>(i - 1) / static_cast<double>(steps);
    const Eigen::VectorXd& previous = path.waypoints.back();
    const Eigen::Isometry3d pose = interpolated(from, from_rotation, target, to_rotation, t);
    // Seeded by the previous step; restarts may only land near it, never on another branch.
    const IkCost near = [&](const Eigen::VectorXd& q, double distance_from_seed) -> std::optional<double> {
      if ((q - previous).cwiseAbs().maxCoeff() > options.max_joint_jump_rad) return std::nullopt;
      return distance_from_seed;
    };
    const auto fail = [&](CartesianPathStatus status, std::string message) {
      path.status = status;
      path.message = std::move(message);
      path.fraction = reached;
      return path;
    };
    const std::optional<Eigen::VectorXd> q = ik.solve(pose, previous, near);
    if (!q) {
      // Towards a target out of reach the arm stretches and its joints speed up before the
      // poses run out: that is the line leaving the workspace, not a branch flip.
      if (!ik.solve(target, previous)) {
        return fail(CartesianPathStatus::kUnreachable,
                    fmt::format("unreachable at {} % of the line (the target is out of reach)", percent(reached)));
      }
      if (const auto elsewhere = ik.solve(pose, previous)) {
        return fail(CartesianPathStatus::kJointJump,
                    fmt::format("a joint would jump {:.2f} rad at {} % of the line (a branch flip)",
                                (*elsewhere - previous).cwiseAbs().maxCoeff(), percent(reached)));
      }
      return fail(CartesianPathStatus::kUnreachable,
                  fmt::format("unreachable at {} % of the line (no joint state within the limits)", percent(reached)));
    }
    // Between the steps the arm moves in joint space; near a singularity that can swing the tool
    // off the line even when the steps' ends are on it.
    const Eigen::Isometry3d middle_target = interpolated(from, from_rotation, target, to_rotation,
                                                         (static_cast<double>(i) - 0.5) / static_cast<double>(steps));
    const double off_line = (model.tip_pose(0.5 * (previous + *q)).translation() - middle_target.translation()).norm();
    if (off_line > options.max_line_deviation_m) {
      return fail(CartesianPathStatus::kJointJump,
                  fmt::format("the arm leaves the line by {:.1f} mm between steps at {} % of the line",
                              off_line * 1000.0, percent(reached)));
    }
    if (const auto invalid = first_invalid_state({previous, *q}, valid, options.check_step_rad)) {
      return fail(CartesianPathStatus::kCollision,
                  fmt::format("collision at {} % of the line{}", percent(reached), why(*invalid)));
    }
    path.waypoints.push_back(*q);
  }
  path.status = CartesianPathStatus::kSuccess;
  path.fraction = 1.0;
  return path;
}

}  // namespace showme::planner
