#include "showme/controller/simulated_world.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "showme/core/error.hpp"
#include "showme/core/scene_object_geometry.hpp"

namespace showme::controller {
namespace {

// The highest z (base frame) of the object's shape on the vertical line through (x, y), or
// nothing when the line misses it. A cylinder counts as its bounding box (a small overestimate
// near its rim, for a rule that only decides where a released object comes to rest).
std::optional<double> top_on_vertical(const SceneObject& object, double x, double y) {
  const Eigen::Isometry3d to_local = object.pose.to_isometry().inverse();
  const auto& size = object.dimensions;
  if (object.shape == ShapeType::kSphere) {
    const Eigen::Vector2d offset(x - object.pose.position.x(), y - object.pose.position.y());
    const double r = size[0];
    if (offset.norm() > r) return std::nullopt;
    return object.pose.position.z() + std::sqrt(r * r - offset.squaredNorm());
  }
  const Eigen::Vector3d half = object.shape == ShapeType::kBox ? 0.5 * Eigen::Vector3d(size[0], size[1], size[2])
                                                               : Eigen::Vector3d(size[0], size[0], 0.5 * size[1]);
  // The ray from high above straight down, slab by slab in the object's frame.
  constexpr double kHigh = 1e3;
  const Eigen::Vector3d origin = to_local * Eigen::Vector3d(x, y, kHigh);
  const Eigen::Vector3d direction = to_local.linear() * Eigen::Vector3d(0.0, 0.0, -1.0);
  double enter = -std::numeric_limits<double>::infinity();
  double leave = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(direction[k]) < 1e-12) {
      if (std::abs(origin[k]) > half[k]) return std::nullopt;
      continue;
    }
    double t0 = (-half[k] - origin[k]) / direction[k];
    double t1 = (half[k] - origin[k]) / direction[k];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  if (enter > leave) return std::nullopt;
  return kHigh - enter;
}

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

}  // namespace

SimulatedWorld::SimulatedWorld(std::vector<SceneObject> objects, WorldOptions options)
    : objects_(std::move(objects)), options_(options) {
  if (!std::isfinite(options_.table_top_z) || !std::isfinite(options_.grasp_reach) || options_.grasp_reach < 0.0 ||
      !std::isfinite(options_.support_gap) || options_.support_gap < 0.0) {
    throw InvalidInputError("simulated world: the options must be finite, the reach and gap not negative");
  }
  std::set<std::string> names;
  for (auto& object : objects_) {
    if (object.name.empty()) throw InvalidInputError("simulated world: an object without a name");
    if (!names.insert(object.name).second)
      throw InvalidInputError(fmt::format("simulated world: two objects named '{}'", object.name));
    if (!object.pose.is_finite() || object.pose.orientation.norm() < 1e-6) {
      throw InvalidInputError(fmt::format("simulated world: '{}' has a non-finite or zero pose", object.name));
    }
    const std::size_t used = object.shape == ShapeType::kBox ? 3 : object.shape == ShapeType::kCylinder ? 2 : 1;
    for (std::size_t k = 0; k < used; ++k) {
      if (!std::isfinite(object.dimensions[k]) || object.dimensions[k] <= 0.0) {
        throw InvalidInputError(
            fmt::format("simulated world: '{}' has dimension {} = {}", object.name, k, object.dimensions[k]));
      }
    }
    // Only a quaternion that is not unit already is touched, so poses given come back bit for bit.
    if (std::abs(object.pose.orientation.norm() - 1.0) > 1e-12) object.pose.orientation.normalize();
  }
}

std::vector<SceneObject> SimulatedWorld::free_objects() const {
  std::vector<SceneObject> out;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (held_ != i) out.push_back(objects_[i]);
  }
  return out;
}

std::vector<ElementPose> SimulatedWorld::object_poses() const {
  std::vector<ElementPose> out;
  out.reserve(objects_.size());
  for (const auto& object : objects_) out.push_back({object.name, object.pose});
  return out;
}

const SceneObject& SimulatedWorld::object(const std::string& name) const {
  const auto it = std::find_if(objects_.begin(), objects_.end(), [&](const SceneObject& o) { return o.name == name; });
  if (it == objects_.end()) throw InvalidInputError(fmt::format("simulated world: no object '{}'", name));
  return *it;
}

std::optional<std::string> SimulatedWorld::held() const {
  if (!held_) return std::nullopt;
  return objects_[*held_].name;
}

std::optional<SceneObject> SimulatedWorld::held_in_tip() const {
  if (!held_) return std::nullopt;
  SceneObject attached = objects_[*held_];
  attached.pose = held_in_tip_;
  return attached;
}

std::optional<FingerContact> SimulatedWorld::contact(const Eigen::Isometry3d& tip, double opening) const {
  if (held_) return std::nullopt;
  const Eigen::Vector3d across = tip.linear().col(1);
  std::optional<FingerContact> widest;
  for (const auto& object : objects_) {
    if (outside_by(object, tip.translation()) > options_.grasp_reach) continue;
    const double half = half_extent(object, across);
    const double offset = across.dot(object.pose.position - tip.translation());
    // Between the fingers: its extent across them inside their span (else a finger would land on it).
    if (std::abs(offset) + half > 0.5 * opening) continue;
    if (!widest || 2.0 * half > widest->width) widest = FingerContact{object.name, 2.0 * half};
  }
  return widest;
}

void SimulatedWorld::grip(const std::string& name, const Eigen::Isometry3d& tip) {
  if (held_)
    throw InvalidInputError(
        fmt::format("simulated world: cannot grip '{}' while holding '{}'", name, objects_[*held_].name));
  const auto it = std::find_if(objects_.begin(), objects_.end(), [&](const SceneObject& o) { return o.name == name; });
  if (it == objects_.end()) throw InvalidInputError(fmt::format("simulated world: no object '{}' to grip", name));
  const Eigen::Vector3d across = tip.linear().col(1);
  it->pose.position -= across * across.dot(it->pose.position - tip.translation());
  held_ = static_cast<std::size_t>(it - objects_.begin());
  held_in_tip_ = Pose::from_isometry(tip).inverse() * it->pose;
}

void SimulatedWorld::place(const std::string& name, const Pose& pose) {
  if (!pose.is_finite()) throw InvalidInputError(fmt::format("simulated world: the pose of '{}' is not finite", name));
  const auto it = std::find_if(objects_.begin(), objects_.end(), [&](const SceneObject& o) { return o.name == name; });
  if (it == objects_.end()) throw InvalidInputError(fmt::format("simulated world: no object '{}' to place", name));
  if (held_ && objects_[*held_].name == name)
    throw InvalidInputError(fmt::format("simulated world: '{}' is held", name));
  it->pose = pose;
}

void SimulatedWorld::hold(const std::string& name, const Pose& in_tip) {
  if (!in_tip.is_finite())
    throw InvalidInputError(fmt::format("simulated world: the held pose of '{}' is not finite", name));
  if (held_)
    throw InvalidInputError(
        fmt::format("simulated world: cannot hold '{}' while holding '{}'", name, objects_[*held_].name));
  const auto it = std::find_if(objects_.begin(), objects_.end(), [&](const SceneObject& o) { return o.name == name; });
  if (it == objects_.end()) throw InvalidInputError(fmt::format("simulated world: no object '{}' to hold", name));
  held_ = static_cast<std::size_t>(it - objects_.begin());
  held_in_tip_ = in_tip;
}

void SimulatedWorld::follow(const Eigen::Isometry3d& tip) {
  if (held_) objects_[*held_].pose = Pose::from_isometry(tip) * held_in_tip_;
}

void SimulatedWorld::release() {
  if (!held_) return;
  SceneObject& object = objects_[*held_];
  held_.reset();
  const double bottom = object.pose.position.z() - half_extent(object, kUp);
  double support = options_.table_top_z;
  for (const auto& other : objects_) {
    if (&other == &object) continue;
    const auto open = std::find_if(options_.open_boxes.begin(), options_.open_boxes.end(),
                                   [&](const OpenBox& box) { return box.name == other.name; });
    for (const auto& shape :
         open == options_.open_boxes.end() ? std::vector<SceneObject>{other} : open_box_shapes(other, open->wall)) {
      const auto top = top_on_vertical(shape, object.pose.position.x(), object.pose.position.y());
      // Only what is below the object's centre can catch it; something it stands beside (a wall,
      // a taller neighbour) does not.
      if (top && *top <= object.pose.position.z()) support = std::max(support, *top);
    }
  }
  // Let go a little inside its support (a placement a few millimetres low), it rests on top of it.
  if (std::abs(bottom - support) > options_.support_gap) object.pose.position.z() -= bottom - support;
}

}  // namespace showme::controller
