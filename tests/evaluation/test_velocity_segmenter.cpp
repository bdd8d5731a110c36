// The velocity baseline on scripted demonstrations: manipulation while hand and object move
// together, contact-only while both are still, placements found from the held object slowing
// near a background object, and the same primitives as showme on the paper's examples.
#include <gtest/gtest.h>

#include "scripted_demonstration.hpp"
#include "showme/core/error.hpp"
#include "showme/evaluation/segmentation_comparison.hpp"
#include "showme/evaluation/velocity_segmenter.hpp"

namespace showme::testing {
namespace {

using evaluation::analyze_by_velocity;

std::vector<std::vector<std::string>> primitives_of(const Segmentation& segmentation) {
  std::vector<std::vector<std::string>> activities;
  for (const auto& activity : segmentation.activities) {
    std::vector<std::string> primitives;
    for (const auto& primitive : activity.primitives) primitives.push_back(evaluation::describe_primitive(primitive));
    activities.push_back(primitives);
  }
  return activities;
}

TEST(VelocitySegmenter, CarryingACupIsManipulationThenContactOnlyThenNothing) {
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("cup", 0.0, 0.0);
  script.wait(30).move_to({"hand"}, "hand", 0.0, 0.0, 40).wait(15);  // reach: the cup does not move
  const int carry_start = script.frames();
  script.move({"hand", "cup"}, 0.4, 0.0, 60);
  const int carry_end = script.frames();
  script.wait(30).move({"hand"}, 0.0, -0.4, 40).wait(30);
  const auto analysis = analyze_by_velocity(script.pose_stream(), scene_of({"hand"}, {"cup"}));
  ASSERT_EQ(analysis.hands.size(), 1u);
  const auto& graphs = analysis.hands[0].graphs;
  int manipulation = 0;
  int contact_only = 0;
  for (int frame = 0; frame < script.frames(); ++frame) {
    const auto& graph = graphs[static_cast<std::size_t>(frame)];
    if (!graph) continue;
    EXPECT_EQ(graph->ho.target, "cup");
    EXPECT_GE(frame, carry_start - 10) << "no HO before the cup moves";
    if (graph->ho.type == HoType::kManipulation) {
      ++manipulation;
      EXPECT_LT(frame, carry_end);
    } else {
      ++contact_only;
      EXPECT_GT(frame, carry_start + 20);
    }
  }
  const int frame_mid = (carry_start + carry_end) / 2;
  ASSERT_TRUE(graphs[static_cast<std::size_t>(frame_mid)]);
  EXPECT_EQ(graphs[static_cast<std::size_t>(frame_mid)]->ho.type, HoType::kManipulation);
  EXPECT_GT(manipulation, 25);  // the middle of the 60-frame carry, where both move faster than v_move
  EXPECT_GT(contact_only, 20);
  EXPECT_EQ(primitives_of(analysis.segmentation),
            (std::vector<std::vector<std::string>>{{"move_to(cup)", "grasp(cup)", "move_away(cup)", "release(cup)"}}));
}

TEST(VelocitySegmenter, TwoCupsPutOnATrayAreTwoPlacements) {
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("tray", 0.0, 0.0).place("cup_1", -0.45, 0.0).place("cup_2", 0.45, 0.0);
  script.wait(30).move_to({"hand"}, "hand", -0.45, 0.0, 40).wait(15);
  script.move_to({"hand", "cup_1"}, "cup_1", -0.07, 0.0, 60).wait(40);
  script.move({"hand"}, 0.0, -0.4, 40).wait(20).move_to({"hand"}, "hand", 0.45, 0.0, 50).wait(15);
  script.move_to({"hand", "cup_2"}, "cup_2", 0.07, 0.0, 60).wait(40);
  script.move({"hand"}, 0.0, -0.4, 40).wait(30);
  const auto analysis = analyze_by_velocity(script.pose_stream(), scene_of({"hand"}, {"tray", "cup_1", "cup_2"}));
  EXPECT_EQ(primitives_of(analysis.segmentation),
            (std::vector<std::vector<std::string>>{
                {"move_to(cup_1)", "grasp(cup_1)", "move_to(cup_1, tray)", "release(cup_1)"},
                {"move_to(cup_2)", "grasp(cup_2)", "move_to(cup_2, tray)", "release(cup_2)"}}));
}

TEST(VelocitySegmenter, ATrayCarriedWithItsCupsIsAMovingUnity) {
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("tray", 0.0, 0.0).place("cup_1", -0.06, 0.0).place("cup_2", 0.06, 0.0);
  script.wait(30).move_to({"hand"}, "hand", 0.0, -0.05, 40).wait(15);
  script.move({"hand", "tray", "cup_1", "cup_2"}, 0.0, 0.4, 60).wait(30);
  script.move({"hand"}, 0.0, -0.4, 40).wait(30);
  const auto analysis = analyze_by_velocity(script.pose_stream(), scene_of({"hand"}, {"tray", "cup_1", "cup_2"}));
  bool unity = false;
  for (const auto& graph : analysis.hands[0].graphs) {
    if (graph && graph->topology == Topology::kB) {
      unity = true;
      EXPECT_EQ(graph->nodes.at(1).members, (std::vector<std::string>{"tray", "cup_1", "cup_2"}));
    }
  }
  EXPECT_TRUE(unity);
  ASSERT_EQ(analysis.segmentation.activities.size(), 1u);
  EXPECT_EQ(analysis.segmentation.activities[0].object, "tray");
}

TEST(VelocitySegmenter, NothingMovedIsAnEmptySegmentation) {
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("cup", 0.3, 0.0).wait(100).move({"hand"}, 0.2, 0.2, 40).wait(30);
  const auto analysis = analyze_by_velocity(script.pose_stream(), scene_of({"hand"}, {"cup"}));
  EXPECT_TRUE(analysis.segmentation.activities.empty());
  EXPECT_EQ(analysis.segmentation.frames, static_cast<std::uint64_t>(script.frames()));
}

TEST(VelocitySegmenter, UnusableParametersAreRefused) {
  evaluation::VelocityParameters parameters;
  parameters.relative_speed = 0.0;
  EXPECT_THROW(parameters.validate(), InvalidInputError);
  parameters = {};
  parameters.smoothing_half_window = 0;
  EXPECT_THROW(parameters.validate(), InvalidInputError);
}

}  // namespace
}  // namespace showme::testing
