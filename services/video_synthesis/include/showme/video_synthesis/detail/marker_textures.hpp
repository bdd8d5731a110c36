// ArUco marker images as printed on paper (dark ink, off-white paper, a white quiet zone), kept
// per id and cell size so that each marker is warped from an image about as fine as it appears:
// bilinear sampling then behaves like area sampling and the edges stay sub-pixel exact.
#pragma once

#include <map>
#include <utility>

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>

namespace showme::video_synthesis::detail {

inline constexpr float kInkLevel = 25.0F;
inline constexpr float kPaperLevel = 235.0F;

class MarkerTextures {
 public:
  MarkerTextures(int dictionary_id, int quiet_zone_cells);

  // CV_32FC3 of (marker_bits + 2 + 2 * quiet_zone_cells) * cell_px pixels square.
  [[nodiscard]] const cv::Mat& texture(int id, int cell_px);
  // Cells across the printed square, quiet zone included, and across the black square alone.
  [[nodiscard]] int cells_across() const { return black_cells_ + 2 * quiet_zone_cells_; }
  [[nodiscard]] int black_cells() const { return black_cells_; }

 private:
  cv::Ptr<cv::aruco::Dictionary> dictionary_;
  int quiet_zone_cells_;
  int black_cells_;
  std::map<std::pair<int, int>, cv::Mat> cache_;
};

}  // namespace showme::video_synthesis::detail
