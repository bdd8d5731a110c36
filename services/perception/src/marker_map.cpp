#include "showme/perception/marker_map.hpp"

#include <fmt/format.h>
#include <opencv2/aruco/dictionary.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

#include "showme/core/error.hpp"
#include "showme/core/text_file.hpp"
#include "showme/core/yaml_reader.hpp"

namespace showme::perception {
namespace {

struct DictionaryName {
  const char* name;
  int id;
  int size;
};

constexpr DictionaryName kDictionaries[] = {
    {"DICT_4X4_50", cv::aruco::DICT_4X4_50, 50},
    {"DICT_4X4_100", cv::aruco::DICT_4X4_100, 100},
    {"DICT_4X4_250", cv::aruco::DICT_4X4_250, 250},
    {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000, 1000},
    {"DICT_5X5_50", cv::aruco::DICT_5X5_50, 50},
    {"DICT_5X5_100", cv::aruco::DICT_5X5_100, 100},
    {"DICT_5X5_250", cv::aruco::DICT_5X5_250, 250},
    {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000, 1000},
    {"DICT_6X6_50", cv::aruco::DICT_6X6_50, 50},
    {"DICT_6X6_100", cv::aruco::DICT_6X6_100, 100},
    {"DICT_6X6_250", cv::aruco::DICT_6X6_250, 250},
    {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000, 1000},
    {"DICT_7X7_50", cv::aruco::DICT_7X7_50, 50},
    {"DICT_7X7_100", cv::aruco::DICT_7X7_100, 100},
    {"DICT_7X7_250", cv::aruco::DICT_7X7_250, 250},
    {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000, 1000},
    {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL, 1024},
};

const DictionaryName& dictionary_named(const std::string& name) {
  for (const auto& entry : kDictionaries) {
    if (name == entry.name) return entry;
  }
  throw InvalidInputError(fmt::format("unknown ArUco dictionary '{}' (expected a name such as DICT_4X4_50)", name));
}

// The printed square is the black square plus one white cell each side, out of 6 cells across
// for a 4x4 marker; leave a tenth of the face free around it.
constexpr double kPrintedOverBlack = 8.0 / 6.0;
constexpr double kFaceUse = 0.9;

// Rounded down, so that the marker still leaves its margin: a side of 0.054 m, not 0.054000000000000006.
double marker_side_for(double face_short, double face_long) {
  const double fits = std::min(face_short, face_long) * kFaceUse / kPrintedOverBlack;
  // A quotient a rounding error short of a whole step counts as that step.
  const double steps =
      std::floor(std::clamp(fits, kMinObjectMarkerSide, kMaxObjectMarkerSide) / kMarkerMapResolution + 1e-9);
  return steps / (1.0 / kMarkerMapResolution);
}

// Names that YAML would read as something else (or not at all) are written double-quoted.
std::string yaml_string(const std::string& text) {
  static const std::set<std::string> kSpecial = {"true", "false", "null", "yes", "no", "on", "off", "y", "n", "~"};
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool plain = !text.empty() && (std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_') &&
                     std::all_of(text.begin(), text.end(),
                                 [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-' || c == '.'; }) &&
                     !kSpecial.contains(lower);
  if (plain) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      quoted += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    } else {
      quoted += c;
    }
  }
  return quoted + "\"";
}

std::string yaml_pose(const Pose& pose) {
  const auto& p = pose.position;
  const auto& q = pose.orientation;
  return fmt::format("{{position: [{}, {}, {}], orientation: [{}, {}, {}, {}]}}", round_to_map_resolution(p.x()),
                     round_to_map_resolution(p.y()), round_to_map_resolution(p.z()), q.x(), q.y(), q.z(), q.w());
}

class MapParser {
 public:
  explicit MapParser(const YamlReader& reader) : reader_(reader) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& problem) const { reader_.fail(node, problem); }

  YAML::Node require(const YAML::Node& parent, const char* key, const std::string& what) const {
    return reader_.require(parent, key, what);
  }

  double number(const YAML::Node& node, const char* what) const {
    return reader_.number(node, fmt::format("'{}'", what));
  }

  int integer(const YAML::Node& node, const char* what) const {
    return reader_.integer(node, fmt::format("'{}'", what));
  }

  std::vector<double> numbers(const YAML::Node& node, std::size_t count, const char* what) const {
    return reader_.numbers(node, count, count, fmt::format("'{}'", what));
  }

  Pose pose(const YAML::Node& parent, const char* key, const std::string& what) const {
    const YAML::Node node = require(parent, key, what);
    if (!node.IsMap())
      fail(node, fmt::format("'{}' must be {{position: [x, y, z], orientation: [qx, qy, qz, qw]}}", key));
    reader_.expect_keys(node, {"position", "orientation"});
    const auto p = numbers(require(node, "position", fmt::format("'{}'", key)), 3, "position");
    const YAML::Node orientation = require(node, "orientation", fmt::format("'{}'", key));
    const auto q = numbers(orientation, 4, "orientation");
    Pose pose;
    pose.position = Eigen::Vector3d(p[0], p[1], p[2]);
    pose.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
    if (std::abs(pose.orientation.norm() - 1.0) > 1e-3)
      fail(orientation, "the orientation must be a unit quaternion [qx, qy, qz, qw]");
    pose.orientation.normalize();
    return pose;
  }

 private:
  const YamlReader& reader_;
};

}  // namespace

int aruco_dictionary_id(const std::string& name) { return dictionary_named(name).id; }
int aruco_dictionary_size(const std::string& name) { return dictionary_named(name).size; }

std::vector<MarkerPlacement> MarkerMap::markers_of(const std::string& element) const {
  std::vector<MarkerPlacement> found;
  std::copy_if(markers.begin(), markers.end(), std::back_inserter(found),
               [&](const MarkerPlacement& marker) { return marker.element == element; });
  return found;
}

void MarkerMap::validate() const {
  const int size = aruco_dictionary_size(dictionary);
  std::set<int> ids;
  const auto check = [&](int id, double side, const std::string& what) {
    if (id < 0 || id >= size)
      throw InvalidInputError(fmt::format("{}: id {} is outside {} (0..{})", what, id, dictionary, size - 1));
    if (!ids.insert(id).second) throw InvalidInputError(fmt::format("{}: marker id {} is used twice", what, id));
    if (!std::isfinite(side) || side <= 0.0)
      throw InvalidInputError(fmt::format("{}: the side must be a positive length", what));
  };
  for (const auto& marker : markers) {
    if (marker.element.empty()) throw InvalidInputError(fmt::format("marker {}: the element name is empty", marker.id));
    check(marker.id, marker.side, fmt::format("marker {} on '{}'", marker.id, marker.element));
    if (!marker.element_from_marker.is_finite())
      throw InvalidInputError(fmt::format("marker {}: its pose is not finite", marker.id));
  }
  if (table_reference) {
    check(table_reference->id, table_reference->side, "table reference");
    if (!table_reference->table_from_marker.is_finite())
      throw InvalidInputError("table reference: its pose is not finite");
  }
}

std::array<double, 3> box_size(const ObjectDescription& object) { return object.size.value_or(kDefaultObjectSize); }

double round_to_map_resolution(double metres) {
  // Divided by the steps per metre, not multiplied by the step: 540 / 1e4 is the double nearest 0.054.
  return std::round(metres / kMarkerMapResolution) / (1.0 / kMarkerMapResolution) + 0.0;
}

MarkerMap default_marker_map(const SceneDescription& scene) {
  MarkerMap map;
  map.table_reference = TableReference{kTableReferenceId, kTableReferenceSide, Pose{}};
  map.table_reference->table_from_marker.position = Eigen::Vector3d(-0.6, 0.3, 0.0);
  const int available = aruco_dictionary_size(map.dictionary) - 1;  // the last id is the reference
  int next_id = 0;
  const auto take_id = [&](const std::string& element) {
    if (next_id >= available) {
      throw InvalidInputError(
          fmt::format("the scene needs more than {} markers of {} (at '{}')", available, map.dictionary, element));
    }
    return next_id++;
  };
  for (const auto& hand : scene.hands) map.markers.push_back({take_id(hand), hand, kHandMarkerSide, Pose{}});
  for (const auto& object : scene.objects) {
    const auto [dx, dy, dz] = box_size(object);
    const double length = std::max(dx, dy);
    const double width = std::min(dx, dy);
    const bool along_x = dx >= dy;
    if (length >= kTwoMarkerObjectLength) {
      const double side = marker_side_for(width, length / 2.0);
      for (const double offset : {-length / 4.0, length / 4.0}) {
        Pose on_top;
        on_top.position = along_x ? Eigen::Vector3d(offset, 0.0, dz / 2.0) : Eigen::Vector3d(0.0, offset, dz / 2.0);
        map.markers.push_back({take_id(object.name), object.name, side, on_top});
      }
    } else {
      Pose on_top;
      on_top.position = Eigen::Vector3d(0.0, 0.0, dz / 2.0);
      map.markers.push_back({take_id(object.name), object.name, marker_side_for(width, length), on_top});
    }
  }
  return map;
}

void write_marker_map(const MarkerMap& map, const std::filesystem::path& path) {
  std::ostringstream text;
  text << "# showme marker map: which ArUco marker is on which element. Marker frame as cv::aruco's\n"
          "# (x right, y up the marker image, z out of the face); side = black square, metres;\n"
          "# element_from_marker = T_element_marker, orientation as [qx, qy, qz, qw]; an object's frame is\n"
          "# the centre of its box [dx, dy, dz], x along dx, z up: a marker at the centre of its top face\n"
          "# is at (0, 0, h/2), h = dz (docs/formats.md).\n";
  text << "dictionary: " << map.dictionary << '\n';
  if (map.table_reference) {
    text << fmt::format("table_reference: {{id: {}, side: {}, table_from_marker: {}}}\n", map.table_reference->id,
                        round_to_map_resolution(map.table_reference->side),
                        yaml_pose(map.table_reference->table_from_marker));
  }
  text << "markers:" << (map.markers.empty() ? " []\n" : "\n");
  for (const auto& marker : map.markers) {
    text << fmt::format("  - {{id: {}, element: {}, side: {}, element_from_marker: {}}}\n", marker.id,
                        yaml_string(marker.element), round_to_map_resolution(marker.side),
                        yaml_pose(marker.element_from_marker));
  }
  write_text_file(path, text.str(), "marker map");
}

MarkerMap parse_marker_map(const std::string& yaml_text, const std::string& source_name, SourceLines* lines) {
  const YamlReader reader(source_name);
  const YAML::Node root = reader.load(yaml_text);
  const MapParser parser(reader);
  if (!root.IsMap()) reader.fail_at_line(1, "the marker map must be a mapping with 'dictionary' and 'markers'");
  reader.expect_keys(root, {"dictionary", "table_reference", "markers"});
  MarkerMap map;
  map.markers.clear();
  const YAML::Node dictionary = parser.require(root, "dictionary", "the marker map");
  if (!dictionary.IsScalar()) parser.fail(dictionary, "'dictionary' must be a name such as DICT_4X4_50");
  map.dictionary = dictionary.Scalar();
  try {
    (void)aruco_dictionary_id(map.dictionary);
  } catch (const InvalidInputError& error) {
    parser.fail(dictionary, error.what());
  }
  if (const YAML::Node reference = root["table_reference"]) {
    if (!reference.IsMap()) parser.fail(reference, "'table_reference' must be {id, side, table_from_marker}");
    reader.expect_keys(reference, {"id", "side", "table_from_marker"});
    map.table_reference = TableReference{parser.integer(parser.require(reference, "id", "table_reference"), "id"),
                                         parser.number(parser.require(reference, "side", "table_reference"), "side"),
                                         parser.pose(reference, "table_from_marker", "table_reference")};
  }
  const YAML::Node markers = parser.require(root, "markers", "the marker map");
  if (!markers.IsSequence()) parser.fail(markers, "'markers' must be a list");
  for (const auto& node : markers) {
    if (!node.IsMap()) parser.fail(node, "a marker must be {id, element, side, element_from_marker}");
    reader.expect_keys(node, {"id", "element", "side", "element_from_marker"});
    MarkerPlacement marker;
    marker.id = parser.integer(parser.require(node, "id", "a marker entry"), "id");
    const std::string what = fmt::format("marker {}", marker.id);
    const YAML::Node element = parser.require(node, "element", what);
    if (!element.IsScalar() || element.Scalar().empty()) parser.fail(element, "'element' must be a non-empty name");
    marker.element = element.Scalar();
    marker.side = parser.number(parser.require(node, "side", what), "side");
    marker.element_from_marker = parser.pose(node, "element_from_marker", what);
    if (lines != nullptr) lines->note(marker.element, node);
    map.markers.push_back(marker);
  }
  try {
    map.validate();
  } catch (const InvalidInputError& error) {
    parser.fail(root, error.what());
  }
  return map;
}

MarkerMap read_marker_map(const std::filesystem::path& path, SourceLines* lines) {
  if (lines != nullptr) lines->source = path.string();
  return parse_marker_map(read_text_file(path, "marker map"), path.string(), lines);
}

}  // namespace showme::perception
