# The video synthesis library: calibration and marker map files, and rendered frames judged by
# what OpenCV's own ArUco detector and solvePnP recover from them.
foreach(_unit camera_model demonstration_renderer render_video)
  showme_add_test(test_video_synthesis_${_unit} SOURCES test_${_unit}.cpp DEPENDS showme::showme_video_synthesis)
endforeach()
