#include "showme/video_synthesis/detail/marker_textures.hpp"

#include <opencv2/imgproc.hpp>

namespace showme::video_synthesis::detail {

MarkerTextures::MarkerTextures(int dictionary_id, int quiet_zone_cells)
    : dictionary_(cv::aruco::getPredefinedDictionary(dictionary_id)),
      quiet_zone_cells_(quiet_zone_cells),
      black_cells_(dictionary_->markerSize + 2) {}

const cv::Mat& MarkerTextures::texture(int id, int cell_px) {
  const auto key = std::make_pair(id, cell_px);
  if (const auto found = cache_.find(key); found != cache_.end()) return found->second;
  cv::Mat bits;
  cv::aruco::drawMarker(dictionary_, id, black_cells_ * cell_px, bits, 1);
  const int quiet = quiet_zone_cells_ * cell_px;
  cv::copyMakeBorder(bits, bits, quiet, quiet, quiet, quiet, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::Mat grey;
  bits.convertTo(grey, CV_32F, (kPaperLevel - kInkLevel) / 255.0, kInkLevel);
  cv::Mat colour;
  cv::cvtColor(grey, colour, cv::COLOR_GRAY2BGR);
  return cache_.emplace(key, std::move(colour)).first->second;
}

}  // namespace showme::video_synthesis::detail
