// RobotModel: the URDF read with urdfdom into a base-to-tip chain of fixed transforms and joint
// motions, the links hanging off it, and forward kinematics and the Jacobian over them.
#include "showme/planner/robot_model.hpp"

#include "detail/rigid_transform.hpp"
#include "detail/urdf_file.hpp"
#include "showme/core/error.hpp"
#include "showme/core/text_file.hpp"

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>

namespace showme::planner {

namespace {

enum class Motion { kFixed, kRevoluteZ, kRevolute, kPrismatic };

// One joint of the chain after the fixed joints before it are folded in: base (or the previous
// moving joint's child) -> this joint's frame, then its motion about or along axis.
struct MovingJoint {
  Eigen::Isometry3d before{Eigen::Isometry3d::Identity()};
  Motion motion{Motion::kRevoluteZ};
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
};

// One joint of the chain as the URDF gives it, for the poses of every chain link.
struct ChainJoint {
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};
  Motion motion{Motion::kFixed};
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
  int q_index{-1};
  std::size_t child{0};  // index in links_
};

// A joint off the chain (a finger): its parent link and its fixed position.
struct Attachment {
  std::size_t parent{0};
  std::size_t child{0};
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};
  Motion motion{Motion::kFixed};
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
  double lower{0.0};
  double upper{0.0};
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  result.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return result;
}

void apply_motion(Eigen::Isometry3d& frame, Motion motion, const Eigen::Vector3d& axis, double value) {
  switch (motion) {
    case Motion::kFixed:
      return;
    case Motion::kRevoluteZ: {
      const double c = std::cos(value);
      const double s = std::sin(value);
      auto rotation = frame.linear();
      const Eigen::Vector3d x = rotation.col(0);
      const Eigen::Vector3d y = rotation.col(1);
      rotation.col(0) = c * x + s * y;
      rotation.col(1) = c * y - s * x;
      return;
    }
    case Motion::kRevolute:
      frame.linear() = frame.linear() * Eigen::AngleAxisd(value, axis).toRotationMatrix();
      return;
    case Motion::kPrismatic:
      frame.translation() += frame.linear() * (axis * value);
      return;
  }
}

std::string_view type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

bool ends_with(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

// A <mesh filename>: a path relative to the URDF's folder, an absolute one (or file://), or
// package://<package>/<path>, taken from the URDF's folder or one of its parents (the package
// folder that holds the URDF, or the folder above it).
std::filesystem::path resolve_mesh(const std::string& filename, const std::filesystem::path& urdf,
                                   const std::string& link) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::absolute(urdf).parent_path();
  std::vector<fs::path> candidates;
  if (filename.starts_with("file://")) {
    candidates.emplace_back(filename.substr(7));
  } else if (filename.starts_with("package://")) {
    const fs::path rest = filename.substr(10);
    for (fs::path dir = folder; !dir.empty(); dir = dir.parent_path()) {
      candidates.push_back(dir / rest);
      candidates.push_back(dir / rest.lexically_relative(*rest.begin()));  // without the package's name
      if (dir == dir.root_path()) break;
    }
  } else {
    candidates.push_back(fs::path(filename).is_absolute() ? fs::path(filename) : folder / filename);
  }
  for (const auto& candidate : candidates) {
    std::error_code ignored;
    if (fs::is_regular_file(candidate, ignored)) return candidate.lexically_normal();
  }
  throw InvalidInputError(fmt::format("{}: link \"{}\": cannot find the mesh '{}'", urdf.string(), link, filename));
}

Link read_link(const urdf::Link& link, const std::filesystem::path& path) {
  Link result;
  result.name = link.name;
  for (const auto& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    result.shapes.push_back(detail::read_collision_shape(*collision, path, link.name));
  }
  return result;
}

}  // namespace

namespace {

// urdfdom reports why it fails through console_bridge; this collects those lines for the error.
class CollectingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/, int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!messages_.empty()) messages_ += "; ";
      messages_ += text;
    }
  }
  [[nodiscard]] const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

}  // namespace

namespace detail {

urdf::ModelInterfaceSharedPtr parse_urdf(const std::filesystem::path& path) {
  const std::string xml = read_text_file(path, "URDF file");
  static std::mutex console_mutex;  // console_bridge's handler is process-wide
  const std::lock_guard lock(console_mutex);
  CollectingOutputHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    console_bridge::restorePreviousOutputHandler();
    throw InvalidInputError(fmt::format("{}: not a URDF urdfdom can read: {}", path.string(), e.what()));
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    throw InvalidInputError(fmt::format("{}: not a URDF urdfdom can read{}{}", path.string(),
                                        handler.messages().empty() ? "" : ": ", handler.messages()));
  }
  return model;
}

CollisionShape read_collision_shape(const urdf::Collision& collision, const std::filesystem::path& path,
                                    const std::string& link_name) {
  CollisionShape shape;
  shape.origin = to_isometry(collision.origin);
  const auto& geometry = *collision.geometry;
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = dynamic_cast<const urdf::Box&>(geometry);
      shape.kind = CollisionShape::Kind::kBox;
      shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = dynamic_cast<const urdf::Cylinder&>(geometry);
      shape.kind =
          ends_with(collision.name, "_capsule") ? CollisionShape::Kind::kCapsule : CollisionShape::Kind::kCylinder;
      shape.size = Eigen::Vector3d(cylinder.radius, cylinder.length, 0.0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = dynamic_cast<const urdf::Sphere&>(geometry);
      shape.kind = CollisionShape::Kind::kSphere;
      shape.size = Eigen::Vector3d(sphere.radius, 0.0, 0.0);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = dynamic_cast<const urdf::Mesh&>(geometry);
      shape.kind = CollisionShape::Kind::kConvex;
      shape.mesh = resolve_mesh(mesh.filename, path, link_name);
      const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      if (!scale.allFinite() || (scale.array() <= 0.0).any())
        throw InvalidInputError(fmt::format("{}: link \"{}\": mesh scale must be positive", path.string(), link_name));
      TriangleMesh read = read_obj(shape.mesh);
      for (auto& v : read.vertices) v = v.cwiseProduct(scale);
      try {
        shape.hull = std::make_shared<const TriangleMesh>(convex_hull(read.vertices));
      } catch (const InvalidInputError& error) {
        throw InvalidInputError(fmt::format("{}: link \"{}\": the mesh {}: {}", path.string(), link_name,
                                            shape.mesh.string(), error.what()));
      }
      break;
    }
    default:
      throw InvalidInputError(
          fmt::format("{}: link \"{}\" has a collision geometry of unknown type", path.string(), link_name));
  }
  return shape;
}

}  // namespace detail

struct RobotModel::Impl {
  std::filesystem::path urdf_path;
  std::string base_link;
  std::string tip_link;
  std::vector<std::string> joint_names;
  std::vector<JointLimits> limits;
  std::vector<Link> links;
  std::unordered_map<std::string, std::size_t> link_indices;
  std::vector<ChainJoint> chain;                                // base to tip, fixed joints included
  std::vector<MovingJoint> moving;                              // one per element of q
  Eigen::Isometry3d tip_offset{Eigen::Isometry3d::Identity()};  // last moving joint's child -> tip
  std::vector<Attachment> attachments;                          // off the chain, parent before child
  std::vector<std::vector<double>> reach;                       // see joint_reach()
  Hand hand;

  void compute_reach();

  // T_base_tip, and the world axis and origin of each moving joint when wanted.
  template <typename JointFrameSink>
  Eigen::Isometry3d forward(const Eigen::VectorXd& q, JointFrameSink&& sink) const {
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    for (std::size_t i = 0; i < moving.size(); ++i) {
      frame = frame * moving[i].before;
      sink(i, frame, moving[i]);
      apply_motion(frame, moving[i].motion, moving[i].axis, q[static_cast<Eigen::Index>(i)]);
    }
    return frame * tip_offset;
  }

  void check_size(const Eigen::VectorXd& q) const {
    if (static_cast<std::size_t>(q.size()) != joint_names.size()) {
      throw InvalidInputError(fmt::format("joint positions of size {} for a chain of {} joints ({})", q.size(),
                                          joint_names.size(), urdf_path.string()));
    }
  }
};

// The triangle inequality along the chain: a revolute joint's axis passes through its child
// link's origin, and each later joint origin is a fixed offset away (a prismatic joint's
// adds at most its travel), so the offsets' lengths summed bound the distance from the axis.
void RobotModel::Impl::compute_reach() {
  Impl& m = *this;
  const auto travel = [](Motion motion, double lower, double upper) {
    return motion == Motion::kPrismatic ? std::max(std::abs(lower), std::abs(upper)) : 0.0;
  };
  m.reach.assign(m.moving.size(), std::vector<double>(m.links.size(), -1.0));
  for (std::size_t c = 0; c < m.chain.size(); ++c) {
    const ChainJoint& joint = m.chain[c];
    if (joint.q_index < 0) continue;
    auto& moved = m.reach[static_cast<std::size_t>(joint.q_index)];
    const bool prismatic = joint.motion == Motion::kPrismatic;
    // A prismatic joint moves every point of its links by exactly its own motion: a lever of 1.
    moved[joint.child] = prismatic ? 1.0 : 0.0;
    for (std::size_t k = c + 1; k < m.chain.size(); ++k) {
      const ChainJoint& next = m.chain[k];
      const auto& limit = next.q_index >= 0 ? m.limits[static_cast<std::size_t>(next.q_index)] : JointLimits{};
      moved[next.child] = prismatic ? 1.0
                                    : moved[m.chain[k - 1].child] + next.origin.translation().norm() +
                                          travel(next.motion, limit.lower, limit.upper);
    }
    for (const Attachment& attachment : m.attachments) {
      if (moved[attachment.parent] < 0.0) continue;
      moved[attachment.child] = prismatic ? 1.0
                                          : moved[attachment.parent] + attachment.origin.translation().norm() +
                                                travel(attachment.motion, attachment.lower, attachment.upper);
    }
  }
}

RobotModel::RobotModel(const std::filesystem::path& urdf, const std::string& base_link, const std::string& tip_link,
                       const std::filesystem::path& acceleration_limits_yaml)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.urdf_path = urdf;
  m.base_link = base_link;
  m.tip_link = tip_link;
  const urdf::ModelInterfaceSharedPtr model = detail::parse_urdf(urdf);
  const std::string file = urdf.string();
  if (!model->getLink(base_link)) {
    throw InvalidInputError(fmt::format("{}: no base link \"{}\"", file, base_link));
  }
  if (!model->getLink(tip_link)) {
    throw InvalidInputError(fmt::format("{}: no tip link \"{}\"", file, tip_link));
  }

  // The chain: walk up from the tip to the base.
  std::vector<urdf::LinkConstSharedPtr> chain_links;
  for (urdf::LinkConstSharedPtr link = model->getLink(tip_link); link; link = link->getParent()) {
    chain_links.push_back(link);
    if (link->name == base_link) break;
  }
  if (chain_links.back()->name != base_link) {
    throw InvalidInputError(
        fmt::format("{}: tip link \"{}\" does not hang below base link \"{}\"", file, tip_link, base_link));
  }
  std::reverse(chain_links.begin(), chain_links.end());

  const auto add_link = [&](const urdf::Link& link) {
    m.link_indices.emplace(link.name, m.links.size());
    m.links.push_back(read_link(link, urdf));
    return m.links.size() - 1;
  };
  add_link(*chain_links.front());
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed transforms since the last moving joint
  for (std::size_t i = 1; i < chain_links.size(); ++i) {
    const urdf::Joint& joint = *chain_links[i]->parent_joint;
    ChainJoint step;
    step.origin = to_isometry(joint.parent_to_joint_origin_transform);
    step.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
    switch (joint.type) {
      case urdf::Joint::FIXED:
        step.motion = Motion::kFixed;
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC: {
        if (step.axis.norm() < 1e-12) {
          throw InvalidInputError(fmt::format("{}: joint \"{}\" has a zero axis", file, joint.name));
        }
        step.axis.normalize();
        if (joint.type == urdf::Joint::PRISMATIC) {
          step.motion = Motion::kPrismatic;
        } else {
          step.motion = (step.axis - Eigen::Vector3d::UnitZ()).norm() < 1e-15 ? Motion::kRevoluteZ : Motion::kRevolute;
        }
        JointLimits limits;
        if (joint.type == urdf::Joint::CONTINUOUS) {
          limits.lower = -std::numeric_limits<double>::infinity();
          limits.upper = std::numeric_limits<double>::infinity();
        } else if (joint.limits) {
          limits.lower = joint.limits->lower;
          limits.upper = joint.limits->upper;
        }
        if (joint.limits) limits.velocity = joint.limits->velocity;
        if (!(limits.lower <= limits.upper)) {
          throw InvalidInputError(fmt::format("{}: joint \"{}\" has lower limit {} above upper limit {}", file,
                                              joint.name, limits.lower, limits.upper));
        }
        step.q_index = static_cast<int>(m.joint_names.size());
        m.joint_names.push_back(joint.name);
        m.limits.push_back(limits);
        MovingJoint moving;
        moving.before = pending * step.origin;
        moving.motion = step.motion;
        moving.axis = step.axis;
        m.moving.push_back(moving);
        pending = Eigen::Isometry3d::Identity();
        break;
      }
      default:
        throw InvalidInputError(fmt::format(
            "{}: joint \"{}\" between \"{}\" and \"{}\" is {}; the chain takes revolute, prismatic and fixed joints",
            file, joint.name, base_link, tip_link, type_name(joint.type)));
    }
    if (step.motion == Motion::kFixed) pending = pending * step.origin;
    step.child = add_link(*chain_links[i]);
    m.chain.push_back(step);
  }
  m.tip_offset = pending;

  // The links hanging off the chain, parents before children; the prismatic ones are the fingers.
  std::vector<std::string> fingers;
  double opening = std::numeric_limits<double>::infinity();
  double speed = std::numeric_limits<double>::infinity();
  double force = std::numeric_limits<double>::infinity();
  for (std::size_t parent = 0; parent < m.links.size(); ++parent) {
    const urdf::LinkConstSharedPtr link = model->getLink(m.links[parent].name);
    for (const auto& joint : link->child_joints) {
      if (m.link_indices.contains(joint->child_link_name)) continue;
      Attachment attachment;
      attachment.parent = parent;
      attachment.origin = to_isometry(joint->parent_to_joint_origin_transform);
      attachment.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
      if (attachment.axis.norm() > 1e-12) attachment.axis.normalize();
      if (joint->limits) {
        attachment.lower = joint->limits->lower;
        attachment.upper = joint->limits->upper;
      }
      switch (joint->type) {
        case urdf::Joint::PRISMATIC:
          attachment.motion = Motion::kPrismatic;
          break;
        case urdf::Joint::REVOLUTE:
          attachment.motion = Motion::kRevolute;
          break;
        default:
          attachment.motion = Motion::kFixed;
          break;  // continuous at 0, floating and planar at origin
      }
      attachment.child = add_link(*model->getLink(joint->child_link_name));
      m.attachments.push_back(attachment);
      if (attachment.motion == Motion::kPrismatic) {
        fingers.push_back(joint->name);
        opening = std::min(opening, 2.0 * attachment.upper);
        speed = std::min(speed, 2.0 * (joint->limits ? joint->limits->velocity : 0.0));
        force = std::min(force, joint->limits ? joint->limits->effort : 0.0);
      }
    }
  }
  if (!fingers.empty()) m.hand = Hand(std::move(fingers), opening, speed, force);
  m.compute_reach();

  // Accelerations and jerks.
  const std::string limits_file = acceleration_limits_yaml.string();
  YAML::Node root;
  try {
    root = YAML::Load(read_text_file(acceleration_limits_yaml, "joint limits file"));
  } catch (const YAML::Exception& e) {
    throw InvalidInputError(fmt::format("{}: not YAML: {}", limits_file, e.what()));
  }
  const YAML::Node joints = root.IsMap() ? root["joint_limits"] : YAML::Node();
  if (!joints || !joints.IsMap()) {
    throw InvalidInputError(fmt::format("{}: no joint_limits map", limits_file));
  }
  for (std::size_t i = 0; i < m.joint_names.size(); ++i) {
    const std::string& name = m.joint_names[i];
    const YAML::Node entry = joints[name];
    const YAML::Node acceleration = entry && entry.IsMap() ? entry["max_acceleration"] : YAML::Node();
    if (!acceleration) {
      throw InvalidInputError(fmt::format("{}: no max_acceleration for joint \"{}\"", limits_file, name));
    }
    try {
      m.limits[i].acceleration = acceleration.as<double>();
      if (const YAML::Node jerk = entry["max_jerk"]) m.limits[i].jerk = jerk.as<double>();
    } catch (const YAML::Exception& e) {
      throw InvalidInputError(fmt::format("{}: joint \"{}\": limit not a number: {}", limits_file, name, e.what()));
    }
    if (!(m.limits[i].acceleration > 0.0) || !std::isfinite(m.limits[i].acceleration) || !(m.limits[i].jerk >= 0.0)) {
      throw InvalidInputError(fmt::format("{}: joint \"{}\": limits must be positive and finite", limits_file, name));
    }
  }
}

RobotModel RobotModel::panda() {
  std::vector<std::filesystem::path> candidates;
  if (const char* data_dir = std::getenv("SHOWME_DATA_DIR"); data_dir != nullptr && *data_dir != '\0') {
    candidates.emplace_back(std::filesystem::path(data_dir) / "planner");
  }
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) candidates.push_back(executable.parent_path().parent_path() / "share" / "showme" / "planner");
  candidates.emplace_back(SHOWME_PLANNER_SOURCE_DATA_DIR);
  candidates.emplace_back(SHOWME_PLANNER_INSTALL_DATA_DIR);
  std::string tried;
  for (const auto& directory : candidates) {
    const auto urdf = directory / "panda.urdf";
    const auto limits = directory / "panda_limits.yaml";
    if (std::filesystem::is_regular_file(urdf, error) && std::filesystem::is_regular_file(limits, error)) {
      return RobotModel(urdf, "panda_link0", "panda_hand_tcp", limits);
    }
    tried += (tried.empty() ? "" : ", ") + directory.string();
  }
  throw InvalidInputError(fmt::format("panda.urdf and panda_limits.yaml not found in {}", tried));
}

std::size_t RobotModel::dof() const { return impl_->joint_names.size(); }
const std::vector<std::string>& RobotModel::joint_names() const { return impl_->joint_names; }
const std::vector<JointLimits>& RobotModel::limits() const { return impl_->limits; }
const std::vector<Link>& RobotModel::links() const { return impl_->links; }
const Hand& RobotModel::hand() const { return impl_->hand; }
const std::string& RobotModel::base_link() const { return impl_->base_link; }
const std::string& RobotModel::tip_link() const { return impl_->tip_link; }
const std::filesystem::path& RobotModel::urdf_path() const { return impl_->urdf_path; }

std::optional<std::size_t> RobotModel::link_index(const std::string& name) const {
  const auto found = impl_->link_indices.find(name);
  if (found == impl_->link_indices.end()) return std::nullopt;
  return found->second;
}

std::vector<Eigen::Isometry3d> RobotModel::link_poses(const Eigen::VectorXd& q,
                                                      std::optional<double> gripper_width) const {
  std::vector<Eigen::Isometry3d> poses;
  link_poses(q, gripper_width.value_or(impl_->hand.max_opening()), poses);
  return poses;
}

const std::vector<std::vector<double>>& RobotModel::joint_reach() const { return impl_->reach; }

double RobotModel::tip_reach() const {
  constexpr int kStarts = 27;
  constexpr int kSteps = 300;
  constexpr double kStep = 0.05;  // rad per metre of the tip's distance gained per radian
  const auto& bounds = limits();
  Eigen::Isometry3d tip;
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(6, static_cast<Eigen::Index>(dof()));
  double farthest = 0.0;
  for (int start = 0; start < kStarts; ++start) {
    // Starts spread over the range of every joint, a different fraction per joint and start.
    Eigen::VectorXd q(static_cast<Eigen::Index>(dof()));
    for (std::size_t j = 0; j < dof(); ++j) {
      const double fraction = std::fmod(0.5 + 0.618033988749895 * static_cast<double>(start * (j + 1)), 1.0);
      q[static_cast<Eigen::Index>(j)] = bounds[j].lower + fraction * (bounds[j].upper - bounds[j].lower);
    }
    for (int step = 0; step <= kSteps; ++step) {
      tip_pose_and_jacobian(q, tip, jacobian);
      const Eigen::Vector3d p = tip.translation();
      farthest = std::max(farthest, p.norm());
      if (p.norm() == 0.0) break;
      const Eigen::VectorXd gradient = jacobian.topRows<3>().transpose() * (p / p.norm());
      for (std::size_t j = 0; j < dof(); ++j) {
        const auto i = static_cast<Eigen::Index>(j);
        q[i] = std::clamp(q[i] + kStep * gradient[i], bounds[j].lower, bounds[j].upper);
      }
    }
  }
  return farthest;
}

void RobotModel::link_poses(const Eigen::VectorXd& q, double gripper_width,
                            std::vector<Eigen::Isometry3d>& poses) const {
  const Impl& m = *impl_;
  m.check_size(q);
  poses.resize(m.links.size(), Eigen::Isometry3d::Identity());
  poses[0] = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  for (const ChainJoint& joint : m.chain) {
    frame = detail::compose(frame, joint.origin);
    if (joint.q_index >= 0) apply_motion(frame, joint.motion, joint.axis, q[joint.q_index]);
    poses[joint.child] = frame;
  }
  for (const Attachment& attachment : m.attachments) {
    Eigen::Isometry3d pose = detail::compose(poses[attachment.parent], attachment.origin);
    const double value = attachment.motion == Motion::kPrismatic
                             ? std::clamp(0.5 * gripper_width, attachment.lower, attachment.upper)
                             : std::clamp(0.0, attachment.lower, attachment.upper);
    apply_motion(pose, attachment.motion, attachment.axis, value);
    poses[attachment.child] = pose;
  }
}

Eigen::Isometry3d RobotModel::tip_pose(const Eigen::VectorXd& q) const {
  impl_->check_size(q);
  return impl_->forward(q, [](std::size_t, const Eigen::Isometry3d&, const MovingJoint&) {});
}

void RobotModel::tip_pose_and_jacobian(const Eigen::VectorXd& q, Eigen::Isometry3d& tip,
                                       Eigen::Matrix<double, 6, Eigen::Dynamic>& jacobian) const {
  const Impl& m = *impl_;
  m.check_size(q);
  const auto n = static_cast<Eigen::Index>(m.moving.size());
  if (jacobian.cols() != n) jacobian.resize(6, n);
  // Columns first hold the joint's world axis (top) and origin (bottom); the tip fixes them up.
  tip = m.forward(q, [&](std::size_t i, const Eigen::Isometry3d& frame, const MovingJoint& joint) {
    const auto column = static_cast<Eigen::Index>(i);
    jacobian.col(column).head<3>() = frame.linear() * joint.axis;
    jacobian.col(column).tail<3>() = frame.translation();
  });
  const Eigen::Vector3d tip_position = tip.translation();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d axis = jacobian.col(i).head<3>();
    const Eigen::Vector3d origin = jacobian.col(i).tail<3>();
    if (m.moving[static_cast<std::size_t>(i)].motion == Motion::kPrismatic) {
      jacobian.col(i).head<3>() = axis;
      jacobian.col(i).tail<3>().setZero();
    } else {
      jacobian.col(i).head<3>() = axis.cross(tip_position - origin);
      jacobian.col(i).tail<3>() = axis;
    }
  }
}

Eigen::MatrixXd RobotModel::jacobian(const Eigen::VectorXd& q) const {
  Eigen::Isometry3d tip;
  Eigen::Matrix<double, 6, Eigen::Dynamic> result(6, static_cast<Eigen::Index>(dof()));
  tip_pose_and_jacobian(q, tip, result);
  return result;
}

bool RobotModel::within_limits(const Eigen::VectorXd& q, double tolerance) const {
  if (static_cast<std::size_t>(q.size()) != dof()) return false;
  for (std::size_t i = 0; i < dof(); ++i) {
    const double value = q[static_cast<Eigen::Index>(i)];
    if (!std::isfinite(value)) return false;
    if (value < impl_->limits[i].lower - tolerance || value > impl_->limits[i].upper + tolerance) return false;
  }
  return true;
}

RobotModel::~RobotModel() = default;
RobotModel::RobotModel(RobotModel&&) noexcept = default;
RobotModel& RobotModel::operator=(RobotModel&&) noexcept = default;
RobotModel::RobotModel(const RobotModel& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
RobotModel& RobotModel::operator=(const RobotModel& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

}  // namespace showme::planner
