#include "showme/segmentation/task_segmenter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "showme/core/error.hpp"

namespace showme::segmentation {
namespace {

// A unit while it is being cut and filtered: its frames' graphs, and what makes two of them
// "similar" (SPEC §5: same topology, same node names).
struct UnitDraft {
  std::uint64_t start_frame{0};
  std::uint64_t end_frame{0};
  std::vector<SceneGraph> graphs;  // empty for an idle unit

  [[nodiscard]] bool idle() const { return graphs.empty(); }
  [[nodiscard]] const SceneGraph& first() const { return graphs.front(); }
};

bool similar(const SceneGraph& a, const SceneGraph& b) {
  if (a.topology != b.topology || a.nodes.size() != b.nodes.size()) return false;
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    if (a.nodes[i].name != b.nodes[i].name) return false;
  }
  return true;
}

bool has_background(const SceneGraph& graph) { return graph.topology == Topology::kC || graph.topology == Topology::kD; }

const std::string& held_object_of(const SceneGraph& graph) {
  const auto& node = graph.nodes.at(1);
  return node.kind == NodeKind::kUnity ? node.members.front() : node.name;
}

std::vector<UnitDraft> cut_units(const HandGraphs& hand) {
  std::vector<UnitDraft> units;
  for (std::uint64_t frame = 0; frame < hand.graphs.size(); ++frame) {
    const auto& graph = hand.graphs[frame];
    const bool continues = !units.empty() && units.back().end_frame + 1 == frame &&
                           (graph ? (!units.back().idle() && similar(units.back().first(), *graph)) : units.back().idle());
    if (!continues) units.push_back({frame, frame, {}});
    units.back().end_frame = frame;
    if (graph) units.back().graphs.push_back(*graph);
  }
  return units;
}

// Speed of `element` at `frame` over the table plane, from its poses `span` frames either side.
std::optional<double> speed_of(const PoseLookup& pose_of, const std::string& element, std::uint64_t frame, int span,
                               double frame_rate_hz) {
  if (frame < static_cast<std::uint64_t>(span)) return std::nullopt;
  const auto before = pose_of(element, frame - static_cast<std::uint64_t>(span));
  const auto after = pose_of(element, frame + static_cast<std::uint64_t>(span));
  if (!before || !after) return std::nullopt;
  return (after->position - before->position).head<2>().norm() * frame_rate_hz / (2.0 * span);
}

// Robust mode: the held object came (nearly) to rest somewhere in the unit.
bool settles(const UnitDraft& unit, const PoseLookup& pose_of, const SegmentationParameters& parameters) {
  const std::string& object = held_object_of(unit.first());
  for (std::uint64_t frame = unit.start_frame; frame <= unit.end_frame; ++frame) {
    const auto speed = speed_of(pose_of, object, frame, parameters.speed_span_frames, parameters.frame_rate_hz);
    if (speed && *speed < parameters.settle_speed_m_s) return true;
  }
  return false;
}

// An HOO unit whose OO was temporary in every frame is an HO unit (SPEC §5 filtering); then
// neighbours that have become similar merge. The robust mode also lets pass an HOO unit in
// which the held object never settles, and drops flickers shorter than minimum_unit_frames
// (between idle periods, or next to a unit of another held object).
std::vector<UnitDraft> filter_units(std::vector<UnitDraft> units, const PoseLookup& pose_of,
                                    const SegmentationParameters& parameters) {
  const auto short_unit = [&parameters](const UnitDraft& unit) {
    return unit.end_frame - unit.start_frame + 1 < static_cast<std::uint64_t>(parameters.minimum_unit_frames);
  };
  if (parameters.minimum_unit_frames > 0) {
    for (std::size_t i = 0; i < units.size(); ++i) {
      auto& unit = units[i];
      if (unit.idle() || !short_unit(unit)) continue;
      const bool isolated = (i == 0 || units[i - 1].idle()) && (i + 1 == units.size() || units[i + 1].idle());
      // A moment of another held object next to a unit (two objects moving with the hand as it
      // takes one, a tray and the cup on it) is a flicker of the choice, not a handling.
      const auto other_object_beside = [&](std::size_t j) {
        return !units[j].idle() && held_object_of(units[j].first()) != held_object_of(unit.first());
      };
      const bool switched = (i > 0 && other_object_beside(i - 1)) || (i + 1 < units.size() && other_object_beside(i + 1));
      if (isolated || switched) unit.graphs.clear();
    }
    // A short idle gap inside the handling of one object (a frame where the measures dipped under
    // a threshold) does not end the activity: the unit before it spans it.
    std::vector<UnitDraft> bridged;
    for (std::size_t i = 0; i < units.size(); ++i) {
      // (The unit before is bridged.back(): units[i - 1] has been moved from.)
      const bool gap = units[i].idle() && short_unit(units[i]) && !bridged.empty() && i + 1 < units.size() &&
                       !bridged.back().idle() && !units[i + 1].idle() &&
                       held_object_of(bridged.back().first()) == held_object_of(units[i + 1].first());
      if (gap) {
        bridged.back().end_frame = units[i].end_frame;
        continue;
      }
      bridged.push_back(std::move(units[i]));
    }
    units = std::move(bridged);
  }
  for (auto& unit : units) {
    if (unit.idle() || !has_background(unit.first())) continue;
    const bool temporary = std::all_of(unit.graphs.begin(), unit.graphs.end(),
                                       [](const SceneGraph& graph) { return graph.oo && graph.oo->type == OoType::kTemporary; });
    const bool passing = parameters.require_settling && !settles(unit, pose_of, parameters);
    if (!temporary && !passing) continue;
    for (auto& graph : unit.graphs) {
      graph.topology = graph.topology == Topology::kC ? Topology::kA : Topology::kB;
      graph.nodes.pop_back();
      graph.oo.reset();
    }
  }
  std::vector<UnitDraft> merged;
  for (auto& unit : units) {
    if (!merged.empty() && merged.back().end_frame + 1 == unit.start_frame && merged.back().idle() == unit.idle() &&
        (unit.idle() || similar(merged.back().first(), unit.first()))) {
      merged.back().end_frame = unit.end_frame;
      for (auto& graph : unit.graphs) merged.back().graphs.push_back(std::move(graph));
      continue;
    }
    merged.push_back(std::move(unit));
  }
  return merged;
}

// SPEC §5: the frame of minimum MI_ho, the earliest on ties.
const SceneGraph& representative(const UnitDraft& unit) {
  const auto found = std::min_element(unit.graphs.begin(), unit.graphs.end(),
                                      [](const SceneGraph& a, const SceneGraph& b) { return a.ho.mi < b.ho.mi; });
  return *found;
}

bool complexity_of(const UnitDraft& unit, const SegmentationParameters& parameters) {
  if (unit.idle() || !has_background(unit.first())) return false;
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& graph : unit.graphs) {
    if (parameters.complexity_over_manipulation_only && graph.ho.type != HoType::kManipulation) continue;
    if (graph.ho.mi > lowest + parameters.complexity_tolerance_bits) return true;
    lowest = std::min(lowest, graph.ho.mi);
  }
  return false;
}

InteractionUnit describe(const UnitDraft& draft, const SegmentationParameters& parameters) {
  InteractionUnit unit;
  unit.start_frame = draft.start_frame;
  unit.end_frame = draft.end_frame;
  if (draft.idle()) return unit;
  const auto& graph = draft.first();
  unit.kind = has_background(graph) ? UnitKind::kHOO : UnitKind::kHO;
  unit.object = held_object_of(graph);
  if (graph.nodes.at(1).kind == NodeKind::kUnity) unit.unity = graph.nodes.at(1).members;
  if (unit.kind == UnitKind::kHOO) {
    unit.background = graph.nodes.at(2).name;
    const bool significant = std::any_of(draft.graphs.begin(), draft.graphs.end(), [](const SceneGraph& frame_graph) {
      return frame_graph.oo && frame_graph.oo->type == OoType::kSignificant;
    });
    unit.oo = significant ? OoType::kSignificant : OoType::kTemporary;
    unit.complexity = complexity_of(draft, parameters);
  }
  return unit;
}

class PrimitiveMapper {
 public:
  PrimitiveMapper(const PoseLookup& pose_of, const SegmentationParameters& parameters)
      : pose_of_(pose_of), parameters_(parameters) {}

  // `previous` is the unit before `effect` (nullptr: start of the demonstration, or an idle unit).
  void add_transition(const UnitDraft* previous, const UnitDraft* effect, std::vector<Primitive>& primitives) const {
    const bool had_ho = previous != nullptr && !previous->idle();
    const bool has_ho = effect != nullptr && !effect->idle();
    if (has_ho && !had_ho) {
      const auto& graph = representative(*effect);
      const auto& object = held_object_of(graph);
      primitives.push_back({PrimitiveType::kMoveTo, "", object, relative(graph.hand, object, graph.frame), {}});
      primitives.push_back({PrimitiveType::kGrasp, object, "", std::nullopt, {}});
    }
    if (has_ho && has_background(effect->first())) {
      const auto& background = effect->first().nodes.at(2).name;
      const bool same_oo = had_ho && has_background(previous->first()) && previous->first().nodes.at(2).name == background;
      if (!same_oo) {
        const auto& graph = representative(*effect);
        const auto& object = held_object_of(graph);
        primitives.push_back({PrimitiveType::kMoveTo, object, background, relative(object, background, graph.frame), {}});
        if (complexity_of(*effect, parameters_)) {
          primitives.push_back({PrimitiveType::kMovePattern, object, background, std::nullopt, pattern(*effect, object, background)});
        }
      }
    }
    if (had_ho && !has_ho) {
      const auto& object = held_object_of(previous->first());
      if (!has_background(previous->first())) {
        primitives.push_back({PrimitiveType::kMoveAway, object, "", pose(object, previous->end_frame), {}});
      }
      primitives.push_back({PrimitiveType::kRelease, object, "", std::nullopt, {}});
    }
  }

 private:
  std::optional<Pose> pose(const std::string& element, std::uint64_t frame) const {
    auto value = pose_of_(element, frame);
    if (!value) throw Error(fmt::format("no pose of '{}' at frame {} for a primitive", element, frame));
    return value;
  }

  // Pose of `element` w.r.t. `reference` at `frame`.
  std::optional<Pose> relative(const std::string& element, const std::string& reference, std::uint64_t frame) const {
    return pose(reference, frame)->inverse() * *pose(element, frame);
  }

  std::vector<Pose> pattern(const UnitDraft& unit, const std::string& object, const std::string& background) const {
    std::vector<Pose> path;
    for (std::uint64_t frame = unit.start_frame; frame <= unit.end_frame;
         frame += static_cast<std::uint64_t>(parameters_.pattern_stride)) {
      path.push_back(*relative(object, background, frame));
    }
    return path;
  }

  const PoseLookup& pose_of_;
  const SegmentationParameters& parameters_;
};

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

}  // namespace

std::vector<InteractionUnit> interaction_units(const HandGraphs& hand, const PoseLookup& pose_of,
                                               const SegmentationParameters& parameters) {
  parameters.validate();
  std::vector<InteractionUnit> units;
  for (const auto& draft : filter_units(cut_units(hand), pose_of, parameters)) units.push_back(describe(draft, parameters));
  return units;
}

Segmentation segment_demonstration(const std::vector<HandGraphs>& hands, const PoseLookup& pose_of,
                                   const SegmentationParameters& parameters) {
  parameters.validate();
  Segmentation segmentation;
  segmentation.fps = parameters.frame_rate_hz;
  for (const auto& hand : hands) {
    segmentation.frames = std::max<std::uint64_t>(segmentation.frames, hand.graphs.size());
    for (auto& activity : activities_of(hand.hand, filter_units(cut_units(hand), pose_of, parameters), pose_of, parameters)) {
      segmentation.activities.push_back(std::move(activity));
    }
  }
  std::stable_sort(segmentation.activities.begin(), segmentation.activities.end(),
                   [](const Activity& a, const Activity& b) { return a.start_frame < b.start_frame; });
  return segmentation;
}

}  // namespace showme::segmentation
