// What the executive needs of the rest of the system, whoever provides it: a planner to ask, a
// robot to command, and the objects' current poses. The executive service provides them over DDS;
// `showme run` in-process (simulated_cell.hpp).
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "showme/core/element_poses.hpp"
#include "showme/core/planning.hpp"
#include "showme/core/trajectory.hpp"

namespace showme::executive {

class PlannerClient {
 public:
  virtual ~PlannerClient() = default;
  // The planner's answer. Throws TimeoutError (or another showme::Error) when the planner cannot
  // be reached or does not answer within `deadline`.
  [[nodiscard]] virtual PlanReply plan(const PlanRequest& request, std::chrono::milliseconds deadline) = 0;
  // True once the planner can be asked (again), false when it was not within `timeout`. An
  // in-process planner always can.
  [[nodiscard]] virtual bool wait_until_available(std::chrono::milliseconds /*timeout*/) { return true; }
};

// The end of a command: kSucceeded, or kRejected / kAborted with the robot's reason.
struct CommandOutcome {
  TrajectoryOutcome outcome{TrajectoryOutcome::kAborted};
  std::string message;
};

class RobotClient {
 public:
  virtual ~RobotClient() = default;
  // The arm's and fingers' latest state; nullopt when none arrived within `timeout`.
  [[nodiscard]] virtual std::optional<JointState> joint_state(std::chrono::milliseconds timeout) = 0;
  // Runs the trajectory to its end. Throws TimeoutError when the robot does not answer within
  // `deadline` (its acceptance, then its result), or is lost before it answers.
  [[nodiscard]] virtual CommandOutcome execute(const JointTrajectory& trajectory,
                                               std::chrono::milliseconds deadline) = 0;
  // Moves (kMove) or closes (kGrasp) the fingers to `width` and waits for the result, as execute().
  [[nodiscard]] virtual CommandOutcome move_gripper(GripperAction action, double width, double speed, double force,
                                                    std::chrono::milliseconds deadline) = 0;
};

class WorldObserver {
 public:
  virtual ~WorldObserver() = default;
  // The objects' poses (table frame, as perception reports them) observed after this call began;
  // nullopt when none arrived within `timeout`.
  [[nodiscard]] virtual std::optional<std::vector<ElementPose>> fresh_object_poses(
      std::chrono::milliseconds timeout) = 0;
};

}  // namespace showme::executive
