# showme_video_synthesis: renders a demonstration's pose stream as the top-down webcam video of
# ArUco-marked hands and objects that perception reads, with its calibration and marker map.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio aruco calib3d)
showme_add_library(showme_video_synthesis
  SOURCES
    src/board_views.cpp
    src/camera_model.cpp
    src/demonstration_renderer.cpp
    src/element_shapes.cpp
    src/lighting.cpp
    src/marker_textures.cpp
    src/projector.cpp
    src/render_options.cpp
    src/scene_framing.cpp
    src/sprite.cpp
    src/table_texture.cpp
  PUBLIC_DEPENDS showme::showme_core showme::showme_perception opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio opencv_aruco opencv_calib3d
  PRIVATE_DEPENDS fmt::fmt yaml-cpp)
