// Collision checking on the project's Panda: known answers (a link against a box touching and
// 1 mm away, a held object against a shelf, self-collision folded and not at the ready pose, an
// analytic clearance), allowed pairs, the broad phase against brute force over random scenes,
// concurrent queries, and the check rate the planner relies on.
#include <gtest/gtest.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <thread>

#include "panda_states.hpp"
#include "showme/core/error.hpp"
#include "showme/planner/collision_world.hpp"

namespace showme::planner {
namespace {

using std::numbers::pi;
using testing::ready;

using testing::panda;
using testing::panda_self_collision;

// The elbow bent fully (joint 4 at -3) folds the forearm down along the upper arm; joint 6 at
// 1.25 then turns the hand into the shoulder (link 1).
Eigen::VectorXd folded() {
  Eigen::VectorXd q(7);
  q << 0.0, 0.0, 0.0, -3.0, 0.0, 1.25, pi / 4;
  return q;
}

std::string arm_link(int i) { return "panda_link" + std::to_string(i); }

std::size_t link_index(const std::string& name) {
  const auto& links = panda().links();
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == name) return i;
  }
  throw std::runtime_error("no link " + name);
}

SceneObject box(const std::string& name, const Eigen::Vector3d& size, const Eigen::Isometry3d& pose) {
  return {name, ShapeType::kBox, {size.x(), size.y(), size.z()}, Pose::from_isometry(pose)};
}

// Every link pair excluded, so that a world checks only robot-vs-scene (and attached) pairs.
std::vector<NamePair> all_link_pairs() {
  std::vector<NamePair> pairs;
  const auto& links = panda().links();
  for (std::size_t i = 0; i < links.size(); ++i) {
    for (std::size_t j = i + 1; j < links.size(); ++j) pairs.emplace_back(links[i].name, links[j].name);
  }
  return pairs;
}

CollisionWorld world_without_self_checks() {
  CollisionWorldOptions options;
  options.self_collision_exclusions = all_link_pairs();
  return CollisionWorld(panda(), options);
}

TEST(CollisionWorld, ReadyPoseIsFreeAndFoldedPoseCollidesWithItself) {
  const CollisionWorld world(panda(), panda_self_collision());
  EXPECT_GT(world.checked_self_pairs(), 0u);
  EXPECT_FALSE(world.in_collision(ready()));
  EXPECT_FALSE(world.first_collision(ready()).has_value());
  EXPECT_GT(world.clearance(ready()), 0.0);

  ASSERT_TRUE(panda().within_limits(folded()));
  const auto pair = world.first_collision(folded());
  ASSERT_TRUE(pair.has_value());
  EXPECT_NE(pair->first, pair->second);
  EXPECT_TRUE(world.in_collision(folded()));
  EXPECT_LE(world.clearance(folded()), 0.0);
}

TEST(CollisionWorld, SampledExclusionsHoldAdjacentLinksAndAreDeterministic) {
  SelfCollisionSampling sampling;
  sampling.samples = 2000;
  const auto first = sample_self_collision_exclusions(panda(), sampling);
  const auto second = sample_self_collision_exclusions(panda(), sampling);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].first, second[i].first);
    EXPECT_EQ(first[i].second, second[i].second);
  }
  AllowedCollisions excluded;
  for (const auto& e : first) excluded.allow(e.first, e.second);
  for (int i = 0; i < 7; ++i) {
    EXPECT_TRUE(excluded.allowed(arm_link(i), arm_link(i + 1))) << arm_link(i) << " " << arm_link(i + 1);
  }
  EXPECT_TRUE(excluded.allowed("panda_hand", "panda_leftfinger"));
  EXPECT_TRUE(excluded.allowed("panda_hand", "panda_rightfinger"));
  // The hand can reach the upper arm, so that pair stays checked.
  EXPECT_FALSE(excluded.allowed("panda_hand", "panda_link2"));
}

TEST(CollisionWorld, SelfCollisionModelHoldsTheDefaultSamplingAndFitsOnlyItsRobot) {
  const SelfCollisionModel& held = panda_self_collision();
  const auto sampled = sample_self_collision_exclusions(panda());
  ASSERT_EQ(held.exclusions().size(), sampled.size());
  ASSERT_EQ(held.pairs().size(), sampled.size());
  for (std::size_t i = 0; i < sampled.size(); ++i) {
    EXPECT_EQ(held.pairs()[i], NamePair(sampled[i].first, sampled[i].second));
    EXPECT_EQ(held.exclusions()[i].reason, sampled[i].reason);
  }
  const CollisionWorld world(panda(), held);
  EXPECT_EQ(world.self_collision_exclusions().pairs(), AllowedCollisions(held.pairs()).pairs());

  EXPECT_TRUE(held.fits(RobotModel::panda())) << "another load of the same URDF";
  const auto directory = panda().urdf_path().parent_path();
  const RobotModel shorter(panda().urdf_path(), "panda_link0", "panda_link6", directory / "panda_limits.yaml");
  EXPECT_FALSE(held.fits(shorter));
  EXPECT_THROW(CollisionWorld(shorter, held), InvalidInputError);
  EXPECT_THROW(CollisionWorld(panda(), CollisionWorldOptions{}), InvalidInputError) << "no exclusions at all";
}

TEST(CollisionWorld, AllowedPairIsIgnored) {
  CollisionWorld world(panda(), panda_self_collision());
  std::set<std::string> seen;
  // Allow every pair the folded pose reports until it is free: each allow removes that pair.
  for (int round = 0; round < 20; ++round) {
    const auto pair = world.first_collision(folded());
    if (!pair) break;
    const std::string key = pair->first + "|" + pair->second;
    EXPECT_TRUE(seen.insert(key).second) << key << " reported again after being allowed";
    world.allow(pair->first, pair->second);
  }
  EXPECT_FALSE(world.in_collision(folded()));
  EXPECT_FALSE(seen.empty());
  const auto pairs = world.allowed().pairs();
  world.disallow(pairs.front().first, pairs.front().second);
  EXPECT_TRUE(world.in_collision(folded()));
}

// The farthest any point of the link's shapes reaches along `direction` at state q.
double support(std::size_t l, const Eigen::Vector3d& direction, const Eigen::VectorXd& q,
               Eigen::Vector3d* where = nullptr) {
  const Eigen::Isometry3d pose = panda().link_poses(q)[l];
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& shape : panda().links()[l].shapes) {
    for (const auto& v : shape.hull->vertices) {
      const Eigen::Vector3d p = pose * shape.origin * v;
      if (p.dot(direction) > best) {
        best = p.dot(direction);
        if (where != nullptr) *where = p;
      }
    }
  }
  return best;
}

// A 2 cm box beside link 4's hull at the ready pose, its face `gap` from the hull's farthest
// vertex along the direction in which link 4 stands out most beyond every other link (so that
// the box meets link 4 first and no other link within 5 mm).
SceneObject box_beside_link4(double gap) {
  const std::size_t l = link_index("panda_link4");
  Eigen::Vector3d out = Eigen::Vector3d::UnitX();
  double best_margin = -std::numeric_limits<double>::infinity();
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        const Eigen::Vector3d direction = Eigen::Vector3d(x, y, z).normalized();
        double margin = support(l, direction, ready());
        double others = -std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < panda().links().size(); ++k)
          if (k != l && !panda().links()[k].shapes.empty()) others = std::max(others, support(k, direction, ready()));
        margin -= others;
        if (margin > best_margin) best_margin = margin, out = direction;
      }
  EXPECT_GT(best_margin, 0.005) << "no direction in which link 4 stands out alone";
  Eigen::Vector3d vertex = Eigen::Vector3d::Zero();
  (void)support(l, out, ready(), &vertex);
  const double half = 0.01;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  // Box axes: x along `out`; its face through the vertex's projection, `gap` beyond it.
  pose.linear().col(0) = out;
  pose.linear().col(1) = out.unitOrthogonal();
  pose.linear().col(2) = out.cross(out.unitOrthogonal());
  pose.translation() = vertex + out * (gap + half);
  return box("probe", {2 * half, 2 * half, 2 * half}, pose);
}

TEST(CollisionWorld, LinkAgainstBoxTouchingAndOneMillimetreApart) {
  CollisionWorld world(panda(), panda_self_collision());
  world.set_objects({box_beside_link4(-0.0002)});
  const auto pair = world.first_collision(ready());
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->first, "panda_link4");
  EXPECT_EQ(pair->second, "probe");
  EXPECT_LE(world.clearance(ready()), 0.0);

  world.set_objects({box_beside_link4(0.001)});
  EXPECT_FALSE(world.in_collision(ready()));

  // Allowed: the touching box no longer counts.
  world.set_objects({box_beside_link4(-0.0002)});
  world.allow("panda_link4", "probe");
  EXPECT_FALSE(world.in_collision(ready()));
}

TEST(CollisionWorld, OneMillimetreClearanceIsMeasured) {
  CollisionWorld world = world_without_self_checks();
  world.set_objects({box_beside_link4(0.001)});
  EXPECT_NEAR(world.clearance(ready()), 0.001, 2e-5);
}

// A 5 cm cube held at the tool centre point and a shelf board under it, both in the tool frame.
struct Shelf {
  SceneObject held;
  SceneObject board;
};

Shelf held_cube_over_shelf(double gap) {
  const Eigen::Isometry3d tcp = panda().tip_pose(ready());
  SceneObject held = box("cube", {0.05, 0.05, 0.05}, Eigen::Isometry3d::Identity());
  Eigen::Isometry3d board = tcp;
  board.translate(Eigen::Vector3d(0.0, 0.0, 0.025 + gap + 0.01));  // the board is 2 cm thick
  return {held, box("shelf", {0.3, 0.3, 0.02}, board)};
}

TEST(CollisionWorld, AttachedObjectAgainstShelf) {
  CollisionWorld world(panda(), panda_self_collision());
  const Shelf touching = held_cube_over_shelf(-0.002);
  world.set_objects({touching.board});
  EXPECT_FALSE(world.in_collision(ready())) << "the fingers stay 1 cm clear of the board";
  world.attach(touching.held);
  const auto pair = world.first_collision(ready());
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->first, "cube");
  EXPECT_EQ(pair->second, "shelf");

  // Placing it: the held object may touch its support.
  world.allow_attached_contact("shelf");
  EXPECT_FALSE(world.in_collision(ready()));
  world.clear_attached_contacts();
  EXPECT_TRUE(world.in_collision(ready()));

  world.set_objects({held_cube_over_shelf(0.001).board});
  EXPECT_FALSE(world.in_collision(ready()));
  world.detach();
  EXPECT_FALSE(world.attached().has_value());
}

TEST(CollisionWorld, AttachedObjectIgnoresTheHandButNotTheArm) {
  CollisionWorld world(panda(), panda_self_collision());
  // A cube overlapping the hand and fingers: not a collision.
  world.attach(box("cube", {0.06, 0.06, 0.08}, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -0.03))));
  EXPECT_FALSE(world.in_collision(ready()));
  // A rod from the tool back past the wrist: it hits link 7 or 6.
  world.attach(SceneObject{"rod",
                           ShapeType::kCylinder,
                           {0.02, 0.5, 0.0},
                           Pose::from_isometry(Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -0.25)))});
  const auto pair = world.first_collision(ready());
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->first, "rod");
  EXPECT_TRUE(pair->second == "panda_link7" || pair->second == "panda_link6" || pair->second == "panda_link5")
      << pair->second;
}

TEST(CollisionWorld, ClearanceOfAHeldSphereAboveABoxIsAnalytic) {
  CollisionWorld world = world_without_self_checks();
  const double radius = 0.03;
  world.attach(SceneObject{"ball", ShapeType::kSphere, {radius, 0.0, 0.0}, Pose{}});
  const Eigen::Isometry3d tcp = panda().tip_pose(ready());
  for (const double distance : {0.08, 0.05, 0.035}) {
    Eigen::Isometry3d board = tcp;
    board.translate(Eigen::Vector3d(0.0, 0.0, distance + 0.01));
    world.set_objects({box("board", {0.2, 0.2, 0.02}, board)});
    EXPECT_NEAR(world.clearance(ready()), distance - radius, 1e-6) << distance;
    EXPECT_FALSE(world.in_collision(ready()));
  }
  Eigen::Isometry3d board = tcp;
  board.translate(Eigen::Vector3d(0.0, 0.0, 0.02 + 0.01));
  world.set_objects({box("board", {0.2, 0.2, 0.02}, board)});
  EXPECT_TRUE(world.in_collision(ready()));
  EXPECT_LE(world.clearance(ready()), 0.0);
}

std::vector<SceneObject> random_scene(std::mt19937_64& random, int count) {
  std::uniform_real_distribution<double> position(-0.8, 0.8);
  std::uniform_real_distribution<double> height(-0.2, 1.2);
  std::uniform_real_distribution<double> size(0.02, 0.25);
  std::uniform_int_distribution<int> shape(0, 2);
  std::vector<SceneObject> objects;
  for (int i = 0; i < count; ++i) {
    SceneObject object;
    object.name = "object" + std::to_string(i);
    object.shape = static_cast<ShapeType>(shape(random));
    object.dimensions = {size(random), size(random), size(random)};
    object.pose.position = {position(random), position(random), height(random)};
    object.pose.orientation = Eigen::Quaterniond::UnitRandom();
    objects.push_back(object);
  }
  return objects;
}

Eigen::VectorXd random_state(std::mt19937_64& random) { return testing::random_state(panda(), random); }

std::shared_ptr<fcl::CollisionGeometryd> geometry(CollisionShape::Kind kind, const Eigen::Vector3d& s) {
  switch (kind) {
    case CollisionShape::Kind::kBox:
      return std::make_shared<fcl::Boxd>(s[0], s[1], s[2]);
    case CollisionShape::Kind::kSphere:
      return std::make_shared<fcl::Sphered>(s[0]);
    case CollisionShape::Kind::kCapsule:
      return std::make_shared<fcl::Capsuled>(s[0], s[1]);
    case CollisionShape::Kind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(s[0], s[1]);
    case CollisionShape::Kind::kConvex:
      break;
  }
  return nullptr;
}

// A robot shape as FCL's own geometry: a hull as an fcl::Convex of its vertices and triangles
// (made once per hull: FCL checks a convex mesh's edges as it builds it).
std::shared_ptr<fcl::CollisionGeometryd> geometry(const CollisionShape& shape) {
  if (shape.kind != CollisionShape::Kind::kConvex) return geometry(shape.kind, shape.size);
  static std::map<const TriangleMesh*, std::shared_ptr<fcl::CollisionGeometryd>> made;
  auto& convex = made[shape.hull.get()];
  if (!convex) {
    auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>(shape.hull->vertices);
    auto faces = std::make_shared<std::vector<int>>();
    for (const auto& t : shape.hull->triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
    convex = std::make_shared<fcl::Convexd>(vertices, static_cast<int>(shape.hull->triangles.size()), faces);
  }
  return convex;
}

// Every robot link against every object, no broad phase.
std::set<std::string> brute_force(const std::vector<SceneObject>& objects, const Eigen::VectorXd& q) {
  std::set<std::string> pairs;
  const auto poses = panda().link_poses(q);
  const auto& links = panda().links();
  for (const auto& object : objects) {
    const auto kind = object.shape == ShapeType::kBox        ? CollisionShape::Kind::kBox
                      : object.shape == ShapeType::kCylinder ? CollisionShape::Kind::kCylinder
                                                             : CollisionShape::Kind::kSphere;
    const fcl::CollisionObjectd other(
        geometry(kind, {object.dimensions[0], object.dimensions[1], object.dimensions[2]}), object.pose.to_isometry());
    for (std::size_t l = 0; l < links.size(); ++l) {
      for (const auto& shape : links[l].shapes) {
        const fcl::CollisionObjectd mine(geometry(shape), poses[l] * shape.origin);
        fcl::CollisionResultd result;
        if (fcl::collide(&mine, &other, fcl::CollisionRequestd(), result) > 0)
          pairs.insert(links[l].name + "|" + object.name);
      }
    }
  }
  return pairs;
}

TEST(CollisionWorld, BroadPhaseAgreesWithBruteForceOnRandomScenes) {
  CollisionWorld world = world_without_self_checks();
  std::mt19937_64 random(7);
  int colliding = 0;
  int checked = 0;
  for (int scene = 0; scene < 40; ++scene) {
    const int count = 3 + scene % 28;
    const auto objects = random_scene(random, count);
    world.set_objects(objects);
    for (int n = 0; n < 25; ++n) {
      const Eigen::VectorXd q = random_state(random);
      const auto expected = brute_force(objects, q);
      std::set<std::string> got;
      for (const auto& pair : world.all_collisions(q)) got.insert(pair.first + "|" + pair.second);
      ASSERT_EQ(got, expected) << "scene " << scene << " state " << n;
      ASSERT_EQ(world.in_collision(q), !expected.empty());
      colliding += expected.empty() ? 0 : 1;
      ++checked;
    }
  }
  // The scenes are cluttered enough to exercise both answers.
  EXPECT_GT(colliding, checked / 10);
  EXPECT_LT(colliding, checked * 9 / 10);
}

// The self pairs (bounding capsules in closed form, then FCL on the hulls) against FCL on every link
// pair the self-collision model keeps, no broad phase.
TEST(CollisionWorld, SelfCollisionsAgreeWithBruteForceOnRandomStates) {
  const CollisionWorld world(panda(), panda_self_collision());
  const auto& excluded = panda_self_collision().pairs();
  const auto& links = panda().links();
  std::mt19937_64 random(11);
  int colliding = 0;
  constexpr int kStates = 3000;
  for (int n = 0; n < kStates; ++n) {
    const Eigen::VectorXd q = random_state(random);
    const auto poses = panda().link_poses(q);
    std::set<std::string> expected;
    for (std::size_t i = 0; i < links.size(); ++i) {
      for (std::size_t j = i + 1; j < links.size(); ++j) {
        const auto pair = std::find_if(excluded.begin(), excluded.end(), [&](const NamePair& e) {
          return (e.first == links[i].name && e.second == links[j].name) ||
                 (e.first == links[j].name && e.second == links[i].name);
        });
        if (pair != excluded.end()) continue;
        for (const auto& a : links[i].shapes) {
          for (const auto& b : links[j].shapes) {
            const fcl::CollisionObjectd first(geometry(a), poses[i] * a.origin);
            const fcl::CollisionObjectd second(geometry(b), poses[j] * b.origin);
            fcl::CollisionResultd result;
            if (fcl::collide(&first, &second, fcl::CollisionRequestd(), result) > 0)
              expected.insert(links[i].name + "|" + links[j].name);
          }
        }
      }
    }
    std::set<std::string> got;
    for (const auto& pair : world.all_collisions(q)) got.insert(pair.first + "|" + pair.second);
    ASSERT_EQ(got, expected) << "state " << n;
    colliding += expected.empty() ? 0 : 1;
  }
  EXPECT_GT(colliding, kStates / 20);
}

TEST(CollisionWorld, ObjectsAreAddedAndRemovedByName) {
  CollisionWorld world(panda(), panda_self_collision());
  const SceneObject probe = box_beside_link4(-0.0002);
  world.add_object(probe);
  EXPECT_TRUE(world.has_object("probe"));
  EXPECT_TRUE(world.in_collision(ready()));
  EXPECT_THROW(world.add_object(probe), InvalidInputError);
  world.remove_object("probe");
  EXPECT_FALSE(world.has_object("probe"));
  EXPECT_FALSE(world.in_collision(ready()));
  EXPECT_THROW(world.remove_object("probe"), InvalidInputError);

  SceneObject bad = probe;
  bad.name = "panda_link3";
  EXPECT_THROW(world.add_object(bad), InvalidInputError);
  bad.name = "flat";
  bad.dimensions[2] = 0.0;
  EXPECT_THROW(world.add_object(bad), InvalidInputError);
  EXPECT_THROW(world.set_objects({probe, probe}), InvalidInputError);
  EXPECT_THROW((void)world.in_collision(Eigen::VectorXd::Zero(6)), InvalidInputError);
  EXPECT_TRUE(world.objects().empty());
}

TEST(CollisionWorld, ValidityFunctionChecksLimitsAndCollisions) {
  CollisionWorld world(panda(), panda_self_collision());
  const auto valid = world.validity_function();
  EXPECT_TRUE(valid(ready()));
  EXPECT_FALSE(valid(folded()));
  Eigen::VectorXd beyond = ready();
  beyond[3] = 0.0;  // joint 4's upper limit is -0.0698
  EXPECT_FALSE(valid(beyond));
  EXPECT_FALSE(valid(Eigen::VectorXd::Zero(3)));
  // The function follows the world it came from, also after a move.
  CollisionWorld moved = std::move(world);
  moved.set_objects({box_beside_link4(-0.0002)});
  EXPECT_FALSE(valid(ready()));
}

TEST(CollisionWorld, ConcurrentQueriesAgreeWithSerialOnes) {
  CollisionWorld world(panda(), panda_self_collision());
  std::mt19937_64 random(11);
  world.set_objects(random_scene(random, 10));
  std::vector<Eigen::VectorXd> states;
  for (int i = 0; i < 2000; ++i) states.push_back(random_state(random));
  std::vector<char> serial;
  for (const auto& q : states) serial.push_back(world.in_collision(q) ? 1 : 0);
  std::vector<char> parallel(states.size());
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (std::size_t i = static_cast<std::size_t>(t); i < states.size(); i += 4)
        parallel[i] = world.in_collision(states[i]) ? 1 : 0;
    });
  }
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(parallel, serial);
}

// The rate the planner sees: random states, ten boxes around the arm. Printed for the record; the
// floor is loose enough for sanitizer and debug builds.
TEST(CollisionWorld, ChecksPerSecondWithTenBoxes) {
  CollisionWorld world(panda(), panda_self_collision());
  std::mt19937_64 random(3);
  std::vector<SceneObject> boxes;
  std::uniform_real_distribution<double> position(-0.7, 0.7);
  std::uniform_real_distribution<double> size(0.05, 0.3);
  for (int i = 0; i < 10; ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(position(random), position(random), 0.2 + 0.5 * (position(random) + 0.7));
    boxes.push_back(box("box" + std::to_string(i), {size(random), size(random), size(random)}, pose));
  }
  world.set_objects(boxes);
  std::vector<Eigen::VectorXd> states;
  for (int i = 0; i < 20000; ++i) states.push_back(random_state(random));
  // A colliding state often stops at its first pair; a planner's states are mostly free, and a
  // free state runs every check, so the free ones are timed apart.
  std::vector<Eigen::VectorXd> free_states;
  for (const auto& q : states) {
    if (!world.in_collision(q)) free_states.push_back(q);
  }
  const auto rate_of = [&](const std::vector<Eigen::VectorXd>& qs) {
    std::size_t colliding = 0;
    const auto start = std::chrono::steady_clock::now();
    for (const auto& q : qs) colliding += world.in_collision(q) ? 1 : 0;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::pair{static_cast<double>(qs.size()) / seconds, colliding};
  };
  const auto [rate, colliding] = rate_of(states);
  const auto [free_rate, none] = rate_of(free_states);
  EXPECT_EQ(none, 0u);
  std::cout << "in_collision, 10 boxes, " << world.checked_self_pairs() << " self shape pairs: " << rate
            << " checks/s over " << states.size() << " random states (" << colliding << " in collision), " << free_rate
            << " checks/s over the " << free_states.size() << " free ones\n";
  RecordProperty("checks_per_second", static_cast<int>(rate));
  RecordProperty("free_checks_per_second", static_cast<int>(free_rate));
  EXPECT_GT(free_rate, 2000.0);
}

}  // namespace
}  // namespace showme::planner
