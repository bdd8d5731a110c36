# The visual report: its sections, its curves against the signals, display decimation, and the
# page in headless Chromium.
set(_examples SHOWME_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
foreach(_unit analysis_report behavior_tree_diagram replica_section keyframes)
  showme_add_test(test_report_${_unit}
    SOURCES test_${_unit}.cpp DEPENDS showme::showme_report DEFINITIONS ${_examples})
endforeach()

showme_add_test(test_report_in_browser
  SOURCES test_report_in_browser.cpp
  DEPENDS showme_test_support
  RUNS showme
  DEFINITIONS ${_examples}
  LABELS process TIMEOUT 600)
