# The analysis library and service: offline and streaming analysis, the robust mode, `showme
# analyze` as the real binary, and showme-analysis over DDS.

# The golden files live in shared/ beside the clone (here and in CI); the test skips without them.
if(NOT DEFINED SHOWME_GOLDEN_DIR)
  set(SHOWME_GOLDEN_DIR "${CMAKE_SOURCE_DIR}/../shared/golden")
endif()
cmake_path(ABSOLUTE_PATH SHOWME_GOLDEN_DIR NORMALIZE)

# `showme analyze` end to end: judged by its exit status, its stderr and the files it leaves.
showme_add_test(test_analysis_analyze_command
  SOURCES test_analyze_command.cpp
  DEPENDS showme_test_support nlohmann_json::nlohmann_json
  RUNS showme
  DEFINITIONS SHOWME_GOLDEN_DIR="${SHOWME_GOLDEN_DIR}"
  LABELS process)

foreach(_unit noise_adaptation robust_detection streaming_analysis)
  showme_add_test(test_analysis_${_unit} SOURCES test_${_unit}.cpp DEPENDS showme::showme_analysis)
endforeach()
showme_add_test(test_analysis_occlusion_bridging
  SOURCES test_occlusion_bridging.cpp DEPENDS showme::showme_analysis showme_test_support)

# showme-analysis as a process, fed and read over DDS by the test's own participant.
showme_add_test(test_analysis_service
  SOURCES test_analysis_service.cpp
  DEPENDS showme::showme_analysis showme::showme_dds showme_test_support fmt::fmt
  RUNS showme-analysis
  LABELS dds process)

# `showme bench soak` for 12 s with two demonstrations: the soak command itself against the real
# service (every graph and plan received, as offline). Domain 178 is no other test's.
showme_add_command_test(bench_soak_short
  COMMAND showme bench soak --duration 12 --demonstrations 2 --domain 178
  LABELS dds process)

# The analysis service's logic on in-memory ports: resume after a lost publisher, republish
# after a restart, refusal of a stream without a scene.
showme_add_test(test_analysis_service_logic
  SOURCES test_analysis_service_logic.cpp
  DEPENDS showme::showme_analysis fmt::fmt spdlog::spdlog
  LABELS unit)

# The --config file, read by the one strict YAML reader.
showme_add_test(test_analysis_parameters SOURCES test_analysis_parameters.cpp DEPENDS showme::showme_analysis
                LABELS unit)
