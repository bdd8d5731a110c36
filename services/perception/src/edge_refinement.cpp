#include "showme/perception/detail/edge_refinement.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace showme::perception::detail {
namespace {

constexpr int kMaxPasses = 3;
constexpr float kConverged = 0.02F;      // pixels: a pass that moves no corner more is the last
constexpr float kSampleStep = 0.5F;      // pixels between samples across an edge
constexpr float kProfileSpacing = 1.0F;  // pixels between profiles along an edge
constexpr float kWindowPerCell = 0.6F;   // half-window across the edge, in cells: inside the border cell
constexpr float kMinWindow = 1.5F;
constexpr float kMaxWindow = 4.0F;
constexpr float kMinSide = 8.0F;         // pixels; smaller squares keep cv::aruco's corners
constexpr float kMinContrast = 10.0F;    // grey levels between ink and paper
constexpr float kMaxCornerShift = 3.0F;  // pixels from the corners given
constexpr int kLevelSamples = 2;         // samples at each end of a profile that give the levels
constexpr float kOutlierPx = 0.5F;       // edge points farther than this from the first fit are left out of the second
constexpr int kLensNodes = 5;            // points per side taken through the lens
// A profile whose own ink or paper level is this fraction of the contrast away from the side's
// crossed something else (a finger over the marker or its quiet zone, a shadow's edge).
constexpr float kLevelTolerance = 0.15F;
// A side with fewer consistent profiles, or fewer points on its fitted line, is partly covered:
// its edge, and so the pose, would be off by centimetres (measured at occlusion boundaries).
constexpr float kMinConsistentFraction = 0.85F;
constexpr float kMinInlierFraction = 0.8F;

// The k-th of kLensNodes evenly spread indices into `count` edge points, first and last included.
std::size_t node_index(std::size_t count, int k) {
  return static_cast<std::size_t>(std::lround(static_cast<double>(count - 1) * k / (kLensNodes - 1)));
}

struct Line {
  cv::Point2f point;
  cv::Point2f direction;
};

std::optional<cv::Point2f> intersect(const Line& a, const Line& b) {
  const float cross = a.direction.x * b.direction.y - a.direction.y * b.direction.x;
  if (std::abs(cross) < 1e-3F) return std::nullopt;  // (near-)parallel adjacent sides: no marker
  const cv::Point2f offset = b.point - a.point;
  const float s = (offset.x * b.direction.y - offset.y * b.direction.x) / cross;
  return a.point + s * a.direction;
}

// Bilinear grey level at a point known to lie inside the image (0 <= x <= cols - 1, ...).
float sample(const cv::Mat& grey, float x, float y) {
  const int x0 = std::min(static_cast<int>(x), grey.cols - 2);
  const int y0 = std::min(static_cast<int>(y), grey.rows - 2);
  const float fx = x - static_cast<float>(x0);
  const float fy = y - static_cast<float>(y0);
  const std::uint8_t* row0 = grey.ptr<std::uint8_t>(y0) + x0;
  const std::uint8_t* row1 = grey.ptr<std::uint8_t>(y0 + 1) + x0;
  const float top = static_cast<float>(row0[0]) + fx * static_cast<float>(row0[1] - row0[0]);
  const float bottom = static_cast<float>(row1[0]) + fx * static_cast<float>(row1[1] - row1[0]);
  return top + fy * (bottom - top);
}

// Where one side's edge crosses each of its profiles, or nullopt.
std::optional<std::vector<cv::Point2f>> edge_points(const cv::Mat& grey, cv::Point2f p0, cv::Point2f p1,
                                                    float orientation, int cells_across) {
  const cv::Point2f along = p1 - p0;
  const auto length = static_cast<float>(cv::norm(along));
  if (length < kMinSide) return std::nullopt;
  const cv::Point2f d = along / length;
  const cv::Point2f n = orientation * cv::Point2f(d.y, -d.x);  // outwards, towards the quiet zone
  const float window = std::clamp(kWindowPerCell * length / static_cast<float>(cells_across), kMinWindow, kMaxWindow);
  const int half = static_cast<int>(std::lround(window / kSampleStep));
  const int samples = 2 * half + 1;
  const float margin = std::max(2.0F, 0.1F * length);
  const int profiles = static_cast<int>(std::floor((length - 2.0F * margin) / kProfileSpacing)) + 1;
  if (profiles < 3) return std::nullopt;
  const float max_x = static_cast<float>(grey.cols - 1);
  const float max_y = static_cast<float>(grey.rows - 1);
  for (const cv::Point2f end :
       {p0 + d * margin, p0 + d * (margin + static_cast<float>(profiles - 1) * kProfileSpacing)}) {
    for (const float s : {-window - kSampleStep, window + kSampleStep}) {
      const cv::Point2f at = end + n * s;
      if (at.x < 0.0F || at.y < 0.0F || at.x > max_x || at.y > max_y) return std::nullopt;  // off the image
    }
  }

  std::vector<float> values(static_cast<std::size_t>(profiles * samples));
  for (int j = 0; j < profiles; ++j) {
    const cv::Point2f foot = p0 + d * (margin + static_cast<float>(j) * kProfileSpacing);
    for (int k = 0; k < samples; ++k) {
      const cv::Point2f at = foot + n * (static_cast<float>(k - half) * kSampleStep);
      values[static_cast<std::size_t>(j * samples + k)] = sample(grey, at.x, at.y);
    }
  }
  // Ink and paper levels from every profile's ends: one side's many samples average the sensor
  // noise out, which a level taken from each profile alone would turn into edge noise.
  double ink = 0.0;
  double paper = 0.0;
  for (int j = 0; j < profiles; ++j) {
    const float* v = values.data() + static_cast<std::ptrdiff_t>(j * samples);
    for (int k = 0; k < kLevelSamples; ++k) {
      ink += v[k];
      paper += v[samples - 1 - k];
    }
  }
  ink /= profiles * kLevelSamples;
  paper /= profiles * kLevelSamples;
  const auto contrast = static_cast<float>(paper - ink);
  if (contrast < kMinContrast) return std::nullopt;

  std::vector<cv::Point2f> points;
  points.reserve(static_cast<std::size_t>(profiles));
  const float tolerance = kLevelTolerance * contrast;
  for (int j = 0; j < profiles; ++j) {
    const float* v = values.data() + static_cast<std::ptrdiff_t>(j * samples);
    float profile_ink = 0.0F;
    float profile_paper = 0.0F;
    for (int k = 0; k < kLevelSamples; ++k) {
      profile_ink += v[k];
      profile_paper += v[samples - 1 - k];
    }
    profile_ink /= kLevelSamples;
    profile_paper /= kLevelSamples;
    if (std::abs(profile_ink - static_cast<float>(ink)) > tolerance ||
        std::abs(profile_paper - static_cast<float>(paper)) > tolerance) {
      continue;
    }
    // Area of the paper fraction over [-window, window] (trapezoids); a straight step at e has
    // area window - e, and blur moves no area across the step.
    float area = 0.0F;
    for (int k = 0; k < samples; ++k) {
      const float fraction = (v[k] - static_cast<float>(ink)) / contrast;
      area += (k == 0 || k == samples - 1) ? 0.5F * fraction : fraction;
    }
    const float edge = static_cast<float>(half) * kSampleStep - area * kSampleStep;
    points.push_back(p0 + d * (margin + static_cast<float>(j) * kProfileSpacing) + n * edge);
  }
  if (static_cast<float>(points.size()) < kMinConsistentFraction * static_cast<float>(profiles) || points.size() < 3) {
    return std::nullopt;
  }
  return points;
}

// Least squares, then again without the points far from the first line: a profile that crossed
// a speck or a shadow's edge does not bend the side. Nothing when too few points are on the line.
std::optional<Line> fit(const std::vector<cv::Point2f>& points) {
  cv::Vec4f first;
  cv::fitLine(points, first, cv::DIST_L2, 0.0, 0.01, 0.01);
  const cv::Point2f direction(first[0], first[1]);
  const cv::Point2f origin(first[2], first[3]);
  std::vector<cv::Point2f> inliers;
  inliers.reserve(points.size());
  for (const auto& p : points) {
    if (std::abs((p - origin).cross(direction)) <= kOutlierPx) inliers.push_back(p);
  }
  if (inliers.size() < 3 ||
      static_cast<float>(inliers.size()) < kMinInlierFraction * static_cast<float>(points.size())) {
    return std::nullopt;
  }
  if (inliers.size() == points.size()) return Line{origin, direction};
  cv::Vec4f second;
  cv::fitLine(inliers, second, cv::DIST_L2, 0.0, 0.01, 0.01);
  return Line{{second[2], second[3]}, {second[0], second[1]}};
}

// Distorted pixels to the pixels of the same camera without distortion, and back.
std::vector<cv::Point2f> undistorted(const std::vector<cv::Point2f>& points, const EdgeLens& lens) {
  std::vector<cv::Point2f> ideal;
  cv::undistortPoints(points, ideal, lens.camera_matrix, lens.distortion, cv::noArray(), lens.camera_matrix,
                      cv::TermCriteria(cv::TermCriteria::COUNT, 8, 0.0));
  return ideal;
}

std::vector<cv::Point2f> distorted(const std::vector<cv::Point2f>& ideal, const EdgeLens& lens) {
  const cv::Matx33d& k = lens.camera_matrix;
  std::vector<cv::Point3d> rays;
  for (const auto& p : ideal) rays.emplace_back((p.x - k(0, 2)) / k(0, 0), (p.y - k(1, 2)) / k(1, 1), 1.0);
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(rays, cv::Vec3d::all(0.0), cv::Vec3d::all(0.0), k, lens.distortion, pixels);
  std::vector<cv::Point2f> result;
  for (const auto& p : pixels) result.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  return result;
}

}  // namespace

std::optional<std::array<cv::Point2f, 4>> refine_corners_on_edges(const cv::Mat& grey,
                                                                  const std::array<cv::Point2f, 4>& corners,
                                                                  int cells_across, const EdgeLens* lens) {
  CV_Assert(grey.type() == CV_8UC1 && cells_across > 0);
  // The square's area in image coordinates (y down) is positive for cv::aruco's clockwise order.
  float area = 0.0F;
  for (std::size_t i = 0; i < 4; ++i) area += corners[i].cross(corners[(i + 1) % 4]);
  const float orientation = area > 0.0F ? 1.0F : -1.0F;

  // Corners from four fitted lines (through the lens when given), or nullopt.
  const auto corners_of = [&](std::array<std::vector<cv::Point2f>, 4> sides,
                              const EdgeLens* through) -> std::optional<std::vector<cv::Point2f>> {
    if (through != nullptr) {
      // The lens's displacement is smooth: taken at kLensNodes points along each side (one call
      // for all four) and interpolated between them, it is exact to far below a hundredth of a
      // pixel at a fraction of the cost of undistorting every edge point.
      std::vector<cv::Point2f> nodes;
      for (const auto& side : sides) {
        for (int k = 0; k < kLensNodes; ++k) nodes.push_back(side[node_index(side.size(), k)]);
      }
      const std::vector<cv::Point2f> moved = undistorted(nodes, *through);
      for (std::size_t i = 0; i < 4; ++i) {
        auto& side = sides[i];
        for (int k = 0; k + 1 < kLensNodes; ++k) {
          const std::size_t from = node_index(side.size(), k);
          const std::size_t to = node_index(side.size(), k + 1);
          const cv::Point2f shift_from =
              moved[i * kLensNodes + static_cast<std::size_t>(k)] - nodes[i * kLensNodes + static_cast<std::size_t>(k)];
          const cv::Point2f shift_to = moved[i * kLensNodes + static_cast<std::size_t>(k) + 1] -
                                       nodes[i * kLensNodes + static_cast<std::size_t>(k) + 1];
          const std::size_t last = k + 2 == kLensNodes ? to : to - 1;
          for (std::size_t j = from; j <= last; ++j) {
            const float t = to > from ? static_cast<float>(j - from) / static_cast<float>(to - from) : 0.0F;
            side[j] += shift_from + t * (shift_to - shift_from);
          }
        }
      }
    }
    std::array<Line, 4> lines;
    for (std::size_t i = 0; i < 4; ++i) {
      const auto line = fit(sides[i]);
      if (!line) return std::nullopt;
      lines[i] = *line;
    }
    std::vector<cv::Point2f> found;
    for (std::size_t i = 0; i < 4; ++i) {
      const auto corner = intersect(lines[(i + 3) % 4], lines[i]);
      if (!corner) return std::nullopt;
      found.push_back(*corner);
    }
    if (through != nullptr) found = distorted(found, *through);
    for (std::size_t i = 0; i < 4; ++i) {
      if (cv::norm(found[i] - corners[i]) > kMaxCornerShift) return std::nullopt;
    }
    return found;
  };

  // Passes in the image as it is until the corners settle; the lens, which bends a side by a
  // tenth of a pixel at most, changes where the corners end up, not where the profiles go, so
  // only the last pass's edge points go through it.
  std::array<cv::Point2f, 4> refined = corners;
  std::array<std::vector<cv::Point2f>, 4> sides;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    for (std::size_t i = 0; i < 4; ++i) {
      auto points = edge_points(grey, refined[i], refined[(i + 1) % 4], orientation, cells_across);
      if (!points) return std::nullopt;
      sides[i] = std::move(*points);
    }
    const auto found = corners_of(sides, nullptr);
    if (!found) return std::nullopt;
    float moved = 0.0F;
    for (std::size_t i = 0; i < 4; ++i) {
      moved = std::max(moved, static_cast<float>(cv::norm((*found)[i] - refined[i])));
      refined[i] = (*found)[i];
    }
    if (moved < kConverged) break;
  }
  if (lens != nullptr) {
    const auto found = corners_of(sides, lens);
    if (!found) return std::nullopt;
    std::copy(found->begin(), found->end(), refined.begin());
  }
  return refined;
}

}  // namespace showme::perception::detail
