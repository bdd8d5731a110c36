#include "showme/segmentation/task_segmenter.hpp"

#include <algorithm>

#include "activity.hpp"
#include "interaction_unit.hpp"

namespace showme::segmentation {

std::vector<InteractionUnit> interaction_units(const HandGraphs& hand, const PoseLookup& pose_of,
                                               const SegmentationParameters& parameters) {
  parameters.validate();
  std::vector<InteractionUnit> units;
  for (const auto& draft : detail::filter_units(detail::cut_units(hand), pose_of, parameters))
    units.push_back(detail::describe(draft, parameters));
  return units;
}

Segmentation segment_demonstration(const std::vector<HandGraphs>& hands, const PoseLookup& pose_of,
                                   const SegmentationParameters& parameters) {
  parameters.validate();
  Segmentation segmentation;
  segmentation.fps = parameters.frame_rate_hz;
  for (const auto& hand : hands) {
    segmentation.frames = std::max<std::uint64_t>(segmentation.frames, hand.graphs.size());
    for (auto& activity : detail::activities_of(
             hand.hand, detail::filter_units(detail::cut_units(hand), pose_of, parameters), pose_of, parameters)) {
      segmentation.activities.push_back(std::move(activity));
    }
  }
  std::stable_sort(segmentation.activities.begin(), segmentation.activities.end(),
                   [](const Activity& a, const Activity& b) { return a.start_frame < b.start_frame; });
  return segmentation;
}

}  // namespace showme::segmentation
