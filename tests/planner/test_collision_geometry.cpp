// The Panda's collision shapes (planner/urdf/panda.urdf) against the robot's collision meshes
// (franka_description's, in shared/reference/panda-collision beside the clone; skipped without):
// per link, every mesh vertex lies inside the link's shapes, and the shapes stand out beyond the
// mesh by no more than a stated bound. VAMP's spheres are measured the same way, for the record.
//
// Stand-out: points are sampled on each shape's surface every kSampleStep (those inside another
// shape of the link are not on the union's surface, and those inside the mesh do not stand out:
// both are left out); a sample's stand-out is its distance to the nearest triangle of the mesh. The
// largest is the one-sided Hausdorff distance from the shapes' surface to the mesh. "Beyond the
// robot" leaves out the samples inside a neighbouring link's mesh at every angle of the joint
// between them too: a capsule's cap that reaches into the next link on the joint axis.
#include <gtest/gtest.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "showme/planner/robot_model.hpp"

namespace showme::planner {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

const fs::path kReference = fs::path(SHOWME_REFERENCE_DIR) / "panda-collision";

#define SKIP_WITHOUT_MESHES()                                 \
  if (!fs::is_directory(kReference / "meshes" / "collision")) \
  GTEST_SKIP() << "no Panda collision meshes in " << kReference

constexpr double kContainTolerance = 0.0005;  // m: a vertex may lie this far outside the shapes
constexpr double kSampleStep = 0.002;         // m between surface samples

struct Mesh {
  std::vector<Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// The `v x y z` and `f a b c ...` lines of a Wavefront OBJ (faces fanned into triangles; the
// `/vt/vn` parts of a face index and negative, relative indices are understood).
Mesh read_obj(const fs::path& path, const Eigen::Isometry3d& placement) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  Mesh mesh;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    if (tag == "v") {
      Vector3d v;
      fields >> v.x() >> v.y() >> v.z();
      mesh.vertices.push_back(placement * v);
    } else if (tag == "f") {
      std::vector<int> face;
      std::string corner;
      while (fields >> corner) {
        const int index = std::stoi(corner.substr(0, corner.find('/')));
        face.push_back(index > 0 ? index - 1 : static_cast<int>(mesh.vertices.size()) + index);
      }
      for (std::size_t i = 2; i < face.size(); ++i) mesh.triangles.push_back({face[0], face[i - 1], face[i]});
    }
  }
  return mesh;
}

// The mesh's vertices and points on its triangles about kSampleStep apart: what must lie inside.
std::vector<Vector3d> surface_points(const Mesh& mesh) {
  std::vector<Vector3d> points = mesh.vertices;
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.vertices[t[0]];
    const Vector3d& b = mesh.vertices[t[1]];
    const Vector3d& c = mesh.vertices[t[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = static_cast<int>(std::ceil(longest / kSampleStep));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) points.push_back(a + (b - a) * i / n + (c - a) * j / n);
  }
  return points;
}

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vector3d closest_on_triangle(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double distance_to_mesh(const Vector3d& p, const Mesh& mesh) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.vertices[t[0]];
    const Vector3d& b = mesh.vertices[t[1]];
    const Vector3d& c = mesh.vertices[t[2]];
    best = std::min(best, (closest_on_triangle(p, a, b, c) - p).squaredNorm());
  }
  return std::sqrt(best);
}

// Signed distance from p (link frame) to the shape: negative inside.
double signed_distance(const CollisionShape& shape, const Vector3d& p_link) {
  const Vector3d p = shape.origin.inverse() * p_link;
  switch (shape.kind) {
    case CollisionShape::Kind::kBox: {
      const Vector3d q = p.cwiseAbs() - shape.size / 2.0;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case CollisionShape::Kind::kSphere:
      return p.norm() - shape.size.x();
    case CollisionShape::Kind::kCapsule: {
      const double half = shape.size.y() / 2.0;
      const Vector3d on_axis(0, 0, std::clamp(p.z(), -half, half));
      return (p - on_axis).norm() - shape.size.x();
    }
    case CollisionShape::Kind::kCylinder: {
      const double radial = std::hypot(p.x(), p.y()) - shape.size.x();
      const double axial = std::abs(p.z()) - shape.size.y() / 2.0;
      return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0)) + std::min(std::max(radial, axial), 0.0);
    }
  }
  return 0.0;
}

// Points on the shape's surface about kSampleStep apart, in the link frame.
std::vector<Vector3d> surface_samples(const CollisionShape& shape) {
  std::vector<Vector3d> local;
  const auto steps = [](double extent) { return std::max(2, static_cast<int>(std::ceil(extent / kSampleStep)) + 1); };
  const auto sphere_cap = [&](double r, double z0, int sign) {  // a hemisphere (sign +-1) or sphere (0)
    const int n = std::max(50, static_cast<int>(4.0 * M_PI * r * r / (kSampleStep * kSampleStep)));
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / n;
      if (sign != 0 && z * sign < 0) continue;
      const double rho = std::sqrt(1.0 - z * z);
      local.emplace_back(r * rho * std::cos(golden * i), r * rho * std::sin(golden * i), z0 + r * z);
    }
  };
  switch (shape.kind) {
    case CollisionShape::Kind::kBox: {
      const Vector3d h = shape.size / 2.0;
      for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int nu = steps(shape.size[u]), nv = steps(shape.size[v]);
        for (int side = -1; side <= 1; side += 2)
          for (int i = 0; i < nu; ++i)
            for (int j = 0; j < nv; ++j) {
              Vector3d p;
              p[axis] = side * h[axis];
              p[u] = -h[u] + shape.size[u] * i / (nu - 1);
              p[v] = -h[v] + shape.size[v] * j / (nv - 1);
              local.push_back(p);
            }
      }
      break;
    }
    case CollisionShape::Kind::kSphere:
      sphere_cap(shape.size.x(), 0.0, 0);
      break;
    case CollisionShape::Kind::kCapsule:
    case CollisionShape::Kind::kCylinder: {
      const double r = shape.size.x(), half = shape.size.y() / 2.0;
      const int na = steps(2.0 * M_PI * r), nz = steps(shape.size.y());
      for (int i = 0; i < na; ++i)
        for (int j = 0; j < nz; ++j) {
          const double a = 2.0 * M_PI * i / na;
          local.emplace_back(r * std::cos(a), r * std::sin(a), -half + shape.size.y() * j / (nz - 1));
        }
      if (shape.kind == CollisionShape::Kind::kCapsule) {
        sphere_cap(r, half, 1);
        sphere_cap(r, -half, -1);
      } else {
        for (int i = 0; i < nz; ++i) {  // the flat ends, as rings
          const double rr = r * i / std::max(1, nz - 1);
          const int n = std::max(1, steps(2.0 * M_PI * rr));
          for (int k = 0; k < n; ++k)
            for (int side = -1; side <= 1; side += 2)
              local.emplace_back(rr * std::cos(2.0 * M_PI * k / n), rr * std::sin(2.0 * M_PI * k / n), side * half);
        }
      }
      break;
    }
  }
  for (Vector3d& p : local) p = shape.origin * p;
  return local;
}

// Whether p lies inside the closed mesh: its winding number (the triangles' solid angles seen from
// p, van Oosterom and Strackee) is about 1 inside and 0 outside, whichever way the faces turn.
bool inside_mesh(const Vector3d& p, const Mesh& mesh) {
  double solid = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vector3d a = mesh.vertices[t[0]] - p, b = mesh.vertices[t[1]] - p, c = mesh.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    solid += 2.0 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return std::abs(solid) > 2.0 * M_PI;
}

// A neighbouring link's mesh in this link's frame, at each sampled angle of the joint between them:
// a point inside it at every angle is inside the robot whatever that joint does.
using Neighbour = std::vector<Mesh>;

struct Fit {
  double outside{0.0};               // m: the farthest a point of the mesh lies outside the shapes (0: all inside)
  double stand_out{0.0};             // m: the farthest a point of the shapes' surface lies from the link's mesh
  double beyond_robot{0.0};          // m: the same over the points outside the neighbours' meshes too
  Vector3d worst{Vector3d::Zero()};  // where beyond_robot is reached (link frame)
};

Fit measure(const std::vector<CollisionShape>& shapes, const Mesh& mesh,
            const std::vector<Neighbour>& neighbours = {}) {
  Fit fit;
  for (const Vector3d& v : surface_points(mesh)) {
    double inside = std::numeric_limits<double>::infinity();
    for (const CollisionShape& shape : shapes) inside = std::min(inside, signed_distance(shape, v));
    fit.outside = std::max(fit.outside, inside);
  }
  for (std::size_t s = 0; s < shapes.size(); ++s)
    for (const Vector3d& p : surface_samples(shapes[s])) {
      bool covered = false;
      for (std::size_t o = 0; o < shapes.size() && !covered; ++o)
        covered = o != s && signed_distance(shapes[o], p) < -1e-6;
      if (covered || inside_mesh(p, mesh)) continue;
      const double distance = distance_to_mesh(p, mesh);
      fit.stand_out = std::max(fit.stand_out, distance);
      if (distance <= fit.beyond_robot) continue;
      const bool in_neighbour = std::any_of(neighbours.begin(), neighbours.end(), [&](const Neighbour& n) {
        return std::all_of(n.begin(), n.end(), [&](const Mesh& m) { return inside_mesh(p, m); });
      });
      if (!in_neighbour) fit.beyond_robot = distance, fit.worst = p;
    }
  return fit;
}

// Each link's mesh as the reference URDF places it in the link frame: identity, except the right
// finger's, turned half a turn about z.
struct LinkMesh {
  std::string link;
  std::string file;
  Eigen::Isometry3d placement{Eigen::Isometry3d::Identity()};
};

std::vector<LinkMesh> link_meshes() {
  std::vector<LinkMesh> meshes;
  for (int i = 0; i <= 7; ++i) meshes.push_back({fmt::format("panda_link{}", i), fmt::format("link{}.obj", i)});
  meshes.push_back({"panda_hand", "hand.obj"});
  meshes.push_back({"panda_leftfinger", "finger.obj"});
  LinkMesh right{"panda_rightfinger", "finger.obj"};
  right.placement = Eigen::AngleAxisd(M_PI, Vector3d::UnitZ());
  meshes.push_back(right);
  return meshes;
}

Mesh transformed(const Mesh& mesh, const Eigen::Isometry3d& pose) {
  Mesh result = mesh;
  for (Vector3d& v : result.vertices) v = pose * v;
  return result;
}

// The meshes of the links next to `link` in its frame: the chain's neighbours across their joint
// at 24 angles over its limits (the other joints mid-range), the hand and link 7 as fixed to each
// other. The fingers, which slide, are nobody's neighbour.
std::vector<Neighbour> neighbours_of(const RobotModel& model, const std::string& link) {
  std::map<std::string, LinkMesh> by_link;
  for (const LinkMesh& entry : link_meshes()) by_link[entry.link] = entry;
  const auto mesh_of = [&](const std::string& name) {
    const LinkMesh& entry = by_link.at(name);
    return read_obj(kReference / "meshes" / "collision" / entry.file, entry.placement);
  };
  Eigen::VectorXd mid(model.dof());
  for (std::size_t j = 0; j < model.dof(); ++j) mid[j] = (model.limits()[j].lower + model.limits()[j].upper) / 2.0;
  const std::size_t self = *model.link_index(link);
  const auto across = [&](const std::string& other, std::optional<std::size_t> joint) {
    const Mesh mesh = mesh_of(other);
    const std::size_t index = *model.link_index(other);
    Neighbour placements;
    for (int k = 0; k < (joint ? 24 : 1); ++k) {
      Eigen::VectorXd q = mid;
      if (joint) {
        const JointLimits& limits = model.limits()[*joint];
        q[*joint] = limits.lower + (limits.upper - limits.lower) * k / 23.0;
      }
      const auto poses = model.link_poses(q);
      placements.push_back(transformed(mesh, poses[self].inverse() * poses[index]));
    }
    return placements;
  };
  std::vector<Neighbour> neighbours;
  for (std::size_t i = 0; i <= 7; ++i) {
    if (link != fmt::format("panda_link{}", i)) continue;
    if (i > 0) neighbours.push_back(across(fmt::format("panda_link{}", i - 1), i - 1));
    if (i < 7) neighbours.push_back(across(fmt::format("panda_link{}", i + 1), i));
    if (i == 7) neighbours.push_back(across("panda_hand", std::nullopt));
  }
  if (link == "panda_hand") neighbours.push_back(across("panda_link7", std::nullopt));
  return neighbours;
}

// VAMP's spheres per link, from its spherized URDF.
std::map<std::string, std::vector<CollisionShape>> vamp_spheres() {
  std::map<std::string, std::vector<CollisionShape>> spheres;
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile((kReference / "panda_spherized.urdf").string());
  if (!model) throw std::runtime_error("cannot parse panda_spherized.urdf");
  for (const auto& [name, link] : model->links_) {
    for (const auto& collision : link->collision_array) {
      if (!collision->geometry || collision->geometry->type != urdf::Geometry::SPHERE) continue;
      CollisionShape shape;
      shape.kind = CollisionShape::Kind::kSphere;
      shape.size.x() = std::static_pointer_cast<urdf::Sphere>(collision->geometry)->radius;
      const urdf::Vector3& t = collision->origin.position;
      shape.origin.translation() = Vector3d(t.x, t.y, t.z);
      spheres[name].push_back(shape);
    }
  }
  return spheres;
}

// The fit that gave planner/urdf/panda.urdf the hand's and the fingers' boxes: the link's frame is
// cut into regions, each mesh point (surface_points) goes to the first region that holds it, and
// each region's box is the smallest on the link's axes around its points (sizes rounded up to
// 0.1 mm, plus 0.4 mm so that rounding the centre keeps every point inside).
struct BoxSpec {
  Vector3d lo{Vector3d::Constant(-1.0)};  // the link-frame region of the mesh points it takes
  Vector3d hi{Vector3d::Constant(1.0)};
};

// The smallest box on the link's axes around the points, reaching the region's faces where the
// mesh goes on beyond them (so that neighbouring boxes meet).
CollisionShape fit_box(const BoxSpec& spec, const std::vector<Vector3d>& points, const Vector3d& mesh_lo,
                       const Vector3d& mesh_hi) {
  Vector3d lo = Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vector3d& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (int axis = 0; axis < 3; ++axis) {
    if (spec.lo[axis] > mesh_lo[axis]) lo[axis] = spec.lo[axis];
    if (spec.hi[axis] < mesh_hi[axis]) hi[axis] = spec.hi[axis];
  }
  CollisionShape shape;
  shape.kind = CollisionShape::Kind::kBox;
  const auto round = [](double x) { return std::round(x * 1e4) / 1e4; };
  const Vector3d centre = (lo + hi) / 2.0;
  shape.size = ((hi - lo) * 1e4).array().ceil() / 1e4 + 0.0004;
  shape.origin = Eigen::Isometry3d::Identity();
  shape.origin.translation() = Vector3d(round(centre.x()), round(centre.y()), round(centre.z()));
  return shape;
}

std::vector<CollisionShape> fit_boxes(const std::vector<BoxSpec>& specs, const Mesh& mesh) {
  const std::vector<Vector3d> points = surface_points(mesh);
  Vector3d mesh_lo = Vector3d::Constant(std::numeric_limits<double>::infinity()), mesh_hi = -mesh_lo;
  for (const Vector3d& p : points) mesh_lo = mesh_lo.cwiseMin(p), mesh_hi = mesh_hi.cwiseMax(p);
  std::vector<std::vector<Vector3d>> given(specs.size());
  for (const Vector3d& v : points) {
    const auto taker = std::find_if(specs.begin(), specs.end(), [&](const BoxSpec& spec) {
      return (v.array() >= spec.lo.array()).all() && (v.array() <= spec.hi.array()).all();
    });
    if (taker == specs.end()) throw std::runtime_error("a mesh point in no box's region");
    given[taker - specs.begin()].push_back(v);
  }
  std::vector<CollisionShape> shapes;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (given[i].empty()) throw std::runtime_error("a box's region holds no mesh point");
    shapes.push_back(fit_box(specs[i], given[i], mesh_lo, mesh_hi));
  }
  return shapes;
}

std::string urdf_of(const std::string& name, const CollisionShape& box) {
  const Vector3d t = box.origin.translation();
  return fmt::format(
      "    <collision name=\"{}\">\n      <origin xyz=\"{:.4f} {:.4f} {:.4f}\" rpy=\"0 0 0\"/>\n"
      "      <geometry><box size=\"{:.4f} {:.4f} {:.4f}\"/></geometry>\n    </collision>\n",
      name, t.x(), t.y(), t.z(), box.size.x(), box.size.y(), box.size.z());
}

// The regions of the fitted links' boxes, in their frames.
const std::map<std::string, std::vector<std::pair<std::string, BoxSpec>>> kBoxes = [] {
  const auto box = [](double z_lo, double z_hi, double y_lo = -1, double y_hi = 1) {
    return BoxSpec{Vector3d(-1, y_lo, z_lo), Vector3d(1, y_hi, z_hi)};
  };
  std::map<std::string, std::vector<std::pair<std::string, BoxSpec>>> boxes;
  // The hand: the mount below z -0.01 apart from the body, and each split into its middle and its
  // ends beyond |y| 0.08 (the mount has no left end).
  boxes["panda_hand"] = {{"mount_box", box(-1, -0.01, -0.08, 0.08)},
                         {"mount_right_box", box(-1, -0.01, -1, -0.08)},
                         {"body_box", box(-0.01, 1, -0.08, 0.08)},
                         {"left_end_box", box(-0.01, 1, 0.08, 1)},
                         {"right_end_box", box(-0.01, 1, -1, -0.08)}};
  // A finger: its base, and its tip (which narrows towards the object) in two steps.
  for (const char* finger : {"panda_leftfinger", "panda_rightfinger"})
    boxes[finger] = {{"base_box", box(-1, 0.03)}, {"middle_box", box(0.03, 0.04)}, {"tip_box", box(0.04, 1)}};
  return boxes;
}();

// {mesh outside, stand-out} (m) per link. The hand and the fingers are fitted to their meshes:
// they contain them and stand out by at most the bound. The arm's capsules are not fitted yet (two
// capsules cannot hold the triangles that blend a link's column into its joint housing without
// standing out far): their values are what they measure, ceilings that keep them from growing.
const std::map<std::string, std::pair<double, double>> kBounds{{"panda_link0", {0.083, 0.031}},
                                                               {"panda_link1", {0.036, 0.045}},
                                                               {"panda_link2", {0.036, 0.045}},
                                                               {"panda_link3", {0.032, 0.040}},
                                                               {"panda_link4", {0.032, 0.032}},
                                                               {"panda_link5", {0.050, 0.019}},
                                                               {"panda_link6", {0.0146, 0.036}},
                                                               {"panda_link7", {0.0072, 0.062}},
                                                               {"panda_hand", {kContainTolerance, 0.020}},
                                                               {"panda_leftfinger", {kContainTolerance, 0.006}},
                                                               {"panda_rightfinger", {kContainTolerance, 0.006}}};

// Prints the fitted boxes as URDF (what planner/urdf/panda.urdf holds) and checks them as the
// URDF's shapes are checked below.
TEST(CollisionGeometry, FitsBoxesToTheHandAndFingers) {
  SKIP_WITHOUT_MESHES();
  const RobotModel model = RobotModel::panda();
  for (const LinkMesh& entry : link_meshes()) {
    const auto found = kBoxes.find(entry.link);
    if (found == kBoxes.end()) continue;
    SCOPED_TRACE(entry.link);
    const Mesh mesh = read_obj(kReference / "meshes" / "collision" / entry.file, entry.placement);
    std::vector<BoxSpec> specs;
    for (const auto& [name, spec] : found->second) specs.push_back(spec);
    const std::vector<CollisionShape> boxes = fit_boxes(specs, mesh);
    const Fit fit = measure(boxes, mesh, neighbours_of(model, entry.link));
    std::cout << fmt::format("{}: outside {:.2f} mm, stand-out {:.1f} mm ({:.1f} mm beyond the robot)\n", entry.link,
                             1e3 * fit.outside, 1e3 * fit.stand_out, 1e3 * fit.beyond_robot);
    for (std::size_t i = 0; i < boxes.size(); ++i)
      std::cout << urdf_of(entry.link + "_" + found->second[i].first, boxes[i]);
    EXPECT_LE(fit.outside, kContainTolerance);
    EXPECT_LE(fit.stand_out, kBounds.at(entry.link).second);
  }
}

TEST(CollisionGeometry, ShapesContainTheMeshesAndStandOutLittle) {
  SKIP_WITHOUT_MESHES();
  const RobotModel model = RobotModel::panda();
  const auto spheres = vamp_spheres();
  std::cout << fmt::format("{:<18} {:>8} {:>11} {:>13} {:>13} {:>18}\n", "link", "vertices", "outside mm",
                           "stand-out mm", "beyond robot", "VAMP out/stand mm");
  for (const LinkMesh& entry : link_meshes()) {
    SCOPED_TRACE(entry.link);
    const Mesh mesh = read_obj(kReference / "meshes" / "collision" / entry.file, entry.placement);
    const auto index = model.link_index(entry.link);
    ASSERT_TRUE(index.has_value());
    const Fit fit = measure(model.links()[*index].shapes, mesh, neighbours_of(model, entry.link));
    std::string vamp = "-";
    if (const auto found = spheres.find(entry.link); found != spheres.end()) {
      const Fit v = measure(found->second, mesh);
      vamp = fmt::format("{:.1f} / {:.1f}", 1e3 * v.outside, 1e3 * v.stand_out);
    }
    std::cout << fmt::format("{:<18} {:>8} {:>11.2f} {:>13.1f} {:>13.1f} {:>18}\n", entry.link, mesh.vertices.size(),
                             1e3 * fit.outside, 1e3 * fit.stand_out, 1e3 * fit.beyond_robot, vamp);
    EXPECT_LE(fit.outside, kBounds.at(entry.link).first)
        << "a point of the mesh lies outside " << entry.link << "'s shapes";
    EXPECT_LE(fit.stand_out, kBounds.at(entry.link).second) << entry.link << "'s shapes stand out too far";
  }
}

}  // namespace
}  // namespace showme::planner
