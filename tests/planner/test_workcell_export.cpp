// The robot and a workcell exported for other tools: the URDF reads back with urdfdom (the
// project's own URDF reader) with the table and the objects at their poses, and its chain from the
// table frame to the tool is the robot model's at the workcell's base; the MJCF is well-formed XML
// with the same bodies and, where MuJoCo is installed, loads and puts the tool where the model does.
#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "showme/core/workcell.hpp"
#include "showme/planner/primitive_planner.hpp"
#include "showme/planner/robot_model.hpp"
#include "showme/planner/triangle_mesh.hpp"
#include "showme/planner/workcell_export.hpp"
#include "temporary_directory.hpp"

#ifdef SHOWME_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace showme::planner {
namespace {

namespace fs = std::filesystem;

const fs::path kExample = fs::path(SHOWME_SOURCE_DIR) / "examples" / "cups_on_tray";

Workcell example_workcell() {
  return read_workcell_with_scene(kExample / "workcells" / "tray_moved.yaml", (kExample / "scene.yaml").string());
}

Eigen::Isometry3d isometry_of(const urdf::Pose& pose) {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = Eigen::Quaterniond(w, x, y, z).toRotationMatrix();
  result.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return result;
}

// T_world_link of the parsed URDF, the named revolute joints at `q` (others at zero).
Eigen::Isometry3d urdf_link_pose(const urdf::ModelInterface& model, const std::string& link_name,
                                 const std::vector<std::string>& joint_names, const Eigen::VectorXd& q) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  auto link = model.getLink(link_name);
  while (link->parent_joint) {
    const auto& joint = *link->parent_joint;
    Eigen::Isometry3d step = isometry_of(joint.parent_to_joint_origin_transform);
    for (std::size_t j = 0; j < joint_names.size(); ++j) {
      if (joint_names[j] == joint.name) {
        step.rotate(Eigen::AngleAxisd(q[static_cast<Eigen::Index>(j)],
                                      Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z)));
      }
    }
    pose = step * pose;
    link = model.getLink(joint.parent_link_name);
  }
  return pose;
}

TEST(WorkcellExport, UrdfReadsBackWithTheWorkcellAndTheRobotAtItsBase) {
  const auto robot = RobotModel::panda();
  const auto workcell = example_workcell();
  const auto model = urdf::parseURDF(workcell_urdf(robot, workcell));
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getRoot()->name, "world");
  for (const char* name : {"table", "tray", "cup_1", "cup_2", "panda_link0", "panda_hand_tcp", "panda_leftfinger"}) {
    EXPECT_TRUE(model->getLink(name)) << name;
  }

  // Each object where the workcell puts it, with its size.
  for (const auto& object : workcell.objects) {
    const auto link = model->getLink(object.name);
    ASSERT_TRUE(link && link->parent_joint) << object.name;
    EXPECT_EQ(link->parent_joint->parent_link_name, "world");
    const Eigen::Isometry3d placed = isometry_of(link->parent_joint->parent_to_joint_origin_transform);
    EXPECT_TRUE(placed.isApprox(object.pose.to_isometry(), 1e-9)) << object.name;
    ASSERT_FALSE(link->collision_array.empty()) << object.name;
    EXPECT_FALSE(link->visual_array.empty()) << object.name;
  }
  const auto cup = model->getLink("cup_1");
  ASSERT_EQ(cup->collision_array.size(), 1U);
  const auto& box = dynamic_cast<const urdf::Box&>(*cup->collision_array[0]->geometry);
  EXPECT_DOUBLE_EQ(box.dim.x, 0.065);
  EXPECT_DOUBLE_EQ(box.dim.z, 0.1);
  const auto table = model->getLink("table");
  const auto& table_box = dynamic_cast<const urdf::Box&>(*table->collision_array[0]->geometry);
  EXPECT_DOUBLE_EQ(table_box.dim.x, workcell.table->dimensions[0]);

  // Every link's shapes drawn, each mesh once and by its absolute file, and the tool where the
  // robot model puts it.
  for (const char* name : {"panda_link1", "panda_hand", "panda_leftfinger"}) {
    const auto link = model->getLink(name);
    ASSERT_FALSE(link->collision_array.empty()) << name;
    EXPECT_EQ(link->visual_array.size(), link->collision_array.size()) << name;
    const auto& mesh = dynamic_cast<const urdf::Mesh&>(*link->collision_array[0]->geometry);
    ASSERT_TRUE(mesh.filename.starts_with("file:///")) << mesh.filename;
    EXPECT_TRUE(fs::is_regular_file(mesh.filename.substr(7))) << mesh.filename;
    EXPECT_DOUBLE_EQ(mesh.scale.x, 1.0);
  }
  const Eigen::VectorXd q = ready_positions();
  const Eigen::Isometry3d expected = workcell.robot_base.to_isometry() * robot.tip_pose(q);
  const Eigen::Isometry3d tool = urdf_link_pose(*model, "panda_hand_tcp", robot.joint_names(), q);
  EXPECT_LT((tool.translation() - expected.translation()).norm(), 1e-9);
  EXPECT_TRUE(tool.linear().isApprox(expected.linear(), 1e-9));
}

const fs::path kLimits = fs::path(SHOWME_SOURCE_DIR) / "planner" / "urdf" / "panda_limits.yaml";

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// The same solid: the same hull vertices, in the same frame.
void expect_same_shapes(const RobotModel& exported, const RobotModel& robot) {
  for (const auto& link : robot.links()) {
    const auto index = exported.link_index(link.name);
    ASSERT_TRUE(index) << link.name;
    const auto& shapes = exported.links()[*index].shapes;
    ASSERT_EQ(shapes.size(), link.shapes.size()) << link.name;
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      EXPECT_EQ(shapes[k].kind, link.shapes[k].kind) << link.name;
      EXPECT_TRUE(shapes[k].origin.isApprox(link.shapes[k].origin, 1e-12)) << link.name;
      if (!link.shapes[k].hull) continue;
      ASSERT_TRUE(shapes[k].hull) << link.name;
      ASSERT_EQ(shapes[k].hull->vertices.size(), link.shapes[k].hull->vertices.size()) << link.name;
      for (std::size_t v = 0; v < shapes[k].hull->vertices.size(); ++v)
        EXPECT_TRUE(shapes[k].hull->vertices[v].isApprox(link.shapes[k].hull->vertices[v], 1e-12)) << link.name;
    }
  }
}

// The exported URDF names its meshes by absolute path: the robot model reads it from another
// folder with the same hulls as the project's URDF.
TEST(WorkcellExport, UrdfLoadsFromAnotherFolderWithTheSameMeshes) {
  const auto robot = RobotModel::panda();
  const testing::TemporaryDirectory folder("workcell-export");
  const fs::path file = folder.path() / "workcell.urdf";
  std::ofstream(file) << workcell_urdf(robot, example_workcell());
  const RobotModel exported(file, "panda_link0", "panda_hand_tcp", kLimits);
  expect_same_shapes(exported, robot);
}

// A robot with primitives, a scaled mesh and a link of two meshes: a capsule is drawn as its
// cylinder and two spheres, a mesh keeps its scale, all read back as the same shapes, and in MJCF
// each mesh is a geom of its own.
TEST(WorkcellExport, UrdfAndMjcfKeepCapsulesMeshScalesAndSeveralMeshesALink) {
  const fs::path source = fs::path(SHOWME_SOURCE_DIR) / "planner" / "urdf";
  std::string text = text_of(source / "panda.urdf");
  replace(text, R"(<geometry><mesh filename="meshes/link1.obj"/></geometry>)",
          R"(<geometry><cylinder radius="0.06" length="0.17"/></geometry>)");
  replace(text, R"(<collision name="panda_link1_hull">)", R"(<collision name="panda_link1_capsule">)");
  replace(text, R"(<mesh filename="meshes/hand.obj"/>)", R"(<mesh filename="meshes/hand.obj" scale="1.5 1 2"/>)");
  replace(text, R"(<collision name="panda_link7_hull">)",
          R"(<collision name="panda_link7_piece"><origin xyz="0.05 0 0" rpy="0 0 0.5"/>)"
          R"(<geometry><mesh filename="meshes/finger.obj"/></geometry></collision>)"
          R"(<collision name="panda_link7_hull">)");
  const std::string relative = R"(filename="meshes/)";
  const std::string absolute = R"(filename=")" + (source / "meshes").string() + "/";
  for (auto at = text.find(relative); at != std::string::npos; at = text.find(relative, at + absolute.size()))
    text.replace(at, relative.size(), absolute);
  const testing::TemporaryDirectory folder("workcell-export");
  const fs::path urdf = folder.path() / "robot.urdf";
  std::ofstream(urdf) << text;
  const RobotModel robot(urdf, "panda_link0", "panda_hand_tcp", kLimits);

  const fs::path file = folder.path() / "workcell.urdf";
  std::ofstream(file) << workcell_urdf(robot, example_workcell());
  const auto model = urdf::parseURDF(text_of(file));
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getLink("panda_link1")->visual_array.size(), 3U);  // a cylinder and two spheres
  const auto& hand = dynamic_cast<const urdf::Mesh&>(*model->getLink("panda_hand")->collision_array[0]->geometry);
  EXPECT_DOUBLE_EQ(hand.scale.x, 1.5);
  EXPECT_DOUBLE_EQ(hand.scale.z, 2.0);
  expect_same_shapes(RobotModel(file, "panda_link0", "panda_hand_tcp", kLimits), robot);

#ifdef SHOWME_HAVE_MUJOCO
  const fs::path mjcf = folder.path() / "workcell.xml";
  std::ofstream(mjcf) << workcell_mjcf(robot, example_workcell());
  char error[1000] = "";
  mjModel* loaded = mj_loadXML(mjcf.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(loaded, nullptr) << error;
  const int link7 = mj_name2id(loaded, mjOBJ_BODY, "panda_link7");
  ASSERT_GE(link7, 0);
  EXPECT_EQ(loaded->body_geomnum[link7], 2);
  for (const char* name : {"panda_link7_piece", "panda_link7_hull"})
    EXPECT_EQ(loaded->geom_type[mj_name2id(loaded, mjOBJ_GEOM, name)], mjGEOM_MESH) << name;
  EXPECT_EQ(loaded->geom_type[mj_name2id(loaded, mjOBJ_GEOM, "panda_link1_capsule")], mjGEOM_CAPSULE);
  mj_deleteModel(loaded);
#endif
}

// A link above the model's base is not one of its links: its mesh is read the same way.
TEST(WorkcellExport, AMeshOfALinkOutsideTheModelIsReadTheSameWay) {
  const RobotModel robot(fs::path(SHOWME_SOURCE_DIR) / "planner" / "urdf" / "panda.urdf", "panda_link1",
                         "panda_hand_tcp", kLimits);
  ASSERT_FALSE(robot.link_index("panda_link0"));
  const auto panda = RobotModel::panda();
  const auto& base = panda.links()[*panda.link_index("panda_link0")].shapes.at(0);
  const testing::TemporaryDirectory folder("workcell-export");
  const fs::path file = folder.path() / "workcell.urdf";
  std::ofstream(file) << workcell_urdf(robot, example_workcell());
  const RobotModel exported(file, "panda_link0", "panda_hand_tcp", kLimits);
  const auto& read = exported.links()[*exported.link_index("panda_link0")].shapes.at(0);
  ASSERT_TRUE(read.hull);
  EXPECT_EQ(read.mesh, base.mesh);
  EXPECT_EQ(read.hull->vertices.size(), base.hull->vertices.size());
  const std::string xml = workcell_mjcf(robot, example_workcell());
  EXPECT_NE(xml.find(R"(<mesh name="panda_link0/0" vertex=")"), std::string::npos);
}

TEST(WorkcellExport, MjcfHasEveryBody) {
  const auto robot = RobotModel::panda();
  const auto workcell = example_workcell();
  const std::string xml = workcell_mjcf(robot, workcell);
  tinyxml2::XMLDocument document;
  ASSERT_EQ(document.Parse(xml.c_str()), tinyxml2::XML_SUCCESS) << document.ErrorStr();
  std::set<std::string> bodies;
  std::vector<const tinyxml2::XMLElement*> pending{document.RootElement()->FirstChildElement("worldbody")};
  while (!pending.empty()) {
    const auto* element = pending.back();
    pending.pop_back();
    for (const auto* child = element->FirstChildElement("body"); child != nullptr;
         child = child->NextSiblingElement("body")) {
      bodies.insert(child->Attribute("name"));
      pending.push_back(child);
    }
  }
  for (const char* name : {"table", "tray", "cup_1", "cup_2", "panda_link0", "panda_link7", "panda_hand_tcp",
                           "panda_leftfinger", "panda_rightfinger"}) {
    EXPECT_TRUE(bodies.contains(name)) << name;
  }
  ASSERT_NE(document.RootElement()->FirstChildElement("equality"), nullptr);  // the mimicking finger
}

#ifdef SHOWME_HAVE_MUJOCO
TEST(WorkcellExport, MjcfLoadsInMujocoWithTheToolWhereTheModelPutsIt) {
  const auto robot = RobotModel::panda();
  const auto workcell = example_workcell();
  const fs::path file = fs::temp_directory_path() / ("showme-workcell-" + std::to_string(::getpid()) + ".xml");
  std::ofstream(file) << workcell_mjcf(robot, workcell);
  char error[1000] = "";
  mjModel* model = mj_loadXML(file.c_str(), nullptr, error, sizeof(error));
  fs::remove(file);
  ASSERT_NE(model, nullptr) << error;
  EXPECT_EQ(model->nq, 9);  // seven arm joints and two fingers
  mjData* data = mj_makeData(model);
  const Eigen::VectorXd q = ready_positions();
  for (std::size_t j = 0; j < robot.joint_names().size(); ++j) {
    const int joint = mj_name2id(model, mjOBJ_JOINT, robot.joint_names()[j].c_str());
    ASSERT_GE(joint, 0) << robot.joint_names()[j];
    data->qpos[model->jnt_qposadr[joint]] = q[static_cast<Eigen::Index>(j)];
  }
  mj_kinematics(model, data);
  const int tool = mj_name2id(model, mjOBJ_BODY, "panda_hand_tcp");
  ASSERT_GE(tool, 0);
  const Eigen::Vector3d expected = (workcell.robot_base.to_isometry() * robot.tip_pose(q)).translation();
  const Eigen::Vector3d placed(data->xpos[3 * tool], data->xpos[3 * tool + 1], data->xpos[3 * tool + 2]);
  EXPECT_LT((placed - expected).norm(), 1e-6);
  const int cup = mj_name2id(model, mjOBJ_BODY, "cup_1");
  ASSERT_GE(cup, 0);
  EXPECT_NEAR(data->xpos[3 * cup], workcell.find_object("cup_1")->pose.position.x(), 1e-9);

  // Every mesh geom is its link's hull where the robot model puts it: each of MuJoCo's vertices
  // (in floats) on the hull's boundary, one for each of the hull's.
  const auto poses = robot.link_poses(q, 0.0);  // the fingers closed, at MuJoCo's qpos 0
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    const auto& link = robot.links()[l];
    if (link.shapes.empty()) continue;
    // The link's geoms in the URDF's order, as the model has its shapes.
    const int body = mj_name2id(model, mjOBJ_BODY, link.name.c_str());
    ASSERT_GE(body, 0) << link.name;
    ASSERT_EQ(static_cast<std::size_t>(model->body_geomnum[body]), link.shapes.size()) << link.name;
    for (std::size_t k = 0; k < link.shapes.size(); ++k) {
      const auto& shape = link.shapes[k];
      ASSERT_TRUE(shape.hull) << link.name;
      const int geom = model->body_geomadr[body] + static_cast<int>(k);
      ASSERT_EQ(model->geom_type[geom], mjGEOM_MESH) << link.name;
      const int mesh = model->geom_dataid[geom];
      ASSERT_EQ(static_cast<std::size_t>(model->mesh_vertnum[mesh]), shape.hull->vertices.size()) << link.name;
      const Eigen::Isometry3d world_shape = workcell.robot_base.to_isometry() * poses[l] * shape.origin;
      const Eigen::Vector3d geom_pos(data->geom_xpos[3 * geom], data->geom_xpos[3 * geom + 1],
                                     data->geom_xpos[3 * geom + 2]);
      const Eigen::Matrix3d geom_rot =
          Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data->geom_xmat + 9 * geom);
      double farthest = 0.0;
      for (int v = 0; v < model->mesh_vertnum[mesh]; ++v) {
        const float* vertex = model->mesh_vert + 3 * (model->mesh_vertadr[mesh] + v);
        const Eigen::Vector3d in_world =
            geom_pos + geom_rot * Eigen::Vector3f(vertex[0], vertex[1], vertex[2]).cast<double>();
        farthest = std::max(farthest, std::abs(hull_plane_distance(*shape.hull, world_shape.inverse() * in_world)));
      }
      EXPECT_LT(farthest, 1e-5) << link.name;
    }
  }
  mj_deleteData(data);
  mj_deleteModel(model);
}

// The physics model: the URDF's masses on the links, a motor per arm joint limited to its
// effort, a servo per finger, every object a free body of its workcell mass and friction.
TEST(WorkcellExport, PhysicsMjcfCarriesTheDynamics) {
  const auto robot = RobotModel::panda();
  Workcell workcell = example_workcell();
  workcell.physics_keys.push_back({"cup_1", 0.25, 0.4});
  MjcfOptions options;
  options.physics = true;
  const fs::path file = fs::temp_directory_path() / ("showme-physics-" + std::to_string(::getpid()) + ".xml");
  std::ofstream(file) << workcell_mjcf(robot, workcell, options);
  char error[1000] = "";
  mjModel* model = mj_loadXML(file.c_str(), nullptr, error, sizeof(error));
  fs::remove(file);
  ASSERT_NE(model, nullptr) << error;
  EXPECT_DOUBLE_EQ(model->opt.timestep, 0.001);
  EXPECT_EQ(model->opt.cone, mjCONE_ELLIPTIC);
  EXPECT_NEAR(model->body_mass[mj_name2id(model, mjOBJ_BODY, "panda_link1")], 4.970684, 1e-9);
  EXPECT_NEAR(model->body_mass[mj_name2id(model, mjOBJ_BODY, "panda_hand")], 0.73, 1e-9);
  // The mesh geoms add no mass to a link that has an inertial.
  EXPECT_NEAR(model->body_mass[mj_name2id(model, mjOBJ_BODY, "panda_leftfinger")], 0.015, 1e-9);
  EXPECT_EQ(model->geom_type[mj_name2id(model, mjOBJ_GEOM, "panda_leftfinger_hull")], mjGEOM_MESH);
  EXPECT_EQ(model->nu, 9);
  const int elbow = mj_name2id(model, mjOBJ_ACTUATOR, "panda_joint4");
  ASSERT_GE(elbow, 0);
  EXPECT_DOUBLE_EQ(model->actuator_ctrlrange[2 * elbow + 1], 87.0);
  const int wrist = mj_name2id(model, mjOBJ_ACTUATOR, "panda_joint7");
  EXPECT_DOUBLE_EQ(model->actuator_ctrlrange[2 * wrist + 1], 12.0);
  const int finger = mj_name2id(model, mjOBJ_ACTUATOR, "panda_finger_joint1");
  ASSERT_GE(finger, 0);
  EXPECT_DOUBLE_EQ(model->actuator_forcerange[2 * finger + 1], 70.0);
  EXPECT_NEAR(model->dof_frictionloss[model->jnt_dofadr[mj_name2id(model, mjOBJ_JOINT, "panda_joint1")]], 0.54615 / 2,
              1e-6);
  const int cup = mj_name2id(model, mjOBJ_BODY, "cup_1");
  ASSERT_GE(cup, 0);
  EXPECT_EQ(model->jnt_type[model->body_jntadr[cup]], mjJNT_FREE);
  EXPECT_NEAR(model->body_mass[cup], 0.25, 1e-9);
  EXPECT_NEAR(model->geom_friction[3 * mj_name2id(model, mjOBJ_GEOM, "cup_1")], 0.4, 1e-12);
  // The tray weighs its default.
  const int tray = mj_name2id(model, mjOBJ_BODY, "tray");
  ASSERT_GE(tray, 0);
  EXPECT_NEAR(model->body_mass[tray], workcell.physics_of("tray").mass, 1e-9);
  mj_deleteModel(model);
}
#endif

}  // namespace
}  // namespace showme::planner
