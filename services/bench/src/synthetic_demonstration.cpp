#include "showme/bench/synthetic_demonstration.hpp"

#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <utility>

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
constexpr double kObjectNoise = 0.001;  // m, detector noise (one sigma, per axis)
constexpr double kHandNoise = 0.003;
constexpr double kShortGapRate = 0.003;  // per element and frame: a 1-6 frame dropout starts
constexpr int kShortGapMax = 6;          // at most max_gap, so gap filling closes it
constexpr double kLongGapRate = 0.0002;  // occlusions long enough to make the element absent
constexpr int kLongGapMin = 15;
constexpr int kLongGapMax = 40;

struct Motion {
  Eigen::Vector3d from{Eigen::Vector3d::Zero()};
  Eigen::Vector3d to{Eigen::Vector3d::Zero()};
  int start = 0;
  int duration = 1;
  double lift = 0.0;

  [[nodiscard]] Eigen::Vector3d at(int frame) const {
    const double t = std::clamp(static_cast<double>(frame - start) / duration, 0.0, 1.0);
    // Minimum-jerk profile: how people move a hand between two points.
    const double s = t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
    Eigen::Vector3d position = from + (to - from) * s;
    position.z() += lift * std::sin(std::numbers::pi * t);
    return position;
  }
};

enum class HandPhase : std::uint8_t { kIdle, kReach, kGrasp, kCarry, kRelease };

struct HandState {
  HandPhase phase = HandPhase::kIdle;
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};
  Eigen::Vector3d drift{Eigen::Vector3d::Zero()};
  Motion motion;
  int phase_end = 0;
  std::optional<std::size_t> object;
  Eigen::Vector3d grip_offset{Eigen::Vector3d::Zero()};  // object minus hand while held
};

class DemonstrationGenerator {
 public:
  DemonstrationGenerator(int hands, int objects, std::uint64_t seed)
      : random_(seed),
        hands_(static_cast<std::size_t>(hands)),
        objects_(static_cast<std::size_t>(objects), Eigen::Vector3d::Zero()),
        claimed_(objects_.size(), false) {
    for (std::size_t o = 0; o < objects_.size(); ++o) {
      objects_[o] = free_place(o);
    }
    for (std::size_t h = 0; h < hands_.size(); ++h) {
      hands_[h].position = {kTableSize * static_cast<double>(h + 1) / static_cast<double>(hands_.size() + 1), 0.05,
                            0.15};
      hands_[h].phase_end = uniform_int(0, 30);
    }
  }

  [[nodiscard]] SyntheticDemonstration generate(int frames, const it::InformationParameters& parameters) {
    std::vector<it::Track> hand_detections(hands_.size(), it::Track(static_cast<std::size_t>(frames)));
    std::vector<it::Track> object_detections(objects_.size(), it::Track(static_cast<std::size_t>(frames)));
    std::vector<int> hand_gap(hands_.size(), 0);
    std::vector<int> object_gap(objects_.size(), 0);
    SyntheticDemonstration demonstration;
    for (int frame = 0; frame < frames; ++frame) {
      step(frame);
      const auto index = static_cast<std::size_t>(frame);
      for (std::size_t h = 0; h < hands_.size(); ++h) {
        if (detected(hand_gap[h])) {
          hand_detections[h][index] = detection(hands_[h].position, kHandNoise);
        }
      }
      for (std::size_t o = 0; o < objects_.size(); ++o) {
        if (detected(object_gap[o])) {
          object_detections[o][index] = detection(objects_[o], kObjectNoise);
        }
      }
    }
    const auto fill = [&demonstration, &parameters](std::vector<it::Track>& detections, const char* prefix) {
      std::vector<it::NamedTrack> tracks;
      for (std::size_t i = 0; i < detections.size(); ++i) {
        for (const auto& pose : detections[i]) {
          demonstration.detections_missing += pose ? 0 : 1;
        }
        it::NamedTrack track{fmt::format("{}{}", prefix, i + 1), it::fill_gaps(detections[i], parameters.max_gap)};
        for (const auto& pose : track.track) {
          demonstration.frames_absent += pose ? 0 : 1;
        }
        tracks.push_back(std::move(track));
      }
      return tracks;
    };
    demonstration.hands = fill(hand_detections, "hand");
    demonstration.objects = fill(object_detections, "object");
    return demonstration;
  }

 private:
  void step(int frame) {
    for (HandState& hand : hands_) {
      if (frame >= hand.phase_end) {
        advance_phase(hand, frame);
      }
      switch (hand.phase) {
        case HandPhase::kReach:
        case HandPhase::kCarry:
          hand.position = hand.motion.at(frame);
          break;
        case HandPhase::kIdle:
          wander(hand);
          break;
        case HandPhase::kGrasp:
        case HandPhase::kRelease:
          break;
      }
      if (hand.object && (hand.phase == HandPhase::kGrasp || hand.phase == HandPhase::kCarry)) {
        objects_[*hand.object] = hand.position + hand.grip_offset;
      }
    }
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
        start_motion(hand, frame, objects_[*object] + Eigen::Vector3d(0.0, 0.0, kHandAboveObject), 0.0);
        return;
      }
      case HandPhase::kReach:
        hand.phase = HandPhase::kGrasp;
        hand.grip_offset = objects_[*hand.object] - hand.position;
        hand.phase_end = frame + uniform_int(8, 15);
        return;
      case HandPhase::kGrasp: {
        hand.phase = HandPhase::kCarry;
        const Eigen::Vector3d target = free_place(*hand.object);
        start_motion(hand, frame, target - hand.grip_offset, kCarryLift);
        return;
      }
      case HandPhase::kCarry:
        hand.phase = HandPhase::kRelease;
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

  void start_motion(HandState& hand, int frame, const Eigen::Vector3d& to, double lift) {
    const double distance = (to - hand.position).norm();
    const int duration = std::max(15, static_cast<int>(std::lround(distance / kHandSpeed * kFrameRate)));
    hand.motion = Motion{hand.position, to, frame, duration, lift};
    hand.phase_end = frame + duration;
  }

  // A damped random walk, clamped to the table: a hand hovering while the person thinks.
  void wander(HandState& hand) {
    std::normal_distribution<double> push(0.0, 0.0015);
    for (Eigen::Index axis = 0; axis < 3; ++axis) {
      hand.drift[axis] = 0.9 * hand.drift[axis] + push(random_);
    }
    hand.position += hand.drift;
    hand.position.x() = std::clamp(hand.position.x(), 0.0, kTableSize);
    hand.position.y() = std::clamp(hand.position.y(), 0.0, kTableSize);
    hand.position.z() = std::clamp(hand.position.z(), kTableHeight + kHandAboveObject, 0.3);
  }

  [[nodiscard]] std::optional<std::size_t> pick_free_object() {
    std::vector<std::size_t> free;
    for (std::size_t o = 0; o < objects_.size(); ++o) {
      if (!claimed_[o]) {
        free.push_back(o);
      }
    }
    if (free.empty()) {
      return std::nullopt;
    }
    return free[static_cast<std::size_t>(uniform_int(0, static_cast<int>(free.size()) - 1))];
  }

  // A resting place away from the other objects (the mover itself excluded); gives up on
  // spacing after a while rather than loop forever on a crowded table.
  [[nodiscard]] Eigen::Vector3d free_place(std::size_t mover) {
    std::uniform_real_distribution<double> coordinate(0.05, kTableSize - 0.05);
    Eigen::Vector3d place;
    for (int attempt = 0; attempt < 100; ++attempt) {
      place = {coordinate(random_), coordinate(random_), kTableHeight};
      bool spaced = true;
      for (std::size_t o = 0; o < objects_.size() && spaced; ++o) {
        const bool placed = objects_[o].z() > 0.0;
        spaced = o == mover || !placed || (objects_[o] - place).head<2>().norm() >= kMinObjectSpacing;
      }
      if (spaced) {
        break;
      }
    }
    return place;
  }

  // Counts down a running dropout, or starts a new one; true when this frame is detected.
  [[nodiscard]] bool detected(int& gap_left) {
    if (gap_left > 0) {
      --gap_left;
      return false;
    }
    std::uniform_real_distribution<double> chance(0.0, 1.0);
    const double draw = chance(random_);
    if (draw < kLongGapRate) {
      gap_left = uniform_int(kLongGapMin, kLongGapMax) - 1;
      return false;
    }
    if (draw < kLongGapRate + kShortGapRate) {
      gap_left = uniform_int(1, kShortGapMax) - 1;
      return false;
    }
    return true;
  }

  [[nodiscard]] it::Pose detection(const Eigen::Vector3d& position, double noise) {
    std::normal_distribution<double> error(0.0, noise);
    it::Pose pose;
    pose.position = position + Eigen::Vector3d(error(random_), error(random_), error(random_));
    return pose;
  }

  [[nodiscard]] int uniform_int(int low, int high) { return std::uniform_int_distribution<int>(low, high)(random_); }

  std::mt19937_64 random_;
  std::vector<HandState> hands_;
  std::vector<Eigen::Vector3d> objects_;  // true positions; z == 0 until placed
  std::vector<bool> claimed_;
};

}  // namespace

SyntheticDemonstration synthetic_demonstration(int hands, int objects, std::uint64_t seed, int frames,
                                               const infotheory::InformationParameters& parameters) {
  DemonstrationGenerator generator(hands, objects, seed);
  return generator.generate(frames, parameters);
}

}  // namespace showme::bench
