// CollisionWorld's queries: the collision checks (broad phase on tight boxes, narrow phase with
// FCL) and the clearances, each on a scratch set from the pool so that threads can query at once.
#include <fcl/narrowphase/distance.h>
#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <utility>

#include "detail/collision_world_impl.hpp"
#include "detail/rigid_transform.hpp"
#include "showme/core/error.hpp"
#include "showme/planner/collision_world.hpp"

namespace showme::planner {
namespace {

using detail::kDistanceTolerance;
using detail::Kind;
using detail::kTreeThreshold;
using detail::SceneEntry;
using detail::Scratch;
using detail::signed_distance;
using detail::tight_box;
using detail::touching;

bool gather_callback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
  auto& scratch = *static_cast<Scratch*>(data);
  const fcl::CollisionObjectd* other = a == scratch.probe.get() ? b : a;
  scratch.candidates.push_back(static_cast<const SceneEntry*>(other->getUserData()));
  return false;
}

}  // namespace

void CollisionWorld::Impl::place(Scratch& scratch, const Eigen::VectorXd& q, double gripper_width) const {
  if (static_cast<std::size_t>(q.size()) != model.dof()) {
    throw InvalidInputError(
        fmt::format("collision query with {} joint positions for a {}-joint arm", q.size(), model.dof()));
  }
  model.link_poses(q, gripper_width, scratch.poses);
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    scratch.transforms[s] = detail::compose(scratch.poses[shapes[s].link], shapes[s].origin);
    scratch.boxes[s] = tight_box(scratch.transforms[s], shapes[s].kind, shapes[s].size);
    scratch.placed[s] = 0;
    scratch.bounds_placed[s] = 0;
  }
  if (attached) {
    const std::size_t a = shapes.size();
    const Eigen::Isometry3d tip = tip_link ? scratch.poses[*tip_link] : model.tip_pose(q);
    scratch.transforms[a] = detail::compose(tip, attached_origin);
    scratch.boxes[a] = tight_box(scratch.transforms[a], attached_kind, attached_size);
    scratch.placed[a] = 0;
  }
}

void CollisionWorld::Impl::gather_candidates(Scratch& scratch, double margin) const {
  scratch.candidates.clear();
  if (scene.size() <= kTreeThreshold) {
    for (const auto& entry : scene) scratch.candidates.push_back(entry.get());
    return;
  }
  Box all = scratch.boxes[0];
  for (std::size_t b = 1; b < body_count(); ++b) all.grow(scratch.boxes[b]);
  all.lo.array() -= margin;
  all.hi.array() += margin;
  scratch.probe->place(Eigen::Isometry3d::Identity(), all);
  manager.collide(scratch.probe.get(), &scratch, &gather_callback);
}

std::optional<CollidingPair> CollisionWorld::Impl::collide(Scratch& scratch, std::vector<CollidingPair>* all) const {
  std::optional<CollidingPair> first;
  const auto found = [&](CollidingPair pair) {
    if (all != nullptr) all->push_back(pair);
    if (!first) first = std::move(pair);
    return all == nullptr;
  };
  for (const auto& pair : self_pairs) {
    if (!scratch.boxes[pair.a].overlaps(scratch.boxes[pair.b])) continue;
    bool touches = true;
    if (both_bounded(pair)) {
      const double bound = capsule_distance(scratch, pair, 0.0);
      touches = bound <= 0.0 && (both_capsules(pair) || touching(fcl_body(scratch, pair.a), fcl_body(scratch, pair.b)));
    } else {
      touches = touching(fcl_body(scratch, pair.a), fcl_body(scratch, pair.b));
    }
    if (touches && found(shape_pair_names(pair))) return first;
  }
  if (attached) {
    const std::size_t a = shapes.size();
    for (const auto s : attached_vs_shapes) {
      if (!scratch.boxes[a].overlaps(scratch.boxes[s])) continue;
      if (touching(fcl_body(scratch, a), fcl_body(scratch, s)) && found({attached->name, link_names[shapes[s].link]}))
        return first;
    }
  }
  if (scene.empty()) return first;
  gather_candidates(scratch, 0.0);
  if (scratch.candidates.empty()) return first;
  for (const std::size_t b : scene_order) {
    if (b == shapes.size() && !attached) continue;
    const std::size_t owner = body_owner(b);
    for (const SceneEntry* entry : scratch.candidates) {
      if (entry->allowed_with[owner] != 0 || !scratch.boxes[b].overlaps(entry->box)) continue;
      if (entry->kind == Kind::kBox && b < shapes.size()) {
        if (!shapes[b].bounds.empty() && bound_box_apart(scratch, b, *entry)) continue;
        if (shapes[b].planes) {
          const double gap =
              detail::convex_box_gap(*shapes[b].planes, scratch.transforms[b], entry->pose, entry->size, 0.0);
          if (gap > 0.0) continue;
          if (gap < 0.0) {
            if (found({body_name(b), entry->object.name})) return first;
            continue;
          }
        }
      }
      if (!touching(fcl_body(scratch, b), *entry->fcl_object)) continue;
      if (found({body_name(b), entry->object.name})) return first;
    }
  }
  return first;
}

double CollisionWorld::Impl::clearance(Scratch& scratch) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& pair : self_pairs) {
    best = std::min(best, signed_distance(fcl_body(scratch, pair.a), fcl_body(scratch, pair.b)));
  }
  const std::size_t a = shapes.size();
  if (attached) {
    for (const auto s : attached_vs_shapes)
      best = std::min(best, signed_distance(fcl_body(scratch, a), fcl_body(scratch, s)));
  }
  for (const auto& entry : scene) {
    for (std::size_t s = 0; s < shapes.size(); ++s) {
      if (entry->allowed_with[shapes[s].link] != 0) continue;
      best = std::min(best, signed_distance(fcl_body(scratch, s), *entry->fcl_object));
    }
    if (attached && entry->allowed_with[attached_body] == 0) {
      best = std::min(best, signed_distance(fcl_body(scratch, a), *entry->fcl_object));
    }
  }
  return best;
}

double CollisionWorld::Impl::clearance_within(Scratch& scratch, double cap, const std::vector<double>* ratios,
                                              double* isotropic, double lower_bound_share) const {
  double best = cap;        // the result (plus the tolerance), self pairs divided by their ratios
  double plain_best = cap;  // the plain clearance (plus the tolerance), for `isotropic`
  // A pair is skipped when its boxes' gap shows it cannot lower either; a ratio of 0 (the pair's
  // relative pose fixed along the segment) never lowers the result, except by touching here.
  // `other` gives the other FCL object, placed only when FCL is asked.
  const auto consider = [&](std::size_t b, const auto& other, const Box& other_box, const SceneEntry* entry = nullptr,
                            double ratio = 1.0, const ShapePair* pair = nullptr) {
    const double gap = scratch.boxes[b].gap(other_box);
    if (gap >= ratio * best && (isotropic == nullptr || gap >= plain_best)) return true;
    // The bounding capsules' distance in closed form: the pair's own for two capsules or a capsule
    // and a box; otherwise a lower bound that spares FCL's query when it cannot lower either.
    double distance = -std::numeric_limits<double>::infinity();
    bool exact = false;
    // Enough: a distance that cannot lower either result.
    const double enough = std::max(ratio * best + kDistanceTolerance, isotropic != nullptr ? plain_best : 0.0);
    if (pair != nullptr && both_bounded(*pair)) {
      distance = capsule_distance(scratch, *pair, enough);
      exact = both_capsules(*pair);
    } else if (entry != nullptr && entry->kind == Kind::kBox && b < shapes.size() && !shapes[b].bounds.empty()) {
      distance = bound_box_distance(scratch, b, *entry, enough);
      exact = shapes[b].kind == Kind::kCapsule;
    }
    // Whether the distance could lower the result below `share` of what it is now.
    const auto below = [&](double share) {
      return distance < share * ratio * best + kDistanceTolerance ||
             (isotropic != nullptr && distance < share * plain_best);
    };
    if (!exact && !below(1.0)) return true;
    if (!exact && below(lower_bound_share) && entry != nullptr && entry->kind == Kind::kBox && b < shapes.size() &&
        shapes[b].planes) {
      const double hull_gap =
          detail::convex_box_gap(*shapes[b].planes, scratch.transforms[b], entry->pose, entry->size);
      distance = hull_gap < 0.0 ? hull_gap : std::max(distance, hull_gap);
      exact = hull_gap < 0.0;  // they intersect: the pair touches
    }
    if (!exact && below(lower_bound_share)) {
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      distance = std::max(distance, fcl::distance(&fcl_body(scratch, b), &other(), request, result));
    }
    plain_best = std::min(plain_best, distance);
    if (distance <= kDistanceTolerance) {
      best = std::min(best, distance);
    } else if (ratio > 0.0) {
      best = std::min(best, (distance - kDistanceTolerance) / ratio + kDistanceTolerance);
    }
    return best > kDistanceTolerance;
  };
  const auto result = [&] {
    if (isotropic != nullptr) *isotropic = std::min(plain_best, best) - kDistanceTolerance;
    return best - kDistanceTolerance;
  };
  for (std::size_t k = 0; k < self_pairs.size(); ++k) {
    const auto& pair = self_pairs[k];
    const double ratio = ratios == nullptr ? 1.0 : (*ratios)[k];
    const auto other = [&]() -> const fcl::CollisionObjectd& { return fcl_body(scratch, pair.b); };
    if (!consider(pair.a, other, scratch.boxes[pair.b], nullptr, ratio, &pair)) return result();
  }
  const std::size_t a = shapes.size();
  if (attached) {
    for (const auto s : attached_vs_shapes) {
      const auto other = [&]() -> const fcl::CollisionObjectd& { return fcl_body(scratch, s); };
      if (!consider(a, other, scratch.boxes[s])) return result();
    }
  }
  if (!scene.empty()) {
    gather_candidates(scratch, cap);
    for (const std::size_t b : scene_order) {
      if (b == shapes.size() && !attached) continue;
      const std::size_t owner = body_owner(b);
      for (const SceneEntry* entry : scratch.candidates) {
        if (entry->allowed_with[owner] != 0) continue;
        const auto other = [entry]() -> const fcl::CollisionObjectd& { return *entry->fcl_object; };
        if (!consider(b, other, entry->box, entry)) return result();
      }
    }
  }
  return result();
}

void CollisionWorld::Impl::set_pair_ratios(Scratch& scratch, const Eigen::VectorXd& step) const {
  double bound = 0.0;
  for (std::size_t j = 0; j < levers.size(); ++j) bound += levers[j] * std::abs(step[static_cast<Eigen::Index>(j)]);
  scratch.pair_ratios.assign(self_pairs.size(), 1.0);
  if (!(bound > 0.0)) return;
  for (std::size_t k = 0; k < self_pairs.size(); ++k) {
    double pair_bound = 0.0;
    for (std::size_t j = 0; j < levers.size(); ++j)
      pair_bound += self_pair_levers[k][j] * std::abs(step[static_cast<Eigen::Index>(j)]);
    scratch.pair_ratios[k] = std::min(1.0, pair_bound / bound);
  }
}

bool CollisionWorld::in_collision(const Eigen::VectorXd& q, std::optional<double> gripper_width) const {
  return first_collision(q, gripper_width).has_value();
}

std::optional<CollidingPair> CollisionWorld::first_collision(const Eigen::VectorXd& q,
                                                             std::optional<double> gripper_width) const {
  return impl_->with_scratch(q, impl_->width(gripper_width),
                             [&](Scratch& scratch) { return impl_->collide(scratch, nullptr); });
}

std::vector<CollidingPair> CollisionWorld::all_collisions(const Eigen::VectorXd& q,
                                                          std::optional<double> gripper_width) const {
  return impl_->with_scratch(q, impl_->width(gripper_width), [&](Scratch& scratch) {
    std::vector<CollidingPair> all;
    (void)impl_->collide(scratch, &all);
    // One entry per pair of bodies, however many of their shapes touch.
    std::vector<CollidingPair> unique;
    for (auto& pair : all) {
      if (std::find(unique.begin(), unique.end(), pair) == unique.end()) unique.push_back(std::move(pair));
    }
    return unique;
  });
}

double CollisionWorld::clearance(const Eigen::VectorXd& q, std::optional<double> gripper_width) const {
  return impl_->with_scratch(q, impl_->width(gripper_width),
                             [&](Scratch& scratch) { return impl_->clearance(scratch); });
}

double CollisionWorld::clearance_within(const Eigen::VectorXd& q, double cap,
                                        std::optional<double> gripper_width) const {
  return impl_->with_scratch(q, impl_->width(gripper_width),
                             [&](Scratch& scratch) { return impl_->clearance_within(scratch, cap); });
}

std::function<bool(const Eigen::VectorXd&)> CollisionWorld::validity_function(std::optional<double> opening) const {
  const Impl* impl = impl_.get();
  return [impl, gripper_width = impl_->width(opening)](const Eigen::VectorXd& q) {
    if (static_cast<std::size_t>(q.size()) != impl->model.dof() || !impl->model.within_limits(q)) return false;
    return !impl->with_scratch(q, gripper_width, [&](Scratch& scratch) { return impl->collide(scratch, nullptr); })
                .has_value();
  };
}

}  // namespace showme::planner
