// `showme markers`, run as the real binary: the PNG sheets hold every marker of the map, found by
// cv::aruco with the right id and a side of side x dpi / 0.0254 pixels (within 1 px); the PDF is
// A4; the marker map and board file beside the sheets read back as what was printed; the board
// sheet is a ChArUco board OpenCV finds whole, at its printed square size.
#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "command_runner.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/perception/charuco_board.hpp"
#include "showme/perception/marker_map.hpp"

namespace showme::perception {
namespace {

namespace fs = std::filesystem;
using showme::testing::CommandResult;
using showme::testing::run_command;

const fs::path kShowme{SHOWME_BINARY};
constexpr std::chrono::seconds kTimeout{120};
constexpr double kMetresPerInch = 0.0254;

const char* const kScene =
    "hands: [hand]\n"
    "objects:\n"
    "  - {name: cup, size: [0.08, 0.08, 0.10]}\n"
    "  - {name: tray, size: [0.30, 0.20, 0.02]}\n";

std::string read_all(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

class MarkersCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("showme-markers-test-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scene_ = dir_ / "scene.yaml";
    std::ofstream(scene_) << kScene;
  }
  void TearDown() override { fs::remove_all(dir_); }

  CommandResult showme(const std::vector<std::string>& arguments) const {
    std::vector<std::string> all{"markers"};
    all.insert(all.end(), arguments.begin(), arguments.end());
    return run_command(kShowme.string(), all, kTimeout);
  }

  // Every marker found on the PNG pages: id -> side in pixels (mean of the four edges), and how
  // often each id was found.
  static std::map<int, std::vector<double>> detect_markers(const std::vector<fs::path>& pages,
                                                           const std::string& dictionary) {
    const auto aruco = cv::aruco::getPredefinedDictionary(aruco_dictionary_id(dictionary));
    auto parameters = cv::aruco::DetectorParameters::create();
    // Corners to a tenth of a pixel: the contour corners alone sit half a pixel inside the square.
    parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    std::map<int, std::vector<double>> found;
    for (const auto& page : pages) {
      const cv::Mat image = cv::imread(page.string(), cv::IMREAD_GRAYSCALE);
      EXPECT_FALSE(image.empty()) << page;
      std::vector<std::vector<cv::Point2f>> corners;
      std::vector<int> ids;
      cv::aruco::detectMarkers(image, aruco, corners, ids, parameters);
      for (std::size_t i = 0; i < ids.size(); ++i) {
        double perimeter = 0.0;
        for (int k = 0; k < 4; ++k)
          perimeter +=
              cv::norm(corners[i][static_cast<std::size_t>(k)] - corners[i][static_cast<std::size_t>((k + 1) % 4)]);
        found[ids[i]].push_back(perimeter / 4.0);
      }
    }
    return found;
  }

  std::vector<fs::path> pages(const std::string& stem) const {
    std::vector<fs::path> found;
    for (int page = 1; fs::exists(dir_ / "out" / (stem + "-" + std::to_string(page) + ".png")); ++page) {
      found.push_back(dir_ / "out" / (stem + "-" + std::to_string(page) + ".png"));
    }
    return found;
  }

  // The pHYs chunk's pixels per metre, or 0 when the PNG has none.
  static std::uint32_t png_pixels_per_metre(const fs::path& path) {
    const std::string bytes = read_all(path);
    const auto at = bytes.find("pHYs");
    if (at == std::string::npos || at + 13 > bytes.size()) return 0;
    std::uint32_t value = 0;
    for (int i = 0; i < 4; ++i)
      value = (value << 8) | static_cast<std::uint8_t>(bytes[at + 4 + static_cast<std::size_t>(i)]);
    return bytes[at + 12] == 1 ? value : 0;
  }

  fs::path dir_;
  fs::path scene_;
};

void expect_every_marker_at_size(const std::map<int, std::vector<double>>& found, const MarkerMap& map, double dpi) {
  std::map<int, double> expected;
  for (const auto& marker : map.markers) expected[marker.id] = marker.side;
  if (map.table_reference) expected[map.table_reference->id] = map.table_reference->side;
  EXPECT_EQ(found.size(), expected.size());
  for (const auto& [id, side] : expected) {
    const auto it = found.find(id);
    ASSERT_NE(it, found.end()) << "marker " << id << " is not on any sheet";
    ASSERT_EQ(it->second.size(), 1U) << "marker " << id << " is printed " << it->second.size() << " times";
    const double pixels = side * dpi / kMetresPerInch;
    EXPECT_NEAR(it->second.front(), pixels, 1.0) << "marker " << id << " of " << side << " m at " << dpi << " dpi";
    std::cout << "marker " << id << ": " << it->second.front() << " px, expected " << pixels << " px\n";
  }
}

TEST_F(MarkersCommand, PngSheetsHoldEveryMarkerOfTheSceneAtItsPhysicalSize) {
  for (const double dpi : {300.0, 150.0}) {
    const auto result = showme({"--scene", scene_.string(), "--out", (dir_ / "out").string(), "--format", "png",
                                "--dpi", std::to_string(static_cast<int>(dpi))});
    ASSERT_EQ(result.exit_status, 0) << result.standard_error;
    const auto sheets = pages("markers");
    ASSERT_FALSE(sheets.empty());
    const cv::Mat first = cv::imread(sheets.front().string(), cv::IMREAD_GRAYSCALE);
    // A4 at the resolution asked for.
    EXPECT_EQ(first.cols, static_cast<int>(std::lround(0.210 / kMetresPerInch * dpi)));
    EXPECT_EQ(first.rows, static_cast<int>(std::lround(0.297 / kMetresPerInch * dpi)));
    EXPECT_EQ(png_pixels_per_metre(sheets.front()), static_cast<std::uint32_t>(std::lround(dpi / kMetresPerInch)));

    const auto map = read_marker_map(dir_ / "out" / "markers.yaml");
    EXPECT_EQ(map, default_marker_map(parse_scene_description(kScene, "scene")));
    expect_every_marker_at_size(detect_markers(sheets, map.dictionary), map, dpi);
  }
}

TEST_F(MarkersCommand, PdfIsA4AndTheMapBesideItReadsBack) {
  const auto result = showme({"--scene", scene_.string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  const std::string pdf = read_all(dir_ / "out" / "markers.pdf");
  ASSERT_EQ(pdf.rfind("%PDF-", 0), 0U);
  const std::regex media_box(R"(/MediaBox\s*\[\s*([-0-9.]+)\s+([-0-9.]+)\s+([-0-9.]+)\s+([-0-9.]+)\s*\])");
  int pages = 0;
  for (auto it = std::sregex_iterator(pdf.begin(), pdf.end(), media_box); it != std::sregex_iterator(); ++it) {
    ++pages;
    EXPECT_NEAR(std::stod((*it)[1]), 0.0, 1e-9);
    EXPECT_NEAR(std::stod((*it)[2]), 0.0, 1e-9);
    // 210 x 297 mm in points of 1/72 inch.
    EXPECT_NEAR(std::stod((*it)[3]), 210.0 / 25.4 * 72.0, 0.01);
    EXPECT_NEAR(std::stod((*it)[4]), 297.0 / 25.4 * 72.0, 0.01);
  }
  EXPECT_GE(pages, 1);
  EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "markers.pdf.partial"));
  EXPECT_EQ(read_marker_map(dir_ / "out" / "markers.yaml"),
            default_marker_map(parse_scene_description(kScene, "scene")));
}

TEST_F(MarkersCommand, AGivenMapIsPrintedAsGivenAndWrittenBeside) {
  const auto map_file = dir_ / "mine.yaml";
  std::ofstream(map_file) << "dictionary: DICT_4X4_50\n"
                             "markers:\n"
                             "  - {id: 7, element: hand, side: 0.03, element_from_marker: {position: [0, 0, 0], "
                             "orientation: [0, 0, 0, 1]}}\n"
                             "  - {id: 12, element: cup, side: 0.045, element_from_marker: {position: [0, 0, 0.1], "
                             "orientation: [0, 0, 0, 1]}}\n";
  const auto result = showme(
      {"--scene", scene_.string(), "--map", map_file.string(), "--out", (dir_ / "out").string(), "--format", "png"});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  // The scene's tray has no marker in this map: said, not refused.
  EXPECT_NE(result.standard_error.find("no marker on 'tray'"), std::string::npos) << result.standard_error;
  const auto given = read_marker_map(map_file);
  EXPECT_EQ(read_marker_map(dir_ / "out" / "markers.yaml"), given);
  expect_every_marker_at_size(detect_markers(pages("markers"), given.dictionary), given, 300.0);
}

TEST_F(MarkersCommand, BoardSheetIsAChArUcoBoardFoundWholeAtItsPrintedSize) {
  const auto result = showme({"--board", "--out", (dir_ / "out").string(), "--format", "png"});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "markers.yaml"));  // no scene, no marker sheets
  const auto board = read_charuco_board(dir_ / "out" / "board.yaml");
  EXPECT_EQ(board, CharucoBoardDescription{});
  const cv::Mat image = cv::imread((dir_ / "out" / "board.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(image.empty());
  const auto charuco = board.make_board();
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(image, charuco->dictionary, marker_corners, marker_ids);
  EXPECT_EQ(static_cast<int>(marker_ids.size()), board.marker_count());
  cv::Mat corners;
  cv::Mat ids;
  ASSERT_EQ(cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, image, charuco, corners, ids),
            board.corner_count());
  // Neighbouring corners along a row are one square apart.
  const double square_pixels = board.square_length * 300.0 / kMetresPerInch;
  std::map<int, cv::Point2f> by_id;
  for (int i = 0; i < ids.rows; ++i) by_id[ids.at<int>(i)] = corners.at<cv::Point2f>(i);
  const int per_row = board.squares_x - 1;
  for (const auto& [id, point] : by_id) {
    if ((id + 1) % per_row == 0) continue;
    EXPECT_NEAR(cv::norm(by_id.at(id + 1) - point), square_pixels, 1.0) << "corners " << id << " and " << id + 1;
  }
}

TEST_F(MarkersCommand, BoardAndMarkersInOnePdfRun) {
  const auto result = showme({"--scene", scene_.string(), "--board", "--squares-x", "4", "--squares-y", "6", "--out",
                              (dir_ / "out").string()});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_EQ(read_all(dir_ / "out" / "board.pdf").rfind("%PDF-", 0), 0U);
  EXPECT_EQ(read_all(dir_ / "out" / "markers.pdf").rfind("%PDF-", 0), 0U);
  const auto board = read_charuco_board(dir_ / "out" / "board.yaml");
  EXPECT_EQ(board.squares_x, 4);
  EXPECT_EQ(board.squares_y, 6);
}

TEST_F(MarkersCommand, RefusesNothingToPrintAndMarkersLargerThanThePage) {
  auto result = showme({"--out", (dir_ / "out").string()});
  EXPECT_NE(result.exit_status, 0);
  EXPECT_NE(result.standard_error.find("nothing to print"), std::string::npos) << result.standard_error;
  EXPECT_EQ(std::count(result.standard_error.begin(), result.standard_error.end(), '\n'), 1) << result.standard_error;
  EXPECT_FALSE(fs::exists(dir_ / "out"));

  const auto map_file = dir_ / "huge.yaml";
  std::ofstream(map_file) << "dictionary: DICT_4X4_50\n"
                             "markers:\n"
                             "  - {id: 3, element: cup, side: 0.25, element_from_marker: {position: [0, 0, 0], "
                             "orientation: [0, 0, 0, 1]}}\n";
  result = showme({"--map", map_file.string(), "--out", (dir_ / "out").string()});
  EXPECT_NE(result.exit_status, 0);
  EXPECT_NE(result.standard_error.find("marker 3 (250 mm) does not fit on an A4 page"), std::string::npos)
      << result.standard_error;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "markers.pdf"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "markers.pdf.partial"));
}

}  // namespace
}  // namespace showme::perception
