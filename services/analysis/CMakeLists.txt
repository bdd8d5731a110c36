# showme_analysis: one demonstration from pose stream to Behavior Tree, and the files of
# `showme analyze`. Used by the showme command and the analysis service alike.
showme_add_library(showme_analysis
  SOURCES
    src/analysis_outputs.cpp
    src/analysis_parameters.cpp
    src/analysis_service.cpp
    src/demonstration_analysis.cpp
    src/noise_adaptation.cpp
    src/occlusion_bridging.cpp
    src/streaming_analysis.cpp
  PUBLIC_DEPENDS showme::showme_core showme::showme_infotheory showme::showme_scene showme::showme_segmentation
                 nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS showme::showme_bt fmt::fmt spdlog::spdlog yaml-cpp)

add_subdirectory(service)
