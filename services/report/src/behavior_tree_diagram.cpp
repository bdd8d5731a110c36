#include "showme/report/behavior_tree_diagram.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <string_view>
#include <vector>

#include "showme/report/svg_chart.hpp"

namespace showme::report {
namespace {

// A box's secondary lines (a control node's name, an action's ports) are monospace, so the widest
// line it must hold is known without measuring text: kMaxLineCharacters of kMonospaceAdvance em
// (the advance of DejaVu Sans Mono, Liberation Mono and Courier alike).
constexpr std::size_t kMaxLineCharacters = 40;
// The heading is proportional bold text; kind names are short, and this many fit the box.
constexpr std::size_t kMaxHeadingCharacters = 28;
constexpr double kMonospaceAdvance = 0.6;
constexpr double kDetailFontSize = 9.0;
constexpr double kHeadingFontSize = 11.0;
constexpr double kHeadingLineHeight = 15.0;
constexpr double kDetailLineHeight = 12.0;
constexpr double kPadding = 6.0;
constexpr double kNodeWidth =
    2.0 * kPadding + static_cast<double>(kMaxLineCharacters) * kMonospaceAdvance * kDetailFontSize;
constexpr double kHorizontalGap = 14.0;
// Room for the edges between one row and the next.
constexpr double kVerticalGap = 40.0;
constexpr double kMargin = 10.0;
constexpr double kActionCornerRadius = 8.0;
constexpr double kControlCornerRadius = 2.0;
constexpr std::size_t kNoParent = static_cast<std::size_t>(-1);

constexpr std::string_view kEllipsis = "…";
constexpr const char* kControlFill = "#f1f1f1";
constexpr const char* kControlStroke = "#666";
constexpr const char* kActionFill = "#eef5ff";
constexpr const char* kActionStroke = "#9bc";
constexpr const char* kEdgeStroke = "#999";
constexpr const char* kFailedFill = "#fde8e6";
constexpr const char* kFailedStroke = "#c0392b";

struct PlacedNode {
  const bt::TreeNode* node{nullptr};
  std::size_t depth{0};
  std::size_t parent{kNoParent};
  bool control{false};
  std::string heading;
  std::vector<std::string> details;
  std::string tooltip;
  double centre_x{0.0};
  double top{0.0};
  double height{0.0};
};

[[nodiscard]] bool starts_character(char byte) { return (static_cast<unsigned char>(byte) & 0xC0U) != 0x80U; }

// XML allows no control characters but tab, line feed and carriage return, and a box has one line.
[[nodiscard]] std::string printable(std::string_view text) {
  std::string shown(text);
  for (char& c : shown) {
    if (static_cast<unsigned char>(c) < 0x20U || c == 0x7f) c = ' ';
  }
  return shown;
}

// At most `limit` characters, the last an ellipsis when anything was cut. Counted and cut in UTF-8
// code points, so a name in any script is never split inside a character.
[[nodiscard]] std::string shortened(std::string_view text, std::size_t limit) {
  const auto characters = static_cast<std::size_t>(std::count_if(text.begin(), text.end(), starts_character));
  if (characters <= limit) return printable(text);
  std::size_t kept = 0;
  std::size_t end = 0;
  for (; end < text.size(); ++end) {
    if (starts_character(text[end]) && kept++ == limit - 1) break;
  }
  return printable(text.substr(0, end)) + std::string(kEllipsis);
}

// BehaviorTree.CPP's (and Groot2's) signs: → runs children in order, ? tries them until one works.
[[nodiscard]] std::string_view control_symbol(std::string_view kind) {
  if (kind == "Sequence" || kind == "SequenceWithMemory" || kind == "ReactiveSequence") return "→";
  if (kind == "Fallback" || kind == "ReactiveFallback") return "?";
  return "";
}

[[nodiscard]] PlacedNode describe(const bt::TreeNode& node, std::size_t depth, std::size_t parent) {
  PlacedNode placed;
  placed.node = &node;
  placed.depth = depth;
  placed.parent = parent;
  placed.control = !node.children.empty();
  placed.tooltip = printable(node.kind);
  if (!node.name.empty()) placed.tooltip += " \"" + printable(node.name) + "\"";
  if (placed.control) {
    const std::string_view symbol = control_symbol(node.kind);
    placed.heading =
        shortened(symbol.empty() ? node.kind : std::string(symbol) + " " + node.kind, kMaxHeadingCharacters);
    if (!node.name.empty()) placed.details.push_back(shortened(node.name, kMaxLineCharacters));
    placed.tooltip += fmt::format(", {} {}", node.children.size(), node.children.size() == 1 ? "child" : "children");
  } else {
    placed.heading = shortened(node.kind, kMaxHeadingCharacters);
  }
  // A control node's ports (BT.CPP's built-ins take none, but a hand-written tree may) are shown
  // like an action's, so nothing the tree says is hidden.
  for (const auto& port : node.ports) {
    placed.details.push_back(shortened(port.name + ": " + port.value, kMaxLineCharacters));
    placed.tooltip += fmt::format("\n{}: {}", printable(port.name), printable(port.value));
  }
  placed.height = 2.0 * kPadding + kHeadingLineHeight + static_cast<double>(placed.details.size()) * kDetailLineHeight;
  return placed;
}

// Pre-order placement: a leaf takes the next slot, a parent the middle of its first and last
// child. A node's centre thus lies within its subtree's slots, and subtrees' slots do not
// interleave, so two boxes on one row are at least a slot apart.
class TreeLayout {
 public:
  explicit TreeLayout(const bt::TreeNode& root) {
    place(root, 0, kNoParent);
    std::vector<double> row_heights;
    for (const auto& node : nodes_) {
      if (node.depth >= row_heights.size()) row_heights.resize(node.depth + 1, 0.0);
      row_heights[node.depth] = std::max(row_heights[node.depth], node.height);
    }
    std::vector<double> row_tops;
    double top = kMargin;
    for (const double row_height : row_heights) {
      row_tops.push_back(top);
      top += row_height + kVerticalGap;
    }
    for (auto& node : nodes_) node.top = row_tops[node.depth];
    width_ =
        2.0 * kMargin + static_cast<double>(leaves_) * kNodeWidth + static_cast<double>(leaves_ - 1) * kHorizontalGap;
    height_ = top - kVerticalGap + kMargin;
  }

  [[nodiscard]] const std::vector<PlacedNode>& nodes() const { return nodes_; }
  [[nodiscard]] std::size_t leaves() const { return leaves_; }
  [[nodiscard]] double width() const { return width_; }
  [[nodiscard]] double height() const { return height_; }

 private:
  std::size_t place(const bt::TreeNode& node, std::size_t depth, std::size_t parent) {
    const std::size_t index = nodes_.size();
    nodes_.push_back(describe(node, depth, parent));
    if (node.children.empty()) {
      nodes_[index].centre_x =
          kMargin + static_cast<double>(leaves_) * (kNodeWidth + kHorizontalGap) + kNodeWidth / 2.0;
      ++leaves_;
      return index;
    }
    std::size_t first_child = kNoParent;
    std::size_t last_child = kNoParent;
    for (const auto& child : node.children) {
      last_child = place(child, depth + 1, index);
      if (first_child == kNoParent) first_child = last_child;
    }
    nodes_[index].centre_x = (nodes_[first_child].centre_x + nodes_[last_child].centre_x) / 2.0;
    return index;
  }

  std::vector<PlacedNode> nodes_;
  std::size_t leaves_{0};
  double width_{0.0};
  double height_{0.0};
};

void append_edge(std::string& svg, std::size_t child_index, const PlacedNode& parent, const PlacedNode& child) {
  const double from_x = parent.centre_x;
  const double from_y = parent.top + parent.height;
  const double to_x = child.centre_x;
  const double to_y = child.top;
  const double middle_y = (from_y + to_y) / 2.0;
  fmt::format_to(
      std::back_inserter(svg),
      R"svg(<path class="bt-edge" data-parent="{}" data-child="{}" d="M {:.1f} {:.1f} C {:.1f} {:.1f} {:.1f} {:.1f} {:.1f} {:.1f}" )svg"
      R"svg(fill="none" stroke="{}" stroke-width="1.2"/>)svg",
      child.parent, child_index, from_x, from_y, from_x, middle_y, to_x, middle_y, to_x, to_y, kEdgeStroke);
}

void append_node(std::string& svg, std::size_t index, const PlacedNode& placed, bool failed) {
  const double left = placed.centre_x - kNodeWidth / 2.0;
  fmt::format_to(
      std::back_inserter(svg),
      R"svg(<g class="bt-node" data-kind="{}" data-depth="{}" data-index="{}" data-role="{}"{} )svg"
      R"svg(data-x="{:.1f}" data-y="{:.1f}" data-width="{:.1f}" data-height="{:.1f}"><title>{}{}</title>)svg",
      escape_markup(printable(placed.node->kind)), placed.depth, index, placed.control ? "control" : "action",
      failed ? R"svg( data-state="failure")svg" : "", left, placed.top, kNodeWidth, placed.height,
      failed ? "failed in the replica: " : "", escape_markup(placed.tooltip));
  const char* fill = failed ? kFailedFill : placed.control ? kControlFill : kActionFill;
  const char* stroke = failed ? kFailedStroke : placed.control ? kControlStroke : kActionStroke;
  fmt::format_to(
      std::back_inserter(svg),
      R"svg(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" rx="{}" fill="{}" stroke="{}" stroke-width="{}"/>)svg",
      left, placed.top, kNodeWidth, placed.height, placed.control ? kControlCornerRadius : kActionCornerRadius, fill,
      stroke, failed ? 3 : 1);
  fmt::format_to(
      std::back_inserter(svg),
      R"svg(<text x="{:.1f}" y="{:.1f}" font-family="sans-serif" font-size="{}" font-weight="bold" text-anchor="middle">{}</text>)svg",
      placed.centre_x, placed.top + kPadding + kHeadingLineHeight - 3.5, kHeadingFontSize,
      escape_markup(placed.heading));
  for (std::size_t line = 0; line < placed.details.size(); ++line) {
    const double baseline =
        placed.top + kPadding + kHeadingLineHeight + static_cast<double>(line + 1) * kDetailLineHeight - 2.5;
    fmt::format_to(
        std::back_inserter(svg),
        R"svg(<text x="{:.1f}" y="{:.1f}" font-family="monospace" font-size="{}" text-anchor="middle">{}</text>)svg",
        placed.centre_x, baseline, kDetailFontSize, escape_markup(placed.details[line]));
  }
  svg += "</g>";
}

}  // namespace

std::string behavior_tree_svg(const bt::BehaviorTree& tree, std::optional<std::size_t> failed_node) {
  const TreeLayout layout(tree.root);
  const auto& nodes = layout.nodes();
  std::string svg = fmt::format(
      R"svg(<svg xmlns="http://www.w3.org/2000/svg" class="bt-diagram" width="{:.0f}" height="{:.0f}" viewBox="0 0 {:.0f} {:.0f}" )svg"
      R"svg(data-tree-id="{}" data-nodes="{}" data-leaves="{}" role="img" aria-label="Behavior Tree {}">)svg",
      std::ceil(layout.width()), std::ceil(layout.height()), std::ceil(layout.width()), std::ceil(layout.height()),
      escape_markup(printable(tree.id)), nodes.size(), layout.leaves(), escape_markup(printable(tree.id)));
  // Edges first, so the boxes are drawn over their ends.
  for (std::size_t index = 1; index < nodes.size(); ++index)
    append_edge(svg, index, nodes[nodes[index].parent], nodes[index]);
  for (std::size_t index = 0; index < nodes.size(); ++index)
    append_node(svg, index, nodes[index], failed_node == index);
  return svg + "</svg>";
}

}  // namespace showme::report
