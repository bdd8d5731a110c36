#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include "cashier_example.hpp"
#include "showme/bt/activity_tree.hpp"
#include "showme/bt/behavior_tree_xml.hpp"
#include "showme/bt/pose_text.hpp"
#include "showme/core/error.hpp"

namespace showme::bt {
namespace {

using tinyxml2::XMLElement;

std::vector<const XMLElement*> children_named(const XMLElement& parent, const char* name) {
  std::vector<const XMLElement*> found;
  for (const auto* child = parent.FirstChildElement(name); child != nullptr; child = child->NextSiblingElement(name)) {
    found.push_back(child);
  }
  return found;
}

// Walks the written XML independently of the library's loader: what BT.CPP and Groot2 require.
class WrittenXml : public ::testing::Test {
 protected:
  void SetUp() override {
    xml_ = to_xml(build_behavior_tree(testing::cashier_plan(), "cashier"));
    ASSERT_EQ(document_.Parse(xml_.c_str()), tinyxml2::XML_SUCCESS) << xml_;
    root_ = document_.RootElement();
    ASSERT_NE(root_, nullptr);
  }

  std::string xml_;
  tinyxml2::XMLDocument document_;
  const XMLElement* root_{nullptr};
};

TEST_F(WrittenXml, RootIsBtcppFormat4WithTheMainTree) {
  EXPECT_STREQ(root_->Name(), "root");
  ASSERT_NE(root_->Attribute("BTCPP_format"), nullptr);
  EXPECT_STREQ(root_->Attribute("BTCPP_format"), "4");
  const auto trees = children_named(*root_, "BehaviorTree");
  ASSERT_EQ(trees.size(), 1U);
  EXPECT_STREQ(trees[0]->Attribute("ID"), "cashier");
  EXPECT_STREQ(root_->Attribute("main_tree_to_execute"), "cashier");
}

// BT.CPP's XSD makes every port without a default a required attribute: MoveTo's optional
// `object` needs one, or every file that omits it fails validation.
TEST_F(WrittenXml, DeclaresOnlyTheOptionalPortsWithAnEmptyDefault) {
  const auto models = children_named(*root_, "TreeNodesModel");
  ASSERT_EQ(models.size(), 1U);
  std::set<std::string> with_default;
  for (const auto* action = models[0]->FirstChildElement(); action != nullptr; action = action->NextSiblingElement()) {
    for (const auto* port = action->FirstChildElement(); port != nullptr; port = port->NextSiblingElement()) {
      if (const char* value = port->Attribute("default"); value != nullptr) {
        EXPECT_STREQ(value, "");
        with_default.insert(std::string(action->Attribute("ID")) + "." + port->Attribute("name"));
      }
    }
  }
  EXPECT_EQ(with_default, (std::set<std::string>{"MoveTo.object"}));
}

TEST_F(WrittenXml, HasExactlyOneTreeNodesModelDeclaringEveryNodeUsedAndItsPorts) {
  const auto models = children_named(*root_, "TreeNodesModel");
  ASSERT_EQ(models.size(), 1U);
  std::map<std::string, std::set<std::string>> declared;
  for (const auto* action = models[0]->FirstChildElement(); action != nullptr; action = action->NextSiblingElement()) {
    EXPECT_STREQ(action->Name(), "Action");
    ASSERT_NE(action->Attribute("ID"), nullptr);
    auto& ports = declared[action->Attribute("ID")];
    for (const auto* port = action->FirstChildElement(); port != nullptr; port = port->NextSiblingElement()) {
      EXPECT_STREQ(port->Name(), "input_port");
      ASSERT_NE(port->Attribute("name"), nullptr);
      EXPECT_NE(port->Attribute("type"), nullptr);
      EXPECT_NE(port->GetText(), nullptr) << "port without a description";
      ports.insert(port->Attribute("name"));
    }
  }
  for (const char* id : {"MoveTo", "Grasp", "Release", "MovePattern", "MoveAway"}) {
    EXPECT_EQ(declared.count(id), 1U) << id;
  }

  std::set<std::string> used;
  int actions = 0;
  const auto walk = [&](const auto& self, const XMLElement& element) -> void {
    const std::string kind = element.Name();
    if (kind == "Sequence") {
      EXPECT_NE(element.FirstChildElement(), nullptr) << "empty Sequence";
      for (const auto* attribute = element.FirstAttribute(); attribute != nullptr; attribute = attribute->Next()) {
        EXPECT_STREQ(attribute->Name(), "name") << "Sequence takes no ports";
      }
    } else {
      ++actions;
      used.insert(kind);
      ASSERT_EQ(declared.count(kind), 1U) << kind << " used but not declared";
      for (const auto* attribute = element.FirstAttribute(); attribute != nullptr; attribute = attribute->Next()) {
        const std::string name = attribute->Name();
        EXPECT_TRUE(name == "name" || declared[kind].count(name) == 1) << kind << " has undeclared port " << name;
      }
    }
    for (const auto* child = element.FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
      self(self, *child);
    }
  };
  const auto* tree = root_->FirstChildElement("BehaviorTree");
  ASSERT_NE(tree->FirstChildElement(), nullptr);
  walk(walk, *tree->FirstChildElement());
  EXPECT_EQ(actions, 10);
  EXPECT_EQ(used, (std::set<std::string>{"MoveTo", "Grasp", "Release", "MovePattern", "MoveAway"}));
}

TEST_F(WrittenXml, NodesAreElementsNamedByTheirIdWithPortsAsAttributes) {
  const auto* sequence = root_->FirstChildElement("BehaviorTree")->FirstChildElement();
  ASSERT_STREQ(sequence->Name(), "Sequence");
  const auto* activity = sequence->FirstChildElement();
  ASSERT_STREQ(activity->Name(), "Sequence");
  EXPECT_STREQ(activity->Attribute("name"), "activity_1(right_hand, bottle)");
  const auto* move_to = activity->FirstChildElement();
  ASSERT_STREQ(move_to->Name(), "MoveTo");
  EXPECT_STREQ(move_to->Attribute("name"), "move_to(bottle)");
  EXPECT_STREQ(move_to->Attribute("target"), "bottle");
  EXPECT_EQ(move_to->Attribute("object"), nullptr);
  const Pose expected = *testing::cashier_activity().primitives[0].relative_pose;
  ASSERT_NE(move_to->Attribute("relative_pose"), nullptr);
  EXPECT_EQ(parse_pose(move_to->Attribute("relative_pose")), expected);
}

TEST(BehaviorTreeXml, RoundTripGivesTheIdenticalTreeAndPlan) {
  const auto plan = testing::cashier_plan();
  const BehaviorTree tree = build_behavior_tree(plan);
  const std::string xml = to_xml(tree);
  const BehaviorTree loaded = load_behavior_tree(xml, "task.xml");
  EXPECT_EQ(loaded, tree);
  // Exact poses: operator== on Pose compares all seven doubles bit for bit (up to -0 == 0).
  EXPECT_EQ(activities_of(loaded), plan);
  EXPECT_EQ(to_xml(loaded), xml);
}

TEST(BehaviorTreeXml, FileVariantReadsWhatWasWritten) {
  const auto tree = build_behavior_tree(testing::cashier_plan());
  // Another test process may run at the same time: a name of its own.
  const auto path =
      std::filesystem::temp_directory_path() / ("showme_bt_test_" + std::to_string(std::random_device{}()) + ".xml");
  {
    std::ofstream file(path);
    file << to_xml(tree);
  }
  EXPECT_EQ(load_behavior_tree_file(path), tree);
  std::filesystem::remove(path);
  EXPECT_THROW(static_cast<void>(load_behavior_tree_file(path)), InvalidInputError);
}

TEST(BehaviorTreeXml, EscapesNamesThatAreNotPlainText) {
  auto plan = testing::cashier_plan();
  plan[0].object = "bottle \"<&>\"";
  for (auto& primitive : plan[0].primitives) {
    if (primitive.object == "bottle") {
      primitive.object = plan[0].object;
    }
    if (primitive.target == "bottle") {
      primitive.target = plan[0].object;
    }
  }
  const auto tree = build_behavior_tree(plan);
  EXPECT_EQ(load_behavior_tree(to_xml(tree), "task.xml"), tree);
}

TEST(BehaviorTreeXml, RefusesToWriteATreeTheLoaderWouldReject) {
  auto tree = build_behavior_tree(testing::cashier_plan());
  auto unknown_node = tree;
  unknown_node.root.children[0].children[0].kind = "Wave";
  EXPECT_THROW(static_cast<void>(to_xml(unknown_node)), InvalidInputError);
  auto unknown_port = tree;
  unknown_port.root.children[0].children[1].ports.push_back({"speed", "1"});
  EXPECT_THROW(static_cast<void>(to_xml(unknown_port)), InvalidInputError);
  auto bad_pose = tree;
  bad_pose.root.children[0].children[0].ports.back().value = "1;2";
  EXPECT_THROW(static_cast<void>(to_xml(bad_pose)), InvalidInputError);
  auto empty_sequence = tree;
  empty_sequence.root.children[1].children.clear();
  EXPECT_THROW(static_cast<void>(to_xml(empty_sequence)), InvalidInputError);
}

}  // namespace
}  // namespace showme::bt
