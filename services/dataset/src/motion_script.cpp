#include "showme/dataset/motion_script.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "showme/core/error.hpp"

namespace showme::dataset {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMaximumYawLean = 0.25;

Eigen::Vector3d sideways(const Eigen::Vector3d& start, const Eigen::Vector3d& end) {
  const Eigen::Vector2d chord = (end - start).head<2>();
  if (chord.norm() < 1e-6) return Eigen::Vector3d::Zero();
  return Eigen::Vector3d(-chord.y(), chord.x(), 0.0) / chord.norm();
}

// Position of a quintic with zero end accelerations: u(0) = u0, u'(0) = v0, u(T) = u1, u'(T) = v1.
struct Quintic {
  double u0, v0, c3, c4, c5;
  Quintic(double start, double start_speed, double end, double end_speed, double duration)
      : u0(start), v0(start_speed) {
    const double h = end - start;
    const double t = duration;
    c3 = (20.0 * h - (8.0 * end_speed + 12.0 * start_speed) * t) / (2.0 * t * t * t);
    c4 = (-30.0 * h + (14.0 * end_speed + 16.0 * start_speed) * t) / (2.0 * t * t * t * t);
    c5 = (12.0 * h - 6.0 * (end_speed + start_speed) * t) / (2.0 * t * t * t * t * t);
  }
  [[nodiscard]] double at(double t) const { return u0 + v0 * t + t * t * t * (c3 + t * (c4 + t * c5)); }
  [[nodiscard]] double speed(double t) const { return v0 + t * t * (3.0 * c3 + t * (4.0 * c4 + t * 5.0 * c5)); }
};

}  // namespace

double minimum_jerk(double t) {
  const double s = std::clamp(t, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

Eigen::Vector3d HandPath::at(double u) const {
  const double bulge = std::sin(kPi * u);
  return start + (end - start) * u + sideways(start, end) * (bow_m * bulge) +
         Eigen::Vector3d::UnitZ() * (lift_m * bulge);
}

Eigen::Vector3d HandPath::derivative(double u) const {
  const double bulge = kPi * std::cos(kPi * u);
  return (end - start) + sideways(start, end) * (bow_m * bulge) + Eigen::Vector3d::UnitZ() * (lift_m * bulge);
}

double HandPath::length() const {
  constexpr int kSamples = 64;
  double total = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    total += (at((i + 1.0) / kSamples) - at(static_cast<double>(i) / kSamples)).norm();
  }
  return total;
}

HandPath HandPath::shifted(const Eigen::Vector3d& offset) const {
  return {start + offset, end + offset, bow_m, lift_m};
}

MotionScript::MotionScript(double fps, ScriptedHand hand) : fps_(fps) { add_hand(std::move(hand)); }

MotionScript::MotionScript(double fps, std::string hand, const Eigen::Vector3d& hand_start, double hand_yaw,
                           const Tremor& tremor)
    : MotionScript(fps, ScriptedHand{std::move(hand), hand_start, hand_yaw, tremor}) {}

void MotionScript::add_hand(ScriptedHand hand) {
  if (!hands_.empty() && hands_.front().track.size() != 1) {
    throw Error(fmt::format("hand '{}' added after the script started", hand.name));
  }
  if (object_tracks_.contains(hand.name) ||
      std::any_of(hands_.begin(), hands_.end(), [&](const Hand& other) { return other.spec.name == hand.name; })) {
    throw Error(fmt::format("element '{}' added twice", hand.name));
  }
  Pose pose;
  pose.position = hand.start;
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(hand.yaw, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d start = hand.start;
  hands_.push_back({std::move(hand), start, {pose}});
}

void MotionScript::add_object(const std::string& name, const Pose& pose) {
  if (hands_.front().track.size() != 1) throw Error(fmt::format("object '{}' added after the script started", name));
  if (object_tracks_.contains(name) ||
      std::any_of(hands_.begin(), hands_.end(), [&](const Hand& hand) { return hand.spec.name == name; })) {
    throw Error(fmt::format("element '{}' added twice", name));
  }
  object_order_.push_back(name);
  object_tracks_[name].push_back(pose);
}

std::size_t MotionScript::hand_index(const std::string& hand) const {
  for (std::size_t i = 0; i < hands_.size(); ++i) {
    if (hands_[i].spec.name == hand) return i;
  }
  throw Error(fmt::format("no hand '{}' in the script", hand));
}

void MotionScript::act_with(const std::string& hand) { acting_ = hand_index(hand); }

const Eigen::Vector3d& MotionScript::hand_position(const std::string& hand) const {
  return hands_[hand_index(hand)].nominal;
}

const std::vector<Pose>& MotionScript::track(const std::string& element) const {
  for (const auto& hand : hands_) {
    if (hand.spec.name == element) return hand.track;
  }
  const auto found = object_tracks_.find(element);
  if (found == object_tracks_.end()) throw Error(fmt::format("no element '{}' in the script", element));
  return found->second;
}

const Pose& MotionScript::pose_of(const std::string& element) const { return track(element).back(); }

void MotionScript::step(const Eigen::Vector3d& nominal_hand) {
  std::vector<Eigen::Vector3d> nominal;
  nominal.reserve(hands_.size());
  for (const auto& hand : hands_) nominal.push_back(hand.nominal);
  nominal[acting_] = nominal_hand;
  step_all(nominal);
}

void MotionScript::step_hands(const std::map<std::string, Eigen::Vector3d>& nominal_hands) {
  std::vector<Eigen::Vector3d> nominal;
  nominal.reserve(hands_.size());
  for (const auto& hand : hands_) nominal.push_back(hand.nominal);
  for (const auto& [name, position] : nominal_hands) nominal[hand_index(name)] = position;
  step_all(nominal);
}

void MotionScript::step_all(const std::vector<Eigen::Vector3d>& nominal) {
  for (std::size_t i = 0; i < hands_.size(); ++i) {
    Hand& hand = hands_[i];
    const Tremor& tremor_of = hand.spec.tremor;
    const Eigen::Vector3d velocity = (nominal[i] - hand.nominal) * fps_;
    hand.nominal = nominal[i];
    const double t = static_cast<double>(hand.track.size()) / fps_;
    const double w = 2.0 * kPi * tremor_of.frequency_hz * t;
    // Two incommensurate components per axis, so the tremor never repeats exactly.
    const Eigen::Vector3d tremor =
        tremor_of.amplitude_m *
        Eigen::Vector3d(0.7 * std::sin(w + tremor_of.phases.x()) + 0.3 * std::sin(1.37 * w + tremor_of.phases.y()),
                        0.7 * std::sin(w + tremor_of.phases.y()) + 0.3 * std::sin(1.61 * w + tremor_of.phases.z()),
                        0.4 * std::sin(w + tremor_of.phases.z()));
    const double lean = std::clamp(hand.spec.yaw_per_lateral_speed * velocity.x(), -kMaximumYawLean, kMaximumYawLean);
    Pose pose;
    pose.position = nominal[i] + tremor;
    pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(hand.spec.yaw + lean, Eigen::Vector3d::UnitZ()));
    hand.track.push_back(pose);
  }
  for (auto& [name, track] : object_tracks_) {
    const auto grip = grips_.find(name);
    if (grip == grips_.end()) {
      track.push_back(track.back());
    } else {
      Pose pose = hands_[grip->second.hand].track.back() * grip->second.in_hand;
      pose.orientation.normalize();
      track.push_back(pose);
    }
  }
}

void MotionScript::hold(double seconds) {
  const auto frames = static_cast<int>(std::lround(seconds * fps_));
  for (int i = 0; i < frames; ++i) step(acting().nominal);
}

double MotionScript::leg_duration(const HandPath& path, double u0, double v0, double u1, double v1, double peak) const {
  // Path speeds (m/s) at the ends become parameter speeds (1/s) through the path's local stretch.
  const double s0 = v0 / std::max(path.derivative(u0).norm(), 1e-9);
  const double s1 = v1 / std::max(path.derivative(u1).norm(), 1e-9);
  const double target = std::max(peak, 1.1 * std::max(v0, v1));
  // The shortest duration whose speed stays within the target and never turns backwards. The
  // speed bound is not monotone in the duration (a long leg into a fast via point first backs
  // up), so the durations are scanned upwards rather than bisected.
  const auto feasible = [&](double duration) {
    const Quintic leg(u0, s0, u1, s1, duration);
    constexpr int kSamples = 100;
    for (int i = 0; i <= kSamples; ++i) {
      const double t = duration * i / kSamples;
      const double speed = leg.speed(t) * path.derivative(leg.at(t)).norm();
      if (speed > target || speed < -0.01 * target) return false;
    }
    return true;
  };
  constexpr double kShortest = 0.05;
  constexpr double kLongest = 30.0;
  for (double duration = kShortest; duration < kLongest; duration *= 1.02) {
    if (feasible(duration)) return duration;
  }
  return kLongest;
}

void MotionScript::run_leg(const HandPath& path, double u0, double v0, double u1, double v1, double seconds) {
  const auto frames = std::max(1L, std::lround(seconds * fps_));
  const double duration = static_cast<double>(frames) / fps_;
  const double s0 = v0 / std::max(path.derivative(u0).norm(), 1e-9);
  const double s1 = v1 / std::max(path.derivative(u1).norm(), 1e-9);
  const Quintic leg(u0, s0, u1, s1, duration);
  double previous = u0;
  for (long i = 1; i <= frames; ++i) {
    // A hand never backs up along its way, whatever the polynomial would do near a fast via point.
    const double u = i == frames ? u1 : std::clamp(leg.at(static_cast<double>(i) / fps_), previous, u1);
    previous = u;
    step(path.at(u));
  }
}

void MotionScript::travel(const HandPath& requested, double peak_speed_mps, std::vector<ViaPoint> via) {
  HandPath path = requested;
  path.start = acting().nominal;
  std::sort(via.begin(), via.end(), [](const ViaPoint& a, const ViaPoint& b) { return a.u < b.u; });
  double u = 0.0;
  double speed = 0.0;
  via.push_back({1.0, 0.0, 0.0});
  for (const auto& point : via) {
    const double duration = leg_duration(path, u, speed, point.u, point.speed_mps, peak_speed_mps);
    run_leg(path, u, speed, point.u, point.speed_mps, duration);
    if (point.speed_mps == 0.0 && point.pause_s > 0.0) hold(point.pause_s);
    u = point.u;
    speed = point.speed_mps;
  }
}

void MotionScript::travel_timed(const HandPath& requested, double seconds) {
  HandPath path = requested;
  path.start = acting().nominal;
  run_leg(path, 0.0, 0.0, 1.0, 0.0, seconds);
}

void MotionScript::grip(const std::string& object) {
  grips_[object] = Grip{acting_, acting().track.back().inverse() * pose_of(object)};
}

void MotionScript::let_go(const std::string& object) { grips_.erase(object); }

PoseStream MotionScript::pose_stream() const {
  PoseStream stream;
  const std::size_t frames = hands_.front().track.size();
  stream.samples.reserve(frames * (hands_.size() + object_order_.size()));
  for (std::size_t frame = 0; frame < frames; ++frame) {
    const auto add = [&](const std::string& name, const Pose& pose) {
      PoseSample sample;
      sample.frame = static_cast<std::int64_t>(frame);
      sample.time_s = static_cast<double>(frame) / fps_;
      sample.element = name;
      sample.pose = pose;
      stream.samples.push_back(std::move(sample));
    };
    for (const auto& hand : hands_) add(hand.spec.name, hand.track[frame]);
    for (const auto& name : object_order_) add(name, object_tracks_.at(name)[frame]);
  }
  return stream;
}

}  // namespace showme::dataset
