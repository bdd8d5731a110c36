// The grasp the executive asks for when the held object is later brought against something: the
// fingers off the faces that meet the target (hand x towards it, the fingers' axis across), from
// the pose beside the target nearest to it; no preference for a placement on top or inside.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "showme/executive/grasp_choice.hpp"

namespace showme::executive {
namespace {

Eigen::Quaterniond yaw(double angle) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())); }

SceneObject glass(const char* name, const Eigen::Vector3d& at, double angle) {
  return {name, ShapeType::kBox, {0.07, 0.07, 0.15}, Pose{at, yaw(angle)}};
}

TEST(GraspChoice, FingersStayOffTheFacesAClinkBringsAgainstTheOtherGlass) {
  const SceneObject held = glass("glass_1", {0.4, 0.2, 0.075}, 0.3);
  const SceneObject target = glass("glass_2", {0.5, -0.1, 0.075}, -0.2);
  // glass_1 0.03 m up beside glass_2, turned 0.5 rad w.r.t. it; the strokes come nearer, then go.
  const Eigen::Quaterniond turned = yaw(0.5);
  const std::vector<Pose> strokes{
      {{0.0, -0.11, 0.03}, turned}, {{0.0, -0.075, 0.03}, turned}, {{0.0, -0.09, 0.03}, turned}};
  const auto hand = grasp_clear_of(held, {{target, strokes}});
  ASSERT_TRUE(hand.has_value());
  const Eigen::Matrix3d in_object = hand->orientation.toRotationMatrix();
  // glass_2 lies at +y from glass_1 in glass_2's frame: at 90 deg - 0.5 rad in glass_1's.
  const Eigen::Vector3d towards = yaw(std::numbers::pi / 2 - 0.5) * Eigen::Vector3d::UnitX();
  EXPECT_GT(in_object.col(0).dot(towards), 0.999) << "hand x towards the target";
  EXPECT_NEAR(in_object.col(1).dot(towards), 0.0, 1e-9) << "the fingers' axis across the direction";
  EXPECT_GT(in_object.col(2).dot(-Eigen::Vector3d::UnitZ()), 0.999) << "hand z down";
}

TEST(GraspChoice, TheNearestPoseBesideATargetDecides) {
  const SceneObject held = glass("glass_1", {0.4, 0.2, 0.075}, 0.0);
  const SceneObject near = glass("near", {0.5, 0.0, 0.075}, 0.0);
  const SceneObject far = glass("far", {0.5, 0.3, 0.075}, 0.0);
  const Pose beside_x{{0.072, 0.0, 0.0}, Eigen::Quaterniond::Identity()};
  const Pose beside_y{{0.0, 0.09, 0.0}, Eigen::Quaterniond::Identity()};
  const auto hand = grasp_clear_of(held, {{far, {beside_y}}, {near, {beside_x}}});
  ASSERT_TRUE(hand.has_value());
  EXPECT_GT(hand->orientation.toRotationMatrix().col(0).dot(-Eigen::Vector3d::UnitX()), 0.999);
}

TEST(GraspChoice, APlacementOnTopOrInsideLeavesEitherAxis) {
  const SceneObject cup{"cup", ShapeType::kBox, {0.06, 0.06, 0.08}, Pose{{0.4, 0.2, 0.04}, yaw(0.3)}};
  const SceneObject tray{"tray", ShapeType::kBox, {0.3, 0.2, 0.02}, Pose{{0.5, -0.1, 0.01}, yaw(0.1)}};
  const Pose on_top{{0.05, 0.02, 0.05}, Eigen::Quaterniond::Identity()};
  EXPECT_FALSE(grasp_clear_of(cup, {{tray, {on_top}}}).has_value());
  // Into a box's footprint, below its top: inside, not beside.
  const SceneObject box{"box", ShapeType::kBox, {0.3, 0.2, 0.01}, Pose{{0.5, -0.1, 0.005}, yaw(0.1)}};
  const Pose inside{{0.05, 0.02, 0.035}, Eigen::Quaterniond::Identity()};
  SceneObject walls = box;
  walls.dimensions[2] = 0.12;
  walls.pose.position.z() = 0.06;
  EXPECT_FALSE(grasp_clear_of(cup, {{walls, {inside}}}).has_value());
  EXPECT_FALSE(grasp_clear_of(cup, {}).has_value());
}

}  // namespace
}  // namespace showme::executive
