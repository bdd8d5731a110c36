// Camera intrinsics from views of a ChArUco board (OpenCV's ChArUco calibration): each view's
// markers are detected and its chessboard corners interpolated as it arrives, so a long video
// costs the corners only; calibrate() then solves for the camera and reports how well it fits.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/core.hpp>

#include "showme/perception/camera_calibration.hpp"
#include "showme/perception/charuco_board.hpp"

namespace showme::perception {

struct CharucoCalibrationOptions {
  // A view with fewer interpolated corners constrains the distortion too little to be worth it.
  int min_corners_per_view{12};
  int min_views{8};
  // More views than this (0: no limit) are thinned evenly: neighbouring video frames add little
  // and the solver's cost grows with every view.
  int max_views{60};
  // After a first solution, a view whose RMS error exceeds outlier_factor x the median view's
  // (and outlier_floor_px) is dropped and the camera solved again: a blurred or mis-detected
  // frame would otherwise bend the whole model.
  double outlier_factor{3.0};
  double outlier_floor_px{1.0};
  // cv::calibrateCamera flags (0: fx, fy, cx, cy and k1 k2 p1 p2 k3).
  int flags{0};
};

enum class ViewStatus {
  used,
  too_few_corners,  // includes views where the board was not seen at all
  collinear,        // every corner on one line: no constraint on the intrinsics
  not_the_board,    // markers of the board's dictionary, but not laid out as the board describes
  outlier,          // dropped after the first solution (see CharucoCalibrationOptions)
  thinned,          // usable, left out to stay within max_views
};

[[nodiscard]] const char* to_string(ViewStatus status) noexcept;

struct CalibrationView {
  std::string source;  // "frame 120", a file name: how the user finds the view again
  int markers{0};      // ArUco markers of the board detected
  int corners{0};      // ChArUco corners interpolated
  ViewStatus status{ViewStatus::too_few_corners};
  std::optional<double> rms_px;  // RMS reprojection error of the view's corners, when solved with
};

struct CharucoCalibrationResult {
  CameraCalibration calibration;       // reprojection_error_px set to rms_px
  double rms_px{0.0};                  // over every corner of every used view
  cv::Vec4d intrinsics_std_dev;        // estimated standard deviations of fx, fy, cx, cy, pixels
  std::vector<CalibrationView> views;  // every view added, in order

  [[nodiscard]] int views_used() const;
  [[nodiscard]] int views_rejected() const { return static_cast<int>(views.size()) - views_used(); }
};

class CharucoCalibrator {
 public:
  // Validates the board and options (InvalidInputError).
  explicit CharucoCalibrator(const CharucoBoardDescription& board, CharucoCalibrationOptions options = {});

  // Detects the board in one 8-bit grey or BGR image and keeps its corners. The first image sets
  // the image size; throws InvalidInputError naming `source` for an empty image or one of
  // another size. A view whose markers do not fit one plane laid out as the board says (a board
  // described with other dimensions than the print) is not_the_board: its corners would be wrong.
  const CalibrationView& add_view(const cv::Mat& image, const std::string& source);

  // Throws InvalidInputError naming how many usable views were found and how many are needed when
  // there are fewer than min_views (also after dropping outliers), and Error when OpenCV's solver fails.
  [[nodiscard]] CharucoCalibrationResult calibrate() const;

  [[nodiscard]] int usable_views() const;
  [[nodiscard]] const std::vector<CalibrationView>& views() const noexcept { return views_; }
  [[nodiscard]] cv::Size image_size() const noexcept { return image_size_; }
  // What OpenCV's corner interpolation was measured to add to a corner's true position, taken off
  // before the corners are refined again: (0.5, 0.5) px with OpenCV 4.6.
  [[nodiscard]] cv::Point2f corner_offset() const noexcept { return corner_offset_; }

 private:
  CharucoCalibrationOptions options_;
  cv::Ptr<cv::aruco::CharucoBoard> board_;
  cv::Ptr<cv::aruco::DetectorParameters> detector_;
  cv::Point2f corner_offset_;  // what the ChArUco interpolation adds to a corner's true position
  cv::Size image_size_;
  std::vector<CalibrationView> views_;
  // Per view (empty for views that are not usable): the corners, in OpenCV's pixel-centre
  // convention, and their ids.
  std::vector<cv::Mat> corners_;
  std::vector<cv::Mat> ids_;
};

}  // namespace showme::perception
