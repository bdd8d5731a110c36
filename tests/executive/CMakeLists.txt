# The executive: Behavior Tree execution on the simulated Panda, and the paper's replica experiment
# (a demonstration's plan replayed in new arrangements of its objects).
add_executable(test_executive_replica test_replica.cpp)
target_link_libraries(test_executive_replica PRIVATE showme::showme_executive showme::showme_analysis showme::showme_dataset GTest::gtest_main)
target_compile_definitions(test_executive_replica PRIVATE SHOWME_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
showme_target_defaults(test_executive_replica)
gtest_discover_tests(test_executive_replica PROPERTIES TIMEOUT 600)
