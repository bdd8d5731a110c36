// The executive's clients in one process, for `showme run` and tests: the planner library called
// directly and the simulated Panda stepped tick by tick, as fast as it computes (no wall clock).
#pragma once

#include <cstdint>

#include "showme/controller/simulated_panda.hpp"
#include "showme/core/workcell.hpp"
#include "showme/executive/executed_trajectories.hpp"
#include "showme/executive/execution_clients.hpp"
#include "showme/executive/motion_paths.hpp"
#include "showme/planner/planning_context.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme::executive {

class LocalPlanner final : public PlannerClient {
 public:
  // Plans with `context`, which must outlive it.
  explicit LocalPlanner(const planner::PlanningContext& context) : context_(context) {}
  [[nodiscard]] PlanReply plan(const PlanRequest& request, std::chrono::milliseconds deadline) override;

 private:
  const planner::PlanningContext& context_;
};

// The simulated Panda in the workcell's world, started from its initial joints (or the ready
// pose) with the fingers open; object poses reported in the table frame.
class SimulatedCell final : public RobotClient, public WorldObserver {
 public:
  // Throws InvalidInputError for initial joints the arm cannot take.
  SimulatedCell(const planner::RobotModel& model, const Workcell& cell);

  [[nodiscard]] std::optional<JointState> joint_state(std::chrono::milliseconds timeout) override;
  [[nodiscard]] CommandOutcome execute(const JointTrajectory& trajectory, std::chrono::milliseconds deadline) override;
  [[nodiscard]] CommandOutcome move_gripper(GripperAction action, double width, double speed, double force,
                                            std::chrono::milliseconds deadline) override;
  [[nodiscard]] std::optional<std::vector<ElementPose>> fresh_object_poses(std::chrono::milliseconds timeout) override;

  [[nodiscard]] const controller::SimulatedPanda& robot() const { return robot_; }
  // Sampled at 100 Hz of simulated time.
  [[nodiscard]] const MotionPaths& paths() const { return paths_; }
  // The arm's and fingers' states during every command, at 100 Hz of simulated time on the same
  // ticks as paths(); tell it which node runs (begin_node) before the node's commands.
  [[nodiscard]] ExecutedTrajectoryRecorder& executed() { return executed_; }
  [[nodiscard]] const ExecutedTrajectoryRecorder& executed() const { return executed_; }

 private:
  // Steps until the robot is idle or `deadline` of simulated time passed; false on the deadline.
  bool step_until_idle(std::chrono::milliseconds deadline);
  void record_paths();
  // Steps an accepted command to its end and returns its last result; past `deadline` the robot
  // is stopped and TimeoutError names `what` did not end.
  template <class TakeResults>
  CommandOutcome run_to_end(TakeResults take_results, std::chrono::milliseconds deadline, const char* what);

  Workcell cell_;
  controller::SimulatedPanda robot_;
  std::uint64_t next_id_{1};
  MotionPaths paths_;
  ExecutedTrajectoryRecorder executed_;
};

}  // namespace showme::executive
