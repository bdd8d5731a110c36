// The Panda model against the published modified-DH table, computed here independently of the
// URDF: link and tool poses, the Jacobian against finite differences, limits, and bad input.
#include "showme/planner/robot_model.hpp"

#include "panda_states.hpp"
#include "showme/core/error.hpp"
#include "showme/core/planning.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>
#include <random>
#include <string>

namespace showme::planner {
namespace {

using testing::random_state;
using testing::ready;

constexpr double kPi = std::numbers::pi;

// Craig's modified DH: (a_{i-1}, d_i, alpha_{i-1}) of joints 1-7 and the flange.
constexpr std::array<std::array<double, 3>, 8> kDh{{{0.0, 0.333, 0.0},
                                                    {0.0, 0.0, -kPi / 2},
                                                    {0.0, 0.316, kPi / 2},
                                                    {0.0825, 0.0, kPi / 2},
                                                    {-0.0825, 0.384, -kPi / 2},
                                                    {0.0, 0.0, kPi / 2},
                                                    {0.088, 0.0, kPi / 2},
                                                    {0.0, 0.107, 0.0}}};

Eigen::Isometry3d dh(double a, double d, double alpha, double theta) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  t.translate(Eigen::Vector3d(a, 0.0, 0.0));
  t.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(0.0, 0.0, d));
  return t;
}

// Poses of link1..link8, hand, hand_tcp, leftfinger, rightfinger from the DH table.
std::vector<Eigen::Isometry3d> reference_poses(const Eigen::VectorXd& q, double width) {
  std::vector<Eigen::Isometry3d> poses;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 8; ++i) {
    const auto& row = kDh[static_cast<std::size_t>(i)];
    t = t * dh(row[0], row[1], row[2], i < 7 ? q[i] : 0.0);
    poses.push_back(t);
  }
  const Eigen::Isometry3d hand = t * Eigen::AngleAxisd(-kPi / 4, Eigen::Vector3d::UnitZ());
  poses.push_back(hand);
  poses.push_back(hand * Eigen::Translation3d(0.0, 0.0, 0.1034));
  poses.push_back(hand * Eigen::Translation3d(0.0, width / 2, 0.0584));
  poses.push_back(hand * Eigen::Translation3d(0.0, -width / 2, 0.0584));
  return poses;
}

double pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return std::max((a.translation() - b.translation()).norm(), (a.linear() - b.linear()).cwiseAbs().maxCoeff());
}

class PandaModel : public ::testing::Test {
 protected:
  RobotModel model_{RobotModel::panda()};
  const std::vector<std::string> names_{"panda_link0",      "panda_link1", "panda_link2",    "panda_link3",
                                        "panda_link4",      "panda_link5", "panda_link6",    "panda_link7",
                                        "panda_link8",      "panda_hand",  "panda_hand_tcp", "panda_leftfinger",
                                        "panda_rightfinger"};

  // Largest error over every link against the DH reference.
  [[nodiscard]] double max_link_error(const Eigen::VectorXd& q, double width) const {
    const auto poses = model_.link_poses(q, width);
    const auto reference = reference_poses(q, width);
    double worst = pose_error(poses[0], Eigen::Isometry3d::Identity());
    for (std::size_t i = 1; i < names_.size(); ++i) {
      worst = std::max(worst, pose_error(poses[*model_.link_index(names_[i])], reference[i - 1]));
    }
    return worst;
  }
};

TEST_F(PandaModel, HasTheChainLimitsAndLinksOfThePanda) {
  ASSERT_EQ(model_.dof(), 7U);
  EXPECT_EQ(model_.joint_names().front(), "panda_joint1");
  EXPECT_EQ(model_.joint_names().back(), "panda_joint7");
  EXPECT_EQ(model_.base_link(), "panda_link0");
  EXPECT_EQ(model_.tip_link(), "panda_hand_tcp");
  const std::array<double, 7> lower{-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const std::array<double, 7> upper{2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  const std::array<double, 7> velocity{2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
  const std::array<double, 7> acceleration{3.75, 1.875, 2.5, 3.125, 3.75, 5.0, 5.0};
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(model_.limits()[i].lower, lower[i]);
    EXPECT_DOUBLE_EQ(model_.limits()[i].upper, upper[i]);
    EXPECT_DOUBLE_EQ(model_.limits()[i].velocity, velocity[i]);
    EXPECT_DOUBLE_EQ(model_.limits()[i].acceleration, acceleration[i]);
    EXPECT_DOUBLE_EQ(model_.limits()[i].jerk, acceleration[i] * 500.0);  // 25 % of 7500 per 15 rad/s^2
  }
  ASSERT_EQ(model_.links().size(), names_.size());
  EXPECT_EQ(model_.links().front().name, "panda_link0");
  for (const auto& name : names_) EXPECT_TRUE(model_.link_index(name).has_value()) << name;
  EXPECT_FALSE(model_.link_index("panda_link9").has_value());
  // Every link with a body has shapes: the hulls of its collision meshes.
  for (const auto& link : model_.links()) {
    const bool frame_only = link.name == "panda_link8" || link.name == "panda_hand_tcp";
    EXPECT_EQ(link.shapes.empty(), frame_only) << link.name;
    for (const auto& shape : link.shapes) {
      EXPECT_EQ(shape.kind, CollisionShape::Kind::kConvex) << link.name;
      ASSERT_TRUE(shape.hull) << link.name;
      EXPECT_GE(shape.hull->triangles.size(), 4U) << link.name;
    }
  }
  // Link 1's hull spans its mesh's box (link1.obj: 0.110 x 0.185 x 0.247 m), in the link frame.
  const auto& link1 = model_.links()[*model_.link_index("panda_link1")];
  ASSERT_EQ(link1.shapes.size(), 1U);
  EXPECT_EQ(link1.shapes[0].mesh.filename(), "link1.obj");
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1.0);
  Eigen::Vector3d hi = -lo;
  for (const auto& v : link1.shapes[0].hull->vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  EXPECT_TRUE((hi - lo).isApprox(Eigen::Vector3d(0.110, 0.185, 0.247), 0.01)) << (hi - lo).transpose();
  // Every face of a hull turns outward: its vertices lie behind every face plane.
  for (const auto& v : link1.shapes[0].hull->vertices) EXPECT_LE(hull_plane_distance(*link1.shapes[0].hull, v), 1e-9);
}

TEST_F(PandaModel, ReadyAndZeroPosesMatchTheDhTable) {
  EXPECT_LT(max_link_error(ready(), 0.08), 1e-9);
  EXPECT_LT(max_link_error(Eigen::VectorXd::Zero(7), 0.0), 1e-9);
  // The ready pose by hand, in the x-z plane: the upper arm leans 45 deg back, the forearm points
  // ahead level, the hand points down.
  const double s = std::sqrt(0.5);
  const Eigen::Isometry3d tcp = model_.tip_pose(ready());
  EXPECT_NEAR(tcp.translation().x(), 0.088 + 0.384 - (0.316 - 0.0825) * s, 1e-12);
  EXPECT_NEAR(tcp.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(tcp.translation().z(), 0.333 + (0.316 + 0.0825) * s + 0.0825 - 0.107 - 0.1034, 1e-12);
  EXPECT_NEAR(tcp.linear().col(2).z(), -1.0, 1e-9);
  // At zero the arm stands up: the flange at 0.333 + 0.316 + 0.384 - 0.107 = 0.926 m, 0.088 m ahead.
  const Eigen::Isometry3d zero = model_.link_poses(Eigen::VectorXd::Zero(7))[*model_.link_index("panda_link8")];
  EXPECT_NEAR(zero.translation().x(), 0.088, 1e-12);
  EXPECT_NEAR(zero.translation().z(), 0.926, 1e-12);
}

TEST_F(PandaModel, JointLimitCornersAndRandomStatesMatchTheDhTable) {
  double worst = 0.0;
  for (int corner = 0; corner < 128; ++corner) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) {
      const auto& limits = model_.limits()[static_cast<std::size_t>(i)];
      q[i] = (corner >> i & 1) != 0 ? limits.upper : limits.lower;
    }
    ASSERT_TRUE(model_.within_limits(q));
    worst = std::max(worst, max_link_error(q, 0.04));
    worst = std::max(worst, pose_error(model_.tip_pose(q), reference_poses(q, 0.04)[9]));
  }
  std::mt19937_64 rng(7);
  for (int n = 0; n < 2000; ++n) {
    const Eigen::VectorXd q = random_state(model_, rng);
    worst = std::max(worst, max_link_error(q, 0.065));
    worst = std::max(worst, pose_error(model_.tip_pose(q), reference_poses(q, 0.065)[9]));
  }
  RecordProperty("max_fk_error", std::to_string(worst));
  EXPECT_LT(worst, 1e-9);  // well under the 1e-6 m the planner needs
}

// The tip is farthest from the base when every offset of the chain points away from it in one
// line: the shoulder 0.333 m up, then the upper arm (0.316 with its 0.0825 offset), the forearm
// (0.384, 0.0825) and the wrist to the tip (0.088 across, 0.107 + 0.1034 along), each at its full
// length, which the elbow and the wrist bend within their limits to allow.
TEST_F(PandaModel, TipReachIsTheFarthestTheTipGets) {
  const double reach = model_.tip_reach();
  const double aligned =
      0.333 + std::hypot(0.316, 0.0825) + std::hypot(0.384, 0.0825) + std::hypot(0.088, 0.107 + 0.1034);
  EXPECT_LE(reach, aligned + 1e-9);
  EXPECT_GT(reach, aligned - 0.002);
  std::mt19937_64 rng(11);
  for (int n = 0; n < 5000; ++n) {
    EXPECT_LE(model_.tip_pose(random_state(model_, rng)).translation().norm(), reach + 1e-9);
  }
  EXPECT_EQ(model_.tip_reach(), reach) << "the same on every call";
}

TEST_F(PandaModel, FingersSitAtHalfTheGripperWidthWithinTheirTravel) {
  const auto link_position = [&](double width, const char* name) {
    const auto poses = model_.link_poses(ready(), width);
    return Eigen::Vector3d(model_.link_poses(ready(), 0.0)[*model_.link_index("panda_hand")].inverse() *
                           poses[*model_.link_index(name)].translation());
  };
  EXPECT_TRUE(link_position(0.065, "panda_leftfinger").isApprox(Eigen::Vector3d(0.0, 0.0325, 0.0584)));
  EXPECT_TRUE(link_position(0.065, "panda_rightfinger").isApprox(Eigen::Vector3d(0.0, -0.0325, 0.0584)));
  EXPECT_TRUE(link_position(0.5, "panda_leftfinger").isApprox(Eigen::Vector3d(0.0, 0.04, 0.0584)));
}

TEST_F(PandaModel, HandOpensAsFarAndAsFastAsItsFingerLimitsAllow) {
  // panda.urdf: each finger joint 0-0.04 m at up to 0.05 m/s with 70 N (the Franka Hand's); the
  // opening is both fingers together.
  const Hand& hand = model_.hand();
  EXPECT_EQ(hand.finger_joints(), (std::vector<std::string>{"panda_finger_joint1", "panda_finger_joint2"}));
  EXPECT_DOUBLE_EQ(hand.max_opening(), 0.08);
  EXPECT_DOUBLE_EQ(hand.max_speed(), 0.1);
  EXPECT_DOUBLE_EQ(hand.max_force(), 70.0);
  // core's constant for the defaults of its messages is the same opening.
  EXPECT_EQ(hand.max_opening(), kHandFullOpening);
  const PlanRequest defaults;
  EXPECT_EQ(defaults.start_gripper_width, hand.max_opening());
  // Unset, a width means fully open.
  const auto open = model_.link_poses(ready());
  const auto explicit_open = model_.link_poses(ready(), hand.max_opening());
  for (std::size_t l = 0; l < open.size(); ++l) EXPECT_TRUE(open[l].matrix() == explicit_open[l].matrix()) << l;
}

TEST_F(PandaModel, JacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(11);
  constexpr double kStep = 1e-6;
  double worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    const Eigen::VectorXd q = n == 0 ? ready() : random_state(model_, rng);
    const Eigen::MatrixXd jacobian = model_.jacobian(q);
    ASSERT_EQ(jacobian.rows(), 6);
    ASSERT_EQ(jacobian.cols(), 7);
    Eigen::Isometry3d tip;
    Eigen::Matrix<double, 6, Eigen::Dynamic> both;
    model_.tip_pose_and_jacobian(q, tip, both);
    EXPECT_LT(pose_error(tip, model_.tip_pose(q)), 1e-15);
    EXPECT_LT((both - jacobian).cwiseAbs().maxCoeff(), 1e-15);
    for (Eigen::Index j = 0; j < 7; ++j) {
      Eigen::VectorXd plus = q;
      Eigen::VectorXd minus = q;
      plus[j] += kStep;
      minus[j] -= kStep;
      const Eigen::Isometry3d a = model_.tip_pose(plus);
      const Eigen::Isometry3d b = model_.tip_pose(minus);
      Eigen::Matrix<double, 6, 1> numeric;
      numeric.head<3>() = (a.translation() - b.translation()) / (2 * kStep);
      const Eigen::AngleAxisd rotation(a.linear() * b.linear().transpose());
      numeric.tail<3>() = rotation.axis() * rotation.angle() / (2 * kStep);
      worst = std::max(worst, (numeric - jacobian.col(j)).cwiseAbs().maxCoeff());
    }
  }
  RecordProperty("max_jacobian_error", std::to_string(worst));
  EXPECT_LT(worst, 1e-7);
}

TEST_F(PandaModel, LimitsAreCheckedWithTheirTolerance) {
  Eigen::VectorXd q = ready();
  EXPECT_TRUE(model_.within_limits(q));
  q[3] = -0.0698 + 1e-4;
  EXPECT_FALSE(model_.within_limits(q));
  EXPECT_TRUE(model_.within_limits(q, 1e-3));
  q[3] = std::nan("");
  EXPECT_FALSE(model_.within_limits(q, 1.0));
  EXPECT_FALSE(model_.within_limits(Eigen::VectorXd::Zero(6)));
  EXPECT_THROW((void)model_.tip_pose(Eigen::VectorXd::Zero(6)), InvalidInputError);
}

TEST_F(PandaModel, CopiesAndMovesAreIndependentModels) {
  RobotModel copy = model_;
  RobotModel moved = std::move(copy);
  EXPECT_LT(pose_error(moved.tip_pose(ready()), model_.tip_pose(ready())), 1e-15);
  copy = moved;
  EXPECT_EQ(copy.links().size(), model_.links().size());
}

// Bad input: each error names the file it is about.
class BadModelInput : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("showme_test_robot_model_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto path = directory_ / name;
    std::ofstream(path) << text;
    return path;
  }
  static std::string message_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const InvalidInputError& e) {
      return e.what();
    }
    return "(no InvalidInputError)";
  }
  std::filesystem::path directory_;
  const std::filesystem::path urdf_{RobotModel::panda().urdf_path()};
  const std::filesystem::path limits_{urdf_.parent_path() / "panda_limits.yaml"};
};

TEST_F(BadModelInput, UnreadableOrMalformedUrdfNamesTheFile) {
  const auto missing = directory_ / "missing.urdf";
  EXPECT_NE(message_of([&] { RobotModel(missing, "panda_link0", "panda_hand_tcp", limits_); }).find(missing.string()),
            std::string::npos);
  const auto garbage =
      write("garbage.urdf", "<robot name=\"x\"><link name=\"a\"/><joint name=\"j\" type=\"revolute\">");
  const std::string message = message_of([&] { RobotModel(garbage, "panda_link0", "panda_hand_tcp", limits_); });
  EXPECT_NE(message.find(garbage.string()), std::string::npos) << message;
  const auto not_xml = write("not_xml.urdf", "this is not XML");
  EXPECT_NE(message_of([&] { RobotModel(not_xml, "a", "b", limits_); }).find(not_xml.string()), std::string::npos);
}

// A robot whose one link's collision is the given <mesh> element.
std::string robot_with_mesh(const std::string& mesh) {
  return "<robot name=\"r\"><link name=\"a\"><collision name=\"c\"><geometry>" + mesh +
         "</geometry></collision></link><link name=\"b\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/>"
         "<child link=\"b\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/>"
         "</joint></robot>";
}

TEST_F(BadModelInput, MissingMalformedOrFlatMeshesNameTheFile) {
  const auto limits = write("limits.yaml", "joint_limits:\n  j: {max_acceleration: 1.0}\n");
  const auto load = [&](const std::string& urdf) {
    return message_of([&] { RobotModel(write("r.urdf", urdf), "a", "b", limits); });
  };
  std::string message = load(robot_with_mesh("<mesh filename=\"nowhere.obj\"/>"));
  EXPECT_NE(message.find("cannot find the mesh 'nowhere.obj'"), std::string::npos) << message;
  write("broken.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  message = load(robot_with_mesh("<mesh filename=\"broken.obj\"/>"));
  EXPECT_NE(message.find("broken.obj:4"), std::string::npos) << message;
  write("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  message = load(robot_with_mesh("<mesh filename=\"flat.obj\"/>"));
  EXPECT_NE(message.find("flat.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("span no volume"), std::string::npos) << message;
  // A good mesh, relative to the URDF's folder and scaled, loads as its hull.
  write("cube.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\nv 0.5 0.5 0.5\n"
        "f 1 2 4 3\nf 5 6 8 7\nf 1 2 6 5\nf 3 4 8 7\nf 1 3 7 5\nf 2 4 8 6\n");
  const RobotModel cube(write("r.urdf", robot_with_mesh("<mesh filename=\"cube.obj\" scale=\"0.1 0.2 0.3\"/>")), "a",
                        "b", limits);
  const auto& shape = cube.links()[*cube.link_index("a")].shapes.at(0);
  EXPECT_EQ(shape.kind, CollisionShape::Kind::kConvex);
  EXPECT_EQ(shape.hull->vertices.size(), 8U);  // the centre point is not on the hull
  EXPECT_EQ(shape.hull->triangles.size(), 12U);
  EXPECT_NEAR(hull_plane_distance(*shape.hull, Eigen::Vector3d(0.05, 0.1, 0.15)), -0.05, 1e-12);
}

TEST_F(BadModelInput, UnknownLinksAndChainsNameTheFileAndTheLink) {
  std::string message = message_of([&] { RobotModel(urdf_, "panda_link0", "panda_gripper_tip", limits_); });
  EXPECT_NE(message.find(urdf_.string()), std::string::npos) << message;
  EXPECT_NE(message.find("panda_gripper_tip"), std::string::npos) << message;
  message = message_of([&] { RobotModel(urdf_, "world", "panda_hand_tcp", limits_); });
  EXPECT_NE(message.find("world"), std::string::npos) << message;
  message = message_of([&] { RobotModel(urdf_, "panda_hand", "panda_link3", limits_); });
  EXPECT_NE(message.find("does not hang below"), std::string::npos) << message;
}

TEST_F(BadModelInput, LimitsFileWithoutAnAccelerationNamesTheFileAndTheJoint) {
  const auto limits =
      write("limits.yaml", "joint_limits:\n  panda_joint1: {max_acceleration: 3.75}\n  panda_joint2: {max_jerk: 10}\n");
  const std::string message = message_of([&] { RobotModel(urdf_, "panda_link0", "panda_hand_tcp", limits); });
  EXPECT_NE(message.find(limits.string()), std::string::npos) << message;
  EXPECT_NE(message.find("panda_joint2"), std::string::npos) << message;
  const auto broken = write("broken.yaml", "joint_limits: [1, 2\n");
  EXPECT_NE(message_of([&] { RobotModel(urdf_, "panda_link0", "panda_hand_tcp", broken); }).find(broken.string()),
            std::string::npos);
}

TEST_F(BadModelInput, ASubChainLoadsWithItsOwnJointsAndAFloatingJointIsRefused) {
  const RobotModel forearm(urdf_, "panda_link3", "panda_link6", limits_);
  EXPECT_EQ(forearm.dof(), 3U);
  EXPECT_EQ(forearm.joint_names().front(), "panda_joint4");
  const auto floating = write("floating.urdf", R"(<robot name="f">
  <link name="a"/><link name="b"/>
  <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint>
</robot>)");
  const std::string message = message_of([&] { RobotModel(floating, "a", "b", limits_); });
  EXPECT_NE(message.find(floating.string()), std::string::npos) << message;
  EXPECT_NE(message.find("floating"), std::string::npos) << message;
}

}  // namespace
}  // namespace showme::planner
