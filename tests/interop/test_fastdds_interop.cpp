// showme with another vendor's DDS: a Fast DDS program built on fastddsgen's code for idl/ (the
// build compiled every file without -cs) receives every scene graph the real showme-analysis
// publishes for the bundled demonstration, and gets a plan from the real showme-planner with
// Fast DDS's default liveliness. Both sides on loopback only, on domains no other test uses.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "demonstration_frames.hpp"
#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/dds/writer.hpp"

namespace showme::testing {
namespace {

using namespace std::chrono_literals;

constexpr dds_domainid_t kSceneGraphDomain = 116;
constexpr dds_domainid_t kPlannerDomain = 117;
constexpr auto kDeadline = 120s;
const std::string kDemonstration = "cups";

// What the peer prints of a scene graph: enough to tell each apart and see it decoded right.
std::string describe(const SceneGraph& graph) {
  return fmt::format("graph {} {} {} {} {} {} {}", graph.demonstration, graph.hand, graph.frame,
                     static_cast<int>(graph.topology), graph.ho.target, graph.nodes.size(), graph.oo ? 1 : 0);
}

// The frame a peer's line is about ("graph <demonstration> <hand> <frame> ..."), keyed by hand.
std::pair<std::string, std::uint64_t> hand_and_frame(const std::string& line) {
  std::istringstream words(line);
  std::string graph;
  std::string demonstration;
  std::string hand;
  std::uint64_t frame = 0;
  words >> graph >> demonstration >> hand >> frame;
  return {hand, frame};
}

ChildProcess start_peer(const std::string& mode, dds_domainid_t domain) {
  return ChildProcess(SHOWME_INTEROP_FASTDDS_PEER_BINARY, {mode, std::to_string(domain), SHOWME_FASTDDS_PROFILE});
}

class FastDds : public ::testing::Test {
 protected:
  void SetUp() override { use_loopback_dds_configuration(); }
  void TearDown() override {
    EXPECT_TRUE(child_processes_of_this_process().empty()) << "a process started by the test is still running";
  }
};

TEST_F(FastDds, AFastDdsSubscriberReceivesEverySceneGraphOfTheDemonstration) {
  const auto scene_file = kExampleDirectory / "scene.yaml";
  const auto poses = read_pose_stream(kExampleDirectory / "poses.csv");
  auto expected = analysis::analyze_demonstration(poses, kDemonstration, read_scene_description(scene_file),
                                                  analysis::AnalysisParameters{});
  ASSERT_FALSE(expected.scene_graphs.empty());
  std::map<std::pair<std::string, std::uint64_t>, std::string> wanted;
  for (auto& graph : expected.scene_graphs) {
    graph.demonstration = kDemonstration;
    wanted.emplace(std::pair(graph.hand, graph.frame), describe(graph));
  }
  ASSERT_EQ(wanted.size(), expected.scene_graphs.size()) << "one graph per hand and frame";

  const auto out_dir = std::filesystem::temp_directory_path() / fmt::format("showme_interop_{}", ::getpid());
  {
    ChildProcess service(SHOWME_ANALYSIS_BINARY, {"--scene", scene_file.string(), "--out-dir", out_dir.string(),
                                                  "--domain", std::to_string(kSceneGraphDomain)});
    ASSERT_TRUE(service.wait_for_line(
        fmt::format("showme-analysis: analysing {} on domain {}", dds::topics::kElementPoses.name, kSceneGraphDomain),
        60s));
    ChildProcess peer = start_peer("scene-graphs", kSceneGraphDomain);
    ASSERT_TRUE(peer.wait_for_line("matched", 60s)) << "the Fast DDS reader never matched the service's writer";

    dds::Participant participant(kSceneGraphDomain);
    dds::Writer<FramePoses> writer(participant, dds::topics::kElementPoses);
    ASSERT_TRUE(writer.wait_for_readers(1, 60s));
    for (const auto& frame : frames_of(poses, kDemonstration)) writer.write(frame);

    std::map<std::pair<std::string, std::uint64_t>, std::string> received;
    std::size_t lines = 0;
    const auto deadline = std::chrono::steady_clock::now() + kDeadline;
    while (received.size() < wanted.size() && std::chrono::steady_clock::now() < deadline) {
      const auto line = peer.read_line(1s);
      if (!line || line->rfind("graph ", 0) != 0) continue;
      ++lines;
      received.emplace(hand_and_frame(*line), *line);
    }
    EXPECT_EQ(lines, wanted.size()) << "each graph once";
    ASSERT_EQ(received.size(), wanted.size()) << "scene graphs the Fast DDS subscriber received";
    for (const auto& [key, line] : wanted) {
      const auto found = received.find(key);
      ASSERT_NE(found, received.end()) << "no graph for " << key.first << " at frame " << key.second;
      EXPECT_EQ(found->second, line);
    }
  }
  std::filesystem::remove_all(out_dir);
}

TEST_F(FastDds, AFastDdsClientWithDefaultLivelinessGetsAPlan) {
  ChildProcess service(SHOWME_PLANNER_BINARY, {"--domain", std::to_string(kPlannerDomain), "--workers", "1"});
  ASSERT_TRUE(service.read_line(60s).has_value()) << "the planner service did not start";
  ChildProcess peer = start_peer("plan", kPlannerDomain);
  const auto status = peer.wait_for_exit(kDeadline);
  while (peer.read_line(100ms)) {}
  std::string printed;
  for (const auto& line : peer.lines()) printed += line + "\n";
  ASSERT_TRUE(status.has_value()) << "the Fast DDS client did not finish:\n" << printed;
  EXPECT_EQ(*status, 0) << printed;
  ASSERT_FALSE(peer.lines().empty());
  // "reply <remote exception> <status> <points> ...": REMOTE_EX_OK, PLAN_STATUS_SUCCESS.
  EXPECT_EQ(peer.lines().back().rfind("reply 0 0 ", 0), 0U) << printed;
}

}  // namespace
}  // namespace showme::testing
