// `showme markers`: the sheets a person prints before the first recording — the markers of a
// scene's elements and the table reference, and the ChArUco calibration board — with the marker
// map and the board file they show, so that recording and calibration use exactly what was printed.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <system_error>

#include "board_options.hpp"
#include "commands.hpp"
#include "showme/core/error.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/perception/marker_map.hpp"
#include "showme/perception/marker_sheet.hpp"

namespace showme::cli {
namespace {

struct MarkersOptions {
  std::string scene;
  std::string map;
  std::string out;
  std::string format{"pdf"};
  double dpi{300.0};
  bool board{false};
  BoardOptions board_options;
};

// A map given with a scene may have been written for another scene: say where they differ.
void compare_with_scene(const perception::MarkerMap& map, const SceneDescription& scene, const std::string& map_file) {
  std::set<std::string> marked;
  for (const auto& marker : map.markers) {
    marked.insert(marker.element);
    if (!scene.is_hand(marker.element) && !scene.is_object(marker.element)) {
      spdlog::warn("{}: marker {} is on '{}', which the scene does not list", map_file, marker.id, marker.element);
    }
  }
  const auto check = [&](const std::string& element) {
    if (!marked.contains(element)) spdlog::warn("{}: no marker on '{}': it will not be tracked", map_file, element);
  };
  for (const auto& hand : scene.hands) check(hand);
  for (const auto& object : scene.objects) check(object.name);
}

int run_markers(const MarkersOptions& options) {
  if (options.scene.empty() && options.map.empty() && !options.board) {
    throw InvalidInputError(
        "nothing to print: give --scene (and --map to print another map than the default), --board, or both");
  }
  const std::filesystem::path out(options.out);
  perception::SheetOptions sheet;
  sheet.format = options.format == "png" ? perception::SheetFormat::png : perception::SheetFormat::pdf;
  sheet.dpi = options.dpi;
  // Read everything before writing anything, so that a bad input leaves the directory as it was.
  std::optional<perception::MarkerMap> map;
  if (!options.scene.empty() || !options.map.empty()) {
    std::optional<SceneDescription> scene;
    if (!options.scene.empty()) scene = read_scene_description(options.scene);
    if (!options.map.empty()) {
      map = perception::read_marker_map(options.map);
      if (scene) compare_with_scene(*map, *scene, options.map);
    } else {
      map = perception::default_marker_map(*scene);
    }
  }
  std::optional<perception::CharucoBoardDescription> board;
  if (options.board) board = board_from(options.board_options);

  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) throw OutputError(fmt::format("{}: cannot create the directory ({})", out.string(), error.message()));
  if (map) {
    sheet.title = std::filesystem::path(options.map.empty() ? options.scene : options.map).filename().string();
    const auto sheets = perception::write_marker_sheets(*map, sheet, out);
    const auto map_file = out / "markers.yaml";
    perception::write_marker_map(*map, map_file);
    const std::size_t count = map->markers.size() + (map->table_reference ? 1 : 0);
    for (const auto& file : sheets) fmt::print("{}\n", file.string());
    fmt::print("{}: the marker map of these {} markers; record and perceive with it\n", map_file.string(), count);
    fmt::print("{}\n", perception::kObjectFrameNote);
  }
  if (board) {
    sheet.title.clear();
    fmt::print("{}\n", perception::write_board_sheet(*board, sheet, out).string());
    const auto board_file = out / "board.yaml";
    perception::write_charuco_board(*board, board_file);
    fmt::print("{}: the board; calibrate with showme calibrate --board {}\n", board_file.string(), board_file.string());
  }
  fmt::print("Print at actual size (100 %, no fit to page) and check the 100 mm ruler on every page.\n");
  return EXIT_SUCCESS;
}

}  // namespace

void add_markers_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<MarkersOptions>();
  CLI::App* command = app.add_subcommand(
      "markers",
      "Print the ArUco markers of a scene's elements and the ChArUco calibration board, at true scale on A4");
  command
      ->add_option("--scene", options->scene,
                   "Scene YAML: one sheet of markers for its hands and objects (default map)")
      ->check(CLI::ExistingFile);
  command->add_option("--map", options->map, "Marker map YAML to print instead of the scene's default map")
      ->check(CLI::ExistingFile);
  command->add_flag("--board", options->board, "Also print the ChArUco calibration board (board.pdf|png, board.yaml)");
  add_board_options(*command, options->board_options);
  command->add_option("--out", options->out, "Output directory (sheets, markers.yaml, board.yaml)")->required();
  command->add_option("--format", options->format, "pdf (vector, exact scale) or png")
      ->capture_default_str()
      ->check(CLI::IsMember({"pdf", "png"}));
  command->add_option("--dpi", options->dpi, "PNG resolution")
      ->capture_default_str()
      ->check(CLI::Range(perception::kMinSheetDpi, perception::kMaxSheetDpi));
  command->callback([&action, options] { action = [options] { return run_markers(*options); }; });
}

}  // namespace showme::cli
