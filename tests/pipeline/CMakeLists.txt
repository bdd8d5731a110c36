# The whole pipeline across processes: planner, controller, analysis, executive and perception as
# separate services on a private domain — over loopback, in network namespaces of the test's own
# (root only, skipped otherwise), with a service stopped, refusing or restarted, and each service
# killed in turn mid-replica.
set(_pipeline_services showme-planner showme-controller showme-analysis showme-executive showme-perception)
set(_pipeline_definitions
  SHOWME_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SHOWME_PLANNER_BINARY="$<TARGET_FILE:showme-planner>"
  SHOWME_CONTROLLER_BINARY="$<TARGET_FILE:showme-controller>"
  SHOWME_ANALYSIS_BINARY="$<TARGET_FILE:showme-analysis>"
  SHOWME_EXECUTIVE_BINARY="$<TARGET_FILE:showme-executive>"
  SHOWME_PERCEPTION_BINARY="$<TARGET_FILE:showme-perception>")

# What the test's participant (or the checker in a namespace) saw, and how the services are started.
add_library(showme_pipeline_support STATIC pipeline_observer.cpp pipeline_support.cpp)
target_include_directories(showme_pipeline_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(showme_pipeline_support PUBLIC
  showme::showme_dds showme::showme_bt showme::showme_executive showme_test_support nlohmann_json::nlohmann_json GTest::gtest)
target_compile_definitions(showme_pipeline_support PUBLIC ${_pipeline_definitions})
showme_target_defaults(showme_pipeline_support)

# The observer as a process of its own, to run inside a network namespace.
add_executable(pipeline_checker pipeline_checker.cpp)
target_link_libraries(pipeline_checker PRIVATE showme_pipeline_support)
showme_target_defaults(pipeline_checker)

add_executable(test_pipeline_processes test_pipeline_processes.cpp)
target_link_libraries(test_pipeline_processes PRIVATE showme_pipeline_support showme::showme_analysis GTest::gtest_main)
add_dependencies(test_pipeline_processes ${_pipeline_services})
showme_target_defaults(test_pipeline_processes)
gtest_discover_tests(test_pipeline_processes
  PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${SHOWME_LOOPBACK_CONFIG}" TIMEOUT 900)

add_executable(test_pipeline_faults test_pipeline_faults.cpp)
target_link_libraries(test_pipeline_faults PRIVATE showme_pipeline_support GTest::gtest_main)
add_dependencies(test_pipeline_faults ${_pipeline_services})
showme_target_defaults(test_pipeline_faults)
gtest_discover_tests(test_pipeline_faults
  PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${SHOWME_LOOPBACK_CONFIG}" TIMEOUT 900)

add_executable(test_pipeline_namespaces test_pipeline_namespaces.cpp network_namespaces.cpp)
target_link_libraries(test_pipeline_namespaces PRIVATE showme_pipeline_support GTest::gtest_main)
target_compile_definitions(test_pipeline_namespaces PRIVATE PIPELINE_CHECKER_BINARY="$<TARGET_FILE:pipeline_checker>")
add_dependencies(test_pipeline_namespaces ${_pipeline_services} pipeline_checker)
showme_target_defaults(test_pipeline_namespaces)
# Loopback for anything the test itself might open; the services get the test's multi-host file.
gtest_discover_tests(test_pipeline_namespaces
  PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${SHOWME_LOOPBACK_CONFIG}" TIMEOUT 900)
