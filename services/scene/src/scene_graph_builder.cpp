#include "showme/scene/scene_graph_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace showme::scene {
namespace {

// What frame k-1 decided for the hand, which the rules of frame k refer back to.
struct HandState {
  std::optional<std::size_t> held;  // o_m
  HoType ho_type{HoType::kManipulation};
  std::vector<std::size_t> unity;   // members, held first; just {held} without a unity
  std::optional<std::size_t> background;
  OoType oo_type{OoType::kNone};
};

struct Candidate {
  std::size_t object;
  double distance;
};

bool contains(const std::vector<std::size_t>& values, std::size_t value) {
  return std::find(values.begin(), values.end(), value) != values.end();
}

void sort_by_distance(std::vector<Candidate>& candidates) {
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
}

class SceneGraphBuilder {
 public:
  SceneGraphBuilder(const InteractionSignals& signals, std::size_t hand, const SceneGraphParameters& parameters,
                    const ObjectSizes& object_sizes)
      : signals_(signals), hand_(hand), parameters_(parameters), object_sizes_(object_sizes) {}

  std::optional<SceneGraph> build(Frame frame) {
    HandState next;
    if (!find_hand_object(frame, next)) {
      state_ = HandState{};
      return std::nullopt;
    }
    if (next.ho_type == HoType::kManipulation) grow_unity(frame, next);
    find_background(frame, next);
    state_ = next;
    return graph_of(frame, next);
  }

 private:
  bool under_hand(std::size_t object, Frame frame) const {
    if (object >= object_sizes_.size() || !object_sizes_[object]) return false;
    const auto hand = signals_.hand_pose(hand_, frame);
    const auto pose = signals_.object_pose(object, frame);
    if (!hand || !pose) return false;
    const Eigen::Vector3d local = pose->orientation.conjugate() * (hand->position - pose->position);
    const auto& size = *object_sizes_[object];
    return std::abs(local.x()) <= 0.5 * size[0] + parameters_.footprint_margin &&
           std::abs(local.y()) <= 0.5 * size[1] + parameters_.footprint_margin;
  }

  [[nodiscard]] double footprint_area(std::size_t object) const {
    const auto& size = object_sizes_[object];
    return size ? (*size)[0] * (*size)[1] : 0.0;
  }

  // SPEC: MI above epsilon. Robust mode: and the object moves at all.
  [[nodiscard]] bool manipulated(std::size_t object, const PairMeasures& measures, Frame frame) const {
    if (measures.mutual_information_bits <= parameters_.epsilon_mi_bits) return false;
    if (parameters_.minimum_motion_m <= 0.0) return true;
    const auto extent = signals_.object_motion_extent(object, frame);
    return extent && *extent > parameters_.minimum_motion_m;
  }

  // Robust mode: the largest manipulated object under the hand goes before nearer ones that move
  // with it.
  void put_object_under_hand_first(std::vector<Candidate>& candidates, Frame frame) const {
    auto chosen = candidates.end();
    for (auto candidate = candidates.begin(); candidate != candidates.end(); ++candidate) {
      if (candidate->distance >= parameters_.hand_object_distance) break;
      const auto& measures = *signals_.hand_object(hand_, candidate->object, frame);
      if (!manipulated(candidate->object, measures, frame) || !under_hand(candidate->object, frame)) continue;
      if (chosen == candidates.end() || footprint_area(candidate->object) > footprint_area(chosen->object)) chosen = candidate;
    }
    if (chosen != candidates.end()) std::rotate(candidates.begin(), chosen, chosen + 1);
  }

  // SPEC §4.1: the nearest object within d_ho that is manipulated, or still held after a
  // manipulation (contact-only). A unity carried at k-1 continues while the HO is with any member.
  bool find_hand_object(Frame frame, HandState& next) {
    std::vector<Candidate> candidates;
    for (std::size_t object = 0; object < signals_.object_count(); ++object) {
      if (const auto& measures = signals_.hand_object(hand_, object, frame)) {
        candidates.push_back({object, measures->average_distance});
      }
    }
    sort_by_distance(candidates);
    if (parameters_.prefer_object_under_hand && !state_.held) put_object_under_hand_first(candidates, frame);
    for (const auto& candidate : candidates) {
      if (candidate.distance >= parameters_.hand_object_distance) break;
      const auto& measures = *signals_.hand_object(hand_, candidate.object, frame);
      const bool held_before = state_.held && contains(state_.unity, candidate.object);
      std::optional<HoType> type;
      if (manipulated(candidate.object, measures, frame)) {
        type = HoType::kManipulation;
      } else if (held_before &&
                 (state_.ho_type == HoType::kContactOnly ||
                  signals_.hand_object_mi_trend(hand_, candidate.object, frame) == Trend::kDecreasing)) {
        type = HoType::kContactOnly;
      }
      if (!type) continue;
      next.ho_type = *type;
      if (held_before) {
        next.held = state_.held;
        next.unity = state_.unity;
      } else {
        next.held = candidate.object;
        next.unity = {candidate.object};
      }
      ho_object_ = candidate.object;
      return true;
    }
    return false;
  }

  bool moves_with(std::size_t held, std::size_t other, Frame frame) const {
    const auto a = signals_.object_displacement(held, frame);
    const auto b = signals_.object_displacement(other, frame);
    if (!a || !b) return false;
    if (a->norm() <= parameters_.minimum_displacement || b->norm() <= parameters_.minimum_displacement) return false;
    const double cosine = a->dot(*b) / (a->norm() * b->norm());
    const double angle = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi;
    return angle <= parameters_.same_direction_degrees;
  }

  // SPEC §4.2: objects close to the held one, sharing information with it and moving the same way.
  void grow_unity(Frame frame, HandState& next) const {
    const std::size_t held = *next.held;
    std::vector<Candidate> candidates;
    for (std::size_t object = 0; object < signals_.object_count(); ++object) {
      if (contains(next.unity, object)) continue;
      if (const auto& measures = signals_.object_object(held, object, frame)) {
        candidates.push_back({object, measures->average_distance});
      }
    }
    sort_by_distance(candidates);
    for (const auto& candidate : candidates) {
      const auto& measures = *signals_.object_object(held, candidate.object, frame);
      if (candidate.distance >= parameters_.object_object_distance) break;
      if (measures.mutual_information_bits <= parameters_.epsilon_mi_bits) continue;
      if (!moves_with(held, candidate.object, frame)) continue;
      if (next.unity.size() >= 2) {
        std::vector<std::size_t> members = next.unity;
        members.push_back(candidate.object);
        const auto co_information = signals_.co_information(members, frame);
        if (!co_information || *co_information <= 0.0) continue;
      }
      next.unity.push_back(candidate.object);
    }
    const bool grew = next.unity.size() > (state_.held == next.held ? state_.unity.size() : 1);
    if (grew && parameters_.prefer_object_under_hand) hold_largest_member_under_hand(next, frame);
    // Scene order after the held object, so the unity's name does not depend on the order in
    // which its members joined.
    std::sort(next.unity.begin() + 1, next.unity.end());
  }

  // Robust mode: when a unity forms, the hand holds its largest member under the hand (the tray,
  // not a cup on it whose MI crossed epsilon a frame earlier).
  void hold_largest_member_under_hand(HandState& next, Frame frame) const {
    auto chosen = next.unity.end();
    for (auto member = next.unity.begin(); member != next.unity.end(); ++member) {
      if (!under_hand(*member, frame)) continue;
      if (chosen == next.unity.end() || footprint_area(*member) > footprint_area(*chosen)) chosen = member;
    }
    if (chosen == next.unity.end() || chosen == next.unity.begin()) return;
    std::iter_swap(next.unity.begin(), chosen);
    next.held = next.unity.front();
  }

  // Distance of a background candidate to the held object or unity: its nearest member.
  std::optional<Candidate> distance_to_unity(const HandState& next, std::size_t object, Frame frame,
                                             std::size_t& nearest_member) const {
    std::optional<Candidate> best;
    for (const auto member : next.unity) {
      const auto& measures = signals_.object_object(member, object, frame);
      if (measures && (!best || measures->average_distance < best->distance)) {
        best = Candidate{object, measures->average_distance};
        nearest_member = member;
      }
    }
    return best;
  }

  // SPEC §4.3: the nearest remaining object within d_oo; a significant OO stays significant as
  // long as it is the OO, i.e. until its distance reaches d_oo or another object is nearer.
  void find_background(Frame frame, HandState& next) const {
    std::size_t member = 0;
    std::vector<Candidate> candidates;
    std::vector<std::size_t> nearest_members;
    for (std::size_t object = 0; object < signals_.object_count(); ++object) {
      if (contains(next.unity, object)) continue;
      if (const auto candidate = distance_to_unity(next, object, frame, member)) {
        candidates.push_back(*candidate);
      }
    }
    sort_by_distance(candidates);
    if (candidates.empty() || candidates.front().distance >= parameters_.object_object_distance) return;
    const std::size_t background = candidates.front().object;
    (void)distance_to_unity(next, background, frame, member);
    const bool was_significant = state_.background == background && state_.oo_type == OoType::kSignificant &&
                                 state_.held == next.held;
    const bool settling = next.ho_type == HoType::kManipulation &&
                          signals_.object_object_distance_entropy_trend(member, background, frame) == Trend::kDecreasing;
    next.background = background;
    next.oo_type = (next.ho_type == HoType::kContactOnly || was_significant || settling) ? OoType::kSignificant
                                                                                         : OoType::kTemporary;
  }

  SceneGraph graph_of(Frame frame, const HandState& next) const {
    SceneGraph graph;
    graph.hand = signals_.hand_name(hand_);
    graph.frame = static_cast<std::uint64_t>(frame);
    graph.time_s = static_cast<double>(frame) / parameters_.frame_rate_hz;
    graph.nodes.push_back({graph.hand, NodeKind::kHand, signals_.hand_pose(hand_, frame).value_or(Pose{}), {}});
    SceneNode held;
    if (next.unity.size() > 1) {
      held.kind = NodeKind::kUnity;
      for (const auto member : next.unity) held.members.push_back(signals_.object_name(member));
      held.name = unity_name(held.members);
      held.pose = signals_.object_pose(nearest_to_hand(next, frame), frame).value_or(Pose{});
    } else {
      held.kind = NodeKind::kObject;
      held.name = signals_.object_name(*next.held);
      held.pose = signals_.object_pose(*next.held, frame).value_or(Pose{});
    }
    graph.ho = {graph.hand, held.name, next.ho_type,
                signals_.hand_object(hand_, ho_object_, frame)->mutual_information_bits};
    graph.nodes.push_back(held);
    if (next.background) {
      const auto& name = signals_.object_name(*next.background);
      graph.nodes.push_back({name, NodeKind::kObject, signals_.object_pose(*next.background, frame).value_or(Pose{}), {}});
      graph.oo = OoEdge{held.name, name, next.oo_type};
    }
    const bool unity = next.unity.size() > 1;
    graph.topology = next.background ? (unity ? Topology::kD : Topology::kC) : (unity ? Topology::kB : Topology::kA);
    return graph;
  }

  std::size_t nearest_to_hand(const HandState& next, Frame frame) const {
    std::size_t nearest = *next.held;
    double best = std::numeric_limits<double>::infinity();
    for (const auto member : next.unity) {
      const auto& measures = signals_.hand_object(hand_, member, frame);
      if (measures && measures->average_distance < best) {
        best = measures->average_distance;
        nearest = member;
      }
    }
    return nearest;
  }

  const InteractionSignals& signals_;
  std::size_t hand_;
  const SceneGraphParameters& parameters_;
  const ObjectSizes& object_sizes_;
  HandState state_;
  std::size_t ho_object_{0};  // the object whose HO qualified at the current frame
};

}  // namespace

std::vector<std::optional<SceneGraph>> build_scene_graphs(const InteractionSignals& signals, std::size_t hand,
                                                          const SceneGraphParameters& parameters,
                                                          const ObjectSizes& object_sizes) {
  parameters.validate();
  SceneGraphBuilder builder(signals, hand, parameters, object_sizes);
  std::vector<std::optional<SceneGraph>> graphs;
  graphs.reserve(static_cast<std::size_t>(signals.frame_count()));
  for (Frame frame = 0; frame < signals.frame_count(); ++frame) graphs.push_back(builder.build(frame));
  return graphs;
}

std::string unity_name(const std::vector<std::string>& members) {
  std::string name;
  for (const auto& member : members) name += (name.empty() ? "" : "+") + member;
  return name;
}

const std::string& held_object(const SceneGraph& graph) {
  for (const auto& node : graph.nodes) {
    if (node.name == graph.ho.target) return node.kind == NodeKind::kUnity ? node.members.front() : node.name;
  }
  return graph.ho.target;
}

}  // namespace showme::scene
