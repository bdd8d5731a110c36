#include "oo_edge.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace showme::scene::detail {
namespace {

bool moves_with(const HandContext& context, std::size_t held, std::size_t other, Frame frame) {
  const auto a = context.signals.object_displacement(held, frame);
  const auto b = context.signals.object_displacement(other, frame);
  if (!a || !b) return false;
  const double minimum = context.parameters.minimum_displacement;
  if (a->norm() <= minimum || b->norm() <= minimum) return false;
  const double cosine = a->dot(*b) / (a->norm() * b->norm());
  const double angle = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  return angle <= context.parameters.same_direction_degrees;
}

// Robust mode: when a unity forms, the hand holds its largest member under the hand (the tray,
// not a cup on it whose MI crossed epsilon a frame earlier).
void hold_largest_member_under_hand(const HandContext& context, HandState& next, Frame frame) {
  auto chosen = next.unity.end();
  for (auto member = next.unity.begin(); member != next.unity.end(); ++member) {
    if (!context.under_hand(*member, frame)) continue;
    if (chosen == next.unity.end() || context.footprint_area(*member) > context.footprint_area(*chosen))
      chosen = member;
  }
  if (chosen == next.unity.end() || chosen == next.unity.begin()) return;
  std::iter_swap(next.unity.begin(), chosen);
  next.held = next.unity.front();
}

// Distance of a background candidate to the held object or unity: its nearest member.
std::optional<Candidate> distance_to_unity(const HandContext& context, const HandState& next, std::size_t object,
                                           Frame frame, std::size_t& nearest_member) {
  std::optional<Candidate> best;
  for (const auto member : next.unity) {
    const auto& measures = context.signals.object_object(member, object, frame);
    if (measures && (!best || measures->average_distance < best->distance)) {
      best = Candidate{object, measures->average_distance};
      nearest_member = member;
    }
  }
  return best;
}

}  // namespace

void grow_unity(const HandContext& context, const HandState& previous, Frame frame, HandState& next) {
  const std::size_t held = *next.held;
  std::vector<Candidate> candidates;
  for (std::size_t object = 0; object < context.signals.object_count(); ++object) {
    if (contains(next.unity, object)) continue;
    if (const auto& measures = context.signals.object_object(held, object, frame)) {
      candidates.push_back({object, measures->average_distance});
    }
  }
  sort_by_distance(candidates);
  for (const auto& candidate : candidates) {
    const auto& measures = *context.signals.object_object(held, candidate.object, frame);
    if (candidate.distance >= context.parameters.object_object_distance) break;
    if (measures.mutual_information_bits <= context.parameters.epsilon_mi_bits) continue;
    if (!moves_with(context, held, candidate.object, frame)) continue;
    if (next.unity.size() >= 2) {
      std::vector<std::size_t> members = next.unity;
      members.push_back(candidate.object);
      const auto co_information = context.signals.co_information(members, frame);
      if (!co_information || *co_information <= 0.0) continue;
    }
    next.unity.push_back(candidate.object);
  }
  const bool grew = next.unity.size() > (previous.held == next.held ? previous.unity.size() : 1);
  if (grew && context.parameters.prefer_object_under_hand) hold_largest_member_under_hand(context, next, frame);
  // Scene order after the held object, so the unity's name does not depend on the order in
  // which its members joined.
  std::sort(next.unity.begin() + 1, next.unity.end());
}

void find_background(const HandContext& context, const HandState& previous, Frame frame, HandState& next) {
  std::size_t member = 0;
  std::vector<Candidate> candidates;
  for (std::size_t object = 0; object < context.signals.object_count(); ++object) {
    if (contains(next.unity, object)) continue;
    if (const auto candidate = distance_to_unity(context, next, object, frame, member)) {
      candidates.push_back(*candidate);
    }
  }
  sort_by_distance(candidates);
  if (candidates.empty() || candidates.front().distance >= context.parameters.object_object_distance) return;
  const std::size_t background = candidates.front().object;
  (void)distance_to_unity(context, next, background, frame, member);
  const bool was_significant =
      previous.background == background && previous.oo_type == OoType::kSignificant && previous.held == next.held;
  const bool settling = next.ho_type == HoType::kManipulation && context.signals.object_object_distance_entropy_trend(
                                                                     member, background, frame) == Trend::kDecreasing;
  next.background = background;
  next.oo_type =
      (next.ho_type == HoType::kContactOnly || was_significant || settling) ? OoType::kSignificant : OoType::kTemporary;
}

}  // namespace showme::scene::detail
