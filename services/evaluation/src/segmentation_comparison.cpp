#include "showme/evaluation/segmentation_comparison.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

namespace showme::evaluation {
namespace {

std::uint64_t distance(std::uint64_t a, std::uint64_t b) { return a > b ? a - b : b - a; }

std::uint64_t overlap(const Activity& a, const Activity& b) {
  const auto start = std::max(a.start_frame, b.start_frame);
  const auto end = std::min(a.end_frame, b.end_frame);
  return end >= start ? end - start + 1 : 0;
}

std::string describe_activity(const Activity& activity) {
  return fmt::format("{} frames {}-{}", activity.object, activity.start_frame, activity.end_frame);
}

std::string describe_primitives(const std::vector<Primitive>& primitives) {
  std::string text;
  for (const auto& primitive : primitives) text += (text.empty() ? "" : ", ") + describe_primitive(primitive);
  return text;
}

// The first difference between two activities at the same position, or empty.
std::string activity_difference(std::size_t index, const Activity& expected, const Activity& got) {
  const auto label = fmt::format("activity {} ({})", index + 1, expected.object);
  if (expected.object != got.object) {
    return fmt::format("{}: expected held object {}, got {} ({})", label, expected.object, got.object,
                       describe_primitives(got.primitives));
  }
  if (!expected.hand.empty() && !got.hand.empty() && expected.hand != got.hand) {
    return fmt::format("{}: expected hand {}, got {}", label, expected.hand, got.hand);
  }
  const auto count = std::min(expected.primitives.size(), got.primitives.size());
  for (std::size_t i = 0; i < count; ++i) {
    if (!same_action(expected.primitives[i], got.primitives[i])) {
      return fmt::format("{}, primitive {}: expected {}, got {}", label, i + 1,
                         describe_primitive(expected.primitives[i]), describe_primitive(got.primitives[i]));
    }
  }
  if (got.primitives.size() > count) {
    return fmt::format("{}, primitive {}: expected the end of the activity, got {}", label, count + 1,
                       describe_primitive(got.primitives[count]));
  }
  if (expected.primitives.size() > count) {
    return fmt::format("{}, primitive {}: expected {}, got the end of the activity", label, count + 1,
                       describe_primitive(expected.primitives[count]));
  }
  return {};
}

}  // namespace

std::string describe_primitive(const Primitive& primitive) { return primitive_notation(primitive); }

bool same_action(const Primitive& a, const Primitive& b) {
  return a.type == b.type && a.object == b.object && a.target == b.target;
}

std::vector<ActivityMatch> match_activities(const Segmentation& expected, const Segmentation& got) {
  std::vector<ActivityMatch> matches;
  if (expected.activities.size() == got.activities.size()) {
    for (std::size_t i = 0; i < expected.activities.size(); ++i) matches.push_back({i, i});
    return matches;
  }
  std::vector<bool> used(got.activities.size(), false);
  for (std::size_t i = 0; i < expected.activities.size(); ++i) {
    const auto& truth = expected.activities[i];
    std::optional<std::size_t> best;
    std::uint64_t best_overlap = 0;
    for (std::size_t j = 0; j < got.activities.size(); ++j) {
      const auto& candidate = got.activities[j];
      if (used[j] || candidate.object != truth.object) continue;
      const auto shared = overlap(truth, candidate);
      if (shared > best_overlap) {
        best = j;
        best_overlap = shared;
      }
    }
    if (best) {
      used[*best] = true;
      matches.push_back({i, *best});
    }
  }
  return matches;
}

Comparison compare_segmentations(const Segmentation& expected, const Segmentation& got) {
  Comparison comparison;
  for (const auto& match : match_activities(expected, got)) {
    const auto& truth = expected.activities[match.expected];
    const auto& found = got.activities[match.got];
    comparison.boundary_errors_frames.push_back(distance(truth.start_frame, found.start_frame));
    comparison.boundary_errors_frames.push_back(distance(truth.end_frame, found.end_frame));
  }
  const auto count = std::min(expected.activities.size(), got.activities.size());
  for (std::size_t i = 0; i < count; ++i) {
    comparison.first_difference = activity_difference(i, expected.activities[i], got.activities[i]);
    if (!comparison.first_difference.empty()) return comparison;
  }
  if (got.activities.size() > count) {
    comparison.first_difference =
        fmt::format("activity count: expected {}, got {} (extra activity {}: {}: {})", expected.activities.size(),
                    got.activities.size(), count + 1, describe_activity(got.activities[count]),
                    describe_primitives(got.activities[count].primitives));
    return comparison;
  }
  if (expected.activities.size() > count) {
    comparison.first_difference =
        fmt::format("activity count: expected {}, got {} (missing activity {}: {}: {})", expected.activities.size(),
                    got.activities.size(), count + 1, describe_activity(expected.activities[count]),
                    describe_primitives(expected.activities[count].primitives));
    return comparison;
  }
  comparison.success = true;
  return comparison;
}

}  // namespace showme::evaluation
