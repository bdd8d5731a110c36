// Images of a printed ChArUco board as a real camera with known intrinsics and lens distortion
// would see it, for the calibration tests: video_synthesis's board view renderer with the tests'
// reference camera.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "showme/perception/charuco_board.hpp"
#include "showme/video_synthesis/board_views.hpp"
#include "showme/video_synthesis/camera_model.hpp"

namespace showme::testing {

struct TestCamera {
  cv::Matx33d camera_matrix;
  std::vector<double> distortion;  // k1 k2 p1 p2 k3
  cv::Size image_size;
};

// An 800x600 webcam-like camera: fx and fy differ and the principal point is off centre, so a
// solver that assumed either would be caught; barrel distortion of a few pixels at the rim.
inline TestCamera reference_camera() {
  return {cv::Matx33d(622.0, 0.0, 408.5, 0.0, 616.0, 293.0, 0.0, 0.0, 1.0),
          {-0.13, 0.06, 0.0012, -0.0009, -0.01},
          cv::Size(800, 600)};
}

using BoardPose = video_synthesis::BoardPose;

class CharucoViewRenderer : public video_synthesis::BoardViewRenderer {
 public:
  CharucoViewRenderer(const perception::CharucoBoardDescription& board, const TestCamera& camera)
      : BoardViewRenderer(board, model_of(camera)) {}

 private:
  static video_synthesis::CameraModel model_of(const TestCamera& camera) {
    video_synthesis::CameraModel model;
    model.camera_matrix = camera.camera_matrix;
    for (int i = 0; i < 5; ++i) model.distortion[i] = camera.distortion[static_cast<std::size_t>(i)];
    model.image_size = camera.image_size;
    return model;
  }
};

}  // namespace showme::testing
