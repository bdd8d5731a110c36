// The pipeline with every service a process of its own on a private domain over loopback: the
// bundled video perceived, analysed, planned and executed by the simulated Panda, judged from the
// test's own DDS participant (node statuses, the latched plan, scene graphs, the world's element
// poses) and the executive's report. Then failures that must end, never hang: the planner stopped,
// a planner whose limits the controller refuses, and the analysis service killed and restarted.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>

#include "command_runner.hpp"
#include "pipeline_observer.hpp"
#include "pipeline_support.hpp"
#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"

namespace showme::testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// Domains 170-176, one per test (CTest runs them in parallel), clear of the other suites'
// (60-99 planner, 120-141 DDS, 150-163 analysis, perception and controller).
constexpr dds_domainid_t kReplicaDomain = 170;  // + the workcell's index
constexpr dds_domainid_t kPlannerStoppedDomain = 174;
constexpr dds_domainid_t kRefusedDomain = 175;
constexpr dds_domainid_t kAnalysisRestartedDomain = 176;

class PipelineTest : public ::testing::Test {
 protected:
  void SetUp() override { use_loopback_dds_configuration(); }
  void TearDown() override {
    services_.clear();
    EXPECT_TRUE(child_processes_of_this_process().empty()) << "a process started by the test is still running";
  }

  // Waits for `child` to exit while the observer takes what arrives; its status, or nothing.
  static std::optional<int> exit_status_observed(ChildProcess& child, PipelineObserver& observer) {
    std::optional<int> status;
    (void)observer.pump_until([&] { return (status = child.wait_for_exit(0ms)).has_value(); }, kDeadline);
    observer.pump();
    return status;
  }

  ServiceSet services_;
};

// The bundled demonstration's plan as `showme analyze` writes it, for the executive's --plan.
std::filesystem::path write_task_xml(const std::filesystem::path& dir) {
  const auto poses = read_pose_stream(kExamples / "poses.csv");
  const auto scene = read_scene_description(kExamples / "scene.yaml");
  const auto plan =
      analysis::analyze_demonstration(poses, kDemonstration, scene, analysis::AnalysisParameters{}).task_plan;
  const auto path = dir / "task.xml";
  std::ofstream(path) << plan.behavior_tree_xml;
  return path;
}

// The failed node's last status: the first action (move_to(cup_1), node 2) failed with `reason` in
// its reason, its Sequences with it, and nothing after it succeeded.
void expect_first_action_failed(const PipelineObservation& observation, const std::string& reason) {
  const auto nodes = last_status_per_node(observation);
  ASSERT_GE(nodes.size(), 3U) << "node statuses received: " << observation.statuses.size();
  EXPECT_EQ(nodes[2].node_name, "move_to(cup_1)");
  EXPECT_EQ(nodes[2].state, NodeState::kFailure);
  EXPECT_NE(nodes[2].reason.find(reason), std::string::npos) << nodes[2].reason;
  EXPECT_EQ(nodes[0].state, NodeState::kFailure) << "the root";
  EXPECT_EQ(nodes[1].state, NodeState::kFailure) << "the first activity";
  for (std::size_t i = 3; i < nodes.size(); ++i) EXPECT_NE(nodes[i].state, NodeState::kSuccess) << nodes[i].node_name;
}

// Runs the executive on `plan` to its end: exit status 1, "showme-executive: move_to(cup_1): <reason>..."
// on its stderr, and the same failure in the node statuses the observer received.
void expect_executive_fails_first_action(dds_domainid_t domain, const std::filesystem::path& dir,
                                         const std::filesystem::path& plan, PipelineObserver& observer,
                                         const std::string& reason) {
  auto command = executive_command(domain, "tray_moved", dir / "report.json", plan);
  // A planner that is gone is waited for (test_pipeline_faults.cpp); here, briefly.
  command.arguments.insert(command.arguments.end(), {"--recovery-timeout", "2"});
  const auto result = run_command(command.binary, command.arguments, kDeadline);
  EXPECT_EQ(result.exit_status, 1) << result.standard_error;
  EXPECT_NE(result.standard_error.find("showme-executive: move_to(cup_1): " + reason), std::string::npos)
      << result.standard_error;
  observer.pump();
  expect_first_action_failed(observer.observation(), reason);
}

class PipelineReplica : public PipelineTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(PipelineReplica, VideoToPlacedCupsWithEveryServiceAProcess) {
  const auto start = Clock::now();
  const std::string workcell = GetParam();
  const auto domain = static_cast<dds_domainid_t>(kReplicaDomain + (workcell == "tray_moved"     ? 0
                                                                    : workcell == "cups_swapped" ? 1
                                                                                                 : 2));
  const TemporaryDirectory dir("showme_pipeline_" + workcell);
  PipelineObserver observer(domain, kDemonstration, kWorld);

  start_ready(services_, planner_command(domain));
  start_ready(services_, controller_command(domain, workcell));
  start_ready(services_, analysis_command(domain, dir.path() / "state"));
  auto& executive = start_ready(services_, executive_command(domain, workcell, dir.path() / "report.json"));
  // The demonstration's readers: the analysis, the executive's world observer, this test's.
  const auto perceive = perception_command(domain, 3);
  auto& perception = services_.start({}, perceive.binary, perceive.arguments);

  const auto status = exit_status_observed(executive, observer);
  ASSERT_TRUE(status.has_value()) << "the executive did not finish within " << kDeadline.count() << " s";
  EXPECT_EQ(*status, 0);
  EXPECT_EQ(perception.wait_for_exit(60s), std::optional<int>(0)) << "perception";
  ASSERT_TRUE(observer.settle_world(3, 60s)) << "the world stream stopped";

  expect_replica_succeeded(observer.observation(), workcell);
  expect_report_succeeded(dir.path() / "report.json");
  print_wall_time("pipeline on " + workcell, start);
}

INSTANTIATE_TEST_SUITE_P(ThreeArrangements, PipelineReplica,
                         ::testing::Values("tray_moved", "cups_swapped", "cups_beyond_tray"));

TEST_F(PipelineTest, PlannerStoppedFailsTheFirstActionAndTheExecutiveExits) {
  const auto start = Clock::now();
  const auto domain = kPlannerStoppedDomain;
  const TemporaryDirectory dir("showme_pipeline_planner_stopped");
  const auto plan = write_task_xml(dir.path());
  PipelineObserver observer(domain, kDemonstration, kWorld);
  start_ready(services_, controller_command(domain, "tray_moved"));
  // A planner that was there and was stopped: its endpoints go with it.
  auto& planner = start_ready(services_, planner_command(domain));
  ASSERT_EQ(::kill(planner.pid(), SIGTERM), 0);
  ASSERT_EQ(planner.wait_for_exit(30s), std::optional<int>(0));

  expect_executive_fails_first_action(domain, dir.path(), plan, observer, "planner not available: ");
  print_wall_time("planner stopped", start);
}

// The project's Panda with every velocity and acceleration limit doubled: the planner times its
// trajectories at those limits, which the controller (checking the real ones) refuses. Doubling the
// velocities alone is not enough: at MoveIt's 25 % accelerations the cups-on-tray motions never
// reach the velocity limits, and the whole plan succeeds.
struct DoubledLimits {
  std::filesystem::path urdf;
  std::filesystem::path limits;
};

std::string doubled(const std::string& text, const std::regex& number_after) {
  std::string out;
  auto begin = std::sregex_iterator(text.begin(), text.end(), number_after);
  std::size_t last = 0;
  int count = 0;
  for (auto match = begin; match != std::sregex_iterator(); ++match, ++count) {
    const auto& value = (*match)[2];
    out += text.substr(last, static_cast<std::size_t>(value.first - text.begin()) - last);
    std::ostringstream number;
    number.precision(17);
    number << 2.0 * std::stod(value.str());
    out += number.str();
    last = static_cast<std::size_t>(value.second - text.begin());
  }
  EXPECT_GE(count, 7) << "limits doubled";
  return out + text.substr(last);
}

DoubledLimits write_doubled_limits(const std::filesystem::path& dir) {
  const auto read = [](const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  const auto source = std::filesystem::path(SHOWME_SOURCE_DIR) / "planner" / "urdf";
  DoubledLimits files{dir / "panda_fast.urdf", dir / "panda_fast_limits.yaml"};
  // The copy lives elsewhere: its meshes are named by their absolute paths.
  std::string urdf = read(source / "panda.urdf");
  const std::string relative = R"(filename="meshes/)";
  const std::string absolute = R"(filename=")" + (source / "meshes").string() + "/";
  for (auto at = urdf.find(relative); at != std::string::npos; at = urdf.find(relative, at + absolute.size()))
    urdf.replace(at, relative.size(), absolute);
  std::ofstream(files.urdf) << doubled(urdf, std::regex(R"((velocity=")([0-9.]+))"));
  std::ofstream(files.limits) << doubled(read(source / "panda_limits.yaml"),
                                         std::regex(R"((max_acceleration: )([0-9.]+))"));
  return files;
}

TEST_F(PipelineTest, ControllerRefusesTrajectoriesOverItsLimitsWithTheValidatorsReason) {
  const auto start = Clock::now();
  const auto domain = kRefusedDomain;
  const TemporaryDirectory dir("showme_pipeline_refused");
  const auto plan = write_task_xml(dir.path());
  const auto fast = write_doubled_limits(dir.path());
  PipelineObserver observer(domain, kDemonstration, kWorld);
  start_ready(services_, controller_command(domain, "tray_moved"));
  start_ready(services_, planner_command(domain, {"--urdf", fast.urdf.string(), "--limits", fast.limits.string()}));

  expect_executive_fails_first_action(domain, dir.path(), plan, observer, "controller refused the trajectory: ");
  // The validator's own words: a velocity or acceleration over the (real) limit, sample and joint named.
  const auto nodes = last_status_per_node(observer.observation());
  ASSERT_GE(nodes.size(), 3U);
  const std::regex validator(R"(controller refused the trajectory: sample \d+ \(t = [0-9.]+ s\), panda_joint\d: )"
                             R"((velocity [0-9.]+ rad/s|acceleration [0-9.]+ rad/s\^2) over the limit [0-9.]+ rad/s)");
  EXPECT_TRUE(std::regex_search(nodes[2].reason, validator)) << nodes[2].reason;
  std::cout << "refused: " << nodes[2].reason << "\n";
  print_wall_time("controller refused", start);
}

TEST_F(PipelineTest, AnalysisKilledAndRestartedStillDeliversThePlanTheExecutiveRuns) {
  const auto start = Clock::now();
  const auto domain = kAnalysisRestartedDomain;
  const TemporaryDirectory dir("showme_pipeline_analysis_restarted");
  const auto state = dir.path() / "state";
  std::optional<TaskPlan> before;
  {
    PipelineObserver observer(domain, kDemonstration, kWorld);
    auto& analysis = start_ready(services_, analysis_command(domain, state));
    // The demonstration's readers: the analysis and this test's.
    const auto perceive = perception_command(domain, 2);
    auto& perception = services_.start({}, perceive.binary, perceive.arguments);
    ASSERT_TRUE(wait_for_line_starting(analysis, "showme-analysis: 'cups_on_tray': ", kDeadline))
        << "no analysis at the end";
    ASSERT_TRUE(observer.pump_until([&] { return observer.observation().plan.has_value(); }, kDeadline)) << "no plan";
    before = observer.observation().plan;
    EXPECT_EQ(perception.wait_for_exit(60s), std::optional<int>(0)) << "perception";
    // Killed, not asked: nothing of its own runs on the way out, the latched plan dies with it.
    ASSERT_EQ(::kill(analysis.pid(), SIGKILL), 0);
    ASSERT_TRUE(analysis.wait_for_exit(30s).has_value());
  }
  services_.clear();

  start_ready(services_, analysis_command(domain, state));
  PipelineObserver late(domain, kDemonstration, kWorld);
  ASSERT_TRUE(late.pump_until([&] { return late.observation().plan.has_value(); }, kDeadline))
      << "no plan after the restart";
  EXPECT_EQ(*late.observation().plan, *before);

  // And the executive, joining after the restart, runs it from the topic.
  start_ready(services_, planner_command(domain));
  start_ready(services_, controller_command(domain, "tray_moved"));
  auto& executive = start_ready(services_, executive_command(domain, "tray_moved", dir.path() / "report.json"));
  const auto status = exit_status_observed(executive, late);
  ASSERT_TRUE(status.has_value()) << "the executive did not finish";
  EXPECT_EQ(*status, 0);
  // Where the cups end is the replica tests' to judge; here: every node of the restarted plan ran.
  for (const auto& node : last_status_per_node(late.observation())) {
    EXPECT_EQ(node.state, NodeState::kSuccess) << node.node_name << ": " << node.reason;
  }
  EXPECT_EQ(last_status_per_node(late.observation()).size(), 11U);
  print_wall_time("analysis restarted", start);
}

}  // namespace
}  // namespace showme::testing
