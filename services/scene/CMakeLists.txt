# showme_scene: the scene graph of every frame from the information measures (docs/algorithm.md,
# "Scene graphs"): HO edges in src/ho_edge.cpp, OO edges in src/oo_edge.cpp.
showme_add_library(showme_scene
  SOURCES
    src/hand_state.cpp
    src/ho_edge.cpp
    src/interaction_signals.cpp
    src/oo_edge.cpp
    src/scene_graph_builder.cpp
    src/scene_graph_parameters.cpp
  PUBLIC_DEPENDS showme::showme_core showme::showme_infotheory
  PRIVATE_DEPENDS fmt::fmt)
