#include "showme/planner/triangle_mesh.hpp"

extern "C" {
#include <libqhull_r/libqhull_r.h>
}

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "showme/core/error.hpp"

namespace showme::planner {

TriangleMesh read_obj(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InvalidInputError(fmt::format("cannot read the mesh {}", path.string()));
  TriangleMesh mesh;
  std::vector<std::array<long, 3>> faces;  // checked once every vertex is read
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    if (tag == "v") {
      Eigen::Vector3d v;
      if (!(fields >> v.x() >> v.y() >> v.z()) || !v.allFinite())
        throw InvalidInputError(fmt::format("{}:{}: a vertex needs three finite coordinates", path.string(), number));
      mesh.vertices.push_back(v);
    } else if (tag == "f") {
      std::vector<long> face;
      std::string corner;
      while (fields >> corner) {
        long index = 0;
        try {
          index = std::stol(corner.substr(0, corner.find('/')));
        } catch (const std::exception&) {
          throw InvalidInputError(fmt::format("{}:{}: bad face index '{}'", path.string(), number, corner));
        }
        const long count = static_cast<long>(mesh.vertices.size());
        const long resolved = index > 0 ? index - 1 : count + index;
        if (index == 0 || resolved < 0 || resolved >= count)
          throw InvalidInputError(
              fmt::format("{}:{}: face index {} names no vertex read so far", path.string(), number, index));
        face.push_back(resolved);
      }
      if (face.size() < 3)
        throw InvalidInputError(fmt::format("{}:{}: a face needs at least three vertices", path.string(), number));
      for (std::size_t i = 2; i < face.size(); ++i) faces.push_back({face[0], face[i - 1], face[i]});
    }
  }
  if (faces.empty()) throw InvalidInputError(fmt::format("the mesh {} has no faces", path.string()));
  for (const auto& f : faces)
    mesh.triangles.push_back({static_cast<int>(f[0]), static_cast<int>(f[1]), static_cast<int>(f[2])});
  return mesh;
}

namespace {

// Qhull's state for one computation, freed however it ends.
class Qhull {
 public:
  Qhull() { qh_zero(&qh_, stderr); }
  ~Qhull() {
    qh_freeqhull(&qh_, !qh_ALL);
    int long_count = 0;
    int long_total = 0;
    qh_memfreeshort(&qh_, &long_count, &long_total);
  }
  Qhull(const Qhull&) = delete;
  Qhull& operator=(const Qhull&) = delete;
  qhT* get() { return &qh_; }

 private:
  qhT qh_{};
};

}  // namespace

TriangleMesh convex_hull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) throw InvalidInputError(fmt::format("a convex hull needs 4 points, not {}", points.size()));
  std::vector<coordT> coordinates;
  coordinates.reserve(3 * points.size());
  for (const auto& p : points) {
    if (!p.allFinite()) throw InvalidInputError("a convex hull of a non-finite point");
    coordinates.insert(coordinates.end(), {p.x(), p.y(), p.z()});
  }
  Qhull qhull;
  qhT* qh = qhull.get();
  // Qt: triangulated output. Qhull's messages go nowhere; its exit code says whether it failed.
  std::FILE* quiet = std::fopen("/dev/null", "w");
  char options[] = "qhull Qt";
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coordinates.data(), False, options, nullptr,
                                quiet != nullptr ? quiet : stderr);
  if (quiet != nullptr) std::fclose(quiet);
  if (code != 0)
    throw InvalidInputError(fmt::format("the {} points span no volume (Qhull error {})", points.size(), code));

  TriangleMesh hull;
  std::map<int, int> index_of;  // point id -> hull vertex
  const auto vertex_index = [&](vertexT* vertex) {
    const int id = qh_pointid(qh, vertex->point);
    const auto [it, inserted] = index_of.emplace(id, static_cast<int>(hull.vertices.size()));
    if (inserted) hull.vertices.push_back(points[static_cast<std::size_t>(id)]);
    return it->second;
  };
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  facetT* facet = nullptr;
  FORALLfacets {
    if (facet->upperdelaunay) continue;
    std::array<int, 3> triangle{};
    int k = 0;
    vertexT* vertex = nullptr;
    vertexT** vertexp = nullptr;
    FOREACHvertex_(facet->vertices) {
      if (k < 3) triangle[static_cast<std::size_t>(k)] = vertex_index(vertex);
      ++k;
    }
    if (k != 3) continue;
    hull.triangles.push_back(triangle);
  }
  for (const auto& v : hull.vertices) centre += v;
  centre /= static_cast<double>(hull.vertices.size());
  // Turn every triangle outward: the hull's centre lies behind each face.
  for (auto& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n =
        (hull.vertices[static_cast<std::size_t>(t[1])] - a).cross(hull.vertices[static_cast<std::size_t>(t[2])] - a);
    if (n.dot(a - centre) < 0.0) std::swap(t[1], t[2]);
  }
  return hull;
}

double hull_plane_distance(const TriangleMesh& hull, const Eigen::Vector3d& p) {
  double deepest = -std::numeric_limits<double>::infinity();
  for (const auto& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n =
        (hull.vertices[static_cast<std::size_t>(t[1])] - a).cross(hull.vertices[static_cast<std::size_t>(t[2])] - a);
    const double length = n.norm();
    if (length <= 0.0) continue;
    deepest = std::max(deepest, n.dot(p - a) / length);
  }
  return deepest;
}

}  // namespace showme::planner
