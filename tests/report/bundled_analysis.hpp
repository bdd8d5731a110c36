// The bundled demonstration (examples/cups_on_tray) analysed once per test binary, for the report's
// tests; its directory for the files beside the pose stream (the video, its calibration).
#pragma once

#include <filesystem>

#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"

namespace showme::report::testing {

inline const std::filesystem::path kDemonstration = std::filesystem::path(SHOWME_EXAMPLES_DIR) / "cups_on_tray";

inline const analysis::AnalysisResult& bundled_analysis() {
  static const analysis::AnalysisResult result = analysis::analyze_demonstration(
      read_pose_stream(kDemonstration / "poses.csv"), "poses.csv",
      read_scene_description(kDemonstration / "scene.yaml"), analysis::AnalysisParameters{});
  return result;
}

}  // namespace showme::report::testing
