// The Behavior Tree diagram, read back from the geometry it declares: one box per node and one
// edge per parent–child pair for the bundled demonstration's plan and for a plan of 40 activities,
// no two boxes overlapping, every child below its parent, every text escaped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bundled_analysis.hpp"
#include "showme/bt/behavior_tree_xml.hpp"
#include "showme/report/behavior_tree_diagram.hpp"
#include "showme/report/svg_chart.hpp"

namespace showme::report {
namespace {

constexpr std::size_t kMaxLineCharacters = 40;

const bt::BehaviorTree& bundled_tree() {
  static const bt::BehaviorTree tree =
      bt::load_behavior_tree(testing::bundled_analysis().task_plan.behavior_tree_xml, "poses.csv (task plan)");
  return tree;
}

// 40 activities of MoveTo, Grasp, MoveTo, Release, as a long demonstration's plan would be.
bt::BehaviorTree large_tree() {
  const std::string pose =
      "0.084451184001850366;-0.016807363519507623;0.059834766690430523;0;0;0.038131606030435874;0.99927272584692306";
  bt::BehaviorTree tree{"showme_task", {"Sequence", "showme_task", {}, {}}};
  for (int a = 1; a <= 40; ++a) {
    const std::string object = "cup_" + std::to_string(a);
    bt::TreeNode activity{"Sequence", "activity_" + std::to_string(a) + "(right_hand, " + object + ")", {}, {}};
    activity.children.push_back(
        {"MoveTo", "move_to(" + object + ")", {{"target", object}, {"relative_pose", pose}}, {}});
    activity.children.push_back({"Grasp", "grasp(" + object + ")", {{"object", object}}, {}});
    activity.children.push_back(
        {"MoveTo", "move_to(tray)", {{"target", "tray"}, {"object", object}, {"relative_pose", pose}}, {}});
    activity.children.push_back({"Release", "release(" + object + ")", {{"object", object}}, {}});
    tree.root.children.push_back(std::move(activity));
  }
  return tree;
}

// The value of attribute `name` in one opening tag ("" when absent).
std::string attribute(const std::string& tag, const std::string& name) {
  const std::regex pattern("(?:^|\\s)" + name + "=\"([^\"]*)\"");
  std::smatch match;
  return std::regex_search(tag, match, pattern) ? match[1].str() : "";
}

double number(const std::string& tag, const std::string& name) {
  const std::string text = attribute(tag, name);
  EXPECT_FALSE(text.empty()) << name << " missing in " << tag;
  return text.empty() ? std::nan("") : std::stod(text);
}

struct DrawnNode {
  std::string kind;
  std::string role;
  std::size_t depth{0};
  std::size_t index{0};
  double x{0.0}, y{0.0}, width{0.0}, height{0.0};
  std::string tooltip;
  std::vector<std::string> lines;  // the texts shown in the box
  [[nodiscard]] double centre() const { return x + width / 2.0; }
};

struct DrawnEdge {
  std::size_t parent{0};
  std::size_t child{0};
  double from_x{0.0}, from_y{0.0}, to_x{0.0}, to_y{0.0};
};

struct Drawing {
  double width{0.0};
  double height{0.0};
  std::vector<DrawnNode> nodes;
  std::vector<DrawnEdge> edges;
};

Drawing read_drawing(const std::string& svg) {
  Drawing drawing;
  const std::string svg_tag = svg.substr(0, svg.find('>'));
  drawing.width = number(svg_tag, "width");
  drawing.height = number(svg_tag, "height");
  const std::string node_start = "<g class=\"bt-node\"";
  for (auto at = svg.find(node_start); at != std::string::npos; at = svg.find(node_start, at + 1)) {
    const auto tag_end = svg.find('>', at);
    const std::string tag = svg.substr(at, tag_end - at);
    const std::string content = svg.substr(tag_end + 1, svg.find("</g>", tag_end) - tag_end - 1);
    DrawnNode node;
    node.kind = attribute(tag, "data-kind");
    node.role = attribute(tag, "data-role");
    node.depth = static_cast<std::size_t>(std::stoul(attribute(tag, "data-depth")));
    node.index = static_cast<std::size_t>(std::stoul(attribute(tag, "data-index")));
    node.x = number(tag, "data-x");
    node.y = number(tag, "data-y");
    node.width = number(tag, "data-width");
    node.height = number(tag, "data-height");
    const auto title = content.find("<title>");
    if (title != std::string::npos) node.tooltip = content.substr(title + 7, content.find("</title>") - title - 7);
    const std::regex text("<text[^>]*>([^<]*)</text>");
    for (auto match = std::sregex_iterator(content.begin(), content.end(), text); match != std::sregex_iterator();
         ++match) {
      node.lines.push_back((*match)[1]);
    }
    drawing.nodes.push_back(std::move(node));
  }
  const std::regex edge("<path class=\"bt-edge\"[^>]*>");
  for (auto match = std::sregex_iterator(svg.begin(), svg.end(), edge); match != std::sregex_iterator(); ++match) {
    const std::string tag = match->str();
    DrawnEdge drawn;
    drawn.parent = static_cast<std::size_t>(std::stoul(attribute(tag, "data-parent")));
    drawn.child = static_cast<std::size_t>(std::stoul(attribute(tag, "data-child")));
    // "M x1 y1 C c1x c1y c2x c2y x2 y2"
    std::istringstream path(attribute(tag, "d"));
    std::string move, curve;
    double ignored = 0.0;
    path >> move >> drawn.from_x >> drawn.from_y >> curve >> ignored >> ignored >> ignored >> ignored >> drawn.to_x >>
        drawn.to_y;
    EXPECT_TRUE(path && move == "M" && curve == "C") << tag;
    drawing.edges.push_back(drawn);
  }
  return drawing;
}

struct ExpectedNode {
  const bt::TreeNode* node{nullptr};
  std::size_t depth{0};
  std::size_t parent{0};
};

void pre_order(const bt::TreeNode& node, std::size_t depth, std::size_t parent, std::vector<ExpectedNode>& nodes) {
  const std::size_t index = nodes.size();
  nodes.push_back({&node, depth, parent});
  for (const auto& child : node.children) pre_order(child, depth + 1, index, nodes);
}

std::size_t characters(const std::string& text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0U) != 0x80U; }));
}

// Text as the SVG holds it: escaped, and cut with an ellipsis.
bool shows(const DrawnNode& node, const std::string& text) {
  const std::string escaped = escape_markup(text);
  return std::any_of(node.lines.begin(), node.lines.end(),
                     [&](const std::string& line) { return line.find(escaped) != std::string::npos; });
}

// The diagram draws exactly the tree: node by node in pre-order, edge by edge.
void expect_draws(const bt::BehaviorTree& tree, const Drawing& drawing) {
  std::vector<ExpectedNode> expected;
  pre_order(tree.root, 0, 0, expected);
  ASSERT_EQ(drawing.nodes.size(), expected.size());
  std::set<std::pair<std::size_t, std::size_t>> expected_edges, drawn_edges;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& node = drawing.nodes[i];
    EXPECT_EQ(node.index, i);
    EXPECT_EQ(node.kind, escape_markup(expected[i].node->kind)) << i;
    EXPECT_EQ(node.depth, expected[i].depth) << i;
    EXPECT_EQ(node.role, expected[i].node->children.empty() ? "action" : "control") << i;
    if (i > 0) expected_edges.insert({expected[i].parent, i});
  }
  for (const auto& edge : drawing.edges) drawn_edges.insert({edge.parent, edge.child});
  EXPECT_EQ(drawing.edges.size(), expected.size() - 1) << "one edge per parent–child pair";
  EXPECT_EQ(drawn_edges, expected_edges);
}

// Boxes inside the picture and apart, children below their parents, edges from box to box,
// leaves in slots left to right and parents centred over their children.
void expect_laid_out(const Drawing& drawing) {
  ASSERT_TRUE(std::isfinite(drawing.width) && std::isfinite(drawing.height));
  for (const auto& node : drawing.nodes) {
    ASSERT_TRUE(std::isfinite(node.x) && std::isfinite(node.y) && std::isfinite(node.width) &&
                std::isfinite(node.height));
    EXPECT_GT(node.width, 0.0);
    EXPECT_GT(node.height, 0.0);
    EXPECT_GE(node.x, 0.0);
    EXPECT_GE(node.y, 0.0);
    EXPECT_LE(node.x + node.width, drawing.width) << node.index;
    EXPECT_LE(node.y + node.height, drawing.height) << node.index;
  }
  std::size_t overlaps = 0;
  for (std::size_t i = 0; i < drawing.nodes.size(); ++i) {
    for (std::size_t j = i + 1; j < drawing.nodes.size(); ++j) {
      const auto& a = drawing.nodes[i];
      const auto& b = drawing.nodes[j];
      const bool apart = a.x + a.width <= b.x || b.x + b.width <= a.x || a.y + a.height <= b.y || b.y + b.height <= a.y;
      if (!apart) {
        ++overlaps;
        ADD_FAILURE() << "boxes " << i << " and " << j << " overlap";
      }
      if (overlaps > 5) return;
    }
  }
  std::vector<std::vector<std::size_t>> children(drawing.nodes.size());
  for (const auto& edge : drawing.edges) {
    ASSERT_LT(edge.parent, drawing.nodes.size());
    ASSERT_LT(edge.child, drawing.nodes.size());
    const auto& parent = drawing.nodes[edge.parent];
    const auto& child = drawing.nodes[edge.child];
    EXPECT_GT(child.y, parent.y + parent.height) << "child " << edge.child << " below parent " << edge.parent;
    EXPECT_NEAR(edge.from_x, parent.centre(), 0.11);
    EXPECT_NEAR(edge.from_y, parent.y + parent.height, 0.11);
    EXPECT_NEAR(edge.to_x, child.centre(), 0.11);
    EXPECT_NEAR(edge.to_y, child.y, 0.11);
    children[edge.parent].push_back(edge.child);
  }
  double previous_leaf = -1.0;
  double pitch = -1.0;
  for (std::size_t i = 0; i < drawing.nodes.size(); ++i) {
    const auto& node = drawing.nodes[i];
    if (children[i].empty()) {
      if (previous_leaf >= 0.0) {
        const double step = node.centre() - previous_leaf;
        if (pitch < 0.0) pitch = step;
        EXPECT_GT(step, node.width) << "leaf " << i << " right of the one before";
        EXPECT_NEAR(step, pitch, 0.21) << "leaves in fixed-width slots";
      }
      previous_leaf = node.centre();
    } else {
      const double middle =
          (drawing.nodes[children[i].front()].centre() + drawing.nodes[children[i].back()].centre()) / 2.0;
      EXPECT_NEAR(node.centre(), middle, 0.21) << "parent " << i << " centred over its children";
    }
  }
}

TEST(BehaviorTreeDiagram, DrawsTheBundledPlanNodeByNodeWithEveryTarget) {
  const auto& tree = bundled_tree();
  ASSERT_EQ(tree.root.children.size(), 2U) << "cups_on_tray has two activities";
  const std::string svg = behavior_tree_svg(tree);
  const Drawing drawing = read_drawing(svg);
  expect_draws(tree, drawing);

  std::vector<ExpectedNode> expected;
  pre_order(tree.root, 0, 0, expected);
  std::size_t targets = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& node = *expected[i].node;
    const auto& drawn = drawing.nodes[i];
    if (!node.children.empty()) {
      EXPECT_TRUE(shows(drawn, "→ " + node.kind)) << i;
      EXPECT_TRUE(shows(drawn, node.name)) << node.name;
      continue;
    }
    EXPECT_TRUE(shows(drawn, node.kind)) << i;
    for (const char* port : {"object", "target"}) {
      if (const std::string* value = node.find_port(port)) {
        EXPECT_TRUE(shows(drawn, std::string(port) + ": " + *value)) << node.kind << " " << port << " " << *value;
        ++targets;
      }
    }
  }
  EXPECT_EQ(targets, 10U) << "per activity: MoveTo target, Grasp object, MoveTo target and object, Release object";
}

TEST(BehaviorTreeDiagram, BundledPlanBoxesApartAndChildrenBelowParents) {
  const Drawing drawing = read_drawing(behavior_tree_svg(bundled_tree()));
  expect_laid_out(drawing);
}

TEST(BehaviorTreeDiagram, ShortensPosesInTheBoxAndGivesThemInFullInTheTooltip) {
  const auto& tree = bundled_tree();
  const Drawing drawing = read_drawing(behavior_tree_svg(tree));
  const bt::TreeNode& move_to = tree.root.children.front().children.front();
  ASSERT_EQ(move_to.kind, "MoveTo");
  const std::string* pose = move_to.find_port("relative_pose");
  ASSERT_NE(pose, nullptr);
  ASSERT_GT(pose->size(), kMaxLineCharacters);
  const DrawnNode& drawn = drawing.nodes[2];  // root, activity 1, its first action
  EXPECT_NE(drawn.tooltip.find("relative_pose: " + *pose), std::string::npos) << drawn.tooltip;
  EXPECT_NE(drawn.tooltip.find(move_to.name), std::string::npos) << drawn.tooltip;
  EXPECT_FALSE(shows(drawn, *pose));
  EXPECT_TRUE(shows(drawn, "relative_pose: " + pose->substr(0, 10))) << "the start of the pose is shown";
  for (const auto& node : drawing.nodes) {
    for (const auto& line : node.lines) EXPECT_LE(characters(line), kMaxLineCharacters) << line;
  }
}

TEST(BehaviorTreeDiagram, EscapesNamesKindsAndValues) {
  bt::BehaviorTree tree{"t<&\">", {"Sequence", "root <&\"> name", {}, {}}};
  tree.root.children.push_back({"Sequence", "a<b>&\"c\"", {}, {{"Grasp", "g", {{"object", "cup<&\">"}}, {}}}});
  tree.root.children.push_back({"Odd\"<Kind>", "", {{"target", "x&y"}}, {}});
  const std::string svg = behavior_tree_svg(tree);
  for (const char* raw : {"<&", "a<b", "cup<", "Odd\"<", "x&y"}) {
    EXPECT_EQ(svg.find(raw), std::string::npos) << raw << " left unescaped";
  }
  EXPECT_NE(svg.find("a&lt;b&gt;&amp;&quot;c&quot;"), std::string::npos);
  EXPECT_NE(svg.find("object: cup&lt;&amp;&quot;&gt;"), std::string::npos);
  EXPECT_NE(svg.find("data-kind=\"Odd&quot;&lt;Kind&gt;\""), std::string::npos);
  EXPECT_NE(svg.find("target: x&amp;y"), std::string::npos);
  // Every '&' starts an entity, every '<' a tag: the markup is well formed as far as text goes.
  for (auto at = svg.find('&'); at != std::string::npos; at = svg.find('&', at + 1)) {
    const std::string rest = svg.substr(at, 6);
    EXPECT_TRUE(rest.starts_with("&amp;") || rest.starts_with("&lt;") || rest.starts_with("&gt;") ||
                rest.starts_with("&quot;") || rest.starts_with("&#39;"))
        << rest;
  }
  const Drawing drawing = read_drawing(svg);
  expect_draws(tree, drawing);
  expect_laid_out(drawing);
}

TEST(BehaviorTreeDiagram, APlanOfFortyActivitiesStillRenders) {
  const bt::BehaviorTree tree = large_tree();
  const std::string svg = behavior_tree_svg(tree);
  const Drawing drawing = read_drawing(svg);
  expect_draws(tree, drawing);
  expect_laid_out(drawing);
  ASSERT_EQ(drawing.nodes.size(), 1U + 40U + 160U);
  EXPECT_GE(drawing.width, 160.0 * drawing.nodes.back().width) << "the picture grows with the leaves";
  EXPECT_LT(drawing.height, 400.0) << "and not in height: three rows";
}

TEST(BehaviorTreeDiagram, ALoneRootIsOneBoxAndNothingRunsOrIsFetched) {
  const bt::BehaviorTree tree{"lone", {"Sequence", "", {}, {}}};
  const std::string svg = behavior_tree_svg(tree);
  const Drawing drawing = read_drawing(svg);
  expect_draws(tree, drawing);
  expect_laid_out(drawing);
  for (const auto& text : {behavior_tree_svg(bundled_tree()), svg}) {
    EXPECT_TRUE(text.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
    EXPECT_TRUE(text.ends_with("</svg>"));
    EXPECT_EQ(text.find("<script"), std::string::npos);
    EXPECT_EQ(text.find("href"), std::string::npos);
    EXPECT_EQ(text.find("http://", 1), text.find("http://www.w3.org/2000/svg")) << "nothing fetched";
  }
}

TEST(BehaviorTreeDiagram, MarksTheFailedNodeAndOnlyIt) {
  // Node 2 of the bundled plan (pre-order, as the executive numbers it): the first action.
  const std::string svg = behavior_tree_svg(bundled_tree(), 2);
  const Drawing drawing = read_drawing(svg);
  expect_draws(bundled_tree(), drawing);
  const std::regex failed(R"re(<g class="bt-node"[^>]* data-index="(\d+)" data-role="action" data-state="failure")re");
  std::vector<std::string> marked;
  for (auto match = std::sregex_iterator(svg.begin(), svg.end(), failed); match != std::sregex_iterator(); ++match)
    marked.push_back((*match)[1]);
  EXPECT_EQ(marked, std::vector<std::string>{"2"});
  EXPECT_EQ(drawing.nodes[2].tooltip.rfind("failed in the replica: ", 0), 0U) << drawing.nodes[2].tooltip;
  EXPECT_NE(svg.find(R"(stroke="#c0392b" stroke-width="3")"), std::string::npos);
  // Without a failure, or past the tree's end, nothing is marked.
  for (const auto& unmarked : {behavior_tree_svg(bundled_tree()), behavior_tree_svg(bundled_tree(), 10000)}) {
    EXPECT_EQ(unmarked.find("data-state"), std::string::npos);
    EXPECT_EQ(unmarked.find("#c0392b"), std::string::npos);
  }
}

}  // namespace
}  // namespace showme::report
