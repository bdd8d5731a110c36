// The scene-graph rules (docs/algorithm.md, "Scene graphs") on scripted demonstrations, one per
// case. Positions in metres on the table plane; the hand marker rides 8 cm above what it holds.
#include <gtest/gtest.h>

#include "scene_graph_runs.hpp"

namespace showme::testing {
namespace {

using Situations = std::vector<std::string>;

std::vector<std::optional<SceneGraph>> graphs_for(const ScriptedDemonstration& script, const SceneDescription& scene) {
  return scene::build_scene_graphs(signals_of(script, scene), 0, scene::SceneGraphParameters{});
}

std::string printed(const std::vector<std::optional<SceneGraph>>& graphs) {
  return fmt::format("{}", fmt::join(runs_of(graphs), " | "));
}

// Reach the cup, carry it 40 cm, hold it there, leave.
ScriptedDemonstration move_a_cup() {
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("cup", 0.3, 0.0);
  script.wait(30).move_to({"hand"}, "hand", 0.3, 0.0, 40).wait(15);
  script.move({"hand", "cup"}, -0.4, 0.1, 45).wait(40);
  script.move({"hand"}, 0.0, -0.5, 40).wait(30);
  return script;
}

TEST(SceneGraphBuilder, CarryingIsManipulationAndHoldingStillAfterwardsIsContactOnly) {
  const auto graphs = graphs_for(move_a_cup(), scene_of({"hand"}, {"cup"}));
  EXPECT_EQ(situations_of(graphs), (Situations{"none", "A hand>cup manipulation", "A hand>cup contact-only", "none"}))
      << printed(graphs);
}

TEST(SceneGraphBuilder, HandRestingNearAnObjectItNeverMovesMakesNoGraph) {
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("cup", 0.3, 0.0);
  script.wait(30).move_to({"hand"}, "hand", 0.32, 0.02, 40).wait(60).move({"hand"}, 0.05, 0.03, 20).wait(40);
  script.move({"hand"}, -0.3, -0.5, 40).wait(30);
  const auto graphs = graphs_for(script, scene_of({"hand"}, {"cup"}));
  EXPECT_EQ(situations_of(graphs), (Situations{"none"})) << printed(graphs);
}

TEST(SceneGraphBuilder, ContactOnlyNeverComesBeforeAManipulation) {
  // The hand rests on the cup for two seconds before it carries it: no graph until the carry.
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("cup", 0.3, 0.0);
  script.wait(30).move_to({"hand"}, "hand", 0.3, 0.0, 40).wait(60);
  script.move({"hand", "cup"}, -0.4, 0.1, 45).wait(40).move({"hand"}, 0.0, -0.5, 40).wait(30);
  const auto graphs = graphs_for(script, scene_of({"hand"}, {"cup"}));
  const auto situations = situations_of(graphs);
  ASSERT_GE(situations.size(), 2u) << printed(graphs);
  EXPECT_EQ(situations[0], "none");
  EXPECT_EQ(situations[1], "A hand>cup manipulation") << printed(graphs);
}

TEST(SceneGraphBuilder, TrayCarryingTwoCupsIsAUnityAndSetDownByTheCounterItIsTopologyD) {
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("tray", 0.0, 0.0).place("cup_1", -0.07, 0.04).place("cup_2", 0.07, 0.04);
  script.place("counter", -0.6, 0.45);
  script.wait(30).move_to({"hand"}, "hand", 0.0, -0.06, 40).wait(15);
  script.move({"hand", "tray", "cup_1", "cup_2"}, -0.5, 0.3, 60).wait(40);
  script.move({"hand"}, 0.3, -0.5, 40).wait(30);
  const auto graphs = graphs_for(script, scene_of({"hand"}, {"tray", "cup_1", "cup_2", "counter"}));
  const auto situations = situations_of(graphs);
  EXPECT_NE(std::find(situations.begin(), situations.end(), "B hand>tray+cup_1+cup_2 manipulation"), situations.end())
      << printed(graphs);
  EXPECT_NE(std::find_if(situations.begin(), situations.end(),
                         [](const std::string& s) {
                           return s.rfind("D hand>tray+cup_1+cup_2", 0) == 0 && s.ends_with(">counter significant");
                         }),
            situations.end())
      << printed(graphs);
  // The unity node carries its members, held object first.
  for (const auto& graph : graphs) {
    if (graph && graph->topology == Topology::kB) {
      EXPECT_EQ(graph->nodes.at(1).members, (std::vector<std::string>{"tray", "cup_1", "cup_2"}));
      break;
    }
  }
}

TEST(SceneGraphBuilder, ObjectPutDownBesideAnotherIsASignificantStaticOO) {
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("cup", 0.3, 0.0).place("tray", -0.3, 0.1);
  script.wait(30).move_to({"hand"}, "hand", 0.3, 0.0, 40).wait(15);
  script.move_to({"hand", "cup"}, "cup", -0.24, 0.1, 60).wait(40);
  script.move({"hand"}, 0.0, -0.5, 40).wait(30);
  const auto graphs = graphs_for(script, scene_of({"hand"}, {"cup", "tray"}));
  const auto situations = situations_of(graphs);
  ASSERT_GE(situations.size(), 3u) << printed(graphs);
  EXPECT_EQ(situations.front(), "none");
  EXPECT_EQ(situations.back(), "none");
  EXPECT_NE(std::find(situations.begin(), situations.end(), "C hand>cup contact-only >tray significant"),
            situations.end())
      << printed(graphs);
  EXPECT_EQ(std::find(situations.begin(), situations.end(), "C hand>cup contact-only >tray temporary"),
            situations.end())
      << printed(graphs);
}

TEST(SceneGraphBuilder, ObjectCarriedAwayFromAnotherIsATemporaryStaticOO) {
  // Grasped right beside the box and carried away: the distance grows fast, h_d does not fall.
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("cup", 0.1, 0.0).place("box", 0.0, 0.0);
  script.wait(30).move_to({"hand"}, "hand", 0.1, 0.0, 40).wait(15);
  script.move({"hand", "cup"}, 0.5, 0.0, 30).wait(40);
  script.move({"hand"}, 0.0, -0.5, 40).wait(30);
  const auto graphs = graphs_for(script, scene_of({"hand"}, {"cup", "box"}));
  const auto situations = situations_of(graphs);
  EXPECT_NE(std::find(situations.begin(), situations.end(), "C hand>cup manipulation >box temporary"), situations.end())
      << printed(graphs);
  for (const auto& situation : situations) EXPECT_FALSE(situation.ends_with(">box significant")) << printed(graphs);
}

TEST(SceneGraphBuilder, SignificantOOCanStartTemporary) {
  // The cup is picked up beside the tray, lifted away a little, then brought back and set down.
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("cup", 0.12, 0.0).place("tray", 0.0, 0.0);
  script.wait(30).move_to({"hand"}, "hand", 0.12, 0.0, 40).wait(15);
  script.move({"hand", "cup"}, 0.06, 0.0, 12).move({"hand", "cup"}, -0.1, 0.03, 50).wait(40);
  script.move({"hand"}, 0.0, -0.5, 40).wait(30);
  const auto graphs = graphs_for(script, scene_of({"hand"}, {"cup", "tray"}));
  const auto situations = situations_of(graphs);
  const auto temporary = std::find(situations.begin(), situations.end(), "C hand>cup manipulation >tray temporary");
  ASSERT_NE(temporary, situations.end()) << printed(graphs);
  EXPECT_NE(
      std::find_if(temporary, situations.end(), [](const std::string& s) { return s.ends_with(">tray significant"); }),
      situations.end())
      << printed(graphs);
}

}  // namespace
}  // namespace showme::testing
