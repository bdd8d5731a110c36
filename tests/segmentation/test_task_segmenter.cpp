// Segmentation and primitives (docs/algorithm.md, "Segmentation") on the paper's worked examples,
// scripted: each test asserts the full primitive list of every activity, in order.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "scripted_demonstration.hpp"
#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/bt/activity_tree.hpp"
#include "showme/bt/behavior_tree_xml.hpp"
#include "showme/segmentation/task_segmenter.hpp"

namespace showme::testing {
namespace {

using Primitives = std::vector<std::string>;

std::vector<Primitives> primitives_of(const Segmentation& segmentation) {
  std::vector<Primitives> activities;
  for (const auto& activity : segmentation.activities) {
    Primitives primitives;
    for (const auto& primitive : activity.primitives) primitives.push_back(primitive_notation(primitive));
    activities.push_back(primitives);
  }
  return activities;
}

std::string printed(const Segmentation& segmentation) {
  std::string text;
  for (const auto& activity : segmentation.activities) {
    text += fmt::format("activity {}-{} {} {}:\n", activity.start_frame, activity.end_frame, activity.hand,
                        activity.object);
    for (const auto& unit : activity.units) {
      text += fmt::format("  unit {}-{} {} {} bg={} complexity={}\n", unit.start_frame, unit.end_frame,
                          unit.kind == UnitKind::kHOO ? "HOO" : "HO", unit.object, unit.background.value_or("-"),
                          unit.complexity);
    }
    for (const auto& primitive : activity.primitives) text += "  " + primitive_notation(primitive) + "\n";
  }
  return text;
}

Segmentation segment(const ScriptedDemonstration& script, const SceneDescription& scene) {
  return analysis::analyze_demonstration(script.pose_stream(), "scripted", scene, analysis::AnalysisParameters{})
      .segmentation;
}

TEST(TaskSegmenter, TwoCupsPutOnATrayAreTwoActivities) {
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("tray", 0.0, 0.0).place("cup_1", -0.45, 0.0).place("cup_2", 0.45, 0.0);
  script.wait(30).move_to({"hand"}, "hand", -0.45, 0.0, 40).wait(15);
  script.move_to({"hand", "cup_1"}, "cup_1", -0.07, 0.0, 60).wait(40);
  script.move({"hand"}, 0.0, -0.4, 40).wait(20).move_to({"hand"}, "hand", 0.45, 0.0, 50).wait(15);
  script.move_to({"hand", "cup_2"}, "cup_2", 0.07, 0.0, 60).wait(40);
  script.move({"hand"}, 0.0, -0.4, 40).wait(30);
  const auto segmentation = segment(script, scene_of({"hand"}, {"tray", "cup_1", "cup_2"}));
  EXPECT_EQ(primitives_of(segmentation),
            (std::vector<Primitives>{{"move_to(cup_1)", "grasp(cup_1)", "move_to(cup_1, tray)", "release(cup_1)"},
                                     {"move_to(cup_2)", "grasp(cup_2)", "move_to(cup_2, tray)", "release(cup_2)"}}))
      << printed(segmentation);
}

TEST(TaskSegmenter, WeighAndBoxIsTwoActivitiesOfOneObjectAndThePassedObjectIsFilteredOut) {
  // The profile lies beside a drill it is carried away from (a temporary OO), goes onto the scale,
  // is let go, then is taken from the scale into the box beside the profiles already there.
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("profile", 0.0, 0.0).place("drill", 0.1, 0.0);
  script.place("scale", -0.45, 0.2)
      .place("box", 0.45, 0.3)
      .place("profile_b1", 0.55, 0.42)
      .place("profile_b2", 0.55, 0.18);
  script.wait(30).move_to({"hand"}, "hand", 0.0, 0.0, 40).wait(15);
  script.move_to({"hand", "profile"}, "profile", -0.45, 0.22, 60).wait(40);
  script.move({"hand"}, 0.0, -0.35, 30).wait(30).move({"hand"}, 0.0, 0.35, 30).wait(15);
  script.move_to({"hand", "profile"}, "profile", 0.42, 0.3, 75).wait(40);
  script.move({"hand"}, 0.0, -0.5, 40).wait(30);
  const auto result = analysis::analyze_demonstration(
      script.pose_stream(), "scripted",
      scene_of({"hand"}, {"profile", "drill", "scale", "box", "profile_b1", "profile_b2"}),
      analysis::AnalysisParameters{});
  const auto& segmentation = result.segmentation;
  // The drill and then the scale were temporary OOs in the graphs, and are gone from the plan.
  for (const char* passed : {"drill", "scale"}) {
    EXPECT_TRUE(std::any_of(result.scene_graphs.begin(), result.scene_graphs.end(), [&](const SceneGraph& graph) {
      return graph.oo && graph.oo->target == passed && graph.oo->type == OoType::kTemporary;
    })) << passed;
  }
  EXPECT_EQ(
      primitives_of(segmentation),
      (std::vector<Primitives>{{"move_to(profile)", "grasp(profile)", "move_to(profile, scale)", "release(profile)"},
                               {"move_to(profile)", "grasp(profile)", "move_to(profile, box)", "release(profile)"}}))
      << printed(segmentation);
}

TEST(TaskSegmenter, CashierScansABottleAndBagsIt) {
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("bottle", 0.4, 0.0).place("scanner", 0.0, 0.2).place("bag", -0.5, 0.1);
  script.wait(30).move_to({"hand"}, "hand", 0.4, 0.0, 40).wait(15);
  script.move_to({"hand", "bottle"}, "bottle", 0.08, 0.2, 50);
  script.strokes({"hand", "bottle"}, -0.16, 0.0, 3, 15);
  script.move_to({"hand", "bottle"}, "bottle", -0.5, 0.12, 60).wait(40);
  script.move({"hand"}, 0.0, -0.5, 40).wait(30);
  const auto result =
      analysis::analyze_demonstration(script.pose_stream(), "scripted",
                                      scene_of({"hand"}, {"bottle", "scanner", "bag"}), analysis::AnalysisParameters{});
  const auto& segmentation = result.segmentation;
  EXPECT_EQ(primitives_of(segmentation),
            (std::vector<Primitives>{{"move_to(bottle)", "grasp(bottle)", "move_to(bottle, scanner)",
                                      "move_pattern(bottle, scanner)", "move_to(bottle, bag)", "release(bottle)"}}))
      << printed(segmentation);
  // task.xml reads back, through the loader, to exactly the plan's primitives and poses.
  const auto tree = bt::load_behavior_tree(result.task_plan.behavior_tree_xml, "task.xml");
  EXPECT_EQ(bt::activities_of(tree), result.task_plan.activities);
}

TEST(TaskSegmenter, WipingASurfaceBackAndForthIsComplex) {
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("sponge", 0.4, -0.1).place("cooker", 0.0, 0.2);
  script.wait(30).move_to({"hand"}, "hand", 0.4, -0.1, 40).wait(15);
  script.move_to({"hand", "sponge"}, "sponge", 0.05, 0.2, 50);
  script.strokes({"hand", "sponge"}, -0.1, 0.0, 4, 12).strokes({"hand", "sponge"}, 0.0, 0.06, 2, 10);
  script.move_to({"hand", "sponge"}, "sponge", 0.5, -0.3, 60).wait(40);
  script.move({"hand"}, 0.0, -0.3, 40).wait(30);
  const auto segmentation = segment(script, scene_of({"hand"}, {"sponge", "cooker"}));
  ASSERT_EQ(segmentation.activities.size(), 1u) << printed(segmentation);
  const auto& units = segmentation.activities.front().units;
  const auto wiping =
      std::find_if(units.begin(), units.end(), [](const InteractionUnit& unit) { return unit.kind == UnitKind::kHOO; });
  ASSERT_NE(wiping, units.end()) << printed(segmentation);
  EXPECT_TRUE(wiping->complexity) << printed(segmentation);
  EXPECT_EQ(primitives_of(segmentation),
            (std::vector<Primitives>{{"move_to(sponge)", "grasp(sponge)", "move_to(sponge, cooker)",
                                      "move_pattern(sponge, cooker)", "move_away(sponge)", "release(sponge)"}}))
      << printed(segmentation);
}

namespace graphs {

std::optional<SceneGraph> graph(std::uint64_t frame, bool with_tray, HoType type, double mi) {
  SceneGraph graph;
  graph.hand = "hand";
  graph.frame = frame;
  graph.topology = with_tray ? Topology::kC : Topology::kA;
  graph.nodes = {{"hand", NodeKind::kHand, {}, {}}, {"cup", NodeKind::kObject, {}, {}}};
  if (with_tray) {
    graph.nodes.push_back({"tray", NodeKind::kObject, {}, {}});
    graph.oo = OoEdge{"cup", "tray", OoType::kSignificant};
  }
  graph.ho = {"hand", "cup", type, mi};
  return graph;
}

// A cup carried to a tray: 20 frames HO, then `manipulation` HOO frames, then `letting_go`
// contact-only HOO frames, idle around it. MI_ho of the HOO frames comes from the two lists.
segmentation::HandGraphs placement(const std::vector<double>& manipulation, const std::vector<double>& letting_go) {
  segmentation::HandGraphs hand{"hand", {}};
  hand.graphs.resize(10);
  for (int i = 0; i < 20; ++i) hand.graphs.push_back(graph(hand.graphs.size(), false, HoType::kManipulation, 2.0));
  for (const double mi : manipulation)
    hand.graphs.push_back(graph(hand.graphs.size(), true, HoType::kManipulation, mi));
  for (const double mi : letting_go) hand.graphs.push_back(graph(hand.graphs.size(), true, HoType::kContactOnly, mi));
  hand.graphs.resize(hand.graphs.size() + 10);
  return hand;
}

std::vector<double> ramp(double from, double to, int frames) {
  std::vector<double> values;
  for (int i = 0; i < frames; ++i) values.push_back(from + (to - from) * i / (frames - 1));
  return values;
}

std::vector<Primitives> segmented(const segmentation::HandGraphs& hand, bool over_manipulation_only) {
  segmentation::SegmentationParameters parameters;
  parameters.complexity_over_manipulation_only = over_manipulation_only;
  const segmentation::PoseLookup still = [](const std::string&, std::uint64_t) { return std::optional<Pose>(Pose{}); };
  return primitives_of(segmentation::segment_demonstration({hand}, still, parameters));
}

}  // namespace graphs

TEST(TaskSegmenter, MiRisingWhileTheHandLetsGoIsNoPatternWhenComplexityIsJudgedOverManipulation) {
  // MI_ho falls as the cup is set down, then rises 0.5 bit while the hand moves off the resting cup.
  const auto hand = graphs::placement(graphs::ramp(2.0, 0.3, 30), graphs::ramp(0.3, 0.8, 20));
  const Primitives placed{"move_to(cup)", "grasp(cup)", "move_to(cup, tray)", "release(cup)"};
  const Primitives patterned{"move_to(cup)", "grasp(cup)", "move_to(cup, tray)", "move_pattern(cup, tray)",
                             "release(cup)"};
  EXPECT_EQ(graphs::segmented(hand, true), (std::vector<Primitives>{placed}));
  // The paper's rule looks at the whole unit, the rise included.
  EXPECT_EQ(graphs::segmented(hand, false), (std::vector<Primitives>{patterned}));
}

TEST(TaskSegmenter, StrokesWhileManipulatingStayComplexWhenComplexityIsJudgedOverManipulation) {
  std::vector<double> strokes;
  for (int i = 0; i < 60; ++i) strokes.push_back(1.5 + 0.6 * std::sin(i * 0.3));
  const auto hand = graphs::placement(strokes, graphs::ramp(0.8, 0.3, 10));
  const Primitives patterned{"move_to(cup)", "grasp(cup)", "move_to(cup, tray)", "move_pattern(cup, tray)",
                             "release(cup)"};
  EXPECT_EQ(graphs::segmented(hand, true), (std::vector<Primitives>{patterned}));
  EXPECT_EQ(graphs::segmented(hand, false), (std::vector<Primitives>{patterned}));
}

TEST(TaskSegmenter, AMomentOfAnotherHeldObjectBesideAUnitIsAFlicker) {
  // The hand takes a tray with a cup on it: for three frames the cup, moving with it, is taken as
  // the held object, then the tray for forty. One activity, the tray's.
  segmentation::HandGraphs hand{"hand", {}};
  hand.graphs.resize(10);
  for (int i = 0; i < 43; ++i) {
    auto graph = graphs::graph(hand.graphs.size(), false, HoType::kManipulation, 2.0);
    if (i >= 3) {
      graph->nodes[1].name = "tray";
      graph->ho.target = "tray";
    }
    hand.graphs.push_back(graph);
  }
  hand.graphs.resize(hand.graphs.size() + 10);
  segmentation::SegmentationParameters parameters;
  parameters.minimum_unit_frames = 10;
  const segmentation::PoseLookup still = [](const std::string&, std::uint64_t) { return std::optional<Pose>(Pose{}); };
  const auto segmentation = segmentation::segment_demonstration({hand}, still, parameters);
  ASSERT_EQ(segmentation.activities.size(), 1u) << printed(segmentation);
  EXPECT_EQ(segmentation.activities[0].object, "tray");
  EXPECT_EQ(segmentation.activities[0].start_frame, 13u);
  // Without the flicker rule (the paper's mode) the cup's three frames are an activity of their own.
  parameters.minimum_unit_frames = 0;
  EXPECT_EQ(segmentation::segment_demonstration({hand}, still, parameters).activities.size(), 2u);
}

}  // namespace
}  // namespace showme::testing
