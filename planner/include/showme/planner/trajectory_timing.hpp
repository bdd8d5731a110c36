// A planned path timed for the 1 kHz controller within the robot's limits, without letting the
// time parameterization's corner blends cut into an obstacle the path itself went around.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "showme/core/trajectory.hpp"
#include "showme/planner/motion_planner.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme::planner {

struct TimedPath {
  JointTrajectory trajectory;  // sampled every 1 ms, the last sample at the end, at rest
  double duration_s{0.0};
  bool blended{true};         // false: the blends collided, the path is followed exactly
  bool collision_free{true};  // false: even followed exactly, a 1 kHz sample collides
};

// Time-optimal (parameterize_time_optimal) with the model's velocity and acceleration limits,
// scaled. The 1 kHz samples are checked every check_step_rad against `valid`; when a blended
// corner collides, the path is timed again stopping at every corner, which follows it exactly;
// when a sample of that collides too (a thin contact between the path's checked states),
// collision_free is false. With `certified` (CollisionWorld::path_validity_function) the
// samples and the motions between them are proven free instead of checked every check_step_rad.
// Throws InvalidInputError for an empty path or scalings outside (0, 1].
[[nodiscard]] TimedPath time_path(const RobotModel& model, const std::vector<Eigen::VectorXd>& path,
                                  const StateValidity& valid, double velocity_scaling = 1.0,
                                  double acceleration_scaling = 1.0, double check_step_rad = 0.005,
                                  const PathValidity& certified = {});

// One part of a path with the validity it was planned under (its allowed contacts, its gripper
// width), and how fast it may go: a fraction in (0, 1] of the path's velocity and acceleration
// scalings (a motion close to or in contact with an object goes slower, so the arm tracks it
// closely).
struct PathSegment {
  std::vector<Eigen::VectorXd> path;
  StateValidity valid;
  double speed_fraction{1.0};
};

// Each segment timed by time_path on its own, at rest where one ends and the next begins, and the
// samples joined into one trajectory: no blend joins two segments, so a straight Cartesian segment
// is not cut short at its ends by the corner into the next. Each segment is timed with the
// scalings times its speed_fraction, and must start where the one before ends. blended and
// collision_free hold for every segment. Throws InvalidInputError for no segments, an empty one or
// a speed_fraction outside (0, 1].
[[nodiscard]] TimedPath time_segments(const RobotModel& model, const std::vector<PathSegment>& segments,
                                      double velocity_scaling = 1.0, double acceleration_scaling = 1.0,
                                      double check_step_rad = 0.005);

}  // namespace showme::planner
