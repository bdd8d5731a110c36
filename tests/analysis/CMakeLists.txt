# End-to-end tests of `showme analyze` (docs/formats.md): the real binary, run as a child process, judged by
# its exit status, its stderr and the files it leaves. The parent has done include(GoogleTest) and
# find_package(GTest).

# The golden files live in shared/ beside the clone (here and in CI); the test skips without them.
if(NOT DEFINED SHOWME_GOLDEN_DIR)
  set(SHOWME_GOLDEN_DIR "${CMAKE_SOURCE_DIR}/../shared/golden")
endif()
cmake_path(ABSOLUTE_PATH SHOWME_GOLDEN_DIR NORMALIZE)

add_executable(test_analysis_analyze_command test_analyze_command.cpp)
target_link_libraries(test_analysis_analyze_command PRIVATE
  showme_test_support nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_analysis_analyze_command PRIVATE
  SHOWME_BINARY="$<TARGET_FILE:showme>"
  SHOWME_GOLDEN_DIR="${SHOWME_GOLDEN_DIR}")
# The tests run the binary, so building them must build it too.
add_dependencies(test_analysis_analyze_command showme)
showme_target_defaults(test_analysis_analyze_command)
gtest_discover_tests(test_analysis_analyze_command)

add_executable(test_analysis_noise_adaptation test_noise_adaptation.cpp)
target_link_libraries(test_analysis_noise_adaptation PRIVATE showme::showme_analysis GTest::gtest_main)
showme_target_defaults(test_analysis_noise_adaptation)
gtest_discover_tests(test_analysis_noise_adaptation)

add_executable(test_analysis_robust_detection test_robust_detection.cpp)
target_link_libraries(test_analysis_robust_detection PRIVATE showme::showme_analysis GTest::gtest_main)
showme_target_defaults(test_analysis_robust_detection)
gtest_discover_tests(test_analysis_robust_detection)

add_executable(test_analysis_occlusion_bridging test_occlusion_bridging.cpp)
target_link_libraries(test_analysis_occlusion_bridging PRIVATE showme::showme_analysis showme_test_support GTest::gtest_main)
showme_target_defaults(test_analysis_occlusion_bridging)
gtest_discover_tests(test_analysis_occlusion_bridging)

add_executable(test_analysis_streaming_analysis test_streaming_analysis.cpp)
target_link_libraries(test_analysis_streaming_analysis PRIVATE showme::showme_analysis GTest::gtest_main)
target_compile_definitions(test_analysis_streaming_analysis PRIVATE SHOWME_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
showme_target_defaults(test_analysis_streaming_analysis)
gtest_discover_tests(test_analysis_streaming_analysis)

# showme-analysis as a process, fed and read over DDS by the test's own participant.
add_executable(test_analysis_service test_analysis_service.cpp)
target_link_libraries(test_analysis_service PRIVATE
  showme::showme_analysis showme::showme_dds showme_test_support fmt::fmt GTest::gtest_main)
target_compile_definitions(test_analysis_service PRIVATE
  SHOWME_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SHOWME_ANALYSIS_BINARY="$<TARGET_FILE:showme-analysis>")
add_dependencies(test_analysis_service showme-analysis)
showme_target_defaults(test_analysis_service)
gtest_discover_tests(test_analysis_service
  PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${SHOWME_LOOPBACK_CONFIG}" TIMEOUT 300)

# `showme bench soak` for 12 s with two demonstrations: the soak command itself against the real
# service (every graph and plan received, as offline). Domain 178 is no other test's.
add_test(NAME bench_soak_short
  COMMAND showme bench soak --minutes 0.2 --demonstrations 2 --domain 178
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(bench_soak_short PROPERTIES
  ENVIRONMENT "CYCLONEDDS_URI=file://${SHOWME_LOOPBACK_CONFIG}" TIMEOUT 300)
