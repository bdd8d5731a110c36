// Time-optimal time parameterization: limits at the 1 kHz samples (and in finite differences of
// their positions), rest at the ends, blends within the max deviation, the analytic trapezoid on
// straight lines, and random Panda paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "showme/core/error.hpp"
#include "showme/planner/time_parameterization.hpp"

namespace showme::planner {
namespace {

using Eigen::VectorXd;

// Samples hold the limits to 1e-6 relative (the integration checks each piece at five points, so
// between them a blend's limits can be passed by the square of the 2.5e-4 rad step); finite
// differences of the 1 kHz positions add rounding: 1e-9 rad/s and 1e-6 rad/s^2.
constexpr double kRelative = 1e-6;
constexpr double kFiniteVelocity = 1e-9;
constexpr double kFiniteAcceleration = 1e-6;

VectorXd panda_velocity() {
  VectorXd v(7);
  v << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61;
  return v;
}

// MoveIt's 25 % of the Panda's acceleration limits.
VectorXd panda_acceleration() {
  VectorXd a(7);
  a << 3.75, 1.875, 2.5, 3.125, 3.75, 5.0, 5.0;
  return a;
}

VectorXd panda_lower() {
  VectorXd q(7);
  q << -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973;
  return q;
}

VectorXd panda_upper() {
  VectorXd q(7);
  q << 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973;
  return q;
}

VectorXd ready() {
  VectorXd q(7);
  q << 0.0, -std::numbers::pi / 4, 0.0, -3 * std::numbers::pi / 4, 0.0, std::numbers::pi / 2, std::numbers::pi / 4;
  return q;
}

std::vector<std::string> names(Eigen::Index n) {
  std::vector<std::string> out;
  for (Eigen::Index i = 0; i < n; ++i) {
    out.push_back("joint" + std::to_string(i + 1));
  }
  return out;
}

double trapezoid(double length, double v, double a) {
  if (length <= 0.0) {
    return 0.0;
  }
  return length >= v * v / a ? length / v + v / a : 2.0 * std::sqrt(length / a);
}

// Rest-to-rest time of the straight line from p to q: the path speed and acceleration are bounded
// by the joint that reaches its limit first.
double line_time(const VectorXd& p, const VectorXd& q, const VectorXd& v, const VectorXd& a) {
  const VectorXd d = q - p;
  const double length = d.norm();
  if (length == 0.0) {
    return 0.0;
  }
  const VectorXd u = (d / length).cwiseAbs();
  double vs = std::numeric_limits<double>::infinity();
  double as = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    if (u[i] > 0.0) {
      vs = std::min(vs, v[i] / u[i]);
      as = std::min(as, a[i] / u[i]);
    }
  }
  return trapezoid(length, vs, as);
}

// Stopping at every waypoint: a slower reference the blended trajectory must beat.
double stop_and_go_time(const std::vector<VectorXd>& w, const VectorXd& v, const VectorXd& a) {
  double t = 0.0;
  for (std::size_t i = 1; i < w.size(); ++i) {
    t += line_time(w[i - 1], w[i], v, a);
  }
  return t;
}

// No trajectory moves a joint from its first to its last value faster than its own trapezoid.
double lower_bound_time(const std::vector<VectorXd>& w, const VectorXd& v, const VectorXd& a) {
  double t = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    t = std::max(t, trapezoid(std::abs(w.back()[i] - w.front()[i]), v[i], a[i]));
  }
  return t;
}

struct Violations {
  double velocity{0.0};      // largest |q_dot_i| / v_i - 1 over the samples
  double acceleration{0.0};  // largest |q_ddot_i| / a_i - 1
  double fd_velocity{0.0};   // largest finite-difference excess over v_i (rad/s)
  double fd_acceleration{0.0};
};

Violations check(const JointTrajectory& trajectory, const VectorXd& v, const VectorXd& a) {
  Violations out{-1.0, -1.0, -1.0, -1.0};
  const auto& p = trajectory.points;
  for (std::size_t k = 0; k < p.size(); ++k) {
    for (std::size_t i = 0; i < p[k].positions.size(); ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      out.velocity = std::max(out.velocity, std::abs(p[k].velocities[i]) / v[j] - 1.0);
      out.acceleration = std::max(out.acceleration, std::abs(p[k].accelerations[i]) / a[j] - 1.0);
      if (k + 1 < p.size()) {
        const double dt = p[k + 1].time_from_start - p[k].time_from_start;
        const double fd = (p[k + 1].positions[i] - p[k].positions[i]) / dt;
        out.fd_velocity = std::max(out.fd_velocity, std::abs(fd) - v[j]);
      }
      // Second differences over the uniform 1 ms samples (the last interval may be shorter).
      if (k >= 1 && k + 2 < p.size()) {
        const double dt = p[k + 1].time_from_start - p[k].time_from_start;
        const double fdd = (p[k + 1].positions[i] - 2.0 * p[k].positions[i] + p[k - 1].positions[i]) / (dt * dt);
        out.fd_acceleration = std::max(out.fd_acceleration, std::abs(fdd) - a[j]);
      }
    }
  }
  return out;
}

void expect_within_limits(const JointTrajectory& trajectory, const VectorXd& v, const VectorXd& a) {
  const Violations w = check(trajectory, v, a);
  EXPECT_LE(w.velocity, kRelative);
  EXPECT_LE(w.acceleration, kRelative);
  EXPECT_LE(w.fd_velocity, kRelative * v.maxCoeff() + kFiniteVelocity);
  EXPECT_LE(w.fd_acceleration, kRelative * a.maxCoeff() + kFiniteAcceleration);
}

void expect_rest_at_ends(const JointTrajectory& trajectory, const std::vector<VectorXd>& w) {
  ASSERT_FALSE(trajectory.points.empty());
  const auto& first = trajectory.points.front();
  const auto& last = trajectory.points.back();
  EXPECT_EQ(first.time_from_start, 0.0);
  for (std::size_t i = 0; i < first.positions.size(); ++i) {
    const auto j = static_cast<Eigen::Index>(i);
    EXPECT_EQ(first.positions[i], w.front()[j]);
    EXPECT_EQ(last.positions[i], w.back()[j]);
    EXPECT_EQ(first.velocities[i], 0.0);
    EXPECT_EQ(last.velocities[i], 0.0);
  }
}

double distance_to_segment(const VectorXd& x, const VectorXd& p, const VectorXd& q) {
  const VectorXd d = q - p;
  const double t = std::clamp((x - p).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (x - (p + t * d)).norm();
}

// Dense samples (10 us) of the trajectory: the closest to every waypoint is within the max
// deviation (plus 10 us of motion), and every sample lies within it of the waypoint polyline.
void expect_within_deviation(const TimeOptimalTrajectory& trajectory, const std::vector<VectorXd>& w,
                             double max_deviation, const VectorXd& v) {
  constexpr double kDt = 1e-5;
  const double slack = kDt * v.norm() + 1e-9;
  std::vector<double> closest(w.size(), std::numeric_limits<double>::infinity());
  double off_polyline = 0.0;
  for (double t = 0.0; t <= trajectory.duration() + kDt; t += kDt) {
    const VectorXd x = trajectory.sample(t).position;
    for (std::size_t i = 0; i < w.size(); ++i) {
      closest[i] = std::min(closest[i], (x - w[i]).norm());
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < w.size(); ++i) {
      nearest = std::min(nearest, distance_to_segment(x, w[i - 1], w[i]));
    }
    off_polyline = std::max(off_polyline, nearest);
  }
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_LE(closest[i], max_deviation + slack) << "waypoint " << i;
  }
  EXPECT_LE(off_polyline, max_deviation + 1e-9);
}

std::vector<VectorXd> random_panda_path(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const VectorXd lo = panda_lower();
  const VectorXd hi = panda_upper();
  std::vector<VectorXd> w;
  for (int k = 0; k < count; ++k) {
    VectorXd q(7);
    for (Eigen::Index i = 0; i < 7; ++i) {
      q[i] = lo[i] + unit(rng) * (hi[i] - lo[i]);
    }
    w.push_back(q);
  }
  return w;
}

// A reference for 2-D paths written apart from the library: the same blends (an arc tangent to
// both lines, reaching min(half of either line, d sin(a/2) / (1 - cos(a/2))) from the corner), and
// the fastest profile on them from a dense forward and backward pass over s in 1e-5 rad steps,
// each step clipped to the velocity and acceleration limit curves.
struct PlanarPiece {
  bool arc{false};
  Eigen::Vector2d origin{Eigen::Vector2d::Zero()};  // line start or arc centre
  Eigen::Vector2d direction{Eigen::Vector2d::Zero()};
  double radius{0.0};
  double phase{0.0};  // angle of the arc start seen from the centre
  double turn{1.0};   // +1 left, -1 right
  double length{0.0};

  void derivatives(double s, Eigen::Vector2d& d1, Eigen::Vector2d& d2) const {
    if (!arc) {
      d1 = direction;
      d2.setZero();
      return;
    }
    const double angle = phase + turn * s / radius;
    d1 = turn * Eigen::Vector2d(-std::sin(angle), std::cos(angle));
    d2 = -Eigen::Vector2d(std::cos(angle), std::sin(angle)) / radius;
  }
};

std::vector<PlanarPiece> planar_path(const std::vector<VectorXd>& w, double deviation) {
  std::vector<PlanarPiece> out;
  Eigen::Vector2d current = w.front();
  const auto line = [&](const Eigen::Vector2d& to) {
    PlanarPiece piece;
    piece.origin = current;
    piece.length = (to - current).norm();
    piece.direction = (to - current) / piece.length;
    if (piece.length > 1e-12) {
      out.push_back(piece);
    }
    current = to;
  };
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    const Eigen::Vector2d in = w[i] - w[i - 1];
    const Eigen::Vector2d outgoing = w[i + 1] - w[i];
    const Eigen::Vector2d y_in = in.normalized();
    const Eigen::Vector2d y_out = outgoing.normalized();
    const double angle = std::acos(y_in.dot(y_out));
    const double reach =
        std::min({in.norm() / 2, outgoing.norm() / 2, deviation * std::sin(angle / 2) / (1 - std::cos(angle / 2))});
    PlanarPiece arc;
    arc.arc = true;
    arc.radius = reach / std::tan(angle / 2);
    arc.turn = y_in.x() * y_out.y() - y_in.y() * y_out.x() > 0 ? 1.0 : -1.0;
    const Eigen::Vector2d start = Eigen::Vector2d(w[i]) - reach * y_in;
    line(start);
    arc.origin = start + arc.turn * arc.radius * Eigen::Vector2d(-y_in.y(), y_in.x());
    arc.phase = std::atan2(start.y() - arc.origin.y(), start.x() - arc.origin.x());
    arc.length = angle * arc.radius;
    out.push_back(arc);
    current = Eigen::Vector2d(w[i]) + reach * y_out;
  }
  line(w.back());
  return out;
}

double planar_reference_time(const std::vector<PlanarPiece>& path, const VectorXd& v, const VectorXd& a) {
  std::vector<double> step;  // ds to the next point
  std::vector<Eigen::Vector2d> d1s;
  std::vector<Eigen::Vector2d> d2s;
  for (const PlanarPiece& piece : path) {
    const int n = std::max(2, static_cast<int>(std::ceil(piece.length / 1e-5)));
    for (int j = 0; j < n; ++j) {
      Eigen::Vector2d d1;
      Eigen::Vector2d d2;
      piece.derivatives(piece.length * j / n, d1, d2);
      d1s.push_back(d1);
      d2s.push_back(d2);
      step.push_back(piece.length / n);
    }
  }
  d1s.push_back(d1s.back());
  d2s.push_back(Eigen::Vector2d::Zero());
  const std::size_t m = d1s.size();
  const auto bounds = [&](std::size_t k, double u, double& lo, double& hi) {
    lo = -std::numeric_limits<double>::infinity();
    hi = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 2; ++i) {
      if (std::abs(d1s[k][i]) > 1e-12) {
        const double centre = -d2s[k][i] * u / d1s[k][i];
        lo = std::max(lo, centre - a[i] / std::abs(d1s[k][i]));
        hi = std::min(hi, centre + a[i] / std::abs(d1s[k][i]));
      }
    }
  };
  std::vector<double> limit(m, std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < m; ++k) {
    const Eigen::Vector2d& d1 = d1s[k];
    const Eigen::Vector2d& d2 = d2s[k];
    for (int i = 0; i < 2; ++i) {
      if (std::abs(d1[i]) > 1e-12) {
        limit[k] = std::min(limit[k], v[i] * v[i] / (d1[i] * d1[i]));
      } else if (d2[i] != 0.0) {
        limit[k] = std::min(limit[k], a[i] / std::abs(d2[i]));
      }
    }
    if (std::abs(d1[0]) > 1e-12 && std::abs(d1[1]) > 1e-12) {
      const double dk = std::abs(d2[0] / d1[0] - d2[1] / d1[1]);
      if (dk > 0.0) {
        limit[k] = std::min(limit[k], (a[0] / std::abs(d1[0]) + a[1] / std::abs(d1[1])) / dk);
      }
    }
  }
  std::vector<double> u(m, 0.0);
  double lo = 0.0;
  double hi = 0.0;
  for (std::size_t k = 0; k + 1 < m; ++k) {
    bounds(k, u[k], lo, hi);
    u[k + 1] = std::min(limit[k + 1], std::max(0.0, u[k] + 2 * step[k] * hi));
  }
  u[m - 1] = 0.0;
  for (std::size_t k = m - 1; k > 0; --k) {
    bounds(k, u[k], lo, hi);
    u[k - 1] = std::min(u[k - 1], u[k] - 2 * step[k - 1] * lo);
  }
  double t = 0.0;
  for (std::size_t k = 0; k + 1 < m; ++k) {
    t += 2 * step[k] / (std::sqrt(u[k]) + std::sqrt(u[k + 1]));
  }
  return t;
}

TEST(TimeParameterization, StraightLineTakesTheAnalyticTrapezoidTime) {
  VectorXd goal = ready();
  goal << 1.2, 0.3, -0.8, -1.5, 0.9, 2.0, -0.4;
  const std::vector<VectorXd> w{ready(), goal};
  const auto trajectory = parameterize_time_optimal(w, panda_velocity(), panda_acceleration());
  const double expected = line_time(w[0], w[1], panda_velocity(), panda_acceleration());
  EXPECT_NEAR(trajectory.duration(), expected, 1e-9 * expected);
  const JointTrajectory sampled = sample_joint_trajectory(trajectory, names(7));
  expect_within_limits(sampled, panda_velocity(), panda_acceleration());
  expect_rest_at_ends(sampled, w);
  EXPECT_NEAR(sampled.points.back().time_from_start, expected, 1e-9 * expected);
  EXPECT_EQ(sampled.points.size(), static_cast<std::size_t>(std::ceil(expected / 0.001 - 1e-9)) + 1);
}

TEST(TimeParameterization, ShortStraightLineIsBangBang) {
  VectorXd goal = ready();
  goal[1] += 0.05;
  goal[3] -= 0.02;
  const std::vector<VectorXd> w{ready(), goal};
  const auto trajectory = parameterize_time_optimal(w, panda_velocity(), panda_acceleration());
  // Joint 2 sets the acceleration (1.875 rad/s^2 over 0.05 rad of it), never reaching 2.175 rad/s.
  const double length = (goal - ready()).norm();
  const double a_path = 1.875 * length / 0.05;
  EXPECT_NEAR(trajectory.duration(), 2.0 * std::sqrt(length / a_path), 1e-12);
  const TrajectoryState middle = trajectory.sample(0.5 * trajectory.duration());
  EXPECT_NEAR(middle.velocity[1], std::sqrt(1.875 * 0.05), 1e-9);
  expect_within_limits(sample_joint_trajectory(trajectory, names(7)), panda_velocity(), panda_acceleration());
}

TEST(TimeParameterization, ScalingFactorsScaleTheLimits) {
  VectorXd goal = ready();
  goal << -1.0, 0.5, 1.0, -2.0, -1.5, 1.0, 2.0;
  const std::vector<VectorXd> w{ready(), goal};
  TimeParameterizationOptions options;
  options.velocity_scaling = 0.5;
  options.acceleration_scaling = 0.25;
  const VectorXd v = 0.5 * panda_velocity();
  const VectorXd a = 0.25 * panda_acceleration();
  const auto trajectory = parameterize_time_optimal(w, panda_velocity(), panda_acceleration(), options);
  const double expected = line_time(w[0], w[1], v, a);
  EXPECT_NEAR(trajectory.duration(), expected, 1e-9 * expected);
  EXPECT_GT(trajectory.duration(), line_time(w[0], w[1], panda_velocity(), panda_acceleration()) * 1.5);
  const JointTrajectory sampled = sample_joint_trajectory(trajectory, names(7));
  expect_within_limits(sampled, v, a);
  // The scaled acceleration limit is reached: the scaled limits are the ones in force.
  const Violations reached = check(sampled, v, a);
  EXPECT_GT(reached.acceleration, -1e-6);
}

TEST(TimeParameterization, CornersAreBlendedWithinTheMaxDeviation) {
  VectorXd b = ready();
  b[0] += 0.8;
  VectorXd c = b;
  c[1] += 0.6;
  c[3] += 0.3;
  VectorXd d = c;
  d[0] -= 0.5;
  d[5] -= 0.7;
  const std::vector<VectorXd> w{ready(), b, c, d};
  for (const double deviation : {0.01, 0.1}) {
    TimeParameterizationOptions options;
    options.max_deviation = deviation;
    const auto trajectory = parameterize_time_optimal(w, panda_velocity(), panda_acceleration(), options);
    const JointTrajectory sampled = sample_joint_trajectory(trajectory, names(7));
    expect_within_limits(sampled, panda_velocity(), panda_acceleration());
    expect_rest_at_ends(sampled, w);
    expect_within_deviation(trajectory, w, deviation, panda_velocity());
    EXPECT_LT(trajectory.duration(), stop_and_go_time(w, panda_velocity(), panda_acceleration()));
  }
}

TEST(TimeParameterization, ZeroDeviationStopsAtEveryCorner) {
  VectorXd b = ready();
  b[0] += 0.8;
  VectorXd c = b;
  c[1] += 0.6;
  const std::vector<VectorXd> w{ready(), b, c};
  TimeParameterizationOptions options;
  options.max_deviation = 0.0;
  const auto trajectory = parameterize_time_optimal(w, panda_velocity(), panda_acceleration(), options);
  const double expected = stop_and_go_time(w, panda_velocity(), panda_acceleration());
  EXPECT_NEAR(trajectory.duration(), expected, 1e-9 * expected);
  const JointTrajectory sampled = sample_joint_trajectory(trajectory, names(7));
  expect_within_limits(sampled, panda_velocity(), panda_acceleration());
  expect_rest_at_ends(sampled, w);
}

TEST(TimeParameterization, ReversalStopsAtTheTurningWaypoint) {
  VectorXd b = ready();
  b[0] += 0.8;
  b[2] -= 0.3;
  const std::vector<VectorXd> w{ready(), b, ready()};
  const auto trajectory = parameterize_time_optimal(w, panda_velocity(), panda_acceleration());
  const double half = line_time(w[0], w[1], panda_velocity(), panda_acceleration());
  EXPECT_NEAR(trajectory.duration(), 2.0 * half, 1e-9);
  const TrajectoryState turn = trajectory.sample(half);
  EXPECT_LT((turn.position - b).norm(), 1e-12);
  EXPECT_LT(turn.velocity.norm(), 1e-9);
  expect_within_limits(sample_joint_trajectory(trajectory, names(7)), panda_velocity(), panda_acceleration());
}

// Bang-bang: at every sample some joint is at its velocity or acceleration limit (to the 1 %
// the stepping on blends may leave), which is what makes the trajectory time-optimal.
TEST(TimeParameterization, SomeLimitIsActiveAtEverySample) {
  VectorXd v(2);
  v << 1.0, 1.5;
  VectorXd a(2);
  a << 2.0, 1.0;
  VectorXd p0(2);
  VectorXd p1(2);
  VectorXd p2(2);
  VectorXd p3(2);
  p0 << 0.0, 0.0;
  p1 << 1.0, 0.2;
  p2 << 1.3, 1.5;
  p3 << 0.2, 1.9;
  const std::vector<VectorXd> w{p0, p1, p2, p3};
  for (const double deviation : {0.01, 0.05, 0.3}) {
    TimeParameterizationOptions options;
    options.max_deviation = deviation;
    const auto trajectory = parameterize_time_optimal(w, v, a, options);
    const JointTrajectory sampled = sample_joint_trajectory(trajectory, names(2));
    expect_within_limits(sampled, v, a);
    expect_within_deviation(trajectory, w, deviation, v);
    double least = std::numeric_limits<double>::infinity();
    for (const auto& point : sampled.points) {
      double active = 0.0;
      for (std::size_t i = 0; i < 2; ++i) {
        const auto j = static_cast<Eigen::Index>(i);
        active = std::max({active, std::abs(point.velocities[i]) / v[j], std::abs(point.accelerations[i]) / a[j]});
      }
      least = std::min(least, active);
    }
    EXPECT_GT(least, 0.99) << "max deviation " << deviation;
    EXPECT_LT(trajectory.duration(), stop_and_go_time(w, v, a));
    EXPECT_GT(trajectory.duration(), lower_bound_time(w, v, a));
    const double reference = planar_reference_time(planar_path(w, deviation), v, a);
    EXPECT_NEAR(trajectory.duration(), reference, 1e-4 * reference) << "max deviation " << deviation;
    std::cout << "max deviation " << deviation << ": " << trajectory.duration() << " s, dense reference " << reference
              << " s, stopping at the corners " << stop_and_go_time(w, v, a) << " s\n";
  }
}

TEST(TimeParameterization, RandomPandaPathsSucceedWithinLimits) {
  std::mt19937 rng(20240607);
  std::uniform_int_distribution<int> count(2, 8);
  const VectorXd v = panda_velocity();
  const VectorXd a = panda_acceleration();
  double worst_velocity = -1.0;
  double worst_acceleration = -1.0;
  double worst_vs_stopping = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const std::vector<VectorXd> w = random_panda_path(rng, count(rng));
    const auto trajectory = parameterize_time_optimal(w, v, a);
    const JointTrajectory sampled = sample_joint_trajectory(trajectory, names(7));
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_within_limits(sampled, v, a);
    expect_rest_at_ends(sampled, w);
    // Blends of 0.01 rad at sharp corners can take a little longer than stopping there (an arc
    // of a few mrad radius is slow when it turns the motion onto a joint of low acceleration).
    EXPECT_LE(trajectory.duration(), 1.02 * stop_and_go_time(w, v, a));
    worst_vs_stopping = std::max(worst_vs_stopping, trajectory.duration() / stop_and_go_time(w, v, a));
    EXPECT_GE(trajectory.duration(), lower_bound_time(w, v, a) - 1e-9);
    const Violations worst = check(sampled, v, a);
    worst_velocity = std::max(worst_velocity, worst.velocity);
    worst_acceleration = std::max(worst_acceleration, worst.acceleration);
  }
  RecordProperty("worst_velocity_excess", std::to_string(worst_velocity));
  RecordProperty("worst_acceleration_excess", std::to_string(worst_acceleration));
  std::cout << "worst relative excess: velocity " << worst_velocity << ", acceleration " << worst_acceleration
            << "; duration / stopping at every waypoint at most " << worst_vs_stopping << "\n";
}

TEST(TimeParameterization, OneWaypointOrEqualWaypointsTakeNoTime) {
  const auto single = parameterize_time_optimal({ready()}, panda_velocity(), panda_acceleration());
  EXPECT_EQ(single.duration(), 0.0);
  const JointTrajectory sampled = sample_joint_trajectory(single, names(7));
  ASSERT_EQ(sampled.points.size(), 1U);
  expect_rest_at_ends(sampled, {ready()});
  const auto equal = parameterize_time_optimal({ready(), ready(), ready()}, panda_velocity(), panda_acceleration());
  EXPECT_EQ(equal.duration(), 0.0);
  EXPECT_EQ(equal.sample(1.0).position, ready());
  EXPECT_EQ(equal.sample(1.0).velocity, VectorXd::Zero(7));
}

TEST(TimeParameterization, RepeatedWaypointsAreOne) {
  VectorXd b = ready();
  b[0] += 0.5;
  const auto repeated = parameterize_time_optimal({ready(), ready(), b, b}, panda_velocity(), panda_acceleration());
  EXPECT_NEAR(repeated.duration(), line_time(ready(), b, panda_velocity(), panda_acceleration()), 1e-12);
}

TEST(TimeParameterization, BadInputIsInvalidInput) {
  const VectorXd v = panda_velocity();
  const VectorXd a = panda_acceleration();
  VectorXd nan_point = ready();
  nan_point[2] = std::nan("");
  VectorXd zero_velocity = v;
  zero_velocity[4] = 0.0;
  VectorXd negative_acceleration = a;
  negative_acceleration[0] = -1.0;
  TimeParameterizationOptions no_speed;
  no_speed.velocity_scaling = 0.0;
  TimeParameterizationOptions too_fast;
  too_fast.acceleration_scaling = 1.5;
  TimeParameterizationOptions negative_deviation;
  negative_deviation.max_deviation = -0.1;
  EXPECT_THROW((void)parameterize_time_optimal({}, v, a), InvalidInputError);
  EXPECT_THROW((void)parameterize_time_optimal({ready(), nan_point}, v, a), InvalidInputError);
  EXPECT_THROW((void)parameterize_time_optimal({ready(), VectorXd::Zero(6)}, v, a), InvalidInputError);
  EXPECT_THROW((void)parameterize_time_optimal({ready()}, v.head(6), a), InvalidInputError);
  EXPECT_THROW((void)parameterize_time_optimal({ready()}, zero_velocity, a), InvalidInputError);
  EXPECT_THROW((void)parameterize_time_optimal({ready()}, v, negative_acceleration), InvalidInputError);
  EXPECT_THROW((void)parameterize_time_optimal({ready()}, v, a, no_speed), InvalidInputError);
  EXPECT_THROW((void)parameterize_time_optimal({ready()}, v, a, too_fast), InvalidInputError);
  EXPECT_THROW((void)parameterize_time_optimal({ready()}, v, a, negative_deviation), InvalidInputError);
  const auto trajectory = parameterize_time_optimal({ready()}, v, a);
  EXPECT_THROW((void)sample_joint_trajectory(trajectory, names(6)), InvalidInputError);
  EXPECT_THROW((void)sample_joint_trajectory(trajectory, names(7), 0.0), InvalidInputError);
}

// A planned MotionBenchMaker path (bookshelf_tall) whose backward pass from a switching point ran
// along the forward profile on the velocity limit: the splice kept the forward nodes after the
// meeting point, so the profile stepped back 0.97 in s and a 1 ms sample jumped 0.34 rad.
TEST(TimeParameterization, BackwardPassAlongTheVelocityLimitKeepsTheProfileMonotone) {
  const std::vector<std::vector<double>> raw{
      {0, -0.785, 0, -2.356, 0, 1.571, 0.785},
      {-0.008686353950081934, -0.5745052588850568, 0.20428978643106765, -2.1606646727237626, -0.21429587905542719,
       1.4921765076682432, 0.513724425035485},
      {0.25398052793177067, -0.5442785385882409, 0.4352623728739299, -2.051320947780005, -0.4580222788226227,
       1.6526388188719319, 0.34156938616187804},
      {0.6082496320963736, -0.6624163278580426, 0.31258960054179674, -1.876229418469673, -0.582152405659743,
       1.8704990916464659, 0.29729947503730647},
      {0.7600163888225101, -0.5985988021089157, -0.047418159351350686, -1.6892836895442995, -0.735809603769455,
       1.8961653429573442, 0.11271726780679506},
      {0.45981170920138104, -0.552060871224416, -0.3261089664844581, -1.501906928981099, -0.8626254013332775,
       1.7530319120397149, 0.021266027329135267},
      {0.1946587822045151, -0.47010321798717397, -0.5595819986988086, -1.7087770298689076, -1.0085892069501616,
       1.532052596627668, -0.05312941996438435},
      {0.27031620635339937, -0.575187768777472, -0.44761178842540233, -1.9092386103488483, -1.2886050228111858,
       1.21980063388796, -0.12095915350400223},
      {0.4754429768107423, -0.6381696635070901, -0.6168904007034313, -1.8508636156541518, -1.4286384015881293,
       1.26788949017348, -0.50822071256595},
      {0.11048808789160752, -0.762833070617935, -0.5356046064591035, -1.8581962980430449, -1.4138257278610573,
       1.109242841728748, -0.7713131697723457},
      {-0.15797054213589679, -0.4941820590113331, -0.41463584993503544, -1.6175386913337615, -1.377173455901042,
       1.0455616664591076, -0.9380716570553982},
      {-0.49787930261277596, -0.586315650655611, -0.6292766025992156, -1.5245409238689818, -1.5433338760174904,
       1.2543746568589835, -0.9445561162544874},
      {-0.837788063089655, -0.6784492422998889, -0.8439173552633957, -1.431543156404202, -1.7094942961339388,
       1.4631876472588594, -0.9510405754535766},
      {-1.1776968235665342, -0.7705828339441668, -1.0585581079275759, -1.3385453889394223, -1.8756547162503872,
       1.6720006376587355, -0.9575250346526658},
      {-1.5176055840434133, -0.8627164255884447, -1.2731988605917561, -1.2455476214746426, -2.0418151363668353,
       1.8808136280586116, -0.9640094938517549},
      {-1.8575143445202924, -0.9548500172327226, -1.4878396132559364, -1.1525498540098627, -2.2079755564832837,
       2.0896266184584875, -0.9704939530508442},
      {-2.1337851006464152, -1.0418037422489848, -1.6636654086149676, -1.1902268349824723, -1.8692754621207697,
       1.9997964375387403, -0.8656510301556872},
      {-2.3066383649936664, -0.7870318896079154, -1.4303148833144304, -1.114262512119716, -1.6551590482409262,
       1.7781864551654953, -0.8598905510030107},
      {-2.307038542426375, -0.7864420601574779, -1.4297746469787813, -1.114086644988624, -1.654663341335241,
       1.7776733996895482, -0.8598772147564133},
      {-2.297195128690409, -1.0932355725399563, -1.767663741820239, -1.2125122067810585, -1.6689394124629664,
       1.9466632265209531, -0.8036380063715461},
      {-2.308244206461838, -1.1217744288065412, -1.8793821706990346, -1.1191077591867578, -2.000647900309466,
       2.2067237381162466, -1.027682784889672},
      {-2.3393084695258834, -1.0854421888131214, -1.7920761191797498, -1.020732780686109, -2.443494976777869,
       2.3856027264539517, -0.9796851676037628},
      {-2.434978104259746, -1.308506766220258, -1.710263437413322, -1.051287681605044, -2.807387411562861,
       2.55669087591513, -0.8321258932483901}};
  std::vector<VectorXd> w;
  for (const auto& r : raw) w.push_back(Eigen::Map<const VectorXd>(r.data(), 7));
  const auto trajectory = parameterize_time_optimal(w, panda_velocity(), panda_acceleration());
  const auto sampled = sample_joint_trajectory(trajectory, names(7));
  expect_within_limits(sampled, panda_velocity(), panda_acceleration());
  expect_rest_at_ends(sampled, w);
}

}  // namespace
}  // namespace showme::planner
