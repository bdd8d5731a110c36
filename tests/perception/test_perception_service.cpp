// showme-perception across processes: a subscriber (this test, a real DDS participant on a
// private domain over loopback) receives every frame of a file replay in order, the counters show
// no loss, the last sample marks the end of the stream, and the poses are those `showme perceive`
// writes for the same video.
#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "child_process.hpp"
#include "command_runner.hpp"
#include "scripted_demonstration.hpp"
#include "showme/core/pose_stream.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/video_synthesis/demonstration_renderer.hpp"

namespace showme::testing {
namespace {

using namespace std::chrono_literals;

// A domain of its own per test process among 190-229, clear of the other service tests' (120-189).
dds_domainid_t private_domain() { return static_cast<dds_domainid_t>(190 + ::getpid() % 40); }

class PerceptionService : public ::testing::Test {
 protected:
  void SetUp() override {
    use_loopback_dds_configuration();
    dir_ = std::filesystem::temp_directory_path() / ("showme_perception_service_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    // A hand fetches a cup and carries it onto a tray (over the tray the cup's marker may be
    // covered by the hand, so frames differ in what they carry).
    ScriptedDemonstration script;
    script.place("hand", 0.45, -0.25, 0.08).place("cup", -0.15, 0.0).place("tray", 0.2, 0.1);
    script.wait(5).move_to({"hand"}, "hand", -0.15, 0.0, 25).move_to({"hand", "cup"}, "cup", 0.2, 0.1, 30).wait(5);
    const SceneDescription scene = scene_of({"hand"}, {"cup", "tray"});
    video_synthesis::RenderOptions options;
    video_ = video_synthesis::render_video(script.pose_stream(), scene, options, dir_ / "replay.mp4");
    frames_ = video_.frames;
  }
  void TearDown() override {
    EXPECT_TRUE(child_processes_of_this_process().empty()) << "a process started by the test is still running";
    std::filesystem::remove_all(dir_);
  }

  std::filesystem::path dir_;
  video_synthesis::RenderedVideo video_;
  std::int64_t frames_{0};
};

TEST_F(PerceptionService, SubscriberGetsEveryFrameInOrderWithThePosesPerceiveWrites) {
  const auto csv = dir_ / "poses.csv";
  const auto perceived =
      run_command(SHOWME_BINARY,
                  {"perceive", "--video", video_.video.string(), "--calib", video_.calibration.string(), "--markers",
                   video_.marker_map.string(), "--out", csv.string()},
                  120s);
  ASSERT_EQ(perceived.exit_status, 0) << perceived.standard_error;
  const PoseStream expected = read_pose_stream(csv);
  std::map<std::uint64_t, std::vector<PoseSample>> expected_by_frame;
  for (const auto& sample : expected.samples)
    expected_by_frame[static_cast<std::uint64_t>(sample.frame)].push_back(sample);

  const dds_domainid_t domain = private_domain();
  dds::Participant participant(domain);
  dds::Reader<FramePoses> reader(participant, dds::topics::kElementPoses);
  ChildProcess service(SHOWME_PERCEPTION_BINARY,
                       {"--video", video_.video.string(), "--calib", video_.calibration.string(), "--markers",
                        video_.marker_map.string(), "--domain", std::to_string(domain), "--wait-for-subscribers", "1",
                        "--demonstration", "replay"});

  std::vector<FramePoses> received;
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while ((received.empty() || !received.back().end_of_stream) && std::chrono::steady_clock::now() < deadline) {
    for (auto& sample : reader.take()) received.push_back(std::move(sample));
    (void)reader.wait_for_data(200ms);
  }
  ASSERT_FALSE(received.empty());
  ASSERT_TRUE(received.back().end_of_stream) << "no end-of-stream sample within the deadline";
  const auto status = service.wait_for_exit(30s);
  ASSERT_TRUE(status.has_value()) << "the service did not exit after the end of the stream";
  EXPECT_EQ(*status, 0);

  // Every video frame, then the end marker: counters 0, 1, 2, ... with no gap and no repeat.
  ASSERT_EQ(received.size(), static_cast<std::size_t>(frames_) + 1);
  for (std::size_t i = 0; i < received.size(); ++i) {
    EXPECT_EQ(received[i].frame, i) << "sample " << i;
    EXPECT_EQ(received[i].demonstration, "replay");
    EXPECT_EQ(received[i].end_of_stream, i + 1 == received.size());
  }
  EXPECT_TRUE(received.back().elements.empty());

  // The same poses as the CSV, element by element (the CSV keeps every digit).
  std::size_t compared = 0;
  for (std::size_t i = 0; i + 1 < received.size(); ++i) {
    const auto& frame = received[i];
    const auto found = expected_by_frame.find(frame.frame);
    const std::size_t rows = found == expected_by_frame.end() ? 0 : found->second.size();
    ASSERT_EQ(frame.elements.size(), rows) << "frame " << frame.frame;
    for (std::size_t e = 0; e < rows; ++e) {
      const auto& row = found->second[e];
      EXPECT_EQ(frame.elements[e].name, row.element) << "frame " << frame.frame;
      EXPECT_NEAR(frame.time_s, row.time_s, 1e-9);
      EXPECT_TRUE(frame.elements[e].pose.position.isApprox(row.pose.position, 1e-12))
          << "frame " << frame.frame << " " << row.element;
      EXPECT_NEAR(frame.elements[e].pose.orientation.angularDistance(row.pose.orientation), 0.0, 1e-9);
      ++compared;
    }
  }
  EXPECT_EQ(compared, expected.samples.size());
  EXPECT_GT(compared, static_cast<std::size_t>(frames_)) << "perception should see more than one element per frame";
}

TEST_F(PerceptionService, UnreadableVideoIsOneClearErrorAndNoSample) {
  const auto broken = dir_ / "broken.mp4";
  { std::ofstream(broken) << "not a video"; }
  const auto result = run_command(SHOWME_PERCEPTION_BINARY,
                                  {"--video", broken.string(), "--calib", video_.calibration.string(), "--markers",
                                   video_.marker_map.string(), "--domain", std::to_string(private_domain())},
                                  60s);
  EXPECT_EQ(result.exit_status, 1);
  // One line of the service's own, naming the file (the FFmpeg library may log its own view first).
  const auto& errors = result.standard_error;
  const auto ours = errors.find("showme-perception: ");
  ASSERT_NE(ours, std::string::npos) << errors;
  EXPECT_EQ(errors.find("showme-perception: ", ours + 1), std::string::npos) << errors;
  EXPECT_NE(errors.find("broken.mp4", ours), std::string::npos) << errors;
  EXPECT_EQ(errors.find('\n', ours), errors.size() - 1) << errors;
}

}  // namespace
}  // namespace showme::testing
