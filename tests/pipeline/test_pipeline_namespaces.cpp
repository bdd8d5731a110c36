// The pipeline of test_pipeline_processes.cpp with each service on a host of its own: network
// namespaces made by the test, linked through a bridge in a namespace of their own, a private 10.x
// subnet, multicast off, discovery by unicast to every host's address. The test's observer runs as
// the pipeline_checker helper on a host too; the result must be the loopback one. Needs root and
// `ip netns` (skipped otherwise; CI runs as root).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>

#include "network_namespaces.hpp"
#include "pipeline_observer.hpp"
#include "pipeline_support.hpp"

namespace showme::testing {
namespace {

using namespace std::chrono_literals;

// Its own domain, though no other test's traffic reaches these namespaces.
constexpr dds_domainid_t kDomain = 177;

// The multi-host Cyclone configuration of deploy/cyclonedds/ in its ${VAR} form: the interface from
// the environment, unicast discovery to every host, no multicast. Written by the test until the
// deploy branch's file is on main.
// Every host's address, commas between: deploy/cyclonedds/multi-host.xml's peer list.
std::string peer_list(const NetworkNamespaces& network) {
  std::string peers;
  for (const auto& host : network.hosts()) peers += (peers.empty() ? "" : ",") + host.address;
  return peers;
}

class PipelineNamespaces : public ::testing::Test {
 protected:
  void TearDown() override {
    EXPECT_TRUE(child_processes_of_this_process().empty()) << "a process started by the test is still running";
  }
};

TEST_F(PipelineNamespaces, ReplicaWithEveryServiceOnAHostOfItsOwn) {
  std::string why_not;
  const auto ip = usable_ip_command(why_not);
  if (!ip) GTEST_SKIP() << why_not;
  const auto start = std::chrono::steady_clock::now();
  const std::string workcell = "tray_moved";
  const TemporaryDirectory dir("showme_pipeline_namespaces");
  const NetworkNamespaces network(*ip, {"checker", "planner", "controller", "analysis", "executive", "perception"});
  // Declared after the network: every process goes before the namespaces it runs in.
  ServiceSet services;
  // The deployment's own multi-host configuration, inherited through `ip netns exec` by every
  // service; each host's interface address comes with its exec prefix.
  const std::filesystem::path configuration =
      std::filesystem::path(SHOWME_SOURCE_DIR) / "deploy" / "cyclonedds" / "multi-host.xml";
  setenv("CYCLONEDDS_URI", ("file://" + configuration.string()).c_str(), 1);
  setenv("SHOWME_DDS_PEERS", peer_list(network).c_str(), 1);

  auto& checker = services.start(network.exec_prefix("checker"), PIPELINE_CHECKER_BINARY,
                                 {std::to_string(kDomain), kDemonstration, kWorld, std::to_string(kDeadline.count())});
  ASSERT_TRUE(wait_for_line_starting(checker, "pipeline_checker: observing", 60s));
  start_ready(services, planner_command(kDomain), network.exec_prefix("planner"));
  start_ready(services, controller_command(kDomain, workcell), network.exec_prefix("controller"));
  start_ready(services, analysis_command(kDomain, dir.path() / "state"), network.exec_prefix("analysis"));
  auto& executive = start_ready(services, executive_command(kDomain, workcell, dir.path() / "report.json"),
                                network.exec_prefix("executive"));
  // The demonstration's readers: the analysis, the executive's world observer, the checker.
  const auto perceive = perception_command(kDomain, 3);
  auto& perception = services.start(network.exec_prefix("perception"), perceive.binary, perceive.arguments);

  const auto status = executive.wait_for_exit(kDeadline);
  ASSERT_TRUE(status.has_value()) << "the executive did not finish within " << kDeadline.count() << " s";
  EXPECT_EQ(*status, 0);
  EXPECT_EQ(perception.wait_for_exit(60s), std::optional<int>(0)) << "perception";
  const auto line = checker.read_line(120s);
  ASSERT_TRUE(line.has_value()) << "the checker reported nothing";
  EXPECT_EQ(checker.wait_for_exit(30s), std::optional<int>(0)) << "the checker saw the executive finish";

  expect_replica_succeeded(observation_from_json(nlohmann::json::parse(*line)), workcell + " in namespaces");
  expect_report_succeeded(dir.path() / "report.json");
  print_wall_time("pipeline in network namespaces", start);
}

}  // namespace
}  // namespace showme::testing
