# showme_perception: ArUco video to the pose stream of docs/formats.md — the camera calibration and
# marker map files, marker detection and pose estimation, and the set-up tools.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio aruco calib3d)
# cairo draws the marker sheets: PDF pages in exact physical units, and the same drawing rasterized for PNG.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
showme_add_library(showme_perception
  SOURCES
    src/camera_calibration.cpp
    src/marker_map.cpp
    src/cv_pose.cpp
    src/edge_refinement.cpp
    src/element_pose_estimator.cpp
    src/marker_detector.cpp
    src/perception_pipeline.cpp
    src/perception_drawing.cpp
    src/pose_publication.cpp
    src/pose_filter.cpp
    src/video_source.cpp
    src/charuco_board.cpp
    src/charuco_calibration.cpp
    src/marker_sheet.cpp
  PUBLIC_DEPENDS showme::showme_core opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio opencv_aruco opencv_calib3d
  PRIVATE_DEPENDS fmt::fmt spdlog::spdlog yaml-cpp PkgConfig::CAIRO)

add_subdirectory(service)
