// Each service killed with SIGKILL in turn during a replica of the bundled demonstration, every
// service a process of its own on loopback: the others report the loss and carry on when it is
// started again with its own command line (and its own state directory or file), and the replica
// still ends with both cups on the tray. Nothing of what any service had produced is lost.
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "command_runner.hpp"
#include "pipeline_observer.hpp"
#include "pipeline_support.hpp"

namespace showme::testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// Domains 180-184, one per test, clear of the other pipeline tests' 170-177.
constexpr dds_domainid_t kPerceptionKilledDomain = 180;
constexpr dds_domainid_t kAnalysisKilledDomain = 181;
constexpr dds_domainid_t kPlannerKilledDomain = 182;
constexpr dds_domainid_t kControllerKilledDomain = 183;
constexpr dds_domainid_t kExecutiveKilledDomain = 184;

// Every service's log (stderr) goes to the stdout the test reads, so that what it reported can be
// waited for; `exec` keeps the service's own pid for the kill.
const std::vector<std::string> kWithLog{"/bin/sh", "-c", "exec \"$0\" \"$@\" 2>&1"};

// How long a killed service stays dead: long enough that its peers see it gone (their leases:
// 1 s for command writers, Cyclone's 10 s participant lease for the others).
constexpr auto kDeadFor = 2s;

// Reads the child's lines until one contains `text`; false on timeout or end of output.
bool wait_for_line_containing(ChildProcess& child, const std::string& text, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    const auto remaining = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (remaining.count() <= 0) return false;
    const auto line = child.read_line(remaining);
    if (!line) return false;
    if (line->find(text) != std::string::npos) return true;
  }
}

// Whether any line the child printed so far (read to its end once it exited) contains `text`.
bool printed(ChildProcess& child, const std::string& text) {
  while (child.read_line(100ms)) {}
  return std::any_of(child.lines().begin(), child.lines().end(),
                     [&](const std::string& line) { return line.find(text) != std::string::npos; });
}

void kill_and_reap(ChildProcess& child) {
  ASSERT_EQ(::kill(child.pid(), SIGKILL), 0);
  ASSERT_TRUE(child.wait_for_exit(30s).has_value());
}

// The replica's five services with their state in one directory, each restartable as it was.
class FaultTest : public ::testing::Test {
 protected:
  void SetUp() override { use_loopback_dds_configuration(); }
  void TearDown() override {
    services_.clear();
    EXPECT_TRUE(child_processes_of_this_process().empty()) << "a process started by the test is still running";
  }

  void start_all(dds_domainid_t domain, const std::filesystem::path& dir,
                 const std::vector<std::string>& perception_options = {}) {
    domain_ = domain;
    dir_ = dir;
    planner_ = &start(planner());
    controller_ = &start(controller());
    analysis_ = &start(analysis());
    executive_ = &start(executive());
    auto arguments = perception().arguments;
    arguments.insert(arguments.end(), perception_options.begin(), perception_options.end());
    perception_ = &services_.start(kWithLog, perception().binary, arguments);
  }

  ServiceCommand planner() const { return planner_command(domain_); }
  ServiceCommand controller() const {
    auto command = controller_command(domain_, "tray_moved");
    command.arguments.insert(command.arguments.end(), {"--state-file", (dir_ / "controller_state.json").string()});
    return command;
  }
  ServiceCommand analysis() const { return analysis_command(domain_, dir_ / "analysis_state"); }
  ServiceCommand executive() const {
    auto command = executive_command(domain_, "tray_moved", dir_ / "report.json");
    command.arguments.insert(command.arguments.end(), {"--state-dir", (dir_ / "executive_state").string()});
    return command;
  }
  // The demonstration's readers: the analysis, the executive's world observer, the test's observer.
  ServiceCommand perception() const { return perception_command(domain_, 3); }

  ChildProcess& start(const ServiceCommand& command) { return start_ready(services_, command, kWithLog); }

  // Waits for the executive (the last one started) to exit 0 while `observer` takes what arrives,
  // then judges the replica as the pipeline tests do.
  void expect_replica_completes(PipelineObserver& observer, const std::string& label) {
    std::optional<int> status;
    ASSERT_TRUE(observer.pump_until([&] { return (status = executive_->wait_for_exit(0ms)).has_value(); }, kDeadline))
        << "the executive did not finish";
    EXPECT_EQ(*status, 0);
    ASSERT_TRUE(observer.settle_world(3, 60s)) << "the world stream stopped";
    expect_replica_succeeded(observer.observation(), label);
    expect_report_succeeded(dir_ / "report.json");
  }

  // The controller has taken its `count`th trajectory and is running it: the first is
  // move_to(cup_1)'s, the third move_to(tray)'s with cup 1 in the hand.
  void wait_until_the_arm_moves(int count = 1) {
    for (int i = 1; i <= count; ++i) {
      ASSERT_TRUE(wait_for_line_containing(*controller_, "[accepted] accepted:", kDeadline))
          << "trajectory " << i << " did not run";
    }
    std::this_thread::sleep_for(500ms);
  }

  ServiceSet services_;
  dds_domainid_t domain_{0};
  std::filesystem::path dir_;
  ChildProcess* planner_{nullptr};
  ChildProcess* controller_{nullptr};
  ChildProcess* analysis_{nullptr};
  ChildProcess* executive_{nullptr};
  ChildProcess* perception_{nullptr};
};

TEST_F(FaultTest, PerceptionKilledMidStreamIsReportedAndItsReplayCarriesTheAnalysisOn) {
  const auto start_time = Clock::now();
  const TemporaryDirectory dir("showme_fault_perception");
  PipelineObserver observer(kPerceptionKilledDomain, kDemonstration, kWorld);
  start_all(kPerceptionKilledDomain, dir.path(), {"--realtime"});  // at 30 Hz, to be killed mid-stream
  ASSERT_TRUE(observer.pump_until([&] { return observer.observation().scene_graphs >= 30; }, kDeadline))
      << "no scene graphs";
  kill_and_reap(*perception_);

  ASSERT_TRUE(wait_for_line_containing(*analysis_, "'cups_on_tray': its publisher was lost after frame", 60s))
      << "the analysis did not report the loss";
  // Started again, perception replays the video from its first frame; the analysis skips what it has.
  perception_ = &services_.start(kWithLog, perception().binary, perception().arguments);
  ASSERT_TRUE(wait_for_line_containing(*analysis_, "'cups_on_tray': its stream resumed at frame", kDeadline));
  ASSERT_TRUE(wait_for_line_containing(*analysis_, "showme-analysis: 'cups_on_tray': 2 activities", kDeadline));
  expect_replica_completes(observer, "perception killed");
  EXPECT_EQ(perception_->wait_for_exit(60s), std::optional<int>(0));
  print_wall_time("perception killed", start_time);
}

TEST_F(FaultTest, AnalysisKilledDuringTheReplicaLeavesItRunningAndRestartsWithThePlan) {
  const auto start_time = Clock::now();
  const TemporaryDirectory dir("showme_fault_analysis");
  PipelineObserver observer(kAnalysisKilledDomain, kDemonstration, kWorld);
  start_all(kAnalysisKilledDomain, dir.path());
  ASSERT_TRUE(observer.pump_until([&] { return observer.observation().plan.has_value(); }, kDeadline)) << "no plan";
  const TaskPlan plan = *observer.observation().plan;
  wait_until_the_arm_moves();
  kill_and_reap(*analysis_);

  // The executive has its plan: the replica goes on without the analysis, which comes back with it.
  std::this_thread::sleep_for(kDeadFor);
  analysis_ = &start(analysis());
  expect_replica_completes(observer, "analysis killed");
  PipelineObserver late(kAnalysisKilledDomain, kDemonstration, kWorld);
  ASSERT_TRUE(late.pump_until([&] { return late.observation().plan.has_value(); }, kDeadline))
      << "no plan after the restart";
  EXPECT_EQ(*late.observation().plan, plan);
  print_wall_time("analysis killed", start_time);
}

TEST_F(FaultTest, PlannerKilledMidTaskIsWaitedForAndTheActionRunsAgain) {
  const auto start_time = Clock::now();
  const TemporaryDirectory dir("showme_fault_planner");
  PipelineObserver observer(kPlannerKilledDomain, kDemonstration, kWorld);
  start_all(kPlannerKilledDomain, dir.path());
  wait_until_the_arm_moves();
  kill_and_reap(*planner_);

  // The next action's request goes unanswered: the executive reports the planner lost and waits.
  ASSERT_TRUE(wait_for_line_containing(*executive_, "running: planner lost: planner not available: ", 120s))
      << "the executive did not report the planner lost";
  planner_ = &start(planner());
  ASSERT_TRUE(wait_for_line_containing(*executive_, "the planner is back: running the action again", 60s));
  expect_replica_completes(observer, "planner killed");
  print_wall_time("planner killed", start_time);
}

TEST_F(FaultTest, ControllerKilledMidMotionIsWaitedForAndCarriesOnFromItsState) {
  const auto start_time = Clock::now();
  const TemporaryDirectory dir("showme_fault_controller");
  PipelineObserver observer(kControllerKilledDomain, kDemonstration, kWorld);
  start_all(kControllerKilledDomain, dir.path());
  wait_until_the_arm_moves(3);
  kill_and_reap(*controller_);

  // Its results writer's lease runs out mid-trajectory: the executive knows within a second or two.
  ASSERT_TRUE(wait_for_line_containing(*executive_, "running: controller lost: controller not available: ", 60s))
      << "the executive did not report the controller lost";
  std::this_thread::sleep_for(kDeadFor);
  controller_ = &start(controller());
  EXPECT_TRUE(printed(*controller_, "controller_state.json: carrying on from the saved state, holding 'cup_1'"));
  ASSERT_TRUE(wait_for_line_containing(*executive_, "the controller is back: running the action again", 60s));
  expect_replica_completes(observer, "controller killed");
  print_wall_time("controller killed", start_time);
}

TEST_F(FaultTest, ExecutiveKilledMidMotionHoldsTheArmAndARestartCarriesOnFromItsProgress) {
  const auto start_time = Clock::now();
  const TemporaryDirectory dir("showme_fault_executive");
  PipelineObserver observer(kExecutiveKilledDomain, kDemonstration, kWorld);
  start_all(kExecutiveKilledDomain, dir.path());
  wait_until_the_arm_moves(3);
  kill_and_reap(*executive_);

  ASSERT_TRUE(wait_for_line_containing(*controller_,
                                       "the writer of the running command was lost: holding the arm where it is", 30s))
      << "the controller did not hold the arm";
  std::this_thread::sleep_for(kDeadFor);
  executive_ = &start(executive());
  expect_replica_completes(observer, "executive killed");
  EXPECT_TRUE(
      printed(*executive_,
              "executive_state/cups_on_tray.progress.json: carrying on after 2 finished actions, holding 'cup_1'"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "executive_state" / "cups_on_tray.progress.json"))
      << "the progress of a finished plan is removed";
  print_wall_time("executive killed", start_time);
}

}  // namespace
}  // namespace showme::testing
