// The scene graph of one frame for one hand (docs/algorithm.md, "Scene graphs"): the held object
// or moving unity, an optional background object, and the HO and OO edges with their interaction
// types.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "showme/core/pose.hpp"

namespace showme {

enum class NodeKind { kHand, kObject, kUnity };
enum class HoType { kManipulation, kContactOnly };
// kNone stands where no OO exists (an HO unit); an OO edge never carries it.
enum class OoType { kNone, kSignificant, kTemporary };
// A = h->o; B = h->u_m; C = h->o->o_j; D = h->u_m->o_j.
enum class Topology { kA, kB, kC, kD };

struct SceneNode {
  std::string name;
  NodeKind kind{NodeKind::kObject};
  Pose pose;
  std::vector<std::string> members;  // the unity's members; empty for a hand or an object
  friend bool operator==(const SceneNode&, const SceneNode&) = default;
};

struct HoEdge {
  std::string hand;
  std::string target;
  HoType type{HoType::kManipulation};
  double mi{0.0};
  friend bool operator==(const HoEdge&, const HoEdge&) = default;
};

struct OoEdge {
  std::string source;
  std::string target;
  OoType type{OoType::kTemporary};
  friend bool operator==(const OoEdge&, const OoEdge&) = default;
};

struct SceneGraph {
  std::string demonstration;
  std::string hand;
  std::uint64_t frame{0};
  double time_s{0.0};
  Topology topology{Topology::kA};
  std::vector<SceneNode> nodes;
  HoEdge ho;
  std::optional<OoEdge> oo;
  friend bool operator==(const SceneGraph&, const SceneGraph&) = default;
};

// Two graphs of one frame that say the same: who interacts with what, and how. The MI in them may
// differ in its last bits between a streamed context's analysis and the whole demonstration's.
[[nodiscard]] bool same_interaction(const SceneGraph& a, const SceneGraph& b);

}  // namespace showme
