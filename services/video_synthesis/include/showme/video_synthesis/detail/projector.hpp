// Table-frame points to distorted pixel coordinates through cv::projectPoints, refusing points
// where the polynomial distortion model no longer describes a lens (it folds back past a radius
// and would paint far-away things into the image).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "showme/video_synthesis/camera_model.hpp"

namespace showme::video_synthesis::detail {

class Projector {
 public:
  explicit Projector(const CameraModel& camera);

  // All points or none: nullopt when any point is closer than kMinDepth in front of the camera or
  // beyond the usable radius.
  [[nodiscard]] std::optional<std::vector<cv::Point2f>> project(const std::vector<Eigen::Vector3d>& table_points) const;
  // The same points through the pinhole alone (camera matrix, no distortion), on the same terms.
  [[nodiscard]] std::optional<std::vector<cv::Point2f>> project_undistorted(
      const std::vector<Eigen::Vector3d>& table_points) const;
  [[nodiscard]] Eigen::Vector3d camera_position() const { return camera_position_; }
  [[nodiscard]] const CameraModel& camera() const { return camera_; }

  // Where r (1 + k1 r² + k2 r⁴ + k3 r⁶) stops growing, times a safety factor (normalized units).
  [[nodiscard]] double usable_radius() const { return usable_radius_; }

  static constexpr double kMinDepth = 0.02;  // metres

 private:
  CameraModel camera_;
  Eigen::Matrix3d camera_from_table_rotation_;
  Eigen::Vector3d camera_from_table_translation_;
  Eigen::Vector3d camera_position_;
  cv::Vec3d rvec_;
  cv::Vec3d tvec_;
  double usable_radius_;
};

}  // namespace showme::video_synthesis::detail
