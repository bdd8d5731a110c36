// Demonstrations scripted move by move for the analysis tests, on the dataset's motion script:
// one hand and objects placed on the table, then the hand moving, alone or with the objects it
// carries, with a minimum-jerk profile, waving back and forth or keeping still, frame by frame at
// 30 Hz. The pose stream a camera would give of such a scene, without noise, tremor or lean.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/dataset/motion_script.hpp"

namespace showme::testing {

class ScriptedDemonstration {
 public:
  static constexpr double kFps = 30.0;

  // The first element placed is the hand; the others are objects, placed before anything moves.
  ScriptedDemonstration& place(const std::string& element, double x, double y, double z = 0.0) {
    if (!script_) {
      script_.emplace(kFps, dataset::ScriptedHand{element, Eigen::Vector3d(x, y, z), 0.0, {}, 0.0});
      return *this;
    }
    Pose pose;
    pose.position = Eigen::Vector3d(x, y, z);
    script_->add_object(element, pose);
    return *this;
  }

  // Everyone keeps still.
  ScriptedDemonstration& wait(int frames) {
    script().hold(frames / kFps);
    return *this;
  }

  // The hand, with the objects of the group it carries, moves by (dx, dy) over `frames`,
  // starting and ending at rest (minimum jerk).
  ScriptedDemonstration& move(const std::vector<std::string>& group, double dx, double dy, int frames) {
    dataset::MotionScript& motion = script();
    if (std::find(group.begin(), group.end(), motion.hand()) == group.end()) {
      throw std::logic_error("a scripted group moves only with the hand '" + motion.hand() + "'");
    }
    for (const auto& member : group) {
      if (member != motion.hand()) motion.grip(member);
    }
    const Eigen::Vector3d from = motion.hand_position();
    motion.travel_timed(dataset::HandPath{from, from + Eigen::Vector3d(dx, dy, 0.0)}, frames / kFps);
    for (const auto& member : group) {
      if (member != motion.hand()) motion.let_go(member);
    }
    return *this;
  }

  // The group moves so that `element` ends at (x, y).
  ScriptedDemonstration& move_to(const std::vector<std::string>& group, const std::string& element, double x, double y,
                                 int frames) {
    const Eigen::Vector3d at = script().pose_of(element).position;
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

  [[nodiscard]] int frames() const { return static_cast<int>(script_ ? script_->frame() + 1 : 0); }

  [[nodiscard]] PoseStream pose_stream() const { return script_ ? script_->pose_stream() : PoseStream{}; }

 private:
  dataset::MotionScript& script() {
    if (!script_) throw std::logic_error("place the hand before scripting its moves");
    return *script_;
  }

  std::optional<dataset::MotionScript> script_;
};

inline SceneDescription scene_of(const std::vector<std::string>& hands, const std::vector<std::string>& objects) {
  SceneDescription scene;
  scene.hands = hands;
  for (const auto& object : objects) scene.objects.push_back({object, std::nullopt});
  return scene;
}

}  // namespace showme::testing
