// Images of a printed ChArUco board as a camera with known intrinsics and lens distortion would
// see it, for trying `showme calibrate` without a camera and for the calibration tests: every
// output pixel's ray is found by undistorting it (cv::undistortPoints, iterated to convergence),
// intersected with the board plane and the board sampled there, 3x3 times per pixel; then mild
// blur, a lighting gradient and sensor noise.
#pragma once

#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

#include "showme/perception/charuco_board.hpp"
#include "showme/video_synthesis/camera_model.hpp"

namespace showme::video_synthesis {

// Board pose in the camera frame: x_camera = rotation * x_board + translation.
struct BoardPose {
  cv::Matx33d rotation;
  cv::Vec3d translation;
};

// Holds the ray of every sub-pixel sample (the camera's image size, 3x3 per pixel), computed once
// by the constructor. render() and calibration_poses() are const and thread safe.
class BoardViewRenderer {
 public:
  static constexpr int kSupersampling = 3;
  static constexpr double kTexturePixelsPerMetre = 4000.0;  // 4 texels per millimetre
  static constexpr double kPaperMargin = 0.012;             // white paper around the printed board

  // Only the camera's intrinsics, distortion and image size are used. Throws InvalidInputError
  // for a board that validate() refuses.
  BoardViewRenderer(const perception::CharucoBoardDescription& board, const CameraModel& camera);

  // Grey 8-bit image; `seed` drives the noise, so every call with the same arguments is the same.
  [[nodiscard]] cv::Mat render(const BoardPose& pose, unsigned seed, double blur_sigma_px = 0.6,
                               double noise_sigma = 2.0) const;

  // `count` poses that a person waving the board in front of a camera would give: 0.38 to 0.58 m
  // away, tilted 10 to 45 degrees either way about both board axes, turned in the image, the board
  // centre put over a grid across the whole image so the distortion is seen at the rim.
  [[nodiscard]] std::vector<BoardPose> calibration_poses(int count, unsigned seed) const;

 private:
  // Bilinear sample of the board texture at board point (x, y) metres; white paper around it.
  [[nodiscard]] double board_value(double x, double y) const;

  perception::CharucoBoardDescription board_;
  CameraModel camera_;
  cv::Mat texture_;
  std::vector<cv::Point2d> rays_;
};

// What write_board_views wrote.
struct BoardViews {
  std::vector<std::filesystem::path> images;  // view_00.png, ...
  std::filesystem::path board;                // board.yaml, for `showme calibrate --board`
  std::filesystem::path calibration;          // true_calibration.yaml: the camera the views were rendered with
};

// Renders `count` views (calibration_poses(count, seed)) of `board` seen by `camera` into
// `directory` (created if missing), with the board's description and the camera's true
// calibration beside them. Throws VideoWriteError naming a file that cannot be written.
[[nodiscard]] BoardViews write_board_views(const perception::CharucoBoardDescription& board, const CameraModel& camera,
                                           int count, unsigned seed, const std::filesystem::path& directory);

}  // namespace showme::video_synthesis
