#include "showme/video_synthesis/detail/element_shapes.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>

namespace showme::video_synthesis::detail {
namespace {

constexpr int kArcSegments = 8;

cv::Scalar shaded(const cv::Scalar& colour, double factor) { return colour * factor; }

// A stadium from a to b (hand plane at height z): convex, so fillConvexPoly draws it.
std::vector<Eigen::Vector3d> capsule(Eigen::Vector2d a, Eigen::Vector2d b, double radius, double z) {
  const Eigen::Vector2d along = (b - a).normalized();
  const double heading = std::atan2(along.y(), along.x());
  std::vector<Eigen::Vector3d> points;
  const auto arc = [&](const Eigen::Vector2d& centre, double from) {
    for (int i = 0; i <= kArcSegments; ++i) {
      const double angle = from + std::numbers::pi * i / kArcSegments;
      points.emplace_back(centre.x() + radius * std::cos(angle), centre.y() + radius * std::sin(angle), z);
    }
  };
  arc(b, heading - std::numbers::pi / 2.0);
  arc(a, heading + std::numbers::pi / 2.0);
  return points;
}

std::vector<Eigen::Vector3d> rounded_rectangle(double half_x, double half_y, double radius, double z) {
  std::vector<Eigen::Vector3d> points;
  const double corners[4][3] = {{half_x - radius, half_y - radius, 0.0},
                                {-half_x + radius, half_y - radius, 0.5},
                                {-half_x + radius, -half_y + radius, 1.0},
                                {half_x - radius, -half_y + radius, 1.5}};
  for (const auto& corner : corners) {
    for (int i = 0; i <= kArcSegments / 2; ++i) {
      const double angle = std::numbers::pi * (corner[2] + 0.5 * i / (kArcSegments / 2));
      points.emplace_back(corner[0] + radius * std::cos(angle), corner[1] + radius * std::sin(angle), z);
    }
  }
  return points;
}

}  // namespace

std::vector<Face> box_faces(const std::array<double, 3>& size, const cv::Scalar& colour) {
  const double hx = size[0] / 2.0;
  const double hy = size[1] / 2.0;
  const double h = size[2] / 2.0;  // the object's frame is its box centre
  using V = Eigen::Vector3d;
  return {
      {{V(hx, -hy, -h), V(hx, hy, -h), V(hx, hy, h), V(hx, -hy, h)}, V::UnitX(), shaded(colour, 0.72)},
      {{V(-hx, hy, -h), V(-hx, -hy, -h), V(-hx, -hy, h), V(-hx, hy, h)}, -V::UnitX(), shaded(colour, 0.60)},
      {{V(hx, hy, -h), V(-hx, hy, -h), V(-hx, hy, h), V(hx, hy, h)}, V::UnitY(), shaded(colour, 0.80)},
      {{V(-hx, -hy, -h), V(hx, -hy, -h), V(hx, -hy, h), V(-hx, -hy, h)}, -V::UnitY(), shaded(colour, 0.66)},
      {{V(-hx, -hy, h), V(hx, -hy, h), V(hx, hy, h), V(-hx, hy, h)}, V::UnitZ(), colour},
  };
}

std::vector<Face> hand_parts(bool with_forearm) {
  std::vector<Face> parts;
  const Eigen::Vector3d both_sides = Eigen::Vector3d::Zero();
  if (with_forearm) {
    // Wrist to elbow, rising towards the person; in pieces so that the part in view is still drawn
    // when the elbow is outside the camera's field.
    constexpr int kPieces = 4;
    for (int i = 0; i < kPieces; ++i) {
      const double t0 = static_cast<double>(i) / kPieces;
      const double t1 = static_cast<double>(i + 1) / kPieces;
      const auto x = [](double t) { return -0.045 - 0.28 * t; };
      const auto half_width = [](double t) { return 0.032 + 0.012 * t; };
      const auto z = [](double t) { return -0.01 + 0.14 * t; };
      parts.push_back({{{x(t0), half_width(t0), z(t0)},
                        {x(t0), -half_width(t0), z(t0)},
                        {x(t1), -half_width(t1), z(t1)},
                        {x(t1), half_width(t1), z(t1)}},
                       both_sides,
                       shaded(kSkinColour, 0.94 - 0.04 * t0)});
    }
  }
  // Right hand, palm down, fingers along +x: the thumb is on the +y side.
  struct Finger {
    double y;
    double length;
    double radius;
  };
  constexpr Finger kFingers[] = {
      {0.030, 0.074, 0.0105}, {0.0100, 0.082, 0.0108}, {-0.0100, 0.077, 0.0103}, {-0.030, 0.061, 0.0095}};
  int index = 0;
  for (const auto& finger : kFingers) {
    const double spread = finger.y * 1.2;  // radians per metre off the middle
    const Eigen::Vector2d base(0.038, finger.y);
    const Eigen::Vector2d tip = base + finger.length * Eigen::Vector2d(std::cos(spread), std::sin(spread));
    parts.push_back(
        {capsule(base, tip, finger.radius, -0.012), both_sides, shaded(kSkinColour, index % 2 == 0 ? 0.93 : 0.89)});
    ++index;
  }
  const double thumb_heading = 0.75;
  const Eigen::Vector2d thumb_base(-0.008, 0.034);
  parts.push_back(
      {capsule(thumb_base, thumb_base + 0.065 * Eigen::Vector2d(std::cos(thumb_heading), std::sin(thumb_heading)),
               0.0115, -0.015),
       both_sides, shaded(kSkinColour, 0.88)});
  parts.push_back({rounded_rectangle(0.055, 0.046, 0.022, -0.004), both_sides, kSkinColour});
  return parts;
}

cv::Scalar object_colour(const std::string& name) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : name) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  const cv::Mat hsv(1, 1, CV_8UC3,
                    cv::Scalar(static_cast<double>(hash % 180), 140.0 + static_cast<double>((hash >> 16) % 90),
                               140.0 + static_cast<double>((hash >> 32) % 80)));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const auto pixel = bgr.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(pixel[0]), static_cast<double>(pixel[1]), static_cast<double>(pixel[2])};
}

}  // namespace showme::video_synthesis::detail
