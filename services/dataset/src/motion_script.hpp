// The scene frame by frame as a script moves it: one hand that travels along bowed paths with
// minimum-jerk timing, objects that follow the hand rigidly while gripped and rest otherwise.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "showme/core/pose.hpp"
#include "showme/core/pose_stream.hpp"

namespace showme::dataset {

// The straight line from start to end, bowed sideways and raised, both by a half sine over the way.
struct HandPath {
  Eigen::Vector3d start{Eigen::Vector3d::Zero()};
  Eigen::Vector3d end{Eigen::Vector3d::Zero()};
  double bow_m{0.0};   // to the left of the direction of travel at the middle (negative: to the right)
  double lift_m{0.0};  // above the straight line at the middle

  [[nodiscard]] Eigen::Vector3d at(double u) const;
  [[nodiscard]] Eigen::Vector3d derivative(double u) const;  // d at(u) / du
  [[nodiscard]] double length() const;
  // The same shape started elsewhere: a held object's path is the hand's, shifted by the grip.
  [[nodiscard]] HandPath shifted(const Eigen::Vector3d& offset) const;
};

// A point of the path (parameter u) the hand passes at `speed_mps`; at speed 0 it stops there
// for `pause_s` (a hesitation).
struct ViaPoint {
  double u{0.5};
  double speed_mps{0.0};
  double pause_s{0.0};
};

struct Tremor {
  double amplitude_m{0.0};
  double frequency_hz{9.0};
  Eigen::Vector3d phases{Eigen::Vector3d::Zero()};
};

class MotionScript {
 public:
  MotionScript(double fps, std::string hand, const Eigen::Vector3d& hand_start, double hand_yaw, const Tremor& tremor);

  // Objects join before the first frame is stepped.
  void add_object(const std::string& name, const Pose& pose);

  [[nodiscard]] std::uint64_t frame() const { return static_cast<std::uint64_t>(hand_track_.size() - 1); }
  [[nodiscard]] double fps() const { return fps_; }
  [[nodiscard]] const std::string& hand() const { return hand_; }
  [[nodiscard]] const Eigen::Vector3d& hand_position() const { return nominal_hand_; }  // without tremor
  [[nodiscard]] const Pose& pose_of(const std::string& element) const;
  [[nodiscard]] const std::vector<Pose>& track(const std::string& element) const;
  [[nodiscard]] bool is_gripped(const std::string& object) const { return grips_.contains(object); }

  void hold(double seconds);
  // Minimum-jerk timing between the via points, each leg as fast as `peak_speed_mps` allows.
  void travel(const HandPath& path, double peak_speed_mps, std::vector<ViaPoint> via = {});
  // One minimum-jerk leg of the given duration (strokes, dabs, clinks).
  void travel_timed(const HandPath& path, double seconds);
  void grip(const std::string& object);
  void let_go(const std::string& object);

  // Every element in every frame: the hand first, then the objects in the order they were added.
  [[nodiscard]] PoseStream pose_stream() const;

 private:
  void step(const Eigen::Vector3d& nominal_hand);
  void run_leg(const HandPath& path, double u0, double v0, double u1, double v1, double seconds);
  [[nodiscard]] double leg_duration(const HandPath& path, double u0, double v0, double u1, double v1,
                                    double peak) const;

  double fps_;
  std::string hand_;
  double hand_yaw_;
  Tremor tremor_;
  Eigen::Vector3d nominal_hand_;
  std::vector<Pose> hand_track_;
  std::vector<std::string> object_order_;
  std::map<std::string, std::vector<Pose>> object_tracks_;
  std::map<std::string, Pose> grips_;  // object pose in the hand frame, while gripped
};

}  // namespace showme::dataset
