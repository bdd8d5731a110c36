// A straight-line motion of the tool: the tip's pose interpolated from the current state to a
// target (position on a line, orientation by slerp) in small steps, each solved by IK seeded with
// the previous step, so the arm follows the line on one branch and every step is collision checked.
#pragma once

#include <Eigen/Geometry>

#include <functional>
#include <string>
#include <vector>

#include "showme/planner/inverse_kinematics.hpp"
#include "showme/planner/motion_planner.hpp"

namespace showme::planner {

struct CartesianPathOptions {
  double max_position_step_m{0.005};                   // between consecutive interpolated poses
  double max_rotation_step_rad{0.034906585039886591};  // 2 degrees
  // A step that moves any joint more than this (rad) is a branch flip, not a small move (near a
  // wrist singularity a continuous motion moves a joint up to about 0.1 rad per 5 mm step).
  double max_joint_jump_rad{0.25};
  // The joint-space motion between two steps is taken as the tool's; it may leave the line by
  // at most this much (m) at its middle, else the path is refused as a jump (a flip between two
  // states on the line swings the tool far off it in between).
  double max_line_deviation_m{0.001};
  // The joint-space motion between two steps is checked at this joint step (rad).
  double check_step_rad{0.0025};
};

enum class CartesianPathStatus { kSuccess, kUnreachable, kCollision, kJointJump };
[[nodiscard]] const char* to_string(CartesianPathStatus status);

struct CartesianPath {
  CartesianPathStatus status{CartesianPathStatus::kUnreachable};
  std::string message;                     // for anything but kSuccess: what, and where along the path
  std::vector<Eigen::VectorXd> waypoints;  // the start state first, then one per step (all on success)
  double fraction{0.0};                    // of the line covered by the valid waypoints, 0 ... 1
};

// Why a state is invalid, for the message (e.g. the colliding pair); may be empty.
using InvalidityExplanation = std::function<std::string(const Eigen::VectorXd& q)>;

// Plans the tip from start (whose tip pose the line starts at) to target, both in the base frame.
// Never throws for a line that cannot be followed: the status says why and at how many percent.
// Throws InvalidInputError for a start of the wrong size or non-finite start or target.
[[nodiscard]] CartesianPath plan_cartesian_path(const InverseKinematics& ik, const StateValidity& valid,
                                                const Eigen::VectorXd& start, const Eigen::Isometry3d& target,
                                                const CartesianPathOptions& options = {},
                                                const InvalidityExplanation& explain = {});

}  // namespace showme::planner
