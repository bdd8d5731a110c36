# The shared vocabulary: pose streams, scene descriptions and workcells.
foreach(_unit pose_stream scene_description workcell message_json)
  showme_add_test(test_core_${_unit} SOURCES test_${_unit}.cpp DEPENDS showme::showme_core)
endforeach()

showme_add_test(test_core_progress SOURCES test_progress.cpp DEPENDS showme::showme_core LABELS unit)
showme_add_test(test_core_pose_stream_frames SOURCES test_pose_stream_frames.cpp DEPENDS showme::showme_core LABELS unit)

# Subprocess and run_command start /bin/sh: no DDS, but processes.
showme_add_test(test_core_subprocess SOURCES test_subprocess.cpp DEPENDS showme::showme_core LABELS process)

showme_add_test(test_core_yaml_reader SOURCES test_yaml_reader.cpp DEPENDS showme::showme_core LABELS unit)
showme_add_test(test_core_input_check SOURCES test_input_check.cpp DEPENDS showme::showme_core LABELS unit)
