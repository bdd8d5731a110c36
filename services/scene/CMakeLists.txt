# showme_scene: the scene graph of every frame (SPEC §4) from the information measures.
showme_add_library(showme_scene
  SOURCES
    src/interaction_signals.cpp
    src/scene_graph_builder.cpp
    src/scene_graph_parameters.cpp
  PUBLIC_DEPENDS showme::showme_core showme::showme_infotheory
  PRIVATE_DEPENDS fmt::fmt)
