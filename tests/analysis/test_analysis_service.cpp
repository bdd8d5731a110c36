// showme-analysis across processes: the real service on a private domain over loopback, fed the
// bundled demonstration by this test's own participant. Scene graphs arrive while the stream is
// still going, the segmentation and task plan at its end equal analyze_demonstration's, several
// demonstrations run at once (one failing without harm to the others), and a service killed and
// restarted with the same --state-dir still gives a late subscriber the plan.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <limits>
#include <list>
#include <map>
#include <set>
#include <string>

#include "child_process.hpp"
#include "demonstration_frames.hpp"
#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/analysis/streaming_analysis.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/dds/writer.hpp"

namespace showme::testing {
namespace {

using namespace std::chrono_literals;

// A domain of this test process's own among 150-159, clear of the DDS suite's (120-141).
dds_domainid_t private_domain() { return static_cast<dds_domainid_t>(150 + ::getpid() % 10); }

constexpr auto kDeadline = 120s;

// Takes until a sample of every name in `names` arrived (latest per name kept).
template <class T>
std::map<std::string, T> take_by_demonstration(dds::Reader<T>& reader, std::size_t names) {
  std::map<std::string, T> latest;
  const auto deadline = std::chrono::steady_clock::now() + kDeadline;
  while (latest.size() < names && std::chrono::steady_clock::now() < deadline) {
    for (auto& value : reader.take()) latest[value.demonstration] = std::move(value);
    (void)reader.wait_for_data(200ms);
  }
  return latest;
}

class AnalysisService : public ::testing::Test {
 protected:
  void SetUp() override {
    use_loopback_dds_configuration();
    dir_ = std::filesystem::temp_directory_path() / ("showme_analysis_service_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    services_.clear();
    EXPECT_TRUE(child_processes_of_this_process().empty()) << "a process started by the test is still running";
    std::filesystem::remove_all(dir_);
  }

  ChildProcess& start_service(std::vector<std::string> arguments) {
    arguments.insert(arguments.end(), {"--domain", std::to_string(domain_)});
    auto& service = services_.emplace_back(SHOWME_ANALYSIS_BINARY, arguments);
    const std::string ready = "showme-analysis: analysing showme/v2/element_poses on domain " + std::to_string(domain_);
    EXPECT_TRUE(service.wait_for_line(ready, 60s)) << "the service did not say it was ready";
    return service;
  }

  // What the service must publish for `name`: the whole analysis, named.
  analysis::AnalysisResult expected_for(const std::string& name) const {
    auto result = analysis::analyze_demonstration(poses_, name, scene_, analysis::AnalysisParameters{});
    result.segmentation.demonstration = name;
    result.task_plan.demonstration = name;
    for (auto& graph : result.scene_graphs) graph.demonstration = name;
    return result;
  }

  // Takes the latched samples until `names` all arrived and checks each against the whole
  // analysis; returns every name a plan or a segmentation arrived for.
  std::set<std::string> expect_published(dds::Reader<Segmentation>& segmentations, dds::Reader<TaskPlan>& plans,
                                         const std::vector<std::string>& names) const {
    const auto segmentation = take_by_demonstration(segmentations, names.size());
    const auto plan = take_by_demonstration(plans, names.size());
    std::set<std::string> published;
    for (const auto& [name, value] : plan) published.insert(name);
    for (const auto& [name, value] : segmentation) published.insert(name);
    for (const auto& name : names) {
      const auto expected = expected_for(name);
      EXPECT_FALSE(expected.task_plan.activities.empty());
      if (!plan.contains(name) || !segmentation.contains(name)) {
        ADD_FAILURE() << "nothing published for " << name;
        continue;
      }
      EXPECT_EQ(segmentation.at(name), expected.segmentation) << name;
      EXPECT_EQ(plan.at(name), expected.task_plan) << name;
    }
    return published;
  }

  const std::filesystem::path scene_file_ = kExampleDirectory / "scene.yaml";
  const SceneDescription scene_ = read_scene_description(scene_file_);
  const PoseStream poses_ = read_pose_stream(kExampleDirectory / "poses.csv");
  const dds_domainid_t domain_ = private_domain();
  std::filesystem::path dir_;
  std::list<ChildProcess> services_;
};

TEST_F(AnalysisService, GraphsArriveDuringTheStreamAndTheEndBringsTheWholeAnalysis) {
  dds::Participant participant(domain_);
  dds::Writer<FramePoses> writer(participant, dds::topics::kElementPoses);
  dds::Reader<SceneGraph> graphs(participant, dds::topics::kSceneGraphs);
  dds::Reader<Segmentation> segmentations(participant, dds::topics::kSegmentations);
  dds::Reader<TaskPlan> plans(participant, dds::topics::kTaskPlans);
  auto& service = start_service({"--scene", scene_file_.string(), "--out-dir", (dir_ / "out").string()});
  ASSERT_TRUE(writer.wait_for_readers(1, 60s));
  ASSERT_TRUE(graphs.wait_for_writers(1, 60s));

  // What a StreamingAnalysis in this process returns before the end marker is what the service
  // must have published before it is sent.
  const auto frames = frames_of(poses_, "cups");
  analysis::StreamingAnalysis local(scene_, analysis::AnalysisParameters{}, "cups");
  std::vector<SceneGraph> streamed;
  for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
    writer.write(frames[i]);
    for (auto& graph : local.add(frames[i])) streamed.push_back(std::move(graph));
  }
  ASSERT_FALSE(streamed.empty());
  const auto before_end = graphs.take_at_least(streamed.size(), kDeadline);
  ASSERT_EQ(before_end.size(), streamed.size()) << "graphs published before the end of the stream";
  for (std::size_t i = 0; i < streamed.size(); ++i) EXPECT_EQ(before_end[i], streamed[i]) << "graph " << i;

  writer.write(frames.back());
  const auto expected = expected_for("cups");
  EXPECT_EQ(expect_published(segmentations, plans, {"cups"}), std::set<std::string>{"cups"});

  // The rest of the graphs after the end: the final analysis's from final_frames() on.
  std::size_t rest = 0;
  for (const auto& graph : expected.scene_graphs) rest += graph.frame >= local.final_frames() ? 1 : 0;
  const auto after_end = graphs.take_at_least(rest, kDeadline);
  ASSERT_EQ(after_end.size(), rest);
  for (const auto& graph : after_end) EXPECT_GE(graph.frame, local.final_frames());
  EXPECT_TRUE(service.wait_for_line(fmt::format("showme-analysis: 'cups': {} activities, {} scene graphs",
                                                expected.segmentation.activities.size(), expected.scene_graphs.size()),
                                    kDeadline));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "cups" / "task.xml"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "cups" / "segmentation.json"));
}

TEST_F(AnalysisService, InterleavedDemonstrationsCompleteAndAFailingOneHarmsNone) {
  dds::Participant participant(domain_);
  dds::Writer<FramePoses> writer(participant, dds::topics::kElementPoses);
  dds::Reader<Segmentation> segmentations(participant, dds::topics::kSegmentations);
  dds::Reader<TaskPlan> plans(participant, dds::topics::kTaskPlans);
  // "left" takes the default scene, "right" its own; "still" has a scene but nothing moves in it.
  auto& service = start_service({"--scene", scene_file_.string(), "--scene-for", "right=" + scene_file_.string()});
  ASSERT_TRUE(writer.wait_for_readers(1, 60s));

  const auto left = frames_of(poses_, "left");
  const auto right = frames_of(poses_, "right");
  auto still = frames_of(poses_, "still");
  for (auto& frame : still) {
    if (!frame.end_of_stream) frame.elements = still.front().elements;
  }
  // The still one ends first, then the two others frame by frame, "right" half a stream behind.
  for (const auto& frame : still) writer.write(frame);
  const std::size_t offset = left.size() / 2;
  for (std::size_t i = 0; i < left.size() + offset; ++i) {
    if (i < left.size()) writer.write(left[i]);
    if (i >= offset) writer.write(right[i - offset]);
  }
  // "still" ended before the others: had it been published, it would have come first.
  EXPECT_EQ(expect_published(segmentations, plans, {"left", "right"}), (std::set<std::string>{"left", "right"}));
  EXPECT_FALSE(service.wait_for_exit(0ms).has_value()) << "the service stopped";
}

// Samples no sane perception sends, among a real stream: a NaN pose, a quaternion that is no
// rotation, an element the scene does not name, frames sent again or out of order, a frame far
// ahead. Each is dropped with a warning; the demonstration ends with the plan of the stream without
// the two bad poses, and the service serves on.
TEST_F(AnalysisService, HostileSamplesAreDroppedAndTheDemonstrationStillEndsWithItsPlan) {
  dds::Participant participant(domain_);
  dds::Writer<FramePoses> writer(participant, dds::topics::kElementPoses);
  dds::Reader<Segmentation> segmentations(participant, dds::topics::kSegmentations);
  dds::Reader<TaskPlan> plans(participant, dds::topics::kTaskPlans);
  auto& service = start_service({"--scene", scene_file_.string()});
  ASSERT_TRUE(writer.wait_for_readers(1, 60s));

  // The bad poses: the hand's at frame 200 NaN, the first object's at frame 300 scaled by 3.
  PoseStream kept;
  auto frames = frames_of(poses_, "hostile");
  ASSERT_GT(frames.size(), 400U);
  ASSERT_FALSE(frames[200].elements.empty());
  ASSERT_GE(frames[300].elements.size(), 2U);
  const std::string nan_element = frames[200].elements.front().name;
  const std::string scaled_element = frames[300].elements.back().name;
  frames[200].elements.front().pose.position.x() = std::numeric_limits<double>::quiet_NaN();
  frames[300].elements.back().pose.orientation.coeffs() *= 3.0;
  frames[100].elements.push_back({"ghost", Pose{}});
  for (const auto& sample : poses_.samples) {
    if ((sample.frame == 200 && sample.element == nan_element) ||
        (sample.frame == 300 && sample.element == scaled_element))
      continue;
    kept.samples.push_back(sample);
  }
  for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
    writer.write(frames[i]);
    if (i == 150) {
      writer.write(frames[150]);  // again
      writer.write(frames[20]);   // out of order
      FramePoses far = frames[151];
      far.frame = 1'000'000;  // far beyond anything a stream reaches next
      writer.write(far);
    }
  }
  writer.write(frames.back());

  auto expected = analysis::analyze_demonstration(kept, "hostile", scene_, analysis::AnalysisParameters{});
  expected.task_plan.demonstration = "hostile";
  expected.segmentation.demonstration = "hostile";
  const auto plan = take_by_demonstration(plans, 1);
  const auto segmentation = take_by_demonstration(segmentations, 1);
  ASSERT_TRUE(plan.contains("hostile")) << "no plan";
  ASSERT_TRUE(segmentation.contains("hostile")) << "no segmentation";
  EXPECT_EQ(plan.at("hostile"), expected.task_plan);
  EXPECT_EQ(segmentation.at("hostile"), expected.segmentation);
  EXPECT_FALSE(service.wait_for_exit(0ms).has_value()) << "the service stopped";
}

TEST_F(AnalysisService, KilledAndRestartedServiceStillGivesALateSubscriberThePlan) {
  const auto state = dir_ / "state";
  const auto expected = expected_for("cups");
  {
    dds::Participant participant(domain_);
    dds::Writer<FramePoses> writer(participant, dds::topics::kElementPoses);
    auto& service = start_service({"--scene", scene_file_.string(), "--state-dir", state.string()});
    ASSERT_TRUE(writer.wait_for_readers(1, 60s));
    for (const auto& frame : frames_of(poses_, "cups")) writer.write(frame);
    ASSERT_TRUE(
        service.wait_for_line(fmt::format("showme-analysis: 'cups': {} activities, {} scene graphs",
                                          expected.segmentation.activities.size(), expected.scene_graphs.size()),
                              kDeadline));
    // Killed, not asked: nothing of its own runs on the way out.
    ASSERT_EQ(::kill(service.pid(), SIGKILL), 0);
    ASSERT_TRUE(service.wait_for_exit(30s).has_value());
  }
  services_.clear();

  start_service({"--scene", scene_file_.string(), "--state-dir", state.string()});
  dds::Participant late(domain_);
  dds::Reader<TaskPlan> plans(late, dds::topics::kTaskPlans);
  dds::Reader<Segmentation> segmentations(late, dds::topics::kSegmentations);
  EXPECT_EQ(expect_published(segmentations, plans, {"cups"}), std::set<std::string>{"cups"});
}

}  // namespace
}  // namespace showme::testing
