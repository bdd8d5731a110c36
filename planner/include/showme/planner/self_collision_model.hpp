// The link pairs of a robot that self-collision checks leave out, found once per robot model by
// sampling its states, as MoveIt's setup assistant does. Whoever holds a robot model for many
// collision worlds holds its SelfCollisionModel beside it (PlanningContext does, for the planner
// service, `showme run` and the benches) and gives it to each CollisionWorld.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "showme/planner/allowed_collisions.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme::planner {

// Why a pair of links is never checked, as MoveIt's setup assistant names it.
// (Its "default state" rule is left out: the Panda's all-zero state folds the hand onto link 5,
// a pair that must stay checked.)
enum class ExclusionReason {
  kAlways,  // in collision in at least `always_fraction` of the sampled states (adjacent links)
  kNever    // in collision in none of the sampled states
};

struct SelfCollisionExclusion {
  std::string first;
  std::string second;
  ExclusionReason reason{ExclusionReason::kNever};
};

struct SelfCollisionSampling {
  std::size_t samples{10000};
  std::uint64_t seed{20240611};
  double always_fraction{0.95};
  // The fingers are sampled in [0, max]; unset: the hand's full opening (RobotModel::hand()).
  std::optional<double> max_gripper_width;
};

// The link pairs to leave out of self-collision checks, found as MoveIt's setup assistant does:
// random states within the joint limits (and random finger openings), pairs always in collision
// or never in collision disabled. Deterministic for a given seed. Throws InvalidInputError for an
// always_fraction outside (0, 1] or a negative max_gripper_width.
[[nodiscard]] std::vector<SelfCollisionExclusion> sample_self_collision_exclusions(
    const RobotModel& model, const SelfCollisionSampling& sampling = {});

// A robot model's self-collision exclusions, sampled once (sample_self_collision_exclusions) and
// then only read: its const members are safe to call from several threads at once, and a copy
// is as good as the original. A CollisionWorld copies the pairs it needs, so the model need not
// outlive the worlds built from it.
class SelfCollisionModel {
 public:
  // Samples the model's exclusions; throws what sample_self_collision_exclusions throws.
  explicit SelfCollisionModel(const RobotModel& model, const SelfCollisionSampling& sampling = {});

  [[nodiscard]] const std::vector<SelfCollisionExclusion>& exclusions() const { return exclusions_; }
  // The exclusions as name pairs, for CollisionWorldOptions or an AllowedCollisions.
  [[nodiscard]] const std::vector<NamePair>& pairs() const { return pairs_; }
  // Whether it was sampled for this robot: the same links, shapes, joint limits and kinematics
  // (another load of the same URDF fits; another arm does not).
  [[nodiscard]] bool fits(const RobotModel& model) const;

 private:
  std::string fingerprint_;
  std::vector<SelfCollisionExclusion> exclusions_;
  std::vector<NamePair> pairs_;
};

}  // namespace showme::planner
