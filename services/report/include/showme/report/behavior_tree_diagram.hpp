// The task plan's Behavior Tree drawn for the visual report, so a reader sees the order of the
// activities and their actions at a glance rather than reading nested XML; self-contained SVG
// like the report's charts (no script, nothing fetched).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "showme/bt/behavior_tree.hpp"

namespace showme::report {

// One <svg class="bt-diagram">, the root at the top and each depth one row below the last. Leaves
// take fixed-width slots left to right and a parent is centred over its children, so the picture
// grows wide with the plan (160 actions are some 39 000 px): the caller puts it in a
// <div style="overflow-x:auto">. Rows are not wrapped, which keeps every edge a short drop from a
// parent to a child instead of a line across the page.
//
// Nodes are numbered in pre-order; each is a <g class="bt-node" data-kind data-depth data-index
// data-role="control|action" data-x data-y data-width data-height> holding its box, its text and
// a <title> tooltip with the full name and port values (the box shortens a line to 40
// characters). Each parent–child pair is a <path class="bt-edge" data-parent data-child> from the
// bottom centre of the parent's box to the top centre of the child's.
//
// `failed_node`, a pre-order index (a replica's node id: the executive numbers the tree the same
// way), is drawn red with a thick outline and data-state="failure"; an index past the tree's end
// marks nothing.
[[nodiscard]] std::string behavior_tree_svg(const bt::BehaviorTree& tree,
                                            std::optional<std::size_t> failed_node = std::nullopt);

}  // namespace showme::report
