// Acceptance test of the measures (docs/algorithm.md, "Measures"): the golden stream in
// shared/golden must give the golden signals.csv — the same rows, in the same order, each value
// within 1e-9.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "showme/infotheory/gap_filler.hpp"
#include "showme/infotheory/signal_computer.hpp"

namespace showme::infotheory {
namespace {

constexpr double kGoldenTolerance = 1e-9;

const std::filesystem::path kGoldenDirectory{SHOWME_GOLDEN_DIR};

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) {
    fields.push_back(field);
  }
  if (!line.empty() && line.back() == ',') {
    fields.emplace_back();
  }
  return fields;
}

// Data lines of a CSV with a header line and '#' comments, header dropped.
std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::vector<std::vector<std::string>> rows;
  std::string line;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (line.empty() || line.front() == '#') {
      continue;
    }
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    rows.push_back(split_csv(line));
  }
  return rows;
}

struct GoldenScene {
  std::vector<std::string> hands;
  std::vector<std::string> objects;
};

GoldenScene read_scene(const std::filesystem::path& path) {
  const YAML::Node scene = YAML::LoadFile(path.string());
  GoldenScene result;
  for (const auto& hand : scene["hands"]) {
    result.hands.push_back(hand.as<std::string>());
  }
  for (const auto& object : scene["objects"]) {
    result.objects.push_back(object["name"].as<std::string>());
  }
  return result;
}

// Tracks of the named elements, frame-indexed, before gap filling; other elements ignored.
std::map<std::string, Track> read_detections(const std::filesystem::path& path, const std::vector<std::string>& names) {
  std::map<std::string, Track> tracks;
  for (const std::string& name : names) {
    tracks[name];
  }
  std::size_t frames = 0;
  for (const auto& fields : read_csv(path)) {
    EXPECT_EQ(fields.size(), 10U);  // frame,time_s,element,x,y,z,qx,qy,qz,qw
    const auto frame = static_cast<std::size_t>(std::stoll(fields.at(0)));
    frames = std::max(frames, frame + 1);
    const auto track = tracks.find(fields.at(2));
    if (track == tracks.end()) {
      continue;
    }
    if (track->second.size() <= frame) {
      track->second.resize(frame + 1);
    }
    track->second[frame] = Pose{
        Eigen::Vector3d(std::stod(fields[3]), std::stod(fields[4]), std::stod(fields[5])),
        Eigen::Quaterniond(std::stod(fields[9]), std::stod(fields[6]), std::stod(fields[7]), std::stod(fields[8]))};
  }
  for (auto& [name, track] : tracks) {
    track.resize(frames);
  }
  return tracks;
}

class GoldenSignals : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(kGoldenDirectory)) {
      GTEST_SKIP() << "golden directory " << kGoldenDirectory << " not found (shared/ is expected beside the clone)";
    }
    const GoldenScene scene = read_scene(kGoldenDirectory / "scene.yaml");
    std::vector<std::string> names = scene.hands;
    names.insert(names.end(), scene.objects.begin(), scene.objects.end());
    std::map<std::string, Track> detections = read_detections(kGoldenDirectory / "poses.csv", names);
    const InformationParameters parameters;
    for (const std::string& hand : scene.hands) {
      hands_.push_back({hand, fill_gaps(detections[hand], parameters.max_gap)});
    }
    for (const std::string& object : scene.objects) {
      objects_.push_back({object, fill_gaps(detections[object], parameters.max_gap)});
    }
    golden_ = read_csv(kGoldenDirectory / "signals.csv");
  }

  void expect_matches_golden(const std::vector<SignalRow>& rows) const {
    ASSERT_FALSE(golden_.empty());
    ASSERT_EQ(rows.size(), golden_.size()) << "different number of rows";
    double max_difference = 0.0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& expected = golden_[i];
      ASSERT_EQ(expected.size(), 6U) << "golden row " << i;
      // The same rows in the same order (frame, then pair): what signals.csv must hold.
      ASSERT_EQ(rows[i].frame, std::stoll(expected[0])) << "row " << i;
      ASSERT_EQ(rows[i].a, expected[1]) << "row " << i;
      ASSERT_EQ(rows[i].b, expected[2]) << "row " << i;
      const double values[] = {rows[i].average_distance, rows[i].mutual_information_bits,
                               rows[i].distance_entropy_bits};
      const char* const columns[] = {"d_avg", "mi", "h_d"};
      for (std::size_t c = 0; c < 3; ++c) {
        ASSERT_FALSE(expected[3 + c].empty()) << columns[c] << " empty in golden row " << i;
        const double golden = std::stod(expected[3 + c]);
        EXPECT_NEAR(values[c], golden, kGoldenTolerance)
            << columns[c] << " at frame " << rows[i].frame << " " << rows[i].a << "," << rows[i].b;
        max_difference = std::max(max_difference, std::abs(values[c] - golden));
      }
    }
    std::cout << "[ golden   ] " << rows.size() << " rows, max |difference| " << max_difference << "\n";
  }

  std::vector<NamedTrack> hands_;
  std::vector<NamedTrack> objects_;
  std::vector<std::vector<std::string>> golden_;
};

TEST_F(GoldenSignals, StreamingComputationMatches) {
  expect_matches_golden(compute_signals(hands_, objects_, InformationParameters{}));
}

TEST_F(GoldenSignals, DirectComputationMatches) {
  expect_matches_golden(compute_signals_direct(hands_, objects_, InformationParameters{}));
}

TEST_F(GoldenSignals, GoldenStreamExercisesTheRules) {
  // Guards that the golden file still tests what it is meant to: non-zero MI and h_d, and a
  // gap longer than max_gap that removes windows.
  double largest_mi = 0.0;
  double largest_h_d = 0.0;
  for (const auto& row : golden_) {
    largest_mi = std::max(largest_mi, std::stod(row[4]));
    largest_h_d = std::max(largest_h_d, std::stod(row[5]));
  }
  EXPECT_GT(largest_mi, 0.5);
  EXPECT_GT(largest_h_d, 0.5);
  const auto box =
      std::find_if(objects_.begin(), objects_.end(), [](const NamedTrack& track) { return track.name == "box"; });
  ASSERT_NE(box, objects_.end());
  EXPECT_TRUE(std::any_of(box->track.begin(), box->track.end(), [](const auto& pose) { return !pose.has_value(); }));
}

}  // namespace
}  // namespace showme::infotheory
