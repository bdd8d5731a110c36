#include "board_options.hpp"

#include <fmt/format.h>

#include "showme/core/error.hpp"

namespace showme::cli {

void add_board_options(CLI::App& command, BoardOptions& options) {
  const std::string group = "ChArUco board";
  auto& board = options.board;
  options.given = {
      command.add_option("--squares-x", board.squares_x, "Board squares across")->capture_default_str()->group(group),
      command.add_option("--squares-y", board.squares_y, "Board squares down")->capture_default_str()->group(group),
      command.add_option("--square-length", board.square_length, "Board square side, metres")
          ->capture_default_str()
          ->group(group),
      command.add_option("--marker-length", board.marker_length, "Board marker side, metres")
          ->capture_default_str()
          ->group(group),
      command.add_option("--board-dictionary", board.dictionary, "ArUco dictionary of the board's markers")
          ->capture_default_str()
          ->group(group),
  };
}

perception::CharucoBoardDescription board_from(const BoardOptions& options) {
  if (!options.file.empty()) {
    for (const CLI::Option* option : options.given) {
      if (option->count() > 0) {
        throw InvalidInputError(fmt::format("give the board as --board FILE or as options, not both ({} with --board)",
                                            option->get_name()));
      }
    }
    return perception::read_charuco_board(options.file);
  }
  options.board.validate();
  return options.board;
}

}  // namespace showme::cli
