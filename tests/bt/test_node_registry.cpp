#include <gtest/gtest.h>

#include "cashier_example.hpp"
#include "showme/bt/node_registry.hpp"
#include "showme/bt/pose_text.hpp"
#include "showme/core/error.hpp"

namespace showme::bt {
namespace {

using testing::make_pose;

std::vector<std::string> port_names(const NodeModel& model) {
  std::vector<std::string> names;
  for (const auto& port : model.ports) {
    names.push_back(port.name);
  }
  return names;
}

TEST(NodeRegistry, DeclaresTheFiveActionNodesWithTheirPorts) {
  const auto& registry = default_node_registry();
  ASSERT_EQ(registry.models().size(), 5U);
  using Names = std::vector<std::string>;
  EXPECT_EQ(port_names(*registry.find("MoveTo")), (Names{"target", "object", "relative_pose"}));
  EXPECT_EQ(port_names(*registry.find("Grasp")), (Names{"object"}));
  EXPECT_EQ(port_names(*registry.find("Release")), (Names{"object"}));
  EXPECT_EQ(port_names(*registry.find("MovePattern")), (Names{"object", "target", "pattern"}));
  EXPECT_EQ(port_names(*registry.find("MoveAway")), (Names{"object", "release_pose"}));
  EXPECT_EQ(registry.find("Sequence"), nullptr);
  EXPECT_EQ(registry.model_for(PrimitiveType::kMovePattern).id, "MovePattern");
  for (const auto& model : registry.models()) {
    for (const auto& port : model.ports) {
      EXPECT_FALSE(port.description.empty()) << model.id << "." << port.name;
    }
  }
}

TEST(NodeRegistry, BuildsAndReadsEveryPrimitiveOfTheCashierPlan) {
  const auto& registry = default_node_registry();
  for (const auto& activity : testing::cashier_plan()) {
    for (const auto& primitive : activity.primitives) {
      const auto& model = registry.model_for(primitive.type);
      const TreeNode node = model.build(primitive);
      EXPECT_EQ(node.kind, model.id);
      EXPECT_EQ(model.read(node), primitive) << node.name;
    }
  }
}

TEST(NodeRegistry, NamesNodesAsSpecWritesPrimitives) {
  const auto& registry = default_node_registry();
  const auto activity = testing::cashier_activity();
  std::vector<std::string> names;
  for (const auto& primitive : activity.primitives) {
    names.push_back(registry.model_for(primitive.type).build(primitive).name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"move_to(bottle)", "grasp(bottle)", "move_to(scanner)",
                                             "move_pattern(bottle, scanner)", "move_to(bag)", "release(bottle)"}));
}

TEST(NodeRegistry, GraspApproachOmitsTheObjectPort) {
  const Pose pose = make_pose(0.1, 0.2, 0.3, 0.4, {0.0, 0.0, 1.0});
  const TreeNode node = default_node_registry().find("MoveTo")->build(testing::move_to("cup", "", pose));
  EXPECT_EQ(node.find_port("object"), nullptr);
  ASSERT_NE(node.find_port("relative_pose"), nullptr);
  EXPECT_EQ(*node.find_port("relative_pose"), format_pose(pose));
  EXPECT_EQ(*node.find_port("target"), "cup");
}

TEST(NodeRegistry, BuilderRejectsWhatItsNodeCannotCarry) {
  const auto& registry = default_node_registry();
  const Pose pose = make_pose(0.1, 0.2, 0.3, 0.4, {0.0, 0.0, 1.0});
  // A grasp with a pose would lose the pose in the tree.
  EXPECT_THROW(static_cast<void>(registry.find("Grasp")->build({PrimitiveType::kGrasp, "cup", "", pose, {}})),
               InvalidInputError);
  // move_to without the demonstrated transform cannot be executed.
  EXPECT_THROW(static_cast<void>(registry.find("MoveTo")->build({PrimitiveType::kMoveTo, "", "cup", std::nullopt, {}})),
               InvalidInputError);
  EXPECT_THROW(static_cast<void>(
                   registry.find("MovePattern")->build({PrimitiveType::kMovePattern, "cup", "tray", std::nullopt, {}})),
               InvalidInputError);
  EXPECT_THROW(static_cast<void>(registry.find("Release")->build({PrimitiveType::kGrasp, "cup", "", std::nullopt, {}})),
               InvalidInputError);
}

TEST(NodeRegistry, ReaderRejectsUnknownMissingAndMalformedPorts) {
  const auto& model = *default_node_registry().find("MoveAway");
  TreeNode node{"MoveAway", "", {{"object", "cup"}, {"release_pose", "0;0;0;0;0;0;1"}}, {}};
  EXPECT_NO_THROW(static_cast<void>(model.read(node)));
  auto unknown = node;
  unknown.ports.push_back({"speed", "1"});
  EXPECT_THROW(static_cast<void>(model.read(unknown)), InvalidInputError);
  auto missing = node;
  missing.ports.pop_back();
  EXPECT_THROW(static_cast<void>(model.read(missing)), InvalidInputError);
  auto malformed = node;
  malformed.ports.back().value = "0;0;0";
  EXPECT_THROW(static_cast<void>(model.read(malformed)), InvalidInputError);
  auto twice = node;
  twice.ports.push_back({"object", "cup"});
  EXPECT_THROW(static_cast<void>(model.read(twice)), InvalidInputError);
}

TEST(NodeRegistry, RefusesDuplicateRegistrations) {
  NodeRegistry registry;
  registry.register_node(make_primitive_node_model(
      "Grasp", PrimitiveType::kGrasp, {{"object", PortType::kObjectName, "held", true, PrimitiveField::kObject}}));
  EXPECT_THROW(registry.register_node(make_primitive_node_model("Grasp", PrimitiveType::kRelease, {})), Error);
  EXPECT_THROW(registry.register_node(make_primitive_node_model("Pick", PrimitiveType::kGrasp, {})), Error);
  EXPECT_THROW(static_cast<void>(registry.model_for(PrimitiveType::kMoveTo)), InvalidInputError);
  // A pose port cannot carry an object name.
  EXPECT_THROW(static_cast<void>(make_primitive_node_model(
                   "Bad", PrimitiveType::kMoveTo, {{"object", PortType::kPose, "", true, PrimitiveField::kObject}})),
               Error);
}

}  // namespace
}  // namespace showme::bt
