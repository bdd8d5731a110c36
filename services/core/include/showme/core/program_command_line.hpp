// What every showme program's command line has, in one place: --version with the project's
// version, -v/--verbose, and CLI11's errors as one line under the program's name. Header-only:
// the programs link CLI11 (the libraries do not).
#pragma once

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <string>

#include "showme/core/version.hpp"

namespace showme {

// Adds --version and -v/--verbose (into `verbose`) to `app`, and makes a parse error print
// "<program>: <message>" alone (CLI11's own adds a "Run with --help" line).
inline void add_program_options(CLI::App& app, const std::string& program, bool& verbose) {
  app.set_version_flag("--version", fmt::format("{} {}", program, version()));
  app.add_flag("-v,--verbose", verbose, "Log debug messages");
  app.failure_message(
      [program](const CLI::App*, const CLI::Error& error) { return fmt::format("{}: {}\n", program, error.what()); });
}

}  // namespace showme
