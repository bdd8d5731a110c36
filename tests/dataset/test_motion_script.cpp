// The motion script every synthetic demonstration is written on: hands side by side, objects that
// follow the hand that grips them, and the camera model's long occlusions.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "showme/core/error.hpp"
#include "showme/dataset/motion_script.hpp"
#include "showme/dataset/sensor_noise.hpp"

namespace showme::testing {
namespace {

using dataset::HandPath;
using dataset::MotionScript;
using dataset::ScriptedHand;

Pose at(double x, double y, double z) {
  Pose pose;
  pose.position = Eigen::Vector3d(x, y, z);
  return pose;
}

MotionScript two_hands() {
  MotionScript script(30.0, ScriptedHand{"left", {-0.3, 0.0, 0.1}, 0.0, {}, 0.0});
  script.add_hand(ScriptedHand{"right", {0.3, 0.0, 0.1}, 0.0, {}, 0.0});
  script.add_object("cup", at(-0.3, 0.0, 0.05));
  script.add_object("box", at(0.3, 0.0, 0.05));
  return script;
}

TEST(MotionScript, MinimumJerkStartsAndEndsAtRest) {
  EXPECT_DOUBLE_EQ(dataset::minimum_jerk(0.0), 0.0);
  EXPECT_DOUBLE_EQ(dataset::minimum_jerk(0.5), 0.5);
  EXPECT_DOUBLE_EQ(dataset::minimum_jerk(1.0), 1.0);
  EXPECT_DOUBLE_EQ(dataset::minimum_jerk(2.0), 1.0);
  EXPECT_LT(dataset::minimum_jerk(0.1), 0.1);  // slow start
}

TEST(MotionScript, HandsMoveSideBySideAndEachCarriesWhatItGrips) {
  MotionScript script = two_hands();
  script.act_with("left");
  script.grip("cup");
  script.act_with("right");
  script.grip("box");
  for (int i = 1; i <= 10; ++i) {
    script.step_hands({{"left", {-0.3, 0.01 * i, 0.1}}, {"right", {0.3, -0.02 * i, 0.1}}});
  }
  EXPECT_EQ(script.frame(), 10U);
  EXPECT_NEAR(script.pose_of("cup").position.y(), 0.10, 1e-12);
  EXPECT_NEAR(script.pose_of("box").position.y(), -0.20, 1e-12);
  script.let_go("box");
  script.step_hands({{"right", {0.5, 0.0, 0.1}}});  // the left hand keeps still
  EXPECT_NEAR(script.pose_of("box").position.y(), -0.20, 1e-12);
  EXPECT_NEAR(script.hand_position("left").y(), 0.10, 1e-12);
  EXPECT_NEAR(script.pose_of("cup").position.y(), 0.10, 1e-12);
}

TEST(MotionScript, TheActingHandTravelsWhileTheOthersKeepStill) {
  MotionScript script = two_hands();
  script.act_with("right");
  script.travel_timed(HandPath{script.hand_position(), {0.3, 0.4, 0.1}}, 1.0);
  EXPECT_EQ(script.frame(), 30U);
  EXPECT_NEAR(script.hand_position("right").y(), 0.4, 1e-9);
  EXPECT_EQ(script.track("left").back().position, script.track("left").front().position);
  const PoseStream stream = script.pose_stream();
  ASSERT_EQ(stream.samples.size(), 31U * 4U);
  EXPECT_EQ(stream.samples[0].element, "left");  // hands first, in the order they joined
  EXPECT_EQ(stream.samples[1].element, "right");
  EXPECT_EQ(stream.samples[2].element, "cup");
}

TEST(MotionScript, RefusesLateAndRepeatedElementsAndUnknownHands) {
  MotionScript script = two_hands();
  EXPECT_THROW(script.add_hand(ScriptedHand{"cup"}), Error);
  EXPECT_THROW(script.add_object("left", at(0, 0, 0)), Error);
  EXPECT_THROW(script.act_with("third"), Error);
  EXPECT_THROW(script.step_hands({{"third", {0, 0, 0}}}), Error);
  script.hold(0.1);
  EXPECT_THROW(script.add_hand(ScriptedHand{"late"}), Error);
  EXPECT_THROW(script.add_object("late", at(0, 0, 0)), Error);
}

TEST(SensorNoise, OcclusionsHideRunsAndLeaveTheOtherRowsAsTheyWere) {
  MotionScript script = two_hands();
  script.hold(100.0);  // 3000 frames
  const PoseStream truth = script.pose_stream();
  dataset::SensorNoise noise{0.001, 0.02, 5};
  const PoseStream plain = dataset::apply_sensor_noise(truth, noise);
  noise.occlusion_rate = 0.002;
  noise.occlusion_min_frames = 20;
  noise.occlusion_max_frames = 30;
  const PoseStream occluded = dataset::apply_sensor_noise(truth, noise);
  ASSERT_LT(occluded.samples.size(), plain.samples.size());
  // Every row kept under occlusions is the row kept without them, noise and all.
  std::map<std::pair<std::int64_t, std::string>, Eigen::Vector3d> kept;
  for (const auto& sample : plain.samples) kept[{sample.frame, sample.element}] = sample.pose.position;
  for (const auto& sample : occluded.samples) {
    const auto found = kept.find({sample.frame, sample.element});
    ASSERT_NE(found, kept.end()) << sample.element << " frame " << sample.frame;
    EXPECT_EQ(found->second, sample.pose.position);
  }
  // Some element misses a run of at least the shortest occlusion.
  int longest = 0;
  for (const std::string element : {"left", "right", "cup", "box"}) {
    std::int64_t last = -1;
    for (const auto& sample : occluded.samples) {
      if (sample.element != element) continue;
      longest = std::max(longest, static_cast<int>(sample.frame - last - 1));
      last = sample.frame;
    }
  }
  EXPECT_GE(longest, 20);
  noise.occlusion_max_frames = 10;
  EXPECT_THROW((void)dataset::apply_sensor_noise(truth, noise), InvalidInputError);
}

}  // namespace
}  // namespace showme::testing
