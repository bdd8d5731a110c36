// ArUco marker detection for perception: cv::aruco::detectMarkers with sub-pixel corner
// refinement and parameters chosen for the marker sizes of a tabletop scene, in one place so the
// pipeline and the benchmark's bare detector run with exactly the same parameters.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>

#include "showme/perception/camera_calibration.hpp"
#include "showme/perception/detail/edge_refinement.hpp"

namespace showme::perception {

// Corners in cv::aruco's order: the marker image's top-left, top-right, bottom-right, bottom-left
// (see MarkerPlacement for the marker frame they correspond to), pixels of the distorted image.
struct MarkerDetection {
  int id{0};
  std::array<cv::Point2f, 4> corners;
};

struct MarkerDetectorOptions {
  // Each side's edge located to a hundredth of a pixel along its whole length, the corners the
  // intersections of the four fitted lines (detail/edge_refinement.hpp). cv::aruco's own
  // refinement places the corner of a black square (an L-junction, not a checkerboard's X)
  // typically 0.1 px inside the true one and, on markers of 30-40 px, up to 1.7 px off, which
  // reads a 4 cm marker at 1.2 m about 8 mm too far away; see docs/perception.md.
  bool refine_edges{true};
  // cv::aruco's refinement before it (cv::aruco::CORNER_REFINE_NONE, _SUBPIX, _CONTOUR or
  // _APRILTAG). The edge fit needs none: it starts as well from the contour's corners. A marker
  // whose edges cannot be fitted (at the image border, no contrast) gets cv::cornerSubPix's
  // corners instead when this is _NONE.
  int corner_refinement{cv::aruco::CORNER_REFINE_NONE};
  // With refine_edges, a marker whose four edges cannot be fitted (a side cut by something in
  // front of it, its quiet zone off the image, no contrast) is dropped: on rendered frames every
  // fully visible marker's edges fit, and the one partly covered marker whose edges did not put
  // its element 42 mm off. True keeps it with cv::cornerSubPix's corners.
  bool keep_unfitted{false};
  // Smallest and largest marker perimeter, as a fraction of the image's larger side, that the
  // contour search keeps (OpenCV's defaults: at 1280 px, markers from 10 px a side). Raising the
  // floor saves no measurable time on tabletop frames, so it stays where OpenCV puts it.
  double min_marker_perimeter_rate{0.03};
  double max_marker_perimeter_rate{4.0};
  // Adaptive-threshold windows (odd, pixels): one pass per window from min to max in steps
  // (OpenCV's defaults). One window of 13 px is about 3x faster and finds every marker of the
  // rendered test frames too; the defaults stay, because rendered light is kinder than a room's
  // and the frame-rate goal is met without it (docs/perception.md).
  int threshold_window_min{3};
  int threshold_window_max{23};
  int threshold_window_step{10};
};

// The cv::aruco parameters the options stand for (every other field at OpenCV's default).
[[nodiscard]] cv::Ptr<cv::aruco::DetectorParameters> detector_parameters(const MarkerDetectorOptions& options);

class MarkerDetector {
 public:
  // `dictionary` as in MarkerMap::dictionary. Throws InvalidInputError for an unknown name or an
  // unusable option.
  explicit MarkerDetector(const std::string& dictionary, MarkerDetectorOptions options = {});
  // With the camera's calibration the edges are fitted in the undistorted image, where they are
  // straight: near the border of a webcam's image a marker's side bows by a tenth of a pixel.
  MarkerDetector(const std::string& dictionary, MarkerDetectorOptions options, const CameraCalibration& camera);

  // Every marker of the dictionary found in a BGR or grey image, in cv::aruco's order. An id seen
  // twice in one image is reported twice; the caller decides what that means. Markers dropped for
  // edges that do not fit go to `unfitted` when given.
  [[nodiscard]] std::vector<MarkerDetection> detect(const cv::Mat& image,
                                                    std::vector<MarkerDetection>* unfitted = nullptr) const;

  [[nodiscard]] const MarkerDetectorOptions& options() const { return options_; }
  [[nodiscard]] const cv::Ptr<cv::aruco::Dictionary>& dictionary() const { return dictionary_; }
  [[nodiscard]] const cv::Ptr<cv::aruco::DetectorParameters>& parameters() const { return parameters_; }

 private:
  MarkerDetectorOptions options_;
  cv::Ptr<cv::aruco::Dictionary> dictionary_;
  cv::Ptr<cv::aruco::DetectorParameters> parameters_;
  std::optional<detail::EdgeLens> lens_;
};

}  // namespace showme::perception
