#include "showme/scene/scene_graph_builder.hpp"

#include <limits>

#include "hand_state.hpp"
#include "ho_edge.hpp"
#include "oo_edge.hpp"

namespace showme::scene {
namespace {

using detail::HandContext;
using detail::HandState;

// Frame by frame for one hand: the HO first (no HO, no graph), then the unity a manipulation
// carries, then the background; each decision may look back at what frame k-1 decided.
class SceneGraphBuilder {
 public:
  SceneGraphBuilder(const InteractionSignals& signals, std::size_t hand, const SceneGraphParameters& parameters,
                    const ObjectSizes& object_sizes)
      : context_{signals, hand, parameters, object_sizes} {}

  std::optional<SceneGraph> build(Frame frame) {
    HandState next;
    if (!detail::find_hand_object(context_, state_, frame, next, ho_object_)) {
      state_ = HandState{};
      return std::nullopt;
    }
    if (next.ho_type == HoType::kManipulation) detail::grow_unity(context_, state_, frame, next);
    detail::find_background(context_, state_, frame, next);
    state_ = next;
    return graph_of(frame, next);
  }

 private:
  SceneGraph graph_of(Frame frame, const HandState& next) const {
    SceneGraph graph;
    graph.hand = context_.signals.hand_name(context_.hand);
    graph.frame = static_cast<std::uint64_t>(frame);
    graph.time_s = static_cast<double>(frame) / context_.parameters.frame_rate_hz;
    graph.nodes.push_back(
        {graph.hand, NodeKind::kHand, context_.signals.hand_pose(context_.hand, frame).value_or(Pose{}), {}});
    SceneNode held;
    if (next.unity.size() > 1) {
      held.kind = NodeKind::kUnity;
      for (const auto member : next.unity) held.members.push_back(context_.signals.object_name(member));
      held.name = unity_name(held.members);
      held.pose = context_.signals.object_pose(nearest_to_hand(next, frame), frame).value_or(Pose{});
    } else {
      held.kind = NodeKind::kObject;
      held.name = context_.signals.object_name(*next.held);
      held.pose = context_.signals.object_pose(*next.held, frame).value_or(Pose{});
    }
    graph.ho = {graph.hand, held.name, next.ho_type,
                context_.signals.hand_object(context_.hand, ho_object_, frame)->mutual_information_bits};
    graph.nodes.push_back(held);
    if (next.background) {
      const auto& name = context_.signals.object_name(*next.background);
      graph.nodes.push_back(
          {name, NodeKind::kObject, context_.signals.object_pose(*next.background, frame).value_or(Pose{}), {}});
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
      const auto& measures = context_.signals.hand_object(context_.hand, member, frame);
      if (measures && measures->average_distance < best) {
        best = measures->average_distance;
        nearest = member;
      }
    }
    return nearest;
  }

  HandContext context_;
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
