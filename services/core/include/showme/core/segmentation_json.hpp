// The segmentation.json schema (docs/formats.md) in both directions: showme analyze's segmentation.json
// and a generated ground_truth.json are written by it and read back the same way.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "showme/core/pose_json.hpp"
#include "showme/core/segmentation.hpp"

namespace showme {

// fps, frames, activities[start_frame, end_frame, hand, object, units, primitives], and
// "demonstration" when the segmentation names one.
// One primitive as segmentation.json writes it: type, and object, target, relative_pose, pattern
// where it has them.
[[nodiscard]] nlohmann::ordered_json primitive_json(const Primitive& primitive);

[[nodiscard]] nlohmann::ordered_json segmentation_json(const Segmentation& segmentation);

// Reads ground_truth.json or segmentation.json; unknown keys are ignored. Throws
// InvalidInputError "<path>: <problem>" for a file that is not JSON or misses a required field.
[[nodiscard]] Segmentation read_segmentation_json(const std::filesystem::path& path);
[[nodiscard]] Segmentation parse_segmentation_json(const std::string& text, const std::string& source_name);

}  // namespace showme
