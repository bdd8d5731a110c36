#include "detail/collision_shapes.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <utility>

#include "showme/core/error.hpp"

namespace showme::planner::detail {

double capsule_box_distance(const Eigen::Isometry3d& capsule, double radius, double length,
                            const Eigen::Isometry3d& box, const Eigen::Vector3d& size) {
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
  while ((b - a) * length > 1e-5) {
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

double capsule_capsule_distance(const Eigen::Isometry3d& a, double radius_a, double length_a,
                                const Eigen::Isometry3d& b, double radius_b, double length_b) {
  // Closest points of segments p1 + s d1 and p2 + t d2, s and t in [0, 1] (Ericson, Real-Time
  // Collision Detection, 5.1.9).
  const Eigen::Vector3d d1 = a.linear().col(2) * length_a;
  const Eigen::Vector3d d2 = b.linear().col(2) * length_b;
  const Eigen::Vector3d p1 = a.translation() - 0.5 * d1;
  const Eigen::Vector3d p2 = b.translation() - 0.5 * d2;
  const Eigen::Vector3d r = p1 - p2;
  const double aa = d1.squaredNorm();
  const double ee = d2.squaredNorm();
  const double f = d2.dot(r);
  constexpr double kEpsilon = 1e-18;
  double s = 0.0;
  double t = 0.0;
  if (aa <= kEpsilon && ee <= kEpsilon) {
    // Both degenerate: two spheres.
  } else if (aa <= kEpsilon) {
    t = std::clamp(f / ee, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (ee <= kEpsilon) {
      s = std::clamp(-c / aa, 0.0, 1.0);
    } else {
      const double bb = d1.dot(d2);
      const double denominator = aa * ee - bb * bb;
      s = denominator > 0.0 ? std::clamp((bb * f - c * ee) / denominator, 0.0, 1.0) : 0.0;
      t = (bb * s + f) / ee;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / aa, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((bb - c) / aa, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm() - radius_a - radius_b;
}

bool capsule_box_apart(const Eigen::Isometry3d& capsule, double radius, double length, const Eigen::Isometry3d& box,
                       const Eigen::Vector3d& size) {
  // Separating axis test of two oriented boxes (Gottschalk, Lin and Manocha's OBBTree): the
  // capsule's in box b's frame, the 15 axes of the faces and the edges' cross products.
  const Eigen::Vector3d a_half(radius, radius, 0.5 * length + radius);
  const Eigen::Vector3d b_half = 0.5 * size;
  const Eigen::Matrix3d r = box.linear().transpose() * capsule.linear();  // a's axes in b's frame
  const Eigen::Vector3d t = box.linear().transpose() * (capsule.translation() - box.translation());
  // A little slack against rounding: "apart" only with a clear gap.
  constexpr double kSlack = 1e-9;
  const Eigen::Matrix3d abs_r = r.cwiseAbs().array() + 1e-12;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(t[i]) > b_half[i] + abs_r.row(i).dot(a_half) + kSlack) return true;
  }
  for (int j = 0; j < 3; ++j) {
    if (std::abs(r.col(j).dot(t)) > a_half[j] + abs_r.col(j).dot(b_half) + kSlack) return true;
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3;
    const int i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3;
      const int j2 = (j + 2) % 3;
      const double distance = std::abs(t[i2] * r(i1, j) - t[i1] * r(i2, j));
      const double extent =
          b_half[i1] * abs_r(i2, j) + b_half[i2] * abs_r(i1, j) + a_half[j1] * abs_r(i, j2) + a_half[j2] * abs_r(i, j1);
      if (distance > extent + kSlack) return true;
    }
  }
  return false;
}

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
    case Kind::kConvex:
      return size.norm();  // the corner of its box: the frame is at the box's centre
  }
  return 0.0;
}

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
    case Kind::kConvex:
      break;  // robot_shape() builds it from the hull
  }
  return nullptr;
}

namespace {

struct Circle {
  Eigen::Vector2d centre{Eigen::Vector2d::Zero()};
  double radius{-1.0};
  [[nodiscard]] bool holds(const Eigen::Vector2d& p) const {
    return (p - centre).norm() <= radius * (1 + 1e-12) + 1e-12;
  }
};

Circle circle_through(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return {0.5 * (a + b), 0.5 * (a - b).norm()};
}

// The circle through three points; for (nearly) collinear ones, the widest pair's.
Circle circle_through(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d ab = b - a;
  const Eigen::Vector2d ac = c - a;
  const double d = 2.0 * (ab.x() * ac.y() - ab.y() * ac.x());
  if (std::abs(d) < 1e-18) {
    Circle best = circle_through(a, b);
    for (const Circle& other : {circle_through(a, c), circle_through(b, c)})
      if (other.radius > best.radius) best = other;
    return best;
  }
  const Eigen::Vector2d centre(ac.y() * ab.squaredNorm() - ab.y() * ac.squaredNorm(),
                               ab.x() * ac.squaredNorm() - ac.x() * ab.squaredNorm());
  const Eigen::Vector2d offset = centre / d;
  return {a + offset, offset.norm()};
}

// The smallest circle around the points (Welzl's randomized incremental form, shuffled with a fixed
// seed so that a model loads the same way every time).
Circle smallest_circle(std::vector<Eigen::Vector2d> points) {
  std::mt19937 random(1);
  std::shuffle(points.begin(), points.end(), random);
  Circle circle{points.front(), 0.0};
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (circle.holds(points[i])) continue;
    circle = {points[i], 0.0};
    for (std::size_t j = 0; j < i; ++j) {
      if (circle.holds(points[j])) continue;
      circle = circle_through(points[i], points[j]);
      for (std::size_t k = 0; k < j; ++k) {
        if (!circle.holds(points[k])) circle = circle_through(points[i], points[j], points[k]);
      }
    }
  }
  return circle;
}

// The capsules around the points with their axis along `axis` through the centre of the smallest
// circle around the points' projections, radii from that circle's up to 1.6 times it: the one of
// least volume.
Capsule capsule_along(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d z = axis.normalized();
  const Eigen::Vector3d x = z.unitOrthogonal();
  const Eigen::Vector3d y = z.cross(x);
  std::vector<Eigen::Vector2d> flat;
  flat.reserve(points.size());
  for (const auto& p : points) flat.emplace_back(p.dot(x), p.dot(y));
  const Circle circle = smallest_circle(flat);
  const auto volume = [](double r, double length) { return r * r * (length + 4.0 / 3.0 * r); };
  Capsule best;
  double best_volume = std::numeric_limits<double>::infinity();
  for (double scale = 1.0; scale <= 1.6 + 1e-9; scale += 0.02) {
    const double radius = circle.radius * scale + 1e-6;  // rounding: the points stay inside
    // Every point within `radius` of the segment [lo, hi] on the axis.
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double t = points[i].dot(z);
      const double slack = std::sqrt(std::max(0.0, radius * radius - (flat[i] - circle.centre).squaredNorm()));
      lo = std::min(lo, t + slack);
      hi = std::max(hi, t - slack);
    }
    if (lo > hi) lo = hi = 0.5 * (lo + hi);
    if (volume(radius, hi - lo) >= best_volume) continue;
    best_volume = volume(radius, hi - lo);
    best.radius = radius;
    best.length = hi - lo;
    Eigen::Matrix3d rotation;
    rotation << x, y, z;
    best.origin.linear() = rotation;
    best.origin.translation() = circle.centre.x() * x + circle.centre.y() * y + 0.5 * (lo + hi) * z;
  }
  return best;
}

}  // namespace

Capsule bounding_capsule(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(covariance);
  std::vector<Eigen::Vector3d> axes{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  for (int i = 0; i < 3; ++i) axes.push_back(principal.eigenvectors().col(i));
  const auto volume = [](const Capsule& c) { return c.radius * c.radius * (c.length + 4.0 / 3.0 * c.radius); };
  Capsule best;
  double best_volume = std::numeric_limits<double>::infinity();
  for (const auto& axis : axes) {
    const Capsule candidate = capsule_along(points, axis);
    if (volume(candidate) < best_volume) best = candidate, best_volume = volume(candidate);
  }
  return best;
}

std::vector<Capsule> bounding_capsules(const TriangleMesh& hull) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& v : hull.vertices) mean += v;
  mean /= static_cast<double>(hull.vertices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& v : hull.vertices) covariance += (v - mean) * (v - mean).transpose();
  const Eigen::Vector3d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(2);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const auto& v : hull.vertices) lo = std::min(lo, v.dot(axis)), hi = std::max(hi, v.dot(axis));
  const int slabs = std::clamp(static_cast<int>(std::ceil((hi - lo) / kBoundSlab)), 1, 4);
  std::vector<std::vector<Eigen::Vector3d>> points(static_cast<std::size_t>(slabs));
  const auto slab_of = [&](double t) {
    return std::clamp(static_cast<int>((t - lo) / (hi - lo) * slabs), 0, slabs - 1);
  };
  for (const auto& v : hull.vertices) points[static_cast<std::size_t>(slab_of(v.dot(axis)))].push_back(v);
  // The hull's section at each cut belongs to both slabs: its edges' crossings of the cut plane,
  // whose hull it is, go to either side.
  for (int cut = 1; cut < slabs; ++cut) {
    const double t = lo + (hi - lo) * cut / slabs;
    for (const auto& triangle : hull.triangles) {
      for (int e = 0; e < 3; ++e) {
        const Eigen::Vector3d& a = hull.vertices[static_cast<std::size_t>(triangle[static_cast<std::size_t>(e)])];
        const Eigen::Vector3d& b =
            hull.vertices[static_cast<std::size_t>(triangle[static_cast<std::size_t>((e + 1) % 3)])];
        const double ta = a.dot(axis) - t;
        const double tb = b.dot(axis) - t;
        if ((ta < 0.0) == (tb < 0.0) || ta == tb) continue;
        const Eigen::Vector3d crossing = a + (b - a) * (ta / (ta - tb));
        points[static_cast<std::size_t>(cut - 1)].push_back(crossing);
        points[static_cast<std::size_t>(cut)].push_back(crossing);
      }
    }
  }
  std::vector<Capsule> capsules;
  if (slabs > 1) capsules.push_back(bounding_capsule(hull.vertices));
  for (const auto& slab : points)
    if (!slab.empty()) capsules.push_back(bounding_capsule(slab));
  return capsules;
}

namespace {

// What a hull gives every shape made of it, in the frame at its box's centre.
struct HullParts {
  Eigen::Vector3d centre{Eigen::Vector3d::Zero()};  // of the hull's box, in the hull's frame
  Eigen::Vector3d half{Eigen::Vector3d::Zero()};
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  std::vector<Capsule> bounds;
  std::shared_ptr<const ConvexPlanes> planes;
};

HullParts hull_parts(const TriangleMesh& hull) {
  HullParts parts;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& v : hull.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  parts.centre = 0.5 * (lo + hi);
  parts.half = 0.5 * (hi - lo);
  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>();
  for (const auto& v : hull.vertices) vertices->push_back(v - parts.centre);
  auto faces = std::make_shared<std::vector<int>>();
  for (const auto& t : hull.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  TriangleMesh centred{*vertices, hull.triangles};
  parts.bounds = bounding_capsules(centred);
  auto planes = std::make_shared<ConvexPlanes>();
  planes->vertices.resize(3, static_cast<Eigen::Index>(vertices->size()));
  for (std::size_t i = 0; i < vertices->size(); ++i)
    planes->vertices.col(static_cast<Eigen::Index>(i)) = (*vertices)[i];
  std::vector<Eigen::Vector3d> normals;
  for (const auto& t : hull.triangles) {
    const Eigen::Vector3d& a = (*vertices)[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n =
        ((*vertices)[static_cast<std::size_t>(t[1])] - a).cross((*vertices)[static_cast<std::size_t>(t[2])] - a);
    if (n.norm() < 1e-12) continue;
    const Eigen::Vector3d unit = n.normalized();
    // Coplanar triangles share one plane.
    if (std::none_of(normals.begin(), normals.end(), [&](const auto& m) { return m.dot(unit) > 1.0 - 1e-9; }))
      normals.push_back(unit);
  }
  planes->normals.resize(3, static_cast<Eigen::Index>(normals.size()));
  planes->offsets.resize(static_cast<Eigen::Index>(normals.size()));
  for (std::size_t f = 0; f < normals.size(); ++f) {
    const auto column = static_cast<Eigen::Index>(f);
    planes->normals.col(column) = normals[f];
    planes->offsets[column] = (normals[f].transpose() * planes->vertices).maxCoeff();
  }
  parts.planes = std::move(planes);
  parts.geometry = std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.triangles.size()), faces);
  return parts;
}

// Every world of a process shares the parts of a model's hulls: a planning request builds a world,
// and the capsule fit and FCL's check of the mesh's edges would cost more than the plan. The cache
// holds each hull, so a key is never reused for another mesh.
const HullParts& cached_parts(const std::shared_ptr<const TriangleMesh>& hull) {
  static std::mutex mutex;
  static std::map<const TriangleMesh*, std::pair<std::shared_ptr<const TriangleMesh>, std::unique_ptr<HullParts>>>
      cache;
  const std::lock_guard lock(mutex);
  auto& entry = cache[hull.get()];
  if (!entry.second) entry = {hull, std::make_unique<HullParts>(hull_parts(*hull))};
  return *entry.second;
}

}  // namespace

RobotShape robot_shape(const CollisionShape& shape) {
  RobotShape result;
  result.kind = shape.kind;
  result.origin = shape.origin;
  if (shape.kind != Kind::kConvex) {
    result.size = shape.size;
    result.geometry = make_geometry(shape.kind, shape.size);
    if (shape.kind == Kind::kCapsule)
      result.bounds.push_back(Capsule{Eigen::Isometry3d::Identity(), shape.size[0], shape.size[1]});
    result.extent = shape.origin.translation().norm() + bounding_radius(shape.kind, shape.size);
    return result;
  }
  if (!shape.hull || shape.hull->vertices.size() < 4)
    throw InvalidInputError("a convex collision shape without a hull");
  const HullParts& parts = cached_parts(shape.hull);
  result.origin = shape.origin * Eigen::Translation3d(parts.centre);
  result.size = parts.half;
  result.geometry = parts.geometry;
  result.bounds = parts.bounds;
  result.planes = parts.planes;
  for (Eigen::Index i = 0; i < parts.planes->vertices.cols(); ++i)
    result.extent = std::max(result.extent, (result.origin * Eigen::Vector3d(parts.planes->vertices.col(i))).norm());
  return result;
}

bool touching(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  const fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

double signed_distance(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  const double distance = fcl::distance(&a, &b, request, result);
  if (distance > 0.0) return distance;
  request.enable_signed_distance = true;
  fcl::DistanceResultd depth;
  return std::min(0.0, fcl::distance(&a, &b, request, depth));
}

double convex_box_gap(const ConvexPlanes& hull, const Eigen::Isometry3d& pose, const Eigen::Isometry3d& box,
                      const Eigen::Vector3d& size, double enough) {
  const Eigen::Vector3d half = 0.5 * size;
  const Eigen::Isometry3d to_box = box.inverse() * pose;
  const Eigen::Matrix3d r = to_box.linear();
  const Eigen::Vector3d t = to_box.translation();
  // The box in the hull's frame, against each face plane: its nearest point lies that far beyond.
  const Eigen::Vector3d centre = -(r.transpose() * t);
  double best = 0.0;
  for (Eigen::Index f = 0; f < hull.normals.cols(); ++f) {
    const Eigen::Vector3d n = hull.normals.col(f);
    const double spread = (r * n).cwiseAbs().dot(half);
    best = std::max(best, n.dot(centre) - spread - hull.offsets[f]);
    if (best > enough) return best;
  }
  // The hull in the box's frame: its box there against the box; a vertex inside settles it.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  bool inside = false;
  for (Eigen::Index i = 0; i < hull.vertices.cols(); ++i) {
    const Eigen::Vector3d v = r * hull.vertices.col(i) + t;
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
    inside = inside || (v.cwiseAbs().array() < half.array()).all();
  }
  if (inside) return -1.0;
  return std::max(best, (lo - half).cwiseMax(-half - hi).cwiseMax(0.0).norm());
}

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
    throw InvalidInputError(
        fmt::format("{} '{}': the pose is not finite or its quaternion is zero", what, object.name));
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

}  // namespace showme::planner::detail
