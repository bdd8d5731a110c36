# Tests of the demonstration generator: ground truth checked against the script's own motion (never
# by running the analysis), determinism, the segmentation.json reader, the committed benchmarks.
foreach(_unit task_catalog demonstration_generator ground_truth_json benchmark_definition motion_script)
  showme_add_test(test_dataset_${_unit} SOURCES test_${_unit}.cpp DEPENDS showme::showme_dataset fmt::fmt)
endforeach()
