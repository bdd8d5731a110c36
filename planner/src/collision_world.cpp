#include "showme/planner/collision_world.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <utility>

#include "showme/core/error.hpp"

namespace showme::planner {
namespace {

using Kind = CollisionShape::Kind;

// An axis-aligned box, tested inline: FCL's AABB overlap is an out-of-line call, and the broad
// phase of one query runs a few hundred of them.
struct Box {
  Eigen::Vector3d lo{Eigen::Vector3d::Zero()};
  Eigen::Vector3d hi{Eigen::Vector3d::Zero()};
  [[nodiscard]] bool overlaps(const Box& other) const {
    return (lo.array() <= other.hi.array()).all() && (other.lo.array() <= hi.array()).all();
  }
  // The distance between the boxes (0 when they overlap): a lower bound of the shapes' distance.
  [[nodiscard]] double gap(const Box& other) const {
    return (other.lo - hi).cwiseMax(lo - other.hi).cwiseMax(0.0).norm();
  }
  void grow(const Box& other) {
    lo = lo.cwiseMin(other.lo);
    hi = hi.cwiseMax(other.hi);
  }
};

// The tight box of a shape at a pose, instead of FCL's bounding cube of the shape's bounding
// sphere (a long capsule's cube would overlap half the arm).
Box tight_box(const Eigen::Isometry3d& pose, Kind kind, const Eigen::Vector3d& size) {
  const Eigen::Matrix3d& r = pose.linear();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (kind) {
    case Kind::kBox:
      half = r.cwiseAbs() * (0.5 * size);
      break;
    case Kind::kSphere:
      half = Eigen::Vector3d::Constant(size[0]);
      break;
    case Kind::kCapsule:
      half = r.col(2).cwiseAbs() * (0.5 * size[1]) + Eigen::Vector3d::Constant(size[0]);
      break;
    case Kind::kCylinder: {
      const Eigen::Vector3d axis = r.col(2);
      for (int i = 0; i < 3; ++i) {
        half[i] = std::abs(axis[i]) * 0.5 * size[1] + size[0] * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i]));
      }
      break;
    }
  }
  const Eigen::Vector3d centre = pose.translation();
  return {centre - half, centre + half};
}

// A lower bound, within 1e-7 m, of the distance between a capsule (radius, length along its z
// axis) and a box (full sizes): FCL takes this pair through GJK, the certificate's costliest
// query. The distance from the box of a point moving along the capsule's segment is convex and
// (segment length)-Lipschitz in the segment parameter, so a golden-section search brackets its
// minimum and the bracket's width bounds what the search may have missed.
double capsule_box_distance(const Eigen::Isometry3d& capsule, double radius, double length, const Eigen::Isometry3d& box,
                            const Eigen::Vector3d& size) {
  const Eigen::Isometry3d to_box = box.inverse() * capsule;
  const Eigen::Vector3d p0 = to_box * Eigen::Vector3d(0.0, 0.0, -0.5 * length);
  const Eigen::Vector3d p1 = to_box * Eigen::Vector3d(0.0, 0.0, 0.5 * length);
  const Eigen::Vector3d half = 0.5 * size;
  const auto outside = [&](double t) {
    const Eigen::Vector3d q = p0 + t * (p1 - p0);
    return (q - q.cwiseMax(-half).cwiseMin(half)).norm();
  };
  constexpr double kRatio = 0.6180339887498949;
  double a = 0.0;
  double b = 1.0;
  double x1 = b - kRatio * (b - a);
  double x2 = a + kRatio * (b - a);
  double f1 = outside(x1);
  double f2 = outside(x2);
  while ((b - a) * length > 1e-7) {
    if (f1 <= f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - kRatio * (b - a);
      f1 = outside(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + kRatio * (b - a);
      f2 = outside(x2);
    }
  }
  const double best = std::min({f1, f2, outside(0.0), outside(1.0)});
  return best - (b - a) * length - radius;
}

// The largest distance of a point of the shape from its frame's origin.
double bounding_radius(Kind kind, const Eigen::Vector3d& size) {
  switch (kind) {
    case Kind::kBox:
      return 0.5 * size.norm();
    case Kind::kSphere:
      return size[0];
    case Kind::kCapsule:
      return size[0] + 0.5 * size[1];
    case Kind::kCylinder:
      return std::hypot(size[0], 0.5 * size[1]);
  }
  return 0.0;
}

// A collision object placed with the tight box as its AABB (what the dynamic AABB tree and the
// narrow phase read).
class BoundedObject : public fcl::CollisionObjectd {
 public:
  using fcl::CollisionObjectd::CollisionObjectd;
  void place(const Eigen::Isometry3d& pose, const Box& box) {
    setTransform(pose);
    aabb = fcl::AABBd(box.lo, box.hi);
  }
  void place(const Eigen::Isometry3d& pose, Kind kind, const Eigen::Vector3d& size) { place(pose, tight_box(pose, kind, size)); }
};

std::shared_ptr<fcl::CollisionGeometryd> make_geometry(Kind kind, const Eigen::Vector3d& size) {
  switch (kind) {
    case Kind::kBox:
      return std::make_shared<fcl::Boxd>(size[0], size[1], size[2]);
    case Kind::kSphere:
      return std::make_shared<fcl::Sphered>(size[0]);
    case Kind::kCapsule:
      return std::make_shared<fcl::Capsuled>(size[0], size[1]);
    case Kind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(size[0], size[1]);
  }
  return nullptr;
}

bool touching(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  const fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

// The distance between two shapes, minus the penetration depth when they intersect. The unsigned
// query first: exact for the pairs FCL solves in closed form (sphere-box, sphere-capsule, ...),
// where the signed one goes through GJK/EPA (1e-4 m off); it answers -1 for intersecting pairs.
double signed_distance(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  const double distance = fcl::distance(&a, &b, request, result);
  if (distance > 0.0) return distance;
  request.enable_signed_distance = true;
  fcl::DistanceResultd depth;
  return std::min(0.0, fcl::distance(&a, &b, request, depth));
}

struct LinkShape {
  std::size_t link{0};
  Kind kind{Kind::kBox};
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
};

struct ShapePair {
  std::size_t a{0};
  std::size_t b{0};
};

Kind shape_kind(ShapeType type) {
  switch (type) {
    case ShapeType::kBox:
      return Kind::kBox;
    case ShapeType::kCylinder:
      return Kind::kCylinder;
    case ShapeType::kSphere:
      return Kind::kSphere;
  }
  return Kind::kBox;
}

// Checked and normalized copy of a scene or attached object.
SceneObject validated(const SceneObject& object, const char* what) {
  if (object.name.empty()) throw InvalidInputError(fmt::format("{} without a name", what));
  const std::size_t used = object.shape == ShapeType::kBox ? 3 : object.shape == ShapeType::kCylinder ? 2 : 1;
  for (std::size_t i = 0; i < used; ++i) {
    if (!std::isfinite(object.dimensions[i]) || object.dimensions[i] <= 0.0) {
      throw InvalidInputError(fmt::format("{} '{}': dimension {} is {}, not a positive number of metres", what,
                                          object.name, i, object.dimensions[i]));
    }
  }
  if (!object.pose.is_finite() || object.pose.orientation.norm() < 1e-9) {
    throw InvalidInputError(fmt::format("{} '{}': the pose is not finite or its quaternion is zero", what, object.name));
  }
  SceneObject copy = object;
  copy.pose.orientation.normalize();
  return copy;
}

Eigen::Vector3d shape_size(const SceneObject& object) {
  switch (object.shape) {
    case ShapeType::kBox:
      return {object.dimensions[0], object.dimensions[1], object.dimensions[2]};
    case ShapeType::kCylinder:
      return {object.dimensions[0], object.dimensions[1], 0.0};
    case ShapeType::kSphere:
      return {object.dimensions[0], 0.0, 0.0};
  }
  return Eigen::Vector3d::Zero();
}

struct SceneEntry {
  SceneObject object;
  Kind kind{Kind::kBox};
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};
  Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};
  Box box;
  std::unique_ptr<BoundedObject> fcl_object;
  std::vector<char> allowed_with;  // per body: every link, then the attached object
};

// The per-query state of the robot and the attached object, one set per concurrent caller. The
// FCL objects are placed only when a pair reaches the narrow phase: most states of a plan are
// settled by the boxes alone.
struct Scratch {
  std::vector<std::unique_ptr<BoundedObject>> shapes;
  std::unique_ptr<BoundedObject> attached;
  std::vector<Eigen::Isometry3d> poses;       // per link
  std::vector<Eigen::Isometry3d> transforms;  // per body: every shape, then the attached object
  std::vector<Box> boxes;                     // per body
  std::vector<char> placed;                   // per body: its FCL object is at transforms[body]
  std::vector<const SceneEntry*> candidates;  // scene objects near the robot
  std::unique_ptr<BoundedObject> probe;       // the robot's box, for the scene's AABB tree
};

// Scenes up to this size are scanned box by box; the AABB tree pays off above it.
constexpr std::size_t kTreeThreshold = 16;
// Distances from FCL's GJK are trusted to this much (m): a clearance is reported this much smaller.
constexpr double kDistanceTolerance = 1e-4;
// Certified motions: clearances are measured up to this (m; farther pairs are not queried), a
// step is at least this long in motion bound before bisection, and bisected at most this often.
constexpr double kCertificateCap = 0.03;
constexpr double kMinCertificateStep = 0.002;
constexpr int kMaxBisections = 14;

std::string fingerprint(const RobotModel& model) {
  std::ostringstream out;
  out.precision(17);
  for (const auto& link : model.links()) {
    out << link.name << '|';
    for (const auto& shape : link.shapes) {
      out << static_cast<int>(shape.kind) << ' ' << shape.size.transpose() << ' ' << shape.origin.matrix() << ';';
    }
  }
  const auto dof = static_cast<Eigen::Index>(model.dof());
  Eigen::VectorXd lower(dof);
  Eigen::VectorXd upper(dof);
  for (Eigen::Index i = 0; i < dof; ++i) {
    lower[i] = model.limits()[static_cast<std::size_t>(i)].lower;
    upper[i] = model.limits()[static_cast<std::size_t>(i)].upper;
  }
  for (const Eigen::VectorXd& q : {lower, upper, Eigen::VectorXd(0.5 * (lower + upper))}) {
    for (const auto& pose : model.link_poses(q, 0.04)) out << pose.matrix() << ';';
  }
  return out.str();
}

}  // namespace

struct CollisionWorld::Impl {
  RobotModel model;
  CollisionWorldOptions options;
  std::vector<std::string> link_names;
  std::vector<LinkShape> shapes;
  std::vector<std::vector<std::size_t>> shapes_of_link;
  std::optional<std::size_t> tip_link;  // index of the tip in links(), when it is one of them
  std::size_t attached_body{0};          // body index of the attached object: links().size()

  AllowedCollisions exclusions;
  AllowedCollisions allowed;
  std::set<std::string> attached_contacts;

  std::vector<std::unique_ptr<SceneEntry>> scene;
  fcl::DynamicAABBTreeCollisionManagerd manager;

  std::optional<SceneObject> attached;
  std::shared_ptr<fcl::CollisionGeometryd> attached_geometry;
  Kind attached_kind{Kind::kBox};
  Eigen::Vector3d attached_size{Eigen::Vector3d::Zero()};
  Eigen::Isometry3d attached_origin{Eigen::Isometry3d::Identity()};

  std::vector<ShapePair> self_pairs;
  std::vector<std::size_t> attached_vs_shapes;  // robot shapes the attached object is checked against
  std::vector<std::size_t> scene_order;         // bodies against the scene: attached object, then the shapes from the tip back
  std::vector<double> shape_levers;             // per joint, bound over the shapes: see refresh()
  std::vector<double> levers;                   // per joint, the shapes' and the attached object's

  mutable std::mutex pool_mutex;
  mutable std::vector<std::unique_ptr<Scratch>> pool;

  Impl(RobotModel robot, CollisionWorldOptions world_options) : model(std::move(robot)), options(std::move(world_options)) {
    const auto& links = model.links();
    attached_body = links.size();
    shapes_of_link.resize(links.size());
    for (std::size_t l = 0; l < links.size(); ++l) {
      link_names.push_back(links[l].name);
      for (const auto& shape : links[l].shapes) {
        shapes_of_link[l].push_back(shapes.size());
        shapes.push_back(LinkShape{l, shape.kind, shape.size, shape.origin, make_geometry(shape.kind, shape.size)});
      }
    }
    find_tip();
    scene_order.push_back(shapes.size());
    for (std::size_t b = shapes.size(); b-- > 0;) scene_order.push_back(b);
    const auto& reach = model.joint_reach();
    shape_levers.assign(reach.size(), 0.0);
    for (std::size_t j = 0; j < reach.size(); ++j) {
      for (const auto& shape : shapes) {
        if (reach[j][shape.link] < 0.0) continue;
        shape_levers[j] = std::max(shape_levers[j], lever(reach[j][shape.link], shape.origin, shape.kind, shape.size));
      }
    }
    refresh();
  }

  // Bound of the distance from a joint's axis of a shape's points, its link's origin `reach` from the axis.
  static double lever(double reach, const Eigen::Isometry3d& origin, Kind kind, const Eigen::Vector3d& size) {
    return reach < 0.0 ? 0.0 : reach + origin.translation().norm() + bounding_radius(kind, size);
  }

  void find_tip() {
    const auto dof = static_cast<Eigen::Index>(model.dof());
    Eigen::VectorXd q(dof);
    for (Eigen::Index i = 0; i < dof; ++i) {
      const auto& limit = model.limits()[static_cast<std::size_t>(i)];
      q[i] = 0.3 * limit.lower + 0.7 * limit.upper;
    }
    const auto poses = model.link_poses(q);
    const Eigen::Isometry3d tip = model.tip_pose(q);
    for (std::size_t l = poses.size(); l-- > 0;) {
      if ((poses[l].matrix() - tip.matrix()).cwiseAbs().maxCoeff() < 1e-9) {
        tip_link = l;
        return;
      }
    }
  }

  [[nodiscard]] bool is_link(const std::string& name) const {
    return std::find(link_names.begin(), link_names.end(), name) != link_names.end();
  }

  // Rebuilds the pair lists and the scene objects' allowed masks after any change of the allowed
  // pairs, the scene or the attached object. Drops the scratch pool (its attached object may be stale).
  void refresh() {
    self_pairs.clear();
    for (std::size_t i = 0; i < link_names.size(); ++i) {
      for (std::size_t j = i + 1; j < link_names.size(); ++j) {
        if (exclusions.allowed(link_names[i], link_names[j]) || allowed.allowed(link_names[i], link_names[j])) continue;
        for (const auto a : shapes_of_link[i]) {
          for (const auto b : shapes_of_link[j]) self_pairs.push_back({a, b});
        }
      }
    }
    levers = shape_levers;
    if (attached) {
      const auto& reach = model.joint_reach();
      const std::size_t tip = *model.link_index(model.tip_link());
      for (std::size_t j = 0; j < reach.size(); ++j) {
        levers[j] = std::max(levers[j], lever(reach[j][tip], attached_origin, attached_kind, attached_size));
      }
    }
    attached_vs_shapes.clear();
    if (attached) {
      for (std::size_t s = 0; s < shapes.size(); ++s) {
        const std::string& link = link_names[shapes[s].link];
        const auto& ee = options.end_effector_links;
        if (std::find(ee.begin(), ee.end(), link) != ee.end()) continue;
        if (allowed.allowed(attached->name, link)) continue;
        attached_vs_shapes.push_back(s);
      }
    }
    for (auto& entry : scene) {
      entry->allowed_with.assign(link_names.size() + 1, 0);
      for (std::size_t l = 0; l < link_names.size(); ++l) {
        entry->allowed_with[l] = allowed.allowed(link_names[l], entry->object.name) ? 1 : 0;
      }
      entry->allowed_with[attached_body] =
          attached && (allowed.allowed(attached->name, entry->object.name) || attached_contacts.count(entry->object.name) > 0)
              ? 1
              : 0;
    }
    const std::lock_guard lock(pool_mutex);
    pool.clear();
  }

  void rebuild_manager() {
    manager.clear();
    std::vector<fcl::CollisionObjectd*> objects;
    objects.reserve(scene.size());
    for (auto& entry : scene) objects.push_back(entry->fcl_object.get());
    if (!objects.empty()) manager.registerObjects(objects);
    manager.setup();
  }

  std::unique_ptr<SceneEntry> make_entry(const SceneObject& object) const {
    SceneObject checked = validated(object, "scene object");
    if (is_link(checked.name)) {
      throw InvalidInputError(fmt::format("scene object '{}' has the name of a robot link", checked.name));
    }
    auto entry = std::make_unique<SceneEntry>();
    entry->kind = shape_kind(checked.shape);
    entry->size = shape_size(checked);
    entry->fcl_object = std::make_unique<BoundedObject>(make_geometry(entry->kind, entry->size));
    entry->pose = checked.pose.to_isometry();
    entry->box = tight_box(entry->pose, entry->kind, entry->size);
    entry->fcl_object->place(checked.pose.to_isometry(), entry->box);
    entry->fcl_object->setUserData(entry.get());
    entry->object = std::move(checked);
    return entry;
  }

  std::unique_ptr<Scratch> acquire() const {
    {
      const std::lock_guard lock(pool_mutex);
      if (!pool.empty()) {
        auto scratch = std::move(pool.back());
        pool.pop_back();
        return scratch;
      }
    }
    auto scratch = std::make_unique<Scratch>();
    for (const auto& shape : shapes) scratch->shapes.push_back(std::make_unique<BoundedObject>(shape.geometry));
    if (attached) scratch->attached = std::make_unique<BoundedObject>(attached_geometry);
    const std::size_t bodies = shapes.size() + 1;
    scratch->transforms.assign(bodies, Eigen::Isometry3d::Identity());
    scratch->boxes.assign(bodies, Box{});
    scratch->placed.assign(bodies, 0);
    scratch->candidates.reserve(scene.size());
    scratch->probe = std::make_unique<BoundedObject>(std::make_shared<fcl::Sphered>(1.0));
    return scratch;
  }

  void release(std::unique_ptr<Scratch> scratch) const {
    const std::lock_guard lock(pool_mutex);
    pool.push_back(std::move(scratch));
  }

  [[nodiscard]] std::size_t body_count() const { return shapes.size() + (attached ? 1 : 0); }

  // Poses and boxes of every body; the FCL objects wait for the narrow phase (fcl_body).
  void place(Scratch& scratch, const Eigen::VectorXd& q, double gripper_width) const {
    if (static_cast<std::size_t>(q.size()) != model.dof()) {
      throw InvalidInputError(fmt::format("collision query with {} joint positions for a {}-joint arm", q.size(), model.dof()));
    }
    model.link_poses(q, gripper_width, scratch.poses);
    for (std::size_t s = 0; s < shapes.size(); ++s) {
      scratch.transforms[s] = scratch.poses[shapes[s].link] * shapes[s].origin;
      scratch.boxes[s] = tight_box(scratch.transforms[s], shapes[s].kind, shapes[s].size);
      scratch.placed[s] = 0;
    }
    if (attached) {
      const std::size_t a = shapes.size();
      const Eigen::Isometry3d tip = tip_link ? scratch.poses[*tip_link] : model.tip_pose(q);
      scratch.transforms[a] = tip * attached_origin;
      scratch.boxes[a] = tight_box(scratch.transforms[a], attached_kind, attached_size);
      scratch.placed[a] = 0;
    }
  }

  // Body b's FCL object at its pose (b == shapes.size(): the attached object).
  const BoundedObject& fcl_body(Scratch& scratch, std::size_t b) const {
    BoundedObject& object = b == shapes.size() ? *scratch.attached : *scratch.shapes[b];
    if (scratch.placed[b] == 0) {
      object.place(scratch.transforms[b], scratch.boxes[b]);
      scratch.placed[b] = 1;
    }
    return object;
  }

  [[nodiscard]] CollidingPair shape_pair_names(const ShapePair& pair) const {
    return {link_names[shapes[pair.a].link], link_names[shapes[pair.b].link]};
  }

  [[nodiscard]] std::size_t body_owner(std::size_t b) const { return b == shapes.size() ? attached_body : shapes[b].link; }
  [[nodiscard]] const std::string& body_name(std::size_t b) const {
    return b == shapes.size() ? attached->name : link_names[shapes[b].link];
  }

  static bool gather_callback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
    auto& scratch = *static_cast<Scratch*>(data);
    const fcl::CollisionObjectd* other = a == scratch.probe.get() ? b : a;
    scratch.candidates.push_back(static_cast<const SceneEntry*>(other->getUserData()));
    return false;
  }

  // The scene objects whose boxes come within `margin` of the robot's box (all of a small scene).
  void gather_candidates(Scratch& scratch, double margin) const {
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

  // Collisions in the order self, attached vs arm, robot vs scene (the attached object and the
  // links farthest along the chain first: they are the likeliest to touch). Stops at the first
  // unless `all` is given.
  std::optional<CollidingPair> collide(Scratch& scratch, std::vector<CollidingPair>* all) const {
    std::optional<CollidingPair> first;
    const auto found = [&](CollidingPair pair) {
      if (all != nullptr) all->push_back(pair);
      if (!first) first = std::move(pair);
      return all == nullptr;
    };
    for (const auto& pair : self_pairs) {
      if (!scratch.boxes[pair.a].overlaps(scratch.boxes[pair.b])) continue;
      if (touching(fcl_body(scratch, pair.a), fcl_body(scratch, pair.b)) && found(shape_pair_names(pair))) return first;
    }
    if (attached) {
      const std::size_t a = shapes.size();
      for (const auto s : attached_vs_shapes) {
        if (!scratch.boxes[a].overlaps(scratch.boxes[s])) continue;
        if (touching(fcl_body(scratch, a), fcl_body(scratch, s)) && found({attached->name, link_names[shapes[s].link]})) return first;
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
        if (!touching(fcl_body(scratch, b), *entry->fcl_object)) continue;
        if (found({body_name(b), entry->object.name})) return first;
      }
    }
    return first;
  }

  double clearance(Scratch& scratch) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& pair : self_pairs) {
      best = std::min(best, signed_distance(fcl_body(scratch, pair.a), fcl_body(scratch, pair.b)));
    }
    const std::size_t a = shapes.size();
    if (attached) {
      for (const auto s : attached_vs_shapes) best = std::min(best, signed_distance(fcl_body(scratch, a), fcl_body(scratch, s)));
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

  // min(cap, the smallest distance of a checked pair) less kDistanceTolerance; 0 or less when a
  // pair touches or comes within the tolerance. Only pairs whose boxes come within the running
  // minimum reach FCL's distance query.
  double clearance_within(Scratch& scratch, double cap) const {
    double best = cap;
    const auto consider = [&](std::size_t b, const fcl::CollisionObjectd& other, const Box& other_box,
                              const SceneEntry* entry = nullptr) {
      if (scratch.boxes[b].gap(other_box) >= best) return true;
      double distance = 0.0;
      if (entry != nullptr && entry->kind == Kind::kBox && b < shapes.size() && shapes[b].kind == Kind::kCapsule) {
        distance = capsule_box_distance(scratch.transforms[b], shapes[b].size[0], shapes[b].size[1], entry->pose, entry->size);
      } else {
        fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        distance = fcl::distance(&fcl_body(scratch, b), &other, request, result);
      }
      best = std::min(best, distance);
      return best > kDistanceTolerance;
    };
    for (const auto& pair : self_pairs) {
      if (!consider(pair.a, fcl_body(scratch, pair.b), scratch.boxes[pair.b])) return best - kDistanceTolerance;
    }
    const std::size_t a = shapes.size();
    if (attached) {
      for (const auto s : attached_vs_shapes) {
        if (!consider(a, fcl_body(scratch, s), scratch.boxes[s])) return best - kDistanceTolerance;
      }
    }
    if (!scene.empty()) {
      gather_candidates(scratch, cap);
      for (const std::size_t b : scene_order) {
        if (b == shapes.size() && !attached) continue;
        const std::size_t owner = body_owner(b);
        for (const SceneEntry* entry : scratch.candidates) {
          if (entry->allowed_with[owner] != 0) continue;
          if (!consider(b, *entry->fcl_object, entry->box, entry)) return best - kDistanceTolerance;
        }
      }
    }
    return best - kDistanceTolerance;
  }

  // An upper bound of how far any point of any body moves, relative to the base or to any other
  // link, between the configurations a and b (the levers weighted L1 norm of b - a).
  [[nodiscard]] double motion_bound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    double bound = 0.0;
    for (std::size_t j = 0; j < levers.size(); ++j) {
      bound += levers[j] * std::abs(b[static_cast<Eigen::Index>(j)] - a[static_cast<Eigen::Index>(j)]);
    }
    return bound;
  }

  // Runs `body` with a scratch set taken from the pool and given back afterwards, even on throw.
  template <typename Body>
  auto with_scratch(const Eigen::VectorXd& q, double gripper_width, Body&& body) const {
    struct Lease {
      const Impl& impl;
      std::unique_ptr<Scratch> scratch;
      ~Lease() { impl.release(std::move(scratch)); }
    } lease{*this, acquire()};
    place(*lease.scratch, q, gripper_width);
    return body(*lease.scratch);
  }

  // Whether balls around checked states cover the straight motion p -> x: a state y with
  // motion_bound(p, y) < c_p is free, so the segment is when its bound is below c_p + c_x;
  // otherwise its midpoint is checked and both halves tried. A contact closer than the distance
  // tolerance cannot be proven free: the depth is bounded and the motion refused.
  template <typename Clear>
  bool covered(const Eigen::VectorXd& p, double cp, const Eigen::VectorXd& x, double cx, int depth, Clear& clear) const {
    if (motion_bound(p, x) < cp + cx) return true;
    if (depth >= kMaxBisections) return false;
    const Eigen::VectorXd mid = 0.5 * (p + x);
    const double cm = clear(mid);
    if (cm <= 0.0) return false;
    return covered(p, cp, mid, cm, depth + 1, clear) && covered(mid, cm, x, cx, depth + 1, clear);
  }

  // Every state along the waypoint path within the limits and free. The ball of the last checked
  // state covers the waypoints after it as long as they stay inside (the ball of a norm is convex,
  // so the segments between them too): densely sampled paths, such as a trajectory's 1 ms samples,
  // cost a check only every few samples.
  bool path_free(const std::vector<Eigen::VectorXd>& path, double gripper_width) const {
    for (const auto& q : path) {
      // The joint limits are a box: a segment between states within them stays within them.
      if (static_cast<std::size_t>(q.size()) != model.dof() || !model.within_limits(q)) return false;
    }
    if (path.empty()) return true;
    struct Lease {
      const Impl& impl;
      std::unique_ptr<Scratch> scratch;
      ~Lease() { impl.release(std::move(scratch)); }
    } lease{*this, acquire()};
    Scratch& scratch = *lease.scratch;
    auto clear = [&](const Eigen::VectorXd& q) {
      place(scratch, q, gripper_width);
      return clearance_within(scratch, kCertificateCap);
    };
    const Eigen::VectorXd* centre = &path.front();
    double centre_clearance = clear(*centre);
    if (centre_clearance <= 0.0) return false;
    for (std::size_t i = 1; i < path.size(); ++i) {
      const Eigen::VectorXd& to = path[i];
      if (motion_bound(*centre, to) < centre_clearance) continue;
      // The segment's start lies in the centre's ball: its clearance is at least what is left of it.
      const Eigen::VectorXd& from = path[i - 1];
      const double from_clearance = centre_clearance - motion_bound(*centre, from);
      const double to_clearance = clear(to);
      if (to_clearance <= 0.0 || !walk(from, from_clearance, to, to_clearance, clear)) return false;
      centre = &to;
      centre_clearance = to_clearance;
    }
    return true;
  }

  // The straight motion from p (clearance at least cp) to b (clearance cb) covered by balls:
  // states checked along it where one as clear as the last would just cover the step (no closer
  // than kMinCertificateStep, so that a tight spot is crossed by bisection rather than crawled).
  template <typename Clear>
  bool walk(Eigen::VectorXd p, double cp, const Eigen::VectorXd& b, double cb, Clear& clear) const {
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
};

namespace {

std::vector<SelfCollisionExclusion> sample_exclusions(const RobotModel& model, const SelfCollisionSampling& sampling) {
  CollisionWorldOptions options;
  options.self_collision_exclusions = std::vector<NamePair>{};
  const CollisionWorld world(model, options);
  const auto& links = model.links();
  const auto dof = static_cast<Eigen::Index>(model.dof());

  struct Candidate {
    std::size_t a;
    std::size_t b;
    std::size_t collisions{0};
    std::size_t tested{0};
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < links.size(); ++i) {
    for (std::size_t j = i + 1; j < links.size(); ++j) {
      if (!links[i].shapes.empty() && !links[j].shapes.empty()) candidates.push_back({i, j});
    }
  }
  std::vector<SelfCollisionExclusion> result;
  const auto pair_collides = [&](const std::vector<CollidingPair>& collisions, const Candidate& c) {
    return std::any_of(collisions.begin(), collisions.end(), [&](const CollidingPair& p) {
      return (p.first == links[c.a].name && p.second == links[c.b].name) ||
             (p.first == links[c.b].name && p.second == links[c.a].name);
    });
  };

  Eigen::VectorXd q(dof);
  std::mt19937_64 random(sampling.seed);
  for (std::size_t n = 0; n < sampling.samples; ++n) {
    for (Eigen::Index i = 0; i < dof; ++i) {
      const auto& limit = model.limits()[static_cast<std::size_t>(i)];
      q[i] = std::uniform_real_distribution<double>(limit.lower, limit.upper)(random);
    }
    const double width = std::uniform_real_distribution<double>(0.0, sampling.max_gripper_width)(random);
    const auto collisions = world.all_collisions(q, width);
    for (auto& c : candidates) {
      ++c.tested;
      if (pair_collides(collisions, c)) ++c.collisions;
    }
  }
  for (const auto& c : candidates) {
    if (c.collisions == 0) {
      result.push_back({links[c.a].name, links[c.b].name, ExclusionReason::kNever});
    } else if (static_cast<double>(c.collisions) >= sampling.always_fraction * static_cast<double>(c.tested)) {
      result.push_back({links[c.a].name, links[c.b].name, ExclusionReason::kAlways});
    }
  }
  return result;
}

std::vector<NamePair> cached_default_exclusions(const RobotModel& model) {
  static std::mutex mutex;
  static std::map<std::string, std::vector<NamePair>> cache;
  const std::string key = fingerprint(model);
  {
    const std::lock_guard lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  std::vector<NamePair> pairs;
  for (const auto& exclusion : sample_exclusions(model, {})) pairs.emplace_back(exclusion.first, exclusion.second);
  const std::lock_guard lock(mutex);
  cache.emplace(key, pairs);
  return pairs;
}

}  // namespace

std::vector<SelfCollisionExclusion> sample_self_collision_exclusions(const RobotModel& model,
                                                                     const SelfCollisionSampling& sampling) {
  if (!(sampling.always_fraction > 0.0 && sampling.always_fraction <= 1.0) || !(sampling.max_gripper_width >= 0.0)) {
    throw InvalidInputError("self-collision sampling: always_fraction must be in (0, 1] and max_gripper_width >= 0");
  }
  return sample_exclusions(model, sampling);
}

CollisionWorld::CollisionWorld(RobotModel model, CollisionWorldOptions options) {
  std::optional<std::vector<NamePair>> exclusions = std::move(options.self_collision_exclusions);
  options.self_collision_exclusions.reset();
  if (!exclusions) exclusions = cached_default_exclusions(model);
  impl_ = std::make_unique<Impl>(std::move(model), std::move(options));
  impl_->exclusions.allow(*exclusions);
  impl_->options.self_collision_exclusions = std::move(exclusions);
  impl_->refresh();
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

const RobotModel& CollisionWorld::model() const { return impl_->model; }

void CollisionWorld::set_objects(const std::vector<SceneObject>& objects) {
  std::vector<std::unique_ptr<SceneEntry>> entries;
  std::set<std::string> names;
  for (const auto& object : objects) {
    if (!names.insert(object.name).second) {
      throw InvalidInputError(fmt::format("scene object name '{}' is used twice", object.name));
    }
    entries.push_back(impl_->make_entry(object));
  }
  impl_->scene = std::move(entries);
  impl_->rebuild_manager();
  impl_->refresh();
}

void CollisionWorld::add_object(const SceneObject& object) {
  if (has_object(object.name)) throw InvalidInputError(fmt::format("the scene already has an object '{}'", object.name));
  impl_->scene.push_back(impl_->make_entry(object));
  impl_->rebuild_manager();
  impl_->refresh();
}

void CollisionWorld::remove_object(const std::string& name) {
  auto& scene = impl_->scene;
  const auto it = std::find_if(scene.begin(), scene.end(), [&](const auto& entry) { return entry->object.name == name; });
  if (it == scene.end()) throw InvalidInputError(fmt::format("the scene has no object '{}' to remove", name));
  scene.erase(it);
  impl_->rebuild_manager();
  impl_->refresh();
}

void CollisionWorld::clear_objects() {
  impl_->scene.clear();
  impl_->rebuild_manager();
  impl_->refresh();
}

std::vector<SceneObject> CollisionWorld::objects() const {
  std::vector<SceneObject> objects;
  for (const auto& entry : impl_->scene) objects.push_back(entry->object);
  return objects;
}

bool CollisionWorld::has_object(const std::string& name) const {
  return std::any_of(impl_->scene.begin(), impl_->scene.end(), [&](const auto& entry) { return entry->object.name == name; });
}

void CollisionWorld::attach(const SceneObject& object) {
  SceneObject checked = validated(object, "attached object");
  if (impl_->is_link(checked.name)) {
    throw InvalidInputError(fmt::format("attached object '{}' has the name of a robot link", checked.name));
  }
  impl_->attached_kind = shape_kind(checked.shape);
  impl_->attached_size = shape_size(checked);
  impl_->attached_geometry = make_geometry(impl_->attached_kind, impl_->attached_size);
  impl_->attached_origin = checked.pose.to_isometry();
  impl_->attached = std::move(checked);
  impl_->refresh();
}

void CollisionWorld::detach() {
  impl_->attached.reset();
  impl_->attached_geometry.reset();
  impl_->refresh();
}

const std::optional<SceneObject>& CollisionWorld::attached() const { return impl_->attached; }

void CollisionWorld::allow(const std::string& a, const std::string& b) {
  impl_->allowed.allow(a, b);
  impl_->refresh();
}

void CollisionWorld::allow(const std::vector<NamePair>& pairs) {
  impl_->allowed.allow(pairs);
  impl_->refresh();
}

void CollisionWorld::disallow(const std::string& a, const std::string& b) {
  impl_->allowed.disallow(a, b);
  impl_->refresh();
}

void CollisionWorld::allow_attached_contact(const std::string& object) {
  impl_->attached_contacts.insert(object);
  impl_->refresh();
}

void CollisionWorld::clear_attached_contacts() {
  impl_->attached_contacts.clear();
  impl_->refresh();
}

const AllowedCollisions& CollisionWorld::allowed() const { return impl_->allowed; }

const AllowedCollisions& CollisionWorld::self_collision_exclusions() const { return impl_->exclusions; }

std::size_t CollisionWorld::checked_self_pairs() const { return impl_->self_pairs.size(); }

bool CollisionWorld::in_collision(const Eigen::VectorXd& q, double gripper_width) const {
  return first_collision(q, gripper_width).has_value();
}

std::optional<CollidingPair> CollisionWorld::first_collision(const Eigen::VectorXd& q, double gripper_width) const {
  return impl_->with_scratch(q, gripper_width, [&](Scratch& scratch) { return impl_->collide(scratch, nullptr); });
}

std::vector<CollidingPair> CollisionWorld::all_collisions(const Eigen::VectorXd& q, double gripper_width) const {
  return impl_->with_scratch(q, gripper_width, [&](Scratch& scratch) {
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

double CollisionWorld::clearance(const Eigen::VectorXd& q, double gripper_width) const {
  return impl_->with_scratch(q, gripper_width, [&](Scratch& scratch) { return impl_->clearance(scratch); });
}

double CollisionWorld::clearance_within(const Eigen::VectorXd& q, double cap, double gripper_width) const {
  return impl_->with_scratch(q, gripper_width, [&](Scratch& scratch) { return impl_->clearance_within(scratch, cap); });
}

double CollisionWorld::motion_bound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  if (static_cast<std::size_t>(a.size()) != model().dof() || static_cast<std::size_t>(b.size()) != model().dof()) {
    throw InvalidInputError(fmt::format("motion_bound: {} and {} joint positions for a {}-joint arm", a.size(), b.size(), model().dof()));
  }
  return impl_->motion_bound(a, b);
}

bool CollisionWorld::motion_free(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double gripper_width) const {
  return impl_->path_free({a, b}, gripper_width);
}

bool CollisionWorld::path_free(const std::vector<Eigen::VectorXd>& path, double gripper_width) const {
  return impl_->path_free(path, gripper_width);
}

std::function<bool(const std::vector<Eigen::VectorXd>&)> CollisionWorld::path_validity_function(double gripper_width) const {
  const Impl* impl = impl_.get();
  return [impl, gripper_width](const std::vector<Eigen::VectorXd>& path) { return impl->path_free(path, gripper_width); };
}

std::function<bool(const Eigen::VectorXd&)> CollisionWorld::validity_function(double gripper_width) const {
  const Impl* impl = impl_.get();
  return [impl, gripper_width](const Eigen::VectorXd& q) {
    if (static_cast<std::size_t>(q.size()) != impl->model.dof() || !impl->model.within_limits(q)) return false;
    return !impl->with_scratch(q, gripper_width, [&](Scratch& scratch) { return impl->collide(scratch, nullptr); })
                .has_value();
  };
}

}  // namespace showme::planner
