// Activities of one hand: maximal runs of non-idle interaction units with the same held object,
// each with the primitives its units map to; an idle unit always ends an activity
// (docs/algorithm.md, "Activities").
#pragma once

#include <string>
#include <vector>

#include "interaction_unit.hpp"
#include "showme/core/activity.hpp"
#include "showme/segmentation/segmentation_parameters.hpp"
#include "showme/segmentation/task_segmenter.hpp"

namespace showme::segmentation::detail {

// `units` after filtering, in frame order.
[[nodiscard]] std::vector<Activity> activities_of(const std::string& hand, const std::vector<UnitDraft>& units,
                                                  const PoseLookup& pose_of, const SegmentationParameters& parameters);

}  // namespace showme::segmentation::detail
