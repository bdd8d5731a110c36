// Inverse kinematics of the Panda: FK(IK(T)) = T on random reachable poses, never a state outside
// the limits, distinct solutions ranked by distance or a caller's cost, budgets, bad input.
#include "showme/planner/inverse_kinematics.hpp"

#include "panda_states.hpp"
#include "showme/core/error.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace showme::planner {
namespace {

using testing::random_state;
using testing::ready;

constexpr double kPi = std::numbers::pi;

double position_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

double orientation_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle();
}

#if defined(__SANITIZE_ADDRESS__)
constexpr int kRoundTrips = 1000;  // the sanitizers slow the solver about tenfold
#else
constexpr int kRoundTrips = 10000;
#endif

class PandaIk : public ::testing::Test {
 protected:
  RobotModel model_{RobotModel::panda()};
  InverseKinematics ik_{model_};
};

TEST_F(PandaIk, RecoversRandomReachablePosesWithinTolerance) {
  std::mt19937_64 rng(2024);
  int solved = 0;
  int outside_limits = 0;
  double worst_position = 0.0;
  double worst_orientation = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int n = 0; n < kRoundTrips; ++n) {
    const Eigen::Isometry3d target = model_.tip_pose(random_state(model_, rng));
    const std::optional<Eigen::VectorXd> q = ik_.solve(target, ready());
    if (!q) continue;
    ++solved;
    if (!model_.within_limits(*q)) ++outside_limits;
    const Eigen::Isometry3d reached = model_.tip_pose(*q);
    worst_position = std::max(worst_position, position_error(reached, target));
    worst_orientation = std::max(worst_orientation, orientation_error(reached, target));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double rate = static_cast<double>(solved) / kRoundTrips;
  std::printf("IK round trips: %d/%d solved (%.3f %%), %.1f us per solve, worst %.2e m %.2e rad\n", solved, kRoundTrips,
              100.0 * rate, 1e6 * seconds / kRoundTrips, worst_position, worst_orientation);
  RecordProperty("success_rate", std::to_string(rate));
  RecordProperty("microseconds_per_solve", std::to_string(1e6 * seconds / kRoundTrips));
  EXPECT_GE(rate, 0.999);
  EXPECT_EQ(outside_limits, 0);
  EXPECT_LE(worst_position, 1e-6);
  EXPECT_LE(worst_orientation, 1e-6);
}

TEST_F(PandaIk, FromANearbySeedTheSolutionIsNearTheSeed) {
  std::mt19937_64 rng(5);
  for (int n = 0; n < 200; ++n) {
    const Eigen::VectorXd truth = random_state(model_, rng);
    Eigen::VectorXd seed = truth;
    for (Eigen::Index i = 0; i < seed.size(); ++i) seed[i] += 0.02 * (i % 2 == 0 ? 1.0 : -1.0);
    const auto q = ik_.solve(model_.tip_pose(truth), seed);
    ASSERT_TRUE(q.has_value());
    EXPECT_TRUE(model_.within_limits(*q));
    EXPECT_LT((*q - truth).norm(), 0.2);
  }
  // At the target itself the seed is the answer.
  const auto q = ik_.solve(model_.tip_pose(ready()), ready());
  ASSERT_TRUE(q.has_value());
  EXPECT_LT((*q - ready()).norm(), 1e-9);
}

TEST_F(PandaIk, ManySolutionsAreDistinctValidAndRankedByDistance) {
  const Eigen::Isometry3d target = model_.tip_pose(ready());
  const auto solutions = ik_.solve_many(target, ready(), 8);
  ASSERT_EQ(solutions.size(), 8U);
  EXPECT_LT(solutions.front().distance, 1e-9);
  for (std::size_t i = 0; i < solutions.size(); ++i) {
    const auto& s = solutions[i];
    EXPECT_TRUE(model_.within_limits(s.q));
    EXPECT_LE(position_error(model_.tip_pose(s.q), target), 1e-6);
    EXPECT_LE(orientation_error(model_.tip_pose(s.q), target), 1e-6);
    EXPECT_NEAR(s.distance, (s.q - ready()).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(s.cost, s.distance);
    if (i > 0) {
      EXPECT_GE(s.cost, solutions[i - 1].cost);
    }
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((s.q - solutions[j].q).norm(), ik_.options().distinct_distance);
  }
}

TEST_F(PandaIk, ACostRanksAndRefusesSolutions) {
  const Eigen::Isometry3d target = model_.tip_pose(ready());
  // Refuse every solution with the elbow joint 7 below zero; rank by joint 1, highest first.
  const IkCost cost = [](const Eigen::VectorXd& q, double) -> std::optional<double> {
    if (q[6] < 0.0) return std::nullopt;
    return -q[0];
  };
  const auto solutions = ik_.solve_many(target, ready(), 5, cost);
  ASSERT_FALSE(solutions.empty());
  for (std::size_t i = 0; i < solutions.size(); ++i) {
    EXPECT_GE(solutions[i].q[6], 0.0);
    EXPECT_DOUBLE_EQ(solutions[i].cost, -solutions[i].q[0]);
    if (i > 0) {
      EXPECT_GE(solutions[i].cost, solutions[i - 1].cost);
    }
  }
  const IkCost refuse_all = [](const Eigen::VectorXd&, double) -> std::optional<double> { return std::nullopt; };
  EXPECT_FALSE(ik_.solve(target, ready(), refuse_all).has_value());
}

TEST_F(PandaIk, UnreachableTargetsGiveNothingWithinTheBudget) {
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.5, 0.0, 0.5);
  auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(ik_.solve(far, ready()).has_value());
  EXPECT_TRUE(ik_.solve_many(far, ready(), 3).empty());
  const double attempts_only = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 2;
  std::printf("unreachable target: %.2f ms per call with the default %zu attempts\n", 1e3 * attempts_only,
              ik_.options().max_attempts);

  IkOptions timed;
  timed.max_attempts = 1000000;
  timed.timeout_seconds = 0.02;
  const InverseKinematics budgeted(model_, timed);
  start = std::chrono::steady_clock::now();
  EXPECT_FALSE(budgeted.solve(far, ready()).has_value());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
}

TEST_F(PandaIk, NeverLeavesTheLimitsEvenFromASeedOutsideThem) {
  std::mt19937_64 rng(99);
  Eigen::VectorXd outside = ready();
  outside[3] = 0.5;   // joint 4 beyond its upper limit of -0.0698
  outside[5] = -1.0;  // joint 6 below -0.0175
  for (int n = 0; n < 300; ++n) {
    // Targets near the limits: states with some joints at a limit.
    Eigen::VectorXd truth = random_state(model_, rng);
    for (std::size_t i = 0; i < 7; i += 2) {
      truth[static_cast<Eigen::Index>(i)] = (n + i) % 2 == 0 ? model_.limits()[i].lower : model_.limits()[i].upper;
    }
    const auto q = ik_.solve(model_.tip_pose(truth), n % 2 == 0 ? outside : ready());
    if (q) {
      EXPECT_TRUE(model_.within_limits(*q)) << q->transpose();
    }
  }
}

TEST_F(PandaIk, IsDeterministic) {
  std::mt19937_64 rng(3);
  for (int n = 0; n < 20; ++n) {
    const Eigen::Isometry3d target = model_.tip_pose(random_state(model_, rng));
    const auto a = ik_.solve_many(target, ready(), 3);
    const auto b = ik_.solve_many(target, ready(), 3);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].q, b[i].q);
  }
}

TEST_F(PandaIk, RefusesABadSeedOrTarget) {
  const Eigen::Isometry3d target = model_.tip_pose(ready());
  EXPECT_THROW((void)ik_.solve(target, Eigen::VectorXd::Zero(6)), InvalidInputError);
  Eigen::VectorXd nan_seed = ready();
  nan_seed[2] = std::nan("");
  EXPECT_THROW((void)ik_.solve(target, nan_seed), InvalidInputError);
  Eigen::Isometry3d bad = target;
  bad.translation().x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)ik_.solve(bad, ready()), InvalidInputError);
  EXPECT_TRUE(ik_.solve_many(target, ready(), 0).empty());
}

}  // namespace
}  // namespace showme::planner
