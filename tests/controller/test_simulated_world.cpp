// The tabletop world alone, with tool poses given directly: which object the fingers meet, the
// grip (centred between the fingers, carried in the tip frame), and where a released object comes
// to rest (stays when supported, drops onto the table or onto the object under it).
#include <gtest/gtest.h>

#include <cmath>

#include "showme/controller/simulated_world.hpp"
#include "showme/core/error.hpp"
#include "showme/core/trajectory.hpp"

namespace showme::controller {
namespace {

Eigen::Quaterniond yaw(double angle) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())); }

// The hand pointing down with the fingers closing along `across` (horizontal), the tool centre at p.
Eigen::Isometry3d top_grasp(const Eigen::Vector3d& p, double across_angle) {
  const Eigen::Vector3d y(std::cos(across_angle), std::sin(across_angle), 0.0);
  const Eigen::Vector3d z(0.0, 0.0, -1.0);
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();
  tip.linear().col(0) = y.cross(z);
  tip.linear().col(1) = y;
  tip.linear().col(2) = z;
  tip.translation() = p;
  return tip;
}

// A 5 x 3 x 8 cm box standing on the table (top at z = 0), a flat 20 x 14 x 2 cm tray, a 4 cm cube.
SimulatedWorld table_world() {
  return SimulatedWorld(
      {{"cup", ShapeType::kBox, {0.05, 0.03, 0.08}, Pose{Eigen::Vector3d(0.45, 0.15, 0.04), yaw(0.3)}},
       {"tray", ShapeType::kBox, {0.20, 0.14, 0.02}, Pose{Eigen::Vector3d(0.5, -0.15, 0.01), yaw(-0.2)}},
       {"cube", ShapeType::kBox, {0.04, 0.04, 0.04}, Pose{Eigen::Vector3d(0.3, 0.0, 0.02), yaw(0.0)}}});
}

// The tool centre 2 cm below the cup's top, the fingers across the cup's x axis (5 cm).
Eigen::Isometry3d cup_grasp() { return top_grasp(Eigen::Vector3d(0.45, 0.15, 0.06), 0.3); }

TEST(SimulatedWorld, TheFingersMeetTheObjectBetweenThemNearTheToolCentre) {
  const SimulatedWorld world = table_world();
  const auto contact = world.contact(cup_grasp(), kHandFullOpening);
  ASSERT_TRUE(contact);
  EXPECT_EQ(contact->name, "cup");
  EXPECT_NEAR(contact->width, 0.05, 1e-12);
  // Across the cup's narrow side.
  const auto narrow = world.contact(top_grasp(Eigen::Vector3d(0.45, 0.15, 0.06), 0.3 + M_PI / 2), kHandFullOpening);
  ASSERT_TRUE(narrow);
  EXPECT_NEAR(narrow->width, 0.03, 1e-12);
  // Fingers opened narrower than the cup: they would land on it, not close on it.
  EXPECT_FALSE(world.contact(cup_grasp(), 0.045));
  // The tool 2 cm above the cup's top: out of reach (1 cm).
  EXPECT_FALSE(world.contact(top_grasp(Eigen::Vector3d(0.45, 0.15, 0.10), 0.3), kHandFullOpening));
  // 1.5 cm off along the fingers: the cup's 5 cm no longer fits the 8 cm span's half on one side.
  Eigen::Isometry3d off = cup_grasp();
  off.translation() += 0.016 * off.linear().col(1);
  EXPECT_FALSE(world.contact(off, kHandFullOpening));
  // Within the span, off by 1 cm: still met.
  off = cup_grasp();
  off.translation() += 0.01 * off.linear().col(1);
  EXPECT_TRUE(world.contact(off, kHandFullOpening));
}

TEST(SimulatedWorld, AGrippedObjectIsCentredAndMovesWithTheHand) {
  SimulatedWorld world = table_world();
  Eigen::Isometry3d tip = cup_grasp();
  tip.translation() += 0.01 * tip.linear().col(1);  // the fingers push the cup 1 cm along them
  world.grip("cup", tip);
  ASSERT_EQ(world.held(), "cup");
  const auto held = world.held_in_tip();
  ASSERT_TRUE(held);
  EXPECT_NEAR(held->pose.position.y(), 0.0, 1e-12) << "centred between the fingers";
  EXPECT_NEAR(held->pose.position.x(), 0.0, 1e-12);
  EXPECT_NEAR(held->pose.position.z(), 0.02, 1e-12) << "2 cm along the hand's z below the tool";
  EXPECT_FALSE(world.contact(tip, kHandFullOpening)) << "nothing more to meet while holding";
  EXPECT_EQ(world.free_objects().size(), 2u);
  EXPECT_EQ(world.objects().size(), 3u);

  // Lift 10 cm and turn the hand 0.5 rad about the vertical.
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.translation() = Eigen::Vector3d(0.0, 0.0, 0.10) + tip.translation();
  moved.linear() = yaw(0.5).toRotationMatrix() * tip.linear();
  world.follow(moved);
  const SceneObject& cup = world.object("cup");
  const Eigen::Isometry3d expected = moved * held->pose.to_isometry();
  EXPECT_LT((cup.pose.position - expected.translation()).norm(), 1e-12);
  EXPECT_LT(cup.pose.orientation.angularDistance(Eigen::Quaterniond(expected.linear())), 1e-9);
  EXPECT_NEAR(cup.pose.position.z(), 0.14, 1e-12);
  const auto poses = world.object_poses();
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_EQ(poses[0].name, "cup");
  EXPECT_EQ(poses[0].pose, cup.pose);
}

TEST(SimulatedWorld, ReleasedWhereItIsWhenSupported) {
  SimulatedWorld world = table_world();
  world.grip("cup", cup_grasp());
  const Pose before = world.object("cup").pose;
  world.release();
  EXPECT_FALSE(world.held());
  EXPECT_EQ(world.object("cup").pose, before);
  EXPECT_EQ(world.free_objects().size(), 3u);
}

TEST(SimulatedWorld, ReleasedInTheAirItDropsOntoWhatIsBelow) {
  SimulatedWorld world = table_world();
  // Lifted 10 cm and let go above the table.
  Eigen::Isometry3d tip = cup_grasp();
  world.grip("cup", tip);
  tip.translation().z() += 0.10;
  world.follow(tip);
  world.release();
  EXPECT_NEAR(world.object("cup").pose.position.z(), 0.04, 1e-12) << "on the table";

  // Carried above the tray and let go 5 cm above it: lands on its top (z = 0.02).
  tip = top_grasp(world.object("cup").pose.position + Eigen::Vector3d(0, 0, 0.02), 0.3);
  world.grip("cup", tip);
  tip.translation() = Eigen::Vector3d(0.52, -0.14, 0.02 + 0.05 + 0.06);
  world.follow(tip);
  world.release();
  const Pose& on_tray = world.object("cup").pose;
  EXPECT_NEAR(on_tray.position.z(), 0.02 + 0.04, 1e-12);
  EXPECT_NEAR(on_tray.position.x(), 0.52, 1e-12) << "straight down";
  EXPECT_NEAR(on_tray.position.y(), -0.14, 1e-12);

  // Beside the 4 cm cube (not above it) and 10 cm up: falls past it onto the table.
  tip = top_grasp(on_tray.position + Eigen::Vector3d(0, 0, 0.02), 0.3);
  world.grip("cup", tip);
  tip.translation() = Eigen::Vector3d(0.3, 0.06, 0.20);
  world.follow(tip);
  world.release();
  EXPECT_NEAR(world.object("cup").pose.position.z(), 0.04, 1e-12);
}

TEST(SimulatedWorld, LetGoInsideAnOpenBoxItRestsOnTheFloor) {
  // An open 30 x 20 x 10 cm box with 1 cm walls and floor; the cup let go 3 cm above its floor.
  WorldOptions options;
  options.open_boxes = {{"bin", 0.01}};
  const SceneObject bin{"bin", ShapeType::kBox, {0.30, 0.20, 0.10}, Pose{Eigen::Vector3d(0.6, 0.0, 0.05), yaw(0.2)}};
  SimulatedWorld world(
      {{"cup", ShapeType::kBox, {0.05, 0.03, 0.08}, Pose{Eigen::Vector3d(0.45, 0.15, 0.04), yaw(0.3)}}, bin}, options);
  Eigen::Isometry3d tip = cup_grasp();
  world.grip("cup", tip);
  tip.translation() = Eigen::Vector3d(0.6, 0.0, 0.01 + 0.03 + 0.06);
  world.follow(tip);
  world.release();
  EXPECT_NEAR(world.object("cup").pose.position.z(), 0.01 + 0.04, 1e-12) << "on the floor, not on the box's top";

  // The same box solid: the cup stays where it was let go, inside it (nothing below catches it).
  SimulatedWorld solid(
      {{"cup", ShapeType::kBox, {0.05, 0.03, 0.08}, Pose{Eigen::Vector3d(0.45, 0.15, 0.04), yaw(0.3)}}, bin});
  tip = cup_grasp();
  solid.grip("cup", tip);
  tip.translation() = Eigen::Vector3d(0.6, 0.0, 0.01 + 0.03 + 0.06);
  solid.follow(tip);
  solid.release();
  EXPECT_NEAR(solid.object("cup").pose.position.z(), 0.04, 1e-12) << "through to the table";
}

TEST(SimulatedWorld, RefusesMalformedObjects) {
  const SceneObject box{"box", ShapeType::kBox, {0.04, 0.04, 0.04}, Pose{}};
  EXPECT_THROW(SimulatedWorld({box, box}), InvalidInputError);
  SceneObject flat = box;
  flat.dimensions[2] = 0.0;
  EXPECT_THROW(SimulatedWorld({flat}), InvalidInputError);
  SceneObject nameless = box;
  nameless.name.clear();
  EXPECT_THROW(SimulatedWorld({nameless}), InvalidInputError);
  SimulatedWorld world({box});
  EXPECT_THROW(world.grip("cup", Eigen::Isometry3d::Identity()), InvalidInputError);
  EXPECT_THROW((void)world.object("cup"), InvalidInputError);
}

}  // namespace
}  // namespace showme::controller
