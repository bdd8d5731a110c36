#include "showme/video_synthesis/detail/sprite.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "showme/video_synthesis/detail/marker_textures.hpp"

namespace showme::video_synthesis::detail {
namespace {

constexpr int kShift = 4;  // sub-pixel bits of the polygon vertices
constexpr float kShiftScale = 1 << kShift;
constexpr int kMaxCellPx = 64;

// A normalized line kernel of length `length` along `direction`, splatted bilinearly from many
// samples so that short and diagonal smears keep their exact length.
cv::Mat line_kernel(cv::Point2f direction, float length) {
  const int half = static_cast<int>(std::ceil(length / 2.0F)) + 1;
  const int size = 2 * half + 1;
  cv::Mat kernel = cv::Mat::zeros(size, size, CV_32F);
  const int samples = std::max(2, static_cast<int>(std::ceil(length * 4.0F)));
  for (int i = 0; i < samples; ++i) {
    const float t = (static_cast<float>(i) / static_cast<float>(samples - 1) - 0.5F) * length;
    const float x = static_cast<float>(half) + direction.x * t;
    const float y = static_cast<float>(half) + direction.y * t;
    const int x0 = static_cast<int>(std::floor(x));
    const int y0 = static_cast<int>(std::floor(y));
    const float fx = x - static_cast<float>(x0);
    const float fy = y - static_cast<float>(y0);
    kernel.at<float>(y0, x0) += (1.0F - fx) * (1.0F - fy);
    kernel.at<float>(y0, x0 + 1) += fx * (1.0F - fy);
    kernel.at<float>(y0 + 1, x0) += (1.0F - fx) * fy;
    kernel.at<float>(y0 + 1, x0 + 1) += fx * fy;
  }
  return kernel / cv::sum(kernel)[0];
}

}  // namespace

Sprite::Sprite(cv::Rect2f bounds, float margin_px, cv::Size image_size) {
  if (bounds.width < 0.0F || bounds.height < 0.0F) return;
  // Clamp before converting: far-off bounds must not overflow int.
  const auto clamp_x = [&](float v) { return std::clamp(v, -1.0F, static_cast<float>(image_size.width) + 1.0F); };
  const auto clamp_y = [&](float v) { return std::clamp(v, -1.0F, static_cast<float>(image_size.height) + 1.0F); };
  const int x0 = static_cast<int>(std::floor(clamp_x(bounds.x - margin_px)));
  const int y0 = static_cast<int>(std::floor(clamp_y(bounds.y - margin_px)));
  const int x1 = static_cast<int>(std::ceil(clamp_x(bounds.x + bounds.width + margin_px))) + 1;
  const int y1 = static_cast<int>(std::ceil(clamp_y(bounds.y + bounds.height + margin_px))) + 1;
  roi_ = cv::Rect(cv::Point(x0, y0), cv::Point(x1, y1)) & cv::Rect(cv::Point(0, 0), image_size);
  if (roi_.empty()) return;
  colour8_ = cv::Mat::zeros(roi_.size(), CV_8UC3);
  alpha8_ = cv::Mat::zeros(roi_.size(), CV_8UC1);
}

void Sprite::fill(const std::vector<Polygon>& polygons) {
  if (empty()) return;
  for (const auto& polygon : polygons) {
    std::vector<cv::Point> points;
    points.reserve(polygon.points.size());
    for (const auto& point : polygon.points) {
      points.emplace_back(static_cast<int>(std::lround((point.x - static_cast<float>(roi_.x)) * kShiftScale)),
                          static_cast<int>(std::lround((point.y - static_cast<float>(roi_.y)) * kShiftScale)));
    }
    // Drawing on black with anti-aliasing leaves premultiplied colour; the alpha gets the same edges.
    cv::fillConvexPoly(colour8_, points, polygon.colour, cv::LINE_AA, kShift);
    cv::fillConvexPoly(alpha8_, points, cv::Scalar(255), cv::LINE_AA, kShift);
  }
}

void Sprite::ensure_float() {
  if (is_float_) return;
  colour8_.convertTo(colour_, CV_32FC3);
  alpha8_.convertTo(alpha_, CV_32F, 1.0 / 255.0);
  colour8_.release();
  alpha8_.release();
  is_float_ = true;
}

void Sprite::warp_marker(const MarkerQuad& quad, MarkerTextures& textures) {
  if (empty()) return;
  ensure_float();
  float edge = 0.0F;
  for (std::size_t i = 0; i < 4; ++i)
    edge = std::max(edge, static_cast<float>(cv::norm(quad.corners[i] - quad.corners[(i + 1) % 4])));
  const int cell_px =
      std::clamp(static_cast<int>(std::ceil(edge / static_cast<float>(textures.cells_across()))), 1, kMaxCellPx);
  const cv::Mat& texture = textures.texture(quad.id, cell_px);
  const auto n = static_cast<float>(texture.cols);
  // Pixel centres sit at integer coordinates, so the texture's outer edge is at -0.5 and n - 0.5.
  const std::vector<cv::Point2f> source{{-0.5F, -0.5F}, {n - 0.5F, -0.5F}, {n - 0.5F, n - 0.5F}, {-0.5F, n - 0.5F}};
  cv::Rect2f local_bounds = cv::boundingRect(quad.corners);
  const cv::Rect region = cv::Rect(static_cast<int>(std::floor(local_bounds.x)) - roi_.x - 1,
                                   static_cast<int>(std::floor(local_bounds.y)) - roi_.y - 1,
                                   static_cast<int>(std::ceil(local_bounds.width)) + 3,
                                   static_cast<int>(std::ceil(local_bounds.height)) + 3) &
                          cv::Rect(cv::Point(0, 0), roi_.size());
  if (region.empty()) return;
  cv::Mat warped;
  cv::Mat coverage;
  if (quad.camera != nullptr && quad.undistorted_corners.size() == 4) {
    // Each pixel of the region back through the lens to the pinhole image, where the marker is a
    // plane's homography of the texture, and from there to the texture.
    const cv::Mat to_texture = cv::getPerspectiveTransform(quad.undistorted_corners, source);
    std::vector<cv::Point2f> pixels;
    pixels.reserve(static_cast<std::size_t>(region.area()));
    for (int y = 0; y < region.height; ++y) {
      for (int x = 0; x < region.width; ++x) {
        pixels.emplace_back(static_cast<float>(roi_.x + region.x + x), static_cast<float>(roi_.y + region.y + y));
      }
    }
    std::vector<cv::Point2f> pinhole;
    cv::undistortPoints(pixels, pinhole, quad.camera->camera_matrix, quad.camera->distortion, cv::noArray(),
                        quad.camera->camera_matrix,
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-6));
    std::vector<cv::Point2f> texels;
    cv::perspectiveTransform(pinhole, texels, to_texture);
    cv::Mat map(region.size(), CV_32FC2, texels.data());
    cv::remap(texture, warped, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
    cv::remap(cv::Mat::ones(texture.size(), CV_32F), coverage, map, cv::noArray(), cv::INTER_LINEAR,
              cv::BORDER_CONSTANT, cv::Scalar(0));
  } else {
    std::vector<cv::Point2f> target;
    for (const auto& corner : quad.corners) {
      target.emplace_back(corner.x - static_cast<float>(roi_.x + region.x),
                          corner.y - static_cast<float>(roi_.y + region.y));
    }
    const cv::Mat homography = cv::getPerspectiveTransform(source, target);
    cv::warpPerspective(texture, warped, homography, region.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                        cv::Scalar::all(0));
    cv::warpPerspective(cv::Mat::ones(texture.size(), CV_32F), coverage, homography, region.size(), cv::INTER_LINEAR,
                        cv::BORDER_CONSTANT, cv::Scalar(0));
  }
  cv::Mat colour = colour_(region);
  cv::Mat alpha = alpha_(region);
  for (int y = 0; y < region.height; ++y) {
    const auto* w = warped.ptr<float>(y);
    const auto* m = coverage.ptr<float>(y);
    auto* c = colour.ptr<float>(y);
    auto* a = alpha.ptr<float>(y);
    for (int x = 0; x < region.width; ++x) {
      const float keep = 1.0F - m[x];
      for (int k = 0; k < 3; ++k) c[3 * x + k] = w[3 * x + k] + c[3 * x + k] * keep;
      a[x] = m[x] + a[x] * keep;
    }
  }
}

void Sprite::blur_along(cv::Point2f velocity_px) {
  if (empty()) return;
  const auto length = static_cast<float>(cv::norm(velocity_px));
  if (length < 0.5F) return;
  ensure_float();
  const cv::Mat kernel = line_kernel(velocity_px / length, length);
  cv::filter2D(colour_, colour_, -1, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_CONSTANT);
  cv::filter2D(alpha_, alpha_, -1, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_CONSTANT);
}

void Sprite::composite_onto(cv::Mat& frame) const {
  if (empty()) return;
  cv::Mat colour = colour_;
  cv::Mat alpha = alpha_;
  if (!is_float_) {
    colour8_.convertTo(colour, CV_32FC3);
    alpha8_.convertTo(alpha, CV_32F, 1.0 / 255.0);
  }
  cv::Mat target = frame(roi_);
  for (int y = 0; y < roi_.height; ++y) {
    const auto* c = colour.ptr<float>(y);
    const auto* a = alpha.ptr<float>(y);
    auto* f = target.ptr<float>(y);
    for (int x = 0; x < roi_.width; ++x) {
      const float keep = 1.0F - a[x];
      for (int k = 0; k < 3; ++k) f[3 * x + k] = f[3 * x + k] * keep + c[3 * x + k];
    }
  }
}

cv::Rect2f bounds_of(const std::vector<Polygon>& polygons, const std::vector<MarkerQuad>& quads) {
  float x0 = std::numeric_limits<float>::max();
  float y0 = x0;
  float x1 = std::numeric_limits<float>::lowest();
  float y1 = x1;
  const auto add = [&](const std::vector<cv::Point2f>& points) {
    for (const auto& p : points) {
      x0 = std::min(x0, p.x);
      y0 = std::min(y0, p.y);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
    }
  };
  for (const auto& polygon : polygons) add(polygon.points);
  for (const auto& quad : quads) add(quad.corners);
  if (x1 < x0) return {0.0F, 0.0F, -1.0F, -1.0F};
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace showme::video_synthesis::detail
