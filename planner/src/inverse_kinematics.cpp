// Levenberg-Marquardt inverse kinematics with joint-limit clamping and seeded random restarts.
#include "showme/planner/inverse_kinematics.hpp"

#include "showme/core/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <utility>

namespace showme::planner {

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

constexpr double kInitialDamping = 1e-2;
constexpr double kMinDamping = 1e-12;
constexpr double kMaxDamping = 1e4;  // beyond it a descent is stuck (at a limit or a local minimum)
constexpr std::size_t kPolishSteps = 2;

// Position error and the rotation vector taking the current orientation to the target's, both in
// the base frame, as the geometric Jacobian maps joint velocities.
Vector6 pose_error(const Eigen::Isometry3d& target, const Eigen::Quaterniond& target_rotation,
                   const Eigen::Isometry3d& current) {
  Vector6 error;
  error.head<3>() = target.translation() - current.translation();
  Eigen::Quaterniond delta = target_rotation * Eigen::Quaterniond(current.linear()).conjugate();
  if (delta.w() < 0.0) delta.coeffs() = -delta.coeffs();
  const double sine = delta.vec().norm();
  if (sine < 1e-12) {
    error.tail<3>() = 2.0 * delta.vec();
  } else {
    error.tail<3>() = delta.vec() * (2.0 * std::atan2(sine, delta.w()) / sine);
  }
  return error;
}

struct Descent {
  const RobotModel& model;
  const Eigen::Isometry3d& target;
  Eigen::Quaterniond target_rotation;
  const Eigen::VectorXd& lower;
  const Eigen::VectorXd& upper;
  const IkOptions& options;
  // Scratch, sized once per call.
  Eigen::VectorXd trial;
  Eigen::VectorXd step;
  Jacobian jacobian;
  Jacobian trial_jacobian;
  Jacobian reduced_jacobian;

  [[nodiscard]] bool converged(const Vector6& error) const {
    return error.head<3>().norm() <= options.position_tolerance &&
           error.tail<3>().norm() <= options.orientation_tolerance;
  }

  // The damped least-squares step. A joint at a limit that the step would push beyond it is
  // taken out (its column zeroed) and the step solved again, so the other joints do the work
  // instead of the clamp stalling the descent at a solution on a limit.
  void solve_step(const Eigen::VectorXd& q, const Vector6& error, double damping) {
    const Jacobian* active = &jacobian;
    for (int pass = 0; pass < 3; ++pass) {
      Matrix6 normal = *active * active->transpose();
      normal.diagonal().array() += damping;
      const Vector6 y = normal.llt().solve(error);
      step.noalias() = active->transpose() * y;
      bool blocked = false;
      for (Eigen::Index i = 0; i < q.size(); ++i) {
        const bool at_upper = q[i] >= upper[i] && step[i] > 0.0;
        const bool at_lower = q[i] <= lower[i] && step[i] < 0.0;
        if (!at_upper && !at_lower) continue;
        if (!blocked && active == &jacobian) {
          reduced_jacobian = jacobian;
          active = &reduced_jacobian;
        }
        if (!reduced_jacobian.col(i).isZero(0.0)) {
          reduced_jacobian.col(i).setZero();
          blocked = true;
        }
      }
      if (!blocked) return;
    }
  }

  // Descends from q (within the limits) and leaves q at the last accepted iterate.
  bool run(Eigen::VectorXd& q) {
    Eigen::Isometry3d pose;
    model.tip_pose_and_jacobian(q, pose, jacobian);
    Vector6 error = pose_error(target, target_rotation, pose);
    double squared = error.squaredNorm();
    double damping = kInitialDamping;
    std::size_t polish = 0;
    for (std::size_t iteration = 0; iteration < options.max_iterations; ++iteration) {
      // Within tolerance, a Gauss-Newton step or two more take the error far below it for free.
      if (converged(error) && (polish++ == kPolishSteps || squared < 1e-24)) return true;
      solve_step(q, error, damping);
      trial = (q + step).cwiseMax(lower).cwiseMin(upper);
      Eigen::Isometry3d trial_pose;
      model.tip_pose_and_jacobian(trial, trial_pose, trial_jacobian);
      const Vector6 trial_error = pose_error(target, target_rotation, trial_pose);
      const double trial_squared = trial_error.squaredNorm();
      if (trial_squared < squared) {
        q.swap(trial);
        jacobian.swap(trial_jacobian);
        error = trial_error;
        squared = trial_squared;
        damping = std::max(damping * 0.1, kMinDamping);
      } else {
        damping *= 10.0;
        if (damping > kMaxDamping) break;
      }
    }
    return converged(error);
  }
};

}  // namespace

InverseKinematics::InverseKinematics(RobotModel model, IkOptions options)
    : model_(std::move(model)), options_(options) {}

std::optional<Eigen::VectorXd> InverseKinematics::solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                                        const IkCost& cost) const {
  auto solutions = solve_many(target, seed, 1, cost);
  if (solutions.empty()) return std::nullopt;
  return std::move(solutions.front().q);
}

std::vector<IkSolution> InverseKinematics::solve_many(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                                      std::size_t max_solutions, const IkCost& cost) const {
  const auto n = static_cast<Eigen::Index>(model_.dof());
  if (seed.size() != n) {
    throw InvalidInputError(fmt::format("inverse kinematics: a seed of {} joint positions for {} joints of {}",
                                        seed.size(), n, model_.urdf_path().string()));
  }
  if (!seed.allFinite()) throw InvalidInputError("inverse kinematics: a seed with a non-finite joint position");
  if (!target.matrix().allFinite()) throw InvalidInputError("inverse kinematics: a non-finite target pose");
  std::vector<IkSolution> solutions;
  if (max_solutions == 0) return solutions;

  Eigen::VectorXd lower(n);
  Eigen::VectorXd upper(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    lower[i] = model_.limits()[static_cast<std::size_t>(i)].lower;
    upper[i] = model_.limits()[static_cast<std::size_t>(i)].upper;
  }
  // Random starts over the limits; a joint without limits over one turn.
  const Eigen::VectorXd sample_lower = lower.cwiseMax(-std::numbers::pi);
  const Eigen::VectorXd sample_upper = upper.cwiseMin(std::numbers::pi);

  Descent descent{model_,
                  target,
                  Eigen::Quaterniond(target.linear()).normalized(),
                  lower,
                  upper,
                  options_,
                  Eigen::VectorXd(n),
                  Eigen::VectorXd(n),
                  Jacobian(6, n),
                  Jacobian(6, n),
                  Jacobian(6, n)};
  std::mt19937_64 rng(options_.random_seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto start = std::chrono::steady_clock::now();
  std::vector<Eigen::VectorXd> seen;  // found solutions, kept or refused
  Eigen::VectorXd q(n);
  for (std::size_t attempt = 0; attempt < options_.max_attempts && solutions.size() < max_solutions; ++attempt) {
    if (attempt > 0 && options_.timeout_seconds > 0.0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > options_.timeout_seconds) {
      break;
    }
    if (attempt == 0) {
      q = seed.cwiseMax(lower).cwiseMin(upper);
    } else {
      for (Eigen::Index i = 0; i < n; ++i) q[i] = sample_lower[i] + unit(rng) * (sample_upper[i] - sample_lower[i]);
    }
    if (!descent.run(q) || !model_.within_limits(q)) continue;
    const bool known = std::any_of(seen.begin(), seen.end(), [&](const Eigen::VectorXd& other) {
      return (other - q).norm() < options_.distinct_distance;
    });
    if (known) continue;
    seen.push_back(q);
    IkSolution solution{q, (q - seed).norm(), 0.0};
    solution.cost = solution.distance;
    if (cost) {
      const std::optional<double> value = cost(q, solution.distance);
      if (!value) continue;
      solution.cost = *value;
    }
    solutions.push_back(std::move(solution));
  }
  std::stable_sort(solutions.begin(), solutions.end(),
                   [](const IkSolution& a, const IkSolution& b) { return a.cost < b.cost; });
  return solutions;
}

}  // namespace showme::planner
