// Demonstrations scripted move by move for the analysis tests: elements placed on the table, then
// groups of them moved together with a minimum-jerk profile, waved back and forth, or left still,
// frame by frame at 30 Hz — the pose stream a camera would give of such a scene, without noise.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"

namespace showme::testing {

class ScriptedDemonstration {
 public:
  ScriptedDemonstration& place(const std::string& element, double x, double y, double z = 0.0) {
    paths_[element] = std::vector<Eigen::Vector3d>(static_cast<std::size_t>(frames_) + 1, Eigen::Vector3d(x, y, z));
    return *this;
  }

  // Everyone keeps still.
  ScriptedDemonstration& wait(int frames) {
    for (int i = 0; i < frames; ++i) step({}, Eigen::Vector3d::Zero());
    return *this;
  }

  // The group moves by (dx, dy) over `frames`, starting and ending at rest (minimum jerk).
  ScriptedDemonstration& move(const std::vector<std::string>& group, double dx, double dy, int frames) {
    const Eigen::Vector3d delta(dx, dy, 0.0);
    double done = 0.0;
    for (int i = 1; i <= frames; ++i) {
      const double t = static_cast<double>(i) / frames;
      const double s = t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
      step(group, delta * (s - done));
      done = s;
    }
    return *this;
  }

  // The group moves so that `element` ends at (x, y).
  ScriptedDemonstration& move_to(const std::vector<std::string>& group, const std::string& element, double x, double y,
                                 int frames) {
    const Eigen::Vector3d& at = paths_.at(element).back();
    return move(group, x - at.x(), y - at.y(), frames);
  }

  // Back-and-forth strokes of the group along (dx, dy), returning to where it started.
  ScriptedDemonstration& strokes(const std::vector<std::string>& group, double dx, double dy, int count,
                                 int frames_each) {
    for (int i = 0; i < count; ++i) {
      move(group, dx, dy, frames_each);
      move(group, -dx, -dy, frames_each);
    }
    return *this;
  }

  [[nodiscard]] int frames() const { return frames_ + 1; }

  [[nodiscard]] PoseStream pose_stream() const {
    PoseStream stream;
    for (int frame = 0; frame <= frames_; ++frame) {
      for (const auto& [name, path] : paths_) {
        PoseSample sample;
        sample.frame = frame;
        sample.time_s = frame / 30.0;
        sample.element = name;
        sample.pose.position = path[static_cast<std::size_t>(frame)];
        stream.samples.push_back(sample);
      }
    }
    return stream;
  }

 private:
  void step(const std::vector<std::string>& group, const Eigen::Vector3d& delta) {
    ++frames_;
    for (auto& [name, path] : paths_) {
      Eigen::Vector3d next = path.back();
      for (const auto& member : group) {
        if (member == name) next += delta;
      }
      path.push_back(next);
    }
  }

  int frames_{0};
  std::map<std::string, std::vector<Eigen::Vector3d>> paths_;
};

inline SceneDescription scene_of(const std::vector<std::string>& hands, const std::vector<std::string>& objects) {
  SceneDescription scene;
  scene.hands = hands;
  for (const auto& object : objects) scene.objects.push_back({object, std::nullopt});
  return scene;
}

}  // namespace showme::testing
