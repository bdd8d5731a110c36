# The visual report: its sections, its curves against the signals, display decimation.
add_executable(test_report_analysis_report test_analysis_report.cpp)
target_link_libraries(test_report_analysis_report PRIVATE showme::showme_report GTest::gtest_main)
target_compile_definitions(test_report_analysis_report PRIVATE SHOWME_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
showme_target_defaults(test_report_analysis_report)
gtest_discover_tests(test_report_analysis_report)

# The Behavior Tree diagram: a box per node, an edge per child, boxes apart, text escaped.
add_executable(test_report_behavior_tree_diagram test_behavior_tree_diagram.cpp)
target_link_libraries(test_report_behavior_tree_diagram PRIVATE showme::showme_report GTest::gtest_main)
target_compile_definitions(test_report_behavior_tree_diagram PRIVATE SHOWME_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
showme_target_defaults(test_report_behavior_tree_diagram)
gtest_discover_tests(test_report_behavior_tree_diagram)

add_executable(test_report_in_browser test_report_in_browser.cpp)
target_link_libraries(test_report_in_browser PRIVATE showme_test_support GTest::gtest_main)
target_compile_definitions(test_report_in_browser PRIVATE SHOWME_BINARY="$<TARGET_FILE:showme>" SHOWME_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(test_report_in_browser showme)
showme_target_defaults(test_report_in_browser)
gtest_discover_tests(test_report_in_browser PROPERTIES TIMEOUT 600)

add_executable(test_report_replica_section test_replica_section.cpp)
target_link_libraries(test_report_replica_section PRIVATE showme::showme_report GTest::gtest_main)
showme_target_defaults(test_report_replica_section)
gtest_discover_tests(test_report_replica_section)

add_executable(test_report_keyframes test_keyframes.cpp)
target_link_libraries(test_report_keyframes PRIVATE showme::showme_report GTest::gtest_main)
target_compile_definitions(test_report_keyframes PRIVATE SHOWME_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
showme_target_defaults(test_report_keyframes)
gtest_discover_tests(test_report_keyframes)
