#include "showme/video_synthesis/detail/table_texture.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>

namespace showme::video_synthesis::detail {
namespace {

// Smooth noise in [-1, 1]: a coarse random grid, upsampled bicubically.
cv::Mat value_noise(cv::RNG& rng, cv::Size size, cv::Size grid) {
  cv::Mat coarse(grid, CV_32F);
  rng.fill(coarse, cv::RNG::UNIFORM, -1.0, 1.0);
  cv::Mat fine;
  cv::resize(coarse, fine, size, 0.0, 0.0, cv::INTER_CUBIC);
  return fine;
}

}  // namespace

cv::Mat make_table_texture(cv::Size size, std::uint64_t seed) {
  cv::RNG rng(seed);
  // Grain runs along image x: rings are bands in y, bent by slow noise; fibres are streaks
  // stretched along x; blotches vary the tone.
  const cv::Mat bend = value_noise(rng, size, cv::Size(6, 5));
  const cv::Mat fibres = value_noise(rng, size, cv::Size(12, std::max(2, size.height / 3)));
  const cv::Mat blotches = value_noise(rng, size, cv::Size(9, 6));
  const double ring_period_px = 38.0 + rng.uniform(0.0, 10.0);
  cv::Mat tone(size, CV_32F);
  for (int y = 0; y < size.height; ++y) {
    const float* b = bend.ptr<float>(y);
    const float* f = fibres.ptr<float>(y);
    const float* s = blotches.ptr<float>(y);
    float* t = tone.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) {
      const double ring = std::sin(2.0 * std::numbers::pi * (y / ring_period_px + 2.5 * b[x]));
      t[x] = static_cast<float>(0.88 + 0.05 * ring * ring * ring + 0.035 * f[x] + 0.04 * s[x]);
    }
  }
  const cv::Scalar wood(78.0, 122.0, 168.0);  // BGR, a mid oak
  std::vector<cv::Mat> channels(3);
  for (int c = 0; c < 3; ++c) channels[static_cast<std::size_t>(c)] = tone * wood[c];
  cv::Mat texture;
  cv::merge(channels, texture);
  return texture;
}

}  // namespace showme::video_synthesis::detail
