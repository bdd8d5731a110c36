// The scene frame by frame as a script moves it: hands that travel along bowed paths with
// minimum-jerk timing, objects that follow their hand rigidly while gripped and rest otherwise.
// Every synthetic demonstration in the project is written on it: the dataset's task scripts, the
// benches' load and the analysis tests' scripted scenes.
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

// The fraction of a minimum-jerk move done at t in [0, 1] of its duration (clamped outside).
[[nodiscard]] double minimum_jerk(double t);

struct ScriptedHand {
  std::string name;
  Eigen::Vector3d start{Eigen::Vector3d::Zero()};
  double yaw{0.0};  // about the table's normal, radians
  Tremor tremor{};
  // A hand turns a little into a sideways motion; zero keeps its yaw fixed, so that gripped objects
  // are only translated.
  double yaw_per_lateral_speed{kDefaultYawPerLateralSpeed};

  static constexpr double kDefaultYawPerLateralSpeed = 0.3;  // radians per m/s along the table's x
};

// The moves (hold, travel, grip, let go) are made by the acting hand, the first one unless
// act_with() names another, while the other hands keep still; step_hands() moves several hands in
// the same frame, for scripts that run the hands side by side.
class MotionScript {
 public:
  MotionScript(double fps, ScriptedHand hand);
  MotionScript(double fps, std::string hand, const Eigen::Vector3d& hand_start, double hand_yaw, const Tremor& tremor);

  // Hands and objects join before the first frame is stepped.
  void add_hand(ScriptedHand hand);
  void add_object(const std::string& name, const Pose& pose);
  void act_with(const std::string& hand);

  [[nodiscard]] std::uint64_t frame() const { return static_cast<std::uint64_t>(hands_.front().track.size() - 1); }
  [[nodiscard]] double fps() const { return fps_; }
  [[nodiscard]] const std::string& hand() const { return acting().spec.name; }
  [[nodiscard]] const Eigen::Vector3d& hand_position() const { return acting().nominal; }  // without tremor
  [[nodiscard]] const Eigen::Vector3d& hand_position(const std::string& hand) const;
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
  // One frame in which each named hand goes to its nominal position (before tremor); hands not
  // named keep still.
  void step_hands(const std::map<std::string, Eigen::Vector3d>& nominal);

  // Every element in every frame: the hands first, then the objects, each in the order they joined.
  [[nodiscard]] PoseStream pose_stream() const;

 private:
  struct Hand {
    ScriptedHand spec;
    Eigen::Vector3d nominal;
    std::vector<Pose> track;
  };
  struct Grip {
    std::size_t hand;
    Pose in_hand;  // the object's pose in the hand's frame
  };

  [[nodiscard]] const Hand& acting() const { return hands_[acting_]; }
  [[nodiscard]] std::size_t hand_index(const std::string& hand) const;
  void step(const Eigen::Vector3d& nominal_hand);
  void step_all(const std::vector<Eigen::Vector3d>& nominal);
  void run_leg(const HandPath& path, double u0, double v0, double u1, double v1, double seconds);
  [[nodiscard]] double leg_duration(const HandPath& path, double u0, double v0, double u1, double v1,
                                    double peak) const;

  double fps_;
  std::vector<Hand> hands_;
  std::size_t acting_{0};
  std::vector<std::string> object_order_;
  std::map<std::string, std::vector<Pose>> object_tracks_;
  std::map<std::string, Grip> grips_;  // while gripped
};

}  // namespace showme::dataset
