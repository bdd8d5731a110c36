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
#include "showme/core/scene_graph.hpp"

namespace showme::testing {

inline const std::filesystem::path kExampleDirectory = std::filesystem::path(SHOWME_SOURCE_DIR) / "examples/cups_on_tray";

inline std::vector<FramePoses> frames_of(const PoseStream& poses, const std::string& demonstration, double fps = 30.0) {
  std::vector<FramePoses> frames(static_cast<std::size_t>(poses.frame_count()));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames[i].demonstration = demonstration;
    frames[i].frame = i;
    frames[i].time_s = static_cast<double>(i) / fps;
  }
  for (const auto& sample : poses.samples) {
    auto& frame = frames[static_cast<std::size_t>(sample.frame)];
    frame.time_s = sample.time_s;
    frame.elements.push_back({sample.element, sample.pose});
  }
  FramePoses end;
  end.demonstration = demonstration;
  end.frame = frames.size();
  end.time_s = static_cast<double>(frames.size()) / fps;
  end.end_of_stream = true;
  frames.push_back(end);
  return frames;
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
