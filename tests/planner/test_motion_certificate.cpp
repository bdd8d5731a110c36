// Certified motions (CollisionWorld::clearance_within, motion_bound, motion_free, path_free): the
// bound holds for every point of every shape, a state inside a clearance ball is free on
// MotionBenchMaker's scenes, and motions the certificate accepts have no colliding sample however
// densely sampled, while a motion through an obstacle is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "panda_states.hpp"
#include "showme/planner/collision_world.hpp"
#include "showme/planner/motion_bench_maker.hpp"

namespace showme::planner {
namespace {

namespace fs = std::filesystem;
using testing::random_state;
using testing::ready;

const fs::path kProblems = fs::path(SHOWME_BENCHMARKS_DIR) / "motionbenchmaker-panda";

using testing::panda;
using testing::panda_self_collision;

// The corners of a shape's bounding cube in its own frame: points at most its bounding radius
// from its origin, as the levers assume.
std::vector<Eigen::Vector3d> probe_points(const CollisionShape& shape) {
  const double r = shape.kind == CollisionShape::Kind::kBox ? 0.5 * shape.size.norm() / std::sqrt(3.0)
                   : shape.kind == CollisionShape::Kind::kSphere
                       ? shape.size[0] / std::sqrt(3.0)
                       : (shape.size[0] + 0.5 * shape.size[1]) / std::sqrt(3.0);
  std::vector<Eigen::Vector3d> points{Eigen::Vector3d::Zero()};
  for (int i = 0; i < 8; ++i) points.emplace_back((i & 1 ? r : -r), (i & 2 ? r : -r), (i & 4 ? r : -r));
  return points;
}

TEST(MotionCertificate, ClearanceWithinAgreesWithFclsDistancesAndNeverExceedsThem) {
  if (!fs::is_directory(kProblems)) GTEST_SKIP() << kProblems << " not found";
  std::mt19937_64 rng(3);
  std::size_t compared = 0;
  double worst_below = 0.0;
  for (const char* scenario : {"box_panda", "table_pick_panda", "bookshelf_small_panda"}) {
    const auto problems = read_benchmark_scenario(kProblems / scenario);
    CollisionWorld world(panda(), panda_self_collision());
    world.set_objects(problems.front().scene.objects);
    world.allow(problems.front().scene.allowed_collisions);
    for (int trial = 0; trial < 3000; ++trial) {
      const Eigen::VectorXd q = random_state(panda(), rng);
      const double exact = world.clearance(q, 0.065);  // FCL over every checked pair
      if (!(exact > 2e-4 && exact < 0.03)) continue;
      const double bound = world.clearance_within(q, 0.05, 0.065);
      ++compared;
      // Never above FCL's distance less the tolerance, and below it by no more than the searches allow.
      ASSERT_LE(bound, exact - 1e-4 + 1e-9) << scenario;
      worst_below = std::max(worst_below, exact - 1e-4 - bound);
    }
  }
  EXPECT_GT(compared, 100u);
  EXPECT_LT(worst_below, 1e-5);
}

TEST(MotionCertificate, BoundCoversEveryShapePointRelativeToTheBaseAndEveryLink) {
  const CollisionWorld world(panda(), panda_self_collision());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> step(-0.3, 0.3);
  const auto& links = panda().links();
  double worst_ratio = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::VectorXd a = random_state(panda(), rng);
    Eigen::VectorXd b = a;
    for (Eigen::Index j = 0; j < b.size(); ++j) b[j] += step(rng);
    const double width = std::uniform_real_distribution<double>(0.0, panda().hand().max_opening())(rng);
    const auto pa = panda().link_poses(a, width);
    const auto pb = panda().link_poses(b, width);
    const double bound = world.motion_bound(a, b);
    for (std::size_t l = 0; l < links.size(); ++l) {
      for (const auto& shape : links[l].shapes) {
        for (const auto& point : probe_points(shape)) {
          const Eigen::Vector3d local = shape.origin * point;
          for (std::size_t frame = 0; frame <= l; ++frame) {  // the base and every link before this one
            const Eigen::Vector3d ya = pa[frame].inverse() * (pa[l] * local);
            const Eigen::Vector3d yb = pb[frame].inverse() * (pb[l] * local);
            worst_ratio = std::max(worst_ratio, (yb - ya).norm() / bound);
          }
        }
      }
    }
  }
  EXPECT_LE(worst_ratio, 1.0);
  std::cout << "largest point motion / bound: " << worst_ratio << "\n";
}

TEST(MotionCertificate, StatesInsideTheClearanceBallAreFreeOnMotionBenchMakerScenes) {
  if (!fs::is_directory(kProblems)) GTEST_SKIP() << kProblems << " not found";
  std::mt19937_64 rng(11);
  std::size_t balls = 0;
  std::size_t probes = 0;
  for (const char* scenario :
       {"bookshelf_small_panda", "bookshelf_tall_panda", "box_panda", "table_pick_panda", "table_under_pick_panda"}) {
    auto problems = read_benchmark_scenario(kProblems / scenario);
    problems.resize(4);
    for (const auto& problem : problems) {
      CollisionWorld world(panda(), panda_self_collision());
      world.set_objects(problem.scene.objects);
      world.allow(problem.scene.allowed_collisions);
      for (int trial = 0; trial < 300; ++trial) {
        // States between the start and goal and random ones: near obstacles as often as not.
        Eigen::VectorXd q =
            trial % 2 == 0 ? Eigen::VectorXd(problem.request.start + std::uniform_real_distribution<double>(0, 1)(rng) *
                                                                         (problem.request.goal - problem.request.start))
                           : random_state(panda(), rng);
        const double c = world.clearance_within(q, 0.05, 0.065);
        if (c <= 0.0) continue;
        ++balls;
        for (int k = 0; k < 20; ++k) {
          Eigen::VectorXd direction(7);
          for (Eigen::Index j = 0; j < 7; ++j) direction[j] = std::normal_distribution<double>()(rng);
          const Eigen::VectorXd probe = q + direction * (0.999 * c / world.motion_bound(q, q + direction));
          ++probes;
          ASSERT_FALSE(world.in_collision(probe, 0.065)) << scenario << " clearance " << c;
        }
      }
    }
  }
  EXPECT_GT(balls, 1000u);
  std::cout << probes << " states on the boundary of " << balls << " clearance balls, none in collision\n";
}

TEST(MotionCertificate, AcceptedMotionsHaveNoCollidingSampleAndObstaclesAreRefused) {
  if (!fs::is_directory(kProblems)) GTEST_SKIP() << kProblems << " not found";
  std::mt19937_64 rng(5);
  std::size_t accepted = 0;
  std::size_t refused = 0;
  for (const char* scenario : {"bookshelf_tall_panda", "box_panda", "table_under_pick_panda"}) {
    auto problems = read_benchmark_scenario(kProblems / scenario);
    problems.resize(3);
    for (const auto& problem : problems) {
      CollisionWorld world(panda(), panda_self_collision());
      world.set_objects(problem.scene.objects);
      world.allow(problem.scene.allowed_collisions);
      const auto valid = world.validity_function(0.065);
      for (int trial = 0; trial < 60; ++trial) {
        const Eigen::VectorXd a = trial % 3 == 0 ? problem.request.start : random_state(panda(), rng);
        Eigen::VectorXd b = a;
        for (Eigen::Index j = 0; j < 7; ++j) b[j] += std::uniform_real_distribution<double>(-0.5, 0.5)(rng);
        b = b.cwiseMax(Eigen::VectorXd::Constant(7, -2.8)).cwiseMin(Eigen::VectorXd::Constant(7, 2.8));
        if (!world.motion_free(a, b, 0.065)) {
          ++refused;
          continue;
        }
        ++accepted;
        for (int k = 0; k <= 2000; ++k) ASSERT_TRUE(valid(a + (b - a) * (k / 2000.0))) << scenario;
      }
    }
  }
  EXPECT_GT(accepted, 30u);
  EXPECT_GT(refused, 30u);
}

// Self pairs count with the levers of the joints between their links only: motions that fold the
// arm onto itself are still refused where they collide and accepted only where every sample is free.
TEST(MotionCertificate, AcceptedMotionsNearSelfContactHaveNoCollidingSample) {
  const CollisionWorld world(panda(), panda_self_collision());
  const auto valid = world.validity_function(0.065);
  std::mt19937_64 rng(13);
  std::size_t accepted = 0;
  std::size_t refused = 0;
  for (int trial = 0; trial < 600 && accepted < 150; ++trial) {
    const Eigen::VectorXd a = random_state(panda(), rng);
    if (!valid(a)) continue;
    Eigen::VectorXd b = a;
    // Large steps of the elbow and the wrist, small ones of the shoulder.
    for (Eigen::Index j = 0; j < 7; ++j) {
      const double reach = j >= 3 ? 1.5 : 0.3;
      b[j] += std::uniform_real_distribution<double>(-reach, reach)(rng);
    }
    b = b.cwiseMax(Eigen::VectorXd::Constant(7, -2.8)).cwiseMin(Eigen::VectorXd::Constant(7, 2.8));
    if (!world.motion_free(a, b, 0.065)) {
      ++refused;
      continue;
    }
    ++accepted;
    for (int k = 0; k <= 2000; ++k) ASSERT_TRUE(valid(a + (b - a) * (k / 2000.0))) << "trial " << trial;
  }
  EXPECT_GT(accepted, 50u);
  EXPECT_GT(refused, 20u);
}

TEST(MotionCertificate, MotionThroughABoxIsRefusedAndDenseSamplesAreCoveredCheaply) {
  CollisionWorld world(panda(), panda_self_collision());
  Eigen::VectorXd a = ready();
  Eigen::VectorXd b = ready();
  a[0] = -1.0;
  b[0] = 1.0;
  ASSERT_TRUE(world.motion_free(a, b));
  // A thin plate across the hand's sweep, 2 mm thick.
  const Eigen::Vector3d tip = panda().tip_pose(ready()).translation();
  world.add_object(
      {"plate", ShapeType::kBox, {0.3, 0.002, 0.3}, Pose::from_isometry(Eigen::Isometry3d(Eigen::Translation3d(tip)))});
  EXPECT_TRUE(world.in_collision(ready()));
  EXPECT_FALSE(world.motion_free(a, b));
  Eigen::VectorXd c = a;
  c[0] = -0.6;
  EXPECT_TRUE(world.motion_free(a, c));
  std::vector<Eigen::VectorXd> dense;
  for (int k = 0; k <= 400; ++k) dense.push_back(a + (c - a) * (k / 400.0));
  EXPECT_TRUE(world.path_free(dense));
  dense.push_back(b);
  EXPECT_FALSE(world.path_free(dense));
}

}  // namespace
}  // namespace showme::planner
