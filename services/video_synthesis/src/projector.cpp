#include "showme/video_synthesis/detail/projector.hpp"

#include <opencv2/calib3d.hpp>

#include <cmath>

namespace showme::video_synthesis::detail {
namespace {

constexpr double kMaxRadius = 3.0;  // normalized; ~72° off axis, wider than any webcam
constexpr double kRadiusSafety = 0.9;

double usable_radius_of(const cv::Vec<double, 5>& d) {
  const double k1 = d[0];
  const double k2 = d[1];
  const double k3 = d[4];
  for (double r = 0.0; r < kMaxRadius; r += 1e-3) {
    const double r2 = r * r;
    // d/dr of r (1 + k1 r² + k2 r⁴ + k3 r⁶)
    if (1.0 + 3.0 * k1 * r2 + 5.0 * k2 * r2 * r2 + 7.0 * k3 * r2 * r2 * r2 <= 0.0) return kRadiusSafety * r;
  }
  return kMaxRadius;
}

}  // namespace

Projector::Projector(const CameraModel& camera) : camera_(camera), usable_radius_(usable_radius_of(camera.distortion)) {
  const Eigen::Isometry3d camera_from_table = camera.camera_in_table.to_isometry().inverse();
  camera_from_table_rotation_ = camera_from_table.linear();
  camera_from_table_translation_ = camera_from_table.translation();
  camera_position_ = camera.camera_in_table.position;
  cv::Matx33d rotation;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) rotation(r, c) = camera_from_table_rotation_(r, c);
  }
  cv::Rodrigues(rotation, rvec_);
  tvec_ = cv::Vec3d(camera_from_table_translation_.x(), camera_from_table_translation_.y(),
                    camera_from_table_translation_.z());
}

std::optional<std::vector<cv::Point2f>> Projector::project(const std::vector<Eigen::Vector3d>& table_points) const {
  std::vector<cv::Point3d> points;
  points.reserve(table_points.size());
  const double limit2 = usable_radius_ * usable_radius_;
  for (const auto& point : table_points) {
    const Eigen::Vector3d in_camera = camera_from_table_rotation_ * point + camera_from_table_translation_;
    if (in_camera.z() < kMinDepth) return std::nullopt;
    const double x = in_camera.x() / in_camera.z();
    const double y = in_camera.y() / in_camera.z();
    if (x * x + y * y > limit2) return std::nullopt;
    points.emplace_back(point.x(), point.y(), point.z());
  }
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(points, rvec_, tvec_, camera_.camera_matrix, camera_.distortion, pixels);
  std::vector<cv::Point2f> result;
  result.reserve(pixels.size());
  for (const auto& pixel : pixels) result.emplace_back(static_cast<float>(pixel.x), static_cast<float>(pixel.y));
  return result;
}

std::optional<std::vector<cv::Point2f>> Projector::project_undistorted(
    const std::vector<Eigen::Vector3d>& table_points) const {
  if (!project(table_points)) return std::nullopt;  // the same points are refused
  const cv::Matx33d& k = camera_.camera_matrix;
  std::vector<cv::Point2f> result;
  result.reserve(table_points.size());
  for (const auto& point : table_points) {
    const Eigen::Vector3d p = camera_from_table_rotation_ * point + camera_from_table_translation_;
    result.emplace_back(static_cast<float>(k(0, 0) * p.x() / p.z() + k(0, 1) * p.y() / p.z() + k(0, 2)),
                        static_cast<float>(k(1, 1) * p.y() / p.z() + k(1, 2)));
  }
  return result;
}

}  // namespace showme::video_synthesis::detail
