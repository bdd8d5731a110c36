# One function registers a GoogleTest executable with CTest: its sources, libraries, labels and
# timeout, so that `ctest -L unit` runs only the fast in-process tests.
#
#   showme_add_test(<name>
#     SOURCES <file>...            the test's sources
#     [DEPENDS <target>...]        libraries it links (GTest::gtest_main is always linked)
#     [RUNS <target>...]           binaries it starts: built first, their paths in definitions
#                                  named SHOWME_<TARGET>_BINARY (showme-analysis gives
#                                  SHOWME_ANALYSIS_BINARY, showme gives SHOWME_BINARY)
#     [DEFINITIONS <NAME=value>...] further compile definitions
#     [LABELS <label>...]          unit (default: in-process and fast), slow (in-process but
#                                  long: replicas, pick and place), dds (a DDS participant),
#                                  process (starts processes), netns (network namespaces)
#     [TIMEOUT <seconds>]          120 for unit tests, 300 otherwise, unless given
#     [ENVIRONMENT <NAME=value>...]
#     [TEST_PREFIX <prefix>])       before each discovered test's name, for ctest -R
#
# A test labelled dds, process or netns runs on the loopback-only Cyclone configuration: nothing
# in the suite may use Cyclone's built-in default (every interface, multicast).
set(SHOWME_TEST_LABELS unit slow dds process netns)

function(showme_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT;TEST_PREFIX" "SOURCES;DEPENDS;RUNS;DEFINITIONS;LABELS;ENVIRONMENT" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "showme_add_test(${name}): no SOURCES")
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  foreach(_label IN LISTS ARG_LABELS)
    if(NOT _label IN_LIST SHOWME_TEST_LABELS)
      message(FATAL_ERROR "showme_add_test(${name}): label '${_label}' is not one of ${SHOWME_TEST_LABELS}")
    endif()
  endforeach()
  if(NOT ARG_TIMEOUT)
    if(ARG_LABELS STREQUAL "unit")
      set(ARG_TIMEOUT 120)
    else()
      set(ARG_TIMEOUT 300)
    endif()
  endif()

  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SHOWME_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${ARG_DEFINITIONS})
  foreach(_binary IN LISTS ARG_RUNS)
    string(REGEX REPLACE "^showme-?" "" _stem "${_binary}")
    string(TOUPPER "${_stem}" _stem)
    string(REPLACE "-" "_" _stem "${_stem}")
    if(_stem STREQUAL "")
      set(_definition SHOWME_BINARY)
    else()
      set(_definition SHOWME_${_stem}_BINARY)
    endif()
    target_compile_definitions(${name} PRIVATE ${_definition}="$<TARGET_FILE:${_binary}>")
    add_dependencies(${name} ${_binary})
  endforeach()
  showme_target_defaults(${name})

  set(_environment ${ARG_ENVIRONMENT})
  if(NOT ARG_LABELS MATCHES "^(unit|slow)$")
    list(APPEND _environment "CYCLONEDDS_URI=file://${SHOWME_LOOPBACK_CONFIG}")
  endif()
  # Discovery runs the binary at test time, so a slow-starting binary never fails the build.
  # gtest_discover_tests flattens list-valued PROPERTIES (two labels, two variables), so the
  # properties are set by a script of our own that CTest includes after the discovered tests.
  set(_discover DISCOVERY_MODE PRE_TEST TEST_LIST ${name}_TESTS)
  if(ARG_TEST_PREFIX)
    list(APPEND _discover TEST_PREFIX "${ARG_TEST_PREFIX}")
  endif()
  gtest_discover_tests(${name} ${_discover})
  set(_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_properties.cmake")
  set(_content "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES\n")
  string(APPEND _content "    LABELS [==[${ARG_LABELS}]==]\n    TIMEOUT ${ARG_TIMEOUT}\n")
  if(_environment)
    string(APPEND _content "    ENVIRONMENT [==[${_environment}]==]\n")
  endif()
  string(APPEND _content "  )\nendif()\n")
  file(WRITE "${_script}" "${_content}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_script}")
endfunction()

# A test that is a command rather than a GoogleTest binary (a bench's short run, a script).
#   showme_add_command_test(<name> COMMAND <args>... [LABELS ...] [TIMEOUT s] [ENVIRONMENT ...]
#                           [WORKING_DIRECTORY dir])
function(showme_add_command_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT;WORKING_DIRECTORY" "COMMAND;LABELS;ENVIRONMENT" ${ARGN})
  if(NOT ARG_LABELS)
    message(FATAL_ERROR "showme_add_command_test(${name}): give its LABELS")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(NOT ARG_WORKING_DIRECTORY)
    set(ARG_WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
  add_test(NAME ${name} COMMAND ${ARG_COMMAND} WORKING_DIRECTORY ${ARG_WORKING_DIRECTORY})
  set(_environment ${ARG_ENVIRONMENT})
  if(NOT ARG_LABELS STREQUAL "unit")
    list(APPEND _environment "CYCLONEDDS_URI=file://${SHOWME_LOOPBACK_CONFIG}")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
  if(_environment)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${_environment}")
  endif()
endfunction()
