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
