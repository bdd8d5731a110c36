#include "showme/core/scene_graph.hpp"

namespace showme {

bool same_interaction(const SceneGraph& a, const SceneGraph& b) {
  if (a.frame != b.frame || a.hand != b.hand || a.topology != b.topology || a.ho.target != b.ho.target ||
      a.ho.type != b.ho.type || a.oo != b.oo || a.nodes.size() != b.nodes.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    if (a.nodes[i].name != b.nodes[i].name || a.nodes[i].members != b.nodes[i].members) return false;
  }
  return true;
}

}  // namespace showme
