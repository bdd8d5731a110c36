#include "showme/evaluation/velocity_segmenter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "showme/core/error.hpp"
#include "showme/infotheory/gap_filler.hpp"
#include "showme/infotheory/trend.hpp"
#include "showme/scene/scene_graph_builder.hpp"

namespace showme::evaluation {
namespace {

using Vector2 = Eigen::Vector2d;

// One element's gap-filled track and, per frame, its averaged planar position and velocity
// (both absent near the ends and around long gaps, where the averaging window is incomplete).
struct Kinematics {
  std::string name;
  infotheory::Track track;
  std::vector<std::optional<Vector2>> position;
  std::vector<std::optional<Vector2>> velocity;

  [[nodiscard]] bool known(std::size_t frame) const { return frame < velocity.size() && velocity[frame].has_value(); }
  [[nodiscard]] double speed(std::size_t frame) const { return velocity[frame]->norm(); }
};

Kinematics kinematics_of(std::string name, const infotheory::Track& detections, const VelocityParameters& parameters) {
  Kinematics element{std::move(name), infotheory::fill_gaps(detections, parameters.max_gap), {}, {}};
  const auto frames = element.track.size();
  const auto n = static_cast<std::size_t>(parameters.smoothing_half_window);
  element.position.assign(frames, std::nullopt);
  element.velocity.assign(frames, std::nullopt);
  for (std::size_t k = n; k + n < frames; ++k) {
    Vector2 sum = Vector2::Zero();
    bool complete = true;
    for (std::size_t j = k - n; j <= k + n && complete; ++j) {
      complete = element.track[j].has_value();
      if (complete) sum += element.track[j]->position.head<2>();
    }
    if (complete) element.position[k] = sum / static_cast<double>(2 * n + 1);
  }
  const double span_s = static_cast<double>(2 * n) / parameters.frame_rate_hz;
  for (std::size_t k = n; k + n < frames; ++k) {
    if (element.position[k - n] && element.position[k] && element.position[k + n]) {
      element.velocity[k] = (*element.position[k + n] - *element.position[k - n]) / span_s;
    }
  }
  return element;
}

// What frame k-1 decided for the hand (the velocity mirror of the scene-graph builder's state).
struct HandState {
  std::optional<std::size_t> held;
  HoType ho_type{HoType::kManipulation};
  std::vector<std::size_t> unity;  // held first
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

class VelocityGraphBuilder {
 public:
  VelocityGraphBuilder(const Kinematics& hand, const std::vector<Kinematics>& objects,
                       const VelocityParameters& parameters)
      : hand_(hand), objects_(objects), parameters_(parameters) {}

  std::optional<SceneGraph> build(std::size_t frame) {
    HandState next;
    if (!hand_.known(frame) || !find_hand_object(frame, next)) {
      state_ = HandState{};
      speed_history_.clear();
      return std::nullopt;
    }
    speed_history_.push_back(objects_[*next.held].speed(frame));
    if (next.ho_type == HoType::kManipulation) grow_unity(frame, next);
    find_background(frame, next);
    state_ = next;
    return graph_of(frame, next);
  }

 private:
  [[nodiscard]] double distance(const Kinematics& a, const Kinematics& b, std::size_t frame) const {
    return (*a.position[frame] - *b.position[frame]).norm();
  }
  [[nodiscard]] double relative_speed(const Kinematics& a, const Kinematics& b, std::size_t frame) const {
    return (*a.velocity[frame] - *b.velocity[frame]).norm();
  }
  [[nodiscard]] bool moving_together(const Kinematics& a, const Kinematics& b, std::size_t frame) const {
    return a.speed(frame) > parameters_.moving_speed && b.speed(frame) > parameters_.moving_speed &&
           relative_speed(a, b, frame) < parameters_.relative_speed;
  }

  // HO: the nearest object within d_ho moving with the hand (manipulation), or held at k-1 and,
  // with the hand, nearly still (contact-only; never without a manipulation before it).
  bool find_hand_object(std::size_t frame, HandState& next) {
    std::vector<Candidate> candidates;
    for (std::size_t object = 0; object < objects_.size(); ++object) {
      if (objects_[object].known(frame)) candidates.push_back({object, distance(hand_, objects_[object], frame)});
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
    for (const auto& candidate : candidates) {
      if (candidate.distance >= parameters_.hand_object_distance) break;
      const auto& object = objects_[candidate.object];
      const bool held_before = state_.held && contains(state_.unity, candidate.object);
      std::optional<HoType> type;
      if (moving_together(hand_, object, frame)) {
        type = HoType::kManipulation;
      } else if (held_before && hand_.speed(frame) < parameters_.still_speed &&
                 object.speed(frame) < parameters_.still_speed) {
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
        speed_history_.clear();
      }
      return true;
    }
    return false;
  }

  // Dynamic OO: another object within d_oo of the held one, both moving, hardly moving w.r.t. it.
  void grow_unity(std::size_t frame, HandState& next) const {
    const auto& held = objects_[*next.held];
    for (std::size_t object = 0; object < objects_.size(); ++object) {
      if (contains(next.unity, object) || !objects_[object].known(frame)) continue;
      if (distance(held, objects_[object], frame) >= parameters_.object_object_distance) continue;
      if (moving_together(held, objects_[object], frame)) next.unity.push_back(object);
    }
    std::sort(next.unity.begin() + 1, next.unity.end());
  }

  [[nodiscard]] std::optional<double> distance_to_unity(const HandState& next, std::size_t object,
                                                        std::size_t frame) const {
    if (!objects_[object].known(frame)) return std::nullopt;
    std::optional<double> best;
    for (const auto member : next.unity) {
      if (!objects_[member].known(frame)) continue;
      const double d = distance(objects_[member], objects_[object], frame);
      if (!best || d < *best) best = d;
    }
    return best;
  }

  // Static OO: the nearest other object within d_oo; significant when the HO is contact-only, it
  // was significant at k-1 (it then keeps its place until d_oo), or the held object is slowing.
  void find_background(std::size_t frame, HandState& next) const {
    if (state_.background && state_.oo_type == OoType::kSignificant && state_.held == next.held &&
        !contains(next.unity, *state_.background)) {
      const auto kept = distance_to_unity(next, *state_.background, frame);
      if (kept && *kept < parameters_.object_object_distance) {
        next.background = state_.background;
        next.oo_type = OoType::kSignificant;
        return;
      }
    }
    std::optional<Candidate> nearest;
    for (std::size_t object = 0; object < objects_.size(); ++object) {
      if (contains(next.unity, object)) continue;
      const auto d = distance_to_unity(next, object, frame);
      if (d && (!nearest || *d < nearest->distance)) nearest = Candidate{object, *d};
    }
    if (!nearest || nearest->distance >= parameters_.object_object_distance) return;
    const bool slowing = next.ho_type == HoType::kManipulation &&
                         infotheory::trend_of(std::span<const double>(speed_history_), parameters_.trend_length) ==
                             infotheory::Trend::kDecreasing;
    next.background = nearest->object;
    next.oo_type = next.ho_type == HoType::kContactOnly || slowing ? OoType::kSignificant : OoType::kTemporary;
  }

  [[nodiscard]] Pose pose_at(const Kinematics& element, std::size_t frame) const {
    return element.track[frame].value_or(Pose{});
  }

  [[nodiscard]] SceneGraph graph_of(std::size_t frame, const HandState& next) const {
    SceneGraph graph;
    graph.hand = hand_.name;
    graph.frame = frame;
    graph.time_s = static_cast<double>(frame) / parameters_.frame_rate_hz;
    graph.nodes.push_back({hand_.name, NodeKind::kHand, pose_at(hand_, frame), {}});
    SceneNode held;
    const auto& held_object = objects_[*next.held];
    if (next.unity.size() > 1) {
      held.kind = NodeKind::kUnity;
      for (const auto member : next.unity) held.members.push_back(objects_[member].name);
      held.name = scene::unity_name(held.members);
    } else {
      held.name = held_object.name;
    }
    held.pose = pose_at(held_object, frame);
    graph.ho = {hand_.name, held.name, next.ho_type, held_object.speed(frame)};
    graph.nodes.push_back(held);
    if (next.background) {
      const auto& background = objects_[*next.background];
      graph.nodes.push_back({background.name, NodeKind::kObject, pose_at(background, frame), {}});
      graph.oo = OoEdge{held.name, background.name, next.oo_type};
    }
    const bool unity = next.unity.size() > 1;
    graph.topology = next.background ? (unity ? Topology::kD : Topology::kC) : (unity ? Topology::kB : Topology::kA);
    return graph;
  }

  const Kinematics& hand_;
  const std::vector<Kinematics>& objects_;
  const VelocityParameters& parameters_;
  HandState state_;
  std::vector<double> speed_history_;  // the held object's speed since its HO began
};

}  // namespace

void VelocityParameters::validate() const {
  const auto positive = [](const char* name, double value) {
    if (!std::isfinite(value) || value <= 0.0) {
      throw InvalidInputError(fmt::format("velocity parameter {} = {} must be positive", name, value));
    }
  };
  if (smoothing_half_window < 1) {
    throw InvalidInputError(
        fmt::format("velocity parameter smoothing_half_window = {} must be >= 1", smoothing_half_window));
  }
  positive("moving_speed", moving_speed);
  positive("still_speed", still_speed);
  positive("relative_speed", relative_speed);
  positive("hand_object_distance", hand_object_distance);
  positive("object_object_distance", object_object_distance);
  positive("frame_rate_hz", frame_rate_hz);
  if (trend_length < 2)
    throw InvalidInputError(fmt::format("velocity parameter trend_length = {} must be >= 2", trend_length));
  if (!std::isfinite(complexity_tolerance) || complexity_tolerance < 0.0) {
    throw InvalidInputError(
        fmt::format("velocity parameter complexity_tolerance = {} must be >= 0", complexity_tolerance));
  }
  if (max_gap < 0) throw InvalidInputError(fmt::format("velocity parameter max_gap = {} must be >= 0", max_gap));
}

VelocityAnalysis analyze_by_velocity(const PoseStream& poses, const SceneDescription& scene,
                                     const VelocityParameters& parameters) {
  parameters.validate();
  const auto frames = static_cast<std::size_t>(poses.frame_count());
  std::map<std::string, infotheory::Track> detections;
  for (const auto& hand : scene.hands) detections[hand].resize(frames);
  for (const auto& object : scene.objects) detections[object.name].resize(frames);
  for (const auto& sample : poses.samples) {
    const auto track = detections.find(sample.element);
    if (track != detections.end()) track->second[static_cast<std::size_t>(sample.frame)] = sample.pose;
  }
  std::vector<Kinematics> objects;
  for (const auto& object : scene.objects)
    objects.push_back(kinematics_of(object.name, detections.at(object.name), parameters));
  std::vector<Kinematics> hands;
  for (const auto& hand : scene.hands) hands.push_back(kinematics_of(hand, detections.at(hand), parameters));

  VelocityAnalysis analysis;
  for (const auto& hand : hands) {
    VelocityGraphBuilder builder(hand, objects, parameters);
    segmentation::HandGraphs graphs{hand.name, {}};
    graphs.graphs.reserve(frames);
    for (std::size_t frame = 0; frame < frames; ++frame) graphs.graphs.push_back(builder.build(frame));
    analysis.hands.push_back(std::move(graphs));
  }
  std::map<std::string, const Kinematics*> by_name;
  for (const auto& element : hands) by_name[element.name] = &element;
  for (const auto& element : objects) by_name[element.name] = &element;
  segmentation::SegmentationParameters segmentation_parameters;
  segmentation_parameters.complexity_tolerance_bits = parameters.complexity_tolerance;
  segmentation_parameters.frame_rate_hz = parameters.frame_rate_hz;
  analysis.segmentation = segmentation::segment_demonstration(
      analysis.hands,
      [&by_name](const std::string& element, std::uint64_t frame) -> std::optional<Pose> {
        const auto found = by_name.find(element);
        if (found == by_name.end() || frame >= found->second->track.size()) return std::nullopt;
        return found->second->track[frame];
      },
      segmentation_parameters);
  analysis.segmentation.frames = frames;
  return analysis;
}

}  // namespace showme::evaluation
