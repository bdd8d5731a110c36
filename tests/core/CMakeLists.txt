foreach(_unit pose_stream scene_description workcell)
  add_executable(test_core_${_unit} test_${_unit}.cpp)
  target_link_libraries(test_core_${_unit} PRIVATE showme::showme_core GTest::gtest_main)
  showme_target_defaults(test_core_${_unit})
  gtest_discover_tests(test_core_${_unit})
endforeach()

showme_add_test(test_core_pose_stream_frames SOURCES test_pose_stream_frames.cpp DEPENDS showme::showme_core LABELS unit)

# Subprocess and run_command start /bin/sh: no DDS, but processes.
showme_add_test(test_core_subprocess SOURCES test_subprocess.cpp DEPENDS showme::showme_core LABELS process)
