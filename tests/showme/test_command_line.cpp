// The conventions of the `showme` command line, on the real binary: the help of every command
// shows every default, a usage error exits 2 pointing at the right help, `showme help X` prints
// X's help, and -v is taken before or after the subcommand; the services follow the same rules.
#include <gtest/gtest.h>

#include <chrono>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "command_runner.hpp"

namespace showme {
namespace {

using testing::CommandResult;
using testing::run_command;

constexpr std::chrono::seconds kTimeout{60};

CommandResult showme(const std::vector<std::string>& arguments) {
  return run_command(SHOWME_BINARY, arguments, kTimeout);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The names listed under "Subcommands:" in a help text.
std::vector<std::string> subcommands_in(const std::string& help) {
  std::vector<std::string> names;
  bool in_section = false;
  for (const auto& line : lines_of(help)) {
    if (line == "Subcommands:") {
      in_section = true;
    } else if (in_section && line.starts_with("  ") && line.size() > 2 && line[2] != ' ') {
      names.push_back(line.substr(2, line.find(' ', 2) - 2));
    } else if (in_section && !line.starts_with("  ")) {
      in_section = false;
    }
  }
  return names;
}

// One entry of the "Options:" section: its first line and the lines continuing it.
std::vector<std::string> option_entries(const std::string& help) {
  std::vector<std::string> entries;
  bool in_section = false;
  for (const auto& line : lines_of(help)) {
    if (line.ends_with(":") && !line.starts_with(" ")) {
      in_section = line == "Options:";
    } else if (in_section && line.starts_with("  -")) {
      entries.push_back(line);
    } else if (in_section && line.starts_with("    ") && !entries.empty()) {
      entries.back() += " " + line;
    }
  }
  return entries;
}

// "--frames UINT:POSITIVE=1800 ...": the option takes a value when its names are followed by a
// type name in capitals (CLI11's TEXT, INT, UINT, FLOAT, ENUM, with a ':' and a check after it).
bool takes_value(const std::string& entry) {
  static const std::regex kValueOption(R"(^  (-\w,)?--[\w-]+(,[-\w]+)* (TEXT|INT|UINT|FLOAT|ENUM|BOOLEAN)\b)");
  return std::regex_search(entry, kValueOption);
}

std::vector<std::vector<std::string>> every_command() {
  std::vector<std::vector<std::string>> commands{{}};
  for (std::size_t i = 0; i < commands.size(); ++i) {
    std::vector<std::string> help_of{"help"};
    help_of.insert(help_of.end(), commands[i].begin(), commands[i].end());
    const CommandResult result = showme(help_of);
    EXPECT_EQ(result.exit_status, 0) << result.standard_error;
    for (const auto& name : subcommands_in(result.standard_output)) {
      auto path = commands[i];
      path.push_back(name);
      commands.push_back(path);
    }
  }
  return commands;
}

// The entries of a help text whose value takes a default but shows none (checked: how many were looked at).
std::vector<std::string> entries_without_default(const std::string& help, std::size_t& checked) {
  std::vector<std::string> missing;
  for (const auto& entry : option_entries(help)) {
    if (!takes_value(entry) || contains(entry, "REQUIRED")) continue;
    ++checked;
    // "--frames UINT:POSITIVE=1800": CLI11 shows a default after '=' in the type. An option
    // without one is either described with its default, required in some cases, an alternative
    // to another (Excludes, Needs), an optional input file or directory, or an extra output.
    const std::string names_and_type = entry.substr(0, entry.find("  ", 2));
    const bool shown = contains(names_and_type, "=") || contains(entry, "default") ||
                       contains(entry, "required without") || contains(entry, "Excludes:") ||
                       contains(entry, "Needs:") || contains(entry, ":FILE") || contains(entry, ":DIR") ||
                       std::regex_search(entry, std::regex(R"(\s{2,}Also )"));
    if (!shown) missing.push_back(entry);
  }
  return missing;
}

TEST(CommandLine, EveryOptionalValueShowsItsDefault) {
  const auto commands = every_command();
  ASSERT_GT(commands.size(), 15U) << "the walk found too few commands";
  std::size_t checked = 0;
  for (const auto& path : commands) {
    std::vector<std::string> arguments = path;
    arguments.push_back("--help");
    const CommandResult result = showme(arguments);
    ASSERT_EQ(result.exit_status, 0) << result.standard_error;
    for (const auto& entry : entries_without_default(result.standard_output, checked)) {
      ADD_FAILURE() << "showme " << ::testing::PrintToString(path) << ": no default shown in\n" << entry;
    }
  }
  EXPECT_GT(checked, 50U);
}

// The services follow the same conventions: every default shown, --quiet and --log-format, and
// a usage error exits 2 pointing at the program's help.
TEST(CommandLine, ServiceProgramsFollowTheSameConventions) {
  const std::vector<std::pair<std::string, std::string>> services{{"showme-perception", SHOWME_PERCEPTION_BINARY},
                                                                  {"showme-analysis", SHOWME_ANALYSIS_BINARY},
                                                                  {"showme-planner", SHOWME_PLANNER_BINARY},
                                                                  {"showme-controller", SHOWME_CONTROLLER_BINARY},
                                                                  {"showme-executive", SHOWME_EXECUTIVE_BINARY}};
  for (const auto& [name, binary] : services) {
    const CommandResult help = run_command(binary, {"--help"}, kTimeout);
    ASSERT_EQ(help.exit_status, 0) << name << ": " << help.standard_error;
    std::size_t checked = 0;
    for (const auto& entry : entries_without_default(help.standard_output, checked)) {
      ADD_FAILURE() << name << ": no default shown in\n" << entry;
    }
    EXPECT_GT(checked, 0U) << name;
    EXPECT_TRUE(contains(help.standard_output, "--quiet")) << name;
    EXPECT_TRUE(contains(help.standard_output, "--log-format")) << name;

    const CommandResult unknown = run_command(binary, {"--no-such-option"}, kTimeout);
    EXPECT_EQ(unknown.exit_status, 2) << name << ": " << unknown.standard_error;
    EXPECT_TRUE(contains(unknown.standard_error, "see `" + name + " --help`")) << unknown.standard_error;
  }
}

TEST(CommandLine, PerceiveGenerateAndEvalSayHowProgressIsShown) {
  for (const char* command : {"perceive", "generate", "eval", "run", "analyze", "report"}) {
    const CommandResult result = showme({command, "--help"});
    EXPECT_TRUE(contains(result.standard_output, "Progress: one line")) << command << ":\n" << result.standard_output;
  }
  for (const char* bench : {"analysis", "perception", "planner", "planner-load", "soak", "dds", "report"}) {
    const CommandResult result = showme({"bench", bench, "--help"});
    EXPECT_TRUE(contains(result.standard_output, "Progress: one line")) << bench << ":\n" << result.standard_output;
  }
  EXPECT_TRUE(contains(showme({"--help"}).standard_output, "--quiet"));
  EXPECT_TRUE(contains(showme({"--help"}).standard_output, "--log-format"));
}

TEST(CommandLine, AUsageErrorExits2AndPointsAtTheCommandsHelp) {
  const CommandResult unknown = showme({"run", "--no-such-option"});
  EXPECT_EQ(unknown.exit_status, 2);
  EXPECT_TRUE(contains(unknown.standard_error, "see `showme run --help`")) << unknown.standard_error;

  const CommandResult missing = showme({"bench", "planner"});
  EXPECT_EQ(missing.exit_status, 2);
  EXPECT_TRUE(contains(missing.standard_error, "--problems")) << missing.standard_error;
  EXPECT_TRUE(contains(missing.standard_error, "see `showme bench planner --help`")) << missing.standard_error;
  // Another robot's links and limits only come with its URDF.
  const CommandResult tip_alone = showme({"bench", "planner", "--problems", ".", "--tip-link", "panda_hand"});
  EXPECT_EQ(tip_alone.exit_status, 2);
  EXPECT_TRUE(contains(tip_alone.standard_error, "--tip-link requires --urdf")) << tip_alone.standard_error;

  const CommandResult no_file =
      showme({"analyze", "--poses", "/no/such/poses.csv", "--scene", "/no/scene.yaml", "--out", "/tmp/unused"});
  EXPECT_EQ(no_file.exit_status, 2);
  EXPECT_TRUE(contains(no_file.standard_error, "/no/such/poses.csv")) << no_file.standard_error;

  const CommandResult top = showme({"no-such-command"});
  EXPECT_EQ(top.exit_status, 2);
  EXPECT_TRUE(contains(top.standard_error, "see `showme --help`")) << top.standard_error;
}

TEST(CommandLine, HelpPrintsTheHelpOfACommandOrSubcommand) {
  const CommandResult run = showme({"help", "run"});
  EXPECT_EQ(run.exit_status, 0);
  EXPECT_EQ(run.standard_output, showme({"run", "--help"}).standard_output);
  const CommandResult planner = showme({"help", "bench", "planner"});
  EXPECT_EQ(planner.exit_status, 0);
  EXPECT_TRUE(contains(planner.standard_output, "--time-limit")) << planner.standard_output;
  const CommandResult unknown = showme({"help", "no-such-command"});
  EXPECT_EQ(unknown.exit_status, 2);
  EXPECT_TRUE(contains(unknown.standard_error, "no-such-command")) << unknown.standard_error;
}

TEST(CommandLine, VerboseIsTakenBeforeOrAfterTheSubcommand) {
  for (const auto& arguments : std::vector<std::vector<std::string>>{{"-v", "help", "run"}, {"help", "run", "-v"}}) {
    const CommandResult result = showme(arguments);
    EXPECT_EQ(result.exit_status, 0) << result.standard_error;
  }
  const CommandResult after = showme({"dds-check", "--timeout", "0", "-v"});
  EXPECT_EQ(after.exit_status, 2) << "a bad value is still a usage error";
  EXPECT_TRUE(contains(after.standard_error, "see `showme dds-check --help`")) << after.standard_error;
}

}  // namespace
}  // namespace showme
