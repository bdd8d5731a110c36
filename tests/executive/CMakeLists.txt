# The executive: Behavior Tree execution on the simulated Panda, and the paper's replica experiment
# (a demonstration's plan replayed in new arrangements of its objects).
add_executable(test_executive_replica test_replica.cpp)
target_link_libraries(test_executive_replica PRIVATE showme::showme_executive showme::showme_analysis showme::showme_dataset GTest::gtest_main)
target_compile_definitions(test_executive_replica PRIVATE SHOWME_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
showme_target_defaults(test_executive_replica)
gtest_discover_tests(test_executive_replica PROPERTIES TIMEOUT 600)

# A lost planner waited for, and an executive restarted from its progress file.
add_executable(test_executive_recovery test_recovery.cpp)
target_link_libraries(test_executive_recovery PRIVATE
  showme::showme_executive showme::showme_analysis showme_test_support GTest::gtest_main)
target_compile_definitions(test_executive_recovery PRIVATE SHOWME_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
showme_target_defaults(test_executive_recovery)
gtest_discover_tests(test_executive_recovery PROPERTIES TIMEOUT 600)

add_executable(test_executive_run_command test_run_command.cpp)
target_link_libraries(test_executive_run_command PRIVATE showme_test_support nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_executive_run_command PRIVATE
  SHOWME_BINARY="$<TARGET_FILE:showme>" SHOWME_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(test_executive_run_command showme)
showme_target_defaults(test_executive_run_command)
gtest_discover_tests(test_executive_run_command PROPERTIES TIMEOUT 600)
