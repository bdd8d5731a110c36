// The robust mode's bridging of objects the grasping hand hides (and its distrust of the
// sightings at the edges of a gap): a carried object is carried
// through the gap, a covered object that did not move stays put (whatever the half-covered
// sightings at the gap's edges say), one taken away and put back was carried, one hidden for good
// stays where it was left, a gap no hand explains stays a gap, and the analysis of a
// demonstration whose held object is hidden all the way still finds the activity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scripted_demonstration.hpp"
#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/analysis/occlusion_bridging.hpp"
#include "showme/core/error.hpp"

namespace showme::analysis {
namespace {

using infotheory::NamedTrack;
using infotheory::Track;

Pose at(double x, double y, double z, double yaw = 0.0) {
  Pose pose;
  pose.position = Eigen::Vector3d(x, y, z);
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return pose;
}

// 100 frames: the hand comes down onto an object at (0, 0) by frame 30, carries it to (0.5, 0)
// by frame 70, turning it a quarter turn, and leaves upward. The object is hidden in frames 20-79.
struct Carry {
  Track hand;
  Track object;
  Track truth;
};

Carry carried_and_hidden() {
  Carry carry;
  for (int frame = 0; frame < 100; ++frame) {
    const double t = std::clamp((frame - 30) / 40.0, 0.0, 1.0);
    const double yaw = t * std::numbers::pi / 2.0;
    const Pose object = at(0.5 * t, 0.0, 0.05, yaw);
    const double approach = frame < 30 ? (30 - frame) * 0.01 : frame > 70 ? (frame - 70) * 0.01 : 0.0;
    Pose hand = at(object.position.x(), 0.0, 0.12 + approach, yaw);
    carry.hand.push_back(hand);
    carry.truth.push_back(object);
    carry.object.push_back(frame >= 20 && frame < 80 ? std::nullopt : std::optional<Pose>(object));
  }
  return carry;
}

TEST(OcclusionBridging, ACarriedObjectMovesWithTheHandThroughTheGap) {
  const Carry carry = carried_and_hidden();
  std::vector<NamedTrack> objects{{"cup", carry.object}};
  const std::vector<NamedTrack> hands{{"hand", carry.hand}};
  const auto bridges = bridge_hand_occlusions(objects, hands, 0.15, 0.01, 6, 30.0);
  ASSERT_EQ(bridges.size(), 1u);
  EXPECT_EQ(bridges[0], (OcclusionBridge{"cup", "hand", 20, 79}));
  double worst = 0.0;
  for (std::size_t frame = 0; frame < 100; ++frame) {
    ASSERT_TRUE(objects[0].track[frame].has_value()) << frame;
    worst = std::max(worst, (objects[0].track[frame]->position - carry.truth[frame]->position).norm());
    EXPECT_LT(objects[0].track[frame]->orientation.angularDistance(carry.truth[frame]->orientation), 1e-6) << frame;
  }
  // Exact: the grip is the same at pick-up and put-down, and the object lies still before and after.
  EXPECT_LT(worst, 1e-9);
}

TEST(OcclusionBridging, ACoveredObjectThatDidNotMoveStaysPut) {
  Carry carry = carried_and_hidden();
  Track still(100, at(0.3, 0.2, 0.05));
  for (std::size_t frame = 40; frame < 60; ++frame) still[frame].reset();
  std::vector<NamedTrack> objects{{"plate", still}};
  const auto bridges = bridge_hand_occlusions(objects, {{"hand", carry.hand}}, 0.15, 0.01, 6, 30.0);
  ASSERT_EQ(bridges.size(), 1u);
  EXPECT_EQ(bridges[0], (OcclusionBridge{"plate", "", 40, 59}));
  for (std::size_t frame = 40; frame < 60; ++frame) {
    ASSERT_TRUE(objects[0].track[frame]);
    EXPECT_LT((objects[0].track[frame]->position - Eigen::Vector3d(0.3, 0.2, 0.05)).norm(), 1e-12);
  }
}

TEST(OcclusionBridging, GapsNoHandExplainsStayGaps) {
  Carry carry = carried_and_hidden();
  // The hand is never near where the object vanished: the object teleported, nobody carried it.
  Track far_hand;
  for (std::size_t frame = 0; frame < 100; ++frame) far_hand.push_back(at(-0.6, 0.4, 0.12));
  std::vector<NamedTrack> objects{{"cup", carry.object}};
  EXPECT_TRUE(bridge_hand_occlusions(objects, {{"hand", far_hand}}, 0.15, 0.01, 6, 30.0).empty());
  for (std::size_t frame = 20; frame < 80; ++frame) EXPECT_FALSE(objects[0].track[frame]) << frame;

  // The hand itself is lost for longer than kHandGapFrames inside the gap: nothing to carry with.
  Track lost_hand = carry.hand;
  for (std::size_t frame = 25; frame < 25 + kHandGapFrames + 5; ++frame) lost_hand[frame].reset();
  EXPECT_TRUE(bridge_hand_occlusions(objects, {{"hand", lost_hand}}, 0.15, 0.01, 6, 30.0).empty());

  // Carried out of sight for good by a hand that never slows to a put-down (it rises straight
  // from the carry): where the object was left is unknown.
  Track ends_hidden = carry.truth;
  for (std::size_t frame = 60; frame < 100; ++frame) ends_hidden[frame].reset();
  std::vector<NamedTrack> tail{{"cup", ends_hidden}};
  EXPECT_TRUE(bridge_hand_occlusions(tail, {{"hand", carry.hand}}, 0.15, 0.01, 6, 30.0).empty());
}

TEST(OcclusionBridging, HalfCoveredSightingsAtTheEdgesOfAGapAreDropped) {
  // A cup still at (0.3, 0.2), hidden in frames 40-44: the sightings right at the gap saw a
  // half-covered marker (2.5 cm and 1.5 cm off, one of them two deep). A hand moving at 0.5 m/s
  // with a gap of its own keeps every sighting: its straight-line continuation fits.
  Track cup(100, at(0.3, 0.2, 0.05));
  for (std::size_t frame = 40; frame < 45; ++frame) cup[frame].reset();
  cup[39] = at(0.325, 0.2, 0.05);
  cup[38] = at(0.315, 0.2, 0.05);
  cup[45] = at(0.3, 0.215, 0.05);
  EXPECT_EQ(drop_suspect_gap_edges(cup, 0.0005), 3u);
  EXPECT_FALSE(cup[38]);
  EXPECT_FALSE(cup[39]);
  EXPECT_FALSE(cup[45]);
  EXPECT_TRUE(cup[37]);
  EXPECT_TRUE(cup[46]);

  Track hand;
  for (int frame = 0; frame < 100; ++frame) hand.push_back(at(0.5 * frame / 30.0, 0.0, 0.12));
  for (std::size_t frame = 50; frame < 53; ++frame) hand[frame].reset();
  EXPECT_EQ(drop_suspect_gap_edges(hand, 0.0005), 0u);

  // Under 1 cm of jitter a 2.5 cm step is noise, not a half-covered marker.
  Track noisy = Track(100, at(0.3, 0.2, 0.05));
  for (std::size_t frame = 40; frame < 45; ++frame) noisy[frame].reset();
  noisy[39] = at(0.325, 0.2, 0.05);
  EXPECT_EQ(drop_suspect_gap_edges(noisy, 0.01), 0u);
}

TEST(OcclusionBridging, TheSightingsNextToAGapDoNotDecideWhereItLay) {
  // The last sighting before the gap saw a half-covered marker and put the plate 3 cm off: the
  // plate still counts as lying where it lay, and the gap is filled with where it really was.
  const Carry carry = carried_and_hidden();
  Track still(100, at(0.3, 0.2, 0.05));
  for (std::size_t frame = 40; frame < 60; ++frame) still[frame].reset();
  still[39] = at(0.33, 0.2, 0.04);
  std::vector<NamedTrack> objects{{"plate", still}};
  const auto bridges = bridge_hand_occlusions(objects, {{"hand", carry.hand}}, 0.15, 0.01, 6, 30.0);
  ASSERT_EQ(bridges.size(), 1u);
  EXPECT_EQ(bridges[0], (OcclusionBridge{"plate", "", 40, 59}));
  for (std::size_t frame = 40; frame < 60; ++frame) {
    EXPECT_LT((objects[0].track[frame]->position - Eigen::Vector3d(0.3, 0.2, 0.05)).norm(), 1e-12) << frame;
  }
}

// 140 frames: the hand takes a profile from (0, 0) at frame 30, holds it at (0.5, 0) in frames
// 60-80 and puts it back at (0, 0) by frame 110. The profile is hidden in frames 20-119.
struct TakenAndReturned {
  Track hand;
  Track object;
  Track truth;
};

TakenAndReturned taken_and_returned() {
  TakenAndReturned demo;
  for (int frame = 0; frame < 140; ++frame) {
    const double out = std::clamp((frame - 30) / 30.0, 0.0, 1.0);
    const double back = std::clamp((frame - 80) / 30.0, 0.0, 1.0);
    const double x = 0.5 * (out - back);
    const double approach = frame < 30 ? (30 - frame) * 0.01 : frame > 110 ? (frame - 110) * 0.01 : 0.0;
    demo.hand.push_back(at(x, 0.0, 0.12 + approach));
    demo.truth.push_back(at(x, 0.0, 0.05));
    demo.object.push_back(frame >= 20 && frame < 120 ? std::nullopt : std::optional<Pose>(at(x, 0.0, 0.05)));
  }
  return demo;
}

TEST(OcclusionBridging, AnObjectTakenAwayAndPutBackWasCarried) {
  // It reappears where it vanished, but while the hand was away nothing was there to hide it.
  const TakenAndReturned demo = taken_and_returned();
  std::vector<NamedTrack> objects{{"profile", demo.object}};
  const auto bridges = bridge_hand_occlusions(objects, {{"hand", demo.hand}}, 0.15, 0.01, 6, 30.0);
  ASSERT_EQ(bridges.size(), 1u);
  EXPECT_EQ(bridges[0], (OcclusionBridge{"profile", "hand", 20, 119}));
  for (std::size_t frame = 20; frame < 120; ++frame) {
    EXPECT_LT((objects[0].track[frame]->position - demo.truth[frame]->position).norm(), 1e-9) << frame;
  }

  // An object lying on the spot while the hand is away (put on top of it) hides it as well: the
  // profile lay covered there, as far as anyone can tell.
  const Track cover(140, at(0.02, 0.0, 0.09));
  std::vector<NamedTrack> covered{{"profile", demo.object}, {"lid", cover}};
  const auto still = bridge_hand_occlusions(covered, {{"hand", demo.hand}}, 0.15, 0.01, 6, 30.0);
  ASSERT_EQ(still.size(), 1u);
  EXPECT_EQ(still[0], (OcclusionBridge{"profile", "", 20, 119}));
}

TEST(OcclusionBridging, AnObjectHiddenForGoodStaysWhereItWasLeft) {
  // Lying still as it vanished (something put over it): where it lay, to the end.
  const Carry carry = carried_and_hidden();
  Track covered(100, at(0.3, 0.2, 0.05));
  for (std::size_t frame = 50; frame < 100; ++frame) covered[frame].reset();
  std::vector<NamedTrack> objects{{"scale", covered}};
  auto bridges = bridge_hand_occlusions(objects, {{"hand", carry.hand}}, 0.15, 0.01, 6, 30.0);
  ASSERT_EQ(bridges.size(), 1u);
  EXPECT_EQ(bridges[0], (OcclusionBridge{"scale", "", 50, 99}));
  EXPECT_LT((objects[0].track[99]->position - Eigen::Vector3d(0.3, 0.2, 0.05)).norm(), 1e-12);

  // Carried into a box: it vanishes in the hand at frame 50, the hand stops over the box at frame
  // 70 and rests there until frame 85 before it rises. The object is left where the hand stopped.
  Track hand;
  Track into_box;
  for (int frame = 0; frame < 100; ++frame) {
    const double t = std::clamp((frame - 30) / 40.0, 0.0, 1.0);
    const double rise = frame > 85 ? (frame - 85) * 0.01 : 0.0;
    hand.push_back(at(0.5 * t, 0.0, 0.12 + rise));
    into_box.push_back(frame < 50 ? std::optional<Pose>(at(0.5 * t, 0.0, 0.05)) : std::nullopt);
  }
  std::vector<NamedTrack> boxed{{"profile", into_box}};
  bridges = bridge_hand_occlusions(boxed, {{"hand", hand}}, 0.15, 0.01, 6, 30.0);
  ASSERT_EQ(bridges.size(), 1u);
  EXPECT_EQ(bridges[0], (OcclusionBridge{"profile", "hand", 50, 99}));
  // The hand slows below 5 cm/s within a few frames of stopping at (0.5, 0).
  EXPECT_LT((boxed[0].track[99]->position - Eigen::Vector3d(0.5, 0.0, 0.05)).norm(), 0.01);
  EXPECT_LT((boxed[0].track[60]->position - Eigen::Vector3d(0.375, 0.0, 0.05)).norm(), 1e-9);

  // Taken off a scale (below it, so no cover) into the box: hidden from the moment the hand is
  // over it, never seen again. The hand went away with nothing left over the spot: carried.
  Track taken;
  for (int frame = 0; frame < 100; ++frame)
    taken.push_back(frame < 25 ? std::optional<Pose>(at(0.0, 0.0, 0.05)) : std::nullopt);
  const Track scale(100, at(0.0, 0.0, 0.02));
  std::vector<NamedTrack> weighed{{"profile", taken}, {"scale", scale}};
  bridges = bridge_hand_occlusions(weighed, {{"hand", hand}}, 0.15, 0.01, 6, 30.0);
  ASSERT_EQ(bridges.size(), 1u);
  EXPECT_EQ(bridges[0], (OcclusionBridge{"profile", "hand", 25, 99}));
  EXPECT_LT((weighed[0].track[99]->position - Eigen::Vector3d(0.5, 0.0, 0.05)).norm(), 0.01);
}

TEST(OcclusionBridging, RobustAnalysisFindsAnActivityWhoseHeldObjectWasHiddenThroughout) {
  // A cup carried onto a tray, its marker covered from the grasp to the release.
  testing::ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("cup", -0.4, 0.0).place("tray", 0.4, 0.0);
  script.wait(30).move_to({"hand"}, "hand", -0.4, 0.0, 40).wait(15);
  script.move_to({"hand", "cup"}, "cup", 0.33, 0.0, 70).wait(40);
  script.move({"hand"}, 0.0, -0.4, 40).wait(30);
  PoseStream hidden;
  for (const auto& sample : script.pose_stream().samples) {
    if (sample.element == "cup" && sample.frame >= 75 && sample.frame < 200) continue;
    hidden.samples.push_back(sample);
  }
  const auto scene = testing::scene_of({"hand"}, {"cup", "tray"});
  const auto robust = analyze_demonstration(hidden, "hidden", scene, AnalysisParameters{});
  ASSERT_EQ(robust.segmentation.activities.size(), 1u);
  EXPECT_EQ(robust.segmentation.activities[0].object, "cup");
  ASSERT_EQ(robust.occlusion_bridges.size(), 1u);
  EXPECT_EQ(robust.occlusion_bridges[0].object, "cup");
  EXPECT_EQ(robust.occlusion_bridges[0].hand, "hand");

  // The paper's mode bridges nothing: with the cup gone there is nothing to program.
  AnalysisParameters paper;
  paper.mode = DetectionMode::kPaper;
  EXPECT_THROW((void)analyze_demonstration(hidden, "hidden", scene, paper), InvalidInputError);
}

}  // namespace
}  // namespace showme::analysis
