#include "showme/perception/charuco_calibration.hpp"

#include <fmt/format.h>

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "showme/core/error.hpp"

namespace showme::perception {
namespace {

struct Solution {
  double rms_px{0.0};
  cv::Mat camera_matrix;
  cv::Mat distortion;
  cv::Mat std_dev_intrinsics;
  std::vector<double> per_view_rms_px;
};

Solution solve(const std::vector<cv::Mat>& corners, const std::vector<cv::Mat>& ids,
               const cv::Ptr<cv::aruco::CharucoBoard>& board, cv::Size image_size, int flags) {
  Solution solution;
  std::vector<cv::Mat> rvecs;
  std::vector<cv::Mat> tvecs;
  cv::Mat std_dev_extrinsics;
  cv::Mat per_view;
  try {
    solution.rms_px = cv::aruco::calibrateCameraCharuco(
        corners, ids, board, image_size, solution.camera_matrix, solution.distortion, rvecs, tvecs,
        solution.std_dev_intrinsics, std_dev_extrinsics, per_view, flags,
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, DBL_EPSILON));
  } catch (const cv::Exception& error) {
    throw Error(fmt::format("the ChArUco calibration failed ({})", error.msg));
  }
  per_view.convertTo(per_view, CV_64F);
  solution.per_view_rms_px.assign(per_view.begin<double>(), per_view.end<double>());
  solution.camera_matrix.convertTo(solution.camera_matrix, CV_64F);
  solution.distortion.convertTo(solution.distortion, CV_64F);
  solution.std_dev_intrinsics.convertTo(solution.std_dev_intrinsics, CV_64F);
  if (!std::isfinite(solution.rms_px) || !cv::checkRange(solution.camera_matrix) ||
      !cv::checkRange(solution.distortion)) {
    throw Error("the ChArUco calibration did not converge (a value is not finite)");
  }
  return solution;
}

// OpenCV 4.6's interpolateCornersCharuco reports corners half a pixel right of and below where
// its own pinhole model (pixel centres at integer coordinates, as in projectPoints) puts them: it
// refines them with cornerSubPix in a frame shifted by half a pixel. Measured here on the board
// drawn exactly, rather than assumed, so that refine_corners starts from the right place whatever
// the version of OpenCV does.
cv::Point2f interpolation_offset(const cv::Ptr<cv::aruco::CharucoBoard>& board,
                                 const cv::Ptr<cv::aruco::DetectorParameters>& detector) {
  constexpr int kSquarePixels = 40;
  constexpr int kPad = 20;
  const cv::Size size = board->getChessboardSize();
  const double pixels_per_unit = kSquarePixels / static_cast<double>(board->getSquareLength());
  cv::Mat drawn;
  board->draw(cv::Size(size.width * kSquarePixels, size.height * kSquarePixels), drawn, 0, 1);
  cv::Mat image;
  cv::copyMakeBorder(drawn, image, kPad, kPad, kPad, kPad, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.8);
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(image, board->dictionary, marker_corners, marker_ids, detector);
  cv::Mat corners;
  cv::Mat ids;
  if (marker_ids.empty() ||
      cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, image, board, corners, ids) == 0) {
    throw Error("the ChArUco detector does not find the board's own drawing; cannot calibrate with it");
  }
  cv::Point2d sum(0.0, 0.0);
  for (int i = 0; i < ids.rows; ++i) {
    const cv::Point3f& object = board->chessboardCorners[static_cast<std::size_t>(ids.at<int>(i))];
    // The edge between pixels a-1 and a lies at a - 0.5.
    const cv::Point2d truth(kPad + object.x * pixels_per_unit - 0.5, kPad + object.y * pixels_per_unit - 0.5);
    sum += cv::Point2d(corners.at<cv::Point2f>(i)) - truth;
  }
  const auto half_pixels = [](double value) { return static_cast<float>(std::round(2.0 * value) / 2.0); };
  return {half_pixels(sum.x / ids.rows), half_pixels(sum.y / ids.rows)};
}

// Refines every interpolated corner again with cornerSubPix, its window half as wide as the
// distance to the nearest marker corner. OpenCV's own refinement uses wider windows that reach
// the markers' edges where squares are small or foreshortened, and pulls corners by up to 2 px
// there (measured on rendered views of known pose: RMS 0.13 px to 0.05 px, worst 1.9 px to 0.23 px).
// A corner that moves further than its window has locked onto something else and is dropped.
void refine_corners(const cv::Mat& grey, const std::vector<std::vector<cv::Point2f>>& marker_corners,
                    cv::Point2f offset, cv::Mat& corners, cv::Mat& ids) {
  constexpr int kMinHalfWindow = 2;
  constexpr int kMaxHalfWindow = 8;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 0.001);
  cv::Mat kept_corners(0, 1, CV_32FC2);
  cv::Mat kept_ids(0, 1, CV_32SC1);
  for (int i = 0; i < corners.rows; ++i) {
    const cv::Point2f guess = corners.at<cv::Point2f>(i) - offset;
    double nearest = 1e9;
    for (const auto& marker : marker_corners) {
      for (const auto& point : marker) nearest = std::min(nearest, static_cast<double>(cv::norm(point - guess)));
    }
    const int half = std::clamp(static_cast<int>(0.5 * nearest), kMinHalfWindow, kMaxHalfWindow);
    std::vector<cv::Point2f> refined{guess};
    cv::cornerSubPix(grey, refined, cv::Size(half, half), cv::Size(-1, -1), criteria);
    if (cv::norm(refined[0] - guess) > half) continue;
    kept_corners.push_back(refined[0]);
    kept_ids.push_back(ids.at<int>(i));
  }
  corners = kept_corners;
  ids = kept_ids;
}

// Whether the detected markers lie where the board puts them: one homography from the board
// plane must carry most of them to where they were seen, within half a marker (lens distortion
// bends a board by far less; a marker placed by the wrong layout is off by a square or more).
bool markers_fit_the_board(const cv::Ptr<cv::aruco::CharucoBoard>& board,
                           const std::vector<std::vector<cv::Point2f>>& corners, const std::vector<int>& ids) {
  constexpr double kFittingShare = 0.8;
  constexpr std::size_t kMinMarkers = 4;
  std::vector<cv::Point2f> on_board;
  std::vector<cv::Point2f> in_image;
  double edges = 0.0;
  std::size_t foreign = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const auto at = std::find(board->ids.begin(), board->ids.end(), ids[i]);
    if (at == board->ids.end()) {
      ++foreign;
      continue;
    }
    const auto& object = board->objPoints[static_cast<std::size_t>(at - board->ids.begin())];
    for (std::size_t k = 0; k < 4; ++k) {
      on_board.emplace_back(object[k].x, object[k].y);
      in_image.push_back(corners[i][k]);
      edges += cv::norm(corners[i][k] - corners[i][(k + 1) % 4]);
    }
  }
  const std::size_t placed = on_board.size() / 4;
  if (placed < kMinMarkers) return foreign == 0;  // too few to judge: the corner count decides
  const double side_px = edges / static_cast<double>(on_board.size());
  cv::Mat inliers;
  const cv::Mat homography = cv::findHomography(on_board, in_image, cv::RANSAC, 0.5 * side_px, inliers);
  if (homography.empty()) return false;
  std::size_t fitting = 0;
  for (std::size_t m = 0; m < placed; ++m) {
    bool all = true;
    for (int k = 0; k < 4; ++k) all = all && inliers.at<std::uint8_t>(static_cast<int>(4 * m) + k) != 0;
    fitting += all ? 1 : 0;
  }
  return static_cast<double>(fitting) >= kFittingShare * static_cast<double>(placed + foreign);
}

double median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace

const char* to_string(ViewStatus status) noexcept {
  switch (status) {
    case ViewStatus::used:
      return "used";
    case ViewStatus::too_few_corners:
      return "too few corners";
    case ViewStatus::collinear:
      return "corners on one line";
    case ViewStatus::not_the_board:
      return "not the board";
    case ViewStatus::outlier:
      return "outlier";
    case ViewStatus::thinned:
      return "thinned";
  }
  return "unknown";
}

int CharucoCalibrationResult::views_used() const {
  return static_cast<int>(std::count_if(views.begin(), views.end(),
                                        [](const CalibrationView& view) { return view.status == ViewStatus::used; }));
}

CharucoCalibrator::CharucoCalibrator(const CharucoBoardDescription& board, CharucoCalibrationOptions options)
    : options_(options),
      board_(board.make_board()),
      detector_(cv::aruco::DetectorParameters::create()),
      corner_offset_(interpolation_offset(board_, detector_)) {
  // Four corners determine a view's pose and nothing more; fewer cannot be solved at all.
  if (options_.min_corners_per_view < 6) throw InvalidInputError("a calibration view needs at least 6 corners");
  if (options_.min_corners_per_view > board.corner_count()) {
    throw InvalidInputError(fmt::format("a view cannot show {} corners: the {}x{} board has {}",
                                        options_.min_corners_per_view, board.squares_x, board.squares_y,
                                        board.corner_count()));
  }
  if (options_.min_views < 3) throw InvalidInputError("a calibration needs at least 3 views");
  if (options_.max_views != 0 && options_.max_views < options_.min_views) {
    throw InvalidInputError(fmt::format("the maximum number of views ({}) is below the minimum ({})",
                                        options_.max_views, options_.min_views));
  }
  if (!(options_.outlier_factor > 1.0) || !(options_.outlier_floor_px >= 0.0)) {
    throw InvalidInputError("the outlier factor must exceed 1 and the outlier floor must not be negative");
  }
}

const CalibrationView& CharucoCalibrator::add_view(const cv::Mat& image, const std::string& source) {
  if (image.empty()) throw InvalidInputError(fmt::format("{}: the image is empty", source));
  if (image.depth() != CV_8U) throw InvalidInputError(fmt::format("{}: only 8-bit images are read", source));
  if (views_.empty()) {
    image_size_ = image.size();
  } else if (image.size() != image_size_) {
    throw InvalidInputError(
        fmt::format("{}: the image is {}x{} but the views before it are {}x{}; calibrate one camera "
                    "at one resolution",
                    source, image.cols, image.rows, image_size_.width, image_size_.height));
  }
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  } else {
    grey = image;
  }

  CalibrationView view;
  view.source = source;
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<std::vector<cv::Point2f>> rejected;
  std::vector<int> marker_ids;
  cv::Mat corners;
  cv::Mat ids;
  cv::aruco::detectMarkers(grey, board_->dictionary, marker_corners, marker_ids, detector_, rejected);
  bool fits = true;
  if (!marker_ids.empty()) {
    fits = markers_fit_the_board(board_, marker_corners, marker_ids);
    // The board's layout recovers markers the detector alone missed (glare, blur at one edge).
    if (fits) cv::aruco::refineDetectedMarkers(grey, board_, marker_corners, marker_ids, rejected);
    view.markers = static_cast<int>(marker_ids.size());
    if (fits && cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, grey, board_, corners, ids) > 0) {
      refine_corners(grey, marker_corners, corner_offset_, corners, ids);
      view.corners = corners.rows;
    }
  }
  if (!fits) {
    view.status = ViewStatus::not_the_board;
    corners.release();
    ids.release();
  } else if (view.corners < options_.min_corners_per_view) {
    view.status = ViewStatus::too_few_corners;
    corners.release();
    ids.release();
  } else if (cv::aruco::testCharucoCornersCollinear(board_, ids)) {
    view.status = ViewStatus::collinear;
    corners.release();
    ids.release();
  } else {
    view.status = ViewStatus::used;
  }
  views_.push_back(view);
  corners_.push_back(corners);
  ids_.push_back(ids);
  return views_.back();
}

int CharucoCalibrator::usable_views() const {
  return static_cast<int>(std::count_if(views_.begin(), views_.end(),
                                        [](const CalibrationView& view) { return view.status == ViewStatus::used; }));
}

CharucoCalibrationResult CharucoCalibrator::calibrate() const {
  CharucoCalibrationResult result;
  result.views = views_;
  std::vector<std::size_t> selected;
  for (std::size_t i = 0; i < views_.size(); ++i) {
    if (views_[i].status == ViewStatus::used) selected.push_back(i);
  }
  const auto needed = static_cast<std::size_t>(options_.min_views);
  if (selected.size() < needed) {
    const auto not_the_board = std::count_if(views_.begin(), views_.end(), [](const CalibrationView& view) {
      return view.status == ViewStatus::not_the_board;
    });
    const std::string hint =
        not_the_board > 0
            ? fmt::format(
                  "; in {} views the markers are not where this board description puts them: do its squares, "
                  "lengths and dictionary match the print?",
                  not_the_board)
            : " (show the whole board, nearer, tilted, in every part of the image)";
    throw InvalidInputError(
        fmt::format("only {} of the {} views show the ChArUco board with at least {} corners; the "
                    "calibration needs {}{}",
                    selected.size(), views_.size(), options_.min_corners_per_view, needed, hint));
  }
  if (options_.max_views != 0 && selected.size() > static_cast<std::size_t>(options_.max_views)) {
    const std::size_t keep = static_cast<std::size_t>(options_.max_views);
    std::vector<std::size_t> thinned;
    for (std::size_t k = 0; k < keep; ++k) thinned.push_back(selected[k * (selected.size() - 1) / (keep - 1)]);
    for (const std::size_t i : selected) {
      if (!std::binary_search(thinned.begin(), thinned.end(), i)) result.views[i].status = ViewStatus::thinned;
    }
    selected = thinned;
  }

  const auto gather = [&](const std::vector<std::size_t>& indices) {
    std::vector<cv::Mat> corners;
    std::vector<cv::Mat> ids;
    for (const std::size_t i : indices) {
      corners.push_back(corners_[i]);
      ids.push_back(ids_[i]);
    }
    return solve(corners, ids, board_, image_size_, options_.flags);
  };
  Solution solution = gather(selected);

  const double threshold =
      std::max(options_.outlier_floor_px, options_.outlier_factor * median(solution.per_view_rms_px));
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < selected.size(); ++k) {
    if (solution.per_view_rms_px[k] > threshold) {
      result.views[selected[k]].status = ViewStatus::outlier;
      result.views[selected[k]].rms_px = solution.per_view_rms_px[k];
    } else {
      kept.push_back(selected[k]);
    }
  }
  if (kept.size() != selected.size()) {
    if (kept.size() < needed) {
      throw InvalidInputError(fmt::format(
          "{} of the {} usable views fit the camera model {:.2f} px or worse (over {:.1f} x the median view); the {} "
          "left are fewer than the {} the calibration needs",
          selected.size() - kept.size(), selected.size(), threshold, options_.outlier_factor, kept.size(), needed));
    }
    selected = kept;
    solution = gather(selected);
  }
  for (std::size_t k = 0; k < selected.size(); ++k) result.views[selected[k]].rms_px = solution.per_view_rms_px[k];

  result.rms_px = solution.rms_px;
  for (int i = 0; i < 4; ++i) result.intrinsics_std_dev[i] = solution.std_dev_intrinsics.at<double>(i);
  CameraCalibration& calibration = result.calibration;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) calibration.camera_matrix(r, c) = solution.camera_matrix.at<double>(r, c);
  }
  calibration.distortion.assign(solution.distortion.begin<double>(), solution.distortion.end<double>());
  calibration.image_size = image_size_;
  calibration.reprojection_error_px = solution.rms_px;
  return result;
}

}  // namespace showme::perception
