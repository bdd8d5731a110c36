# The whole pipeline across processes: planner, controller, analysis, executive and perception as
# separate services on a private domain — over loopback, in network namespaces of the test's own
# (root only, skipped otherwise), with a service stopped, refusing or restarted, and each service
# killed in turn mid-replica.
set(_pipeline_services showme-planner showme-controller showme-analysis showme-executive showme-perception)

# What the test's participant (or the checker in a namespace) saw, and how the services are started.
add_library(showme_pipeline_support STATIC pipeline_observer.cpp pipeline_support.cpp)
target_include_directories(showme_pipeline_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(showme_pipeline_support PUBLIC
  showme::showme_dds showme::showme_bt showme::showme_executive showme_test_support nlohmann_json::nlohmann_json GTest::gtest)
set(_pipeline_definitions SHOWME_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
foreach(_service IN LISTS _pipeline_services)
  string(REGEX REPLACE "^showme-" "" _stem "${_service}")
  string(TOUPPER "${_stem}" _stem)
  list(APPEND _pipeline_definitions SHOWME_${_stem}_BINARY="$<TARGET_FILE:${_service}>")
endforeach()
target_compile_definitions(showme_pipeline_support PUBLIC ${_pipeline_definitions})
add_dependencies(showme_pipeline_support ${_pipeline_services})
showme_target_defaults(showme_pipeline_support)

# The observer as a process of its own, to run inside a network namespace.
add_executable(pipeline_checker pipeline_checker.cpp)
target_link_libraries(pipeline_checker PRIVATE showme_pipeline_support)
showme_target_defaults(pipeline_checker)

showme_add_test(test_pipeline_processes
  SOURCES test_pipeline_processes.cpp
  DEPENDS showme_pipeline_support showme::showme_analysis
  LABELS dds process TIMEOUT 900)

showme_add_test(test_pipeline_faults
  SOURCES test_pipeline_faults.cpp
  DEPENDS showme_pipeline_support
  LABELS dds process TIMEOUT 900)

# Loopback for anything the test itself might open; the services get the test's multi-host file.
showme_add_test(test_pipeline_namespaces
  SOURCES test_pipeline_namespaces.cpp network_namespaces.cpp
  DEPENDS showme_pipeline_support
  DEFINITIONS PIPELINE_CHECKER_BINARY="$<TARGET_FILE:pipeline_checker>"
  LABELS dds process netns TIMEOUT 900)
add_dependencies(test_pipeline_namespaces pipeline_checker)

# deploy/launch.sh end to end: a good run, and no error line in any of its logs.
showme_add_test(test_launch_script
  SOURCES test_launch_script.cpp
  DEPENDS showme_pipeline_support
  LABELS dds process TIMEOUT 600)

# `showme echo` and `showme topics` against the services deploy/launch.sh starts (domain 104).
showme_add_test(test_pipeline_launch_tools
  SOURCES test_launch_tools.cpp
  DEPENDS showme_test_support nlohmann_json::nlohmann_json
  RUNS showme ${_pipeline_services}
  LABELS process)
