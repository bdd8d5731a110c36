# Tests of the demonstration generator: ground truth checked against the script's own motion (never
# by running the analysis), determinism, the segmentation.json reader, the committed benchmarks.
foreach(_unit task_catalog demonstration_generator ground_truth_json benchmark_definition)
  add_executable(test_dataset_${_unit} test_${_unit}.cpp)
  target_link_libraries(test_dataset_${_unit} PRIVATE showme::showme_dataset fmt::fmt GTest::gtest_main)
  target_compile_definitions(test_dataset_${_unit} PRIVATE SHOWME_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  showme_target_defaults(test_dataset_${_unit})
  gtest_discover_tests(test_dataset_${_unit})
endforeach()
