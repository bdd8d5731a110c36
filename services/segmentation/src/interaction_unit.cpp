#include "interaction_unit.hpp"

#include <algorithm>
#include <limits>
#include <optional>

namespace showme::segmentation::detail {
namespace {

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

}  // namespace

bool similar(const SceneGraph& a, const SceneGraph& b) {
  if (a.topology != b.topology || a.nodes.size() != b.nodes.size()) return false;
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    if (a.nodes[i].name != b.nodes[i].name) return false;
  }
  return true;
}

bool has_background(const SceneGraph& graph) {
  return graph.topology == Topology::kC || graph.topology == Topology::kD;
}

const std::string& held_object_of(const SceneGraph& graph) {
  const auto& node = graph.nodes.at(1);
  return node.kind == NodeKind::kUnity ? node.members.front() : node.name;
}

std::vector<UnitDraft> cut_units(const HandGraphs& hand) {
  std::vector<UnitDraft> units;
  for (std::uint64_t frame = 0; frame < hand.graphs.size(); ++frame) {
    const auto& graph = hand.graphs[frame];
    const bool continues =
        !units.empty() && units.back().end_frame + 1 == frame &&
        (graph ? (!units.back().idle() && similar(units.back().first(), *graph)) : units.back().idle());
    if (!continues) units.push_back({frame, frame, {}});
    units.back().end_frame = frame;
    if (graph) units.back().graphs.push_back(*graph);
  }
  return units;
}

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
      const bool switched =
          (i > 0 && other_object_beside(i - 1)) || (i + 1 < units.size() && other_object_beside(i + 1));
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
    const bool temporary = std::all_of(unit.graphs.begin(), unit.graphs.end(), [](const SceneGraph& graph) {
      return graph.oo && graph.oo->type == OoType::kTemporary;
    });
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

// The frame of minimum MI_ho, the earliest on ties.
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

}  // namespace showme::segmentation::detail
