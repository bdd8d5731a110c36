#include "ho_edge.hpp"

#include <algorithm>
#include <optional>
#include <vector>

namespace showme::scene::detail {
namespace {

// Robust mode: the largest manipulated object under the hand goes before nearer ones that move
// with it.
void put_object_under_hand_first(const HandContext& context, std::vector<Candidate>& candidates, Frame frame) {
  auto chosen = candidates.end();
  for (auto candidate = candidates.begin(); candidate != candidates.end(); ++candidate) {
    if (candidate->distance >= context.parameters.hand_object_distance) break;
    const auto& measures = *context.signals.hand_object(context.hand, candidate->object, frame);
    if (!manipulated(context, candidate->object, measures, frame) || !context.under_hand(candidate->object, frame)) {
      continue;
    }
    if (chosen == candidates.end() ||
        context.footprint_area(candidate->object) > context.footprint_area(chosen->object)) {
      chosen = candidate;
    }
  }
  if (chosen != candidates.end()) std::rotate(candidates.begin(), chosen, chosen + 1);
}

}  // namespace

bool manipulated(const HandContext& context, std::size_t object, const PairMeasures& measures, Frame frame) {
  if (measures.mutual_information_bits <= context.parameters.epsilon_mi_bits) return false;
  if (context.parameters.minimum_motion_m <= 0.0) return true;
  const auto extent = context.signals.object_motion_extent(object, frame);
  return extent && *extent > context.parameters.minimum_motion_m;
}

bool find_hand_object(const HandContext& context, const HandState& previous, Frame frame, HandState& next,
                      std::size_t& ho_object) {
  std::vector<Candidate> candidates;
  for (std::size_t object = 0; object < context.signals.object_count(); ++object) {
    if (const auto& measures = context.signals.hand_object(context.hand, object, frame)) {
      candidates.push_back({object, measures->average_distance});
    }
  }
  sort_by_distance(candidates);
  if (context.parameters.prefer_object_under_hand && !previous.held) {
    put_object_under_hand_first(context, candidates, frame);
  }
  for (const auto& candidate : candidates) {
    if (candidate.distance >= context.parameters.hand_object_distance) break;
    const auto& measures = *context.signals.hand_object(context.hand, candidate.object, frame);
    const bool held_before = previous.held && contains(previous.unity, candidate.object);
    std::optional<HoType> type;
    if (manipulated(context, candidate.object, measures, frame)) {
      type = HoType::kManipulation;
    } else if (held_before &&
               (previous.ho_type == HoType::kContactOnly ||
                context.signals.hand_object_mi_trend(context.hand, candidate.object, frame) == Trend::kDecreasing)) {
      type = HoType::kContactOnly;
    }
    if (!type) continue;
    next.ho_type = *type;
    if (held_before) {
      next.held = previous.held;
      next.unity = previous.unity;
    } else {
      next.held = candidate.object;
      next.unity = {candidate.object};
    }
    ho_object = candidate.object;
    return true;
  }
  return false;
}

}  // namespace showme::scene::detail
