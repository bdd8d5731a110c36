// The ChArUco board's options, shared by `showme markers --board` (which prints it) and
// `showme calibrate` (which detects it), so both commands speak of the board in the same words.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "showme/perception/charuco_board.hpp"

namespace showme::cli {

struct BoardOptions {
  perception::CharucoBoardDescription board;
  std::string file;                 // a board YAML, where the command offers one
  std::vector<CLI::Option*> given;  // the dimension options, to tell a value given from a default
};

// --squares-x, --squares-y, --square-length, --marker-length, --board-dictionary.
void add_board_options(CLI::App& command, BoardOptions& options);

// The board the options describe: read from `file` when one is given (then no dimension option
// may be), otherwise the dimension options over the defaults. Throws InvalidInputError.
[[nodiscard]] perception::CharucoBoardDescription board_from(const BoardOptions& options);

}  // namespace showme::cli
