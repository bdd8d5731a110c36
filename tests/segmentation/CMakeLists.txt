# Interaction units, activities and primitives from scene graphs.
showme_add_test(test_segmentation_task_segmenter
  SOURCES test_task_segmenter.cpp
  DEPENDS showme::showme_analysis showme::showme_bt showme_test_support fmt::fmt)
