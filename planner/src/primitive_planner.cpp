#include "showme/planner/primitive_planner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <exception>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "request_support.hpp"
#include "showme/core/error.hpp"
#include "showme/core/scene_object_geometry.hpp"
#include "showme/planner/cartesian_path.hpp"
#include "showme/planner/collision_world.hpp"
#include "showme/planner/inverse_kinematics.hpp"
#include "showme/planner/trajectory_timing.hpp"

namespace showme::planner {
namespace {

using detail::refused;

// A held object deeper than this (m) in something at its place pose is in collision there, not
// resting on it.
constexpr double kContactTolerance = 0.002;
// move_away retreats first when the hand is nearer than this (m) to the object.
constexpr double kNearObject = 0.05;
// A pattern pose inside its target is raised onto the target's surface to within this (m).
constexpr double kSurfaceResolution = 1e-4;
// Release searches its opening down in steps of this (m).
constexpr double kOpeningStep = 0.0005;
// The grasp must find the tip within this (m) of the object's shape.
constexpr double kGraspReach = 0.01;
// Joint motions through free space keep this far (m) from every object where their ends allow it:
// the arm under impedance control lags its plan, and a path that grazes an object in the plan
// strikes it in the physics world (docs/planner.md, "Clearance").
constexpr double kMotionClearance = 0.02;
// A place beside its target that overlaps it moves away in steps of this (m), up to the most.
constexpr double kSideClearanceStep = 0.001;
constexpr double kMaxSideClearance = 0.03;

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// Why a primitive cannot be planned; thrown inside the planner and turned into the reply.
struct Refusal {
  PlanStatus status;
  std::string message;
  // The sampling's bad luck rather than the problem's: planning it afresh may well succeed.
  bool worth_retrying{false};
};

// Attempts at a primitive whose timed path cut a corner into an obstacle, within its time limit.
constexpr int kMaxAttempts = 3;

[[nodiscard]] Refusal refusal(PlanStatus status, std::string message) { return {status, std::move(message)}; }

Eigen::Isometry3d shifted(const Eigen::Isometry3d& pose, const Eigen::Vector3d& by) {
  Eigen::Isometry3d moved = pose;
  moved.translation() += by;
  return moved;
}

// Which scene objects the world should let a body touch: for a world per segment.
struct WorldSetup {
  bool held{true};                         // the held object attached
  std::vector<std::string> hand_contacts;  // objects the hand's links may touch
  std::vector<std::string> held_contacts;  // objects the held object may touch
  double padding{0.0};                     // m added to every object's shape on each side
};

// A straight line down onto, or a joint motion to above, a goal: one way to approach it.
struct Approach {
  Eigen::Isometry3d above;
  Eigen::Isometry3d at;
  std::string what;    // e.g. "grasp of 'cup' across its y axis"
  bool beside{false};  // `above` is kApproachDistance beside `at`, not above it
  // Of the approaches from above, those of a lower rank are taken first, whatever their cost: a
  // grasp across the finger axis that relative_pose asks for before one across the other axis.
  int rank{0};
};

class PrimitivePlanner {
 public:
  PrimitivePlanner(const PlanningContext& context, const PlanRequest& request)
      : context_(context),
        model_(context.model()),
        max_opening_(model_.hand().max_opening()),
        request_(request),
        primitive_(request.goal_primitive),
        ik_(model_),
        started_(std::chrono::steady_clock::now()),
        current_(detail::to_vector(request.start_positions)),
        width_(request.start_gripper_width),
        held_(request.attached_object) {}

  PlanReply plan() {
    check_names();
    switch (primitive_.type) {
      case PrimitiveType::kMoveTo:
        if (primitive_.object.empty() || primitive_.target.empty()) {
          approach_grasp(primitive_.object.empty() ? primitive_.target : primitive_.object);
        } else {
          place();
        }
        break;
      case PrimitiveType::kGrasp:
        grasp();
        break;
      case PrimitiveType::kRelease:
        release();
        break;
      case PrimitiveType::kMoveAway:
        move_away();
        break;
      case PrimitiveType::kMovePattern:
        move_pattern();
        break;
    }
    return reply();
  }

 private:
  // --- the request --------------------------------------------------------------------------

  [[nodiscard]] std::string notation() const { return primitive_notation(primitive_); }

  [[nodiscard]] const SceneObject* scene_object(const std::string& name) const {
    const auto found = std::find_if(request_.scene.begin(), request_.scene.end(),
                                    [&](const SceneObject& o) { return o.name == name; });
    return found == request_.scene.end() ? nullptr : &*found;
  }

  [[nodiscard]] bool known(const std::string& name) const {
    return scene_object(name) != nullptr || (held_ && held_->name == name);
  }

  // Every name the primitive gives is a scene object or the held object, and its poses are usable.
  void check_names() const {
    if (primitive_.object.empty() && primitive_.target.empty()) {
      throw refusal(PlanStatus::kInvalidRequest, fmt::format("{} names no object", notation()));
    }
    for (const auto* name : {&primitive_.object, &primitive_.target}) {
      if (!name->empty() && !known(*name)) {
        throw refusal(PlanStatus::kInvalidRequest,
                      fmt::format("{}: no object named '{}' in the scene or the hand", notation(), *name));
      }
    }
    if (primitive_.relative_pose && !detail::unit_pose(*primitive_.relative_pose)) {
      throw refusal(PlanStatus::kInvalidRequest,
                    fmt::format("{}: relative_pose is not finite or its quaternion not of unit length", notation()));
    }
    for (std::size_t i = 0; i < primitive_.pattern.size(); ++i) {
      if (!detail::unit_pose(primitive_.pattern[i])) {
        throw refusal(
            PlanStatus::kInvalidRequest,
            fmt::format("{}: pattern pose {} is not finite or its quaternion not of unit length", notation(), i));
      }
    }
  }

  // The held object, which must be `name`.
  [[nodiscard]] const SceneObject& held(const std::string& name) const {
    if (!held_) {
      throw refusal(PlanStatus::kInvalidRequest,
                    fmt::format("{} needs '{}' in the hand, and attached_object is empty", notation(), name));
    }
    if (held_->name != name) {
      throw refusal(PlanStatus::kInvalidRequest,
                    fmt::format("{}: the hand holds '{}', not '{}'", notation(), held_->name, name));
    }
    return *held_;
  }

  void require_empty_hand() const {
    if (held_) {
      throw refusal(PlanStatus::kInvalidRequest,
                    fmt::format("{}: the hand holds '{}'; release it first", notation(), held_->name));
    }
  }

  [[nodiscard]] const SceneObject& in_scene(const std::string& name) const {
    const SceneObject* object = scene_object(name);
    if (object == nullptr) {
      throw refusal(PlanStatus::kInvalidRequest, fmt::format("{}: '{}' is not a scene object", notation(), name));
    }
    return *object;
  }

  // The scene as the planner checks it: the held object is in the hand, not where the scene had it.
  [[nodiscard]] std::vector<SceneObject> scene() const {
    std::vector<SceneObject> objects;
    for (const auto& object : request_.scene) {
      if (!held_ || object.name != held_->name) objects.push_back(object);
    }
    for (const auto& object : extra_objects_) objects.push_back(object);
    return objects;
  }

  // --- worlds and segments ------------------------------------------------------------------

  CollisionWorld& world(const WorldSetup& setup) {
    CollisionWorld& made = worlds_.emplace_back(model_, context_.self_collision());
    setups_.push_back(setup);
    setups_.back().held = setup.held && held_.has_value();  // as built: with an object in the hand or not
    std::vector<std::string> held_contacts = request_.allowed_contacts;
    held_contacts.insert(held_contacts.end(), setup.held_contacts.begin(), setup.held_contacts.end());
    std::vector<SceneObject> objects = scene();
    for (auto& object : objects) {
      for (double& dimension : object.dimensions) dimension += 2.0 * setup.padding;
    }
    detail::populate_world(made, objects, setup.held ? held_ : std::nullopt, held_contacts);
    for (const auto& object : setup.hand_contacts) {
      for (const auto& link : CollisionWorldOptions{}.end_effector_links) {
        if (model_.link_index(link) && made.has_object(object)) made.allow(link, object);
      }
    }
    return made;
  }

  // The setup `world` was built with (one of worlds_).
  [[nodiscard]] const WorldSetup& setup_of(const CollisionWorld& world) const {
    for (std::size_t index = 0; index < worlds_.size(); ++index) {
      if (&worlds_[index] == &world) return setups_[index];
    }
    throw std::logic_error("primitive planner: a world it did not build");
  }

  // Whether `world` lets the hand or the held object touch something: its segments go slower.
  [[nodiscard]] bool near_contact(const CollisionWorld& world) const {
    const WorldSetup& setup = setup_of(world);
    return !setup.hand_contacts.empty() || (setup.held && !setup.held_contacts.empty());
  }

  // `free` with kMotionClearance around every object, for a joint motion from the current state to
  // `goal`; nullptr when either end is nearer than that to something (a grasp's own object, a
  // neighbour): the motion then keeps only to `free`.
  [[nodiscard]] const CollisionWorld* with_clearance(const CollisionWorld& free, const Eigen::VectorXd& goal) {
    if (setup_of(free).padding > 0.0) return nullptr;
    WorldSetup setup = setup_of(free);
    setup.padding = kMotionClearance;
    const CollisionWorld& padded = world(setup);
    if (padded.in_collision(current_, width_) || padded.in_collision(goal, width_)) return nullptr;
    return &padded;
  }

  // A joint motion from the current state to `goal` in `free`, with kMotionClearance where the ends
  // allow it and where a path with it is found in time; the world it keeps to.
  [[nodiscard]] std::pair<detail::JointMotion, const CollisionWorld*> joint_motion_in(const CollisionWorld& free,
                                                                                      const Eigen::VectorXd& goal) {
    if (const CollisionWorld* padded = with_clearance(free, goal)) {
      auto motion = detail::joint_motion(model_, padded->validity_function(width_), current_, goal, request_.planner,
                                         0.5 * time_left());
      planning_time_s_ += motion.planning_time_s;
      simplification_time_s_ += motion.simplification_time_s;
      if (motion.status == PlanStatus::kSuccess) return {std::move(motion), padded};
    }
    auto motion =
        detail::joint_motion(model_, free.validity_function(width_), current_, goal, request_.planner, time_left());
    planning_time_s_ += motion.planning_time_s;
    simplification_time_s_ += motion.simplification_time_s;
    return {std::move(motion), &free};
  }

  [[nodiscard]] double time_left() const {
    return request_.time_limit_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  }

  void check_start(const CollisionWorld& world) const {
    if (auto refusal_reply = detail::start_refusal(world, current_, width_)) {
      throw refusal(refusal_reply->status, fmt::format("{}: {}", notation(), refusal_reply->message));
    }
  }

  void add_segment(std::vector<Eigen::VectorXd> path, const CollisionWorld& world, std::string what) {
    current_ = path.back();
    segments_.push_back(
        {std::move(path), world.validity_function(width_), near_contact(world) ? kNearContactSpeed : 1.0});
    segment_names_.push_back(std::move(what));
  }

  [[nodiscard]] CartesianPath line(const Eigen::VectorXd& from, const Eigen::Isometry3d& to,
                                   const CollisionWorld& world) const {
    const double width = width_;
    return plan_cartesian_path(
        ik_, world.validity_function(width), from, to, {},
        [&world, width](const Eigen::VectorXd& q) { return detail::collision_text(world, q, width); });
  }

  [[nodiscard]] static PlanStatus status_of(const CartesianPath& path) {
    return path.status == CartesianPathStatus::kUnreachable ? PlanStatus::kNoIkSolution : PlanStatus::kPlanningFailed;
  }

  // A straight line of the tip from the current state to `to`, or the refusal naming `what`.
  void add_line(const Eigen::Isometry3d& to, const CollisionWorld& world, const std::string& what) {
    const CartesianPath path = line(current_, to, world);
    if (path.status != CartesianPathStatus::kSuccess) {
      throw refusal(status_of(path), fmt::format("{}: {}: {}", notation(), what, path.message));
    }
    add_segment(path.waypoints, world, what);
  }

  void add_joint_motion(const Eigen::VectorXd& goal, const CollisionWorld& world, const std::string& what) {
    if ((goal - current_).cwiseAbs().maxCoeff() < 1e-9) return;
    const auto [motion, kept_to] = joint_motion_in(world, goal);
    if (motion.status != PlanStatus::kSuccess)
      throw refusal(motion.status, fmt::format("{}: {}: {}", notation(), what, motion.message));
    add_segment(motion.path, *kept_to, what);
  }

  // A joint motion to above one of the approaches and the straight line down to it: of those whose
  // line can be followed, the one of the lowest rank whose state above is nearest the current
  // state (one from the side only when no approach from above can be followed). The refusal is
  // the one of the approach that got furthest.
  void add_approach(const std::vector<Approach>& approaches, const CollisionWorld& free,
                    const CollisionWorld& descent) {
    struct Option {
      double cost;
      Eigen::VectorXd above;
      std::vector<Eigen::VectorXd> down;
      const Approach* approach;
    };
    std::vector<Option> options;
    std::optional<Refusal> failure;
    int failure_stage = -1;
    const auto fail = [&](int stage, PlanStatus status, std::string message) {
      if (stage > failure_stage) {
        failure_stage = stage;
        failure = refusal(status, fmt::format("{}: {}", notation(), std::move(message)));
      }
    };
    for (const auto& approach : approaches) {
      const auto above = detail::goal_states(ik_, free, approach.above, current_, width_);
      if (above.status != PlanStatus::kSuccess) {
        fail(0, above.status,
             fmt::format("{}: {:.2f} m {} it, {}", approach.what, kApproachDistance,
                         approach.beside ? "beside" : "above", above.message));
        continue;
      }
      for (const auto& q : above.states) {
        const CartesianPath down = line(q, approach.at, descent);
        if (down.status == CartesianPathStatus::kSuccess) {
          options.push_back({(q - current_).norm(), q, down.waypoints, &approach});
          break;
        }
        fail(1, status_of(down), fmt::format("{}: the straight descent: {}", approach.what, down.message));
      }
    }
    // An approach from the side is a fallback: it is taken only when none from above can be.
    std::stable_sort(options.begin(), options.end(), [](const Option& a, const Option& b) {
      return std::tuple(a.approach->beside, a.approach->rank, a.cost) <
             std::tuple(b.approach->beside, b.approach->rank, b.cost);
    });
    for (const auto& option : options) {
      if (time_left() <= 0.0) {
        fail(3, PlanStatus::kTimeout,
             fmt::format("{}: the time limit of {} s ran out", option.approach->what, request_.time_limit_s));
        break;
      }
      const auto [motion, kept_to] = joint_motion_in(free, option.above);
      if (motion.status != PlanStatus::kSuccess) {
        fail(2, motion.status,
             fmt::format("{}: the joint motion to {:.2f} m {} it: {}", option.approach->what, kApproachDistance,
                         option.approach->beside ? "beside" : "above", motion.message));
        continue;
      }
      if (!motion.path.empty() && (motion.path.back() - motion.path.front()).cwiseAbs().maxCoeff() > 1e-9) {
        add_segment(motion.path, *kept_to, fmt::format("joint motion to above the {}", option.approach->what));
      }
      add_segment(option.down, descent,
                  fmt::format("{} of {:.2f} m to the {}", option.approach->beside ? "approach" : "descent",
                              kApproachDistance, option.approach->what));
      return;
    }
    throw failure.value_or(refusal(PlanStatus::kPlanningFailed, fmt::format("{}: no approach to try", notation())));
  }

  // The scene objects the held object would collide with at `pose` (base frame).
  [[nodiscard]] std::vector<std::string> touched_by_held(const Eigen::Isometry3d& pose) {
    CollisionWorld probe = context_.collision_world();
    probe.set_objects(scene());
    // Any arm state carries the object to `pose` when it sits at tip^-1 pose in the tip frame;
    // the arm's own contacts are left out below.
    SceneObject object = *held_;
    object.pose = Pose::from_isometry(model_.tip_pose(current_).inverse() * pose);
    probe.attach(object);
    std::vector<std::string> touched;
    for (const auto& pair : probe.all_collisions(current_, width_)) {
      const std::string* other = pair.first == object.name    ? &pair.second
                                 : pair.second == object.name ? &pair.first
                                                              : nullptr;
      if (other != nullptr && probe.has_object(*other)) touched.push_back(*other);
    }
    return touched;
  }

  // What the held object at `pose` touches or rests on: what it collides with there or a little
  // lower (an exact contact is a collision for some of FCL's queries and not for others).
  [[nodiscard]] std::vector<std::string> resting_on(const Eigen::Isometry3d& pose) {
    std::vector<std::string> touched = touched_by_held(pose);
    for (auto& below : touched_by_held(shifted(pose, -kContactTolerance * kUp))) {
      if (std::find(touched.begin(), touched.end(), below) == touched.end()) touched.push_back(std::move(below));
    }
    return touched;
  }

  [[nodiscard]] Eigen::Isometry3d tip() const { return model_.tip_pose(current_); }

  // `object` alone with the hand: no self pairs and the arm's other links unchecked, so the
  // world's clearance is the hand's (its links and fingers) from `object`.
  [[nodiscard]] CollisionWorld hand_and(const SceneObject& object) const {
    CollisionWorldOptions only_object;
    only_object.self_collision_exclusions.emplace();
    for (std::size_t i = 0; i < model_.links().size(); ++i) {
      for (std::size_t j = i + 1; j < model_.links().size(); ++j) {
        only_object.self_collision_exclusions->emplace_back(model_.links()[i].name, model_.links()[j].name);
      }
    }
    CollisionWorld alone(model_, only_object);
    alone.set_objects({object});
    const auto& hand = CollisionWorldOptions{}.end_effector_links;
    for (const auto& link : model_.links()) {
      if (std::find(hand.begin(), hand.end(), link.name) == hand.end()) alone.allow(link.name, object.name);
    }
    return alone;
  }

  [[nodiscard]] Eigen::Isometry3d held_pose() const { return tip() * held_->pose.to_isometry(); }

  // When the held object rests on something (it was just grasped, or placed), a straight lift
  // with those contacts allowed, so the joint motion after it starts free.
  void lift_if_resting(const std::string& name) {
    const auto resting = resting_on(held_pose());
    CollisionWorld& lifting = world({.held = true, .hand_contacts = {}, .held_contacts = resting});
    check_start(lifting);
    if (!resting.empty()) {
      add_line(shifted(tip(), kApproachDistance * kUp), lifting,
               fmt::format("lift of {:.2f} m of '{}' off '{}'", kApproachDistance, name, fmt::join(resting, "', '")));
    }
  }

  // --- the primitives -----------------------------------------------------------------------

  // move_to(o) for a grasp: a top grasp, hand z down, the fingers across a horizontal axis of o
  // (its yaw or yaw + 90 degrees, each either way round) along which it fits between them. With a
  // relative_pose (the hand w.r.t. o), the axis nearer its hand y axis is tried first.
  void approach_grasp(const std::string& name) {
    require_empty_hand();
    const SceneObject& object = in_scene(name);
    width_ = max_opening_;
    CollisionWorld& free = world({.held = false, .hand_contacts = {}, .held_contacts = {}});
    check_start(free);
    CollisionWorld& descent = world({.held = false, .hand_contacts = {name}, .held_contacts = {}});

    const Eigen::Matrix3d axes = object.pose.orientation.normalized().toRotationMatrix();
    Eigen::Vector3d first = axes.col(0) - axes.col(0).dot(kUp) * kUp;
    if (first.norm() < 0.1) first = axes.col(1) - axes.col(1).dot(kUp) * kUp;  // x nearly vertical
    first.normalize();
    const Eigen::Vector3d second = kUp.cross(first);
    const double opening = max_opening_ - kFingerMargin;
    const double height = 2.0 * half_extent(object, kUp);
    const double top = object.pose.position.z() + 0.5 * height;
    const Eigen::Vector3d grasp_point(object.pose.position.x(), object.pose.position.y(),
                                      top - std::min(kGraspDepth, 0.5 * height));

    // Which axis the fingers should take: the one the asked-for hand y is nearer (none at 45 deg).
    std::optional<Eigen::Vector3d> asked;
    if (primitive_.relative_pose) {
      Eigen::Vector3d y = object.pose.to_isometry().linear() * primitive_.relative_pose->to_isometry().linear().col(1);
      y -= y.dot(kUp) * kUp;
      if (y.norm() > 0.1 && std::abs(std::abs(y.normalized().dot(first)) - std::abs(y.normalized().dot(second))) > 1e-3)
        asked = y.normalized();
    }
    const auto rank = [&](const Eigen::Vector3d& axis) {
      return asked && std::abs(asked->dot(axis)) < std::abs(asked->dot(kUp.cross(axis))) ? 1 : 0;
    };

    std::vector<Approach> approaches;
    const std::pair<Eigen::Vector3d, const char*> across[] = {{first, "first"}, {second, "second"}};
    for (const auto& [axis, label] : across) {
      if (2.0 * half_extent(object, axis) > opening + 1e-9) continue;  // an object of exactly `opening` fits
      for (const double sign : {1.0, -1.0}) {
        const Eigen::Vector3d y = sign * axis;
        const Eigen::Vector3d z = -kUp;
        Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
        at.linear().col(0) = y.cross(z);
        at.linear().col(1) = y;
        at.linear().col(2) = z;
        at.translation() = grasp_point;
        approaches.push_back(
            {shifted(at, kApproachDistance * kUp), at,
             fmt::format("grasp of '{}' across its {} horizontal axis{}", name, label, sign > 0 ? "" : ", hand turned"),
             false, rank(axis)});
      }
    }
    if (approaches.empty()) {
      throw refusal(
          PlanStatus::kNoIkSolution,
          fmt::format("{}: no top grasp: '{}' is {:.3f} m and {:.3f} m across its horizontal axes, wider than the "
                      "{:.3f} m the open fingers take with a {:.3f} m margin",
                      notation(), name, 2.0 * half_extent(object, first), 2.0 * half_extent(object, second), opening,
                      kFingerMargin));
    }
    add_approach(approaches, free, descent);
    gripper_note_ = fmt::format("fingers open to {:.3f} m", width_);
  }

  // grasp(o): the fingers close on o where the hand is.
  void grasp() {
    require_empty_hand();
    const SceneObject& object = in_scene(primitive_.object);
    const Eigen::Isometry3d hand = tip();
    const double away = outside_by(object, hand.translation());
    if (away > kGraspReach) {
      throw refusal(PlanStatus::kInvalidRequest,
                    fmt::format("{}: the tip is {:.3f} m from '{}', not between the fingers; plan move_to({}) first",
                                notation(), away, object.name, object.name));
    }
    const double across = 2.0 * half_extent(object, hand.linear().col(1));
    if (across > max_opening_ + 1e-9) {
      throw refusal(PlanStatus::kInvalidRequest,
                    fmt::format("{}: '{}' is {:.3f} m across the fingers, wider than their {:.3f} m opening",
                                notation(), object.name, across, max_opening_));
    }
    width_ = across;
    CollisionWorld& holding = world({.held = false, .hand_contacts = {object.name}, .held_contacts = {}});
    check_start(holding);
    add_segment({current_}, holding, "no arm motion");
    gripper_note_ = fmt::format("fingers close to {:.3f} m across '{}'", width_, object.name);
  }

  // release(o): the fingers open to o's width across them plus kReleaseGap a side (at most the
  // hand's opening; narrower, down to kLeastReleaseGap a side, where that is not free or comes
  // within kReleaseClearance of another body), then a straight retreat along -hand z; o stays
  // where it is, as a scene object.
  void release() {
    const std::string& name = primitive_.object;
    if (held_ && held_->name != name) {
      throw refusal(PlanStatus::kInvalidRequest,
                    fmt::format("{}: the hand holds '{}', not '{}'", notation(), held_->name, name));
    }
    SceneObject released;
    if (const SceneObject* object = scene_object(name)) {
      released = *object;
    } else {
      // Not passed as a scene object yet: it stays where the hand holds it.
      released = held(name);
      released.pose = Pose::from_isometry(held_pose());
      extra_objects_.push_back(released);
    }
    held_.reset();
    CollisionWorld& open = world({.held = false, .hand_contacts = {name}, .held_contacts = {}});
    check_start(open);
    width_ = release_opening(released, open);
    add_line(shifted(tip(), -kApproachDistance * tip().linear().col(2)), open,
             fmt::format("retreat of {:.2f} m from '{}'", kApproachDistance, name));
    gripper_note_ = fmt::format("fingers open to {:.3f} m", width_);
  }

  // The width the fingers open to to let go of `released`: see release().
  [[nodiscard]] double release_opening(const SceneObject& released, const CollisionWorld& open) const {
    const double across = std::max(width_, 2.0 * half_extent(released, tip().linear().col(1)));
    const double widest = std::min(max_opening_, across + 2.0 * kReleaseGap);
    const double narrowest = std::min(max_opening_, across + 2.0 * kLeastReleaseGap);
    if (width_ >= narrowest) return width_;  // already open: o was let go of
    // The bodies a finger could come near while opening, and how near the hand is to each now.
    struct Near {
      std::string name;
      CollisionWorld alone;
      double before;
    };
    std::vector<Near> near;
    for (const auto& other : scene()) {
      if (other.name == released.name) continue;
      CollisionWorld alone = hand_and(other);
      const double before = alone.clearance(current_, width_);
      if (before < kReleaseClearance + 0.5 * (widest - width_)) near.push_back({other.name, std::move(alone), before});
    }
    // The first body that `width` brings too near, or none.
    const auto too_near = [&](double width) -> const Near* {
      for (const auto& body : near) {
        // 0.1 mm: FCL's distance tolerance.
        if (body.alone.clearance(current_, width) < std::min(kReleaseClearance, body.before) - 1e-4) return &body;
      }
      return nullptr;
    };
    for (double width = widest; width >= narrowest - 1e-9; width -= kOpeningStep) {
      if (!open.in_collision(current_, width) && too_near(width) == nullptr) return width;
    }
    const Near* blocking = too_near(narrowest);
    throw refusal(PlanStatus::kGoalInCollision,
                  fmt::format("{}: the fingers cannot open {:.3f} m beyond '{}' without {}", notation(),
                              narrowest - across, released.name,
                              blocking != nullptr
                                  ? fmt::format("coming within {:.3f} m of '{}'", kReleaseClearance, blocking->name)
                                  : fmt::format("a collision: {}", detail::collision_text(open, current_, narrowest))));
  }

  // move_away(o): with a release pose (docs/algorithm.md, "Primitives": the held object put down away from any other
  // object, its pose in the base frame), a placement there, as move_to(o, bg) does. Without one,
  // a straight retreat along -hand z when the hand is still at o, then a joint motion to the
  // ready pose.
  void move_away() {
    const std::string& name = primitive_.object.empty() ? primitive_.target : primitive_.object;
    if (held_ && held_->name != name) {
      throw refusal(PlanStatus::kInvalidRequest,
                    fmt::format("{}: the hand holds '{}', not '{}'", notation(), held_->name, name));
    }
    if (primitive_.relative_pose) {
      if (!held_) {
        throw refusal(PlanStatus::kInvalidRequest,
                      fmt::format("{}: a release pose is given but the hand holds nothing to put there", notation()));
      }
      place_at(primitive_.relative_pose->to_isometry(), nullptr, fmt::format("put-down of '{}'", name));
      return;
    }
    if (model_.dof() != 7) {
      throw refusal(PlanStatus::kInvalidRequest,
                    fmt::format("{}: the ready pose is the Panda's, for 7 joints, not {}", notation(), model_.dof()));
    }
    bool near = false;
    std::vector<std::string> resting;
    if (held_) {
      resting = resting_on(held_pose());
      near = !resting.empty();
    } else {
      // Near means the hand at o; the arm may pass close to a tall object anywhere.
      near = hand_and(in_scene(name)).clearance(current_, width_) < kNearObject;
    }
    CollisionWorld& retreating = world({.held = true, .hand_contacts = {name}, .held_contacts = resting});
    check_start(retreating);
    if (near) {
      add_line(shifted(tip(), -kApproachDistance * tip().linear().col(2)), retreating,
               fmt::format("retreat of {:.2f} m from '{}'", kApproachDistance, name));
    }
    CollisionWorld& free = world({.held = true, .hand_contacts = {}, .held_contacts = {}});
    if (!near) check_start(free);
    add_joint_motion(ready_positions(), free, "joint motion to the ready pose");
    gripper_note_ = fmt::format("fingers stay at {:.3f} m", width_);
  }

  // move_to(o, bg): o, held, to pose(bg) * relative_pose (on top of bg, centred, in its current
  // orientation without one): a lift when it rests on something, a joint motion to 0.10 m above
  // the place and a straight descent, o allowed to touch bg and what it rests on there.
  void place() {
    const std::string& name = primitive_.object;
    const SceneObject& object = held(name);
    if (primitive_.target == name) {
      throw refusal(PlanStatus::kInvalidRequest,
                    fmt::format("{}: an object cannot be placed relative to itself", notation()));
    }
    const SceneObject& target = in_scene(primitive_.target);
    Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
    if (primitive_.relative_pose) {
      goal = target.pose.to_isometry() * primitive_.relative_pose->to_isometry();
    } else {
      goal.linear() = held_pose().linear();
      SceneObject oriented = object;
      oriented.pose.orientation = Eigen::Quaterniond(goal.linear());
      goal.translation() = target.pose.position + (half_extent(target, kUp) + half_extent(oriented, kUp)) * kUp;
    }
    place_at(goal, &target, fmt::format("place of '{}' at '{}'", name, target.name));
  }

  // The held object to `goal` (base frame): a lift when it rests on something, a joint motion to
  // 0.10 m above the goal and a straight descent, the object allowed to touch `target` (when
  // given) and what it rests on there; inside anything else at the goal, kGoalInCollision.
  void place_at(Eigen::Isometry3d goal, const SceneObject* target, const std::string& description) {
    const SceneObject& object = *held_;
    lift_if_resting(object.name);
    if (target != nullptr) goal = clear_of_side(goal, *target);
    std::vector<std::string> contacts = resting_on(goal);
    for (const auto& inside : touched_by_held(shifted(goal, kContactTolerance * kUp))) {
      if (target == nullptr || inside != target->name) {
        throw refusal(PlanStatus::kGoalInCollision,
                      fmt::format("{}: at its place pose '{}' would be inside '{}'", notation(), object.name, inside));
      }
    }
    if (target != nullptr) contacts.push_back(target->name);
    CollisionWorld& free = world({.held = true, .hand_contacts = {}, .held_contacts = {}});
    CollisionWorld& descent = world({.held = true, .hand_contacts = {}, .held_contacts = contacts});
    const Eigen::Isometry3d at = goal * object.pose.to_isometry().inverse();
    std::vector<Approach> approaches{{shifted(at, kApproachDistance * kUp), at, description}};
    if (target != nullptr) {
      // Put beside its target below the target's top (a glass against another), the object may
      // have to come from the side: from above it would pass through the target.
      SceneObject placed = object;
      placed.pose = Pose::from_isometry(goal);
      const double bottom = goal.translation().z() - half_extent(placed, kUp);
      Eigen::Vector3d away = goal.translation() - target->pose.position;
      away.z() = 0.0;
      if (bottom < target->pose.position.z() + half_extent(*target, kUp) && away.norm() > 1e-6) {
        approaches.push_back({shifted(at, kApproachDistance * away.normalized()), at,
                              fmt::format("{} from the side", description), true});
      }
    }
    add_approach(approaches, free, descent);
    gripper_note_ = fmt::format("fingers stay at {:.3f} m", width_);
  }

  // A goal beside `target` (the held object's bottom below its top, its centre outside its
  // footprint) where the held object overlaps it, as boxes standing for round things do (a glass
  // against another), moved horizontally away from the target until they no longer overlap: one
  // rigid object cannot be put inside another, and the arm could not leave it there.
  [[nodiscard]] Eigen::Isometry3d clear_of_side(const Eigen::Isometry3d& goal, const SceneObject& target) {
    SceneObject placed = *held_;
    placed.pose = Pose::from_isometry(goal);
    const Eigen::Vector3d level(goal.translation().x(), goal.translation().y(), target.pose.position.z());
    const double top = target.pose.position.z() + half_extent(target, kUp);
    if (goal.translation().z() - half_extent(placed, kUp) >= top || outside_by(target, level) <= 0.0) return goal;
    Eigen::Vector3d away = goal.translation() - target.pose.position;
    away.z() = 0.0;
    away.normalize();
    for (double moved = 0.0; moved <= kMaxSideClearance; moved += kSideClearanceStep) {
      const Eigen::Isometry3d at = shifted(goal, moved * away);
      const auto touched = touched_by_held(shifted(at, kContactTolerance * kUp));
      if (std::find(touched.begin(), touched.end(), target.name) == touched.end()) return at;
    }
    return goal;
  }

  // `pose` (the held object's, base frame) where it would put the object's centre over `target`
  // and the object into it, raised until the object rests on it (within kSurfaceResolution); any
  // other pose as it is (one beside the target, pressing against its side, is the pattern's).
  [[nodiscard]] Eigen::Isometry3d raised_onto(const Eigen::Isometry3d& pose, const SceneObject& target) const {
    const Eigen::Vector3d below(pose.translation().x(), pose.translation().y(), target.pose.position.z());
    if (outside_by(target, below) > 0.0) return pose;
    CollisionWorld probe = context_.collision_world();
    probe.set_objects({target});
    SceneObject object = *held_;
    // As in touched_by_held: the object at tip^-1 pose in the tip frame is at `pose` whatever the
    // arm's state, and only its pairs with the target count.
    const Eigen::Isometry3d to_tip = model_.tip_pose(current_).inverse();
    const auto inside = [&](double lift) {
      object.pose = Pose::from_isometry(to_tip * shifted(pose, lift * kUp));
      probe.attach(object);
      const auto pairs = probe.all_collisions(current_, width_);
      return std::any_of(pairs.begin(), pairs.end(), [&](const CollidingPair& pair) {
        return (pair.first == object.name && pair.second == target.name) ||
               (pair.first == target.name && pair.second == object.name);
      });
    };
    if (!inside(0.0)) return pose;
    SceneObject placed = *held_;
    placed.pose = Pose::from_isometry(pose);
    // Raised by both heights, the object is above the target wherever it was.
    double low = 0.0;
    double high = 2.0 * (half_extent(target, kUp) + half_extent(placed, kUp));
    if (inside(high)) return pose;
    while (high - low > kSurfaceResolution) {
      const double middle = 0.5 * (low + high);
      (inside(middle) ? low : high) = middle;
    }
    return shifted(pose, high * kUp);
  }

  // move_pattern(o, bg): o, held, along pattern (its poses in bg's frame, each raised onto bg's
  // top where it would put o inside bg from above): a joint motion to 0.10 m above the first pose, a
  // descent, then straight strokes through the others, o allowed to touch bg. A stroke presses o
  // onto bg no harder than the arm's tracking does: a pose inside bg would push o up in the
  // fingers.
  void move_pattern() {
    const std::string& name = primitive_.object;
    const SceneObject& object = held(name);
    const SceneObject& target = in_scene(primitive_.target);
    if (primitive_.pattern.empty())
      throw refusal(PlanStatus::kInvalidRequest, fmt::format("{}: the pattern has no pose", notation()));
    std::vector<Eigen::Isometry3d> tips;
    for (const auto& pose : primitive_.pattern) {
      tips.push_back(raised_onto(target.pose.to_isometry() * pose.to_isometry(), target) *
                     object.pose.to_isometry().inverse());
    }
    lift_if_resting(name);
    CollisionWorld& free = world({.held = true, .hand_contacts = {}, .held_contacts = {}});
    CollisionWorld& contact = world({.held = true, .hand_contacts = {}, .held_contacts = {target.name}});
    add_approach(
        {{shifted(tips.front(), kApproachDistance * kUp), tips.front(), fmt::format("pattern on '{}'", target.name)}},
        free, contact);
    // The strokes are one segment: their corners may be blended, the descent before them is not.
    std::vector<Eigen::VectorXd> strokes{current_};
    for (std::size_t i = 1; i < tips.size(); ++i) {
      const CartesianPath stroke = line(strokes.back(), tips[i], contact);
      if (stroke.status != CartesianPathStatus::kSuccess) {
        throw refusal(status_of(stroke),
                      fmt::format("{}: stroke {} of {}: {}", notation(), i, tips.size() - 1, stroke.message));
      }
      strokes.insert(strokes.end(), stroke.waypoints.begin() + 1, stroke.waypoints.end());
    }
    if (strokes.size() > 1)
      add_segment(strokes, contact, fmt::format("{} strokes on '{}'", tips.size() - 1, target.name));
    gripper_note_ = fmt::format("fingers stay at {:.3f} m", width_);
  }

  // --- the reply ----------------------------------------------------------------------------

  PlanReply reply() {
    const double planned = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    const auto timing = std::chrono::steady_clock::now();
    const TimedPath timed = time_segments(model_, segments_, request_.velocity_scaling, request_.acceleration_scaling);
    if (!timed.collision_free) {
      Refusal why =
          refusal(PlanStatus::kPlanningFailed,
                  fmt::format("{}: the timed path touches an obstacle between its checked states", notation()));
      why.worth_retrying = true;
      throw why;
    }
    PlanReply reply;
    reply.status = PlanStatus::kSuccess;
    reply.trajectory = timed.trajectory;
    reply.gripper_width = width_;
    reply.planning_time_s = planned - simplification_time_s_;
    reply.simplification_time_s = simplification_time_s_;
    reply.parameterization_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - timing).count();
    reply.message = fmt::format("{}: {} first; {}; {:.3f} s of motion", notation(), gripper_note_,
                                fmt::join(segment_names_, ", then "), timed.duration_s);
    return reply;
  }

  const PlanningContext& context_;
  const RobotModel& model_;
  const double max_opening_;  // the hand's, m
  const PlanRequest& request_;
  const Primitive& primitive_;
  InverseKinematics ik_;
  std::chrono::steady_clock::time_point started_;
  Eigen::VectorXd current_;
  double width_;
  std::optional<SceneObject> held_;
  std::vector<SceneObject> extra_objects_;
  std::deque<CollisionWorld> worlds_;  // a deque: the segments' validity functions refer to them
  std::vector<WorldSetup> setups_;     // each world's, by index
  std::vector<PathSegment> segments_;
  std::vector<std::string> segment_names_;
  std::string gripper_note_;
  double planning_time_s_{0.0};
  double simplification_time_s_{0.0};
};

}  // namespace

Eigen::VectorXd ready_positions() {
  constexpr double kPi = std::numbers::pi;
  Eigen::VectorXd q(7);
  q << 0.0, -kPi / 4, 0.0, -3 * kPi / 4, 0.0, kPi / 2, kPi / 4;
  return q;
}

PlanReply plan_primitive(const PlanningContext& context, const PlanRequest& request) {
  if (const auto problem = detail::common_problem(context.model(), request); !problem.empty()) {
    return refused(PlanStatus::kInvalidRequest, problem);
  }
  const auto start = std::chrono::steady_clock::now();
  PlanRequest attempt = request;
  try {
    for (int attempts = 1;; ++attempts) {
      try {
        PrimitivePlanner planner(context, attempt);
        return planner.plan();
      } catch (const Refusal& why) {
        // The time-optimal path between checked states may bend into an obstacle the samples
        // passed by; another sampling rarely does. The whole request keeps its time limit.
        const double left =
            request.time_limit_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!why.worth_retrying || attempts >= kMaxAttempts || left < 0.1 * request.time_limit_s) {
          return refused(why.status, attempts == 1
                                         ? why.message
                                         : fmt::format("{} (attempt {} of {})", why.message, attempts, kMaxAttempts));
        }
        attempt.time_limit_s = left;
      }
    }
  } catch (const InvalidInputError& error) {
    return refused(PlanStatus::kInvalidRequest, error.what());
  } catch (const std::exception& error) {
    return refused(PlanStatus::kPlanningFailed, fmt::format("planning failed: {}", error.what()));
  }
}

}  // namespace showme::planner
