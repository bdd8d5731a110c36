#include "showme/planner/trajectory_timing.hpp"

#include <fmt/format.h>

#include "showme/core/error.hpp"
#include "showme/planner/time_parameterization.hpp"

namespace showme::planner {

TimedPath time_path(const RobotModel& model, const std::vector<Eigen::VectorXd>& path, const StateValidity& valid,
                    double velocity_scaling, double acceleration_scaling, double check_step_rad,
                    const PathValidity& certified) {
  Eigen::VectorXd velocity(static_cast<Eigen::Index>(model.dof()));
  Eigen::VectorXd acceleration(static_cast<Eigen::Index>(model.dof()));
  for (std::size_t j = 0; j < model.dof(); ++j) {
    velocity[static_cast<Eigen::Index>(j)] = model.limits()[j].velocity;
    acceleration[static_cast<Eigen::Index>(j)] = model.limits()[j].acceleration;
  }
  TimeParameterizationOptions options;
  options.velocity_scaling = velocity_scaling;
  options.acceleration_scaling = acceleration_scaling;
  TimedPath timed;
  for (const double deviation : {options.max_deviation, 0.0}) {
    options.max_deviation = deviation;
    const auto trajectory = parameterize_time_optimal(path, velocity, acceleration, options);
    timed.trajectory = sample_joint_trajectory(trajectory, model.joint_names(), 0.001);
    timed.duration_s = trajectory.duration();
    timed.blended = deviation > 0.0;
    std::vector<Eigen::VectorXd> executed;
    executed.reserve(timed.trajectory.points.size());
    for (const auto& point : timed.trajectory.points) {
      executed.push_back(
          Eigen::Map<const Eigen::VectorXd>(point.positions.data(), static_cast<Eigen::Index>(point.positions.size())));
    }
    timed.collision_free =
        certified ? certified(executed) : !first_invalid_state(executed, valid, check_step_rad).has_value();
    if (timed.collision_free) break;
  }
  return timed;
}

TimedPath time_segments(const RobotModel& model, const std::vector<PathSegment>& segments, double velocity_scaling,
                        double acceleration_scaling, double check_step_rad) {
  if (segments.empty()) throw InvalidInputError("time_segments: no segments");
  TimedPath joined;
  joined.trajectory.joint_names = model.joint_names();
  for (const auto& segment : segments) {
    if (segment.path.empty()) throw InvalidInputError("time_segments: an empty segment");
    if (!(segment.speed_fraction > 0.0 && segment.speed_fraction <= 1.0)) {
      throw InvalidInputError(
          fmt::format("time_segments: a segment's speed fraction {} is outside (0, 1]", segment.speed_fraction));
    }
    TimedPath timed = time_path(model, segment.path, segment.valid, velocity_scaling * segment.speed_fraction,
                                acceleration_scaling * segment.speed_fraction, check_step_rad);
    const double offset = joined.duration_s;
    auto& points = timed.trajectory.points;
    // The first sample of a later segment is the last of the one before, both at rest.
    const std::size_t first = joined.trajectory.points.empty() ? 0 : 1;
    for (std::size_t i = first; i < points.size(); ++i) {
      points[i].time_from_start += offset;
      joined.trajectory.points.push_back(std::move(points[i]));
    }
    joined.duration_s += timed.duration_s;
    joined.blended = joined.blended && timed.blended;
    joined.collision_free = joined.collision_free && timed.collision_free;
  }
  return joined;
}

}  // namespace showme::planner
