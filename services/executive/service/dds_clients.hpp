// The executive's clients over DDS: the planner service by request/reply, the controller by its
// command and result topics and joint states, the objects by element poses (from perception or
// the simulated world alike), and the task plan the analysis publishes.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "showme/core/task_plan.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/planning_service.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/requester.hpp"
#include "showme/dds/service_runtime.hpp"
#include "showme/dds/writer.hpp"
#include "showme/executive/executed_trajectories.hpp"
#include "showme/executive/execution_clients.hpp"

namespace showme::executive {

class DdsPlannerClient final : public PlannerClient {
 public:
  DdsPlannerClient(const dds::Participant& participant, std::string service_name);
  [[nodiscard]] PlanReply plan(const PlanRequest& request, std::chrono::milliseconds deadline) override;
  [[nodiscard]] bool wait_until_available(std::chrono::milliseconds timeout) override;

 private:
  dds::Requester<dds::PlanningService> requester_;
};

class DdsRobotClient final : public RobotClient {
 public:
  DdsRobotClient(const dds::Participant& participant, std::string robot);

  [[nodiscard]] std::optional<JointState> joint_state(std::chrono::milliseconds timeout) override;
  [[nodiscard]] CommandOutcome execute(const JointTrajectory& trajectory, std::chrono::milliseconds deadline) override;
  [[nodiscard]] CommandOutcome move_gripper(GripperAction action, double width, double speed, double force,
                                            std::chrono::milliseconds deadline) override;

  // The joint states the controller published during each command, as they arrived (a best-effort
  // topic at the controller's --state-rate: a lost sample is a gap, never filled in), per node of
  // the tree: begin_node() names the node whose commands follow. Both are thread safe.
  void begin_node(std::uint32_t node_id, const std::string& node_name);
  [[nodiscard]] std::vector<ExecutedTrajectory> executed_trajectories() const;

 private:
  // Takes every joint state of the robot into the recorder while a command runs.
  void record_states(const std::stop_token& stop);
  // From the command's write to its end: the states in between are the command's; the end is the
  // first state that arrives after the result (or none within a few state periods).
  void begin_motion();
  void end_motion();

  // Writes the command once the controller reads the topic, then waits for its final result;
  // throws TimeoutError at the deadline, or as soon as the controller's results writer is lost.
  template <class Command>
  CommandOutcome send(dds::Writer<Command>& writer, const Command& command, const char* what,
                      std::chrono::milliseconds deadline);

  std::string robot_;
  dds::Writer<TrajectoryCommand> trajectory_commands_;
  dds::Writer<GripperCommand> gripper_commands_;
  dds::Reader<TrajectoryResult> results_;
  dds::Reader<JointState> joint_states_;
  // Commands are numbered from one counter (the controller answers both on one topic), started
  // from the clock so that a restarted executive does not reuse its predecessor's ids.
  std::uint64_t next_id_;
  // A reader of its own for the recording thread; joint_state() keeps joint_states_.
  dds::Reader<JointState> recorded_states_;
  mutable std::mutex recording_mutex_;
  std::condition_variable state_arrived_;
  ExecutedTrajectoryRecorder recorder_;
  bool recording_{false};
  std::uint64_t states_seen_{0};
  std::optional<JointState> latest_state_;
  std::jthread recording_thread_;  // last: started once the rest exists, joined first
};

class DdsWorldObserver final : public WorldObserver {
 public:
  // `world` is the demonstration key of the stream that shows the robot's objects.
  DdsWorldObserver(const dds::Participant& participant, std::string world);
  [[nodiscard]] std::optional<std::vector<ElementPose>> fresh_object_poses(std::chrono::milliseconds timeout) override;

 private:
  std::string world_;
  dds::Reader<FramePoses> poses_;
};

// Everything the executive service talks to, over one participant: the planner, the robot, the
// objects' poses, and the latched node statuses it publishes.
struct DdsExecutionPorts {
  DdsExecutionPorts(const dds::Participant& participant, const std::string& planner_service, const std::string& robot,
                    const std::string& world);
  // Publishes a node's status; a running node also names the commands the robot records next.
  void publish_status(const NodeStatus& status);
  // Warns unless every reader acknowledged the node statuses within 2 s.
  void wait_for_status_acknowledgments() const;

  DdsPlannerClient planner;
  DdsRobotClient robot;
  DdsWorldObserver world;
  dds::Writer<NodeStatus> statuses;
};

// The latched plan of `demonstration` on showme/v2/task_plans, however late this service joined.
// Throws TimeoutError when none arrives within `timeout_s`, Error when a signal asks the service to stop first.
[[nodiscard]] TaskPlan wait_for_task_plan(const dds::ServiceRuntime& runtime, const std::string& demonstration,
                                          double timeout_s);

}  // namespace showme::executive
