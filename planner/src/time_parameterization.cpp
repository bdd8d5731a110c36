// Kunz & Stilman, "Time-optimal trajectory generation for path following with bounded
// acceleration and velocity" (RSS 2012), written for showme. The phase plane is (s, u = s_dot^2):
// a piece of constant path acceleration x is a straight line u(s) = u0 + 2 x (s - s0) there, so the
// profile is a polyline whose pieces each keep one x. Every piece is checked against the limits at
// five points along it, which makes the limits hold between the checks up to the square of the
// step (kStepAngle of arc on a blend); on straight segments the limits are constant and the pieces
// are exact.
#include "showme/planner/time_parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>

#include "showme/core/error.hpp"

namespace showme::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kStepAngle = 2.5e-4;       // rad of arc per integration step on a blend
constexpr double kScanAngle = 1e-3;         // rad of arc between switching point samples
constexpr double kMinStepFraction = 1e-10;  // smallest step, as a fraction of the blend radius
constexpr double kLimitTolerance = 1e-9;    // relative slack of every feasibility check
constexpr double kSwitchingMargin = 1e-7;   // relative cut of u at a switching point
constexpr double kOneSided = 1e-7;          // one-sided evaluations, as a fraction of the radius
constexpr double kDerivativeStep = 1e-9;    // finite difference of the ALC, fraction of radius
constexpr double kCuspAngle = 1e-6;         // a corner this close to a reversal stops
constexpr double kCollinearAngle = 1e-9;    // a corner this straight needs no blend
constexpr double kSamePoint = 1e-12;        // rad: waypoints this close are one
constexpr double kSingular = 1e-12;         // |f_i'| below this: joint i does not bound s_ddot
constexpr double kPositionTolerance = 1e-12;

// A straight line or a circular arc, parameterized by arc length `local` in [0, length].
struct Segment {
  bool arc{false};
  double start{0.0};  // path position s of the segment's start
  double length{0.0};
  double radius{0.0};
  Eigen::VectorXd origin;  // line: start point; arc: centre
  Eigen::VectorXd u;       // line: unit direction; arc: unit vector from the centre to the start
  Eigen::VectorXd v;       // arc: unit tangent at the start

  void derivatives(double local, Eigen::VectorXd& d1, Eigen::VectorXd& d2) const {
    if (!arc) {
      d1 = u;
      d2.setZero(u.size());
      return;
    }
    const double theta = local / radius;
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    d1 = c * v - s * u;
    d2 = (-c / radius) * u - (s / radius) * v;
  }

  [[nodiscard]] Eigen::VectorXd position(double local) const {
    if (!arc) {
      return origin + local * u;
    }
    const double theta = local / radius;
    return origin + radius * (std::cos(theta) * u + std::sin(theta) * v);
  }
};

// Waypoints without reversals, joined by lines and blended at the corners.
class Path {
 public:
  Path(const std::vector<Eigen::VectorXd>& points, double max_deviation) {
    const std::size_t n = points.size();
    Eigen::VectorXd current = points.front();
    for (std::size_t i = 1; i < n; ++i) {
      if (i + 1 == n) {
        add_line(current, points[i]);
        break;
      }
      const Eigen::VectorXd in = points[i] - points[i - 1];
      const Eigen::VectorXd out = points[i + 1] - points[i];
      const double in_length = in.norm();
      const double out_length = out.norm();
      const Eigen::VectorXd y_in = in / in_length;
      const Eigen::VectorXd y_out = out / out_length;
      const double cos_angle = std::clamp(y_in.dot(y_out), -1.0, 1.0);
      const double angle = std::acos(cos_angle);
      if (angle < kCollinearAngle || max_deviation <= 0.0) {
        add_line(current, points[i]);
        current = points[i];
        continue;
      }
      // The arc tangent to both lines, touching them `reach` from the corner: its closest point
      // to the corner is reach (1 - cos(angle/2)) / sin(angle/2) away, at most max_deviation, and
      // it takes at most half of either line so neighbouring blends never overlap.
      const double half = 0.5 * angle;
      const double one_minus_cos = 2.0 * std::sin(0.5 * half) * std::sin(0.5 * half);
      const double reach =
          std::min({0.5 * in_length, 0.5 * out_length, max_deviation * std::sin(half) / one_minus_cos});
      const double radius = reach / std::tan(half);
      if (!(radius > 0.0)) {
        add_line(current, points[i]);
        current = points[i];
        continue;
      }
      const Eigen::VectorXd blend_start = points[i] - reach * y_in;
      add_line(current, blend_start);
      const Eigen::VectorXd normal = y_out - cos_angle * y_in;  // towards the inside of the turn
      Segment arc;
      arc.arc = true;
      arc.radius = radius;
      arc.length = angle * radius;
      arc.u = -normal / normal.norm();
      arc.v = y_in;
      arc.origin = blend_start - radius * arc.u;
      add(std::move(arc));
      current = points[i] + reach * y_out;
    }
    end_point_ = points.back();
  }

  [[nodiscard]] double length() const { return length_; }
  [[nodiscard]] const std::vector<Segment>& segments() const { return segments_; }
  [[nodiscard]] const Segment& segment(std::size_t k) const { return segments_[k]; }
  [[nodiscard]] const Eigen::VectorXd& end_point() const { return end_point_; }

  // The segment a step forward from s lies on.
  [[nodiscard]] std::size_t forward_index(double s) const {
    std::size_t k = last_starting_at_or_before(s);
    while (k + 1 < segments_.size() && s >= segments_[k].start + segments_[k].length - kPositionTolerance) {
      ++k;
    }
    return k;
  }

  // The segment a step backward from s lies on.
  [[nodiscard]] std::size_t backward_index(double s) const {
    std::size_t k = last_starting_at_or_before(s);
    while (k > 0 && s <= segments_[k].start + kPositionTolerance) {
      --k;
    }
    return k;
  }

 private:
  void add_line(const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
    const Eigen::VectorXd delta = to - from;
    const double length = delta.norm();
    if (length <= kSamePoint) {
      return;
    }
    Segment line;
    line.length = length;
    line.origin = from;
    line.u = delta / length;
    add(std::move(line));
  }

  void add(Segment segment) {
    segment.start = length_;
    length_ = segment.start + segment.length;
    segments_.push_back(std::move(segment));
  }

  [[nodiscard]] std::size_t last_starting_at_or_before(double s) const {
    const auto it = std::upper_bound(segments_.begin(), segments_.end(), s,
                                     [](double value, const Segment& g) { return value < g.start; });
    return it == segments_.begin() ? 0 : static_cast<std::size_t>(it - segments_.begin()) - 1;
  }

  std::vector<Segment> segments_;
  double length_{0.0};
  Eigen::VectorXd end_point_;
};

struct Node {
  double s{0.0};
  double u{0.0};  // s_dot^2
};

struct SwitchingPoint {
  double s{0.0};
  double u{0.0};
};

class InternalFailure : public Error {
 public:
  using Error::Error;
};

// Forward and backward integration in the phase plane with the switching points of the velocity
// limit curve (VLC) and acceleration limit curve (ALC).
class PhasePlane {
 public:
  PhasePlane(const Path& path, Eigen::VectorXd max_velocity, Eigen::VectorXd max_acceleration)
      : path_(path),
        vmax_(std::move(max_velocity)),
        amax_(std::move(max_acceleration)),
        d1_(vmax_.size()),
        d2_(vmax_.size()) {}

  [[nodiscard]] std::vector<Node> solve() {
    const std::vector<SwitchingPoint> switching = switching_points();
    profile_.assign(1, Node{0.0, 0.0});
    double last_switch = -kInf;
    while (!forward()) {
      const double stop = profile_.back().s;
      const auto next = std::find_if(switching.begin(), switching.end(),
                                     [&](const SwitchingPoint& p) { return p.s >= stop - 1e-9 && p.s > last_switch; });
      if (next == switching.end()) {
        break;
      }
      backward(Node{next->s, next->u * (1.0 - kSwitchingMargin)});
      last_switch = next->s;
    }
    backward(Node{path_.length(), 0.0});
    return profile_;
  }

  // --- limit curves at one path point (d1_, d2_ hold f' and f'') ---

  [[nodiscard]] double vlc() const {
    double best = kInf;
    for (Eigen::Index i = 0; i < vmax_.size(); ++i) {
      if (std::abs(d1_[i]) > kSingular) {
        best = std::min(best, vmax_[i] * vmax_[i] / (d1_[i] * d1_[i]));
      }
    }
    return best;
  }

  // du/ds of the VLC, from the joint that sets it.
  [[nodiscard]] double vlc_slope() const {
    double best = kInf;
    double slope = 0.0;
    for (Eigen::Index i = 0; i < vmax_.size(); ++i) {
      if (std::abs(d1_[i]) > kSingular) {
        const double value = vmax_[i] * vmax_[i] / (d1_[i] * d1_[i]);
        if (value < best) {
          best = value;
          slope = -2.0 * vmax_[i] * vmax_[i] * d2_[i] / (d1_[i] * d1_[i] * d1_[i]);
        }
      }
    }
    return slope;
  }

  // Largest u at which some s_ddot satisfies every joint's |f_i' s_ddot + f_i'' u| <= a_i.
  [[nodiscard]] double alc() const {
    double best = kInf;
    const Eigen::Index n = vmax_.size();
    for (Eigen::Index i = 0; i < n; ++i) {
      if (std::abs(d1_[i]) <= kSingular) {
        if (d2_[i] != 0.0) {
          best = std::min(best, amax_[i] / std::abs(d2_[i]));
        }
        continue;
      }
      const double ki = d2_[i] / d1_[i];
      const double mi = amax_[i] / std::abs(d1_[i]);
      for (Eigen::Index j = i + 1; j < n; ++j) {
        if (std::abs(d1_[j]) <= kSingular) {
          continue;
        }
        const double dk = std::abs(ki - d2_[j] / d1_[j]);
        if (dk > 0.0) {
          best = std::min(best, (mi + amax_[j] / std::abs(d1_[j])) / dk);
        }
      }
    }
    return best;
  }

  // The s_ddot interval at (s, u), without the u bound of singular joints.
  void acceleration_bounds(double u, double& lo, double& hi) const {
    lo = -kInf;
    hi = kInf;
    for (Eigen::Index i = 0; i < vmax_.size(); ++i) {
      if (std::abs(d1_[i]) <= kSingular) {
        continue;
      }
      const double centre = -d2_[i] * u / d1_[i];
      const double half = amax_[i] / std::abs(d1_[i]);
      lo = std::max(lo, centre - half);
      hi = std::min(hi, centre + half);
    }
  }

  void at(std::size_t k, double local) const {
    const Segment& g = path_.segment(k);
    g.derivatives(std::clamp(local, 0.0, g.length), d1_, d2_);
  }

  // --- one integration step ---

  // The constant s_ddot x that keeps every joint within its limits along the step from local0 (at
  // u0) to local0 + h (h < 0: backward), checked at five points: [lo, hi], false if empty.
  [[nodiscard]] bool step_interval(const Segment& g, double local0, double u0, double h, double& lo, double& hi) const {
    lo = -kInf;
    hi = kInf;
    if (h > 0.0) {
      lo = -u0 / (2.0 * h);
    } else {
      hi = u0 / (-2.0 * h);
    }
    for (int k = 0; k <= 4; ++k) {
      const double ds = 0.25 * k * h;
      g.derivatives(std::clamp(local0 + ds, 0.0, g.length), d1_, d2_);
      for (Eigen::Index i = 0; i < vmax_.size(); ++i) {
        const double c = d1_[i] + 2.0 * d2_[i] * ds;
        const double d = d2_[i] * u0;
        const double a = amax_[i] * (1.0 + kLimitTolerance);
        if (std::abs(c) <= kSingular) {
          if (std::abs(d) > a) {
            return false;
          }
          continue;
        }
        const double b1 = (-a - d) / c;
        const double b2 = (a - d) / c;
        lo = std::max(lo, std::min(b1, b2));
        hi = std::min(hi, std::max(b1, b2));
      }
      if (k > 0) {
        const double bound = (vlc() - u0) / (2.0 * ds);
        if (ds > 0.0) {
          hi = std::min(hi, bound);
        } else {
          lo = std::max(lo, bound);
        }
      }
    }
    return lo <= hi;
  }

  [[nodiscard]] double line_acceleration(const Segment& g) const {
    double best = kInf;
    for (Eigen::Index i = 0; i < vmax_.size(); ++i) {
      if (std::abs(g.u[i]) > kSingular) {
        best = std::min(best, amax_[i] / std::abs(g.u[i]));
      }
    }
    return best;
  }

  [[nodiscard]] double line_vlc(const Segment& g) const {
    double best = kInf;
    for (Eigen::Index i = 0; i < vmax_.size(); ++i) {
      if (std::abs(g.u[i]) > kSingular) {
        best = std::min(best, vmax_[i] * vmax_[i] / (g.u[i] * g.u[i]));
      }
    }
    return best;
  }

  // --- forward integration ---

  // Extends profile_ with maximal acceleration: true at the end of the path, false where the
  // limit curve stops it (the last node is then within a minimal step of the curve).
  [[nodiscard]] bool forward() {
    const double end = path_.length();
    while (true) {
      const Node cur = profile_.back();
      if (cur.s >= end - kPositionTolerance) {
        return true;
      }
      const std::size_t k = path_.forward_index(cur.s);
      const Segment& g = path_.segment(k);
      const double seg_end = g.start + g.length;
      const double local0 = std::max(0.0, cur.s - g.start);
      const double remaining = g.length - local0;
      if (remaining <= kPositionTolerance) {
        // A sliver at the end of the path.
        profile_.push_back(Node{end, cur.u});
        return true;
      }
      if (!g.arc) {
        const double a = line_acceleration(g);
        const double cap = line_vlc(g);
        if (cur.u >= cap) {
          profile_.push_back(Node{seg_end, cap});
        } else {
          const double reach = (cap - cur.u) / (2.0 * a);
          if (reach < remaining) {
            profile_.push_back(Node{cur.s + reach, cap});
            profile_.push_back(Node{seg_end, cap});
          } else {
            profile_.push_back(Node{seg_end, cur.u + 2.0 * a * remaining});
          }
        }
        continue;
      }
      double h = std::min(kStepAngle * g.radius, remaining);
      double lo = 0.0;
      double hi = 0.0;
      while (!step_interval(g, local0, cur.u, h, lo, hi)) {
        h *= 0.5;
        if (h < kMinStepFraction * g.radius) {
          return false;
        }
      }
      const double s = h == remaining ? seg_end : cur.s + h;
      profile_.push_back(Node{s, std::max(0.0, cur.u + 2.0 * hi * h)});
    }
  }

  // --- backward integration ---

  [[nodiscard]] double profile_u(double s) const {
    const auto it =
        std::upper_bound(profile_.begin(), profile_.end(), s, [](double value, const Node& n) { return value < n.s; });
    if (it == profile_.begin()) {
      return profile_.front().u;
    }
    if (it == profile_.end()) {
      return profile_.back().u;
    }
    const Node& b = *(it - 1);
    const Node& a = *it;
    const double w = a.s > b.s ? (s - b.s) / (a.s - b.s) : 1.0;
    return b.u + w * (a.u - b.u);
  }

  // Where the backward piece from `right` to `left` (left.s < right.s) first meets profile_,
  // coming from the right. `jump` is set when the piece already lies above the profile's end.
  [[nodiscard]] bool meet(const Node& right, const Node& left, Node& crossing, bool& jump) const {
    const Node& last = profile_.back();
    jump = false;
    if (left.s > last.s) {
      return false;
    }
    const auto back_u = [&](double s) { return left.u + (right.u - left.u) * (s - left.s) / (right.s - left.s); };
    double s_prev = std::min(right.s, last.s);
    double d_prev = back_u(s_prev) - profile_u(s_prev);
    if (d_prev >= 0.0) {
      if (d_prev > 1e-6 * std::max(1.0, last.u)) {
        std::ostringstream message;
        message << "time parameterization: backward integration passes " << d_prev
                << " above the forward profile at s = " << s_prev;
        throw InternalFailure(message.str());
      }
      crossing = Node{s_prev, back_u(s_prev)};
      jump = true;
      return true;
    }
    auto it = std::lower_bound(profile_.begin(), profile_.end(), s_prev,
                               [](const Node& n, double value) { return n.s < value; });
    // Forward nodes strictly left of s_prev and right of left.s, then left.s itself.
    while (true) {
      double s_next = left.s;
      double f_next = profile_u(left.s);
      if (it != profile_.begin() && (it - 1)->s > left.s) {
        --it;
        s_next = it->s;
        f_next = it->u;
      }
      const double d_next = back_u(s_next) - f_next;
      if (d_next >= 0.0) {
        const double w = d_prev / (d_prev - d_next);
        const double s = s_prev + w * (s_next - s_prev);
        crossing = Node{s, profile_u(s)};
        return true;
      }
      if (s_next <= left.s) {
        return false;
      }
      s_prev = s_next;
      d_prev = d_next;
    }
  }

  void splice(const std::vector<Node>& back, const Node& crossing, bool jump) {
    // A jump meets the profile at its end, or (a backward piece that runs along the forward one,
    // both on the velocity limit) where the piece starts inside it: the forward nodes after that
    // go too, or the profile would step back in s and its time jump ahead.
    while (!profile_.empty() && (profile_.back().s > crossing.s || (!jump && profile_.back().s >= crossing.s))) {
      profile_.pop_back();
    }
    profile_.push_back(crossing);
    for (auto it = back.rbegin(); it != back.rend(); ++it) {
      if (it->s > crossing.s) {
        profile_.push_back(*it);
      }
    }
  }

  // Integrates from `start` backward with minimal acceleration until it meets profile_, and
  // replaces the profile after the meeting point with it.
  void backward(const Node& start) {
    std::vector<Node> back{start};
    const auto try_piece = [&](const Node& from, const Node& to) {
      Node crossing;
      bool jump = false;
      if (meet(from, to, crossing, jump)) {
        splice(back, crossing, jump);
        return true;
      }
      back.push_back(to);
      return false;
    };
    while (true) {
      const Node cur = back.back();
      if (cur.s <= kPositionTolerance) {
        throw InternalFailure("time parameterization: backward integration reached the path start");
      }
      const std::size_t k = path_.backward_index(cur.s);
      const Segment& g = path_.segment(k);
      const double local0 = std::min(g.length, cur.s - g.start);
      if (!g.arc) {
        const double a = line_acceleration(g);
        const double cap = line_vlc(g);
        if (cur.u >= cap) {
          if (try_piece(cur, Node{g.start, cap})) {
            return;
          }
        } else {
          const double reach = (cap - cur.u) / (2.0 * a);
          if (reach < local0) {
            const Node corner{cur.s - reach, cap};
            if (try_piece(cur, corner) || try_piece(corner, Node{g.start, cap})) {
              return;
            }
          } else if (try_piece(cur, Node{g.start, cur.u + 2.0 * a * local0})) {
            return;
          }
        }
        continue;
      }
      double h = std::min(kStepAngle * g.radius, local0);
      double lo = 0.0;
      double hi = 0.0;
      while (!step_interval(g, local0, cur.u, -h, lo, hi)) {
        h *= 0.5;
        if (h < kMinStepFraction * g.radius) {
          std::ostringstream message;
          message << "time parameterization: backward integration hit the limit curve at s = " << cur.s;
          throw InternalFailure(message.str());
        }
      }
      const double s = h == local0 ? g.start : cur.s - h;
      if (try_piece(cur, Node{s, cur.u - 2.0 * lo * h})) {
        return;
      }
    }
  }

  // --- switching points ---

  // du/ds of the ALC minus twice the path acceleration on it (negative: trajectories cross the
  // ALC upward; positive: they leave it downward), at one point of an arc.
  [[nodiscard]] double alc_character(std::size_t k, double local, double& u) const {
    const Segment& g = path_.segment(k);
    const double e = kDerivativeStep * g.radius;
    const double l0 = std::clamp(local - e, 0.0, g.length);
    const double l1 = std::clamp(local + e, 0.0, g.length);
    at(k, l0);
    const double u0 = alc();
    at(k, l1);
    const double u1 = alc();
    at(k, local);
    u = alc();
    if (!std::isfinite(u) || !std::isfinite(u0) || !std::isfinite(u1)) {
      return kInf;
    }
    double lo = 0.0;
    double hi = 0.0;
    acceleration_bounds(u, lo, hi);
    return (u1 - u0) / (l1 - l0) - (lo + hi);
  }

  // Half du/ds of the VLC minus the least path acceleration on it (negative: the VLC falls faster
  // than the path can slow down).
  [[nodiscard]] double vlc_character(std::size_t k, double local, double& u) const {
    at(k, local);
    u = vlc();
    if (!std::isfinite(u)) {
      return kInf;
    }
    double lo = 0.0;
    double hi = 0.0;
    acceleration_bounds(u, lo, hi);
    return 0.5 * vlc_slope() - lo;
  }

  [[nodiscard]] double vlc_at(std::size_t k, double local) const {
    at(k, local);
    return vlc();
  }

  [[nodiscard]] double alc_at(std::size_t k, double local) const {
    at(k, local);
    return alc();
  }

  template <typename Character>
  void scan_arc(std::size_t k, Character character, bool on_alc, std::vector<SwitchingPoint>& out) const {
    const Segment& g = path_.segment(k);
    const double eps = kOneSided * g.radius;
    const int n = std::max(8, static_cast<int>(std::ceil(g.length / (kScanAngle * g.radius))));
    std::vector<double> locals;
    for (int j = 0; j <= n; ++j) {
      locals.push_back(std::clamp(g.length * j / n, eps, g.length - eps));
    }
    if (on_alc) {
      // Where a joint's f_i' vanishes the ALC has a kink: sample both sides of it.
      for (Eigen::Index i = 0; i < g.u.size(); ++i) {
        double theta = std::atan2(g.v[i], g.u[i]);
        if (theta < 0.0) {
          theta += std::numbers::pi;
        }
        for (; theta * g.radius < g.length; theta += std::numbers::pi) {
          locals.push_back(std::clamp(theta * g.radius - eps, eps, g.length - eps));
          locals.push_back(std::clamp(theta * g.radius + eps, eps, g.length - eps));
        }
      }
      std::sort(locals.begin(), locals.end());
    }
    double u = 0.0;
    double prev_local = locals.front();
    double prev = character(k, prev_local, u);
    for (std::size_t j = 1; j < locals.size(); ++j) {
      const double local = locals[j];
      const double value = character(k, local, u);
      if (prev < 0.0 && value >= 0.0 && local > prev_local) {
        double a = prev_local;
        double b = local;
        for (int it = 0; it < 60 && b - a > 1e-12 * g.radius; ++it) {
          const double m = 0.5 * (a + b);
          if (character(k, m, u) < 0.0) {
            a = m;
          } else {
            b = m;
          }
        }
        (void)character(k, b, u);
        const double other = on_alc ? vlc_at(k, b) : alc_at(k, b);
        if (std::isfinite(u) && u <= other) {
          out.push_back(SwitchingPoint{g.start + b, u});
        }
      }
      prev_local = local;
      prev = value;
    }
  }

  [[nodiscard]] std::vector<SwitchingPoint> switching_points() const {
    std::vector<SwitchingPoint> out;
    const std::vector<Segment>& segments = path_.segments();
    for (std::size_t k = 0; k < segments.size(); ++k) {
      if (!segments[k].arc) {
        continue;
      }
      scan_arc(
          k, [this](std::size_t kk, double l, double& u) { return alc_character(kk, l, u); }, true, out);
      scan_arc(
          k, [this](std::size_t kk, double l, double& u) { return vlc_character(kk, l, u); }, false, out);
    }
    // Junctions, where f'' jumps: the ALC jumps (infinite on a line) and the VLC bends.
    for (std::size_t k = 1; k < segments.size(); ++k) {
      const Segment& left = segments[k - 1];
      const Segment& right = segments[k];
      if (!left.arc && !right.arc) {
        continue;
      }
      const double s = right.start;
      double u_left = kInf;
      double u_right = kInf;
      double alc_left = -kInf;  // a line: backward integration onto it always stays below the ALC
      double alc_right = kInf;
      double vlc_left = kInf;
      double vlc_right = kInf;
      double u_vlc = kInf;
      if (left.arc) {
        const double l = left.length - kOneSided * left.radius;
        alc_left = alc_character(k - 1, l, u_left);
        vlc_left = vlc_character(k - 1, l, u_vlc);
        u_left = alc_at(k - 1, left.length);  // the characters are one-sided, the values not
        u_vlc = vlc_at(k - 1, left.length);
      }
      if (right.arc) {
        const double l = kOneSided * right.radius;
        alc_right = alc_character(k, l, u_right);
        vlc_right = vlc_character(k, l, u_vlc);
        u_right = alc_at(k, 0.0);
        u_vlc = vlc_at(k, 0.0);
      }
      const double u_alc = std::min(u_left, u_right);
      if (std::isfinite(u_alc) && (u_left > u_right || alc_left < 0.0) && (u_left < u_right || alc_right >= 0.0) &&
          u_alc <= u_vlc) {
        out.push_back(SwitchingPoint{s, u_alc});
      }
      if (vlc_left < 0.0 && vlc_right >= 0.0 && std::isfinite(u_vlc) && u_vlc <= u_alc) {
        out.push_back(SwitchingPoint{s, u_vlc});
      }
    }
    std::sort(out.begin(), out.end(), [](const SwitchingPoint& a, const SwitchingPoint& b) { return a.s < b.s; });
    return out;
  }

  const Path& path_;
  Eigen::VectorXd vmax_;
  Eigen::VectorXd amax_;
  mutable Eigen::VectorXd d1_;
  mutable Eigen::VectorXd d2_;
  std::vector<Node> profile_;
};

// One rest-to-rest stretch of the trajectory: its path and the timed profile along it.
struct Part {
  explicit Part(Path p) : path(std::move(p)) {}
  Path path;
  double start_time{0.0};
  double duration{0.0};
  std::vector<double> time;      // at each node
  std::vector<double> s;         // at each node
  std::vector<double> s_dot;     // at each node
  std::vector<double> s_ddot;    // of the piece starting at each node
  std::vector<std::size_t> seg;  // segment of the piece starting at each node
};

Part time_part(Path path, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax) {
  Part part(std::move(path));
  const std::vector<Node> profile = PhasePlane(part.path, vmax, amax).solve();
  double t = 0.0;
  for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
    const Node& a = profile[k];
    const Node& b = profile[k + 1];
    const double ds = b.s - a.s;
    if (ds <= 0.0) {
      continue;  // a zero-length piece (a join within rounding of the curves)
    }
    const double va = std::sqrt(std::max(0.0, a.u));
    const double vb = std::sqrt(std::max(0.0, b.u));
    if (!(va + vb > 0.0)) {
      throw InternalFailure("time parameterization: the path speed vanished before the end");
    }
    part.time.push_back(t);
    part.s.push_back(a.s);
    part.s_dot.push_back(va);
    part.s_ddot.push_back((b.u - a.u) / (2.0 * ds));
    part.seg.push_back(part.path.forward_index(0.5 * (a.s + b.s)));
    t += 2.0 * ds / (va + vb);
  }
  part.time.push_back(t);
  part.s.push_back(part.path.length());
  part.s_dot.push_back(0.0);
  part.s_ddot.push_back(0.0);
  part.seg.push_back(part.path.segments().size() - 1);
  part.duration = t;
  return part;
}

void require(bool condition, const std::string& message) {
  if (!condition) {
    throw InvalidInputError("time parameterization: " + message);
  }
}

}  // namespace

struct TimeOptimalTrajectory::Impl {
  Eigen::VectorXd first;
  Eigen::VectorXd last;
  std::vector<Part> parts;
  double duration{0.0};
};

TimeOptimalTrajectory::TimeOptimalTrajectory(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

double TimeOptimalTrajectory::duration() const { return impl_->duration; }

Eigen::Index TimeOptimalTrajectory::dof() const { return impl_->first.size(); }

TrajectoryState TimeOptimalTrajectory::sample(double t) const {
  const Eigen::Index n = dof();
  TrajectoryState state{impl_->first, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  if (impl_->parts.empty() || !(t > 0.0 && impl_->duration > 0.0)) {
    if (!impl_->parts.empty()) {
      const Part& p = impl_->parts.front();
      Eigen::VectorXd d1(n);
      Eigen::VectorXd d2(n);
      p.path.segment(0).derivatives(0.0, d1, d2);
      state.acceleration = d1 * p.s_ddot.front();
    }
    return state;
  }
  if (t >= impl_->duration) {
    state.position = impl_->last;
    const Part& p = impl_->parts.back();
    const std::size_t i = p.s.size() >= 2 ? p.s.size() - 2 : 0;
    Eigen::VectorXd d1(n);
    Eigen::VectorXd d2(n);
    const Segment& g = p.path.segment(p.seg[i]);
    g.derivatives(g.length, d1, d2);
    state.acceleration = d1 * p.s_ddot[i];
    return state;
  }
  const auto part_it = std::upper_bound(impl_->parts.begin(), impl_->parts.end(), t,
                                        [](double value, const Part& p) { return value < p.start_time; });
  const Part& p = *(part_it - 1);
  const double tau = std::min(t - p.start_time, p.duration);
  const auto it = std::upper_bound(p.time.begin(), p.time.end(), tau);
  const std::size_t i =
      std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - p.time.begin() - 1, 0)), p.time.size() - 2);
  const double dt = tau - p.time[i];
  const double x = p.s_ddot[i];
  const double s = std::clamp(p.s[i] + p.s_dot[i] * dt + 0.5 * x * dt * dt, p.s[i], p.s[i + 1]);
  const double s_dot = std::max(0.0, p.s_dot[i] + x * dt);
  // The piece's segment, unless s has left it (a piece whose ends the integration joined across a
  // segment boundary): then the segment s lies on. Clamping s into the piece's segment instead
  // held the position at that segment's end and jumped at the next piece.
  std::size_t k = p.seg[i];
  if (const Segment& own = p.path.segment(k);
      s < own.start - kPositionTolerance || s > own.start + own.length + kPositionTolerance) {
    k = p.path.forward_index(s);
  }
  const Segment& g = p.path.segment(k);
  const double local = std::clamp(s - g.start, 0.0, g.length);
  Eigen::VectorXd d1(n);
  Eigen::VectorXd d2(n);
  g.derivatives(local, d1, d2);
  state.position = g.position(local);
  state.velocity = d1 * s_dot;
  state.acceleration = d1 * x + d2 * (s_dot * s_dot);
  return state;
}

TimeOptimalTrajectory parameterize_time_optimal(const std::vector<Eigen::VectorXd>& waypoints,
                                                const Eigen::VectorXd& max_velocity,
                                                const Eigen::VectorXd& max_acceleration,
                                                const TimeParameterizationOptions& options) {
  require(!waypoints.empty(), "no waypoints");
  const Eigen::Index n = waypoints.front().size();
  require(n > 0, "waypoints have no joints");
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    require(waypoints[i].size() == n, "waypoint " + std::to_string(i) + " has " + std::to_string(waypoints[i].size()) +
                                          " joints, not " + std::to_string(n));
    require(waypoints[i].allFinite(), "waypoint " + std::to_string(i) + " is not finite");
  }
  require(max_velocity.size() == n && max_acceleration.size() == n,
          "limits need one entry per joint (" + std::to_string(n) + ")");
  require(max_velocity.allFinite() && (max_velocity.array() > 0.0).all(),
          "velocity limits must be positive and finite");
  require(max_acceleration.allFinite() && (max_acceleration.array() > 0.0).all(),
          "acceleration limits must be positive and finite");
  require(options.velocity_scaling > 0.0 && options.velocity_scaling <= 1.0, "velocity scaling must be in (0, 1]");
  require(options.acceleration_scaling > 0.0 && options.acceleration_scaling <= 1.0,
          "acceleration scaling must be in (0, 1]");
  require(std::isfinite(options.max_deviation) && options.max_deviation >= 0.0,
          "max deviation must be finite and not negative");

  auto impl = std::make_shared<TimeOptimalTrajectory::Impl>();
  impl->first = waypoints.front();
  impl->last = waypoints.back();

  // Distinct consecutive waypoints, cut into stretches at reversals (and at every corner when
  // blending is off): each stretch is traversed from rest to rest.
  std::vector<Eigen::VectorXd> points;
  for (const Eigen::VectorXd& w : waypoints) {
    if (points.empty() || (w - points.back()).norm() > kSamePoint) {
      points.push_back(w);
    }
  }
  points.back() = waypoints.back();
  std::vector<std::vector<Eigen::VectorXd>> stretches(1, {points.front()});
  for (std::size_t i = 1; i < points.size(); ++i) {
    stretches.back().push_back(points[i]);
    if (i + 1 < points.size()) {
      const Eigen::VectorXd in = (points[i] - points[i - 1]).normalized();
      const Eigen::VectorXd out = (points[i + 1] - points[i]).normalized();
      const double angle = std::acos(std::clamp(in.dot(out), -1.0, 1.0));
      if (angle > std::numbers::pi - kCuspAngle || (options.max_deviation <= 0.0 && angle >= kCollinearAngle)) {
        stretches.push_back({points[i]});
      }
    }
  }
  const Eigen::VectorXd vmax = max_velocity * options.velocity_scaling;
  const Eigen::VectorXd amax = max_acceleration * options.acceleration_scaling;
  for (const auto& stretch : stretches) {
    if (stretch.size() < 2) {
      continue;
    }
    Part part = time_part(Path(stretch, options.max_deviation), vmax, amax);
    part.start_time = impl->duration;
    impl->duration += part.duration;
    impl->parts.push_back(std::move(part));
  }
  return TimeOptimalTrajectory(std::move(impl));
}

JointTrajectory sample_joint_trajectory(const TimeOptimalTrajectory& trajectory,
                                        const std::vector<std::string>& joint_names, double period) {
  require(static_cast<Eigen::Index>(joint_names.size()) == trajectory.dof(),
          "joint names (" + std::to_string(joint_names.size()) + ") do not match the " +
              std::to_string(trajectory.dof()) + " joints");
  require(std::isfinite(period) && period > 0.0, "sample period must be positive");
  JointTrajectory out;
  out.joint_names = joint_names;
  const double duration = trajectory.duration();
  const auto count = static_cast<std::size_t>(std::ceil(duration / period - 1e-9));
  out.points.reserve(count + 1);
  const auto add = [&](double t) {
    const TrajectoryState state = trajectory.sample(t);
    JointTrajectoryPoint point;
    point.time_from_start = t;
    point.positions.assign(state.position.data(), state.position.data() + state.position.size());
    point.velocities.assign(state.velocity.data(), state.velocity.data() + state.velocity.size());
    point.accelerations.assign(state.acceleration.data(), state.acceleration.data() + state.acceleration.size());
    out.points.push_back(std::move(point));
  };
  for (std::size_t k = 0; k < count; ++k) {
    add(static_cast<double>(k) * period);
  }
  add(duration);
  return out;
}

}  // namespace showme::planner
