# showme_bt: the Behavior Tree of a task plan (docs/algorithm.md, "Behavior Tree") as
# BehaviorTree.CPP v4 XML, and the loader that reads and validates such a file. BehaviorTree.CPP
# itself is not needed: tinyxml2 (which it uses) writes and parses the XML.
# GLOBAL: showme_bt is static, so its consumers in other directories link tinyxml2 too and must
# see the imported target.
find_package(tinyxml2 REQUIRED GLOBAL)
find_package(fmt REQUIRED)

showme_add_library(showme_bt
  SOURCES
    src/activity_tree.cpp
    src/behavior_tree.cpp
    src/behavior_tree_xml_loader.cpp
    src/behavior_tree_xml_writer.cpp
    src/node_model.cpp
    src/node_registry.cpp
    src/pose_text.cpp
  PUBLIC_DEPENDS showme::showme_core
  PRIVATE_DEPENDS tinyxml2::tinyxml2 fmt::fmt)
