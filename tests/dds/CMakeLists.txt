add_executable(dds_test_peer dds_test_peer.cpp)
target_link_libraries(dds_test_peer PRIVATE showme::showme_dds)
showme_target_defaults(dds_test_peer)

foreach(_unit round_trip request_reply conversions)
  add_executable(test_dds_${_unit} test_${_unit}.cpp)
  target_link_libraries(test_dds_${_unit} PRIVATE showme::showme_dds showme_test_support GTest::gtest_main)
  target_compile_definitions(test_dds_${_unit} PRIVATE SHOWME_DDS_TEST_PEER="$<TARGET_FILE:dds_test_peer>")
  add_dependencies(test_dds_${_unit} dds_test_peer)
  showme_target_defaults(test_dds_${_unit})
  gtest_discover_tests(test_dds_${_unit}
    PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${SHOWME_LOOPBACK_CONFIG}" TIMEOUT 300)
endforeach()

# DDS Security: the real planner and controller with identities from deploy/security/make-test-pki.sh
# through deploy/cyclonedds/loopback.xml with security.xml added. Debian's package puts the security plugins outside the
# loader's path; without them the test skips.
find_path(SHOWME_DDS_SECURITY_LIBDIR libdds_security_auth.so
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/local/lib /usr/lib
  NO_DEFAULT_PATH)
if(NOT SHOWME_DDS_SECURITY_LIBDIR)
  set(_security_libdir /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian)
else()
  set(_security_libdir ${SHOWME_DDS_SECURITY_LIBDIR})
endif()
add_executable(test_dds_security test_security.cpp)
target_link_libraries(test_dds_security PRIVATE showme::showme_dds showme_test_support GTest::gtest_main)
target_compile_definitions(test_dds_security PRIVATE
  SHOWME_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SHOWME_DDS_SECURITY_LIBDIR="${_security_libdir}"
  SHOWME_PLANNER_BINARY="$<TARGET_FILE:showme-planner>"
  SHOWME_CONTROLLER_BINARY="$<TARGET_FILE:showme-controller>")
add_dependencies(test_dds_security showme-planner showme-controller)
showme_target_defaults(test_dds_security)
gtest_discover_tests(test_dds_security
  PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${SHOWME_LOOPBACK_CONFIG}" TIMEOUT 300)

# `showme bench dds` for a second per size and side: the typed layer's round trip and ddsperf's
# both run and their ratios are printed (a bench asserts no timing). Domain 205 is no other test's.
showme_add_command_test(bench_dds_short
  COMMAND showme bench dds --seconds 1 --rounds 1 --domain 205
  LABELS process
  TIMEOUT 120)
set_tests_properties(bench_dds_short PROPERTIES PASS_REGULAR_EXPRESSION "64 KiB \\|[^\n]*x[^\n]*x[^\n]*x\n  goal: ")
