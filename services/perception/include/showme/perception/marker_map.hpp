// Which ArUco marker sits where: each marker's id, the element it is stuck on, its side and its
// pose on that element, plus an optional reference marker fixed on the table. Perception reads it
// to turn detections into element poses; `showme markers` prints from it; the renderer draws it.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "showme/core/pose.hpp"
#include "showme/core/scene_description.hpp"

namespace showme {
struct SourceLines;
}  // namespace showme

namespace showme::perception {

// Marker frame as cv::aruco uses it (estimatePoseSingleMarkers, SOLVEPNP_IPPE_SQUARE): origin at
// the centre of the black square, x towards the right edge of the marker image, y towards its top
// edge, z out of the printed face. Corners in detection order: (-s/2, s/2), (s/2, s/2),
// (s/2, -s/2), (-s/2, -s/2). `side` is the black square's edge; the white quiet zone around it is
// extra paper.
struct MarkerPlacement {
  int id{0};
  std::string element;
  double side{0.05};         // metres
  Pose element_from_marker;  // T_element_marker
  friend bool operator==(const MarkerPlacement&, const MarkerPlacement&) = default;
};

// A marker glued to the table: its pose in the table frame defines that frame for perception.
struct TableReference {
  int id{0};
  double side{0.08};
  Pose table_from_marker;  // T_table_marker
  friend bool operator==(const TableReference&, const TableReference&) = default;
};

struct MarkerMap {
  std::string dictionary{"DICT_4X4_50"};  // a cv::aruco::PREDEFINED_DICTIONARY_NAME without "cv::aruco::"
  std::vector<MarkerPlacement> markers;   // several per element are allowed
  std::optional<TableReference> table_reference;

  [[nodiscard]] std::vector<MarkerPlacement> markers_of(const std::string& element) const;
  // Throws InvalidInputError for an unknown dictionary, an id used twice or outside the
  // dictionary, an empty element name or a side that is not a positive length.
  void validate() const;
  friend bool operator==(const MarkerMap&, const MarkerMap&) = default;
};

// Conventions of the default map and of the renderer, in one place:
// - a hand's frame has its origin at the centre of the marker on the back of the hand, x along
//   the fingers, z out of the back of the hand: its one marker has identity T_element_marker;
// - an object's frame has its origin at the centre of its box (docs/formats.md, "Element frames"):
//   x along the box's size[0], y along size[1], z up along size[2]; one resting on the table has
//   z = size[2] / 2, and its markers lie on the top face, at z = size[2] / 2 in its frame;
// - an object without a size is drawn as a kDefaultObjectSize box.
inline constexpr double kHandMarkerSide = 0.05;
inline constexpr double kMinObjectMarkerSide = 0.04;
inline constexpr double kMaxObjectMarkerSide = 0.06;
inline constexpr double kTwoMarkerObjectLength = 0.18;  // a top face this long gets two markers
inline constexpr std::array<double, 3> kDefaultObjectSize{0.08, 0.08, 0.05};
inline constexpr int kTableReferenceId = 49;  // the last id of DICT_4X4_50, clear of element ids
inline constexpr double kTableReferenceSide = 0.08;
inline constexpr double kMarkerMapResolution = 1e-4;  // metres: what a marker map writes and prints
// The object frame in one sentence, as `showme markers` prints it and its sheets show it.
inline constexpr const char* kObjectFrameNote =
    "Object frame (docs/formats.md): the centre of the object's box [dx, dy, dz], x along dx, z up; "
    "a marker at the centre of its top face is at (0, 0, h/2), h = dz.";

[[nodiscard]] std::array<double, 3> box_size(const ObjectDescription& object);

// A length rounded to kMarkerMapResolution (never -0): what a written marker map holds, so that a
// map built in code and the file written from it describe the same markers.
[[nodiscard]] double round_to_map_resolution(double metres);

// Hands get ids 0, 1, ... in scene order, then objects in scene order; one 5 cm marker on the back
// of each hand; one marker of 4–6 cm (the largest that leaves a margin on the top face, rounded
// down to kMarkerMapResolution) at the centre of each object's top face, (0, 0, size[2] / 2) in
// its frame, or two along the long axis of a face kTwoMarkerObjectLength long or longer; the
// table reference at the table's back-left corner (x = -0.6, y = 0.3), inside the default
// camera's view. Throws InvalidInputError when the dictionary runs out of ids.
[[nodiscard]] MarkerMap default_marker_map(const SceneDescription& scene);

// YAML; lengths rounded to 0.1 mm (kMarkerMapResolution), every number in the shortest form that
// reads back to the value written:
//   dictionary: DICT_4X4_50
//   table_reference: {id: 49, side: 0.08, table_from_marker: {position: [x, y, z], orientation: [qx, qy, qz, qw]}}
//   markers:
//     - {id: 0, element: hand, side: 0.05, element_from_marker: {position: [x, y, z], orientation: [qx, qy, qz, qw]}}
// table_reference is left out when there is none. Throws OutputError naming the file when it
// cannot be written.
void write_marker_map(const MarkerMap& map, const std::filesystem::path& path);

// Throws InvalidInputError "<file>:<line>: <problem>" for anything write_marker_map would not
// write or MarkerMap::validate refuses, and for a key the format does not have (docs/formats.md,
// "Strict files"). Orientations are normalized. `lines`, when given, gets the line of each
// element's first marker by element name.
[[nodiscard]] MarkerMap parse_marker_map(const std::string& yaml_text, const std::string& source_name,
                                         SourceLines* lines = nullptr);
[[nodiscard]] MarkerMap read_marker_map(const std::filesystem::path& path, SourceLines* lines = nullptr);

// The cv::aruco::PREDEFINED_DICTIONARY_NAME value of a dictionary name ("DICT_4X4_50", ...), and
// the number of markers it holds. Throw InvalidInputError for an unknown name.
[[nodiscard]] int aruco_dictionary_id(const std::string& name);
[[nodiscard]] int aruco_dictionary_size(const std::string& name);

}  // namespace showme::perception
