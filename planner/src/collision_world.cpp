// CollisionWorld built and changed: the robot's shapes and the levers of the motion bound, the
// scene's objects and their AABB tree, the attached object, the allowed pairs and the pair lists
// the queries walk, and the pool of scratch sets.
#include "showme/planner/collision_world.hpp"

#include <fcl/geometry/shape/sphere.h>
#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <utility>

#include "detail/collision_world_impl.hpp"
#include "showme/core/error.hpp"

namespace showme::planner {

using detail::make_geometry;
using detail::SceneEntry;
using detail::shape_kind;
using detail::shape_size;
using detail::tight_box;
using detail::validated;

CollisionWorld::Impl::Impl(RobotModel robot, CollisionWorldOptions world_options)
    : model(std::move(robot)), options(std::move(world_options)) {
  const auto& links = model.links();
  attached_body = links.size();
  std::size_t bound_count = 0;
  shapes_of_link.resize(links.size());
  for (std::size_t l = 0; l < links.size(); ++l) {
    link_names.push_back(links[l].name);
    for (const auto& shape : links[l].shapes) {
      shapes_of_link[l].push_back(shapes.size());
      LinkShape link_shape;
      static_cast<detail::RobotShape&>(link_shape) = detail::robot_shape(shape);
      link_shape.link = l;
      shapes.push_back(std::move(link_shape));
    }
  }
  for (const auto& shape : shapes) {
    bound_offset.push_back(bound_count);
    bound_count += shape.bounds.size();
  }
  bound_offset.push_back(bound_count);
  find_tip();
  scene_order.push_back(shapes.size());
  for (std::size_t b = shapes.size(); b-- > 0;) scene_order.push_back(b);
  const auto& reach = model.joint_reach();
  shape_levers.assign(reach.size(), 0.0);
  for (std::size_t j = 0; j < reach.size(); ++j) {
    for (const auto& shape : shapes) {
      if (reach[j][shape.link] < 0.0) continue;
      shape_levers[j] = std::max(shape_levers[j], lever(reach[j][shape.link], shape.extent));
    }
  }
  refresh();
}

void CollisionWorld::Impl::find_tip() {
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

void CollisionWorld::Impl::refresh() {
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
  // A joint that moves both links of a pair, or neither, leaves their relative pose as it is.
  self_pair_levers.clear();
  {
    const auto& reach = model.joint_reach();
    for (const auto& pair : self_pairs) {
      const LinkShape& a = shapes[pair.a];
      const LinkShape& b = shapes[pair.b];
      std::vector<double> pair_levers(reach.size(), 0.0);
      for (std::size_t j = 0; j < reach.size(); ++j) {
        const bool moves_a = reach[j][a.link] >= 0.0;
        const bool moves_b = reach[j][b.link] >= 0.0;
        if (moves_a == moves_b) continue;
        const LinkShape& moved = moves_a ? a : b;
        pair_levers[j] = std::min(levers[j], lever(reach[j][moved.link], moved.extent));
      }
      self_pair_levers.push_back(std::move(pair_levers));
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
    entry->allowed_with[attached_body] = attached && (allowed.allowed(attached->name, entry->object.name) ||
                                                      attached_contacts.count(entry->object.name) > 0)
                                             ? 1
                                             : 0;
  }
  const std::lock_guard lock(pool_mutex);
  pool.clear();
}

void CollisionWorld::Impl::rebuild_manager() {
  manager.clear();
  std::vector<fcl::CollisionObjectd*> objects;
  objects.reserve(scene.size());
  for (auto& entry : scene) objects.push_back(entry->fcl_object.get());
  if (!objects.empty()) manager.registerObjects(objects);
  manager.setup();
}

std::unique_ptr<detail::SceneEntry> CollisionWorld::Impl::make_entry(const SceneObject& object) const {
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

std::unique_ptr<detail::Scratch> CollisionWorld::Impl::acquire() const {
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
  scratch->bounds.assign(bound_offset.back(), Eigen::Isometry3d::Identity());
  scratch->bounds_placed.assign(shapes.size(), 0);
  scratch->boxes.assign(bodies, Box{});
  scratch->placed.assign(bodies, 0);
  scratch->candidates.reserve(scene.size());
  scratch->probe = std::make_unique<BoundedObject>(std::make_shared<fcl::Sphered>(1.0));
  return scratch;
}

void CollisionWorld::Impl::release(std::unique_ptr<detail::Scratch> scratch) const {
  const std::lock_guard lock(pool_mutex);
  pool.push_back(std::move(scratch));
}

CollisionWorld::CollisionWorld(RobotModel model, CollisionWorldOptions options) {
  if (!options.self_collision_exclusions) {
    throw InvalidInputError("collision world: no self-collision exclusions (give the robot's SelfCollisionModel)");
  }
  std::vector<NamePair> exclusions = std::move(*options.self_collision_exclusions);
  options.self_collision_exclusions.reset();
  impl_ = std::make_unique<Impl>(std::move(model), std::move(options));
  impl_->exclusions.allow(exclusions);
  impl_->options.self_collision_exclusions = std::move(exclusions);
  impl_->refresh();
}

CollisionWorld::CollisionWorld(RobotModel model, const SelfCollisionModel& self_collision,
                               CollisionWorldOptions options) {
  if (!options.self_collision_exclusions) {
    if (!self_collision.fits(model)) {
      throw InvalidInputError("collision world: the self-collision model was sampled for another robot model");
    }
    options.self_collision_exclusions = self_collision.pairs();
  }
  *this = CollisionWorld(std::move(model), std::move(options));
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
  if (has_object(object.name))
    throw InvalidInputError(fmt::format("the scene already has an object '{}'", object.name));
  impl_->scene.push_back(impl_->make_entry(object));
  impl_->rebuild_manager();
  impl_->refresh();
}

void CollisionWorld::remove_object(const std::string& name) {
  auto& scene = impl_->scene;
  const auto it =
      std::find_if(scene.begin(), scene.end(), [&](const auto& entry) { return entry->object.name == name; });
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
  return std::any_of(impl_->scene.begin(), impl_->scene.end(),
                     [&](const auto& entry) { return entry->object.name == name; });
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

}  // namespace showme::planner
