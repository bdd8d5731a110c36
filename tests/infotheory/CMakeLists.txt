# Unit tests of showme_infotheory (docs/algorithm.md, "Measures"). The parent has done include(GoogleTest) and
# find_package(GTest).

# The golden files live in shared/ beside the clone (here and in CI).
if(NOT DEFINED SHOWME_GOLDEN_DIR)
  set(SHOWME_GOLDEN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/golden")
endif()
cmake_path(ABSOLUTE_PATH SHOWME_GOLDEN_DIR NORMALIZE)

foreach(unit IN ITEMS quantization entropy co_information sliding_entropy gap_filler trend
                      pair_signal_stream golden_signals)
  add_executable(test_infotheory_${unit} test_${unit}.cpp)
  target_link_libraries(test_infotheory_${unit} PRIVATE showme::showme_infotheory GTest::gtest_main)
  showme_target_defaults(test_infotheory_${unit})
  gtest_discover_tests(test_infotheory_${unit})
endforeach()

target_link_libraries(test_infotheory_golden_signals PRIVATE yaml-cpp)
target_compile_definitions(test_infotheory_golden_signals PRIVATE
  SHOWME_GOLDEN_DIR="${SHOWME_GOLDEN_DIR}")

showme_add_test(test_infotheory_mutual_information
  SOURCES test_mutual_information.cpp
  DEPENDS showme::showme_infotheory)
