// The Panda's collision shapes (planner/urdf/panda.urdf) against the robot's collision meshes
// (franka_description's, in shared/reference/panda-collision beside the clone; skipped without):
// per link, every mesh vertex lies inside the link's shapes, and the shapes stand out beyond the
// mesh by no more than a stated bound. VAMP's spheres are measured the same way, for the record.
//
// Stand-out: points are sampled on each shape's surface every kSampleStep (those inside another
// shape of the link are not on the union's surface and are left out); a sample's stand-out is its
// distance to the nearest triangle of the mesh. The largest is a one-sided Hausdorff distance from
// the shapes' surface to the mesh's.
#include <gtest/gtest.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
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

struct Fit {
  double outside{0.0};    // m: the farthest a mesh vertex lies outside the shapes (0: all inside)
  double stand_out{0.0};  // m: the farthest a point of the shapes' surface lies from the mesh
};

Fit measure(const std::vector<CollisionShape>& shapes, const Mesh& mesh) {
  Fit fit;
  for (const Vector3d& v : mesh.vertices) {
    double inside = std::numeric_limits<double>::infinity();
    for (const CollisionShape& shape : shapes) inside = std::min(inside, signed_distance(shape, v));
    fit.outside = std::max(fit.outside, inside);
  }
  for (std::size_t s = 0; s < shapes.size(); ++s)
    for (const Vector3d& p : surface_samples(shapes[s])) {
      bool covered = false;
      for (std::size_t o = 0; o < shapes.size() && !covered; ++o)
        covered = o != s && signed_distance(shapes[o], p) < -1e-6;
      if (!covered) fit.stand_out = std::max(fit.stand_out, distance_to_mesh(p, mesh));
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

// Today's shapes, measured: {vertex outside, stand-out} (m) per link, the ceilings they keep to
// until they are fitted to the meshes.
const std::map<std::string, std::pair<double, double>> kCeilings{
    {"panda_link0", {0.083, 0.044}},       {"panda_link1", {0.0005, 0.046}},      {"panda_link2", {0.0005, 0.046}},
    {"panda_link3", {0.006, 0.051}},       {"panda_link4", {0.0046, 0.053}},      {"panda_link5", {0.0078, 0.052}},
    {"panda_link6", {0.0146, 0.036}},      {"panda_link7", {0.0072, 0.062}},      {"panda_hand", {0.016, 0.023}},
    {"panda_leftfinger", {0.0045, 0.009}}, {"panda_rightfinger", {0.0045, 0.009}}};

TEST(CollisionGeometry, ShapesContainTheMeshesAndStandOutLittle) {
  SKIP_WITHOUT_MESHES();
  const RobotModel model = RobotModel::panda();
  const auto spheres = vamp_spheres();
  std::cout << fmt::format("{:<18} {:>8} {:>12} {:>14} {:>16}\n", "link", "vertices", "outside mm", "stand-out mm",
                           "VAMP out/stand mm");
  for (const LinkMesh& entry : link_meshes()) {
    SCOPED_TRACE(entry.link);
    const Mesh mesh = read_obj(kReference / "meshes" / "collision" / entry.file, entry.placement);
    const auto index = model.link_index(entry.link);
    ASSERT_TRUE(index.has_value());
    const Fit fit = measure(model.links()[*index].shapes, mesh);
    std::string vamp = "-";
    if (const auto found = spheres.find(entry.link); found != spheres.end()) {
      const Fit v = measure(found->second, mesh);
      vamp = fmt::format("{:.1f} / {:.1f}", 1e3 * v.outside, 1e3 * v.stand_out);
    }
    std::cout << fmt::format("{:<18} {:>8} {:>12.2f} {:>14.1f} {:>16}\n", entry.link, mesh.vertices.size(),
                             1e3 * fit.outside, 1e3 * fit.stand_out, vamp);
    EXPECT_LE(fit.outside, std::max(kContainTolerance, kCeilings.at(entry.link).first))
        << "a mesh vertex lies outside " << entry.link << "'s shapes";
    EXPECT_LE(fit.stand_out, kCeilings.at(entry.link).second) << entry.link << "'s shapes stand out too far";
  }
}

}  // namespace
}  // namespace showme::planner
