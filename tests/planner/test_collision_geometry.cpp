// The Panda's collision shapes (planner/urdf/panda.urdf: the convex hulls of franka_description's
// collision meshes) against those meshes (in shared/reference/panda-collision beside the clone;
// skipped without): per link, every point of the mesh lies inside the link's shapes, and the shapes
// stand out beyond the mesh by no more than a stated bound. VAMP's spheres are measured the same
// way, for the record. Link 6's mesh is not convex: the URDF gives it as convex pieces, which a
// test here cuts from the mesh and checks against the URDF's.
//
// Stand-out: points are sampled on each shape's surface every kSampleStep (those inside or on
// another shape of the link are not on the union's surface, and those inside the mesh do not stand
// out: both are left out); a sample's stand-out is its distance to the nearest triangle of the
// mesh. The largest is the one-sided Hausdorff distance from the shapes' surface to the mesh.
// "Beyond the robot" leaves out the samples inside a neighbouring link's mesh at every angle of
// the joint between them too.
#include <gtest/gtest.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "showme/planner/robot_model.hpp"
#include "showme/planner/triangle_mesh.hpp"

namespace showme::planner {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

const fs::path kReference = fs::path(SHOWME_REFERENCE_DIR) / "panda-collision";
const fs::path kMeshes = kReference / "meshes" / "collision";

#define SKIP_WITHOUT_MESHES() \
  if (!fs::is_directory(kMeshes)) GTEST_SKIP() << "no Panda collision meshes in " << kReference

constexpr double kContainTolerance = 0.0005;  // m: a point of the mesh may lie this far outside the shapes
constexpr double kSampleStep = 0.002;         // m between surface samples
constexpr double kOnShape = 1e-6;             // m: a sample this close to another shape is on it

TriangleMesh transformed(TriangleMesh mesh, const Eigen::Isometry3d& pose) {
  for (Vector3d& v : mesh.vertices) v = pose * v;
  return mesh;
}

// The mesh's vertices and points on its triangles about kSampleStep apart.
std::vector<Vector3d> surface_points(const TriangleMesh& mesh) {
  std::vector<Vector3d> points = mesh.vertices;
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.vertices[t[0]];
    const Vector3d& b = mesh.vertices[t[1]];
    const Vector3d& c = mesh.vertices[t[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / kSampleStep)));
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

double distance_to_mesh(const Vector3d& p, const TriangleMesh& mesh) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.vertices[t[0]];
    const Vector3d& b = mesh.vertices[t[1]];
    const Vector3d& c = mesh.vertices[t[2]];
    best = std::min(best, (closest_on_triangle(p, a, b, c) - p).squaredNorm());
  }
  return std::sqrt(best);
}

// Signed distance from p (link frame) to the shape: negative inside. A hull's deepest face plane
// (hull_plane_distance) is exact inside but outside only a lower bound, positive exactly when p is
// outside: that sign is all the coverage of a sample needs, but containment also asks how far out,
// so outside a hull the distance is that to its nearest triangle.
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
    case CollisionShape::Kind::kConvex: {
      const double plane = hull_plane_distance(*shape.hull, p);
      return plane <= 0.0 ? plane : distance_to_mesh(p, *shape.hull);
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
    case CollisionShape::Kind::kConvex:
      local = surface_points(*shape.hull);
      break;
  }
  for (Vector3d& p : local) p = shape.origin * p;
  return local;
}

// Whether p lies inside the closed mesh: its winding number (the triangles' solid angles seen from
// p, van Oosterom and Strackee) is about 1 inside and 0 outside, whichever way the faces turn.
bool inside_mesh(const Vector3d& p, const TriangleMesh& mesh) {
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
using Neighbour = std::vector<TriangleMesh>;

struct Fit {
  double outside{0.0};               // m: the farthest a point of the mesh lies outside the shapes (0: all inside)
  double stand_out{0.0};             // m: the farthest a point of the shapes' surface lies from the link's mesh
  double beyond_robot{0.0};          // m: the same over the points outside the neighbours' meshes too
  Vector3d worst{Vector3d::Zero()};  // where stand_out is reached (link frame)
};

Fit measure(const std::vector<CollisionShape>& shapes, const TriangleMesh& mesh,
            const std::vector<Neighbour>& neighbours = {}) {
  Fit fit;
  for (const Vector3d& v : surface_points(mesh)) {
    double inside = std::numeric_limits<double>::infinity();
    for (const CollisionShape& shape : shapes) inside = std::min(inside, signed_distance(shape, v));
    fit.outside = std::max(fit.outside, inside);
  }
  for (std::size_t s = 0; s < shapes.size(); ++s)
    for (const Vector3d& p : surface_samples(shapes[s])) {
      // On or inside another shape: a convex piece's cut face lies on its neighbour's.
      bool covered = false;
      for (std::size_t o = 0; o < shapes.size() && !covered; ++o)
        covered = o != s && signed_distance(shapes[o], p) < kOnShape;
      if (covered) continue;
      // Only a sample farther out than those so far can change the figures: the costlier tests
      // (inside the mesh, inside a neighbour) are for those.
      const double distance = distance_to_mesh(p, mesh);
      if (distance <= fit.beyond_robot || inside_mesh(p, mesh)) continue;
      if (distance > fit.stand_out) fit.stand_out = distance, fit.worst = p;
      const bool in_neighbour = std::any_of(neighbours.begin(), neighbours.end(), [&](const Neighbour& n) {
        return std::all_of(n.begin(), n.end(), [&](const TriangleMesh& m) { return inside_mesh(p, m); });
      });
      if (!in_neighbour) fit.beyond_robot = distance;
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

TriangleMesh reference_mesh(const LinkMesh& entry) {
  return transformed(read_obj(kMeshes / entry.file), entry.placement);
}

// The meshes of the links next to `link` in its frame: the chain's neighbours across their joint
// at 24 angles over its limits (the other joints mid-range), the hand and link 7 as fixed to each
// other. The fingers, which slide, are nobody's neighbour.
std::vector<Neighbour> neighbours_of(const RobotModel& model, const std::string& link) {
  std::map<std::string, LinkMesh> by_link;
  for (const LinkMesh& entry : link_meshes()) by_link[entry.link] = entry;
  Eigen::VectorXd mid(model.dof());
  for (std::size_t j = 0; j < model.dof(); ++j) mid[j] = (model.limits()[j].lower + model.limits()[j].upper) / 2.0;
  const std::size_t self = *model.link_index(link);
  const auto across = [&](const std::string& other, std::optional<std::size_t> joint) {
    const TriangleMesh mesh = reference_mesh(by_link.at(other));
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

CollisionShape convex_shape(const std::vector<Vector3d>& points) {
  CollisionShape shape;
  shape.kind = CollisionShape::Kind::kConvex;
  shape.hull = std::make_shared<const TriangleMesh>(convex_hull(points));
  return shape;
}

// Link 6's convex pieces. Its mesh is several shells: the wrist drum about joint 6's axis (z) and
// the housing of joint 7 beside it; one hull over both fills the concave corner between them. The
// pieces are cut with planes: piece k takes what lies on the kept side of cut k and on the other
// side of every cut before it, the last piece what is left, so that they part the link's frame.
struct HalfSpace {
  Vector3d normal;  // keeps the points p with normal . p <= offset
  double offset{0.0};
  [[nodiscard]] double excess(const Vector3d& p) const { return normal.dot(p) - offset; }
  [[nodiscard]] HalfSpace opposite() const { return {-normal, -offset}; }
};

struct Cut {
  std::string part;
  HalfSpace keep;
};

// One cut, through the corner under the drum where it meets the housing, its plane turned 20 degrees
// from x towards -z so that the drum's top, which leans over the housing, stays with the drum.
const std::vector<Cut> kLink6Cuts{
    {"drum", {Vector3d(std::cos(20.0 * M_PI / 180.0), 0.0, -std::sin(20.0 * M_PI / 180.0)), 0.038}}};
const std::string kLink6Rest = "housing";

// The part of a convex polygon in the half-space (Sutherland-Hodgman): its corners there and the
// points where its edges cross the plane.
std::vector<Vector3d> clip(const std::vector<Vector3d>& polygon, const HalfSpace& half) {
  std::vector<Vector3d> kept;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vector3d& a = polygon[i];
    const Vector3d& b = polygon[(i + 1) % polygon.size()];
    const double da = half.excess(a), db = half.excess(b);
    if (da <= 0.0) kept.push_back(a);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) kept.push_back(a + (b - a) * (da / (da - db)));
  }
  return kept;
}

struct Piece {
  std::string part;
  std::vector<HalfSpace> region;
  std::vector<Vector3d> points;  // of the mesh's triangles in the region
};

// Every triangle clipped to each piece's region: one that crosses a cut gives the points where its
// edges cross the plane to both sides, so that the pieces' hulls hold all of it between them.
std::vector<Piece> split(const TriangleMesh& mesh, const std::vector<Cut>& cuts, const std::string& rest) {
  std::vector<Piece> pieces;
  std::vector<HalfSpace> beyond;  // the far sides of the cuts so far
  for (const Cut& cut : cuts) {
    Piece piece{cut.part, beyond, {}};
    piece.region.push_back(cut.keep);
    pieces.push_back(piece);
    beyond.push_back(cut.keep.opposite());
  }
  pieces.push_back({rest, beyond, {}});
  for (const auto& t : mesh.triangles)
    for (Piece& piece : pieces) {
      std::vector<Vector3d> polygon{mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]};
      for (const HalfSpace& half : piece.region)
        if (!polygon.empty()) polygon = clip(polygon, half);
      piece.points.insert(piece.points.end(), polygon.begin(), polygon.end());
    }
  return pieces;
}

std::string describe(const HalfSpace& half) {
  std::string terms;
  for (int axis = 0; axis < 3; ++axis)
    if (half.normal[axis] != 0.0)
      terms += fmt::format("{}{:+g} {}", terms.empty() ? "" : " ", half.normal[axis], "xyz"[axis]);
  return fmt::format("{} <= {:g} m", terms, half.offset);
}

std::string describe(const std::vector<HalfSpace>& region) {
  std::string text;
  for (const HalfSpace& half : region) text += (text.empty() ? "" : ", ") + describe(half);
  return text;
}

// A piece's hull as an OBJ file: `v` and `f` lines under a header saying where it comes from.
void write_piece(const fs::path& path, const Piece& piece, const TriangleMesh& hull) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << fmt::format(
      "# panda_link6's collision piece \"{}\" (planner/urdf/panda.urdf): the convex hull of the part\n"
      "# of franka_description's meshes/collision/link6.obj (Apache License 2.0, LICENSE.txt) where\n"
      "#   {} (link 6's frame),\n"
      "# the triangles that cross a plane cut at it. Written by tests/planner/test_collision_geometry.cpp\n"
      "# (CollisionGeometry.SplitsLinkSixIntoConvexPieces, with SHOWME_WRITE_LINK6_PIECES=<folder>).\n",
      piece.part, describe(piece.region));
  for (const Vector3d& v : hull.vertices) out << fmt::format("v {:.7f} {:.7f} {:.7f}\n", v.x(), v.y(), v.z());
  for (const auto& t : hull.triangles) out << fmt::format("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
}

// Whether every vertex of a lies inside b (convex), within kOnShape of its face planes.
bool within(const TriangleMesh& a, const TriangleMesh& b) {
  return std::all_of(a.vertices.begin(), a.vertices.end(),
                     [&](const Vector3d& v) { return hull_plane_distance(b, v) <= kOnShape; });
}

// Cuts link 6's mesh into its convex pieces, prints how well they fit and checks that the URDF's
// panda_link6 is those pieces (meshes/link6_<part>.obj). SHOWME_WRITE_LINK6_PIECES=<folder> writes
// them there.
TEST(CollisionGeometry, SplitsLinkSixIntoConvexPieces) {
  SKIP_WITHOUT_MESHES();
  const RobotModel model = RobotModel::panda();
  const TriangleMesh mesh = read_obj(kMeshes / "link6.obj");
  const std::vector<Piece> pieces = split(mesh, kLink6Cuts, kLink6Rest);
  std::vector<CollisionShape> shapes;
  for (const Piece& piece : pieces) {
    shapes.push_back(convex_shape(piece.points));
    std::cout << fmt::format("panda_link6_{}: {}; {} points, a hull of {} vertices\n", piece.part,
                             describe(piece.region), piece.points.size(), shapes.back().hull->vertices.size());
  }
  const Fit whole = measure({convex_shape(mesh.vertices)}, mesh);
  const Fit fit = measure(shapes, mesh, neighbours_of(model, "panda_link6"));
  std::cout << fmt::format(
      "panda_link6 as {} pieces: outside {:.2f} mm, stand-out {:.1f} mm ({:.1f} mm beyond the robot) at ({:.3f}, "
      "{:.3f}, {:.3f}); as one hull: stand-out {:.1f} mm at ({:.3f}, {:.3f}, {:.3f})\n",
      pieces.size(), 1e3 * fit.outside, 1e3 * fit.stand_out, 1e3 * fit.beyond_robot, fit.worst.x(), fit.worst.y(),
      fit.worst.z(), 1e3 * whole.stand_out, whole.worst.x(), whole.worst.y(), whole.worst.z());
  EXPECT_LE(fit.outside, kContainTolerance);

  if (const char* folder = std::getenv("SHOWME_WRITE_LINK6_PIECES")) {
    for (std::size_t i = 0; i < pieces.size(); ++i)
      write_piece(fs::path(folder) / fmt::format("link6_{}.obj", pieces[i].part), pieces[i], *shapes[i].hull);
    std::cout << "wrote the pieces to " << folder << "\n";
  }
  const auto& urdf_shapes = model.links()[*model.link_index("panda_link6")].shapes;
  ASSERT_EQ(urdf_shapes.size(), pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    SCOPED_TRACE(pieces[i].part);
    ASSERT_EQ(urdf_shapes[i].kind, CollisionShape::Kind::kConvex);
    EXPECT_EQ(urdf_shapes[i].mesh.filename(), fmt::format("link6_{}.obj", pieces[i].part));
    EXPECT_TRUE(urdf_shapes[i].origin.isApprox(Eigen::Isometry3d::Identity()));
    EXPECT_TRUE(within(*shapes[i].hull, *urdf_shapes[i].hull)) << "the URDF's piece is smaller than the cut's hull";
    EXPECT_TRUE(within(*urdf_shapes[i].hull, *shapes[i].hull)) << "the URDF's piece is larger than the cut's hull";
  }
}

// The most each link's shapes may stand out beyond its mesh (m): what they measure, rounded up to
// the next half millimetre (docs/planner.md gives the figures).
const std::map<std::string, double> kStandOut{
    {"panda_link0", 0.0005}, {"panda_link1", 0.0005},      {"panda_link2", 0.0005},      {"panda_link3", 0.0005},
    {"panda_link4", 0.0005}, {"panda_link5", 0.0005},      {"panda_link6", 0.0085},      {"panda_link7", 0.0005},
    {"panda_hand", 0.0005},  {"panda_leftfinger", 0.0005}, {"panda_rightfinger", 0.0005}};

TEST(CollisionGeometry, ShapesContainTheMeshesAndStandOutLittle) {
  SKIP_WITHOUT_MESHES();
  const RobotModel model = RobotModel::panda();
  const auto spheres = vamp_spheres();
  std::cout << fmt::format("{:<18} {:>8} {:>6} {:>11} {:>13} {:>13} {:>18}\n", "link", "vertices", "shapes",
                           "outside mm", "stand-out mm", "beyond robot", "VAMP out/stand mm");
  for (const LinkMesh& entry : link_meshes()) {
    SCOPED_TRACE(entry.link);
    const TriangleMesh mesh = reference_mesh(entry);
    const auto index = model.link_index(entry.link);
    ASSERT_TRUE(index.has_value());
    const auto& shapes = model.links()[*index].shapes;
    const Fit fit = measure(shapes, mesh, neighbours_of(model, entry.link));
    std::string vamp = "-";
    if (const auto found = spheres.find(entry.link); found != spheres.end()) {
      const Fit v = measure(found->second, mesh);
      vamp = fmt::format("{:.1f} / {:.1f}", 1e3 * v.outside, 1e3 * v.stand_out);
    }
    std::cout << fmt::format("{:<18} {:>8} {:>6} {:>11.2f} {:>13.1f} {:>13.1f} {:>18}\n", entry.link,
                             mesh.vertices.size(), shapes.size(), 1e3 * fit.outside, 1e3 * fit.stand_out,
                             1e3 * fit.beyond_robot, vamp);
    EXPECT_LE(fit.outside, kContainTolerance) << "a point of the mesh lies outside " << entry.link << "'s shapes";
    EXPECT_LE(fit.stand_out, kStandOut.at(entry.link)) << entry.link << "'s shapes stand out too far";
  }
}

}  // namespace
}  // namespace showme::planner
