# showme_segmentation: interaction units, activities and primitives from scene graphs
# (docs/algorithm.md, "Segmentation"), one source file for each.
showme_add_library(showme_segmentation
  SOURCES
    src/activity.cpp
    src/interaction_unit.cpp
    src/primitive.cpp
    src/segmentation_parameters.cpp
    src/task_segmenter.cpp
  PUBLIC_DEPENDS showme::showme_core
  PRIVATE_DEPENDS fmt::fmt)
