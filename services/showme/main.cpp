// The `showme` command: every library of the project in one process, no service needed.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cstdlib>

#include "commands.hpp"
#include "showme/core/program_command_line.hpp"
#include "showme/core/program_main.hpp"

int main(int argc, char** argv) {
  CLI::App app{"showme: robot programs from one RGB video of a manual task", "showme"};
  app.require_subcommand(0, 1);
  // Set before any subcommand is added, which inherits them: every default shows in --help, and
  // the global options (-v, --quiet, --log-format) are taken after the subcommand too.
  app.option_defaults()->always_capture_default();
  app.fallthrough();
  showme::ProgramOptions program;
  showme::add_program_options(app, "showme", program);

  showme::cli::Action action;
  showme::cli::add_run_command(app, action);
  showme::cli::add_analyze_command(app, action);
  showme::cli::add_report_command(app, action);
  showme::cli::add_bench_command(app, action);
  showme::cli::add_generate_command(app, action);
  showme::cli::add_eval_command(app, action);
  showme::cli::add_perceive_command(app, action);
  showme::cli::add_calibrate_command(app, action);
  showme::cli::add_markers_command(app, action);
  showme::cli::add_check_command(app, action);
  showme::cli::add_dds_check_command(app, action);
  showme::cli::add_echo_command(app, action);
  showme::cli::add_topics_command(app, action);
  showme::cli::add_export_command(app, action);
  showme::cli::add_help_command(app, action);

  if (const auto status = showme::parse_command_line(app, "showme", argc, argv)) return *status;
  if (!action) {
    fmt::print("{}", app.help());
    return EXIT_SUCCESS;
  }
  return showme::run_program("showme", program, action);
}
