// Keyframes of the bundled demonstration's video: the frames chosen from the segmentation, each
// a JPEG of the report's width with the frame's scene graph drawn over it, and the report
// embedding them byte for byte.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <regex>
#include <string>

#include "bundled_analysis.hpp"
#include "showme/core/error.hpp"
#include "showme/perception/video_source.hpp"
#include "showme/report/analysis_report.hpp"
#include "showme/report/keyframes.hpp"

namespace showme::report {
namespace {

using testing::kDemonstration;

const analysis::AnalysisResult& bundled() { return testing::bundled_analysis(); }

KeyframeVideo bundled_video() {
  return {kDemonstration / "video.mp4",
          perception::read_camera_calibration(kDemonstration / "video_calibration.yaml"),
          perception::read_marker_map(kDemonstration / "video_markers.yaml"),
          {}};
}

TEST(KeyframeFrames, EachUnitsStartAndMiddleAndEachActivitysEndThinnedEvenly) {
  Segmentation segmentation;
  Activity activity;
  activity.end_frame = 100;
  activity.units.push_back({0, 40, UnitKind::kHO, "cup", {}, std::nullopt});
  activity.units.push_back({41, 100, UnitKind::kHOO, "cup", {}, std::string("tray")});
  segmentation.activities.push_back(activity);
  EXPECT_EQ(keyframe_frames(segmentation), (std::vector<std::uint64_t>{0, 20, 41, 70, 100}));
  EXPECT_EQ(keyframe_frames(segmentation, 3), (std::vector<std::uint64_t>{0, 41, 100})) << "the first and last stay";
  EXPECT_TRUE(keyframe_frames(segmentation, 0).empty());
  EXPECT_TRUE(keyframe_frames(Segmentation{}).empty());
}

TEST(Keyframes, DrawTheFramesSceneGraphOverTheVideo) {
  const auto& result = bundled();
  const std::vector<std::uint64_t> wanted = keyframe_frames(result.segmentation);
  const std::vector<Keyframe> keyframes = render_keyframes(bundled_video(), result);
  ASSERT_EQ(keyframes.size(), wanted.size());
  auto video = perception::VideoSource::open_file(kDemonstration / "video.mp4");
  std::size_t drawn_graphs = 0;
  for (std::size_t i = 0; i < keyframes.size(); ++i) {
    const Keyframe& keyframe = keyframes[i];
    EXPECT_EQ(keyframe.frame, wanted[i]);
    const cv::Mat image =
        cv::imdecode(std::vector<unsigned char>(keyframe.jpeg.begin(), keyframe.jpeg.end()), cv::IMREAD_COLOR);
    ASSERT_FALSE(image.empty()) << "keyframe " << keyframe.frame << " is not a JPEG";
    EXPECT_EQ(image.cols, kKeyframeWidth);
    EXPECT_EQ(image.rows, kKeyframeWidth * 720 / 1280);

    // The same frame undecorated: what was drawn is where the two differ.
    std::optional<perception::VideoFrame> frame;
    while ((frame = video.next()) && static_cast<std::uint64_t>(frame->index) < keyframe.frame) {}
    ASSERT_TRUE(frame) << "frame " << keyframe.frame;
    cv::Mat plain;
    cv::resize(frame->image, plain, image.size(), 0, 0, cv::INTER_AREA);
    cv::Mat difference;
    cv::absdiff(image, plain, difference);
    cv::cvtColor(difference, difference, cv::COLOR_BGR2GRAY);
    EXPECT_GT(cv::countNonZero(difference > 60), 200) << "frame " << keyframe.frame << ": nothing drawn";

    const bool has_graph = std::any_of(result.scene_graphs.begin(), result.scene_graphs.end(),
                                       [&](const SceneGraph& graph) { return graph.frame == keyframe.frame; });
    if (has_graph) {
      ++drawn_graphs;
      EXPECT_NE(keyframe.caption.find("right_hand –"), std::string::npos) << keyframe.caption;
      // The graph in words sits on a dark plate in the top-left corner.
      cv::Mat corner;
      cv::cvtColor(image(cv::Rect(4, 4, 60, 12)), corner, cv::COLOR_BGR2GRAY);
      EXPECT_GT(cv::countNonZero(corner < 50), 60 * 12 / 2) << "frame " << keyframe.frame;
    } else {
      EXPECT_NE(keyframe.caption.find("no scene graph"), std::string::npos) << keyframe.caption;
    }
  }
  EXPECT_GE(drawn_graphs, 4U) << "both activities' units are shown with their graphs";
}

TEST(Keyframes, AreEmbeddedInTheReportByteForByte) {
  ReportInputs inputs;
  inputs.source_name = "video.mp4";
  inputs.keyframes.push_back({7, std::string("\xff\xd8\xff\x00\x01", 5), "frame 7 (<caption>)"});
  inputs.keyframes.push_back({9, std::string("ab"), "frame 9"});
  const std::string html = analysis_report_html(bundled(), inputs);
  // "\xff\xd8\xff\x00\x01" and "ab" in base64.
  EXPECT_NE(html.find(R"(data-frame="7"><img alt="frame 7" src="data:image/jpeg;base64,/9j/AAE=">)"),
            std::string::npos);
  EXPECT_NE(html.find(R"(src="data:image/jpeg;base64,YWI=")"), std::string::npos);
  EXPECT_NE(html.find("frame 7 (&lt;caption&gt;)"), std::string::npos);
}

TEST(Keyframes, AVideoThatDoesNotOpenIsNamed) {
  KeyframeVideo source = bundled_video();
  source.video = "/nonexistent/video.mp4";
  try {
    (void)render_keyframes(source, bundled());
    ADD_FAILURE() << "no error";
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/video.mp4"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace showme::report
