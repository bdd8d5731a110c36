# The scene graph builder: HO and OO edges from the measures.
showme_add_test(test_scene_scene_graph_builder
  SOURCES test_scene_graph_builder.cpp DEPENDS showme::showme_scene showme_test_support fmt::fmt)
