#include "showme/video_synthesis/board_views.hpp"

#include <fmt/format.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <system_error>

#include "showme/video_synthesis/video_write_error.hpp"

namespace showme::video_synthesis {
namespace {

constexpr double kBackground = 70.0;  // a dark desk behind the board

}  // namespace

BoardViewRenderer::BoardViewRenderer(const perception::CharucoBoardDescription& board, const CameraModel& camera)
    : board_(board), camera_(camera), texture_(perception::draw_charuco_board(board, kTexturePixelsPerMetre)) {
  // The normalized ray of every sub-pixel sample, once for all views; iterated until it projects
  // back onto its sample within 1e-9 px.
  const int width = camera.image_size.width * kSupersampling;
  const int height = camera.image_size.height * kSupersampling;
  std::vector<cv::Point2d> pixels;
  pixels.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      // Sample centres spread over the pixel whose centre is at integer coordinates.
      pixels.emplace_back((u + 0.5) / kSupersampling - 0.5, (v + 0.5) / kSupersampling - 0.5);
    }
  }
  cv::undistortPoints(pixels, rays_, camera.camera_matrix, camera.distortion, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-9));
}

cv::Mat BoardViewRenderer::render(const BoardPose& pose, unsigned seed, double blur_sigma_px,
                                  double noise_sigma) const {
  const int width = camera_.image_size.width;
  const int height = camera_.image_size.height;
  const cv::Vec3d normal(pose.rotation(0, 2), pose.rotation(1, 2), pose.rotation(2, 2));
  const double plane_offset = normal.dot(pose.translation);
  const cv::Matx33d board_from_camera = pose.rotation.t();
  cv::Mat_<float> image(height, width);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      double sum = 0.0;
      for (int sv = 0; sv < kSupersampling; ++sv) {
        for (int su = 0; su < kSupersampling; ++su) {
          const auto index =
              static_cast<std::size_t>(v * kSupersampling + sv) * static_cast<std::size_t>(width * kSupersampling) +
              static_cast<std::size_t>(u * kSupersampling + su);
          const cv::Vec3d ray(rays_[index].x, rays_[index].y, 1.0);
          const double along = normal.dot(ray);
          const double depth = std::abs(along) > 1e-12 ? plane_offset / along : -1.0;
          if (depth <= 0.0) {
            sum += kBackground;
            continue;
          }
          const cv::Vec3d on_board = board_from_camera * (depth * ray - pose.translation);
          sum += board_value(on_board[0], on_board[1]);
        }
      }
      image(v, u) = static_cast<float>(sum / (kSupersampling * kSupersampling));
    }
  }
  cv::Mat_<float> blurred;
  cv::GaussianBlur(image, blurred, cv::Size(0, 0), blur_sigma_px);
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, noise_sigma);
  cv::Mat out(height, width, CV_8UC1);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      // Light falling off towards one corner, as from a window.
      const double light =
          0.85 + 0.15 * (1.0 - 0.5 * (static_cast<double>(u) / width + static_cast<double>(v) / height));
      const double value = 8.0 + light * blurred(v, u) * (235.0 / 255.0) + noise(random);
      out.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
    }
  }
  return out;
}

std::vector<BoardPose> BoardViewRenderer::calibration_poses(int count, unsigned seed) const {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<BoardPose> poses;
  const cv::Point3d board_centre(board_.width() / 2.0, board_.height() / 2.0, 0.0);
  for (int i = 0; i < count; ++i) {
    const double sign_x = (i % 2 == 0) ? 1.0 : -1.0;
    const double sign_y = ((i / 2) % 2 == 0) ? 1.0 : -1.0;
    const double tilt_x = sign_x * (15.0 + 30.0 * unit(random)) * CV_PI / 180.0;
    const double tilt_y = sign_y * (10.0 + 30.0 * unit(random)) * CV_PI / 180.0;
    const double turn = (unit(random) - 0.5) * 50.0 * CV_PI / 180.0;
    cv::Matx33d rotation_x;
    cv::Matx33d rotation_y;
    cv::Matx33d rotation_z;
    cv::Rodrigues(cv::Vec3d(tilt_x, 0.0, 0.0), rotation_x);
    cv::Rodrigues(cv::Vec3d(0.0, tilt_y, 0.0), rotation_y);
    cv::Rodrigues(cv::Vec3d(0.0, 0.0, turn), rotation_z);
    BoardPose pose;
    pose.rotation = rotation_z * rotation_y * rotation_x;
    const double distance = 0.38 + 0.2 * unit(random);
    // Where in the image the board's centre lands: a 3x3 grid, jittered.
    const double grid_u = ((i % 3) - 1) * 0.3 + (unit(random) - 0.5) * 0.08;
    const double grid_v = (((i / 3) % 3) - 1) * 0.27 + (unit(random) - 0.5) * 0.08;
    const cv::Vec3d direction(grid_u * camera_.image_size.width / camera_.camera_matrix(0, 0),
                              grid_v * camera_.image_size.height / camera_.camera_matrix(1, 1), 1.0);
    const cv::Vec3d centre = distance * direction / cv::norm(direction);
    pose.translation = centre - pose.rotation * cv::Vec3d(board_centre.x, board_centre.y, board_centre.z);
    poses.push_back(pose);
  }
  return poses;
}

double BoardViewRenderer::board_value(double x, double y) const {
  if (x < -kPaperMargin || y < -kPaperMargin || x > board_.width() + kPaperMargin ||
      y > board_.height() + kPaperMargin) {
    return kBackground;
  }
  // Texel (a, b) covers [a, a+1) x [b, b+1) / ppm, so its centre is at (a + 0.5) / ppm.
  const double tu = x * kTexturePixelsPerMetre - 0.5;
  const double tv = y * kTexturePixelsPerMetre - 0.5;
  const int u0 = static_cast<int>(std::floor(tu));
  const int v0 = static_cast<int>(std::floor(tv));
  const double fu = tu - u0;
  const double fv = tv - v0;
  const auto texel = [&](int u, int v) -> double {
    if (u < 0 || v < 0 || u >= texture_.cols || v >= texture_.rows) return 255.0;
    return texture_.at<std::uint8_t>(v, u);
  };
  return (1.0 - fv) * ((1.0 - fu) * texel(u0, v0) + fu * texel(u0 + 1, v0)) +
         fv * ((1.0 - fu) * texel(u0, v0 + 1) + fu * texel(u0 + 1, v0 + 1));
}

BoardViews write_board_views(const perception::CharucoBoardDescription& board, const CameraModel& camera, int count,
                             unsigned seed, const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error)
    throw VideoWriteError(fmt::format("{}: cannot create the directory: {}", directory.string(), error.message()));
  const BoardViewRenderer renderer(board, camera);
  BoardViews views;
  const auto poses = renderer.calibration_poses(count, seed);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto path = directory / fmt::format("view_{:02}.png", i);
    if (!cv::imwrite(path.string(), renderer.render(poses[i], seed + static_cast<unsigned>(i)))) {
      throw VideoWriteError(fmt::format("{}: cannot write the board view", path.string()));
    }
    views.images.push_back(path);
  }
  views.board = directory / "board.yaml";
  perception::write_charuco_board(board, views.board);
  views.calibration = directory / "true_calibration.yaml";
  write_calibration(camera, views.calibration);
  return views;
}

}  // namespace showme::video_synthesis
