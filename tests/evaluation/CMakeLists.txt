# Tests of showme_evaluation: the comparison with ground truth, the confusion table, the summaries
# and the velocity baseline on scripted demonstrations.
foreach(unit segmentation_comparison interaction_confusion evaluation_summary velocity_segmenter)
  add_executable(test_evaluation_${unit} test_${unit}.cpp)
  target_link_libraries(test_evaluation_${unit} PRIVATE showme::showme_evaluation showme_test_support fmt::fmt GTest::gtest_main)
  showme_target_defaults(test_evaluation_${unit})
  gtest_discover_tests(test_evaluation_${unit})
endforeach()

# `showme eval` as the real binary, run as a child process.
add_executable(test_evaluation_eval_command test_eval_command.cpp)
target_link_libraries(test_evaluation_eval_command PRIVATE showme_test_support nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_evaluation_eval_command PRIVATE SHOWME_BINARY="$<TARGET_FILE:showme>")
add_dependencies(test_evaluation_eval_command showme)
showme_target_defaults(test_evaluation_eval_command)
gtest_discover_tests(test_evaluation_eval_command)
