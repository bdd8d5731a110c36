#include "showme/bench/synthetic_demonstration.hpp"

#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <utility>

#include "showme/dataset/motion_script.hpp"
#include "showme/dataset/sensor_noise.hpp"
#include "showme/infotheory/gap_filler.hpp"

namespace showme::bench {
namespace {

namespace it = showme::infotheory;

constexpr double kFrameRate = 30.0;
constexpr double kTableSize = 1.0;     // m, x and y in [0, kTableSize]
constexpr double kTableHeight = 0.03;  // m, object centres at rest
constexpr double kHandAboveObject = 0.04;
constexpr double kCarryLift = 0.08;  // m, peak height gained while carrying
constexpr double kHandSpeed = 0.35;  // m/s, mean speed of a reach or carry
constexpr double kMinObjectSpacing = 0.08;
// The camera: detector noise (one sigma, per axis), short dropouts that gap filling closes, and
// occlusions long enough to make an element absent.
constexpr dataset::SensorNoise kCamera{0.002, 0.01, 0, 0.0002, 15, 40};

enum class HandPhase : std::uint8_t { kIdle, kReach, kGrasp, kCarry, kRelease };

struct Leg {
  dataset::HandPath path;
  int start = 0;
  int duration = 1;
};

struct HandState {
  std::string name;
  HandPhase phase = HandPhase::kIdle;
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};  // nominal
  Eigen::Vector3d drift{Eigen::Vector3d::Zero()};
  Leg leg;
  int phase_end = 0;
  std::optional<std::size_t> object;
  Eigen::Vector3d grip_offset{Eigen::Vector3d::Zero()};  // object minus hand while held
};

// Hands that pick free objects and carry them to free places, concurrently, on one motion
// script; the script moves the gripped objects with their hands.
class LoadScript {
 public:
  LoadScript(int hands, int objects, std::uint64_t seed)
      : random_(seed), hands_(static_cast<std::size_t>(hands)), claimed_(static_cast<std::size_t>(objects), false) {
    std::vector<Eigen::Vector3d> places;
    for (int o = 0; o < objects; ++o) places.push_back(free_place(places, places.size()));
    for (std::size_t h = 0; h < hands_.size(); ++h) {
      HandState& hand = hands_[h];
      hand.name = fmt::format("hand{}", h + 1);
      hand.position = {kTableSize * static_cast<double>(h + 1) / static_cast<double>(hands_.size() + 1), 0.05, 0.15};
      hand.phase_end = uniform_int(0, 30);
      const dataset::ScriptedHand scripted{hand.name, hand.position, 0.0, {}, 0.0};
      if (h == 0) {
        script_.emplace(kFrameRate, scripted);
      } else {
        script_->add_hand(scripted);
      }
    }
    for (std::size_t o = 0; o < places.size(); ++o) {
      Pose pose;
      pose.position = places[o];
      object_names_.push_back(fmt::format("object{}", o + 1));
      script_->add_object(object_names_.back(), pose);
    }
  }

  [[nodiscard]] PoseStream perform(int frames) {
    for (int frame = 1; frame < frames; ++frame) step(frame);
    return script_->pose_stream();
  }

  [[nodiscard]] std::vector<std::string> hand_names() const {
    std::vector<std::string> names;
    for (const auto& hand : hands_) names.push_back(hand.name);
    return names;
  }
  [[nodiscard]] const std::vector<std::string>& object_names() const { return object_names_; }

 private:
  void step(int frame) {
    std::map<std::string, Eigen::Vector3d> nominal;
    for (HandState& hand : hands_) {
      if (frame >= hand.phase_end) advance_phase(hand, frame);
      switch (hand.phase) {
        case HandPhase::kReach:
        case HandPhase::kCarry:
          hand.position =
              hand.leg.path.at(dataset::minimum_jerk(static_cast<double>(frame - hand.leg.start) / hand.leg.duration));
          break;
        case HandPhase::kIdle:
          wander(hand);
          break;
        case HandPhase::kGrasp:
        case HandPhase::kRelease:
          break;
      }
      nominal[hand.name] = hand.position;
    }
    script_->step_hands(nominal);
  }

  [[nodiscard]] Eigen::Vector3d object_position(std::size_t object) const {
    return script_->pose_of(object_names_[object]).position;
  }

  void advance_phase(HandState& hand, int frame) {
    switch (hand.phase) {
      case HandPhase::kIdle: {
        const auto object = pick_free_object();
        if (!object) {
          hand.phase_end = frame + uniform_int(15, 60);
          return;
        }
        claimed_[*object] = true;
        hand.object = object;
        hand.phase = HandPhase::kReach;
        start_leg(hand, frame, object_position(*object) + Eigen::Vector3d(0.0, 0.0, kHandAboveObject), 0.0);
        return;
      }
      case HandPhase::kReach:
        hand.phase = HandPhase::kGrasp;
        script_->act_with(hand.name);
        script_->grip(object_names_[*hand.object]);
        hand.grip_offset = object_position(*hand.object) - hand.position;
        hand.phase_end = frame + uniform_int(8, 15);
        return;
      case HandPhase::kGrasp: {
        hand.phase = HandPhase::kCarry;
        std::vector<Eigen::Vector3d> places;
        for (std::size_t o = 0; o < object_names_.size(); ++o) places.push_back(object_position(o));
        start_leg(hand, frame, free_place(places, *hand.object) - hand.grip_offset, kCarryLift);
        return;
      }
      case HandPhase::kCarry:
        hand.phase = HandPhase::kRelease;
        script_->act_with(hand.name);
        script_->let_go(object_names_[*hand.object]);
        hand.phase_end = frame + uniform_int(8, 15);
        return;
      case HandPhase::kRelease:
        claimed_[*hand.object] = false;
        hand.object.reset();
        hand.phase = HandPhase::kIdle;
        hand.drift.setZero();
        hand.phase_end = frame + uniform_int(15, 90);
        return;
    }
  }

  void start_leg(HandState& hand, int frame, const Eigen::Vector3d& to, double lift) {
    const double distance = (to - hand.position).norm();
    const int duration = std::max(15, static_cast<int>(std::lround(distance / kHandSpeed * kFrameRate)));
    hand.leg = Leg{dataset::HandPath{hand.position, to, 0.0, lift}, frame, duration};
    hand.phase_end = frame + duration;
  }

  // A damped random walk, clamped to the table: a hand hovering while the person thinks.
  void wander(HandState& hand) {
    std::normal_distribution<double> push(0.0, 0.0015);
    for (Eigen::Index axis = 0; axis < 3; ++axis) hand.drift[axis] = 0.9 * hand.drift[axis] + push(random_);
    hand.position += hand.drift;
    hand.position.x() = std::clamp(hand.position.x(), 0.0, kTableSize);
    hand.position.y() = std::clamp(hand.position.y(), 0.0, kTableSize);
    hand.position.z() = std::clamp(hand.position.z(), kTableHeight + kHandAboveObject, 0.3);
  }

  [[nodiscard]] std::optional<std::size_t> pick_free_object() {
    std::vector<std::size_t> free;
    for (std::size_t o = 0; o < claimed_.size(); ++o) {
      if (!claimed_[o]) free.push_back(o);
    }
    if (free.empty()) return std::nullopt;
    return free[static_cast<std::size_t>(uniform_int(0, static_cast<int>(free.size()) - 1))];
  }

  // A resting place away from the other objects (the mover itself excluded); gives up on
  // spacing after a while rather than loop forever on a crowded table.
  [[nodiscard]] Eigen::Vector3d free_place(const std::vector<Eigen::Vector3d>& others, std::size_t mover) {
    std::uniform_real_distribution<double> coordinate(0.05, kTableSize - 0.05);
    Eigen::Vector3d place;
    for (int attempt = 0; attempt < 100; ++attempt) {
      place = {coordinate(random_), coordinate(random_), kTableHeight};
      bool spaced = true;
      for (std::size_t o = 0; o < others.size() && spaced; ++o) {
        spaced = o == mover || (others[o] - place).head<2>().norm() >= kMinObjectSpacing;
      }
      if (spaced) break;
    }
    return place;
  }

  [[nodiscard]] int uniform_int(int low, int high) { return std::uniform_int_distribution<int>(low, high)(random_); }

  std::mt19937_64 random_;
  std::vector<HandState> hands_;
  std::vector<bool> claimed_;
  std::vector<std::string> object_names_;
  std::optional<dataset::MotionScript> script_;
};

}  // namespace

SyntheticDemonstration synthetic_demonstration(int hands, int objects, std::uint64_t seed, int frames,
                                               const infotheory::InformationParameters& parameters) {
  LoadScript script(hands, objects, seed);
  dataset::SensorNoise camera = kCamera;
  camera.seed = seed;
  const PoseStream seen = dataset::apply_sensor_noise(script.perform(frames), camera);
  std::map<std::string, it::Track> detections;
  for (const auto& sample : seen.samples) {
    auto& track = detections[sample.element];
    track.resize(static_cast<std::size_t>(frames));
    track[static_cast<std::size_t>(sample.frame)] = it::Pose{sample.pose.position, sample.pose.orientation};
  }
  SyntheticDemonstration demonstration;
  const auto fill = [&](const std::vector<std::string>& names) {
    std::vector<it::NamedTrack> tracks;
    for (const auto& name : names) {
      it::Track& track = detections[name];
      track.resize(static_cast<std::size_t>(frames));
      demonstration.detections_missing +=
          static_cast<std::size_t>(std::count(track.begin(), track.end(), std::nullopt));
      it::NamedTrack filled{name, it::fill_gaps(track, parameters.max_gap)};
      demonstration.frames_absent +=
          static_cast<std::size_t>(std::count(filled.track.begin(), filled.track.end(), std::nullopt));
      tracks.push_back(std::move(filled));
    }
    return tracks;
  };
  demonstration.hands = fill(script.hand_names());
  demonstration.objects = fill(script.object_names());
  return demonstration;
}

}  // namespace showme::bench
