// `showme help [COMMAND [SUBCOMMAND]]`: what `showme COMMAND SUBCOMMAND --help` prints.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "showme/core/program_command_line.hpp"

namespace showme::cli {

void add_help_command(CLI::App& app, Action& action) {
  auto path = std::make_shared<std::vector<std::string>>();
  CLI::App* command = app.add_subcommand("help", "Print the help of showme or of one of its commands");
  command->add_option("command", *path, "The command and subcommand, e.g. `run` or `bench planner`")->default_str("");
  command->callback([&app, &action, path] {
    const CLI::App* target = &app;
    std::string name = "showme";
    for (const auto& part : *path) {
      const CLI::App* next = nullptr;
      for (const CLI::App* candidate : target->get_subcommands({})) {
        if (candidate->get_name() == part) next = candidate;
      }
      if (next == nullptr) {
        throw CLI::ValidationError(fmt::format("'{}' is not a command of `{}`", part, name));
      }
      target = next;
      name += " " + part;
    }
    // The formatter itself: App::help() would print the help of `help`, the subcommand parsed.
    const std::string text = target->get_formatter()->make_help(target, name, CLI::AppFormatMode::Normal);
    action = [text] {
      std::fputs(text.c_str(), stdout);
      return EXIT_SUCCESS;
    };
  });
}

}  // namespace showme::cli
