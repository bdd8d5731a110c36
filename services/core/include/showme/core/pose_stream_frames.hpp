// A recorded pose stream replayed as a live source sends it, frame by frame: what the analysis
// service receives from perception, for the benches and tests that stand in for a camera.
#pragma once

#include <string>
#include <vector>

#include "showme/core/element_poses.hpp"
#include "showme/core/pose_stream.hpp"

namespace showme {

// One FramePoses per frame from 0 (frames without a detection included, timed frame / fps), then
// an end-of-stream sample one frame later, every one named `demonstration`.
[[nodiscard]] std::vector<FramePoses> frames_of(const PoseStream& poses, const std::string& demonstration, double fps);

}  // namespace showme
