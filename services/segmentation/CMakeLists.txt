# showme_segmentation: interaction units, activities and primitives (SPEC §5) from scene graphs.
showme_add_library(showme_segmentation
  SOURCES
    src/segmentation_parameters.cpp
    src/task_segmenter.cpp
  PUBLIC_DEPENDS showme::showme_core
  PRIVATE_DEPENDS fmt::fmt)
