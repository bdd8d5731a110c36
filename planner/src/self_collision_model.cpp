// The self-collision sampling: random states in the joint limits, every link pair counted, and
// the robot model's fingerprint that tells whether a SelfCollisionModel fits a model.
#include "showme/planner/self_collision_model.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>
#include <sstream>
#include <utility>

#include "showme/core/error.hpp"
#include "showme/planner/collision_world.hpp"

namespace showme::planner {
namespace {

// FNV-1a over a hull's vertex coordinates: printing them all would cost more than a world.
std::uint64_t hull_hash(const TriangleMesh& hull) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const auto& v : hull.vertices) {
    for (int i = 0; i < 3; ++i) {
      const double x = v[i];
      unsigned char bytes[sizeof x];
      std::memcpy(bytes, &x, sizeof x);
      for (const unsigned char b : bytes) hash = (hash ^ b) * 1099511628211ULL;
    }
  }
  return hash;
}

// The robot model as far as self-collisions depend on it: links, shapes, limits and the link poses
// at three states.
std::string fingerprint(const RobotModel& model) {
  std::ostringstream out;
  out.precision(17);
  for (const auto& link : model.links()) {
    out << link.name << '|';
    for (const auto& shape : link.shapes) {
      out << static_cast<int>(shape.kind) << ' ' << shape.size.transpose() << ' ' << shape.origin.matrix() << ';';
      if (shape.hull) out << hull_hash(*shape.hull) << ';';
    }
  }
  const auto dof = static_cast<Eigen::Index>(model.dof());
  Eigen::VectorXd lower(dof);
  Eigen::VectorXd upper(dof);
  for (Eigen::Index i = 0; i < dof; ++i) {
    lower[i] = model.limits()[static_cast<std::size_t>(i)].lower;
    upper[i] = model.limits()[static_cast<std::size_t>(i)].upper;
  }
  for (const Eigen::VectorXd& q : {lower, upper, Eigen::VectorXd(0.5 * (lower + upper))}) {
    for (const auto& pose : model.link_poses(q, 0.04)) out << pose.matrix() << ';';
  }
  return out.str();
}

std::vector<SelfCollisionExclusion> sample_exclusions(const RobotModel& model, const SelfCollisionSampling& sampling) {
  CollisionWorldOptions options;
  options.self_collision_exclusions = std::vector<NamePair>{};
  const CollisionWorld world(model, options);
  const auto& links = model.links();
  const auto dof = static_cast<Eigen::Index>(model.dof());

  struct Candidate {
    std::size_t a;
    std::size_t b;
    std::size_t collisions{0};
    std::size_t tested{0};
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < links.size(); ++i) {
    for (std::size_t j = i + 1; j < links.size(); ++j) {
      if (!links[i].shapes.empty() && !links[j].shapes.empty()) candidates.push_back({i, j});
    }
  }
  std::vector<SelfCollisionExclusion> result;
  const auto pair_collides = [&](const std::vector<CollidingPair>& collisions, const Candidate& c) {
    return std::any_of(collisions.begin(), collisions.end(), [&](const CollidingPair& p) {
      return (p.first == links[c.a].name && p.second == links[c.b].name) ||
             (p.first == links[c.b].name && p.second == links[c.a].name);
    });
  };

  Eigen::VectorXd q(dof);
  const double max_width = sampling.max_gripper_width.value_or(model.hand().max_opening());
  std::mt19937_64 random(sampling.seed);
  for (std::size_t n = 0; n < sampling.samples; ++n) {
    for (Eigen::Index i = 0; i < dof; ++i) {
      const auto& limit = model.limits()[static_cast<std::size_t>(i)];
      q[i] = std::uniform_real_distribution<double>(limit.lower, limit.upper)(random);
    }
    const double width = std::uniform_real_distribution<double>(0.0, max_width)(random);
    const auto collisions = world.all_collisions(q, width);
    for (auto& c : candidates) {
      ++c.tested;
      if (pair_collides(collisions, c)) ++c.collisions;
    }
  }
  for (const auto& c : candidates) {
    if (c.collisions == 0) {
      result.push_back({links[c.a].name, links[c.b].name, ExclusionReason::kNever});
    } else if (static_cast<double>(c.collisions) >= sampling.always_fraction * static_cast<double>(c.tested)) {
      result.push_back({links[c.a].name, links[c.b].name, ExclusionReason::kAlways});
    }
  }
  return result;
}

}  // namespace

std::vector<SelfCollisionExclusion> sample_self_collision_exclusions(const RobotModel& model,
                                                                     const SelfCollisionSampling& sampling) {
  if (!(sampling.always_fraction > 0.0 && sampling.always_fraction <= 1.0) ||
      (sampling.max_gripper_width && !(*sampling.max_gripper_width >= 0.0))) {
    throw InvalidInputError("self-collision sampling: always_fraction must be in (0, 1] and max_gripper_width >= 0");
  }
  return sample_exclusions(model, sampling);
}

SelfCollisionModel::SelfCollisionModel(const RobotModel& model, const SelfCollisionSampling& sampling)
    : fingerprint_(fingerprint(model)), exclusions_(sample_self_collision_exclusions(model, sampling)) {
  pairs_.reserve(exclusions_.size());
  for (const auto& exclusion : exclusions_) pairs_.emplace_back(exclusion.first, exclusion.second);
}

bool SelfCollisionModel::fits(const RobotModel& model) const { return fingerprint(model) == fingerprint_; }

}  // namespace showme::planner
