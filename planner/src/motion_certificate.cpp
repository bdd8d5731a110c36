// CollisionWorld's motion certificate: a state's clearance is a ball of states around it that
// are free (motion_bound below the clearance), and a motion is proven free when such balls cover
// it, so no contact hides between checked states.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "detail/collision_world_impl.hpp"
#include "showme/core/error.hpp"
#include "showme/planner/collision_world.hpp"

namespace showme::planner {

using detail::kCertificateCap;
using detail::kMaxBisections;
using detail::kMinCertificateStep;

double CollisionWorld::Impl::motion_bound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  double bound = 0.0;
  for (std::size_t j = 0; j < levers.size(); ++j) {
    bound += levers[j] * std::abs(b[static_cast<Eigen::Index>(j)] - a[static_cast<Eigen::Index>(j)]);
  }
  return bound;
}

// Whether balls around checked states cover the straight motion p -> x: a state y with
// motion_bound(p, y) < c_p is free, so the segment is when its bound is below c_p + c_x;
// otherwise its midpoint is checked and both halves tried. A contact closer than the distance
// tolerance cannot be proven free: the depth is bounded and the motion refused.
template <typename Clear>
bool CollisionWorld::Impl::covered(const Eigen::VectorXd& p, double cp, const Eigen::VectorXd& x, double cx, int depth,
                                   Clear& clear) const {
  if (motion_bound(p, x) < cp + cx) return true;
  if (depth >= kMaxBisections) return false;
  const Eigen::VectorXd mid = 0.5 * (p + x);
  const double cm = clear(mid);
  if (cm <= 0.0) return false;
  return covered(p, cp, mid, cm, depth + 1, clear) && covered(mid, cm, x, cx, depth + 1, clear);
}

// The straight motion from p (clearance at least cp) to b (clearance cb) covered by balls:
// states checked along it where one as clear as the last would just cover the step (no closer
// than kMinCertificateStep, so that a tight spot is crossed by bisection rather than crawled).
template <typename Clear>
bool CollisionWorld::Impl::walk(Eigen::VectorXd p, double cp, const Eigen::VectorXd& b, double cb, Clear& clear) const {
  while (true) {
    const double left = motion_bound(p, b);
    if (left < cp + cb) return true;
    const double fraction = std::min(1.0, std::max(1.9 * cp, kMinCertificateStep) / left);
    if (fraction >= 1.0) return covered(p, cp, b, cb, 0, clear);
    const Eigen::VectorXd x = p + fraction * (b - p);
    const double cx = clear(x);
    if (cx <= 0.0 || !covered(p, cp, x, cx, 0, clear)) return false;
    p = x;
    cp = cx;
  }
}

// Every state along the waypoint path within the limits and free. The ball of the last checked
// state covers the waypoints after it as long as they stay inside (the ball of a norm is convex,
// so the segments between them too): densely sampled paths, such as a trajectory's 1 ms samples,
// cost a check only every few samples.
bool CollisionWorld::Impl::path_free(const std::vector<Eigen::VectorXd>& path, double gripper_width) const {
  for (const auto& q : path) {
    // The joint limits are a box: a segment between states within them stays within them.
    if (static_cast<std::size_t>(q.size()) != model.dof() || !model.within_limits(q)) return false;
  }
  if (path.empty()) return true;
  ScratchLease lease{*this, acquire()};
  Scratch& scratch = *lease.scratch;
  constexpr double share = detail::kCertificateBoundShare;
  // Along one segment, self pairs count with their own (smaller) relative motion bound; a ball
  // kept from one segment to the next is the plain clearance, valid in every direction.
  auto clear_along = [&](const Eigen::VectorXd& q) {
    place(scratch, q, gripper_width);
    return clearance_within(scratch, kCertificateCap, &scratch.pair_ratios, nullptr, share);
  };
  const Eigen::VectorXd* centre = &path.front();
  place(scratch, *centre, gripper_width);
  double centre_clearance = clearance_within(scratch, kCertificateCap, nullptr, nullptr, share);
  if (centre_clearance <= 0.0) return false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd& to = path[i];
    if (motion_bound(*centre, to) < centre_clearance) continue;
    // The segment's start lies in the centre's ball: its clearance is at least what is left of it.
    const Eigen::VectorXd& from = path[i - 1];
    const double from_clearance = centre_clearance - motion_bound(*centre, from);
    set_pair_ratios(scratch, to - from);
    place(scratch, to, gripper_width);
    double to_plain = 0.0;
    const double to_clearance = clearance_within(scratch, kCertificateCap, &scratch.pair_ratios, &to_plain, share);
    if (to_clearance <= 0.0 || !walk(from, from_clearance, to, to_clearance, clear_along)) return false;
    centre = &to;
    centre_clearance = to_plain;
  }
  return true;
}

double CollisionWorld::motion_bound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  if (static_cast<std::size_t>(a.size()) != model().dof() || static_cast<std::size_t>(b.size()) != model().dof()) {
    throw InvalidInputError(
        fmt::format("motion_bound: {} and {} joint positions for a {}-joint arm", a.size(), b.size(), model().dof()));
  }
  return impl_->motion_bound(a, b);
}

bool CollisionWorld::motion_free(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                 std::optional<double> gripper_width) const {
  return impl_->path_free({a, b}, impl_->width(gripper_width));
}

bool CollisionWorld::path_free(const std::vector<Eigen::VectorXd>& path, std::optional<double> gripper_width) const {
  return impl_->path_free(path, impl_->width(gripper_width));
}

std::function<bool(const std::vector<Eigen::VectorXd>&)> CollisionWorld::path_validity_function(
    std::optional<double> opening) const {
  const Impl* impl = impl_.get();
  return [impl, gripper_width = impl_->width(opening)](const std::vector<Eigen::VectorXd>& path) {
    return impl->path_free(path, gripper_width);
  };
}

}  // namespace showme::planner
