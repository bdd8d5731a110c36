// Sub-pixel marker corners from the four edges of the black square rather than from its corners:
// cv::cornerSubPix, which every cv::aruco refinement builds on or replaces with contour pixels,
// is biased inwards at an L-shaped corner; a straight edge located along its whole length is not.
#pragma once

#include <array>
#include <optional>

#include <opencv2/core.hpp>

namespace showme::perception::detail {

// The lens, when known: edges are straight in the undistorted image only (near a wide lens's
// border a marker's side bows by a tenth of a pixel), so the lines are fitted there.
struct EdgeLens {
  cv::Matx33d camera_matrix;
  cv::Mat distortion;  // OpenCV's order, any length it accepts
};

// `corners`: a marker's black square in cv::aruco's order (clockwise in the image), within a
// pixel or two of the truth; `cells_across`: the square's width in cells (marker bits + 2
// border). Each edge is sampled across, every pixel along its middle 80 %, over a window kept
// inside the black border cell and the white quiet zone; the edge's position on each profile is
// where the profile's area balances (exact for any blur of a straight edge, given the ink and
// paper levels, which come from the whole side); cv::fitLine fits the line (least squares, then
// again without the points more than 0.5 px off it) and adjacent lines intersect in the corners.
// Up to three passes, until no corner moves 0.02 px; the lens is applied to the last. nullopt
// when a side lacks contrast or leaves the image, or a corner would move more than 3 px.
[[nodiscard]] std::optional<std::array<cv::Point2f, 4>> refine_corners_on_edges(
    const cv::Mat& grey, const std::array<cv::Point2f, 4>& corners, int cells_across, const EdgeLens* lens = nullptr);

}  // namespace showme::perception::detail
