// showme-planner across processes: the real service started as a child on a private domain over
// loopback, asked by four client threads at once (each its own DDS participant and Requester),
// and given requests it must refuse — each with its own status and message — without harm to the
// requests after them.
#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/planning_service.hpp"
#include "showme/dds/requester.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme::testing {
namespace {

using namespace std::chrono_literals;

const std::vector<double> kReady{0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398};

// A domain of its own per test process, clear of the DDS suite's (120-141) and the perception
// service test's (150-229) ids.
dds_domainid_t private_domain() { return static_cast<dds_domainid_t>(60 + ::getpid() % 40); }

SceneObject box(const std::string& name, double x, double y, double z, double dx, double dy, double dz) {
  SceneObject object;
  object.name = name;
  object.shape = ShapeType::kBox;
  object.dimensions = {dx, dy, dz};
  object.pose.position = Eigen::Vector3d(x, y, z);
  return object;
}

PlanRequest joint_request(std::vector<double> goal) {
  PlanRequest request;
  request.start_positions = kReady;
  request.goal_kind = GoalKind::kJoints;
  request.goal_positions = std::move(goal);
  request.scene = {box("table", 0.5, 0.0, -0.02, 1.0, 1.2, 0.04)};
  request.time_limit_s = 5.0;
  return request;
}

class PlannerService : public ::testing::Test {
 protected:
  void SetUp() override {
    use_loopback_dds_configuration();
    service_.emplace(SHOWME_PLANNER_BINARY,
                     std::vector<std::string>{"--domain", std::to_string(domain_), "--workers", "4"});
    ASSERT_TRUE(service_->read_line(60s).has_value()) << "the planner service did not start";
  }
  void TearDown() override {
    service_.reset();
    EXPECT_TRUE(child_processes_of_this_process().empty()) << "a process started by the test is still running";
  }

  PlanReply call(const PlanRequest& request) const {
    dds::Participant participant(domain_);
    dds::Requester<dds::PlanningService> requester(participant, "planner");
    return requester.call(request, 60s);
  }

  dds_domainid_t domain_{private_domain()};
  std::optional<ChildProcess> service_;
};

TEST_F(PlannerService, FourConcurrentClientsAreEachAnsweredWithTheirOwnTrajectory) {
  const std::vector<std::vector<double>> goals{{0.6, -0.3, 0.2, -2.0, 0.1, 1.8, 0.9},
                                               {-0.6, -0.4, -0.2, -2.2, -0.1, 1.9, 0.5},
                                               {0.3, 0.2, 0.1, -1.6, 0.0, 1.9, 1.2},
                                               {-0.3, -0.9, 0.3, -2.6, 0.2, 1.6, 0.2}};
  std::vector<std::future<PlanReply>> replies;
  for (const auto& goal : goals) {
    replies.push_back(std::async(std::launch::async, [this, goal] { return call(joint_request(goal)); }));
  }
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const PlanReply reply = replies[i].get();
    ASSERT_EQ(reply.status, PlanStatus::kSuccess) << reply.message;
    ASSERT_GE(reply.trajectory.points.size(), 2u);
    const auto& first = reply.trajectory.points.front();
    const auto& last = reply.trajectory.points.back();
    for (std::size_t j = 0; j < 7; ++j) {
      EXPECT_NEAR(first.positions[j], kReady[j], 1e-9) << "client " << i;
      EXPECT_NEAR(last.positions[j], goals[i][j], 1e-6) << "client " << i << " got another client's goal?";
    }
    // 1 kHz samples for the controller.
    EXPECT_NEAR(reply.trajectory.points[1].time_from_start - first.time_from_start, 0.001, 1e-9);
  }
}

TEST_F(PlannerService, BadRequestsGetTheirOwnStatusAndTheServiceGoesOn) {
  // A goal whose hand is inside a box put where the hand would be.
  const std::vector<double> goal{0.6, -0.3, 0.2, -2.0, 0.1, 1.8, 0.9};
  const auto hand = planner::RobotModel::panda().tip_pose(Eigen::Map<const Eigen::VectorXd>(goal.data(), 7));
  auto in_collision = joint_request(goal);
  in_collision.scene.push_back(
      box("crate", hand.translation().x(), hand.translation().y(), hand.translation().z(), 0.1, 0.1, 0.1));
  const auto collided = call(in_collision);
  EXPECT_EQ(collided.status, PlanStatus::kGoalInCollision) << collided.message;
  EXPECT_NE(collided.message.find("collides"), std::string::npos) << collided.message;

  // A pose 2 m away: no arm state reaches it.
  PlanRequest unreachable = joint_request({});
  unreachable.goal_kind = GoalKind::kPose;
  unreachable.goal_pose.position = Eigen::Vector3d(2.0, 0.0, 0.5);
  const auto far = call(unreachable);
  EXPECT_EQ(far.status, PlanStatus::kNoIkSolution) << far.message;

  auto not_a_number = joint_request({0.6, -0.3, 0.2, -2.0, 0.1, 1.8, 0.9});
  not_a_number.start_positions[3] = std::numeric_limits<double>::quiet_NaN();
  const auto nan_reply = call(not_a_number);
  EXPECT_EQ(nan_reply.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(nan_reply.message.find("not finite"), std::string::npos) << nan_reply.message;

  // Quaternions that are not rotations: a goal scaled by 2, a scene object of zeros.
  PlanRequest scaled_goal = joint_request({});
  scaled_goal.goal_kind = GoalKind::kPose;
  scaled_goal.goal_pose.position = Eigen::Vector3d(0.4, 0.0, 0.4);
  scaled_goal.goal_pose.orientation = Eigen::Quaterniond(0.0, 2.0, 0.0, 0.0);
  const auto scaled = call(scaled_goal);
  EXPECT_EQ(scaled.status, PlanStatus::kInvalidRequest) << scaled.message;
  EXPECT_NE(scaled.message.find("goal_pose is not finite or its quaternion not of unit length"), std::string::npos)
      << scaled.message;
  auto zero_object = joint_request({0.6, -0.3, 0.2, -2.0, 0.1, 1.8, 0.9});
  zero_object.scene.push_back(box("crate", 0.5, 0.5, 0.5, 0.1, 0.1, 0.1));
  zero_object.scene.back().pose.orientation = Eigen::Quaterniond(0.0, 0.0, 0.0, 0.0);
  const auto zero = call(zero_object);
  EXPECT_EQ(zero.status, PlanStatus::kInvalidRequest) << zero.message;
  EXPECT_NE(zero.message.find("scene object 'crate'"), std::string::npos) << zero.message;

  auto unknown_planner = joint_request({0.6, -0.3, 0.2, -2.0, 0.1, 1.8, 0.9});
  unknown_planner.planner = "NoSuchPlanner";
  const auto unknown = call(unknown_planner);
  EXPECT_EQ(unknown.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(unknown.message.find("NoSuchPlanner"), std::string::npos) << unknown.message;

  // Absurd sizes no sane client sends: refused at once rather than attempted.
  auto forever = joint_request({0.6, -0.3, 0.2, -2.0, 0.1, 1.8, 0.9});
  forever.time_limit_s = 1e9;
  const auto forever_reply = call(forever);
  EXPECT_EQ(forever_reply.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(forever_reply.message.find("time_limit_s 1000000000 is over the planner's 300 s"), std::string::npos)
      << forever_reply.message;
  auto crowded = joint_request({0.6, -0.3, 0.2, -2.0, 0.1, 1.8, 0.9});
  crowded.scene.assign(20'000, box("pebble", 5.0, 5.0, 0.0, 0.01, 0.01, 0.01));
  const auto crowded_reply = call(crowded);
  EXPECT_EQ(crowded_reply.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(crowded_reply.message.find("the scene has 20000 objects"), std::string::npos) << crowded_reply.message;

  // Still serving, and right.
  const auto after = call(joint_request({0.6, -0.3, 0.2, -2.0, 0.1, 1.8, 0.9}));
  EXPECT_EQ(after.status, PlanStatus::kSuccess) << after.message;
  EXPECT_FALSE(service_->wait_for_exit(10ms).has_value()) << "the service exited";
}

}  // namespace
}  // namespace showme::testing
