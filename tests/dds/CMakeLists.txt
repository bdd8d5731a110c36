# The DDS layer: typed round trips, request/reply and the conversions, against a peer process.
add_executable(dds_test_peer dds_test_peer.cpp)
target_link_libraries(dds_test_peer PRIVATE showme::showme_dds)
showme_target_defaults(dds_test_peer)

# The C types' conversions alone, no participant.
showme_add_test(test_dds_conversions SOURCES test_conversions.cpp DEPENDS showme::showme_dds)

foreach(_unit round_trip request_reply)
  showme_add_test(test_dds_${_unit}
    SOURCES test_${_unit}.cpp
    DEPENDS showme::showme_dds showme_test_support
    DEFINITIONS SHOWME_DDS_TEST_PEER="$<TARGET_FILE:dds_test_peer>"
    LABELS dds process)
  add_dependencies(test_dds_${_unit} dds_test_peer)
endforeach()

# DDS Security: the real planner and controller with identities from deploy/security/make-test-pki.sh
# through deploy/cyclonedds/loopback.xml with security.xml added. Debian's package puts the security
# plugins outside the loader's path; without them the test skips.
find_path(SHOWME_DDS_SECURITY_LIBDIR libdds_security_auth.so
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/local/lib /usr/lib
  NO_DEFAULT_PATH)
if(NOT SHOWME_DDS_SECURITY_LIBDIR)
  set(_security_libdir /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian)
else()
  set(_security_libdir ${SHOWME_DDS_SECURITY_LIBDIR})
endif()
showme_add_test(test_dds_security
  SOURCES test_security.cpp
  DEPENDS showme::showme_dds showme_test_support
  RUNS showme-planner showme-controller
  DEFINITIONS SHOWME_DDS_SECURITY_LIBDIR="${_security_libdir}"
  LABELS dds process)

# Loaned batches and typed topics, in one process (domain 127).
showme_add_test(test_dds_loaned_samples
  SOURCES test_loaned_samples.cpp
  DEPENDS showme::showme_dds
  LABELS dds)

# The listener-driven subscription, in one process (domain 129).
showme_add_test(test_dds_subscription
  SOURCES test_subscription.cpp
  DEPENDS showme::showme_dds
  LABELS dds)

# Discovery's writer and reader counts, in one process (domain 107).
showme_add_test(test_dds_discovery
  SOURCES test_discovery.cpp
  DEPENDS showme::showme_dds
  LABELS dds)

# DDS timeouts as TimeoutError: dds::check, a write a stopped peer does not acknowledge (domain
# 128), a reply that comes late (domain 126).
showme_add_test(test_dds_timeouts
  SOURCES test_timeouts.cpp
  DEPENDS showme::showme_dds showme_test_support
  RUNS dds_test_peer
  DEFINITIONS SHOWME_DDS_TEST_PEER="$<TARGET_FILE:dds_test_peer>"
  LABELS dds process)

# The --domain option and the domain it means (no participant).
showme_add_test(test_dds_domain_option
  SOURCES test_domain_option.cpp
  DEPENDS showme::showme_dds CLI11::CLI11
  LABELS unit)

# `showme bench dds` for a second per size and side: the typed layer's round trip and ddsperf's
# both run and their ratios are printed (a bench asserts no timing). Domain 205 is no other test's.
showme_add_command_test(bench_dds_short
  COMMAND showme bench dds --seconds 1 --rounds 1 --domain 205
  LABELS process
  TIMEOUT 120)
set_tests_properties(bench_dds_short PROPERTIES PASS_REGULAR_EXPRESSION "64 KiB \\|[^\n]*x[^\n]*x[^\n]*x\n  goal: ")
