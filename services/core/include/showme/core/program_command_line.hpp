// What every showme program's command line has, in one place: --version with the project's
// version, -v/--verbose, --quiet, --log-format, and CLI11's errors as one line under the program's
// name. Header-only: the programs link CLI11 (the libraries do not).
#pragma once

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <string>

#include "showme/core/program_main.hpp"
#include "showme/core/version.hpp"

namespace showme {

// The exit status of a usage error (an unknown option, a missing or invalid value).
inline constexpr int kUsageErrorStatus = 2;

// Adds --version and -v/--verbose (into `verbose`) to `app`, and makes a parse error print
// "<program>: <message>" alone (CLI11's own adds a "Run with --help" line).
inline void add_program_options(CLI::App& app, const std::string& program, bool& verbose) {
  app.set_version_flag("--version", fmt::format("{} {}", program, version()));
  app.add_flag("-v,--verbose", verbose, "Log debug messages");
  app.failure_message(
      [program](const CLI::App*, const CLI::Error& error) { return fmt::format("{}: {}\n", program, error.what()); });
}

// The same, with --quiet (warnings only, no progress display) and --log-format text|json into
// `options`.
inline void add_program_options(CLI::App& app, const std::string& program, ProgramOptions& options) {
  add_program_options(app, program, options.verbose);
  auto* quiet = app.add_flag("-q,--quiet", options.quiet, "Log warnings and errors only, show no progress");
  quiet->excludes(app.get_option("--verbose"));
  app.add_option("--log-format", options.log_format,
                 "Log lines on stderr: text, or json (one object per line: time, level, message)")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
}

// "showme run": the program and the subcommands the parse selected, for "see `... --help`".
[[nodiscard]] inline std::string command_path(const CLI::App& app, const std::string& program) {
  std::string path = program;
  const CLI::App* current = &app;
  for (;;) {
    const auto selected = current->get_subcommands();
    if (selected.empty()) return path;
    current = selected.front();
    path += " " + current->get_name();
  }
}

// Parses the command line: nullopt to go on, else the status to exit with: 0 after --help or
// --version (printed on stdout), kUsageErrorStatus after a usage error, printed on stderr as
// "<program>: <message>" and "see `<program> <subcommand> --help`".
[[nodiscard]] inline std::optional<int> parse_command_line(CLI::App& app, const std::string& program, int argc,
                                                           char** argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(error);
    std::fprintf(stderr, "%s: %s\nsee `%s --help`\n", program.c_str(), error.what(),
                 command_path(app, program).c_str());
    return kUsageErrorStatus;
  }
}

}  // namespace showme
