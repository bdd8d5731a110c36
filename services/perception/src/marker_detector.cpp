#include "showme/perception/marker_detector.hpp"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>

#include "showme/core/error.hpp"
#include "showme/perception/detail/edge_refinement.hpp"
#include "showme/perception/marker_map.hpp"

namespace showme::perception {
namespace {

void validate(const MarkerDetectorOptions& options) {
  const auto fail = [](const std::string& what) { throw InvalidInputError(fmt::format("marker detector: {}", what)); };
  if (options.corner_refinement < cv::aruco::CORNER_REFINE_NONE ||
      options.corner_refinement > cv::aruco::CORNER_REFINE_APRILTAG) {
    fail(fmt::format("corner refinement {} is not a cv::aruco::CornerRefineMethod", options.corner_refinement));
  }
  if (!(options.min_marker_perimeter_rate > 0.0) ||
      !(options.max_marker_perimeter_rate > options.min_marker_perimeter_rate)) {
    fail(fmt::format("marker perimeter rates {}..{} are not an increasing positive range",
                     options.min_marker_perimeter_rate, options.max_marker_perimeter_rate));
  }
  if (options.threshold_window_min < 3 || options.threshold_window_max < options.threshold_window_min ||
      options.threshold_window_step < 1) {
    fail(fmt::format("threshold windows {}..{} step {} are not a range of windows of 3 px or more",
                     options.threshold_window_min, options.threshold_window_max, options.threshold_window_step));
  }
}

}  // namespace

cv::Ptr<cv::aruco::DetectorParameters> detector_parameters(const MarkerDetectorOptions& options) {
  auto parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = options.corner_refinement;
  parameters->minMarkerPerimeterRate = options.min_marker_perimeter_rate;
  parameters->maxMarkerPerimeterRate = options.max_marker_perimeter_rate;
  parameters->adaptiveThreshWinSizeMin = options.threshold_window_min;
  parameters->adaptiveThreshWinSizeMax = options.threshold_window_max;
  parameters->adaptiveThreshWinSizeStep = options.threshold_window_step;
  return parameters;
}

MarkerDetector::MarkerDetector(const std::string& dictionary, MarkerDetectorOptions options)
    : options_(options), dictionary_(cv::aruco::getPredefinedDictionary(aruco_dictionary_id(dictionary))) {
  validate(options_);
  parameters_ = detector_parameters(options_);
}

MarkerDetector::MarkerDetector(const std::string& dictionary, MarkerDetectorOptions options,
                               const CameraCalibration& camera)
    : MarkerDetector(dictionary, options) {
  lens_ = detail::EdgeLens{camera.camera_matrix, cv::Mat(camera.distortion, true)};
}

std::vector<MarkerDetection> MarkerDetector::detect(const cv::Mat& image,
                                                    std::vector<MarkerDetection>* unfitted) const {
  cv::Mat grey;
  if (image.channels() == 3 && image.depth() == CV_8U) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 1 && image.depth() == CV_8U) {
    grey = image;
  } else {
    throw InvalidInputError(
        fmt::format("marker detector: an image of {} channels of depth {} is neither 8-bit BGR nor grey",
                    image.channels(), image.depth()));
  }
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(grey, dictionary_, corners, ids, parameters_);
  const int cells_across = dictionary_->markerSize + 2;
  std::vector<MarkerDetection> detections;
  detections.reserve(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    MarkerDetection detection{ids[i], {corners[i][0], corners[i][1], corners[i][2], corners[i][3]}};
    if (!options_.refine_edges) {
      detections.push_back(detection);
      continue;
    }
    if (const auto refined =
            detail::refine_corners_on_edges(grey, detection.corners, cells_across, lens_ ? &*lens_ : nullptr)) {
      detection.corners = *refined;
      detections.push_back(detection);
      continue;
    }
    if (options_.corner_refinement == cv::aruco::CORNER_REFINE_NONE) {
      // What CORNER_REFINE_SUBPIX would have done for this marker, with its parameters.
      std::vector<cv::Point2f> points(detection.corners.begin(), detection.corners.end());
      const cv::Size window(parameters_->cornerRefinementWinSize, parameters_->cornerRefinementWinSize);
      cv::cornerSubPix(
          grey, points, window, cv::Size(-1, -1),
          cv::TermCriteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS,
                           parameters_->cornerRefinementMaxIterations, parameters_->cornerRefinementMinAccuracy));
      std::copy(points.begin(), points.end(), detection.corners.begin());
    }
    if (options_.keep_unfitted) {
      detections.push_back(detection);
    } else if (unfitted != nullptr) {
      unfitted->push_back(detection);
    }
  }
  return detections;
}

}  // namespace showme::perception
