#include "dds_clients.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <optional>

#include "showme/core/error.hpp"
#include "showme/dds/topic_names.hpp"

namespace showme::executive {
namespace {

using Clock = std::chrono::steady_clock;

// How long a command waits for the controller's reader and writer to be matched: a controller
// that has not been discovered in this time is taken as absent.
constexpr std::chrono::milliseconds kMatchTimeout{5000};
// How often a command's wait looks at the controller's liveliness (no sample wakes it for that).
constexpr std::chrono::milliseconds kLossCheckPeriod{100};
// How often the recording thread looks whether it is asked to stop.
constexpr std::chrono::milliseconds kRecordingStopCheck{50};
// How long the end of a motion waits for the controller's next state: a few periods at its
// default 100 Hz.
constexpr std::chrono::milliseconds kFinalStateWait{100};
// The controller's --state-rate already decimates its 1 kHz states, and its stamps are not on an
// exact grid: every state it publishes is kept (one per 1 ms tick at most).
constexpr double kRecordingRate_hz = 1000.0;

// Samples that arrived before now are of the past: the caller asks for what comes after.
template <class T, class Keep>
std::optional<T> next_sample(dds::Reader<T>& reader, Keep keep, std::chrono::milliseconds timeout) {
  (void)reader.take();
  const auto deadline = Clock::now() + timeout;
  while (true) {
    std::optional<T> latest;
    for (auto& sample : reader.take()) {
      if (keep(sample)) latest = std::move(sample);
    }
    if (latest) return latest;
    const auto now = Clock::now();
    if (now >= deadline) return std::nullopt;
    (void)reader.wait_for_data(deadline - now);
  }
}

std::uint64_t first_command_id() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

}  // namespace

DdsPlannerClient::DdsPlannerClient(const dds::Participant& participant, std::string service_name)
    : requester_(participant, std::move(service_name)) {}

PlanReply DdsPlannerClient::plan(const PlanRequest& request, std::chrono::milliseconds deadline) {
  return requester_.call(request, deadline);
}

bool DdsPlannerClient::wait_until_available(std::chrono::milliseconds timeout) {
  return requester_.wait_for_service(timeout);
}

DdsRobotClient::DdsRobotClient(const dds::Participant& participant, std::string robot)
    : robot_(std::move(robot)),
      trajectory_commands_(participant, dds::topics::kTrajectoryCommands),
      gripper_commands_(participant, dds::topics::kGripperCommands),
      results_(participant, dds::topics::kTrajectoryResults),
      joint_states_(participant, dds::topics::kJointStates),
      next_id_(first_command_id()),
      recorded_states_(participant, dds::topics::kJointStates),
      recorder_(kRecordingRate_hz),
      recording_thread_([this](const std::stop_token& stop) { record_states(stop); }) {}

void DdsRobotClient::record_states(const std::stop_token& stop) {
  while (!stop.stop_requested()) {
    if (!recorded_states_.wait_for_data(kRecordingStopCheck)) continue;
    for (auto& state : recorded_states_.take()) {
      if (state.robot != robot_) continue;
      const std::lock_guard lock(recording_mutex_);
      if (recording_) recorder_.sample(state);
      latest_state_ = std::move(state);
      ++states_seen_;
      state_arrived_.notify_all();
    }
  }
}

void DdsRobotClient::begin_node(std::uint32_t node_id, const std::string& node_name) {
  const std::lock_guard lock(recording_mutex_);
  recorder_.begin_node(node_id, node_name);
}

std::vector<ExecutedTrajectory> DdsRobotClient::executed_trajectories() const {
  const std::lock_guard lock(recording_mutex_);
  return recorder_.trajectories();
}

void DdsRobotClient::begin_motion() {
  const std::lock_guard lock(recording_mutex_);
  if (latest_state_) recorder_.sample(*latest_state_);  // where the motion starts from
  recording_ = true;
}

void DdsRobotClient::end_motion() {
  std::unique_lock lock(recording_mutex_);
  const std::uint64_t seen = states_seen_;
  (void)state_arrived_.wait_for(lock, kFinalStateWait, [&] { return states_seen_ > seen; });
  if (states_seen_ > seen && latest_state_) recorder_.end_motion(*latest_state_);
  recording_ = false;
}

std::optional<JointState> DdsRobotClient::joint_state(std::chrono::milliseconds timeout) {
  return next_sample(
      joint_states_, [this](const JointState& state) { return state.robot == robot_; }, timeout);
}

template <class Command>
CommandOutcome DdsRobotClient::send(dds::Writer<Command>& writer, const Command& command, const char* what,
                                    std::chrono::milliseconds deadline) {
  const auto match = std::min(deadline, kMatchTimeout);
  if (!writer.wait_for_readers(1, match) || !results_.wait_for_writers(1, match)) {
    throw TimeoutError(fmt::format("no controller matched on {} and {} within {} ms", writer.topic_name(),
                                   dds::topics::kTrajectoryResults.name, match.count()));
  }
  (void)results_.take();                    // results of earlier commands
  (void)results_.take_liveliness_change();  // and losses before this command
  begin_motion();
  // However the command ends (a result, a timeout, a lost controller), its recording ends.
  struct MotionEnd {
    DdsRobotClient& client;
    ~MotionEnd() { client.end_motion(); }
  } motion_end{*this};
  writer.write(command);
  const auto end = Clock::now() + deadline;
  bool accepted = false;
  std::optional<dds_instance_handle_t> controller;  // the writer of the answers
  while (true) {
    for (const auto& [result, writer_handle] : results_.take_with_writers()) {
      if (result.robot != robot_ || result.id != command.id) continue;
      controller = writer_handle;
      if (result.outcome == TrajectoryOutcome::kAccepted) {
        accepted = true;
        continue;
      }
      return {result.outcome, result.message};
    }
    // The results writer's liveliness is leased (kCommand): a controller that died is known
    // within a second, not at the end of a long motion's deadline.
    const auto change = results_.take_liveliness_change();
    if (controller && (change.alive_writers == 0 ||
                       std::find(change.lost.begin(), change.lost.end(), *controller) != change.lost.end())) {
      throw TimeoutError(fmt::format("'{}' was lost during {} {} ({})", robot_, what, command.id,
                                     accepted ? "accepted, running" : "answered, not ended"));
    }
    const auto now = Clock::now();
    if (now >= end) break;
    (void)results_.wait_for_data(std::min<Clock::duration>(end - now, kLossCheckPeriod));
  }
  throw TimeoutError(
      accepted ? fmt::format("the {} {} was accepted but did not end within {} ms", what, command.id, deadline.count())
               : fmt::format("no answer to {} {} from '{}' within {} ms", what, command.id, robot_, deadline.count()));
}

CommandOutcome DdsRobotClient::execute(const JointTrajectory& trajectory, std::chrono::milliseconds deadline) {
  return send(trajectory_commands_, TrajectoryCommand{robot_, next_id_++, trajectory}, "trajectory", deadline);
}

CommandOutcome DdsRobotClient::move_gripper(GripperAction action, double width, double speed, double force,
                                            std::chrono::milliseconds deadline) {
  return send(gripper_commands_, GripperCommand{robot_, next_id_++, action, width, speed, force}, "gripper command",
              deadline);
}

DdsWorldObserver::DdsWorldObserver(const dds::Participant& participant, std::string world)
    : world_(std::move(world)), poses_(participant, dds::topics::kLiveElementPoses) {}

std::optional<std::vector<ElementPose>> DdsWorldObserver::fresh_object_poses(std::chrono::milliseconds timeout) {
  auto poses = next_sample(
      poses_, [this](const FramePoses& frame) { return frame.demonstration == world_ && !frame.end_of_stream; },
      timeout);
  if (!poses) return std::nullopt;
  return std::move(poses->elements);
}

DdsExecutionPorts::DdsExecutionPorts(const dds::Participant& participant, const std::string& planner_service,
                                     const std::string& robot_name, const std::string& world_name)
    : planner(participant, planner_service),
      robot(participant, robot_name),
      world(participant, world_name),
      statuses(participant, dds::topics::kNodeStatuses) {}

void DdsExecutionPorts::publish_status(const NodeStatus& status) {
  if (status.state == NodeState::kRunning) robot.begin_node(status.node_id, status.node_name);
  statuses.write(status);
}

void DdsExecutionPorts::wait_for_status_acknowledgments() const {
  if (!statuses.wait_for_acknowledgments(std::chrono::seconds(2))) {
    spdlog::warn("not every reader acknowledged the node statuses (they stay latched while this service runs)");
  }
}

TaskPlan wait_for_task_plan(const dds::ServiceRuntime& runtime, const std::string& demonstration, double timeout_s) {
  dds::Reader<TaskPlan> plans(runtime.participant(), dds::topics::kTaskPlans);
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (!runtime.stop_requested() && Clock::now() < deadline) {
    for (auto& plan : plans.take()) {
      if (plan.demonstration == demonstration) return plan;
    }
    (void)plans.wait_for_data(std::chrono::milliseconds(100));
  }
  if (runtime.stop_requested()) throw Error("stopped by a signal before the task plan arrived");
  throw TimeoutError(
      fmt::format("no task plan of '{}' on {} within {} s", demonstration, dds::topics::kTaskPlans.name, timeout_s));
}

}  // namespace showme::executive
