// The marker map the renderer draws from and perception reads: the default layout of markers on
// hands, objects and table, and the YAML file round trip.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "showme/core/error.hpp"
#include "showme/perception/marker_map.hpp"

namespace showme::perception {
namespace {

SceneDescription kitchen() {
  SceneDescription scene;
  scene.hands = {"left_hand", "right_hand"};
  scene.objects = {{"cup", std::array<double, 3>{0.08, 0.08, 0.10}},
                   {"tray", std::array<double, 3>{0.30, 0.20, 0.02}},
                   {"spoon", std::nullopt}};
  return scene;
}

TEST(MarkerMap, DefaultGivesHandsTheFirstIdsAndPutsObjectMarkersOnTopFaces) {
  const MarkerMap map = default_marker_map(kitchen());
  EXPECT_EQ(map.dictionary, "DICT_4X4_50");
  ASSERT_EQ(map.markers.size(), 6u);  // two hands, cup, two on the tray, spoon
  EXPECT_EQ(map.markers[0].id, 0);
  EXPECT_EQ(map.markers[0].element, "left_hand");
  EXPECT_EQ(map.markers[1].element, "right_hand");
  EXPECT_DOUBLE_EQ(map.markers[1].side, 0.05);
  EXPECT_TRUE(map.markers[1].element_from_marker.position.isZero());

  const auto cup = map.markers_of("cup");
  ASSERT_EQ(cup.size(), 1u);
  EXPECT_TRUE(cup[0].element_from_marker.position.isApprox(Eigen::Vector3d(0.0, 0.0, 0.05)));
  EXPECT_GE(cup[0].side, 0.04);
  EXPECT_LE(cup[0].side, 0.06);

  const auto tray = map.markers_of("tray");
  ASSERT_EQ(tray.size(), 2u);
  EXPECT_NEAR(tray[0].element_from_marker.position.x(), -0.075, 1e-12);
  EXPECT_NEAR(tray[1].element_from_marker.position.x(), 0.075, 1e-12);
  EXPECT_NEAR(tray[0].element_from_marker.position.z(), 0.01, 1e-12);  // top face: h / 2

  const auto spoon = map.markers_of("spoon");
  ASSERT_EQ(spoon.size(), 1u);
  EXPECT_NEAR(spoon[0].element_from_marker.position.z(), kDefaultObjectSize[2] / 2.0, 1e-12);

  ASSERT_TRUE(map.table_reference.has_value());
  EXPECT_EQ(map.table_reference->id, 49);
  std::set<int> ids;
  for (const auto& marker : map.markers) ids.insert(marker.id);
  EXPECT_EQ(ids.size(), map.markers.size());
  EXPECT_FALSE(ids.contains(map.table_reference->id));
  EXPECT_NO_THROW(map.validate());
}

TEST(MarkerMap, WrittenFileReadsBackToTheSameMap) {
  const auto dir = std::filesystem::temp_directory_path() / ("showme_vs_markers_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  MarkerMap map = default_marker_map(kitchen());
  map.markers[2].element_from_marker.orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()));
  map.markers.push_back({7, "odd name: with colon", 0.045, Pose{}});
  write_marker_map(map, dir / "markers.yaml");
  const MarkerMap read = read_marker_map(dir / "markers.yaml");
  EXPECT_EQ(read.dictionary, map.dictionary);
  ASSERT_EQ(read.markers.size(), map.markers.size());
  for (std::size_t i = 0; i < map.markers.size(); ++i) {
    EXPECT_EQ(read.markers[i].id, map.markers[i].id);
    EXPECT_EQ(read.markers[i].element, map.markers[i].element);
    EXPECT_EQ(read.markers[i].side, map.markers[i].side);
    EXPECT_EQ(read.markers[i].element_from_marker.position, map.markers[i].element_from_marker.position);
    EXPECT_NEAR(
        read.markers[i].element_from_marker.orientation.angularDistance(map.markers[i].element_from_marker.orientation),
        0.0, 1e-12);
  }
  ASSERT_TRUE(read.table_reference.has_value());
  EXPECT_EQ(*read.table_reference, *map.table_reference);
  std::filesystem::remove_all(dir);
}

// A cup of 8 cm gets a marker of 0.9 * 80 * 6 / 8 = 54 mm: written "0.054", not the
// 0.054000000000000006 the arithmetic gives; any length to 0.1 mm, the orientation exact.
TEST(MarkerMap, WritesLengthsRoundedToATenthOfAMillimetre) {
  const auto dir = std::filesystem::temp_directory_path() / ("showme_rounded_markers_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  MarkerMap map = default_marker_map(kitchen());
  EXPECT_EQ(map.markers_of("cup").front().side, 0.054);
  map.table_reference->table_from_marker.position = Eigen::Vector3d(-0.18513606295482787, 0.7810645495035562, -0.0);
  map.markers.push_back({7, "odd", 0.04725000000000001, Pose{}});
  map.markers.back().element_from_marker.position = Eigen::Vector3d(0.123456789, -0.00004, 0.1);
  write_marker_map(map, dir / "markers.yaml");
  std::ifstream input(dir / "markers.yaml");
  std::stringstream text;
  text << input.rdbuf();
  const std::string yaml = text.str();
  EXPECT_NE(yaml.find("element: cup, side: 0.054, element_from_marker: {position: [0, 0, 0.05],"), std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("table_from_marker: {position: [-0.1851, 0.7811, 0]"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("side: 0.0473, element_from_marker: {position: [0.1235, 0, 0.1]"), std::string::npos) << yaml;
  EXPECT_FALSE(std::regex_search(yaml, std::regex("[0-9]{8}"))) << yaml;
  std::filesystem::remove_all(dir);
}

TEST(MarkerMap, DocumentedLayoutParses) {
  const MarkerMap map = parse_marker_map(
      "dictionary: DICT_4X4_50\n"
      "markers: [{id: 0, element: hand, side: 0.05, element_from_marker: {position: [0, 0, 0], orientation: [0, 0, 0, "
      "1]}}]\n",
      "inline");
  ASSERT_EQ(map.markers.size(), 1u);
  EXPECT_EQ(map.markers[0].element, "hand");
  EXPECT_FALSE(map.table_reference.has_value());
}

TEST(MarkerMap, BadFilesNameTheLineAndProblem) {
  const auto refused = [](const std::string& text) {
    try {
      (void)parse_marker_map(text, "m.yaml");
    } catch (const InvalidInputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refused("dictionary: DICT_9X9\nmarkers: []\n").find("m.yaml:1: unknown ArUco dictionary"),
            std::string::npos);
  EXPECT_NE(refused("dictionary: DICT_4X4_50\nmarkers:\n  - {id: 0, element: a, side: 0.05}\n")
                .find("m.yaml:3: missing required key 'element_from_marker' in marker 0"),
            std::string::npos);
  const std::string pose = "element_from_marker: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}";
  EXPECT_NE(refused("dictionary: DICT_4X4_50\nmarkers:\n  - {id: 3, element: a, side: 0.05, " + pose +
                    "}\n  - {id: 3, element: b, side: 0.05, " + pose + "}\n")
                .find("used twice"),
            std::string::npos);
  EXPECT_NE(refused("dictionary: DICT_4X4_50\nmarkers:\n  - {id: 50, element: a, side: 0.05, " + pose + "}\n")
                .find("outside"),
            std::string::npos);
  EXPECT_NE(refused("dictionary: DICT_4X4_50\nmarkers:\n  - {id: 1, element: a, side: 0.05, element_from_marker: "
                    "{position: [0, 0, 0], "
                    "orientation: [0, 0, 0, 2]}}\n")
                .find("unit quaternion"),
            std::string::npos);
  EXPECT_EQ(refused("dictionary: DICT_4X4_50\nmarkers:\n  - {id: 1, element: a, sides: 0.05, " + pose + "}\n"),
            "m.yaml:3: unknown key 'sides' (did you mean 'side'?)");
  EXPECT_EQ(refused("dictionary: DICT_4X4_50\nmarker: []\n"),
            "m.yaml:2: unknown key 'marker' (did you mean 'markers'?)");
  EXPECT_EQ(refused("dictionary: DICT_4X4_50\nmarkers:\n  - {id: 1, element: a, side: .inf, " + pose + "}\n"),
            "m.yaml:3: 'side' is not a finite number: '.inf'");
}

TEST(MarkerMap, TooManyElementsForTheDictionaryIsAClearError) {
  SceneDescription scene;
  scene.hands = {"hand"};
  for (int i = 0; i < 60; ++i) scene.objects.push_back({"object_" + std::to_string(i), std::nullopt});
  EXPECT_THROW((void)default_marker_map(scene), InvalidInputError);
}

}  // namespace
}  // namespace showme::perception
