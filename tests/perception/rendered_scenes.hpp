// Random tabletop scenes for perception tests: a hand and objects with markers of 4-6 cm, placed
// across a rendered camera's field at 0.6-1.2 m, moving a little (so motion blur has something to
// smear), with the ground truth and which markers are fully visible (in the image with their quiet
// zone, and not under anything painted after them), worked out from the renderer's own shapes.
#pragma once

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/perception/marker_map.hpp"
#include "showme/video_synthesis/camera_model.hpp"
#include "showme/video_synthesis/detail/element_shapes.hpp"
#include "showme/video_synthesis/detail/projector.hpp"

namespace showme::perception::testing {

inline constexpr double kFps = 30.0;

inline Pose pose_of(const Eigen::Vector3d& position, double yaw, double roll = 0.0, double pitch = 0.0) {
  Pose pose;
  pose.position = position;
  pose.orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  return pose;
}

// Heading of the element's x axis in the table plane, radians.
inline double yaw_of(const Pose& pose) {
  const Eigen::Vector3d x = pose.orientation * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

inline double angle_difference_deg(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi)) * 180.0 / std::numbers::pi;
}

// One hand and five objects: marker sides 4.0, 4.7, 5.4, 6.0 cm and 5 cm on the hand; the book's
// top face is long enough for two markers (default_marker_map).
inline SceneDescription accuracy_scene() {
  SceneDescription scene;
  scene.hands = {"hand"};
  scene.objects = {{"small_box", std::array<double, 3>{0.06, 0.06, 0.05}},
                   {"cup", std::array<double, 3>{0.07, 0.07, 0.10}},
                   {"can", std::array<double, 3>{0.08, 0.08, 0.12}},
                   {"plate", std::array<double, 3>{0.11, 0.10, 0.03}},
                   {"book", std::array<double, 3>{0.20, 0.10, 0.04}}};
  return scene;
}

// The camera of a trial: the default one, `height` above the table, looking straight down.
inline video_synthesis::CameraModel camera_at_height(double height) {
  video_synthesis::CameraModel camera = video_synthesis::default_camera_model();
  camera.camera_in_table.position.z() = height;
  return camera;
}

struct Trial {
  std::map<std::string, Pose> poses;                // truth at the rendered frame
  std::map<std::string, Eigen::Vector3d> velocity;  // m/s
};

// Appends frames 3i, 3i+1, 3i+2 of trial i: the middle one is rendered, its neighbours give the
// motion blur its velocity.
inline void append_trial(PoseStream& stream, const Trial& trial, int index) {
  for (int k = 0; k < 3; ++k) {
    const int frame = 3 * index + k;
    for (const auto& [name, pose] : trial.poses) {
      PoseSample sample;
      sample.frame = frame;
      sample.time_s = frame / kFps;
      sample.element = name;
      sample.pose = pose;
      sample.pose.position += trial.velocity.at(name) * ((k - 1) / kFps);
      stream.samples.push_back(sample);
    }
  }
}

// A random arrangement: each element somewhere the camera sees it whole, at least `spacing`
// apart on the table, marker depth within [min_depth, max_depth]; objects flat on the table
// turned about z; the hand 5-30 cm up, tilted up to 15 degrees; speeds up to `max_speed`.
inline Trial random_trial(std::mt19937_64& random, const SceneDescription& scene,
                          const video_synthesis::CameraModel& camera, double min_depth, double max_depth,
                          double max_speed, double spacing = 0.17) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const video_synthesis::detail::Projector projector(camera);
  const double height = camera.camera_in_table.position.z();
  const auto in_view = [&](const Eigen::Vector3d& point, double margin_px) {
    const auto pixels = projector.project({point});
    if (!pixels) return false;
    const cv::Point2f p = pixels->front();
    return p.x > margin_px && p.y > margin_px && p.x < static_cast<float>(camera.image_size.width) - margin_px &&
           p.y < static_cast<float>(camera.image_size.height) - margin_px;
  };
  Trial trial;
  std::vector<Eigen::Vector2d> placed;
  const auto place = [&](const std::string& name, double top, bool hand) {
    for (int attempt = 0; attempt < 400; ++attempt) {
      // Where the camera sees: half-extents of the view at the marker's depth, a little inside.
      const double depth = height - top;
      const double half_x = 0.92 * depth * (camera.image_size.width / 2.0) / camera.camera_matrix(0, 0);
      const double half_y = 0.92 * depth * (camera.image_size.height / 2.0) / camera.camera_matrix(1, 1);
      const Eigen::Vector2d xy((2.0 * unit(random) - 1.0) * half_x, (2.0 * unit(random) - 1.0) * half_y);
      bool apart = true;
      for (const auto& other : placed) apart = apart && (other - xy).norm() >= spacing;
      if (!apart || !in_view(Eigen::Vector3d(xy.x(), xy.y(), top), 60.0F)) continue;
      const double yaw = (2.0 * unit(random) - 1.0) * std::numbers::pi;
      const double tilt = hand ? 15.0 * std::numbers::pi / 180.0 : 0.0;
      const Eigen::Vector3d origin(xy.x(), xy.y(), hand ? top : 0.5 * top);  // an object's box centre
      trial.poses[name] = pose_of(origin, yaw, (2.0 * unit(random) - 1.0) * tilt, (2.0 * unit(random) - 1.0) * tilt);
      const double speed = max_speed * unit(random);
      const double heading = 2.0 * std::numbers::pi * unit(random);
      trial.velocity[name] = Eigen::Vector3d(speed * std::cos(heading), speed * std::sin(heading), 0.0);
      placed.push_back(xy);
      return;
    }
  };
  const auto depth_to_top = [&](double depth) { return height - depth; };
  for (const auto& object : scene.objects) {
    const double top = perception::box_size(object)[2];
    if (height - top < min_depth || height - top > max_depth) continue;  // out of the range under test
    place(object.name, top, false);
  }
  for (const auto& hand : scene.hands) {
    const double low = std::max(0.05, depth_to_top(max_depth));
    const double high = std::min(0.30, depth_to_top(min_depth));
    if (low < high) place(hand, low + (high - low) * unit(random), true);
  }
  return trial;
}

struct MarkerTruth {
  int id{0};
  std::string element;
  Pose table_from_marker;
  double side{0.0};
  double depth_m{0.0};
  bool fully_visible{false};
};

// Every marker of the map on an element of the trial, with whether it is fully visible.
inline std::vector<MarkerTruth> marker_truths(const Trial& trial, const SceneDescription& scene, const MarkerMap& map,
                                              const video_synthesis::CameraModel& camera, bool draw_forearm = true) {
  namespace vs = video_synthesis::detail;
  const vs::Projector projector(camera);
  const Eigen::Isometry3d camera_from_table = camera.camera_in_table.to_isometry().inverse();
  // Painter's order as the renderer paints: objects by the height of their top face, then hands.
  struct Painted {
    std::string name;
    double order{0.0};
    std::vector<vs::Face> parts;
  };
  std::vector<Painted> painted;
  for (const auto& object : scene.objects) {
    if (!trial.poses.contains(object.name)) continue;
    const auto size = perception::box_size(object);
    painted.push_back({object.name, size[2], vs::box_faces(size, cv::Scalar::all(0))});
  }
  for (const auto& hand : scene.hands) {
    if (trial.poses.contains(hand)) painted.push_back({hand, 1e9, vs::hand_parts(draw_forearm)});
  }
  const auto polygon_of = [&](const Pose& pose,
                              const std::vector<Eigen::Vector3d>& points) -> std::vector<cv::Point2f> {
    std::vector<Eigen::Vector3d> table;
    for (const auto& p : points) table.push_back(pose.to_isometry() * p);
    const auto pixels = projector.project(table);
    if (!pixels) return {};
    std::vector<cv::Point2f> hull;
    cv::convexHull(*pixels, hull);
    return hull;
  };
  std::vector<MarkerTruth> truths;
  for (const auto& marker : map.markers) {
    const auto pose = trial.poses.find(marker.element);
    if (pose == trial.poses.end()) continue;
    MarkerTruth truth;
    truth.id = marker.id;
    truth.element = marker.element;
    truth.side = marker.side;
    truth.table_from_marker = pose->second * marker.element_from_marker;
    truth.depth_m = (camera_from_table * truth.table_from_marker.position).z();
    // The printed square: black square plus one white cell each side (6 cells of a 4x4 marker -> 8).
    const double h = marker.side / 2.0 * 8.0 / 6.0 + 0.002;
    const std::vector<Eigen::Vector3d> printed{{-h, h, 0.0}, {h, h, 0.0}, {h, -h, 0.0}, {-h, -h, 0.0}};
    const auto quad = polygon_of(truth.table_from_marker, printed);
    bool visible = quad.size() == 4;
    for (const auto& p : quad) {
      visible = visible && p.x > 2.0F && p.y > 2.0F && p.x < static_cast<float>(camera.image_size.width) - 3.0F &&
                p.y < static_cast<float>(camera.image_size.height) - 3.0F;
    }
    double own_order = 0.0;
    for (const auto& element : painted) {
      if (element.name == marker.element) own_order = element.order;
    }
    for (const auto& element : painted) {
      if (!visible) break;
      if (element.name == marker.element || element.order < own_order) continue;
      for (const auto& part : element.parts) {
        const auto outline = polygon_of(trial.poses.at(element.name), part.points);
        if (outline.size() < 3) continue;
        std::vector<cv::Point2f> overlap;
        if (cv::intersectConvexConvex(quad, outline, overlap, true) > 0.0F) {
          visible = false;
          break;
        }
      }
    }
    truth.fully_visible = visible;
    truths.push_back(truth);
  }
  return truths;
}

// The marker's four corners projected into the image (cv::aruco's order).
inline std::array<cv::Point2f, 4> projected_corners(const MarkerTruth& truth,
                                                    const video_synthesis::CameraModel& camera) {
  const double h = truth.side / 2.0;
  std::vector<cv::Point3d> corners;
  const Eigen::Isometry3d camera_from_marker =
      camera.camera_in_table.to_isometry().inverse() * truth.table_from_marker.to_isometry();
  for (const auto& c :
       {Eigen::Vector3d(-h, h, 0), Eigen::Vector3d(h, h, 0), Eigen::Vector3d(h, -h, 0), Eigen::Vector3d(-h, -h, 0)}) {
    const Eigen::Vector3d p = camera_from_marker * c;
    corners.emplace_back(p.x(), p.y(), p.z());
  }
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(corners, cv::Vec3d::all(0.0), cv::Vec3d::all(0.0), camera.camera_matrix, camera.distortion, pixels);
  return {cv::Point2f(pixels[0]), cv::Point2f(pixels[1]), cv::Point2f(pixels[2]), cv::Point2f(pixels[3])};
}

}  // namespace showme::perception::testing

namespace showme::perception::testing {

// A short demonstration for the video tests: a hand sweeping along the front of the table (it
// leaves the view, no row, for frames [leave, back)), a cup at rest, a book with two markers
// sliding away from it, a plate at rest; nothing ever covers another element's marker.
struct ScriptedClip {
  SceneDescription scene;
  PoseStream poses;
  int frames{0};
  int leave{0};
  int back{0};
};

inline ScriptedClip scripted_clip(int frames = 30, int leave = 12, int back = 18) {
  ScriptedClip clip;
  clip.frames = frames;
  clip.leave = leave;
  clip.back = back;
  clip.scene.hands = {"hand"};
  clip.scene.objects = {{"cup", std::array<double, 3>{0.08, 0.08, 0.10}},
                        {"book", std::array<double, 3>{0.20, 0.10, 0.04}},
                        {"plate", std::array<double, 3>{0.10, 0.10, 0.02}}};
  for (int frame = 0; frame < frames; ++frame) {
    const double t = static_cast<double>(frame) / std::max(1, frames - 1);
    const auto add = [&](const std::string& element, const Pose& pose) {
      PoseSample sample;
      sample.frame = frame;
      sample.time_s = frame / kFps;
      sample.element = element;
      sample.pose = pose;
      clip.poses.samples.push_back(sample);
    };
    if (frame < leave || frame >= back) add("hand", pose_of({-0.30 + 0.60 * t, -0.25, 0.12}, 0.2));
    add("cup", pose_of({-0.35, 0.12, 0.05}, -0.3));  // box centres: z = h / 2
    add("book", pose_of({0.0 + 0.10 * t, 0.20, 0.02}, 0.1));
    add("plate", pose_of({0.35, 0.05, 0.01}, 0.7));
  }
  return clip;
}

}  // namespace showme::perception::testing
