// Primitive planning on the project's Panda (planner issue, acceptance 4): on 50 random tabletop
// layouts of 3-6 boxes, a pick (move_to(o), grasp(o)) and a place next to another box
// (move_to(o, bg) with a relative pose, release(o), move_away(o)), each primitive one plan_request
// from the previous reply's last state. The object's final pose is the asked one within 1 mm and
// 0.5 degrees; every trajectory passes an independent dense collision re-check and the limits;
// descents and retreats stay on their lines at 1 kHz. Then the refusals: out of reach, nothing
// held, unknown names, NaNs, an object too wide for the fingers; a move_pattern, one pressing into
// its target raised onto it; release opening only as far as letting go needs, clear of what lies
// beside; the motions near contact timed slower; a grasp between two boxes where the hand fits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "panda_states.hpp"
#include "showme/core/scene_object_geometry.hpp"
#include "showme/planner/collision_world.hpp"
#include "showme/planner/planning_context.hpp"
#include "showme/planner/primitive_planner.hpp"

namespace showme::planner {
namespace {

using std::numbers::pi;
using testing::ready;

using testing::panda;
using testing::panda_context;
using testing::panda_self_collision;

const std::vector<std::string> kHandLinks{"panda_hand", "panda_leftfinger", "panda_rightfinger"};

// The fingers fully open, as the URDF's limits give them.
double open_hand() { return panda().hand().max_opening(); }

// How far a finger's outer face lies from its inner face (the finger joint's plane), in its shapes.
double finger_depth() {
  double depth = 0.0;
  for (const CollisionShape& shape : panda().links()[*panda().link_index("panda_leftfinger")].shapes)
    for (const Eigen::Vector3d& v : shape.hull->vertices) depth = std::max(depth, (shape.origin * v).y());
  return depth;
}

Eigen::Quaterniond yaw(double angle) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())); }

// The table's top is the base's z = 0; boxes stand on it in front of the robot.
SceneObject table() {
  return {"table",
          ShapeType::kBox,
          {0.8, 1.1, 0.04},
          Pose{Eigen::Vector3d(0.5, 0.0, -0.02), Eigen::Quaterniond::Identity()}};
}

double footprint_radius(const SceneObject& box) { return 0.5 * std::hypot(box.dimensions[0], box.dimensions[1]); }

// Boxes 3-7 cm wide, 4-12 cm tall at x 0.3-0.7 m, y -0.35-0.35 m, any yaw; their footprints'
// circles at least kGap apart, room for the hand (0.21 m long) between them.
constexpr double kGap = 0.05;

std::vector<SceneObject> layout(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> count(3, 6);
  std::uniform_real_distribution<double> width(0.03, 0.07);
  std::uniform_real_distribution<double> height(0.04, 0.12);
  std::uniform_real_distribution<double> x(0.3, 0.7);
  std::uniform_real_distribution<double> y(-0.35, 0.35);
  std::uniform_real_distribution<double> angle(-pi, pi);
  const int n = count(rng);
  for (;;) {
    std::vector<SceneObject> boxes;
    for (int tries = 0; tries < 2000 && static_cast<int>(boxes.size()) < n; ++tries) {
      const double h = height(rng);
      SceneObject box{"box" + std::to_string(boxes.size()),
                      ShapeType::kBox,
                      {width(rng), width(rng), h},
                      Pose{Eigen::Vector3d(x(rng), y(rng), 0.5 * h), yaw(angle(rng))}};
      const bool clear = std::all_of(boxes.begin(), boxes.end(), [&](const SceneObject& other) {
        return (other.pose.position - box.pose.position).head<2>().norm() >=
               footprint_radius(other) + footprint_radius(box) + kGap;
      });
      if (clear) boxes.push_back(box);
    }
    if (static_cast<int>(boxes.size()) == n) return boxes;
  }
}

// A world's options without any self pair: its clearance is the arm's from the objects alone.
CollisionWorldOptions without_self_pairs() {
  CollisionWorldOptions options;
  options.self_collision_exclusions.emplace();
  for (std::size_t i = 0; i < panda().links().size(); ++i) {
    for (std::size_t j = i + 1; j < panda().links().size(); ++j) {
      options.self_collision_exclusions->emplace_back(panda().links()[i].name, panda().links()[j].name);
    }
  }
  return options;
}

Eigen::VectorXd last_state(const PlanReply& reply) {
  const auto& positions = reply.trajectory.points.back().positions;
  return Eigen::Map<const Eigen::VectorXd>(positions.data(), static_cast<Eigen::Index>(positions.size()));
}

Eigen::VectorXd state_of(const JointTrajectoryPoint& point) {
  return Eigen::Map<const Eigen::VectorXd>(point.positions.data(), static_cast<Eigen::Index>(point.positions.size()));
}

Eigen::VectorXd start_of(const PlanRequest& request) {
  return Eigen::Map<const Eigen::VectorXd>(request.start_positions.data(),
                                           static_cast<Eigen::Index>(request.start_positions.size()));
}

PlanRequest primitive_request(const Primitive& primitive, const Eigen::VectorXd& start, double width,
                              std::vector<SceneObject> scene, std::optional<SceneObject> attached = std::nullopt) {
  PlanRequest request;
  request.goal_kind = GoalKind::kPrimitive;
  request.goal_primitive = primitive;
  request.start_positions.assign(start.data(), start.data() + start.size());
  request.start_gripper_width = width;
  request.scene = std::move(scene);
  request.attached_object = std::move(attached);
  request.time_limit_s = 5.0;
  return request;
}

// The contacts a primitive allows, for the independent re-check.
struct Allowed {
  std::vector<std::string> hand_contacts;
  std::vector<std::string> attached_contacts;
};

struct Check {
  std::size_t collisions{0};
  std::size_t limit_violations{0};
  std::string first_problem;
};

// Every 1 kHz sample and the motion between them at joint steps of at most 0.005 rad against a
// fresh world with the primitive's allowed contacts; velocities and accelerations within limits.
Check recheck(const PlanReply& reply, const PlanRequest& request, const Allowed& allowed) {
  CollisionWorld world(panda(), panda_self_collision());
  world.set_objects(request.scene);
  for (const auto& object : request.scene) world.allow("panda_link0", object.name);
  for (const auto& object : allowed.hand_contacts) {
    for (const auto& link : kHandLinks) world.allow(link, object);
  }
  if (request.attached_object) {
    world.attach(*request.attached_object);
    for (const auto& object : allowed.attached_contacts) world.allow_attached_contact(object);
  }
  Check check;
  const auto note = [&check](std::string what) {
    if (check.first_problem.empty()) check.first_problem = std::move(what);
  };
  const auto& points = reply.trajectory.points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::VectorXd q = state_of(points[i]);
    const Eigen::VectorXd from = i == 0 ? q : state_of(points[i - 1]);
    const auto steps = std::max<long>(1, static_cast<long>(std::ceil((q - from).cwiseAbs().maxCoeff() / 0.005)));
    for (long k = 1; k <= steps; ++k) {
      const Eigen::VectorXd between = from + (q - from) * (static_cast<double>(k) / static_cast<double>(steps));
      if (!panda().within_limits(between, 1e-9)) {
        ++check.collisions;
        note("outside the joint limits");
      } else if (const auto pair = world.first_collision(between, reply.gripper_width)) {
        ++check.collisions;
        note(pair->first + " with " + pair->second);
      }
    }
    for (std::size_t j = 0; j < 7; ++j) {
      const auto& limits = panda().limits()[j];
      if (std::abs(points[i].velocities[j]) > limits.velocity * (1 + 1e-6) + 1e-9 ||
          std::abs(points[i].accelerations[j]) > limits.acceleration * (1 + 1e-6) + 1e-6) {
        ++check.limit_violations;
        note("joint " + std::to_string(j + 1) + " beyond its limits");
      }
    }
  }
  return check;
}

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// The worst distance (m) from the line a-b of the samples after the last one at a (the straight
// part of a primitive's trajectory); negative when no sample is at a.
double worst_off_line(const PlanReply& reply, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const auto& points = reply.trajectory.points;
  std::optional<std::size_t> at_a;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if ((panda().tip_pose(state_of(points[i])).translation() - a).norm() < 1e-5) at_a = i;
  }
  if (!at_a) return -1.0;
  double worst = 0.0;
  for (std::size_t i = *at_a; i < points.size(); ++i) {
    worst = std::max(worst, distance_to_segment(panda().tip_pose(state_of(points[i])).translation(), a, b));
  }
  return worst;
}

// A relative pose of o in bg's frame 0.12 m beside bg on the table, a random yaw about z, on the
// side where the hand's long axis (across the fingers) runs parallel to bg and clear of the other
// boxes; nullopt when no such pose is found.
std::optional<Pose> place_beside(const SceneObject& object, const SceneObject& background, const SceneObject& attached,
                                 const std::vector<SceneObject>& others, std::mt19937_64& rng) {
  // The object turned by at most 90 degrees from where it was picked, as a hand turns it: the
  // Panda's last joint cannot turn the hand by any angle at every place.
  std::uniform_real_distribution<double> angle(-pi / 2, pi / 2);
  for (int attempt = 0; attempt < 200; ++attempt) {
    const Eigen::Quaterniond world_rotation = yaw(angle(rng)) * object.pose.orientation;
    const Eigen::Quaterniond relative_rotation = background.pose.orientation.conjugate() * world_rotation;
    // The hand at the place: the object's pose times the inverse of its pose in the tip frame.
    const Eigen::Vector3d fingers = (world_rotation * attached.pose.orientation.conjugate()) * Eigen::Vector3d::UnitY();
    const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(fingers).normalized();
    for (const double side : {1.0, -1.0}) {
      const Eigen::Vector3d centre = background.pose.position + side * 0.12 * across;
      const bool on_table = centre.x() > 0.28 && centre.x() < 0.75 && std::abs(centre.y()) < 0.42;
      // The hand's footprint at the place (0.21 m along the fingers, 0.06 m across) clear too.
      const bool clear = std::all_of(others.begin(), others.end(), [&](const SceneObject& other) {
        const Eigen::Vector3d offset = other.pose.position - centre;
        const double r = footprint_radius(other);
        const bool beside_hand =
            std::abs(offset.dot(fingers)) > 0.105 + r + 0.01 || std::abs(offset.dot(across)) > 0.03 + r + 0.01;
        return offset.head<2>().norm() >= r + footprint_radius(object) + kGap && beside_hand;
      });
      if (!on_table || !clear) continue;
      Pose relative;
      const Eigen::Vector3d world_offset(centre.x() - background.pose.position.x(),
                                         centre.y() - background.pose.position.y(),
                                         0.5 * (object.dimensions[2] - background.dimensions[2]));
      relative.position = background.pose.orientation.conjugate() * world_offset;
      relative.orientation = relative_rotation;
      return relative;
    }
  }
  return std::nullopt;
}

TEST(PrimitivePlanner, PickAndPlaceOnRandomLayoutsReachesTheRelativePose) {
  std::mt19937_64 rng(20240611);
  constexpr int kLayouts = 50;
  double worst_position = 0.0;
  double worst_angle = 0.0;
  double worst_line = 0.0;
  std::size_t trajectories = 0;
  std::size_t samples = 0;
  int completed = 0;
  int without_place = 0;
  for (int l = 0; completed < kLayouts && l < 2 * kLayouts; ++l) {
    SCOPED_TRACE("layout " + std::to_string(l));
    const std::vector<SceneObject> boxes = layout(rng);
    std::uniform_int_distribution<std::size_t> pick(0, boxes.size() - 1);
    const std::size_t o = pick(rng);
    const SceneObject& object = boxes[o];
    std::vector<SceneObject> scene{table()};
    scene.insert(scene.end(), boxes.begin(), boxes.end());
    std::vector<SceneObject> without_o{table()};
    for (const auto& box : boxes) {
      if (box.name != object.name) without_o.push_back(box);
    }

    const auto checked = [&](const PlanReply& reply, const PlanRequest& request, const Allowed& allowed,
                             const char* what) {
      EXPECT_EQ(reply.status, PlanStatus::kSuccess) << what << ": " << reply.message;
      if (reply.status != PlanStatus::kSuccess) return false;
      EXPECT_LT((state_of(reply.trajectory.points.front()) - start_of(request)).norm(), 1e-9) << what;
      const Check check = recheck(reply, request, allowed);
      EXPECT_EQ(check.collisions, 0u) << what << ": " << check.first_problem;
      EXPECT_EQ(check.limit_violations, 0u) << what << ": " << check.first_problem;
      ++trajectories;
      samples += reply.trajectory.points.size();
      return true;
    };

    // Pick.
    const PlanRequest approach =
        primitive_request({PrimitiveType::kMoveTo, "", object.name, std::nullopt, {}}, ready(), open_hand(), scene);
    const PlanReply approached = plan_request(panda_context(), approach);
    if (!checked(approached, approach, {{object.name}, {}}, "move_to(o)")) continue;
    EXPECT_DOUBLE_EQ(approached.gripper_width, open_hand());
    const Eigen::Isometry3d grasp_tip = panda().tip_pose(last_state(approached));
    EXPECT_GT((-grasp_tip.linear().col(2)).z(), 1.0 - 1e-6) << "the hand points down";
    const double descent_off = worst_off_line(
        approached, grasp_tip.translation() + Eigen::Vector3d(0, 0, kApproachDistance), grasp_tip.translation());
    EXPECT_GE(descent_off, 0.0) << "no sample at the pre-grasp";
    EXPECT_LT(descent_off, 0.001);
    worst_line = std::max(worst_line, descent_off);

    const PlanRequest close = primitive_request({PrimitiveType::kGrasp, object.name, "", std::nullopt, {}},
                                                last_state(approached), approached.gripper_width, scene);
    const PlanReply closed = plan_request(panda_context(), close);
    if (!checked(closed, close, {{object.name}, {}}, "grasp(o)")) continue;
    EXPECT_GE(closed.gripper_width, std::min(object.dimensions[0], object.dimensions[1]) - 1e-9);
    EXPECT_LE(closed.gripper_width, open_hand() - kFingerMargin + 1e-9);

    SceneObject attached = object;
    attached.pose = Pose::from_isometry(panda().tip_pose(last_state(closed)).inverse() * object.pose.to_isometry());

    // Place, beside the first of the other boxes (in random order) that has room beside it.
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      if (i != o) order.push_back(i);
    }
    std::shuffle(order.begin(), order.end(), rng);
    std::optional<Pose> relative;
    std::size_t bg = order.front();
    for (const std::size_t candidate : order) {
      std::vector<SceneObject> others;
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        if (i != o && i != candidate) others.push_back(boxes[i]);
      }
      relative = place_beside(object, boxes[candidate], attached, others, rng);
      bg = candidate;
      if (relative) break;
    }
    if (!relative) {
      ++without_place;  // a layout too crowded to place anything: drawn again
      continue;
    }
    const SceneObject& background = boxes[bg];
    const PlanRequest transfer = primitive_request({PrimitiveType::kMoveTo, object.name, background.name, relative, {}},
                                                   last_state(closed), closed.gripper_width, without_o, attached);
    const PlanReply placed = plan_request(panda_context(), transfer);
    if (!checked(placed, transfer, {{}, {background.name, "table"}}, "move_to(o, bg)")) continue;
    const Eigen::Isometry3d reached = panda().tip_pose(last_state(placed)) * attached.pose.to_isometry();
    const Eigen::Isometry3d asked = background.pose.to_isometry() * relative->to_isometry();
    const double position_error = (reached.translation() - asked.translation()).norm();
    const double angle_error = Eigen::Quaterniond(reached.linear()).angularDistance(Eigen::Quaterniond(asked.linear()));
    EXPECT_LT(position_error, 0.001);
    EXPECT_LT(angle_error, 0.5 * pi / 180.0);
    worst_position = std::max(worst_position, position_error);
    worst_angle = std::max(worst_angle, angle_error);
    const Eigen::Isometry3d place_tip = panda().tip_pose(last_state(placed));
    const double place_off = worst_off_line(placed, place_tip.translation() + Eigen::Vector3d(0, 0, kApproachDistance),
                                            place_tip.translation());
    EXPECT_GE(place_off, 0.0) << "no sample at the pre-place";
    EXPECT_LT(place_off, 0.001);
    worst_line = std::max(worst_line, place_off);

    // Release where it was put, then away.
    std::vector<SceneObject> after = without_o;
    SceneObject put = object;
    put.pose = Pose::from_isometry(reached);
    after.push_back(put);
    const PlanRequest open = primitive_request({PrimitiveType::kRelease, object.name, "", std::nullopt, {}},
                                               last_state(placed), placed.gripper_width, after);
    const PlanReply opened = plan_request(panda_context(), open);
    if (!checked(opened, open, {{object.name}, {}}, "release(o)")) continue;
    EXPECT_GT(opened.gripper_width, closed.gripper_width);
    const Eigen::Vector3d retreat_end = panda().tip_pose(last_state(opened)).translation();
    EXPECT_NEAR((retreat_end - place_tip.translation()).z(), kApproachDistance, 1e-6);
    const double retreat_off = worst_off_line(opened, place_tip.translation(), retreat_end);
    EXPECT_GE(retreat_off, 0.0);
    EXPECT_LT(retreat_off, 0.001);
    worst_line = std::max(worst_line, retreat_off);

    const PlanRequest away = primitive_request({PrimitiveType::kMoveAway, object.name, "", std::nullopt, {}},
                                               last_state(opened), opened.gripper_width, after);
    const PlanReply left = plan_request(panda_context(), away);
    if (!checked(left, away, {{object.name}, {}}, "move_away(o)")) continue;
    EXPECT_LT((last_state(left) - ready()).cwiseAbs().maxCoeff(), 1e-9);
    ++completed;
  }
  EXPECT_EQ(completed, kLayouts);
  EXPECT_EQ(trajectories, static_cast<std::size_t>(5 * kLayouts));
  std::cout << kLayouts << " layouts (" << without_place << " more drawn had no room beside any box), " << trajectories
            << " trajectories, " << samples << " samples re-checked; worst final object pose error "
            << worst_position * 1000 << " mm, " << worst_angle * 180 / pi
            << " deg; worst distance from a descent or retreat line " << worst_line * 1000 << " mm\n";
}

// One box held above the table, grasped by planning its approach and grasp.
struct Held {
  std::vector<SceneObject> scene;  // the table and the other boxes
  SceneObject attached;            // pose in the tip frame
  Eigen::VectorXd state;
  double width{0.0};
};

std::vector<SceneObject> two_boxes() {
  return {table(),
          {"cup", ShapeType::kBox, {0.05, 0.04, 0.08}, Pose{Eigen::Vector3d(0.45, 0.15, 0.04), yaw(0.3)}},
          {"tray", ShapeType::kBox, {0.06, 0.06, 0.05}, Pose{Eigen::Vector3d(0.5, -0.15, 0.025), yaw(-0.2)}}};
}

// The grasp(name) reply after move_to(name) from the ready pose, both planned in `scene`.
PlanReply picked(const std::string& name, const std::vector<SceneObject>& scene) {
  const PlanReply approached = plan_request(
      panda_context(),
      primitive_request({PrimitiveType::kMoveTo, "", name, std::nullopt, {}}, ready(), open_hand(), scene));
  if (approached.status != PlanStatus::kSuccess) throw std::runtime_error("test set-up: " + approached.message);
  const PlanReply closed =
      plan_request(panda_context(), primitive_request({PrimitiveType::kGrasp, name, "", std::nullopt, {}},
                                                      last_state(approached), open_hand(), scene));
  if (closed.status != PlanStatus::kSuccess) throw std::runtime_error("test set-up: " + closed.message);
  return closed;
}

Held grasped_cup() {
  const auto scene = two_boxes();
  const PlanReply closed = picked("cup", scene);
  Held held;
  held.state = last_state(closed);
  held.width = closed.gripper_width;
  held.attached = scene[1];
  held.attached.pose = Pose::from_isometry(panda().tip_pose(held.state).inverse() * scene[1].pose.to_isometry());
  held.scene = {scene[0], scene[2]};
  return held;
}

// A pole stands between the ready pose and a box to grasp beside it. Path simplification pulls a
// joint motion tight against what it passes, so without a clearance the arm grazes the pole (3.6 mm
// once); the arm under impedance control lags its plan and would strike it (docs/planner.md,
// "Clearance"). Every sample of the joint motion to above the grasp keeps kMotionClearance from
// it, less what the sampling between checked states may lose.
TEST(PrimitivePlanner, JointMotionsKeepClearOfWhatTheyPass) {
  const SceneObject pole{"pole",
                         ShapeType::kBox,
                         {0.05, 0.05, 0.5},
                         Pose{Eigen::Vector3d(0.45, 0.15, 0.25), Eigen::Quaterniond::Identity()}};
  const SceneObject box{"box",
                        ShapeType::kBox,
                        {0.04, 0.04, 0.08},
                        Pose{Eigen::Vector3d(0.45, 0.35, 0.04), Eigen::Quaterniond::Identity()}};
  CollisionWorld measure(panda(), without_self_pairs());  // the arm's clearance from the pole alone
  measure.set_objects({pole});
  measure.allow(panda().links().front().name, pole.name);
  double nearest = 1.0;
  for (int run = 0; run < 5; ++run) {
    const PlanRequest request = primitive_request({PrimitiveType::kMoveTo, "", box.name, std::nullopt, {}}, ready(),
                                                  open_hand(), {table(), pole, box});
    const PlanReply reply = plan_request(panda_context(), request);
    ASSERT_EQ(reply.status, PlanStatus::kSuccess) << reply.message;
    const Eigen::Vector3d above =
        panda().tip_pose(last_state(reply)).translation() + kApproachDistance * Eigen::Vector3d::UnitZ();
    for (const auto& point : reply.trajectory.points) {
      if ((panda().tip_pose(state_of(point)).translation() - above).norm() < 0.001) break;  // the descent begins
      nearest = std::min(nearest, measure.clearance(state_of(point), reply.gripper_width));
    }
  }
  std::cout << "nearest the pole over 5 joint motions: " << nearest << " m\n";
  EXPECT_GT(nearest, 0.02 - 0.002);
}

TEST(PrimitivePlanner, UnreachablePlacementIsNoIkSolution) {
  const Held held = grasped_cup();
  const Pose far{Eigen::Vector3d(1.5, 0.0, 0.015), Eigen::Quaterniond::Identity()};
  const PlanReply reply =
      plan_request(panda_context(), primitive_request({PrimitiveType::kMoveTo, "cup", "tray", far, {}}, held.state,
                                                      held.width, held.scene, held.attached));
  EXPECT_EQ(reply.status, PlanStatus::kNoIkSolution) << reply.message;
  EXPECT_NE(reply.message.find("cup"), std::string::npos) << reply.message;
}

TEST(PrimitivePlanner, PlaceWithoutHeldObjectIsInvalid) {
  const Pose beside{Eigen::Vector3d(0.12, 0.0, 0.015), Eigen::Quaterniond::Identity()};
  const PlanReply reply =
      plan_request(panda_context(),
                   primitive_request({PrimitiveType::kMoveTo, "cup", "tray", beside, {}}, ready(), 0.05, two_boxes()));
  EXPECT_EQ(reply.status, PlanStatus::kInvalidRequest) << reply.message;
  EXPECT_NE(reply.message.find("attached_object"), std::string::npos) << reply.message;
}

TEST(PrimitivePlanner, UnknownNamesAndNaNsAreInvalid) {
  const auto scene = two_boxes();
  const PlanReply unknown = plan_request(
      panda_context(),
      primitive_request({PrimitiveType::kMoveTo, "", "saucer", std::nullopt, {}}, ready(), open_hand(), scene));
  EXPECT_EQ(unknown.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(unknown.message.find("'saucer'"), std::string::npos) << unknown.message;

  const Held held = grasped_cup();
  Pose nan_pose{Eigen::Vector3d(std::nan(""), 0.0, 0.0), Eigen::Quaterniond::Identity()};
  const PlanReply nan_relative =
      plan_request(panda_context(), primitive_request({PrimitiveType::kMoveTo, "cup", "tray", nan_pose, {}}, held.state,
                                                      held.width, held.scene, held.attached));
  EXPECT_EQ(nan_relative.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(nan_relative.message.find("relative_pose"), std::string::npos) << nan_relative.message;
  const PlanReply nan_pattern = plan_request(
      panda_context(), primitive_request({PrimitiveType::kMovePattern, "cup", "tray", std::nullopt, {Pose{}, nan_pose}},
                                         held.state, held.width, held.scene, held.attached));
  EXPECT_EQ(nan_pattern.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(nan_pattern.message.find("pattern pose 1"), std::string::npos) << nan_pattern.message;
}

TEST(PrimitivePlanner, ObjectWiderThanTheFingersHasNoGrasp) {
  std::vector<SceneObject> scene{
      table(), {"crate", ShapeType::kBox, {0.09, 0.12, 0.06}, Pose{Eigen::Vector3d(0.5, 0.0, 0.03), yaw(0.4)}}};
  const PlanReply reply = plan_request(
      panda_context(),
      primitive_request({PrimitiveType::kMoveTo, "", "crate", std::nullopt, {}}, ready(), open_hand(), scene));
  EXPECT_EQ(reply.status, PlanStatus::kNoIkSolution) << reply.message;
  EXPECT_NE(reply.message.find("no top grasp"), std::string::npos) << reply.message;
}

// A box between two others whose gap is 2 cm wider than the open fingers' outer faces: the real
// hand fits there (1 cm each side), so the pick is planned.
TEST(PrimitivePlanner, GraspBetweenTwoBoxesWhereTheHandFits) {
  const double gap = open_hand() + 2.0 * finger_depth() + 0.02;
  // Only the box's x (4 cm) fits between the fingers, so they close along x, towards its neighbours.
  const auto box = [](const std::string& name, double x) {
    return SceneObject{name, ShapeType::kBox, {0.04, 0.10, 0.08}, Pose{Eigen::Vector3d(x, 0.0, 0.04), yaw(0.0)}};
  };
  const std::vector<SceneObject> scene{table(), box("left", 0.5 - 0.5 * gap - 0.02), box("target", 0.5),
                                       box("right", 0.5 + 0.5 * gap + 0.02)};
  const PlanReply approached = plan_request(
      panda_context(),
      primitive_request({PrimitiveType::kMoveTo, "", "target", std::nullopt, {}}, ready(), open_hand(), scene));
  ASSERT_EQ(approached.status, PlanStatus::kSuccess) << approached.message;
  const Eigen::Vector3d fingers = panda().tip_pose(last_state(approached)).linear().col(1);
  EXPECT_GT(std::abs(fingers.x()), 0.99) << "the fingers close along " << fingers.transpose();
  const PlanReply closed =
      plan_request(panda_context(), primitive_request({PrimitiveType::kGrasp, "target", "", std::nullopt, {}},
                                                      last_state(approached), open_hand(), scene));
  EXPECT_EQ(closed.status, PlanStatus::kSuccess) << closed.message;
}

TEST(PrimitivePlanner, GraspAwayFromTheObjectIsInvalid) {
  const PlanReply reply = plan_request(
      panda_context(),
      primitive_request({PrimitiveType::kGrasp, "cup", "", std::nullopt, {}}, ready(), open_hand(), two_boxes()));
  EXPECT_EQ(reply.status, PlanStatus::kInvalidRequest) << reply.message;
}

TEST(PrimitivePlanner, PatternOnTheTableFollowsTheStrokes) {
  const Held held = grasped_cup();
  // The cup's bottom on the table's top (the table's centre is 0.02 m below it), three strokes.
  const double z = 0.02 + 0.04;
  std::vector<Pose> pattern;
  for (const auto& [x, y] :
       std::vector<std::pair<double, double>>{{-0.05, 0.0}, {0.05, 0.0}, {0.05, 0.08}, {-0.05, 0.08}}) {
    pattern.push_back({Eigen::Vector3d(x, y, z), yaw(0.3)});
  }
  const PlanRequest request = primitive_request({PrimitiveType::kMovePattern, "cup", "table", std::nullopt, pattern},
                                                held.state, held.width, held.scene, held.attached);
  const PlanReply reply = plan_request(panda_context(), request);
  ASSERT_EQ(reply.status, PlanStatus::kSuccess) << reply.message;
  const Check check = recheck(reply, request, {{}, {"table"}});
  EXPECT_EQ(check.collisions, 0u) << check.first_problem;
  EXPECT_EQ(check.limit_violations, 0u) << check.first_problem;
  const Eigen::Isometry3d reached = panda().tip_pose(last_state(reply)) * held.attached.pose.to_isometry();
  const Eigen::Isometry3d asked = table().pose.to_isometry() * pattern.back().to_isometry();
  EXPECT_LT((reached.translation() - asked.translation()).norm(), 0.001);
  EXPECT_LT(Eigen::Quaterniond(reached.linear()).angularDistance(Eigen::Quaterniond(asked.linear())), 0.5 * pi / 180.0);
  // The strokes pass through every pattern pose.
  for (const auto& pose : pattern) {
    const Eigen::Vector3d point = (table().pose.to_isometry() * pose.to_isometry()).translation();
    double nearest = 1.0;
    for (const auto& sample : reply.trajectory.points) {
      nearest = std::min(
          nearest,
          ((panda().tip_pose(state_of(sample)) * held.attached.pose.to_isometry()).translation() - point).norm());
    }
    EXPECT_LT(nearest, 0.002);
  }
}

TEST(PrimitivePlanner, MoveAwayWithAReleasePosePutsTheObjectDownThere) {
  // docs/algorithm.md, "Primitives": move_away(o) carries the release pose of an object put down away from any other.
  const Held held = grasped_cup();
  const Pose release_pose{Eigen::Vector3d(0.35, 0.3, 0.04), yaw(0.5)};  // on the table's top
  const PlanRequest request = primitive_request({PrimitiveType::kMoveAway, "cup", "", release_pose, {}}, held.state,
                                                held.width, held.scene, held.attached);
  const PlanReply reply = plan_request(panda_context(), request);
  ASSERT_EQ(reply.status, PlanStatus::kSuccess) << reply.message;
  const Check check = recheck(reply, request, {{}, {"table"}});
  EXPECT_EQ(check.collisions, 0u) << check.first_problem;
  EXPECT_EQ(check.limit_violations, 0u) << check.first_problem;
  const Eigen::Isometry3d reached = panda().tip_pose(last_state(reply)) * held.attached.pose.to_isometry();
  EXPECT_LT((reached.translation() - release_pose.position).norm(), 0.001);
  EXPECT_LT(Eigen::Quaterniond(reached.linear()).angularDistance(release_pose.orientation), 0.5 * pi / 180.0);

  // A release pose inside the other box is refused as a goal in collision; one with nothing held
  // is an invalid request.
  const Pose inside_tray{Eigen::Vector3d(0.5, -0.15, 0.04), yaw(0.0)};
  const PlanReply blocked =
      plan_request(panda_context(), primitive_request({PrimitiveType::kMoveAway, "cup", "", inside_tray, {}},
                                                      held.state, held.width, held.scene, held.attached));
  EXPECT_EQ(blocked.status, PlanStatus::kGoalInCollision) << blocked.message;
  EXPECT_NE(blocked.message.find("tray"), std::string::npos) << blocked.message;
  const PlanReply empty_hand = plan_request(
      panda_context(),
      primitive_request({PrimitiveType::kMoveAway, "cup", "", release_pose, {}}, ready(), open_hand(), two_boxes()));
  EXPECT_EQ(empty_hand.status, PlanStatus::kInvalidRequest) << empty_hand.message;
}

// A grasp's relative_pose (the hand w.r.t. the object) says which finger axis to take: the one
// nearer its hand y, whichever is nearer in joint space (the executive asks for the fingers off
// the faces a later primitive brings against something).
TEST(PrimitivePlanner, GraspTakesTheFingerAxisItsRelativePoseAsksFor) {
  const std::vector<SceneObject> scene{
      table(), {"glass", ShapeType::kBox, {0.05, 0.05, 0.10}, Pose{Eigen::Vector3d(0.45, 0.1, 0.05), yaw(0.3)}}};
  const Eigen::Matrix3d glass = scene[1].pose.orientation.toRotationMatrix();
  const auto fingers_across = [&](const std::optional<Pose>& asked) {
    const PlanReply reply =
        plan_request(panda_context(),
                     primitive_request({PrimitiveType::kMoveTo, "", "glass", asked, {}}, ready(), open_hand(), scene));
    EXPECT_EQ(reply.status, PlanStatus::kSuccess) << reply.message;
    if (reply.status != PlanStatus::kSuccess) return Eigen::Vector3d(Eigen::Vector3d::Zero());
    return Eigen::Vector3d(glass.transpose() * panda().tip_pose(last_state(reply)).linear().col(1));
  };
  // The hand w.r.t. the glass, z down, its y axis along the glass's axis `axis`.
  const auto hand_along = [](const Eigen::Vector3d& axis) {
    Eigen::Matrix3d hand;
    hand.col(1) = axis;
    hand.col(2) = -Eigen::Vector3d::UnitZ();
    hand.col(0) = hand.col(1).cross(hand.col(2));
    return Pose{Eigen::Vector3d(0.0, 0.0, 0.03), Eigen::Quaterniond(hand)};
  };
  const Eigen::Vector3d nearest = fingers_across(std::nullopt);
  ASSERT_GT(nearest.head<2>().cwiseAbs().maxCoeff(), 0.999) << "across one of the glass's horizontal axes";
  const Eigen::Vector3d other = Eigen::Vector3d::UnitZ().cross(nearest);
  EXPECT_GT(std::abs(fingers_across(hand_along(other)).dot(other)), 0.999) << "the other axis, when asked for";
  EXPECT_GT(std::abs(fingers_across(hand_along(nearest)).dot(nearest)), 0.999);
  // Asked for 40 degrees off the other axis: still the nearer of the two.
  const Eigen::Vector3d skewed = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * other;
  EXPECT_GT(std::abs(fingers_across(hand_along(skewed)).dot(other)), 0.999);
}

// A glass held 0.03 m above the table beside another as tall, the demonstrated pose overlapping
// it (box approximations of round glasses): by 3 mm, the place moves away until they no longer
// overlap and is approached from above; by more than the 0.03 m it moves, the held glass would
// pass through the other from above, so it comes from the side. Beside a low tray, 1 mm from it,
// it comes from above to the asked pose.
TEST(PrimitivePlanner, PlaceBesideATallerTargetComesFromTheSide) {
  const SceneObject glass_1{
      "glass_1", ShapeType::kBox, {0.05, 0.05, 0.15}, Pose{Eigen::Vector3d(0.4, 0.15, 0.075), yaw(0.3)}};
  std::vector<SceneObject> scene{table(), glass_1};
  const PlanReply approached = plan_request(
      panda_context(),
      primitive_request({PrimitiveType::kMoveTo, "", "glass_1", std::nullopt, {}}, ready(), open_hand(), scene));
  ASSERT_EQ(approached.status, PlanStatus::kSuccess) << approached.message;
  const PlanReply closed =
      plan_request(panda_context(), primitive_request({PrimitiveType::kGrasp, "glass_1", "", std::nullopt, {}},
                                                      last_state(approached), open_hand(), scene));
  ASSERT_EQ(closed.status, PlanStatus::kSuccess) << closed.message;
  SceneObject held = glass_1;
  held.pose = Pose::from_isometry(panda().tip_pose(last_state(closed)).inverse() * glass_1.pose.to_isometry());
  // Which faces of the glass the fingers hold: it is put against one of the others.
  const Eigen::Vector3d fingers = held.pose.orientation.toRotationMatrix().transpose().col(1);
  const bool fingers_on_x = std::abs(fingers.x()) > std::abs(fingers.y());

  struct Placed {
    std::string message;
    double moved{-1.0};  // m, the reached place from the asked one, away from the target
  };
  const auto place = [&](const SceneObject& target, double overlap) {
    const double reach = 0.5 * target.dimensions[0] + 0.5 * glass_1.dimensions[0] - overlap;
    Pose relative{fingers_on_x ? Eigen::Vector3d(0.0, reach, 0.0) : Eigen::Vector3d(-reach, 0.0, 0.0),
                  Eigen::Quaterniond::Identity()};
    relative.position.z() = 0.03 + 0.5 * glass_1.dimensions[2] - target.pose.position.z();
    const PlanRequest request = primitive_request({PrimitiveType::kMoveTo, "glass_1", target.name, relative, {}},
                                                  last_state(closed), closed.gripper_width, {table(), target}, held);
    const PlanReply reply = plan_request(panda_context(), request);
    EXPECT_EQ(reply.status, PlanStatus::kSuccess) << reply.message;
    Placed placed{reply.message};
    if (reply.status == PlanStatus::kSuccess) {
      const Eigen::Isometry3d reached = panda().tip_pose(last_state(reply)) * held.pose.to_isometry();
      const Eigen::Isometry3d asked = target.pose.to_isometry() * relative.to_isometry();
      Eigen::Vector3d away = asked.translation() - target.pose.position;
      away.z() = 0.0;
      placed.moved = (reached.translation() - asked.translation()).dot(away.normalized());
      EXPECT_LT((reached.translation() - asked.translation() - placed.moved * away.normalized()).norm(), 0.001);
      const Check check = recheck(reply, request, {{}, {"table", target.name}});
      EXPECT_EQ(check.collisions, 0u) << check.first_problem;
    }
    return placed;
  };
  const SceneObject glass_2{
      "glass_2", ShapeType::kBox, {0.05, 0.05, 0.15}, Pose{Eigen::Vector3d(0.45, -0.1, 0.075), yaw(-0.2)}};
  const Placed moved_away = place(glass_2, 0.003);
  EXPECT_EQ(moved_away.message.find("from the side"), std::string::npos) << moved_away.message;
  EXPECT_GT(moved_away.moved, 0.003 - 0.001);
  EXPECT_LT(moved_away.moved, 0.003 + 0.002);
  const Placed deep = place(glass_2, 0.035);
  EXPECT_NE(deep.message.find("from the side"), std::string::npos) << deep.message;
  EXPECT_NEAR(deep.moved, 0.0, 0.001);
  // The held glass's bottom below the tray's top, as beside glass_2, but not 0.10 m above it.
  SceneObject tray{"tray", ShapeType::kBox, {0.05, 0.05, 0.06}, glass_2.pose};
  tray.pose.position.z() = 0.03;
  const Placed low = place(tray, -0.001);
  EXPECT_EQ(low.message.find("from the side"), std::string::npos) << low.message;
  EXPECT_NEAR(low.moved, 0.0, 0.001);
}

// A bar 0.03 m across on the table, picked across its short axis (the planned approach and
// grasp), and the base-frame direction the fingers open along.
struct HeldBar {
  SceneObject bar;
  Eigen::VectorXd state;
  double width{0.0};
  Eigen::Vector3d fingers;
};

HeldBar grasped_bar() {
  const SceneObject bar{"bar", ShapeType::kBox, {0.3, 0.03, 0.03}, Pose{Eigen::Vector3d(0.5, 0.0, 0.015), yaw(0.2)}};
  const std::vector<SceneObject> scene{table(), bar};
  const PlanReply closed = picked("bar", scene);
  const Eigen::Vector3d fingers = panda().tip_pose(last_state(closed)).linear().col(1);
  return {bar, last_state(closed), closed.gripper_width, fingers};
}

// The hand's clearance (its links at `width`) from `object` alone.
double hand_clearance(const SceneObject& object, const Eigen::VectorXd& q, double width) {
  CollisionWorld world(panda(), without_self_pairs());
  world.set_objects({object});
  for (const auto& link : panda().links()) {
    if (std::find(kHandLinks.begin(), kHandLinks.end(), link.name) == kHandLinks.end()) {
      world.allow(link.name, object.name);
    }
  }
  return world.clearance(q, width);
}

TEST(PrimitivePlanner, ReleaseOpensAsFarAsLettingGoNeedsAndKeepsClearOfWhatLiesBeside) {
  const HeldBar held = grasped_bar();
  // Another bar beside it, parallel, on the side a finger opens to, `gap` (m) from the nearest
  // point of the hand as it holds the bar (the finger's mesh narrows towards its tip, so the gap is
  // measured, not taken from the finger's depth).
  const auto beside = [&](double offset) {
    SceneObject other = held.bar;
    other.name = "neighbour";
    const Eigen::Vector3d across = Eigen::Vector3d(held.fingers.x(), held.fingers.y(), 0.0).normalized();
    other.pose.position += (held.bar.dimensions[1] + offset) * across;
    return other;
  };
  const auto neighbour = [&](double gap) {
    double lo = 0.0;
    double hi = 0.1;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (hand_clearance(beside(mid), held.state, held.width) < gap ? lo : hi) = mid;
    }
    return beside(hi);
  };
  const auto release = [&](std::vector<SceneObject> scene) {
    scene.insert(scene.begin(), {table(), held.bar});
    return plan_request(panda_context(), primitive_request({PrimitiveType::kRelease, "bar", "", std::nullopt, {}},
                                                           held.state, held.width, scene));
  };
  const double across = held.bar.dimensions[1];

  // Alone, and with a neighbour far enough: the bar's width and kReleaseGap a side.
  for (const double gap : {-1.0, 0.013}) {
    SCOPED_TRACE(gap < 0.0 ? "alone" : "neighbour 13 mm from the hand");
    const PlanReply opened = release(gap < 0.0 ? std::vector<SceneObject>{} : std::vector{neighbour(gap)});
    ASSERT_EQ(opened.status, PlanStatus::kSuccess) << opened.message;
    EXPECT_NEAR(opened.gripper_width, across + 2.0 * kReleaseGap, 1e-3);
    if (gap > 0.0) {
      EXPECT_GE(hand_clearance(neighbour(gap), held.state, opened.gripper_width), kReleaseClearance);
    }
  }
  // A neighbour nearer: less opening, the fingers still kReleaseClearance from it (less FCL's
  // 0.1 mm distance tolerance).
  const SceneObject near = neighbour(0.006);
  ASSERT_GT(hand_clearance(near, held.state, held.width), kReleaseClearance);
  const PlanReply narrow = release({near});
  ASSERT_EQ(narrow.status, PlanStatus::kSuccess) << narrow.message;
  EXPECT_LT(narrow.gripper_width, across + 2.0 * kReleaseGap - 1e-4);
  EXPECT_GE(narrow.gripper_width, across + 2.0 * kLeastReleaseGap - 1e-9);
  EXPECT_GE(hand_clearance(near, held.state, narrow.gripper_width), kReleaseClearance - 1e-4);
  // One already within kReleaseClearance of a finger: no opening lets go without nearing it.
  const SceneObject touching = neighbour(0.0025);
  ASSERT_GT(hand_clearance(touching, held.state, held.width), 0.0);
  const PlanReply blocked = release({touching});
  EXPECT_EQ(blocked.status, PlanStatus::kGoalInCollision) << blocked.message;
  EXPECT_NE(blocked.message.find("'neighbour'"), std::string::npos) << blocked.message;
}

TEST(PrimitivePlanner, MotionsBesideOrOnAnObjectAreTimedSlower) {
  // The release's only motion is its retreat from the object just let go of: every sample within
  // kNearContactSpeed of the joints' velocity and acceleration limits.
  const HeldBar held = grasped_bar();
  const PlanReply opened =
      plan_request(panda_context(), primitive_request({PrimitiveType::kRelease, "bar", "", std::nullopt, {}},
                                                      held.state, held.width, {table(), held.bar}));
  ASSERT_EQ(opened.status, PlanStatus::kSuccess) << opened.message;
  double velocity = 0.0;
  double acceleration = 0.0;
  for (const auto& point : opened.trajectory.points) {
    for (std::size_t j = 0; j < 7; ++j) {
      velocity = std::max(velocity, std::abs(point.velocities[j]) / panda().limits()[j].velocity);
      acceleration = std::max(acceleration, std::abs(point.accelerations[j]) / panda().limits()[j].acceleration);
    }
  }
  EXPECT_LE(velocity, kNearContactSpeed + 1e-6);
  EXPECT_LE(acceleration, kNearContactSpeed + 1e-6);
  EXPECT_GT(std::max(velocity, acceleration), 0.5 * kNearContactSpeed) << "time-optimal within the slower limits";
}

TEST(PrimitivePlanner, PatternPosesInsideTheTargetAreRaisedOntoItsTop) {
  const Held held = grasped_cup();
  const SceneObject& tray = held.scene[1];
  // The cup's centre over the tray, its bottom 3 mm into the tray's top (the tray's centre is
  // half its height below it), three strokes.
  const double resting = 0.5 * tray.dimensions[2] + 0.5 * held.attached.dimensions[2];
  std::vector<Pose> pattern;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{-0.01, 0.0}, {0.01, 0.0}, {0.01, 0.01}}) {
    pattern.push_back({Eigen::Vector3d(x, y, resting - 0.003), yaw(0.0)});
  }
  const PlanRequest request = primitive_request({PrimitiveType::kMovePattern, "cup", "tray", std::nullopt, pattern},
                                                held.state, held.width, held.scene, held.attached);
  const PlanReply reply = plan_request(panda_context(), request);
  ASSERT_EQ(reply.status, PlanStatus::kSuccess) << reply.message;
  // Over the tray (after the lift off the table and the carry), the cup's bottom never below the
  // tray's top, and on it along the strokes.
  SceneObject cup = held.attached;
  const double top = tray.pose.position.z() + 0.5 * tray.dimensions[2];
  double lowest = 1.0;
  for (const auto& point : reply.trajectory.points) {
    cup.pose = Pose::from_isometry(panda().tip_pose(state_of(point)) * held.attached.pose.to_isometry());
    if ((cup.pose.position - tray.pose.position).head<2>().norm() > 0.02) continue;
    lowest = std::min(lowest, cup.pose.position.z() - half_extent(cup, Eigen::Vector3d::UnitZ()));
  }
  EXPECT_GT(lowest, top - 2e-4) << "the cup " << (top - lowest) * 1000 << " mm into the tray";
  EXPECT_LT(lowest, top + 2e-4) << "the strokes rest on the tray";
  const Eigen::Isometry3d reached = panda().tip_pose(last_state(reply)) * held.attached.pose.to_isometry();
  const Eigen::Isometry3d asked = tray.pose.to_isometry() * pattern.back().to_isometry();
  EXPECT_LT((reached.translation() - asked.translation()).head<2>().norm(), 0.001) << "raised, not moved aside";
  EXPECT_NEAR(reached.translation().z() - asked.translation().z(), 0.003, 2e-4);
}

}  // namespace
}  // namespace showme::planner
