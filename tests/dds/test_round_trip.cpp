// Every IDL type, built from C++ domain types, written by this process, read and converted by
// the peer process, written back, read here and converted back: equal field by field.
#include <gtest/gtest.h>

#include <string>

#include "dds_process_test.hpp"
#include "peer_protocol.hpp"
#include "sample_values.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/writer.hpp"

namespace showme::testing {
namespace {

// CTest runs tests in parallel, so each test has a domain of its own (130 + its index below):
// two echo peers on one domain would answer every sample twice.
class RoundTripTest : public DdsProcessTest {
 protected:
  void TearDown() override {
    participant_.reset();
    DdsProcessTest::TearDown();
  }

  template <class T>
  void expect_round_trip(int test_index, const T& sent) {
    const auto domain = static_cast<dds_domainid_t>(130 + test_index);
    participant_.emplace(domain);
    ASSERT_TRUE(start_peer({"echo", std::to_string(domain)}).wait_for_line("ready", kPeerStartTimeout));
    const EchoTopics<T> topics;
    const std::string& name = topics.name();
    dds::Writer<T> writer(*participant_, topics.in());
    dds::Reader<T> reader(*participant_, topics.out());
    ASSERT_TRUE(writer.wait_for_readers(1, std::chrono::seconds(10))) << name << ": the peer's reader did not match";
    ASSERT_TRUE(reader.wait_for_writers(1, std::chrono::seconds(10))) << name << ": the peer's writer did not match";
    writer.write(sent);
    const auto received = reader.take_at_least(1, std::chrono::seconds(10));
    ASSERT_EQ(received.size(), 1u) << name;
    EXPECT_EQ(received.front(), sent) << name << " changed on the way";
  }

  std::optional<dds::Participant> participant_;
};

TEST_F(RoundTripTest, FramePoses) { expect_round_trip(0, sample_frame_poses()); }
TEST_F(RoundTripTest, SceneGraphWithUnityAndOoEdge) { expect_round_trip(1, sample_scene_graph()); }
TEST_F(RoundTripTest, SceneGraphWithoutOoEdge) {
  auto graph = sample_scene_graph();
  graph.oo.reset();
  graph.topology = Topology::kA;
  expect_round_trip(2, graph);
}
TEST_F(RoundTripTest, Segmentation) { expect_round_trip(3, sample_segmentation()); }
TEST_F(RoundTripTest, TaskPlan) { expect_round_trip(4, sample_task_plan()); }
TEST_F(RoundTripTest, TrajectoryCommand) { expect_round_trip(5, sample_trajectory_command()); }
TEST_F(RoundTripTest, TrajectoryResult) { expect_round_trip(6, sample_trajectory_result()); }
TEST_F(RoundTripTest, JointState) { expect_round_trip(7, sample_joint_state()); }
TEST_F(RoundTripTest, GripperCommand) { expect_round_trip(8, sample_gripper_command()); }
TEST_F(RoundTripTest, NodeStatus) { expect_round_trip(9, sample_node_status()); }
TEST_F(RoundTripTest, PlanRequest) { expect_round_trip(10, sample_plan_request()); }
TEST_F(RoundTripTest, PlanReply) { expect_round_trip(11, sample_plan_reply()); }

}  // namespace
}  // namespace showme::testing
