// StreamingAnalysis on the bundled demonstration fed frame by frame: graphs come while the
// stream goes on, each the graph the whole analysis gives its frame (paper mode, by
// construction), the final result is analyze_demonstration's, bad frames are ignored, and the
// work per frame stays bounded on a long demonstration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <utility>

#include "demonstration_frames.hpp"
#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/analysis/streaming_analysis.hpp"
#include "showme/core/error.hpp"
#include "showme/core/scene_description.hpp"

namespace showme::analysis {
namespace {

using testing::frames_of;
using testing::kExampleDirectory;
using testing::same_graph;

AnalysisParameters parameters_in(DetectionMode mode) {
  AnalysisParameters parameters;
  parameters.mode = mode;
  return parameters;
}

struct Streamed {
  std::vector<SceneGraph> graphs;
  std::vector<std::uint64_t> frames_fed_when_returned;  // per graph: frames fed when add() returned it
};

Streamed stream(StreamingAnalysis& analysis, const std::vector<FramePoses>& frames) {
  Streamed streamed;
  std::uint64_t fed = 0;
  for (const auto& frame : frames) {
    ++fed;
    for (auto& graph : analysis.add(frame)) {
      streamed.graphs.push_back(std::move(graph));
      streamed.frames_fed_when_returned.push_back(fed);
    }
  }
  return streamed;
}

class StreamingAnalysisTest : public ::testing::Test {
 protected:
  SceneDescription scene_ = read_scene_description(kExampleDirectory / "scene.yaml");
  PoseStream poses_ = read_pose_stream(kExampleDirectory / "poses.csv");
};

TEST_F(StreamingAnalysisTest, PaperModeStreamsTheFinalGraphOfEveryFrameWithTheDocumentedLag) {
  const auto parameters = parameters_in(DetectionMode::kPaper);
  StreamingAnalysis analysis(scene_, parameters, "cups");
  const auto frames = frames_of(poses_, "cups");
  const Streamed streamed = stream(analysis, frames);
  const AnalysisResult result = analysis.finish();
  const AnalysisResult expected = analyze_demonstration(poses_, "cups", scene_, parameters);

  ASSERT_FALSE(streamed.graphs.empty());
  std::map<std::pair<std::uint64_t, std::string>, const SceneGraph*> final_graphs;
  for (const auto& graph : result.scene_graphs) final_graphs[{graph.frame, graph.hand}] = &graph;
  for (std::size_t i = 0; i < streamed.graphs.size(); ++i) {
    const auto& graph = streamed.graphs[i];
    EXPECT_EQ(graph.demonstration, "cups");
    // Returned once frame + lag had been fed (frames counted from 1 here), never before, and
    // late by less than the batch, a thirty-second of the context (at most all frames fed).
    const std::uint64_t fed = streamed.frames_fed_when_returned[i];
    const std::uint64_t due = graph.frame + analysis.lag_frames() + 1;
    EXPECT_GE(fed, due) << "frame " << graph.frame;
    EXPECT_LT(fed - due, std::max<std::uint64_t>(1, fed / 32)) << "frame " << graph.frame;
    const auto found = final_graphs.find({graph.frame, graph.hand});
    ASSERT_NE(found, final_graphs.end()) << "streamed a graph the analysis has not: frame " << graph.frame;
    EXPECT_TRUE(same_graph(graph, *found->second)) << "frame " << graph.frame;
  }
  // Every final graph before final_frames() was streamed, none after.
  std::size_t before = 0;
  for (const auto& graph : result.scene_graphs) before += graph.frame < analysis.final_frames() ? 1 : 0;
  EXPECT_EQ(before, streamed.graphs.size());
  EXPECT_LE(analysis.final_frames(), frames.size() - 1 - analysis.lag_frames());
  EXPECT_GT(analysis.final_frames(), frames.size() - 1 - analysis.lag_frames() - frames.size() / 32);

  EXPECT_EQ(result.segmentation.activities, expected.segmentation.activities);
  EXPECT_EQ(result.task_plan.activities, expected.task_plan.activities);
  EXPECT_EQ(result.task_plan.behavior_tree_xml, expected.task_plan.behavior_tree_xml);
  EXPECT_EQ(result.segmentation.demonstration, "cups");
  EXPECT_EQ(result.task_plan.demonstration, "cups");
  EXPECT_EQ(result.signals.size(), expected.signals.size());
}

// Robust mode estimates jitter and bridges occlusions over the context, not the whole
// demonstration, so its streamed graphs are not final by construction; on this noise-free
// demonstration they are the final ones all the same, and the final result is the whole one.
TEST_F(StreamingAnalysisTest, RobustModeStreamsGraphsAndFinishesAsTheWholeAnalysis) {
  const auto parameters = parameters_in(DetectionMode::kRobust);
  StreamingAnalysis analysis(scene_, parameters, "cups");
  const Streamed streamed = stream(analysis, frames_of(poses_, "cups"));
  const AnalysisResult result = analysis.finish();
  const AnalysisResult expected = analyze_demonstration(poses_, "cups", scene_, parameters);
  ASSERT_FALSE(streamed.graphs.empty());
  std::map<std::pair<std::uint64_t, std::string>, const SceneGraph*> final_graphs;
  for (const auto& graph : result.scene_graphs) final_graphs[{graph.frame, graph.hand}] = &graph;
  std::size_t differing = 0;
  for (const auto& graph : streamed.graphs) {
    const auto found = final_graphs.find({graph.frame, graph.hand});
    if (found == final_graphs.end() || !same_graph(graph, *found->second)) ++differing;
  }
  std::printf("robust mode: %zu graphs streamed, %zu of them differ from the final analysis's, %zu at the end\n",
              streamed.graphs.size(), differing, result.scene_graphs.size() - streamed.graphs.size());
  EXPECT_EQ(differing, 0U) << "of " << streamed.graphs.size() << " streamed graphs";
  EXPECT_EQ(result.segmentation.activities, expected.segmentation.activities);
  EXPECT_EQ(result.task_plan, [&] {
    auto plan = expected.task_plan;
    plan.demonstration = "cups";
    return plan;
  }());
}

TEST_F(StreamingAnalysisTest, BadFramesAreIgnoredAndTheResultIsTheCleanStreams) {
  const auto parameters = parameters_in(DetectionMode::kPaper);
  auto frames = frames_of(poses_, "cups");
  std::vector<FramePoses> noisy;
  for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
    FramePoses frame = frames[i];
    if (i == 50) frame.elements.push_back({"stranger", frame.elements.front().pose});
    if (i == 60) frame.elements.push_back(frame.elements.front());  // an element twice
    noisy.push_back(frame);
    if (i == 70) noisy.push_back(frames[i]);      // repeated
    if (i == 80) noisy.push_back(frames[i - 5]);  // out of order
  }
  // A frame whose counter jumped far ahead is taken for a corrupt one.
  FramePoses jump = frames[frames.size() - 2];
  jump.frame += 1'000'000;
  noisy.push_back(jump);
  noisy.push_back(frames.back());
  FramePoses late = frames[10];
  late.frame = frames.back().frame + 5;
  noisy.push_back(late);  // after the end of the stream

  StreamingAnalysis analysis(scene_, parameters, "cups");
  StreamingAnalysis clean(scene_, parameters, "cups");
  const Streamed from_noisy = stream(analysis, noisy);
  const Streamed from_clean = stream(clean, frames);
  EXPECT_TRUE(analysis.ended());
  ASSERT_EQ(from_noisy.graphs.size(), from_clean.graphs.size());
  for (std::size_t i = 0; i < from_clean.graphs.size(); ++i) {
    EXPECT_EQ(from_noisy.graphs[i], from_clean.graphs[i]) << "graph " << i;
  }
  const AnalysisResult result = analysis.finish();
  EXPECT_EQ(result.ignored_elements, std::vector<std::string>{"stranger"});
  EXPECT_EQ(result.segmentation, clean.finish().segmentation);
}

TEST_F(StreamingAnalysisTest, NonFinitePoseIsTakenAsNotDetected) {
  const auto parameters = parameters_in(DetectionMode::kPaper);
  auto frames = frames_of(poses_, "cups");
  auto dropped = frames;
  auto& frame = dropped[100];
  frame.elements.front().pose.position.y() = std::numeric_limits<double>::infinity();
  frames[100].elements.erase(frames[100].elements.begin());
  StreamingAnalysis with_bad(scene_, parameters, "cups");
  StreamingAnalysis without(scene_, parameters, "cups");
  const auto a = stream(with_bad, dropped);
  const auto b = stream(without, frames);
  EXPECT_EQ(a.graphs, b.graphs);
  EXPECT_EQ(with_bad.finish().segmentation, without.finish().segmentation);
}

TEST_F(StreamingAnalysisTest, StrictElementsMakeAnUnknownElementAnError) {
  auto parameters = parameters_in(DetectionMode::kPaper);
  parameters.strict_elements = true;
  StreamingAnalysis analysis(scene_, parameters, "cups");
  FramePoses frame;
  frame.elements.push_back({"stranger", Pose{}});
  EXPECT_THROW((void)analysis.add(frame), InvalidInputError);
}

TEST_F(StreamingAnalysisTest, NothingManipulatedIsAnErrorAtTheEnd) {
  StreamingAnalysis analysis(scene_, parameters_in(DetectionMode::kPaper), "still");
  // Only the first frame's poses, held for 200 frames: nothing moves.
  auto frames = frames_of(poses_, "still");
  for (std::uint64_t i = 0; i < 200; ++i) {
    FramePoses frame = frames.front();
    frame.frame = i;
    EXPECT_TRUE(analysis.add(frame).empty());
  }
  EXPECT_THROW((void)analysis.finish(), InvalidInputError);
  StreamingAnalysis empty(scene_, parameters_in(DetectionMode::kPaper), "empty");
  EXPECT_THROW((void)empty.finish(), InvalidInputError);
}

// The bundled demonstration played ten times over (4150 frames): the frames analysed per frame
// received stay bounded by the context rule (a margin before the last idle frame, a batch of at
// least a thirty-second of the context) instead of growing with the demonstration.
TEST_F(StreamingAnalysisTest, WorkPerFrameStaysBoundedOnALongDemonstration) {
  const auto parameters = parameters_in(DetectionMode::kPaper);
  PoseStream long_poses;
  const std::int64_t length = poses_.frame_count();
  constexpr int kRepeats = 10;
  for (int r = 0; r < kRepeats; ++r) {
    for (auto sample : poses_.samples) {
      sample.frame += r * length;
      sample.time_s = static_cast<double>(sample.frame) / 30.0;
      long_poses.samples.push_back(sample);
    }
  }
  StreamingAnalysis analysis(scene_, parameters, "long");
  const auto frames = frames_of(long_poses, "long");
  const Streamed streamed = stream(analysis, frames);
  const AnalysisResult result = analysis.finish();
  std::size_t before = 0;
  for (const auto& graph : result.scene_graphs) before += graph.frame < analysis.final_frames() ? 1 : 0;
  ASSERT_EQ(before, streamed.graphs.size());
  for (std::size_t i = 0; i < streamed.graphs.size(); ++i) {
    std::size_t j = 0;
    while (j < result.scene_graphs.size() && (result.scene_graphs[j].frame != streamed.graphs[i].frame ||
                                              result.scene_graphs[j].hand != streamed.graphs[i].hand)) {
      ++j;
    }
    ASSERT_LT(j, result.scene_graphs.size());
    EXPECT_TRUE(same_graph(streamed.graphs[i], result.scene_graphs[j])) << "frame " << streamed.graphs[i].frame;
  }
  const double per_frame = static_cast<double>(analysis.context_frames_analysed()) / static_cast<double>(frames.size());
  std::printf("long demonstration: %zu frames, %llu context analyses, %.1f frames analysed per frame received\n",
              frames.size(), static_cast<unsigned long long>(analysis.context_analyses()), per_frame);
  // The whole prefix analysed at every frame would be frames / 2 (about 2000) per frame.
  EXPECT_LT(per_frame, 4.0 * 32.0);
}

}  // namespace
}  // namespace showme::analysis
