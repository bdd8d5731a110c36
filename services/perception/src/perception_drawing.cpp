#include "showme/perception/perception_drawing.hpp"

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>

#include <vector>

#include "showme/perception/detail/cv_pose.hpp"

namespace showme::perception {
namespace {

constexpr double kAxisLength = 0.04;  // metres

}  // namespace

void draw_perception(cv::Mat& image, const FramePoses& poses, const PerceptionPipeline& pipeline) {
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  for (const auto& detection : pipeline.last_detections()) {
    corners.emplace_back(detection.corners.begin(), detection.corners.end());
    ids.push_back(detection.id);
  }
  if (!ids.empty()) cv::aruco::drawDetectedMarkers(image, corners, ids);
  const auto table_from_camera = pipeline.table_from_camera();
  if (!table_from_camera) return;
  const auto& calibration = pipeline.calibration();
  const cv::Mat distortion(calibration.distortion, true);
  for (const auto& element : poses.elements) {
    cv::Vec3d rvec;
    cv::Vec3d tvec;
    detail::rvec_tvec_from_pose(table_from_camera->inverse() * element.pose, rvec, tvec);
    cv::drawFrameAxes(image, calibration.camera_matrix, distortion, rvec, tvec, static_cast<float>(kAxisLength), 2);
  }
}

std::optional<cv::Point2d> project_to_image(const Eigen::Vector3d& point_in_table, const Pose& table_from_camera,
                                            const CameraCalibration& calibration) {
  const Eigen::Vector3d in_camera =
      (table_from_camera.inverse() * Pose{point_in_table, Eigen::Quaterniond::Identity()}).position;
  if (!(in_camera.z() > 1e-6)) return std::nullopt;
  const std::vector<cv::Point3d> points{{in_camera.x(), in_camera.y(), in_camera.z()}};
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(points, cv::Vec3d::zeros(), cv::Vec3d::zeros(), calibration.camera_matrix,
                    cv::Mat(calibration.distortion, true), pixels);
  return pixels.front();
}

}  // namespace showme::perception
