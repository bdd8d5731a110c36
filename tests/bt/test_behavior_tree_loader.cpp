#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <string_view>

#include "cashier_example.hpp"
#include "showme/bt/activity_tree.hpp"
#include "showme/bt/behavior_tree_xml.hpp"
#include "showme/core/error.hpp"

namespace showme::bt {
namespace {

constexpr std::string_view kSource = "task.xml";

// 1-based line of the first occurrence of `needle`; 0 when absent (which fails the comparison).
int line_of(const std::string& text, std::string_view needle, std::size_t from = 0) {
  const auto position = text.find(needle, from);
  if (position == std::string::npos) {
    return 0;
  }
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(position), '\n'));
}

class Loader : public ::testing::Test {
 protected:
  void SetUp() override { xml_ = to_xml(build_behavior_tree(testing::cashier_plan())); }

  // The valid file with `from` replaced by `to` (once); the test fails when `from` is absent.
  std::string edited(std::string_view from, std::string_view to) const {
    std::string text = xml_;
    const auto position = text.find(from);
    EXPECT_NE(position, std::string::npos) << "fixture lacks: " << from;
    if (position != std::string::npos) {
      text.replace(position, from.size(), to);
    }
    return text;
  }

  // The valid file with the text from `begin` to the end of the following `end` removed.
  std::string without(std::string_view begin, std::string_view end) const {
    std::string text = xml_;
    const auto first = text.find(begin);
    const auto last = first == std::string::npos ? first : text.find(end, first);
    EXPECT_NE(last, std::string::npos) << "fixture lacks: " << begin << " ... " << end;
    if (last != std::string::npos) {
      text.erase(first, last + end.size() - first);
    }
    return text;
  }

  // The value of attribute `attribute` on the line containing `marker`, replaced by `value`.
  std::string with_attribute(std::string_view marker, std::string_view attribute, std::string_view value) const {
    std::string text = xml_;
    const auto line = text.find(marker);
    const auto start = text.find(std::string(attribute) + "=\"", line);
    EXPECT_TRUE(line != std::string::npos && start != std::string::npos) << marker;
    if (line == std::string::npos || start == std::string::npos) {
      return text;
    }
    const auto value_start = start + attribute.size() + 2;
    text.replace(value_start, text.find('"', value_start) - value_start, value);
    return text;
  }

  static void expect_rejected(const std::string& xml, int line, std::string_view problem) {
    ASSERT_GT(line, 0) << "the marker of the expected line is missing";
    try {
      static_cast<void>(load_behavior_tree(xml, kSource));
      ADD_FAILURE() << "accepted:\n" << xml;
    } catch (const InvalidInputError& error) {
      const std::string message = error.what();
      const std::string location = std::string(kSource) + ":" + std::to_string(line) + ": ";
      EXPECT_EQ(message.rfind(location, 0), 0U) << message << "\nexpected it to start with " << location;
      EXPECT_NE(message.find(problem), std::string::npos) << message << "\nexpected: " << problem;
    }
  }

  std::string xml_;
};

TEST_F(Loader, AcceptsTheWrittenFile) {
  EXPECT_EQ(load_behavior_tree(xml_, kSource), build_behavior_tree(testing::cashier_plan()));
}

TEST_F(Loader, RejectsAnUndeclaredNode) {
  const auto xml = edited("<Grasp ", "<Wave name=\"wave\"/>\n<Grasp ");
  expect_rejected(xml, line_of(xml, "<Wave"), "Wave is neither a built-in control node nor declared");
}

TEST_F(Loader, RejectsAShowmeNodeMissingFromTheModel) {
  const auto xml = without("<Action ID=\"Release\">", "</Action>");
  expect_rejected(xml, line_of(xml, "<Release "), "Release is neither a built-in control node");
}

TEST_F(Loader, RejectsADeclaredNodeThatShowmeDoesNotHave) {
  const auto declared = edited("<TreeNodesModel>", "<TreeNodesModel>\n<Action ID=\"Wave\"/>");
  const auto position = declared.find("<Grasp ");
  const auto xml = declared.substr(0, position) + "<Wave/>\n" + declared.substr(position);
  expect_rejected(xml, line_of(xml, "<Wave/>"), "Wave is not one of showme's action nodes");
}

TEST_F(Loader, RejectsAnUnknownPort) {
  const auto xml = edited("<Grasp name=\"grasp(bottle)\"", "<Grasp name=\"grasp(bottle)\" speed=\"fast\"");
  expect_rejected(xml, line_of(xml, "speed=\"fast\""), "unknown port 'speed' on Grasp");
}

TEST_F(Loader, RejectsAPortOnAControlNode) {
  const auto xml = edited("<Sequence name=\"activity_2", "<Sequence _skipIf=\"true\" name=\"activity_2");
  expect_rejected(xml, line_of(xml, "_skipIf"), "unknown port '_skipIf' on control node Sequence");
}

TEST_F(Loader, RejectsAMissingRequiredPort) {
  const auto xml = edited(" target=\"scanner\"", "");
  expect_rejected(xml, line_of(xml, "move_to(scanner)"), "missing required port 'target' of MoveTo");
}

TEST_F(Loader, RejectsAnEmptyRequiredPort) {
  const auto xml = edited("object=\"cup\"/>", "object=\"\"/>");
  expect_rejected(xml, line_of(xml, "object=\"\""), "empty required port 'object'");
}

TEST_F(Loader, RejectsAMalformedPose) {
  const auto xml = with_attribute("move_to(scanner)", "relative_pose", "1;2;3");
  expect_rejected(xml, line_of(xml, "move_to(scanner)"), "malformed pose \"1;2;3\"");
  const auto not_unit = with_attribute("move_away(cup)", "release_pose", "0;0;0;0;0;0;2");
  expect_rejected(not_unit, line_of(not_unit, "move_away(cup)"), "port 'release_pose' of MoveAway");
}

TEST_F(Loader, RejectsAMalformedPattern) {
  const auto xml = with_attribute("move_pattern(bottle, scanner)", "pattern", "0;0;0;0;0;0;1|");
  expect_rejected(xml, line_of(xml, "move_pattern(bottle, scanner)"), "port 'pattern' of MovePattern");
}

TEST_F(Loader, RejectsAnotherFormatVersion) {
  const auto xml = edited("BTCPP_format=\"4\"", "BTCPP_format=\"3\"");
  expect_rejected(xml, line_of(xml, "<root"), "BTCPP_format=\"3\"");
  const auto missing = edited("BTCPP_format=\"4\"", "");
  expect_rejected(missing, line_of(missing, "<root"), "no BTCPP_format attribute");
}

TEST_F(Loader, RejectsTwoTreeNodesModels) {
  const auto xml = edited("</root>", "<TreeNodesModel/>\n</root>");
  expect_rejected(xml, line_of(xml, "<TreeNodesModel/>"), "a second <TreeNodesModel>");
}

TEST_F(Loader, RejectsAFileWithoutTreeNodesModel) {
  const auto xml = without("<TreeNodesModel>", "</TreeNodesModel>");
  expect_rejected(xml, line_of(xml, "<root"), "no <TreeNodesModel>");
}

TEST_F(Loader, RejectsTextThatIsNotXml) {
  expect_rejected("this is not XML\n", 1, "");
  expect_rejected("", 1, "");
  // tinyxml2 reports a mismatched end tag at the element it fails to close.
  expect_rejected("<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"t\">\n  </Sequence>\n</root>\n", 2,
                  "not well-formed XML");
  expect_rejected("<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"t\">\n    <Grasp object=x/>\n", 3,
                  "not well-formed XML");
}

TEST_F(Loader, RejectsAnotherRootElement) {
  expect_rejected("<?xml version=\"1.0\"?>\n<tree BTCPP_format=\"4\"/>\n", 2, "the top-level element is <tree>");
}

TEST_F(Loader, RejectsAMainTreeThatIsNotTheTree) {
  const auto xml = edited("main_tree_to_execute=\"showme_task\"", "main_tree_to_execute=\"other\"");
  expect_rejected(xml, line_of(xml, "<root"), "main_tree_to_execute=\"other\"");
}

TEST_F(Loader, RejectsAnEmptyControlNode) {
  const auto xml = edited("<Sequence name=\"activity_2", "<Sequence name=\"empty\"/>\n<Sequence name=\"activity_2");
  expect_rejected(xml, line_of(xml, "name=\"empty\""), "control node Sequence has no children");
}

TEST_F(Loader, RejectsADeclarationThatDisagreesWithShowmesNode) {
  const auto wrong_type = edited("type=\"showme::Pose\"", "type=\"double\"");
  expect_rejected(wrong_type, line_of(wrong_type, "type=\"double\""), "declared of type double");
  const auto lacking = without("<input_port name=\"release_pose\"", "</input_port>");
  expect_rejected(lacking, line_of(lacking, "<Action ID=\"MoveAway\""), "lacks its port 'release_pose'");
  const auto twice = edited("<Action ID=\"Release\">", "<Action ID=\"Grasp\"/>\n<Action ID=\"Release\">");
  expect_rejected(twice, line_of(twice, "<Action ID=\"Grasp\"/>"), "Grasp is declared twice");
}

TEST_F(Loader, RejectsUnsupportedTopLevelElements) {
  const auto xml = edited("<TreeNodesModel>", "<include path=\"other.xml\"/>\n<TreeNodesModel>");
  expect_rejected(xml, line_of(xml, "<include"), "unexpected <include>");
  const auto second_tree =
      edited("<TreeNodesModel>", "<BehaviorTree ID=\"b\"><Sequence/></BehaviorTree>\n<TreeNodesModel>");
  expect_rejected(second_tree, line_of(second_tree, "ID=\"b\""), "a second <BehaviorTree>");
}

TEST_F(Loader, AcceptsTheOlderActionIdSpelling) {
  const auto xml = edited("<Grasp name=\"grasp(bottle)\"", "<Action ID=\"Grasp\" name=\"grasp(bottle)\"");
  EXPECT_EQ(load_behavior_tree(xml, kSource), build_behavior_tree(testing::cashier_plan()));
}

}  // namespace
}  // namespace showme::bt
