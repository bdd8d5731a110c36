// The scene graph of every frame for one hand (docs/algorithm.md, "Scene graphs"): the HO
// (manipulation or contact-only), the moving unity of objects carried together (dynamic OO) and
// the background object the held object or unity is close to (static OO, significant or
// temporary).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "showme/core/scene_graph.hpp"
#include "showme/scene/interaction_signals.hpp"
#include "showme/scene/scene_graph_parameters.hpp"

namespace showme::scene {

// One entry per frame of the demonstration; empty where the hand has no HO (no graph).
// For a unity the node's members list the held object first, and its name joins the members
// with '+'.
// Box sizes of the objects in scene order (empty entries: unknown), for prefer_object_under_hand.
using ObjectSizes = std::vector<std::optional<std::array<double, 3>>>;

[[nodiscard]] std::vector<std::optional<SceneGraph>> build_scene_graphs(const InteractionSignals& signals,
                                                                        std::size_t hand,
                                                                        const SceneGraphParameters& parameters,
                                                                        const ObjectSizes& object_sizes = {});

// The name of a unity node: its members joined with '+', held object first.
[[nodiscard]] std::string unity_name(const std::vector<std::string>& members);

// The held object of a graph: the HO's object, or the first member of a unity.
[[nodiscard]] const std::string& held_object(const SceneGraph& graph);

}  // namespace showme::scene
