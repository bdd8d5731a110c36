// AnalysisService on in-memory ports, no DDS and no process: the bundled demonstration streamed
// whole; its publisher lost mid-stream and the stream replayed from its start by a new publisher
// or the same one, the frames already analysed skipped and the plan that of the uninterrupted
// stream; a restart with the state directory publishing the finished segmentation and its plan
// before any frame arrives; a stream without a scene refused without harm to the others.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <deque>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "demonstration_frames.hpp"
#include "showme/analysis/analysis_service.hpp"
#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/text_file.hpp"

namespace showme::analysis {
namespace {

using namespace std::chrono_literals;
using testing::frames_of;
using testing::kExampleDirectory;

// What one step() of the service finds: the frames that arrived, then the publishers' liveliness.
struct Arrival {
  std::vector<Sourced<FramePoses>> frames;
  SourceLiveliness liveliness{{}, 1};
};

class ScriptedFrames final : public FrameSource {
 public:
  void add(std::vector<Sourced<FramePoses>> frames) { arrivals_.push_back({std::move(frames), {{}, 1}}); }
  void lose(SourceId source) { arrivals_.push_back({{}, {{source}, 0}}); }
  [[nodiscard]] bool done() const { return arrivals_.empty(); }

  std::vector<Sourced<FramePoses>> take(std::chrono::milliseconds /*timeout*/) override {
    current_ = arrivals_.empty() ? Arrival{} : std::move(arrivals_.front());
    if (!arrivals_.empty()) arrivals_.pop_front();
    return std::move(current_.frames);
  }
  SourceLiveliness take_liveliness() override { return current_.liveliness; }

 private:
  std::deque<Arrival> arrivals_;
  Arrival current_;
};

struct Published final : AnalysisPublisher {
  void publish(const SceneGraph& graph) override { graphs.push_back(graph); }
  void publish(const Segmentation& segmentation) override { segmentations.push_back(segmentation); }
  void publish(const TaskPlan& plan) override { plans.push_back(plan); }
  void finished(const std::string& demonstration, const AnalysisResult& /*result*/) override {
    ended.push_back(demonstration);
  }

  std::vector<SceneGraph> graphs;
  std::vector<Segmentation> segmentations;
  std::vector<TaskPlan> plans;
  std::vector<std::string> ended;
};

// `frames` from `from` to `to` (exclusive), all from `source`, in batches as a reader takes them.
void send(ScriptedFrames& source, const std::vector<FramePoses>& frames, std::size_t from, std::size_t to,
          SourceId writer) {
  constexpr std::size_t kBatch = 64;
  for (std::size_t first = from; first < to; first += kBatch) {
    std::vector<Sourced<FramePoses>> batch;
    for (std::size_t i = first; i < std::min(to, first + kBatch); ++i) batch.push_back({frames[i], writer});
    source.add(std::move(batch));
  }
}

class AnalysisServiceLogic : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = spdlog::default_logger();
    fresh_log();
    dir_ = std::filesystem::temp_directory_path() / ("showme_analysis_service_logic_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override {
    spdlog::set_default_logger(previous_);
    std::filesystem::remove_all(dir_);
  }

  [[nodiscard]] AnalysisServiceOptions options() const {
    AnalysisServiceOptions options;
    options.scene = scene_;
    return options;
  }
  // Steps the service until everything scripted has arrived.
  static void drain(AnalysisService& service, const ScriptedFrames& source) {
    while (!source.done()) service.step(0ms);
  }
  // Logs from now on into a buffer of their own.
  void fresh_log() {
    log_ = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(1000);
    spdlog::set_default_logger(std::make_shared<spdlog::logger>("analysis", log_));
  }
  [[nodiscard]] bool logged(const std::string& text) const {
    for (const auto& line : log_->last_formatted()) {
      if (line.find(text) != std::string::npos) return true;
    }
    return false;
  }

  const SceneDescription scene_ = read_scene_description(kExampleDirectory / "scene.yaml");
  const PoseStream poses_ = read_pose_stream(kExampleDirectory / "poses.csv");
  const std::vector<FramePoses> frames_ = frames_of(poses_, "cups");
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> log_;
  std::shared_ptr<spdlog::logger> previous_;
  std::filesystem::path dir_;
};

TEST_F(AnalysisServiceLogic, AStreamLostMidwayAndReplayedFromItsStartEndsWithThePlanOfTheWholeStream) {
  // The uninterrupted stream: the reference, and analyze_demonstration's result.
  Published whole;
  {
    ScriptedFrames source;
    AnalysisService service(options(), source, whole);
    send(source, frames_, 0, frames_.size(), 1);
    drain(service, source);
  }
  ASSERT_EQ(whole.plans.size(), 1U);
  ASSERT_EQ(whole.segmentations.size(), 1U);
  auto offline = analyze_demonstration(poses_, "cups", scene_, AnalysisParameters{});
  offline.task_plan.demonstration = "cups";
  EXPECT_FALSE(whole.plans.front().activities.empty());
  EXPECT_EQ(whole.plans.front(), offline.task_plan);

  const std::size_t lost_after = frames_.size() / 2;
  for (const SourceId replaying : {SourceId{2}, SourceId{1}}) {  // a new publisher, then the same one back
    SCOPED_TRACE(replaying == 1 ? "the same publisher back" : "a new publisher");
    fresh_log();
    Published resumed;
    ScriptedFrames source;
    AnalysisService service(options(), source, resumed);
    send(source, frames_, 0, lost_after, 1);
    source.lose(1);
    send(source, frames_, 0, frames_.size(), replaying);
    drain(service, source);

    EXPECT_TRUE(logged(fmt::format("'cups': its publisher was lost after frame {}", lost_after - 1)));
    EXPECT_TRUE(logged(
        fmt::format("'cups': its stream resumed at frame {} ({} frames already analysed were sent again and skipped)",
                    lost_after, lost_after)));
    ASSERT_EQ(resumed.plans.size(), 1U);
    ASSERT_EQ(resumed.segmentations.size(), 1U);
    EXPECT_EQ(resumed.plans.front(), whole.plans.front());
    EXPECT_EQ(resumed.segmentations.front(), whole.segmentations.front());
    // Every graph once, as the uninterrupted stream sent them: nothing analysed twice.
    EXPECT_EQ(resumed.graphs, whole.graphs);
    EXPECT_EQ(resumed.ended, std::vector<std::string>{"cups"});
  }
}

TEST_F(AnalysisServiceLogic, ARestartWithItsStateDirectoryPublishesTheFinishedSegmentationAndItsPlanAtOnce) {
  AnalysisServiceOptions with_state = options();
  with_state.state_dir = (dir_ / "state").string();
  Published first;
  {
    ScriptedFrames source;
    AnalysisService service(with_state, source, first);
    send(source, frames_, 0, frames_.size(), 1);
    drain(service, source);
  }
  ASSERT_EQ(first.segmentations.size(), 1U);
  ASSERT_TRUE(std::filesystem::exists(dir_ / "state" / "cups.json"));
  write_text_file(dir_ / "state" / "broken.json", "{ not json", "test state");

  Published restarted;
  ScriptedFrames nothing;
  const AnalysisService service(with_state, nothing, restarted);
  ASSERT_EQ(restarted.segmentations.size(), 1U) << "the broken file is skipped, the finished one published";
  ASSERT_EQ(restarted.plans.size(), 1U);
  EXPECT_EQ(restarted.segmentations.front(), first.segmentations.front());
  EXPECT_EQ(restarted.plans.front(), first.plans.front());
  EXPECT_EQ(restarted.plans.front(), task_plan_of(first.segmentations.front()));
  EXPECT_TRUE(restarted.graphs.empty());
  EXPECT_TRUE(logged("not republished"));
  EXPECT_TRUE(logged("1 finished demonstrations republished"));
}

TEST_F(AnalysisServiceLogic, AStreamWithoutASceneIsRefusedAndTheOthersAreAnalysed) {
  AnalysisServiceOptions only_cups;
  only_cups.scene_for.emplace("cups", scene_);
  Published published;
  ScriptedFrames source;
  AnalysisService service(only_cups, source, published);
  const auto unknown = frames_of(poses_, "unknown");
  send(source, unknown, 0, 100, 3);
  send(source, frames_, 0, frames_.size(), 1);
  send(source, unknown, 100, unknown.size(), 3);
  drain(service, source);
  EXPECT_TRUE(logged("'unknown': no scene for this demonstration"));
  ASSERT_EQ(published.plans.size(), 1U);
  EXPECT_EQ(published.plans.front().demonstration, "cups");
  for (const auto& graph : published.graphs) EXPECT_EQ(graph.demonstration, "cups");
}

}  // namespace
}  // namespace showme::analysis
