# Unit tests of showme_infotheory (docs/algorithm.md, "Measures"): hand-worked values, and the
# golden signals of shared/golden.

# The golden files live in shared/ beside the clone (here and in CI).
if(NOT DEFINED SHOWME_GOLDEN_DIR)
  set(SHOWME_GOLDEN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/golden")
endif()
cmake_path(ABSOLUTE_PATH SHOWME_GOLDEN_DIR NORMALIZE)

foreach(_unit quantization entropy co_information sliding_entropy gap_filler trend pair_signal_stream)
  showme_add_test(test_infotheory_${_unit} SOURCES test_${_unit}.cpp DEPENDS showme::showme_infotheory)
endforeach()
showme_add_test(test_infotheory_golden_signals
  SOURCES test_golden_signals.cpp
  DEPENDS showme::showme_infotheory yaml-cpp
  DEFINITIONS SHOWME_GOLDEN_DIR="${SHOWME_GOLDEN_DIR}")

showme_add_test(test_infotheory_mutual_information
  SOURCES test_mutual_information.cpp
  DEPENDS showme::showme_infotheory)
