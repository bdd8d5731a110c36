#include "showme/planner/workcell_export.hpp"

#include <fmt/format.h>
#include <urdf_model/model.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "detail/urdf_file.hpp"
#include "showme/core/error.hpp"

namespace showme::planner {
namespace {

constexpr std::string_view kWorld = "world";
constexpr std::string_view kRobotColour = "0.85 0.85 0.88 1";
constexpr std::string_view kTableColour = "0.55 0.4 0.25 1";
constexpr std::string_view kObjectColour = "0.2 0.45 0.8 1";

Pose pose_of(const urdf::Pose& pose) {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
  pose.rotation.getQuaternion(x, y, z, w);
  return Pose{Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z),
              Eigen::Quaterniond(w, x, y, z).normalized()};
}

// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll), pitch within +-pi/2; + 0.0 writes no "-0".
std::string urdf_origin(const Pose& pose) {
  const Eigen::Matrix3d r = pose.orientation.normalized().toRotationMatrix();
  const double roll = std::atan2(r(2, 1), r(2, 2)) + 0.0;
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0)) + 0.0;
  const double yaw = std::atan2(r(1, 0), r(0, 0)) + 0.0;
  return fmt::format(R"(<origin xyz="{} {} {}" rpy="{} {} {}"/>)", pose.position.x() + 0.0, pose.position.y() + 0.0,
                     pose.position.z() + 0.0, roll, pitch, yaw);
}

// MJCF's pos and quat (w first).
std::string mjcf_placement(const Pose& pose) {
  const auto& q = pose.orientation;
  return fmt::format(R"(pos="{} {} {}" quat="{} {} {} {}")", pose.position.x(), pose.position.y(), pose.position.z(),
                     q.w(), q.x(), q.y(), q.z());
}

// A shape of the robot: a URDF geometry, whether its collision name makes it a capsule, and for a
// mesh its hull as the robot model checks it (the file resolved, the scale applied).
struct RobotShape {
  std::string name;
  Pose origin;
  const urdf::Geometry* geometry{nullptr};
  bool capsule{false};
  CollisionShape convex;  // a mesh's: kind kConvex, hull and mesh set
};

// A link's shapes in URDF order. A mesh's hull is the robot model's own when the link is one of
// its links, so the export and the planner check the same solid; another link's is read the same
// way.
std::vector<RobotShape> shapes_of(const urdf::Link& link, const RobotModel& robot) {
  const auto index = robot.link_index(link.name);
  const std::vector<CollisionShape>* modelled = index ? &robot.links()[*index].shapes : nullptr;
  std::vector<RobotShape> shapes;
  for (const auto& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    RobotShape shape;
    shape.name = collision->name;
    shape.origin = pose_of(collision->origin);
    shape.geometry = collision->geometry.get();
    shape.capsule = collision->name.ends_with("_capsule");
    if (collision->geometry->type == urdf::Geometry::MESH) {
      const std::size_t k = shapes.size();
      if (modelled != nullptr && k < modelled->size() && (*modelled)[k].kind == CollisionShape::Kind::kConvex) {
        shape.convex = (*modelled)[k];
      } else {
        shape.convex = detail::read_collision_shape(*collision, robot.urdf_path(), link.name);
      }
    }
    shapes.push_back(std::move(shape));
  }
  return shapes;
}

// A mesh by its resolved file, absolute and as a file:// URL, so that the exported URDF loads from
// any folder (RViz and Foxglove want a URL); its URDF scale kept, since the file is unscaled.
std::string urdf_geometry(const RobotShape& shape) {
  const auto& geometry = *shape.geometry;
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      return fmt::format(R"(<box size="{} {} {}"/>)", box.dim.x, box.dim.y, box.dim.z);
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      return fmt::format(R"(<cylinder radius="{}" length="{}"/>)", cylinder.radius, cylinder.length);
    }
    case urdf::Geometry::SPHERE:
      return fmt::format(R"(<sphere radius="{}"/>)", static_cast<const urdf::Sphere&>(geometry).radius);
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
      return fmt::format(R"(<mesh filename="file://{}" scale="{} {} {}"/>)",
                         std::filesystem::absolute(shape.convex.mesh).lexically_normal().string(), mesh.scale.x,
                         mesh.scale.y, mesh.scale.z);
    }
    default:
      return {};
  }
}

std::string urdf_geometry(const SceneObject& shape) {
  const auto& d = shape.dimensions;
  switch (shape.shape) {
    case ShapeType::kBox:
      return fmt::format(R"(<box size="{} {} {}"/>)", d[0], d[1], d[2]);
    case ShapeType::kCylinder:
      return fmt::format(R"(<cylinder radius="{}" length="{}"/>)", d[0], d[1]);
    case ShapeType::kSphere:
      return fmt::format(R"(<sphere radius="{}"/>)", d[0]);
  }
  return {};
}

// A mesh names its asset (mjcf_mesh_asset), which MuJoCo collides as its convex hull.
std::string mjcf_geometry(const RobotShape& shape, const std::string& mesh_asset) {
  const auto& geometry = *shape.geometry;
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      return fmt::format(R"(type="box" size="{} {} {}")", box.dim.x / 2, box.dim.y / 2, box.dim.z / 2);
    }
    case urdf::Geometry::CYLINDER: {
      // A capsule's length joins its caps' centres, as MuJoCo's half-length does.
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      return fmt::format(R"(type="{}" size="{} {}")", shape.capsule ? "capsule" : "cylinder", cylinder.radius,
                         cylinder.length / 2);
    }
    case urdf::Geometry::SPHERE:
      return fmt::format(R"(type="sphere" size="{}")", static_cast<const urdf::Sphere&>(geometry).radius);
    case urdf::Geometry::MESH:
      return fmt::format(R"(type="mesh" mesh="{}")", mesh_asset);
    default:
      return {};
  }
}

// The hull's vertices inline, in the shape frame and scaled, so the model needs no file beside it.
std::string mjcf_mesh_asset(const std::string& name, const TriangleMesh& hull) {
  std::string vertices;
  for (const auto& v : hull.vertices) {
    if (!vertices.empty()) vertices += ' ';
    vertices += fmt::format("{} {} {}", v.x(), v.y(), v.z());
  }
  return fmt::format(R"(<mesh name="{}" vertex="{}"/>)", name, vertices);
}

std::string mjcf_geometry(const SceneObject& shape) {
  const auto& d = shape.dimensions;
  switch (shape.shape) {
    case ShapeType::kBox:
      return fmt::format(R"(type="box" size="{} {} {}")", d[0] / 2, d[1] / 2, d[2] / 2);
    case ShapeType::kCylinder:
      return fmt::format(R"(type="cylinder" size="{} {}")", d[0], d[1] / 2);
    case ShapeType::kSphere:
      return fmt::format(R"(type="sphere" size="{}")", d[0]);
  }
  return {};
}

// The table and the objects, each with the boxes it is made of relative to its own pose.
struct FixedBody {
  std::string name;
  Pose pose;
  std::vector<SceneObject> shapes;  // poses relative to the body
  std::string_view colour;
};

std::vector<FixedBody> fixed_bodies(const Workcell& workcell) {
  std::vector<FixedBody> bodies;
  if (workcell.table) bodies.push_back({workcell.table->name, workcell.table->pose, {*workcell.table}, kTableColour});
  for (const auto& object : workcell.objects)
    bodies.push_back({object.name, object.pose, workcell.collision_shapes(object), kObjectColour});
  for (auto& body : bodies) {
    for (auto& shape : body.shapes) shape.pose = body.pose.inverse() * shape.pose;
  }
  return bodies;
}

urdf::ModelInterfaceSharedPtr robot_urdf(const RobotModel& robot) { return detail::parse_urdf(robot.urdf_path()); }

std::string_view urdf_joint_type(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    default:
      return "fixed";
  }
}

void append_urdf_link(std::string& xml, const std::string& name, const std::vector<RobotShape>& shapes) {
  xml += fmt::format("  <link name=\"{}\">\n", name);
  for (const auto& shape : shapes) {
    const std::string origin = urdf_origin(shape.origin);
    const std::string geometry = urdf_geometry(shape);
    xml += fmt::format("    <visual>{}<geometry>{}</geometry><material name=\"robot\"/></visual>\n", origin, geometry);
    if (shape.capsule) {
      // URDF has no capsule: its caps are drawn as spheres on the cylinder's ends.
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*shape.geometry);
      for (const double end : {-0.5, 0.5}) {
        Pose cap = shape.origin;
        cap.position += shape.origin.orientation * Eigen::Vector3d(0.0, 0.0, end * cylinder.length);
        xml += fmt::format(
            "    <visual>{}<geometry><sphere radius=\"{}\"/></geometry><material name=\"robot\"/></visual>\n",
            urdf_origin(cap), cylinder.radius);
      }
    }
    xml +=
        fmt::format("    <collision name=\"{}\">{}<geometry>{}</geometry></collision>\n", shape.name, origin, geometry);
  }
  xml += "  </link>\n";
}

}  // namespace

std::string workcell_urdf(const RobotModel& robot, const Workcell& workcell) {
  const auto model = robot_urdf(robot);
  std::string xml = "<?xml version=\"1.0\"?>\n";
  xml += fmt::format("<robot name=\"{}_workcell\">\n", model->getName());
  xml += fmt::format("  <material name=\"robot\"><color rgba=\"{}\"/></material>\n", kRobotColour);
  xml += fmt::format("  <material name=\"table\"><color rgba=\"{}\"/></material>\n", kTableColour);
  xml += fmt::format("  <material name=\"object\"><color rgba=\"{}\"/></material>\n", kObjectColour);
  xml += fmt::format("  <link name=\"{}\"/>\n", kWorld);
  for (const auto& body : fixed_bodies(workcell)) {
    const std::string_view material = body.colour == kTableColour ? "table" : "object";
    xml += fmt::format("  <link name=\"{}\">\n", body.name);
    for (const auto& shape : body.shapes) {
      const std::string origin = urdf_origin(shape.pose);
      const std::string geometry = urdf_geometry(shape);
      xml += fmt::format("    <visual>{}<geometry>{}</geometry><material name=\"{}\"/></visual>\n", origin, geometry,
                         material);
      xml += fmt::format("    <collision name=\"{}\">{}<geometry>{}</geometry></collision>\n", shape.name, origin,
                         geometry);
    }
    xml += "  </link>\n";
    xml += fmt::format(
        "  <joint name=\"{0}_to_{1}\" type=\"fixed\"><parent link=\"{0}\"/><child link=\"{1}\"/>{2}</joint>\n", kWorld,
        body.name, urdf_origin(body.pose));
  }
  const auto root = model->getRoot();
  xml += fmt::format(
      "  <joint name=\"{0}_to_{1}\" type=\"fixed\"><parent link=\"{0}\"/><child link=\"{1}\"/>{2}</joint>\n", kWorld,
      root->name, urdf_origin(workcell.robot_base));
  // Links and joints in the robot's tree order, parents first.
  std::vector<urdf::LinkConstSharedPtr> pending{root};
  while (!pending.empty()) {
    const auto link = pending.front();
    pending.erase(pending.begin());
    append_urdf_link(xml, link->name, shapes_of(*link, robot));
    for (const auto& joint : link->child_joints) {
      xml += fmt::format("  <joint name=\"{}\" type=\"{}\">\n", joint->name, urdf_joint_type(joint->type));
      xml += fmt::format("    <parent link=\"{}\"/><child link=\"{}\"/>\n", joint->parent_link_name,
                         joint->child_link_name);
      xml += fmt::format("    {}\n", urdf_origin(pose_of(joint->parent_to_joint_origin_transform)));
      if (joint->type != urdf::Joint::FIXED) {
        xml += fmt::format("    <axis xyz=\"{} {} {}\"/>\n", joint->axis.x, joint->axis.y, joint->axis.z);
      }
      if (joint->limits && (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::PRISMATIC)) {
        xml += fmt::format("    <limit lower=\"{}\" upper=\"{}\" velocity=\"{}\" effort=\"{}\"/>\n",
                           joint->limits->lower, joint->limits->upper, joint->limits->velocity, joint->limits->effort);
      }
      if (joint->mimic) {
        xml += fmt::format("    <mimic joint=\"{}\" multiplier=\"{}\" offset=\"{}\"/>\n", joint->mimic->joint_name,
                           joint->mimic->multiplier, joint->mimic->offset);
      }
      xml += "  </joint>\n";
    }
    for (const auto& child : link->child_links) pending.push_back(child);
  }
  xml += "</robot>\n";
  return xml;
}

namespace {

// Contact bits of the physics model: the robot meets the objects and the table, never itself (the
// planner keeps its links apart, and the shapes of neighbouring links overlap).
constexpr std::string_view kRobotContact = R"(contype="1" conaffinity="2")";
constexpr std::string_view kWorldContact = R"(contype="2" conaffinity="3")";

struct MjcfWriter {
  std::string xml;
  std::vector<std::string> assets;
  std::vector<std::string> equalities;
  std::vector<std::string> actuators;
  const MjcfOptions* options{nullptr};
  const RobotModel* robot{nullptr};

  [[nodiscard]] bool physics() const { return options != nullptr && options->physics; }

  [[nodiscard]] bool is_arm_joint(const std::string& name) const {
    const auto& names = robot->joint_names();
    return std::find(names.begin(), names.end(), name) != names.end();
  }

  // The link's URDF inertial, its tensor turned from the <inertial><origin> frame into the link's
  // (MuJoCo takes a full tensor only in the body's axes).
  void inertial(const urdf::Link& link, const std::string& indent) {
    if (!link.inertial) return;
    const auto& i = *link.inertial;
    const Pose origin = pose_of(i.origin);
    Eigen::Matrix3d tensor;
    tensor << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
    const Eigen::Matrix3d r = origin.orientation.toRotationMatrix();
    const Eigen::Matrix3d in_link = r * tensor * r.transpose();
    xml += fmt::format(R"({}  <inertial pos="{} {} {}" mass="{}" fullinertia="{} {} {} {} {} {}"/>)"
                       "\n",
                       indent, origin.position.x(), origin.position.y(), origin.position.z(), i.mass, in_link(0, 0),
                       in_link(1, 1), in_link(2, 2), in_link(0, 1), in_link(0, 2), in_link(1, 2));
  }

  void body(const urdf::Link& link, const Pose& placement, const urdf::Joint* joint, int depth) {
    const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
    xml += fmt::format("{}<body name=\"{}\" {}>\n", indent, link.name, mjcf_placement(placement));
    if (physics()) inertial(link, indent);
    if (joint != nullptr && joint->type != urdf::Joint::FIXED) {
      const bool slide = joint->type == urdf::Joint::PRISMATIC;
      const bool arm = physics() && is_arm_joint(joint->name);
      std::string range;
      if (joint->limits && joint->type != urdf::Joint::CONTINUOUS) {
        range = fmt::format(R"( limited="true" range="{} {}")", joint->limits->lower, joint->limits->upper);
      }
      std::string dynamics;
      if (physics()) {
        // A finger's servo damping is the joint's, which MuJoCo's Euler integrator takes implicitly
        // (stable on a 15 g finger at 1 ms, where an actuator's velocity gain is not).
        const double damping =
            !arm && slide ? options->finger_damping : (joint->dynamics ? joint->dynamics->damping : 0.0);
        const double friction = joint->dynamics ? joint->dynamics->friction : 0.0;
        dynamics = fmt::format(R"( damping="{}" frictionloss="{}" solreffriction="0.002 1" armature="{}")", damping,
                               friction, arm ? options->armature : 0.0);
        const double effort = joint->limits ? joint->limits->effort : 0.0;
        if (arm) {
          actuators.push_back(fmt::format(R"(<motor name="{0}" joint="{0}" ctrllimited="true" ctrlrange="{1} {2}"/>)",
                                          joint->name, -effort, effort));
        } else if (slide) {
          actuators.push_back(fmt::format(
              R"(<general name="{0}" joint="{0}" gainprm="{1}" biastype="affine" biasprm="0 {2} 0" ctrllimited="true" )"
              R"(ctrlrange="{3} {4}" forcelimited="true" forcerange="{5} {6}"/>)",
              joint->name, options->finger_stiffness, -options->finger_stiffness,
              joint->limits ? joint->limits->lower : 0.0, joint->limits ? joint->limits->upper : 0.0, -effort, effort));
        }
      }
      xml += fmt::format("{}  <joint name=\"{}\" type=\"{}\" axis=\"{} {} {}\"{}{}/>\n", indent, joint->name,
                         slide ? "slide" : "hinge", joint->axis.x, joint->axis.y, joint->axis.z, range, dynamics);
      if (joint->mimic) {
        // Stiffer than MuJoCo's default, so the fingers move as one as the Franka Hand's do.
        const std::string_view stiff = physics() ? R"( solref="0.005 1" solimp="0.95 0.99 0.001")" : "";
        equalities.push_back(fmt::format(R"(<joint joint1="{}" joint2="{}" polycoef="{} {} 0 0 0"{}/>)", joint->name,
                                         joint->mimic->joint_name, joint->mimic->offset, joint->mimic->multiplier,
                                         stiff));
      }
    }
    const auto shapes = shapes_of(link, *robot);
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      const auto& shape = shapes[k];
      std::string mesh;
      if (shape.convex.hull) {
        // Link names are unique, so "<link>/<index>" is, whatever the collision names are.
        mesh = fmt::format("{}/{}", link.name, k);
        assets.push_back(mjcf_mesh_asset(mesh, *shape.convex.hull));
      }
      xml +=
          fmt::format("{}  <geom name=\"{}\" {} {} rgba=\"{}\"{}{}/>\n", indent, shape.name, mjcf_geometry(shape, mesh),
                      mjcf_placement(shape.origin), kRobotColour, physics() ? " " : "", physics() ? kRobotContact : "");
    }
    for (const auto& child : link.child_joints) {
      const auto& child_link =
          *std::find_if(link.child_links.begin(), link.child_links.end(),
                        [&](const auto& candidate) { return candidate->name == child->child_link_name; });
      body(*child_link, pose_of(child->parent_to_joint_origin_transform), child.get(), depth + 1);
    }
    xml += fmt::format("{}</body>\n", indent);
  }
};

}  // namespace

namespace {

double volume_of(const SceneObject& shape) {
  const auto& d = shape.dimensions;
  switch (shape.shape) {
    case ShapeType::kBox:
      return d[0] * d[1] * d[2];
    case ShapeType::kCylinder:
      return std::numbers::pi * d[0] * d[0] * d[1];
    case ShapeType::kSphere:
      return 4.0 / 3.0 * std::numbers::pi * d[0] * d[0] * d[0];
  }
  return 0.0;
}

// The physics world's table and objects: the table static, every object a free body whose shapes
// share its mass by volume. Object geoms take precedence (priority) in their contacts, so an
// object's friction is the coefficient of its contacts with the fingers and the table; condim 4
// adds torsional friction (0.02 m, the reach of a finger pad's contact patch), so a held object
// does not swing about the fingers' axis. A margin equal
// to the gap reports contacts within 1 mm without pushing them apart: what rests on something
// stays in contact with it through the micrometres a grasp lifts it.
void append_physics_bodies(std::string& xml, const Workcell& workcell) {
  // The table top is a plane at the table frame's z = 0: MuJoCo's box-box collision launched a
  // thin tray resting turned on the table's box. The box is drawn, not collided, and from a body
  // of its own (beside the plane, MuJoCo 2.2 reported every corner of a box on it twice).
  const std::string top = workcell.table ? workcell.table->name : "ground";
  xml += fmt::format("    <body name=\"{}\">\n", top);
  xml += fmt::format("      <geom name=\"{}\" type=\"plane\" size=\"0 0 1\" rgba=\"{}\" {}/>\n", top, kTableColour,
                     kWorldContact);
  xml += "    </body>\n";
  if (workcell.table) {
    const SceneObject& table = *workcell.table;
    xml += fmt::format("    <body name=\"{0}/box\" {1}>\n", table.name, mjcf_placement(table.pose));
    xml += fmt::format("      <geom name=\"{}/box\" {} rgba=\"{}\" contype=\"0\" conaffinity=\"0\"/>\n", table.name,
                       mjcf_geometry(table), kTableColour);
    xml += "    </body>\n";
  }
  for (const auto& object : workcell.objects) {
    const ObjectPhysics physics = workcell.physics_of(object.name);
    auto shapes = workcell.collision_shapes(object);
    double volume = 0.0;
    for (const auto& shape : shapes) volume += volume_of(shape);
    xml += fmt::format("    <body name=\"{}\" {}>\n", object.name, mjcf_placement(object.pose));
    xml += fmt::format("      <freejoint name=\"{}\"/>\n", object.name);
    for (auto& shape : shapes) {
      shape.pose = object.pose.inverse() * shape.pose;
      xml += fmt::format(
          "      <geom name=\"{}\" {} {} mass=\"{}\" friction=\"{} 0.02 0.0001\" condim=\"4\" priority=\"1\" "
          "solref=\"0.002 1\" solimp=\"0.95 0.99 0.001\" margin=\"0.001\" gap=\"0.001\" "
          "rgba=\"{}\" {}/>\n",
          shape.name, mjcf_geometry(shape), mjcf_placement(shape.pose), physics.mass * volume_of(shape) / volume,
          physics.friction, kObjectColour, kWorldContact);
    }
    xml += "    </body>\n";
  }
}

}  // namespace

std::string workcell_mjcf(const RobotModel& robot, const Workcell& workcell, const MjcfOptions& options) {
  const auto model = robot_urdf(robot);
  MjcfWriter writer;
  writer.options = &options;
  writer.robot = &robot;
  writer.xml = fmt::format("<mujoco model=\"{}_workcell\">\n", model->getName());
  if (options.physics) {
    if (!(options.timestep > 0.0) || !std::isfinite(options.timestep))
      throw InvalidInputError(fmt::format("mjcf: time step {} s is not positive", options.timestep));
    // Links without a URDF inertial (the base, frames) take theirs from the geometry.
    writer.xml += "  <compiler angle=\"radian\" inertiafromgeom=\"auto\"/>\n";
    writer.xml +=
        fmt::format(R"(  <option timestep="{}" integrator="Euler" jacobian="sparse" cone="elliptic" impratio="{}"/>)"
                    "\n",
                    options.timestep, options.impratio);
  } else {
    writer.xml += "  <compiler angle=\"radian\" inertiafromgeom=\"true\"/>\n";
  }
  const std::size_t assets_at = writer.xml.size();
  writer.xml += "  <worldbody>\n";
  writer.xml += "    <light name=\"top\" pos=\"0 0 3\" dir=\"0 0 -1\"/>\n";
  if (options.physics) append_physics_bodies(writer.xml, workcell);
  for (const auto& body : options.physics ? std::vector<FixedBody>{} : fixed_bodies(workcell)) {
    writer.xml += fmt::format("    <body name=\"{}\" {}>\n", body.name, mjcf_placement(body.pose));
    for (const auto& shape : body.shapes) {
      writer.xml += fmt::format("      <geom name=\"{}\" {} {} rgba=\"{}\"/>\n", shape.name, mjcf_geometry(shape),
                                mjcf_placement(shape.pose), body.colour);
    }
    writer.xml += "    </body>\n";
  }
  writer.body(*model->getRoot(), workcell.robot_base, nullptr, 2);
  writer.xml += "  </worldbody>\n";
  if (!writer.assets.empty()) {
    std::string assets = "  <asset>\n";
    for (const auto& asset : writer.assets) assets += fmt::format("    {}\n", asset);
    assets += "  </asset>\n";
    writer.xml.insert(assets_at, assets);
  }
  if (!writer.equalities.empty()) {
    writer.xml += "  <equality>\n";
    for (const auto& equality : writer.equalities) writer.xml += fmt::format("    {}\n", equality);
    writer.xml += "  </equality>\n";
  }
  if (!writer.actuators.empty()) {
    writer.xml += "  <actuator>\n";
    for (const auto& actuator : writer.actuators) writer.xml += fmt::format("    {}\n", actuator);
    writer.xml += "  </actuator>\n";
  }
  writer.xml += "</mujoco>\n";
  return writer.xml;
}

}  // namespace showme::planner
