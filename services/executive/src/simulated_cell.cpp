#include "showme/executive/simulated_cell.hpp"

#include <fmt/format.h>

#include "showme/controller/workcell_simulation.hpp"
#include "showme/core/error.hpp"
#include "showme/planner/planning_context.hpp"

namespace showme::executive {
namespace {

// Simulated ticks between two points of the recorded tip path and of the executed trajectories:
// 100 Hz.
constexpr std::uint64_t kPathTicks = 10;
constexpr double kPathRate_hz = 100.0;

}  // namespace

PlanReply LocalPlanner::plan(const PlanRequest& request, std::chrono::milliseconds /*deadline*/) {
  // In one process the call returns when planning is done; the request's own time limit bounds it.
  return planner::plan_request(context_, request);
}

SimulatedCell::SimulatedCell(const planner::RobotModel& model, const Workcell& cell)
    : cell_(cell),
      robot_(model, controller::initial_positions_of(cell), controller::simulated_world_of(cell)),
      executed_(kPathRate_hz) {
  record_paths();
}

void SimulatedCell::record_paths() {
  constexpr double kPathStep = 0.001;  // m
  const auto append = [](std::vector<Eigen::Vector3d>& path, const Eigen::Vector3d& point) {
    if (path.empty() || (path.back() - point).norm() >= kPathStep) {
      path.push_back(point);
      return true;
    }
    return false;
  };
  if (append(paths_.tip, (cell_.robot_base * Pose::from_isometry(robot_.tip_pose())).position))
    paths_.tip_time_s.push_back(robot_.time_s());
  for (const ElementPose& element : controller::object_poses_in_table(robot_.world(), cell_)) {
    (void)append(paths_.objects[element.name], element.pose.position);
  }
}

std::optional<JointState> SimulatedCell::joint_state(std::chrono::milliseconds /*timeout*/) {
  return robot_.joint_state();
}

bool SimulatedCell::step_until_idle(std::chrono::milliseconds deadline) {
  const std::uint64_t last = robot_.ticks() + static_cast<std::uint64_t>(deadline.count());
  executed_.sample(robot_.joint_state());
  while ((robot_.executing() || robot_.gripper_moving()) && robot_.ticks() < last) {
    robot_.step();
    if (robot_.ticks() % kPathTicks == 0) {
      record_paths();
      executed_.sample(robot_.joint_state());
    }
  }
  executed_.end_motion(robot_.joint_state());
  return !robot_.executing() && !robot_.gripper_moving();
}

template <class TakeResults>
CommandOutcome SimulatedCell::run_to_end(TakeResults take_results, std::chrono::milliseconds deadline,
                                         const char* what) {
  if (!step_until_idle(deadline)) {
    robot_.stop("no result within the deadline");
    (void)take_results();
    throw TimeoutError(fmt::format("the {} did not end within {} ms", what, deadline.count()));
  }
  const auto results = take_results();
  if (results.empty()) return {TrajectoryOutcome::kAborted, "no result"};
  return {results.back().outcome, results.back().message};
}

CommandOutcome SimulatedCell::execute(const JointTrajectory& trajectory, std::chrono::milliseconds deadline) {
  const TrajectoryResult accepted = robot_.execute({robot_.joint_state().robot, next_id_++, trajectory});
  if (accepted.outcome != TrajectoryOutcome::kAccepted) return {accepted.outcome, accepted.message};
  return run_to_end([this] { return robot_.take_results(); }, deadline, "trajectory");
}

CommandOutcome SimulatedCell::move_gripper(GripperAction action, double width, double speed, double force,
                                           std::chrono::milliseconds deadline) {
  const controller::GripperResult accepted =
      robot_.move_gripper({robot_.joint_state().robot, next_id_++, action, width, speed, force});
  if (accepted.outcome != TrajectoryOutcome::kAccepted) return {accepted.outcome, accepted.message};
  return run_to_end([this] { return robot_.take_gripper_results(); }, deadline, "gripper command");
}

std::optional<std::vector<ElementPose>> SimulatedCell::fresh_object_poses(std::chrono::milliseconds /*timeout*/) {
  return controller::object_poses_in_table(robot_.world(), cell_);
}

}  // namespace showme::executive
