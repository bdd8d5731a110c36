// Interaction units of one hand: its frames cut into maximal runs of similar scene graphs, passing
// OOs filtered out, and each unit described with its representative graph and its interaction
// complexity (docs/algorithm.md, "Interaction units").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "showme/core/interaction_unit.hpp"
#include "showme/core/scene_graph.hpp"
#include "showme/segmentation/segmentation_parameters.hpp"
#include "showme/segmentation/task_segmenter.hpp"

namespace showme::segmentation::detail {

// A unit while it is being cut and filtered: its frames' graphs, and what makes two of them
// "similar" (same topology, same node names).
struct UnitDraft {
  std::uint64_t start_frame{0};
  std::uint64_t end_frame{0};
  std::vector<SceneGraph> graphs;  // empty for an idle unit

  [[nodiscard]] bool idle() const { return graphs.empty(); }
  [[nodiscard]] const SceneGraph& first() const { return graphs.front(); }
};

// Same topology and the same node names: the interaction type alone does not split a unit.
[[nodiscard]] bool similar(const SceneGraph& a, const SceneGraph& b);
// Topology C or D: the graph has a static OO.
[[nodiscard]] bool has_background(const SceneGraph& graph);
// The object the hand holds: the HO's object, or the held member of a unity.
[[nodiscard]] const std::string& held_object_of(const SceneGraph& graph);

// Maximal runs of consecutive frames with similar graphs; frames without a graph form idle units.
[[nodiscard]] std::vector<UnitDraft> cut_units(const HandGraphs& hand);
// An HOO unit whose OO was temporary in every frame is an HO unit (the filtering); then
// neighbours that have become similar merge. The robust mode also lets pass an HOO unit in
// which the held object never settles, and drops flickers shorter than minimum_unit_frames
// (between idle periods, or next to a unit of another held object).
[[nodiscard]] std::vector<UnitDraft> filter_units(std::vector<UnitDraft> units, const PoseLookup& pose_of,
                                                  const SegmentationParameters& parameters);

// The frame of minimum MI_ho, the earliest on ties.
[[nodiscard]] const SceneGraph& representative(const UnitDraft& unit);
// An HOO unit's MI_ho is not monotone decreasing within complexity_tolerance_bits.
[[nodiscard]] bool complexity_of(const UnitDraft& unit, const SegmentationParameters& parameters);
[[nodiscard]] InteractionUnit describe(const UnitDraft& draft, const SegmentationParameters& parameters);

}  // namespace showme::segmentation::detail
