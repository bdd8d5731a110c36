// showme-controller: the controller service. A simulated Panda and Franka Hand (showme_controller)
// stepped at 1 kHz in real time: it executes the trajectory and gripper commands addressed to its
// robot, reports their results, publishes joint states, and publishes the simulated objects' poses
// on the topic and frame perception uses, so the rest of the system cannot tell it from a camera.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "showme/controller/simulated_panda.hpp"
#include "showme/controller/simulated_world.hpp"
#include "showme/controller/simulation_state.hpp"
#include "showme/controller/tick_clock.hpp"
#include "showme/controller/workcell_simulation.hpp"
#include "showme/core/error.hpp"
#include "showme/core/program_command_line.hpp"
#include "showme/core/program_main.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/shutdown_signal.hpp"
#include "showme/core/workcell.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/dds/writer.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme {
namespace {

using controller::SimulatedPanda;

struct ServiceOptions {
  std::string workcell;
  std::string scene;
  std::string robot{"panda"};
  std::string world_name{"replica"};
  double pose_rate_hz{30.0};
  double state_rate_hz{100.0};
  std::string state_file;
  int domain_id{-1};
};

// How often (simulated time) the state file is written while the arm or the fingers move: a
// controller killed mid-motion comes back within this much of where the arm was.
constexpr std::uint64_t kStateFilePeriodTicks = 50;

// A trajectory is held in memory and checked sample by sample before it runs: five minutes at
// 1 kHz is far beyond any primitive, and refusing more keeps one absurd sample from stalling the loop.
constexpr std::size_t kMaxTrajectoryPoints = 300'000;

// The simulation's object poses in the table frame, as perception reports them.
FramePoses world_poses(const SimulatedPanda& robot, const Workcell& workcell, const std::string& world_name,
                       std::uint64_t frame) {
  return {world_name, frame, robot.time_s(), false, controller::object_poses_in_table(robot.world(), workcell)};
}

TrajectoryResult to_trajectory_result(const std::string& robot, const controller::GripperResult& result) {
  return {robot, result.id, result.outcome, result.message};
}

const char* outcome_name(TrajectoryOutcome outcome) {
  switch (outcome) {
    case TrajectoryOutcome::kAccepted: return "accepted";
    case TrajectoryOutcome::kRejected: return "rejected";
    case TrajectoryOutcome::kSucceeded: return "succeeded";
    case TrajectoryOutcome::kAborted: return "aborted";
  }
  return "unknown";
}

void report(dds::Writer<TrajectoryResult>& results, const char* what, const TrajectoryResult& result) {
  spdlog::info("{} {} [{}] {}", what, result.id, outcome_name(result.outcome), result.message);
  results.write(result);
}

int run(const ServiceOptions& options) {
  using namespace std::chrono;
  std::optional<SceneDescription> scene;
  if (!options.scene.empty()) scene = read_scene_description(options.scene);
  const Workcell workcell = read_workcell(options.workcell, scene ? &*scene : nullptr);
  controller::SimulationOptions simulation_options;
  simulation_options.robot = options.robot;
  std::optional<controller::SimulationState> saved;
  if (!options.state_file.empty()) saved = controller::read_simulation_state(options.state_file);
  if (saved && !saved->robot.empty() && saved->robot != options.robot) {
    throw InvalidInputError(fmt::format("{}: the state of robot '{}', not '{}'", options.state_file, saved->robot, options.robot));
  }
  const auto simulation = [&] {
    try {
      if (saved) {
        return controller::restore_simulation(planner::RobotModel::panda(), controller::simulated_world_of(workcell), *saved,
                                              simulation_options);
      }
      return SimulatedPanda(planner::RobotModel::panda(), controller::initial_positions_of(workcell),
                            controller::simulated_world_of(workcell), simulation_options);
    } catch (const InvalidInputError& error) {
      throw InvalidInputError(fmt::format("{}: {}", saved ? options.state_file : options.workcell, error.what()));
    }
  };
  SimulatedPanda robot = simulation();
  if (saved) {
    spdlog::info("{}: carrying on from the saved state{}", options.state_file,
                 saved->held ? fmt::format(", holding '{}'", *saved->held) : std::string());
  }
  // Saved when anything ends and periodically while something moves; a state that cannot be
  // saved is logged, never a reason to stop the arm.
  std::uint64_t saved_at_tick = 0;
  std::uint64_t frame = saved ? saved->world_frame : 0;  // of the world's pose stream
  const auto save_state = [&] {
    if (options.state_file.empty()) return;
    saved_at_tick = robot.ticks();
    try {
      auto state = controller::simulation_state_of(robot, options.robot);
      state.world_frame = frame;
      controller::write_simulation_state(options.state_file, state);
    } catch (const Error& error) {
      spdlog::error("{}", error.what());
    }
  };
  save_state();

  const auto domain =
      options.domain_id >= 0 ? static_cast<dds_domainid_t>(options.domain_id) : dds::domain_id_from_environment(0);
  dds::Participant participant(domain);
  dds::Reader<TrajectoryCommand> trajectory_commands(participant, dds::topics::kTrajectoryCommands);
  dds::Reader<GripperCommand> gripper_commands(participant, dds::topics::kGripperCommands);
  dds::Writer<TrajectoryResult> results(participant, dds::topics::kTrajectoryResults);
  dds::Writer<JointState> joint_states(participant, dds::topics::kJointStates);
  dds::Writer<FramePoses> element_poses(participant, dds::topics::kLiveElementPoses);
  const ShutdownSignal shutdown;
  fmt::print("showme-controller: simulating '{}' with {} objects on domain {}\n", options.robot, workcell.objects.size(), domain);
  std::fflush(stdout);

  // Whose commands run: a command whose writer's liveliness lapses mid-motion (its executive was
  // killed or cut off) is not finished unwatched — the arm holds where it is.
  struct Source {
    std::uint64_t id{0};
    dds_instance_handle_t writer{0};
  };
  std::optional<Source> trajectory_source;
  std::optional<Source> gripper_source;
  const auto take_commands = [&] {
    for (const auto& [command, writer] : trajectory_commands.take_with_writers()) {
      if (command.robot != options.robot) {
        spdlog::debug("ignored trajectory {} for robot '{}'", command.id, command.robot);
        continue;
      }
      if (command.trajectory.points.size() > kMaxTrajectoryPoints) {
        report(results, "trajectory",
               {options.robot, command.id, TrajectoryOutcome::kRejected,
                fmt::format("trajectory {} has {} points, more than the {} (5 min at 1 kHz) the controller takes", command.id,
                            command.trajectory.points.size(), kMaxTrajectoryPoints)});
        continue;
      }
      const TrajectoryResult result = robot.execute(command);
      if (result.outcome == TrajectoryOutcome::kAccepted) trajectory_source = Source{command.id, writer};
      report(results, "trajectory", result);
    }
    for (const auto& [command, writer] : gripper_commands.take_with_writers()) {
      if (command.robot != options.robot) {
        spdlog::debug("ignored gripper command {} for robot '{}'", command.id, command.robot);
        continue;
      }
      const controller::GripperResult result = robot.move_gripper(command);
      if (result.outcome == TrajectoryOutcome::kAccepted) gripper_source = Source{command.id, writer};
      report(results, "gripper command", to_trajectory_result(options.robot, result));
    }
  };
  const auto source_lost = [](const std::optional<Source>& source, const auto& change) {
    return source && (change.alive_writers == 0 || std::find(change.lost.begin(), change.lost.end(), source->writer) != change.lost.end());
  };
  const auto hold_if_source_lost = [&] {
    const auto trajectory_change = trajectory_commands.take_liveliness_change();
    const auto gripper_change = gripper_commands.take_liveliness_change();
    const auto progress = robot.progress();
    const bool trajectory_running = progress && trajectory_source && progress->id == trajectory_source->id;
    const bool gripper_running = robot.gripper_moving() && gripper_source;
    if ((trajectory_running && source_lost(trajectory_source, trajectory_change)) ||
        (gripper_running && source_lost(gripper_source, gripper_change))) {
      spdlog::warn("the writer of the running command was lost: holding the arm where it is");
      robot.stop("its source was lost (the commanding process died or was cut off): the arm holds where it is");
    }
  };
  const auto report_finished = [&] {
    const auto trajectories = robot.take_results();
    const auto gripper = robot.take_gripper_results();
    // The world a result reports is the one a restart carries on from.
    if (!trajectories.empty() || !gripper.empty()) {
      save_state();
    } else if ((robot.executing() || robot.gripper_moving()) && robot.ticks() >= saved_at_tick + kStateFilePeriodTicks) {
      save_state();
    }
    for (const auto& result : trajectories) report(results, "trajectory", result);
    for (const auto& result : gripper) report(results, "gripper command", to_trajectory_result(options.robot, result));
  };

  controller::PublishRate state_rate(options.state_rate_hz, controller::kControlPeriod);
  controller::PublishRate pose_rate(options.pose_rate_hz, controller::kControlPeriod);
  const auto publish = [&] {
    if (state_rate.due(robot.ticks())) joint_states.write(robot.joint_state());
    if (pose_rate.due(robot.ticks())) element_poses.write(world_poses(robot, workcell, options.world_name, frame++));
  };

  const auto period = duration_cast<steady_clock::duration>(duration<double>(controller::kControlPeriod));
  controller::TickClock clock(steady_clock::now(), period);
  auto next_overrun_log = steady_clock::now() + seconds(1);
  std::uint64_t logged_overruns = 0;
  std::uint64_t logged_late_ticks = 0;
  publish();
  while (!shutdown.requested()) {
    take_commands();
    hold_if_source_lost();
    const auto now = steady_clock::now();
    if (const std::uint64_t due = clock.take_due(now); due > 0) {
      robot.step(due);
      report_finished();
      publish();
    }
    if (now >= next_overrun_log) {
      if (clock.overruns() > logged_overruns) {
        spdlog::debug("{} late wake-ups in the last second, {} ticks stepped late", clock.overruns() - logged_overruns,
                      clock.late_ticks() - logged_late_ticks);
      }
      logged_overruns = clock.overruns();
      logged_late_ticks = clock.late_ticks();
      next_overrun_log = now + seconds(1);
    }
    std::this_thread::sleep_until(clock.next_due());
  }

  // Whatever still runs ends as aborted, so a waiting executive is not left without a result; the
  // pose stream ends as perception's does, with an empty end_of_stream sample.
  robot.stop("the controller was stopped");
  report_finished();
  FramePoses end{options.world_name, frame, robot.time_s(), true, {}};
  element_poses.write(end);
  if (!results.wait_for_acknowledgments(seconds(2))) {
    spdlog::warn("not every reader of {} acknowledged the last results within 2 s", dds::topics::kTrajectoryResults.name);
  }
  fmt::print("showme-controller: stopped by a signal after {:.3f} s simulated ({} late wake-ups, {} ticks stepped late)\n",
             robot.time_s(), clock.overruns(), clock.late_ticks());
  return EXIT_SUCCESS;
}

}  // namespace
}  // namespace showme

int main(int argc, char** argv) {
  CLI::App app{"showme-controller: a simulated Panda and Franka Hand at 1 kHz over DDS, with the objects of its workcell"};
  showme::ServiceOptions options;
  app.add_option("--workcell", options.workcell, "Workcell YAML: the robot's base, the table, the objects and their poses")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--scene", options.scene, "Scene YAML giving the sizes of objects the workcell leaves without one")
      ->check(CLI::ExistingFile);
  app.add_option("--robot", options.robot, "Robot name: the key of the commands it takes and of its states")
      ->capture_default_str();
  app.add_option("--world-name", options.world_name, "Name of the object pose stream (its 'demonstration' key)")
      ->capture_default_str();
  app.add_option("--pose-rate", options.pose_rate_hz, "Object poses published per second")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  app.add_option("--state-rate", options.state_rate_hz, "Joint states published per second")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  app.add_option("--state-file", options.state_file,
                 "JSON file keeping the arm's, the fingers' and the objects' state: a restart carries on from it");
  app.add_option("--domain", options.domain_id, "DDS domain id (default: SHOWME_DOMAIN_ID or 0)")->check(CLI::Range(0, 232));
  bool verbose = false;
  showme::add_program_options(app, "showme-controller", verbose);
  CLI11_PARSE(app, argc, argv);
  return showme::run_program("showme-controller", verbose, [&options] { return showme::run(options); });
}
