// End-to-end tests of `showme analyze` (docs/formats.md), run as the real binary: what it prints on which
// stream, its exit status, and the files it leaves — complete outputs on success, nothing at all on
// bad input (no output directory, no staging directory beside it, earlier outputs untouched).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "command_runner.hpp"

namespace {

namespace fs = std::filesystem;
using showme::testing::CommandResult;
using showme::testing::run_command;

const fs::path kShowme{SHOWME_BINARY};
const fs::path kGoldenDirectory{SHOWME_GOLDEN_DIR};
// Generous: the analysis takes well under a second, but CI machines run many tests at once.
constexpr std::chrono::seconds kCommandTimeout{120};
constexpr double kGoldenTolerance = 1e-9;
constexpr int kDemonstrationFrames = 210;
const std::vector<std::string> kOutputFiles{"segmentation.json", "task.xml", "scene_graphs.jsonl", "signals.csv"};

const char* const kScene =
    "hands: [hand]\n"
    "objects:\n"
    "  - {name: cup, size: [0.08, 0.08, 0.10]}\n"
    "  - {name: tray, size: [0.30, 0.20, 0.02]}\n";

// ---------------------------------------------------------------------------------------------
// A scripted pose stream, so the bad-input tests can break one known line of an input that is
// otherwise accepted (SucceedsOnTheUnbrokenInputs proves it is).

struct Position {
  double x, y, z;
};

Position lerp(const Position& from, const Position& to, double t) {
  return {from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t, from.z + (to.z - from.z) * t};
}

std::string format_double(double value) {
  std::ostringstream text;
  text << std::setprecision(17) << value;
  return text.str();
}

// The file's lines, so that lines[i] is line i + 1: a comment, the header, then frame by frame
// hand, cup, tray. With `manipulation` the hand reaches the cup, carries it 0.32 m and leaves it
// (one activity); without, the hand never comes near anything (nothing to program).
std::vector<std::string> demonstration_lines(bool manipulation = true) {
  Position hand{0.35, -0.25, 0.08};
  Position cup{0.0, 0.0, 0.0};
  const Position tray{-0.4, 0.5, 0.0};
  std::vector<std::tuple<Position, Position>> frames{{hand, cup}};
  const auto hold = [&](int count) {
    for (int i = 0; i < count; ++i) frames.emplace_back(hand, cup);
  };
  const auto move = [&](int count, Position hand_to, std::optional<Position> cup_to) {
    const Position hand_from = hand;
    const Position cup_from = cup;
    for (int i = 1; i <= count; ++i) {
      const double t = static_cast<double>(i) / count;
      hand = lerp(hand_from, hand_to, t);
      if (cup_to) cup = lerp(cup_from, *cup_to, t);
      frames.emplace_back(hand, cup);
    }
  };
  if (manipulation) {
    hold(29);
    move(30, {0.0, 0.0, 0.08}, std::nullopt);
    hold(10);
    move(60, {0.30, 0.10, 0.08}, Position{0.30, 0.10, 0.0});
    hold(10);
    move(30, {0.65, -0.15, 0.08}, std::nullopt);
    hold(40);
  } else {
    hold(kDemonstrationFrames - 1);
  }

  std::vector<std::string> lines{"# scripted demonstration: the hand carries the cup",
                                 "frame,time_s,element,x,y,z,qx,qy,qz,qw"};
  for (std::size_t frame = 0; frame < frames.size(); ++frame) {
    const auto& [hand_at, cup_at] = frames[frame];
    for (const auto& [name, at] : {std::pair{"hand", hand_at}, std::pair{"cup", cup_at}, std::pair{"tray", tray}}) {
      lines.push_back(std::to_string(frame) + "," + format_double(static_cast<double>(frame) / 30.0) + "," + name +
                      "," + format_double(at.x) + "," + format_double(at.y) + "," + format_double(at.z) + ",0,0,0,1");
    }
  }
  return lines;
}

// The 1-based line number of the row of `element` in `frame` of demonstration_lines().
std::size_t line_of(int frame, const std::string& element) {
  const int column = element == "hand" ? 0 : element == "cup" ? 1 : 2;
  return 3 + static_cast<std::size_t>(frame) * 3 + static_cast<std::size_t>(column);
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    fields.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return fields;
    start = end + 1;
  }
}

// Field `column` of a CSV row, replaced.
std::string with_field(const std::string& row, std::size_t column, const std::string& value) {
  auto fields = split(row, ',');
  fields.at(column) = value;
  std::string joined;
  for (std::size_t i = 0; i < fields.size(); ++i) joined += (i == 0 ? "" : ",") + fields[i];
  return joined;
}

std::string read_text(const fs::path& path) {
  std::ifstream input(path, std::ios::binary);
  std::stringstream text;
  text << input.rdbuf();
  return text.str();
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// Lines of `text`, a missing final newline tolerated.
std::vector<std::string> lines_of(const std::string& text) {
  if (text.empty()) return {};
  auto lines = split(text, '\n');
  if (lines.back().empty()) lines.pop_back();
  return lines;
}

// True when `message` gives line `line` of `file_name`, as "name:LINE" or "line LINE" (not LINE0).
bool mentions_line(const std::string& message, const std::string& file_name, std::size_t line) {
  const auto followed_by_number = [&](const std::string& prefix) {
    const std::string wanted = prefix + std::to_string(line);
    for (std::size_t at = message.find(wanted); at != std::string::npos; at = message.find(wanted, at + 1)) {
      const std::size_t after = at + wanted.size();
      if (after == message.size() || std::isdigit(static_cast<unsigned char>(message[after])) == 0) return true;
    }
    return false;
  };
  return followed_by_number(file_name + ":") || followed_by_number("line ");
}

std::string describe(const CommandResult& result) {
  return "exit status " + std::to_string(result.exit_status) + "\n--- stderr ---\n" + result.standard_error +
         "--- stdout ---\n" + result.standard_output;
}

// What a rejection of bad input must say (docs/formats.md): "one clear line on stderr naming the file, line
// and problem".
struct Rejection {
  std::string file_name;
  std::optional<std::size_t> line;
  // The problem is named when the line holds any of these (case-insensitive).
  std::vector<std::string> problem_words;
};

void expect_rejection(const CommandResult& result, const Rejection& expected) {
  EXPECT_NE(result.exit_status, 0) << describe(result);
  // A signal or a timeout is a crash, not a rejection.
  EXPECT_LT(result.exit_status, 128) << describe(result);
  auto lines = lines_of(result.standard_error);
  // A usage error (status 2: a path that does not exist) adds where to read the command's help.
  if (result.exit_status == 2 && lines.size() == 2 && lines[1] == "see `showme analyze --help`") lines.pop_back();
  ASSERT_EQ(lines.size(), 1U) << "stderr must hold exactly one line\n" << describe(result);
  const std::string& message = lines.front();
  EXPECT_NE(message.find(expected.file_name), std::string::npos)
      << "does not name " << expected.file_name << ": " << message;
  if (expected.line) {
    EXPECT_TRUE(mentions_line(message, expected.file_name, *expected.line))
        << "does not give line " << *expected.line << ": " << message;
  }
  if (!expected.problem_words.empty()) {
    const std::string lower = lowercase(message);
    const bool named =
        std::any_of(expected.problem_words.begin(), expected.problem_words.end(),
                    [&](const std::string& word) { return lower.find(lowercase(word)) != std::string::npos; });
    std::string words;
    for (const auto& word : expected.problem_words) words += " '" + word + "'";
    EXPECT_TRUE(named) << "names none of" << words << ": " << message;
  }
}

// ---------------------------------------------------------------------------------------------

class AnalyzeCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    for (int attempt = 0; attempt < 100 && directory_.empty(); ++attempt) {
      const fs::path candidate = fs::temp_directory_path() /
                                 ("showme-analyze-test-" + std::to_string(getpid()) + "-" + std::to_string(random()));
      if (fs::create_directory(candidate)) directory_ = candidate;
    }
    ASSERT_FALSE(directory_.empty()) << "cannot create a temporary directory";
    poses_ = write("poses.csv", join_lines(demonstration_lines()));
    scene_ = write("scene.yaml", kScene);
    out_ = directory_ / "out";
  }

  void TearDown() override {
    std::error_code ignored;
    if (!directory_.empty()) fs::remove_all(directory_, ignored);
  }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = directory_ / name;
    std::ofstream output(path, std::ios::binary);
    output << text;
    output.close();
    EXPECT_TRUE(output) << "cannot write " << path;
    return path;
  }

  void write_poses(const std::vector<std::string>& lines) const { (void)write("poses.csv", join_lines(lines)); }

  [[nodiscard]] CommandResult analyze(const std::vector<std::string>& extra = {}) const {
    return analyze(poses_, scene_, out_, extra);
  }

  [[nodiscard]] static CommandResult analyze(const fs::path& poses, const fs::path& scene, const fs::path& out,
                                             const std::vector<std::string>& extra = {}) {
    std::vector<std::string> arguments{"analyze",      "--poses", poses.string(), "--scene",
                                       scene.string(), "--out",   out.string()};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return run_command(kShowme.string(), arguments, kCommandTimeout);
  }

  // Names in the test's directory, hidden ones included: a staging directory would show here.
  [[nodiscard]] std::set<std::string> entries() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(directory_)) names.insert(entry.path().filename().string());
    return names;
  }

  // A run that must be rejected: `expected` on stderr, and no trace of it on disk.
  void expect_rejected_without_outputs(const std::vector<std::string>& extra, const Rejection& expected) const {
    const auto before = entries();
    const auto result = analyze(extra);
    expect_rejection(result, expected);
    EXPECT_FALSE(fs::exists(out_)) << "output directory written for rejected input";
    expect_entries_unchanged(before);
  }

  void expect_entries_unchanged(const std::set<std::string>& before) const {
    const auto after = entries();
    for (const auto& name : after) {
      EXPECT_TRUE(before.count(name) == 1) << "left behind: " << (directory_ / name);
    }
    for (const auto& name : before) EXPECT_TRUE(after.count(name) == 1) << "removed: " << (directory_ / name);
  }

  fs::path directory_;
  fs::path poses_;
  fs::path scene_;
  fs::path out_;
};

// The control for every rejection below: the unbroken inputs are accepted.
TEST_F(AnalyzeCommandTest, SucceedsOnTheUnbrokenInputs) {
  const auto result = analyze();
  ASSERT_EQ(result.exit_status, 0) << describe(result);
  for (const auto& name : kOutputFiles) EXPECT_TRUE(fs::is_regular_file(out_ / name)) << name;
  // Only the output directory is new: the staging directory is gone.
  EXPECT_EQ(entries(), (std::set<std::string>{"poses.csv", "scene.yaml", "out"}));
}

// ---------------------------------------------------------------------------------------------
// Bad input (docs/formats.md): non-zero exit, one line on stderr naming file, line and problem, no outputs.

TEST_F(AnalyzeCommandTest, RejectsHeaderWithMissingColumn) {
  auto lines = demonstration_lines();
  lines[1] = "frame,time_s,element,x,y,z,qx,qy,qz";
  write_poses(lines);
  expect_rejected_without_outputs({}, {"poses.csv", 2, {"qw"}});
}

TEST_F(AnalyzeCommandTest, RejectsRowWithMissingField) {
  auto lines = demonstration_lines();
  const auto line = line_of(40, "cup");
  lines[line - 1] = lines[line - 1].substr(0, lines[line - 1].rfind(','));
  write_poses(lines);
  expect_rejected_without_outputs({}, {"poses.csv", line, {"field", "column"}});
}

TEST_F(AnalyzeCommandTest, RejectsNonNumericField) {
  auto lines = demonstration_lines();
  const auto line = line_of(57, "hand");
  lines[line - 1] = with_field(lines[line - 1], 3, "0.1abc");
  write_poses(lines);
  expect_rejected_without_outputs({}, {"poses.csv", line, {"0.1abc"}});
}

TEST_F(AnalyzeCommandTest, RejectsNaN) {
  auto lines = demonstration_lines();
  const auto line = line_of(63, "tray");
  lines[line - 1] = with_field(lines[line - 1], 4, "nan");
  write_poses(lines);
  expect_rejected_without_outputs({}, {"poses.csv", line, {"nan", "finite"}});
}

TEST_F(AnalyzeCommandTest, RejectsNonUnitQuaternion) {
  auto lines = demonstration_lines();
  const auto line = line_of(91, "cup");
  lines[line - 1] = with_field(lines[line - 1], 9, "0.5");
  write_poses(lines);
  expect_rejected_without_outputs({}, {"poses.csv", line, {"quaternion"}});
}

TEST_F(AnalyzeCommandTest, RejectsFramesOutOfOrder) {
  auto lines = demonstration_lines();
  // Frame 100's cup row moved after frame 101's rows: the first row that goes back in time is it.
  const auto moved = line_of(100, "cup");
  const std::string row = lines[moved - 1];
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(moved - 1));
  // One row earlier gone, frame 101's last row is now line line_of(101, "tray") - 1; the moved
  // row follows it.
  const auto line = line_of(101, "tray");
  lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(line - 1), row);
  write_poses(lines);
  expect_rejected_without_outputs({}, {"poses.csv", line, {"order"}});
}

TEST_F(AnalyzeCommandTest, RejectsEmptyPoseFile) {
  write_poses({});
  expect_rejected_without_outputs({}, {"poses.csv", std::nullopt, {"empty", "header", "no rows"}});
}

TEST_F(AnalyzeCommandTest, RejectsMissingPoseFile) {
  poses_ = directory_ / "missing.csv";
  expect_rejected_without_outputs({}, {"missing.csv", std::nullopt, {"exist", "open", "no such", "not found"}});
}

TEST_F(AnalyzeCommandTest, RejectsSceneWithoutHands) {
  (void)write("scene.yaml", "# no hands\nobjects: [cup, tray]\n");
  expect_rejected_without_outputs({}, {"scene.yaml", std::nullopt, {"hand"}});
}

TEST_F(AnalyzeCommandTest, RejectsMalformedSceneYaml) {
  // Line 3 is indented under a flow sequence: a YAML syntax error on that line.
  (void)write("scene.yaml", "hands: [hand]\nobjects: [cup, tray]\n  box: 3\n");
  expect_rejected_without_outputs({}, {"scene.yaml", 3, {}});
}

TEST_F(AnalyzeCommandTest, RejectsMalformedConfig) {
  // Line 2 is indented under a scalar value: a YAML syntax error on that line.
  const auto config = write("config.yaml", "quantum: 0.02\n  max_gap: 3\n");
  expect_rejected_without_outputs({"--config", config.string()}, {"config.yaml", 2, {}});
}

TEST_F(AnalyzeCommandTest, RejectsUnknownConfigParameter) {
  const auto config = write("config.yaml", "# overrides\nquantum: 0.02\nno_such_parameter: 1\n");
  expect_rejected_without_outputs({"--config", config.string()}, {"config.yaml", 3, {"no_such_parameter"}});
}

TEST_F(AnalyzeCommandTest, RejectsDemonstrationWithoutManipulation) {
  write_poses(demonstration_lines(false));
  expect_rejected_without_outputs({}, {"poses.csv", std::nullopt, {}});
}

// The writer's own failure path: the staging directory is created and filled before the target
// turns out unusable, and must still vanish.
TEST_F(AnalyzeCommandTest, LeavesNoStagingWhenTheOutputPathIsAFile) {
  out_ = write("analysis-output", "not a directory\n");
  const auto before = entries();
  const auto result = analyze();
  expect_rejection(result, {"analysis-output", std::nullopt, {}});
  EXPECT_EQ(read_text(out_), "not a directory\n");
  expect_entries_unchanged(before);
}

// ---------------------------------------------------------------------------------------------
// Elements of the pose stream that the scene does not list (docs/formats.md: ignored with a warning).

class AnalyzeUnknownElementTest : public AnalyzeCommandTest {
 protected:
  void SetUp() override {
    AnalyzeCommandTest::SetUp();
    auto lines = demonstration_lines();
    // A "ghost" row closes frames 5 to 9; the first of them is line `first_ghost_line_`.
    for (int frame = 9; frame >= 5; --frame) {
      const auto after = line_of(frame, "tray");
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(after),
                   std::to_string(frame) + "," + format_double(frame / 30.0) + ",ghost,0.1,0.1,0,0,0,0,1");
    }
    first_ghost_line_ = line_of(5, "tray") + 1;
    write_poses(lines);
  }

  std::size_t first_ghost_line_{0};
};

TEST_F(AnalyzeUnknownElementTest, IsIgnoredWithAWarning) {
  const auto result = analyze();
  ASSERT_EQ(result.exit_status, 0) << describe(result);
  EXPECT_NE(result.standard_error.find("ghost"), std::string::npos) << "no warning on stderr naming 'ghost'\n"
                                                                    << describe(result);
  for (const auto& name : kOutputFiles) EXPECT_TRUE(fs::is_regular_file(out_ / name)) << name;
  const auto segmentation = nlohmann::json::parse(read_text(out_ / "segmentation.json"));
  ASSERT_TRUE(segmentation.contains("ignored_elements")) << segmentation.dump(2);
  EXPECT_EQ(segmentation["ignored_elements"], nlohmann::json::array({"ghost"}));
  // Ignored means ignored: it is in no pair of signals.csv.
  for (const auto& line : lines_of(read_text(out_ / "signals.csv"))) {
    if (line.empty() || line.front() == '#') continue;
    const auto fields = split(line, ',');
    ASSERT_GE(fields.size(), 3U) << line;
    EXPECT_NE(fields[1], "ghost") << line;
    EXPECT_NE(fields[2], "ghost") << line;
  }
}

TEST_F(AnalyzeUnknownElementTest, IsRejectedWithStrict) {
  expect_rejected_without_outputs({"--strict"}, {"poses.csv", std::nullopt, {"ghost"}});
}

// Apart from the test above: the element has a line, and docs/formats.md wants it named.
TEST_F(AnalyzeUnknownElementTest, IsRejectedWithStrictNamingItsLine) {
  expect_rejected_without_outputs({"--strict"}, {"poses.csv", first_ghost_line_, {"ghost"}});
}

// ---------------------------------------------------------------------------------------------
// A failing run must not touch the outputs of an earlier successful one.

TEST_F(AnalyzeCommandTest, FailingRunLeavesEarlierOutputsUnchanged) {
  const auto first = analyze();
  ASSERT_EQ(first.exit_status, 0) << describe(first);
  std::map<std::string, std::string> earlier;
  for (const auto& entry : fs::directory_iterator(out_))
    earlier[entry.path().filename().string()] = read_text(entry.path());
  ASSERT_EQ(earlier.size(), kOutputFiles.size());

  auto broken_quaternion = demonstration_lines();
  const auto line = line_of(120, "hand");
  broken_quaternion[line - 1] = with_field(broken_quaternion[line - 1], 6, "0.9");
  const auto bad_poses = write("bad_poses.csv", join_lines(broken_quaternion));
  const auto no_manipulation = write("idle_poses.csv", join_lines(demonstration_lines(false)));
  const auto ghost = write("ghost_poses.csv", join_lines(demonstration_lines()) + "209,7.0,ghost,0,0,0,0,0,0,1\n");
  const auto bad_config = write("bad_config.yaml", "window_size: [40\n");
  const auto no_hands = write("no_hands.yaml", "objects: [cup, tray]\n");

  const struct {
    const char* what;
    fs::path poses;
    fs::path scene;
    std::vector<std::string> extra;
  } kFailures[] = {
      {"non-unit quaternion", bad_poses, scene_, {}},
      {"no manipulation", no_manipulation, scene_, {}},
      {"unknown element with --strict", ghost, scene_, {"--strict"}},
      {"malformed --config", poses_, scene_, {"--config", bad_config.string()}},
      {"scene without hands", poses_, no_hands, {}},
      {"missing pose file", directory_ / "missing.csv", scene_, {}},
  };
  for (const auto& failure : kFailures) {
    SCOPED_TRACE(failure.what);
    const auto before = entries();
    const auto result = analyze(failure.poses, failure.scene, out_, failure.extra);
    EXPECT_NE(result.exit_status, 0) << describe(result);
    std::map<std::string, std::string> now;
    for (const auto& entry : fs::directory_iterator(out_))
      now[entry.path().filename().string()] = read_text(entry.path());
    EXPECT_TRUE(now == earlier) << "the earlier outputs changed";
    expect_entries_unchanged(before);
  }
}

// ---------------------------------------------------------------------------------------------
// Golden values (docs/algorithm.md, "Measures", through the command): signals.csv equals shared/golden/signals.csv.

using SignalKey = std::tuple<std::int64_t, std::string, std::string>;
struct SignalValues {
  double d_avg;
  double mi;
  std::optional<double> h_d;
};

std::optional<double> parse_double(const std::string& field) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || error != std::errc() || end != field.data() + field.size()) return std::nullopt;
  return value;
}

// Rows of a signals.csv by (frame, a, b); `#` lines and the header dropped.
std::map<SignalKey, SignalValues> read_signals(const fs::path& path) {
  std::map<SignalKey, SignalValues> rows;
  bool header_seen = false;
  for (auto line : lines_of(read_text(path))) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    if (!header_seen) {
      EXPECT_EQ(line, "frame,a,b,d_avg,mi,h_d") << path;
      header_seen = true;
      continue;
    }
    const auto fields = split(line, ',');
    if (fields.size() != 6) {
      ADD_FAILURE() << path << ": not 6 fields: " << line;
      continue;
    }
    std::int64_t frame = 0;
    const auto [end, error] = std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), frame);
    const auto d_avg = parse_double(fields[3]);
    const auto mi = parse_double(fields[4]);
    const auto h_d = fields[5].empty() ? std::nullopt : parse_double(fields[5]);
    if (error != std::errc() || end != fields[0].data() + fields[0].size() || !d_avg || !mi ||
        (!fields[5].empty() && !h_d)) {
      ADD_FAILURE() << path << ": unreadable row: " << line;
      continue;
    }
    const bool inserted = rows.emplace(SignalKey{frame, fields[1], fields[2]}, SignalValues{*d_avg, *mi, h_d}).second;
    EXPECT_TRUE(inserted) << path << ": row twice: " << line;
  }
  EXPECT_TRUE(header_seen) << path << ": no header";
  return rows;
}

std::string key_text(const SignalKey& key) {
  return std::to_string(std::get<0>(key)) + "," + std::get<1>(key) + "," + std::get<2>(key);
}

TEST_F(AnalyzeCommandTest, GoldenSignals) {
  if (!fs::is_regular_file(kGoldenDirectory / "poses.csv")) GTEST_SKIP() << "no golden files in " << kGoldenDirectory;
  const auto result = analyze(kGoldenDirectory / "poses.csv", kGoldenDirectory / "scene.yaml", out_);
  ASSERT_EQ(result.exit_status, 0) << describe(result);
  const auto golden = read_signals(kGoldenDirectory / "signals.csv");
  const auto actual = read_signals(out_ / "signals.csv");
  ASSERT_FALSE(golden.empty());

  // Reported one by one up to a point: a systematic error would otherwise flood the log.
  constexpr int kMaximumReported = 20;
  int reported = 0;
  const auto report = [&reported] { return ++reported <= kMaximumReported; };
  for (const auto& [key, expected] : golden) {
    const auto found = actual.find(key);
    if (found == actual.end()) {
      if (report()) ADD_FAILURE() << "missing row " << key_text(key);
      continue;
    }
    const auto& got = found->second;
    const auto differs = [](double a, double b) { return !(std::abs(a - b) <= kGoldenTolerance); };
    const bool h_d_differs =
        expected.h_d.has_value() != got.h_d.has_value() || (expected.h_d && differs(*expected.h_d, *got.h_d));
    if ((differs(expected.d_avg, got.d_avg) || differs(expected.mi, got.mi) || h_d_differs) && report()) {
      const auto text = [](const std::optional<double>& v) { return v ? format_double(*v) : std::string("(absent)"); };
      ADD_FAILURE() << key_text(key) << ": d_avg " << format_double(got.d_avg) << " (golden "
                    << format_double(expected.d_avg) << "), mi " << format_double(got.mi) << " (golden "
                    << format_double(expected.mi) << "), h_d " << text(got.h_d) << " (golden " << text(expected.h_d)
                    << ")";
    }
  }
  for (const auto& [key, values] : actual) {
    if (golden.count(key) == 0 && report()) ADD_FAILURE() << "row not in the golden file: " << key_text(key);
  }
  EXPECT_LE(reported, kMaximumReported) << reported << " differences in all";
  EXPECT_EQ(actual.size(), golden.size());
}

// ---------------------------------------------------------------------------------------------
// The outputs are complete, in the shapes of docs/formats.md.

void expect_string(const nlohmann::json& object, const char* key, const std::string& where) {
  ASSERT_TRUE(object.contains(key)) << where << ": no '" << key << "' in " << object.dump();
  EXPECT_TRUE(object[key].is_string()) << where << ": '" << key << "' is not a string in " << object.dump();
}

void expect_frame(const nlohmann::json& object, const char* key, const std::string& where) {
  ASSERT_TRUE(object.contains(key)) << where << ": no '" << key << "' in " << object.dump();
  ASSERT_TRUE(object[key].is_number_integer()) << where << ": '" << key << "' is not a frame in " << object.dump();
  EXPECT_GE(object[key].get<std::int64_t>(), 0);
  EXPECT_LT(object[key].get<std::int64_t>(), kDemonstrationFrames);
}

void expect_unit_shape(const nlohmann::json& unit, const std::string& where) {
  ASSERT_TRUE(unit.is_object()) << where;
  expect_frame(unit, "start_frame", where);
  expect_frame(unit, "end_frame", where);
  expect_string(unit, "kind", where);
  if (unit.contains("kind") && unit["kind"].is_string()) {
    EXPECT_TRUE(unit["kind"] == "HO" || unit["kind"] == "HOO") << where << ": kind " << unit["kind"];
  }
  expect_string(unit, "object", where);
  ASSERT_TRUE(unit.contains("unity") && unit["unity"].is_array()) << where << ": " << unit.dump();
  for (const auto& member : unit["unity"]) EXPECT_TRUE(member.is_string()) << where << ": unity " << unit["unity"];
  ASSERT_TRUE(unit.contains("background")) << where << ": " << unit.dump();
  EXPECT_TRUE(unit["background"].is_string() || unit["background"].is_null()) << where << ": " << unit.dump();
  ASSERT_TRUE(unit.contains("oo")) << where << ": " << unit.dump();
  EXPECT_TRUE(unit["oo"].is_null() || unit["oo"] == "significant" || unit["oo"] == "temporary")
      << where << ": " << unit.dump();
  ASSERT_TRUE(unit.contains("complexity")) << where << ": " << unit.dump();
  EXPECT_TRUE(unit["complexity"].is_boolean()) << where << ": " << unit.dump();
}

void expect_primitive_shape(const nlohmann::json& primitive, const std::string& where) {
  ASSERT_TRUE(primitive.is_object()) << where;
  expect_string(primitive, "type", where);
  const std::string type = primitive.value("type", "");
  if (type == "move_to") {
    expect_string(primitive, "target", where);
    if (primitive.contains("object")) expect_string(primitive, "object", where);
  } else if (type == "grasp" || type == "release" || type == "move_away") {
    expect_string(primitive, "object", where);
  } else if (type == "move_pattern") {
    expect_string(primitive, "object", where);
    expect_string(primitive, "target", where);
  } else {
    ADD_FAILURE() << where << ": unknown primitive type in " << primitive.dump();
  }
  // docs/algorithm.md, "Behavior Tree": move_to embeds the demonstrated relative transform, move_away the release pose.
  if (type == "move_to" || type == "move_away") {
    EXPECT_TRUE(primitive.contains("relative_pose")) << where << ": no pose in " << primitive.dump();
  }
}

TEST_F(AnalyzeCommandTest, WritesCompleteSegmentation) {
  const auto result = analyze();
  ASSERT_EQ(result.exit_status, 0) << describe(result);
  nlohmann::json segmentation;
  ASSERT_NO_THROW(segmentation = nlohmann::json::parse(read_text(out_ / "segmentation.json")));
  ASSERT_TRUE(segmentation.is_object());
  ASSERT_TRUE(segmentation.contains("fps") && segmentation["fps"].is_number()) << segmentation.dump(2);
  EXPECT_DOUBLE_EQ(segmentation["fps"].get<double>(), 30.0);
  ASSERT_TRUE(segmentation.contains("frames") && segmentation["frames"].is_number_integer()) << segmentation.dump(2);
  EXPECT_EQ(segmentation["frames"].get<int>(), kDemonstrationFrames);
  ASSERT_TRUE(segmentation.contains("activities") && segmentation["activities"].is_array()) << segmentation.dump(2);
  ASSERT_EQ(segmentation["activities"].size(), 1U) << "the demonstration is one carry of the cup\n"
                                                   << segmentation.dump(2);

  const auto& activity = segmentation["activities"][0];
  expect_frame(activity, "start_frame", "activity");
  expect_frame(activity, "end_frame", "activity");
  EXPECT_LE(activity.value("start_frame", 0), activity.value("end_frame", -1));
  EXPECT_EQ(activity.value("hand", ""), "hand");
  EXPECT_EQ(activity.value("object", ""), "cup");
  ASSERT_TRUE(activity.contains("units") && activity["units"].is_array() && !activity["units"].empty())
      << activity.dump(2);
  for (std::size_t i = 0; i < activity["units"].size(); ++i) {
    const auto& unit = activity["units"][i];
    expect_unit_shape(unit, "unit " + std::to_string(i));
    EXPECT_GE(unit.value("start_frame", -1), activity.value("start_frame", 0)) << unit.dump();
    EXPECT_LE(unit.value("end_frame", kDemonstrationFrames), activity.value("end_frame", -1)) << unit.dump();
  }
  ASSERT_TRUE(activity.contains("primitives") && activity["primitives"].is_array()) << activity.dump(2);
  const auto& primitives = activity["primitives"];
  for (std::size_t i = 0; i < primitives.size(); ++i)
    expect_primitive_shape(primitives[i], "primitive " + std::to_string(i));
  // docs/algorithm.md, "Primitives": an HO that starts gives move_to(o), grasp(o); one that ends, release(o).
  ASSERT_GE(primitives.size(), 3U) << primitives.dump(2);
  EXPECT_EQ(primitives[0].value("type", ""), "move_to");
  EXPECT_EQ(primitives[0].value("target", ""), "cup");
  EXPECT_EQ(primitives[1].value("type", ""), "grasp");
  EXPECT_EQ(primitives[1].value("object", ""), "cup");
  EXPECT_EQ(primitives.back().value("type", ""), "release");
  EXPECT_EQ(primitives.back().value("object", ""), "cup");
}

TEST_F(AnalyzeCommandTest, WritesOneSceneGraphObjectPerLine) {
  const auto result = analyze();
  ASSERT_EQ(result.exit_status, 0) << describe(result);
  const std::string text = read_text(out_ / "scene_graphs.jsonl");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the last line is cut";
  const auto lines = lines_of(text);
  // The hand carries the cup for about 60 frames; each of them has a graph.
  EXPECT_GE(lines.size(), 30U);
  std::int64_t previous_frame = -1;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    SCOPED_TRACE("line " + std::to_string(i + 1));
    nlohmann::json graph;
    ASSERT_NO_THROW(graph = nlohmann::json::parse(lines[i])) << lines[i];
    ASSERT_TRUE(graph.is_object()) << lines[i];
    expect_frame(graph, "frame", "graph");
    const auto frame = graph.value("frame", std::int64_t{-1});
    EXPECT_GE(frame, previous_frame) << "graphs out of frame order";
    previous_frame = frame;
  }
}

std::size_t count_elements(const std::string& xml, const std::string& name) {
  std::size_t count = 0;
  const std::string open = "<" + name;
  for (std::size_t at = xml.find(open); at != std::string::npos; at = xml.find(open, at + 1)) {
    const std::size_t after = at + open.size();
    // <TreeNodesModel> but not <TreeNodesModelX>.
    if (after < xml.size() &&
        (xml[after] == '>' || xml[after] == '/' || std::isspace(static_cast<unsigned char>(xml[after])) != 0)) {
      ++count;
    }
  }
  return count;
}

TEST_F(AnalyzeCommandTest, WritesBehaviorTreeXml) {
  const auto result = analyze();
  ASSERT_EQ(result.exit_status, 0) << describe(result);
  const std::string xml = read_text(out_ / "task.xml");
  EXPECT_EQ(xml.rfind("<?xml", 0), 0U) << xml.substr(0, 200);
  EXPECT_NE(xml.find("<root BTCPP_format=\"4\""), std::string::npos) << xml.substr(0, 400);
  EXPECT_EQ(count_elements(xml, "TreeNodesModel"), 1U) << xml;
  // Complete, not cut: the root element is closed at the end.
  const auto last = xml.find_last_not_of(" \t\r\n");
  ASSERT_NE(last, std::string::npos);
  EXPECT_EQ(xml.substr(0, last + 1).substr(last + 1 - std::string("</root>").size()), "</root>");
}

TEST_F(AnalyzeCommandTest, WritesSignalsWithHeader) {
  const auto result = analyze();
  ASSERT_EQ(result.exit_status, 0) << describe(result);
  const auto rows = read_signals(out_ / "signals.csv");
  // 2 hand–object and 1 object–object pair, for every frame whose 40-frame window is complete.
  EXPECT_EQ(rows.size(), 3U * (kDemonstrationFrames - 39));
}

TEST_F(AnalyzeCommandTest, RerunReplacesOutputsAndKeepsTheUsersOtherFiles) {
  ASSERT_EQ(analyze().exit_status, 0);
  const auto notes = out_ / "notes.txt";
  { std::ofstream(notes) << "mine\n"; }
  const auto rerun = analyze({"--config", write("config.yaml", "epsilon_mi_bits: 0.07\n").string()});
  ASSERT_EQ(rerun.exit_status, 0) << describe(rerun);
  EXPECT_EQ(read_text(notes), "mine\n");
  EXPECT_NE(read_text(out_ / "segmentation.json").find("\"epsilon_mi_bits\": 0.07"), std::string::npos);
  EXPECT_EQ(entries(), (std::set<std::string>{"poses.csv", "scene.yaml", "config.yaml", "out"}));
}

}  // namespace
