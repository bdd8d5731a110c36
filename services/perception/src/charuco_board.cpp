#include "showme/perception/charuco_board.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

#include "showme/core/error.hpp"
#include "showme/core/text_file.hpp"
#include "showme/core/yaml_reader.hpp"
#include "showme/perception/marker_map.hpp"

namespace showme::perception {
namespace {

constexpr double kMinSquarePixels = 8.0;

}  // namespace

void CharucoBoardDescription::validate() const {
  if (squares_x < 2 || squares_y < 2) {
    throw InvalidInputError(
        fmt::format("a ChArUco board needs at least 2x2 squares (got {}x{})", squares_x, squares_y));
  }
  if (!std::isfinite(square_length) || square_length <= 0.0) {
    throw InvalidInputError("the ChArUco square length must be a positive length");
  }
  if (!std::isfinite(marker_length) || marker_length <= 0.0 || marker_length >= square_length) {
    throw InvalidInputError(
        fmt::format("the ChArUco marker length ({} m) must be positive and less than the square length ({} m)",
                    marker_length, square_length));
  }
  const int available = aruco_dictionary_size(dictionary);
  if (marker_count() > available) {
    throw InvalidInputError(fmt::format("a {}x{} ChArUco board needs {} markers; {} has {}", squares_x, squares_y,
                                        marker_count(), dictionary, available));
  }
}

cv::Ptr<cv::aruco::CharucoBoard> CharucoBoardDescription::make_board() const {
  validate();
  return cv::aruco::CharucoBoard::create(squares_x, squares_y, static_cast<float>(square_length),
                                         static_cast<float>(marker_length),
                                         cv::aruco::getPredefinedDictionary(aruco_dictionary_id(dictionary)));
}

cv::Mat draw_charuco_board(const CharucoBoardDescription& board, double pixels_per_metre) {
  const auto charuco = board.make_board();
  if (!std::isfinite(pixels_per_metre) || board.square_length * pixels_per_metre < kMinSquarePixels) {
    throw InvalidInputError(fmt::format("{} pixels per metre draws a {} m square less than {} pixels across",
                                        pixels_per_metre, board.square_length, kMinSquarePixels));
  }
  // CharucoBoard::draw centres the board and keeps its proportions, so an image of exactly the
  // board's proportions has no margin and the stated resolution.
  const cv::Size size(static_cast<int>(std::lround(board.width() * pixels_per_metre)),
                      static_cast<int>(std::lround(board.height() * pixels_per_metre)));
  cv::Mat image;
  charuco->draw(size, image, 0, 1);
  return image;
}

void write_charuco_board(const CharucoBoardDescription& board, const std::filesystem::path& path) {
  board.validate();
  std::ostringstream text;
  text << "# showme ChArUco calibration board (OpenCV 4.6 layout: top-left square black); lengths in metres\n";
  text << "squares_x: " << board.squares_x << '\n';
  text << "squares_y: " << board.squares_y << '\n';
  text << fmt::format("square_length: {}\n", board.square_length);
  text << fmt::format("marker_length: {}\n", board.marker_length);
  text << "dictionary: " << board.dictionary << '\n';
  write_text_file(path, text.str(), "ChArUco board");
}

CharucoBoardDescription parse_charuco_board(const std::string& yaml_text, const std::string& source_name) {
  const YamlReader reader(source_name);
  const YAML::Node root = reader.load(yaml_text);
  if (!root.IsMap()) {
    reader.fail_at_line(
        1, "a ChArUco board must be a mapping with squares_x, squares_y, square_length, marker_length, dictionary");
  }
  reader.expect_keys(root, {"squares_x", "squares_y", "square_length", "marker_length", "dictionary"});
  const auto require = [&](const char* key) {
    const YAML::Node node = reader.require(root, key, "the ChArUco board");
    if (!node.IsScalar()) reader.fail(node, fmt::format("'{}' must be a single value", key));
    return node;
  };
  const auto integer = [&](const char* key) { return reader.integer(require(key), fmt::format("'{}'", key)); };
  const auto number = [&](const char* key) { return reader.number(require(key), fmt::format("'{}'", key)); };
  CharucoBoardDescription board;
  board.squares_x = integer("squares_x");
  board.squares_y = integer("squares_y");
  board.square_length = number("square_length");
  board.marker_length = number("marker_length");
  board.dictionary = require("dictionary").Scalar();
  try {
    board.validate();
  } catch (const InvalidInputError& error) {
    reader.fail(root, error.what());
  }
  return board;
}

CharucoBoardDescription read_charuco_board(const std::filesystem::path& path) {
  return parse_charuco_board(read_text_file(path, "ChArUco board"), path.string());
}

}  // namespace showme::perception
