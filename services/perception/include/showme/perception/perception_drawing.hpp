// What perception saw, drawn over the frame it saw it in: the debug video of `showme perceive`
// and the keyframes of the visual report draw the same marks.
#pragma once

#include <opencv2/core.hpp>

#include <optional>

#include "showme/core/element_poses.hpp"
#include "showme/perception/perception_pipeline.hpp"

namespace showme::perception {

// The pipeline's last detections (outlines and ids) and each element's axes, 4 cm long.
void draw_perception(cv::Mat& image, const FramePoses& poses, const PerceptionPipeline& pipeline);

// Where a point of the table frame appears in the (distorted) image, when the camera's pose in
// the table is known and the point is in front of it.
[[nodiscard]] std::optional<cv::Point2d> project_to_image(const Eigen::Vector3d& point_in_table,
                                                          const Pose& table_from_camera,
                                                          const CameraCalibration& calibration);

}  // namespace showme::perception
