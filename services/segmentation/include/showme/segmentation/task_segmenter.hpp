// The scene graphs of a demonstration cut into interaction units (filtered of passing OOs), units
// grouped into activities, and each activity mapped to its primitives from the differences of
// consecutive representative graphs (docs/algorithm.md, "Segmentation").
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "showme/core/pose.hpp"
#include "showme/core/scene_graph.hpp"
#include "showme/core/segmentation.hpp"
#include "showme/segmentation/segmentation_parameters.hpp"

namespace showme::segmentation {

// The pose of an element (hand or object) at a frame, in the camera/table frame.
using PoseLookup = std::function<std::optional<Pose>(const std::string& element, std::uint64_t frame)>;

struct HandGraphs {
  std::string hand;
  std::vector<std::optional<SceneGraph>> graphs;  // one entry per frame
};

// The interaction units of one hand, after filtering, idle units included.
[[nodiscard]] std::vector<InteractionUnit> interaction_units(const HandGraphs& hand, const PoseLookup& pose_of,
                                                             const SegmentationParameters& parameters);

// Activities of every hand, ordered by start frame, each with its units and primitives.
[[nodiscard]] Segmentation segment_demonstration(const std::vector<HandGraphs>& hands, const PoseLookup& pose_of,
                                                 const SegmentationParameters& parameters);

}  // namespace showme::segmentation
