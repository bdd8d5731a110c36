# libFuzzer harnesses (SHOWME_FUZZ=ON, Clang): one per input format showme reads from outside.
# deploy/fuzz.sh builds fuzz_harnesses and runs each on a copy of corpus/<harness>/.
add_custom_target(fuzz_harnesses)

foreach(_harness IN ITEMS pose_stream scene_description)
  showme_add_fuzz_harness(fuzz_${_harness} SOURCES fuzz_${_harness}.cpp DEPENDS showme::showme_core)
  add_dependencies(fuzz_harnesses fuzz_${_harness})
endforeach()

foreach(_harness IN ITEMS marker_map camera_calibration)
  showme_add_fuzz_harness(fuzz_${_harness} SOURCES fuzz_${_harness}.cpp DEPENDS showme::showme_perception)
  add_dependencies(fuzz_harnesses fuzz_${_harness})
endforeach()

showme_add_fuzz_harness(fuzz_behavior_tree_xml SOURCES fuzz_behavior_tree_xml.cpp DEPENDS showme::showme_bt)
add_dependencies(fuzz_harnesses fuzz_behavior_tree_xml)

showme_add_fuzz_harness(fuzz_dds_samples SOURCES fuzz_dds_samples.cpp DEPENDS showme::showme_dds)
target_compile_definitions(fuzz_dds_samples PRIVATE SHOWME_LOOPBACK_CONFIG="${SHOWME_LOOPBACK_CONFIG}")
add_dependencies(fuzz_harnesses fuzz_dds_samples)
