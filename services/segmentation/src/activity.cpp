#include "activity.hpp"

#include "primitive.hpp"

namespace showme::segmentation::detail {

std::vector<Activity> activities_of(const std::string& hand, const std::vector<UnitDraft>& units,
                                    const PoseLookup& pose_of, const SegmentationParameters& parameters) {
  const PrimitiveMapper mapper(pose_of, parameters);
  std::vector<Activity> activities;
  std::size_t i = 0;
  while (i < units.size()) {
    if (units[i].idle()) {
      ++i;
      continue;
    }
    Activity activity;
    activity.hand = hand;
    activity.object = held_object_of(units[i].first());
    activity.start_frame = units[i].start_frame;
    const UnitDraft* previous = nullptr;  // idle, the start, or another object's HO: the HO starts here
    while (i < units.size() && !units[i].idle() && held_object_of(units[i].first()) == activity.object) {
      mapper.add_transition(previous, &units[i], activity.primitives);
      activity.units.push_back(describe(units[i], parameters));
      activity.end_frame = units[i].end_frame;
      previous = &units[i];
      ++i;
    }
    mapper.add_transition(previous, i < units.size() && units[i].idle() ? &units[i] : nullptr, activity.primitives);
    activities.push_back(std::move(activity));
  }
  return activities;
}

}  // namespace showme::segmentation::detail
