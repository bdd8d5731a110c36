// showme-executive: the executive service. Takes a demonstration's task plan (latched on
// showme/v2/task_plans, or a task.xml), ticks its Behavior Tree against the planner service and the
// controller over DDS, publishes every node's status, and exits 0 when every node succeeded.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "dds_clients.hpp"
#include "showme/bt/activity_tree.hpp"
#include "showme/bt/behavior_tree_xml.hpp"
#include "showme/core/error.hpp"
#include "showme/core/program_command_line.hpp"
#include "showme/core/program_main.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/shutdown_signal.hpp"
#include "showme/core/text_file.hpp"
#include "showme/core/workcell.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/executive/execution_report_json.hpp"
#include "showme/executive/placement_check.hpp"
#include "showme/executive/task_executor.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme {
namespace {

struct ServiceOptions {
  std::string workcell;
  std::string scene;
  std::string demonstration;
  std::string plan;
  double plan_timeout_s{60.0};
  std::string world{"replica"};
  std::string robot{"panda"};
  std::string planner_service{"planner"};
  double planning_time_s{5.0};
  double recovery_timeout_s{30.0};
  std::string state_dir;
  std::string report;
  int domain_id{-1};
};

TaskPlan plan_from_file(const std::string& path, const std::string& demonstration) {
  TaskPlan plan;
  plan.demonstration = demonstration;
  plan.behavior_tree_xml = read_text_file(path, "task plan");
  plan.activities = bt::activities_of(bt::load_behavior_tree(plan.behavior_tree_xml, path));
  return plan;
}

// The latched plan of `demonstration`, however late this service joined.
TaskPlan plan_from_topic(const dds::Participant& participant, const std::string& demonstration, double timeout_s,
                         const ShutdownSignal& shutdown) {
  dds::Reader<TaskPlan> plans(participant, dds::topics::kTaskPlans, dds::QosProfile::kLatched);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!shutdown.requested() && std::chrono::steady_clock::now() < deadline) {
    for (auto& plan : plans.take()) {
      if (plan.demonstration == demonstration) return plan;
    }
    (void)plans.wait_for_data(std::chrono::milliseconds(100));
  }
  if (shutdown.requested()) throw Error("stopped by a signal before the task plan arrived");
  throw TimeoutError(fmt::format("no task plan of '{}' on {} within {} s", demonstration, dds::topics::kTaskPlans, timeout_s));
}

int run(const ServiceOptions& options) {
  std::optional<SceneDescription> scene;
  if (!options.scene.empty()) scene = read_scene_description(options.scene);
  const Workcell cell = read_workcell(options.workcell, scene ? &*scene : nullptr);
  const auto domain =
      options.domain_id >= 0 ? static_cast<dds_domainid_t>(options.domain_id) : dds::domain_id_from_environment(0);
  dds::Participant participant(domain);
  executive::DdsPlannerClient planner(participant, options.planner_service);
  executive::DdsRobotClient robot(participant, options.robot);
  executive::DdsWorldObserver world(participant, options.world);
  dds::Writer<NodeStatus> statuses(participant, dds::topics::kNodeStatuses, dds::QosProfile::kLatched);
  const ShutdownSignal shutdown;
  fmt::print("showme-executive: waiting for the task plan of '{}' on domain {}\n", options.demonstration, domain);
  std::fflush(stdout);

  const TaskPlan plan = options.plan.empty()
                            ? plan_from_topic(participant, options.demonstration, options.plan_timeout_s, shutdown)
                            : plan_from_file(options.plan, options.demonstration);
  fmt::print("showme-executive: running the plan of '{}' ({} activities) with '{}' in '{}'\n", plan.demonstration,
             plan.activities.size(), options.robot, options.world);
  std::fflush(stdout);

  executive::ExecutiveOptions executive_options;
  executive_options.robot = options.robot;
  executive_options.planning_time_limit_s = options.planning_time_s;
  executive_options.recovery_timeout = std::chrono::milliseconds(static_cast<std::int64_t>(options.recovery_timeout_s * 1000.0));
  if (!options.state_dir.empty()) {
    std::filesystem::create_directories(options.state_dir);
    executive_options.progress_file = std::filesystem::path(options.state_dir) / (file_name_of(plan.demonstration) + ".progress.json");
  }
  executive::TaskExecutor executor(planner::RobotModel::panda(), cell, planner, robot, world, executive_options);
  const executive::ExecutionReport report = executor.run(plan, [&](const NodeStatus& status) { statuses.write(status); });
  const auto placements = executive::check_placements(plan, report.final_object_poses);
  if (!options.report.empty()) {
    auto record = executive::to_json(plan, report, placements);
    record["workcell"] = options.workcell;
    record["cell"] = executive::to_json(cell);  // so `showme report --replica` can draw it
    write_text_file(options.report, record.dump(2) + "\n", "execution report");
  }
  if (!statuses.wait_for_acknowledgments(std::chrono::seconds(2))) {
    spdlog::warn("not every reader acknowledged the node statuses (they stay latched while this service runs)");
  }
  fmt::print("{}", executive::placement_summary(placements));
  if (!report.succeeded) {
    fmt::print(stderr, "showme-executive: {}\n", report.failure);
    return EXIT_FAILURE;
  }
  fmt::print("showme-executive: '{}' done: {} nodes succeeded in {:.1f} s\n", plan.demonstration, report.nodes.size(),
             report.duration_s);
  return EXIT_SUCCESS;
}

}  // namespace
}  // namespace showme

int main(int argc, char** argv) {
  CLI::App app{"showme-executive: a task plan's Behavior Tree ticked against the planner and the controller over DDS"};
  showme::ServiceOptions options;
  app.add_option("--workcell", options.workcell, "Workcell YAML: the robot's base, the table, the objects' sizes")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--scene", options.scene, "Scene YAML whose sizes the workcell's objects default to")->check(CLI::ExistingFile);
  app.add_option("--demonstration", options.demonstration, "The demonstration whose plan to run (the task_plans key)")->required();
  app.add_option("--plan", options.plan, "Run this task.xml instead of waiting for the plan on DDS")->check(CLI::ExistingFile);
  app.add_option("--plan-timeout", options.plan_timeout_s, "Seconds to wait for the plan")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--world-name", options.world, "Key of the element_poses stream that shows the robot's objects")->capture_default_str();
  app.add_option("--robot", options.robot, "The controller's robot key")->capture_default_str();
  app.add_option("--planner-service", options.planner_service, "The planner's service name")->capture_default_str();
  app.add_option("--planning-time", options.planning_time_s, "Planning time limit per node, s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--recovery-timeout", options.recovery_timeout_s,
                 "Seconds a lost planner or controller is waited for before its action fails")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--state-dir", options.state_dir,
                 "Directory keeping what is done of the plan: a restarted executive carries on from it");
  app.add_option("--report", options.report, "Write the execution report (JSON) here");
  app.add_option("--domain", options.domain_id, "DDS domain id (default: SHOWME_DOMAIN_ID or 0)")->check(CLI::Range(0, 232));
  bool verbose = false;
  showme::add_program_options(app, "showme-executive", verbose);
  CLI11_PARSE(app, argc, argv);
  return showme::run_program("showme-executive", verbose, [&options] { return showme::run(options); });
}
