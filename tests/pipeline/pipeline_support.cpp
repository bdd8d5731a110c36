#include "pipeline_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "showme/executive/placement_check.hpp"

namespace showme::testing {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

std::string domain_text(dds_domainid_t domain) { return std::to_string(domain); }

// The time the node called `name` reached success, or -1.
double success_time(const std::vector<NodeStatus>& nodes, const std::string& name) {
  for (const auto& node : nodes) {
    if (node.node_name == name && node.state == NodeState::kSuccess) return node.time_s;
  }
  return -1.0;
}

}  // namespace

ChildProcess& ServiceSet::start(const std::vector<std::string>& prefix, const std::string& binary,
                                const std::vector<std::string>& arguments) {
  if (prefix.empty()) return children_.emplace_back(binary, arguments);
  std::vector<std::string> all(prefix.begin() + 1, prefix.end());
  all.push_back(binary);
  all.insert(all.end(), arguments.begin(), arguments.end());
  return children_.emplace_back(prefix.front(), all);
}

bool wait_for_line_starting(ChildProcess& child, std::string_view prefix, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const auto remaining =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (remaining.count() <= 0) return false;
    const auto line = child.read_line(remaining);
    if (!line) return false;
    if (line->starts_with(prefix)) return true;
  }
}

ServiceCommand planner_command(dds_domainid_t domain, std::vector<std::string> extra) {
  extra.insert(extra.end(), {"--domain", domain_text(domain)});
  return {SHOWME_PLANNER_BINARY, std::move(extra), "showme-planner: serving 'planner'"};
}

ServiceCommand controller_command(dds_domainid_t domain, const std::string& workcell) {
  return {SHOWME_CONTROLLER_BINARY,
          {"--workcell", (kExamples / "workcells" / (workcell + ".yaml")).string(), "--scene",
           (kExamples / "scene.yaml").string(), "--world-name", kWorld, "--domain", domain_text(domain)},
          "showme-controller: simulating 'panda'"};
}

ServiceCommand analysis_command(dds_domainid_t domain, const std::filesystem::path& state_dir) {
  // --scene-for, not --scene: the controller's world stream on the same topic is not analysed.
  return {SHOWME_ANALYSIS_BINARY,
          {"--scene-for", std::string(kDemonstration) + "=" + (kExamples / "scene.yaml").string(), "--state-dir",
           state_dir.string(), "--domain", domain_text(domain)},
          "showme-analysis: analysing"};
}

ServiceCommand executive_command(dds_domainid_t domain, const std::string& workcell,
                                 const std::filesystem::path& report, const std::filesystem::path& plan) {
  std::vector<std::string> arguments{"--workcell", (kExamples / "workcells" / (workcell + ".yaml")).string(), "--scene",
                                     (kExamples / "scene.yaml").string(), "--demonstration", kDemonstration,
                                     "--world-name", kWorld, "--report", report.string(),
                                     // Perception and the whole analysis come first: a bound, not a speed.
                                     "--plan-timeout", std::to_string(kDeadline.count()), "--domain",
                                     domain_text(domain)};
  if (!plan.empty()) arguments.insert(arguments.end(), {"--plan", plan.string()});
  return {SHOWME_EXECUTIVE_BINARY, std::move(arguments), "showme-executive: waiting for the task plan"};
}

ServiceCommand perception_command(dds_domainid_t domain, int subscribers) {
  return {SHOWME_PERCEPTION_BINARY,
          {"--video", (kExamples / "video.mp4").string(), "--calib", (kExamples / "video_calibration.yaml").string(),
           "--markers", (kExamples / "video_markers.yaml").string(), "--demonstration", kDemonstration,
           "--wait-for-subscribers", std::to_string(subscribers), "--subscriber-timeout", "120", "--domain",
           domain_text(domain)},
          "showme-perception: '"};
}

ChildProcess& start_ready(ServiceSet& services, const ServiceCommand& command, const std::vector<std::string>& prefix) {
  auto& child = services.start(prefix, command.binary, command.arguments);
  EXPECT_TRUE(wait_for_line_starting(child, command.ready, std::chrono::seconds(60)))
      << std::filesystem::path(command.binary).filename().string() << " did not say it was ready";
  return child;
}

void expect_replica_succeeded(const PipelineObservation& observation, const std::string& label) {
  SCOPED_TRACE(label);
  ASSERT_TRUE(observation.plan.has_value()) << "no task plan of " << kDemonstration << " on the task_plans topic";
  ASSERT_EQ(observation.plan->activities.size(), 2U);

  const auto nodes = last_status_per_node(observation);
  EXPECT_EQ(nodes.size(), 1U + 2U + 8U) << "the root, two activities, eight actions";
  for (const auto& node : nodes) {
    EXPECT_EQ(node.state, NodeState::kSuccess) << node.node_id << " " << node.node_name << ": " << node.reason;
  }
  EXPECT_GE(success_time(nodes, "release(cup_1)"), 0.0);
  EXPECT_LT(success_time(nodes, "release(cup_1)"), success_time(nodes, "move_to(cup_2)")) << "cup 1 before cup 2";
  EXPECT_GT(observation.scene_graphs, 0U) << "the analysis published no scene graph";

  ASSERT_TRUE(observation.world.has_value()) << "no frame of the world stream";
  const auto placements = executive::check_placements(*observation.plan, observation.world->elements);
  ASSERT_EQ(placements.size(), 2U);
  for (const auto& placement : placements) {
    SCOPED_TRACE(placement.object);
    EXPECT_EQ(placement.target, "tray");
    EXPECT_LT(placement.position_error_m, 0.01);
    EXPECT_LT(placement.yaw_error_rad, 5.0 * kDegree);
    std::cout << label << ": " << placement.object << " on " << placement.target << " "
              << placement.position_error_m * 1000 << " mm and " << placement.yaw_error_rad / kDegree
              << " deg of yaw from the plan's relative pose (world frame " << observation.world->frame << ")\n";
  }
}

void expect_report_succeeded(const std::filesystem::path& report) {
  std::ifstream in(report);
  ASSERT_TRUE(in) << "no report at " << report;
  const auto json = nlohmann::json::parse(in);
  EXPECT_TRUE(json.at("succeeded").get<bool>()) << json.at("failure");
  ASSERT_EQ(json.at("nodes").size(), 11U);
  for (const auto& node : json.at("nodes")) EXPECT_EQ(node.at("state"), "success") << node.dump();
}

void print_wall_time(const std::string& label, std::chrono::steady_clock::time_point start) {
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  std::cout << label << ": " << elapsed.count() << " s of wall time\n";
}

}  // namespace showme::testing
