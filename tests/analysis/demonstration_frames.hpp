// The bundled demonstration (examples/cups_on_tray) as the analysis service receives it: one
// FramePoses per frame, frames without a detection included, then the end-of-stream sample; and
// scene graphs compared as the analysis can promise them.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "showme/core/element_poses.hpp"
#include "showme/core/pose_stream.hpp"
#include "showme/core/pose_stream_frames.hpp"
#include "showme/core/scene_graph.hpp"

namespace showme::testing {

inline const std::filesystem::path kExampleDirectory =
    std::filesystem::path(SHOWME_SOURCE_DIR) / "examples/cups_on_tray";

// The stream as the service receives it: core's frames_of, at 30 Hz unless told.
inline std::vector<FramePoses> frames_of(const PoseStream& poses, const std::string& demonstration, double fps = 30.0) {
  return showme::frames_of(poses, demonstration, fps);
}

// Equal but for the last bits of MI_ho: a context analysed from a later frame slides its
// windows from another start, and the incremental entropies agree with each other to 1e-12
// (docs/analysis.md), not to the bit. Every decision, name and pose must be the same.
inline bool same_graph(const SceneGraph& a, const SceneGraph& b) {
  if (std::abs(a.ho.mi - b.ho.mi) > 1e-9) return false;
  SceneGraph copy = a;
  copy.ho.mi = b.ho.mi;
  return copy == b;
}

}  // namespace showme::testing
