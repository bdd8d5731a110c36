# showme_core: the plain C++ domain types every component shares, their interchange formats
# (pose stream CSV, scene YAML), and showme::Error.
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
showme_add_library(showme_core
  SOURCES
    src/command_runner.cpp
    src/message_json.cpp
    src/input_check.cpp
    src/planning.cpp
    src/pose.cpp
    src/pose_json.cpp
    src/pose_stream.cpp
    src/pose_stream_frames.cpp
    src/primitive.cpp
    src/program_main.cpp
    src/progress.cpp
    src/scene_description.cpp
    src/scene_graph.cpp
    src/scene_object_geometry.cpp
    src/segmentation_json.cpp
    src/shutdown_signal.cpp
    src/subprocess.cpp
    src/text_file.cpp
    src/workcell.cpp
    src/yaml_reader.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  PUBLIC_DEPENDS Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE_DEPENDS fmt::fmt spdlog::spdlog)
