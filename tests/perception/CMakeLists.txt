# The perception library: its calibration and marker map files, and the poses it recovers from
# rendered frames whose ground truth is known.
foreach(_unit marker_map camera_calibration charuco_calibration)
  showme_add_test(test_perception_${_unit} SOURCES test_${_unit}.cpp
    DEPENDS showme::showme_perception showme::showme_video_synthesis)
endforeach()

# The set-up commands and `showme perceive`, run as the real binary.
foreach(_command markers calibrate perceive)
  showme_add_test(test_perception_${_command}_command
    SOURCES test_${_command}_command.cpp
    DEPENDS showme::showme_perception showme::showme_video_synthesis showme_test_support
    RUNS showme
    LABELS process)
endforeach()

# Detection, pose estimation and the pipeline: on markers drawn exactly, and on rendered frames
# whose ground truth is the pose stream they were rendered from.
foreach(_unit marker_detector element_pose_estimator perception_pipeline video_source)
  showme_add_test(test_perception_${_unit}
    SOURCES test_${_unit}.cpp DEPENDS showme::showme_perception showme::showme_video_synthesis)
endforeach()

# The perception service across processes: real DDS on a private domain over loopback.
showme_add_test(test_perception_service
  SOURCES test_perception_service.cpp
  DEPENDS showme::showme_dds showme::showme_video_synthesis showme_test_support
  RUNS showme showme-perception
  LABELS dds process)

# docs/recording.md followed literally: a demonstration filmed with the markers `showme markers`
# prints, perceived and replicated by `showme run` (acceptance: every placement within 1 cm, 5°).
showme_add_test(test_perception_recording_convention
  SOURCES test_recording_convention.cpp
  DEPENDS showme::showme_perception showme::showme_video_synthesis showme_test_support nlohmann_json::nlohmann_json
  RUNS showme
  DEFINITIONS SHOWME_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  LABELS process)
