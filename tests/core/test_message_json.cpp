// The messages as `showme echo` prints them: every field under the domain type's name, enums as
// words, poses as pose_json writes them, and the one JSON line a dump gives.
#include <gtest/gtest.h>

#include <string>

#include "showme/core/message_json.hpp"

namespace showme {
namespace {

TEST(MessageJson, SceneGraphHasItsNodesAndEdges) {
  SceneGraph graph;
  graph.demonstration = "demo";
  graph.hand = "right_hand";
  graph.frame = 42;
  graph.time_s = 1.4;
  graph.topology = Topology::kC;
  graph.nodes = {{.name = "right_hand", .kind = NodeKind::kHand, .pose = Pose{}, .members = {}},
                 {.name = "cup", .kind = NodeKind::kObject, .pose = Pose{}, .members = {}}};
  graph.nodes[1].pose.position = Eigen::Vector3d(0.5, 0.25, 0.05);
  graph.ho = {.hand = "right_hand", .target = "cup", .type = HoType::kManipulation, .mi = 0.75};
  graph.oo = OoEdge{.source = "cup", .target = "tray", .type = OoType::kSignificant};
  const auto json = message_json(graph);
  EXPECT_EQ(json.at("frame").get<int>(), 42);
  EXPECT_EQ(json.at("topology").get<std::string>(), "C");
  EXPECT_EQ(json.at("nodes").at(1).at("kind").get<std::string>(), "object");
  EXPECT_EQ(json.at("nodes").at(1).at("pose").at("position").dump(), "[0.5,0.25,0.05]");
  EXPECT_FALSE(json.at("nodes").at(1).contains("members"));
  EXPECT_EQ(json.at("ho").at("type").get<std::string>(), "manipulation");
  EXPECT_EQ(json.at("ho").at("mi").get<double>(), 0.75);
  EXPECT_EQ(json.at("oo").at("type").get<std::string>(), "significant");
  graph.oo.reset();
  EXPECT_TRUE(message_json(graph).at("oo").is_null());
}

TEST(MessageJson, DumpsOnOneLine) {
  FramePoses poses{.demonstration = "demo", .frame = 3, .time_s = 0.1, .end_of_stream = false, .elements = {}};
  poses.elements.push_back({.name = "cup", .pose = Pose{}});
  EXPECT_EQ(message_json(poses).dump(),
            R"({"demonstration":"demo","frame":3,"time_s":0.1,"end_of_stream":false,)"
            R"("elements":[{"name":"cup","pose":{"position":[0.0,0.0,0.0],"orientation":[0.0,0.0,0.0,1.0]}}]})");
}

TEST(MessageJson, EnumsAreWords) {
  EXPECT_EQ(
      message_json(TrajectoryResult{.robot = "panda", .id = 7, .outcome = TrajectoryOutcome::kAborted, .message = "x"})
          .at("outcome"),
      "aborted");
  NodeStatus status;
  status.state = NodeState::kFailure;
  EXPECT_EQ(message_json(status).at("state").get<std::string>(), "failure");
  GripperCommand grasp;
  grasp.action = GripperAction::kGrasp;
  EXPECT_EQ(message_json(grasp).at("action").get<std::string>(), "grasp");
}

}  // namespace
}  // namespace showme
