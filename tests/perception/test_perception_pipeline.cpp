// The pipeline judged against the ground truth of rendered frames: 1280x720, markers of 4-6 cm at
// 0.6-1.2 m, lighting, motion blur and sensor noise on (the acceptance numbers), and the
// renderer's own pixels checked against the camera model it was given.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>

#include "rendered_scenes.hpp"
#include "showme/core/error.hpp"
#include "showme/perception/marker_detector.hpp"
#include "showme/perception/perception_pipeline.hpp"
#include "showme/video_synthesis/demonstration_renderer.hpp"

namespace showme::perception {
namespace {

using testing::accuracy_scene;
using testing::angle_difference_deg;
using testing::camera_at_height;
using testing::MarkerTruth;
using testing::yaw_of;

double percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  const double at = fraction * static_cast<double>(values.size() - 1);
  const auto low = static_cast<std::size_t>(std::floor(at));
  const auto high = std::min(values.size() - 1, low + 1);
  return values[low] + (values[high] - values[low]) * (at - static_cast<double>(low));
}

// Where the renderer puts a marker's edges is where the camera model projects them: the corners
// from the edge fit of a clean frame, compared with the projection of the true corners. (The known
// 1.5-5 mm depth error of rendered markers came from the detector, not from the renderer.)
TEST(PerceptionPipeline, RenderedMarkerCornersLieOnTheirProjection) {
  const SceneDescription scene = accuracy_scene();
  std::mt19937_64 random(11);
  const auto camera = camera_at_height(1.0);
  video_synthesis::RenderOptions options;
  options.camera = camera;
  options.effects = video_synthesis::RenderEffects::none();
  PoseStream stream;
  std::vector<testing::Trial> trials;
  for (int i = 0; i < 6; ++i) {
    trials.push_back(testing::random_trial(random, scene, camera, 0.6, 1.2, 0.0));
    testing::append_trial(stream, trials.back(), i);
  }
  video_synthesis::DemonstrationRenderer renderer(stream, scene, options);
  const MarkerDetector detector(renderer.marker_map().dictionary);
  double squared = 0.0;
  double inward = 0.0;
  int corners = 0;
  for (int i = 0; i < 6; ++i) {
    const auto detections = detector.detect(renderer.render(3 * i + 1));
    for (const MarkerTruth& truth :
         testing::marker_truths(trials[static_cast<std::size_t>(i)], scene, renderer.marker_map(), camera)) {
      if (!truth.fully_visible) continue;
      const auto found =
          std::find_if(detections.begin(), detections.end(), [&](const auto& d) { return d.id == truth.id; });
      if (found == detections.end()) continue;
      const auto expected = testing::projected_corners(truth, camera);
      cv::Point2f centre(0.0F, 0.0F);
      for (const auto& c : expected) centre += c / 4.0F;
      for (std::size_t k = 0; k < 4; ++k) {
        const cv::Point2f error = found->corners[k] - expected[k];
        squared += error.dot(error);
        inward += error.dot((centre - expected[k]) / static_cast<float>(cv::norm(centre - expected[k])));
        ++corners;
      }
    }
  }
  ASSERT_GT(corners, 80);
  const double rms = std::sqrt(squared / corners);
  const double mean_inward = inward / corners;
  std::cout << corners << " corners of clean rendered markers: RMS " << rms << " px from their projection, mean inward "
            << mean_inward << " px\n";
  EXPECT_LT(rms, 0.06);
  EXPECT_LT(std::abs(mean_inward), 0.02);
}

struct AccuracyFigures {
  std::vector<double> position_errors_m;
  std::vector<double> yaw_errors_deg;
  int fully_visible{0};
  int detected{0};
  double min_depth{1e9};
  double max_depth{0.0};
  double min_side_px{1e9};
};

// Random arrangements at three camera heights, every effect on; each element's pose against truth.
AccuracyFigures measure_accuracy(const PerceptionOptions& perception_options, int trials_per_height,
                                 std::uint64_t seed) {
  const SceneDescription scene = accuracy_scene();
  std::mt19937_64 random(seed);
  AccuracyFigures figures;
  for (const double height : {0.75, 0.95, 1.2}) {
    const auto camera = camera_at_height(height);
    video_synthesis::RenderOptions options;  // lighting, motion blur and sensor noise at their defaults
    options.camera = camera;
    options.effects.seed = seed;
    PoseStream stream;
    std::vector<testing::Trial> trials;
    for (int i = 0; i < trials_per_height; ++i) {
      trials.push_back(testing::random_trial(random, scene, camera, 0.6, 1.2, 0.15));
      testing::append_trial(stream, trials.back(), i);
    }
    video_synthesis::DemonstrationRenderer renderer(stream, scene, options);
    PerceptionPipeline pipeline(video_synthesis::calibration_of(camera), renderer.marker_map(), perception_options);
    for (int i = 0; i < trials_per_height; ++i) {
      const std::int64_t frame = 3 * i + 1;
      const FramePoses poses =
          pipeline.perceive(VideoFrame{frame, static_cast<double>(frame) / testing::kFps, renderer.render(frame)});
      const auto& trial = trials[static_cast<std::size_t>(i)];
      const auto truths = testing::marker_truths(trial, scene, renderer.marker_map(), camera);
      std::set<int> ids;
      for (const auto& detection : pipeline.last_detections()) ids.insert(detection.id);
      std::set<std::string> fully_visible_elements;
      for (const MarkerTruth& truth : truths) {
        if (!truth.fully_visible) continue;
        ++figures.fully_visible;
        figures.detected += ids.contains(truth.id) ? 1 : 0;
        figures.min_depth = std::min(figures.min_depth, truth.depth_m);
        figures.max_depth = std::max(figures.max_depth, truth.depth_m);
        figures.min_side_px = std::min(figures.min_side_px, truth.side * camera.camera_matrix(0, 0) / truth.depth_m);
        fully_visible_elements.insert(truth.element);
      }
      for (const ElementPose& element : poses.elements) {
        const Pose& truth = trial.poses.at(element.name);
        figures.position_errors_m.push_back((element.pose.position - truth.position).norm());
        figures.yaw_errors_deg.push_back(angle_difference_deg(yaw_of(element.pose), yaw_of(truth)));
      }
    }
  }
  return figures;
}

TEST(PerceptionPipeline, MeetsTheAccuracyGoalsOnRenderedFramesWithBlurAndNoise) {
  const AccuracyFigures figures = measure_accuracy(PerceptionOptions{}, 24, 2024);
  ASSERT_GT(figures.fully_visible, 200);
  ASSERT_GT(figures.position_errors_m.size(), 200U);
  const double median_mm = 1000.0 * percentile(figures.position_errors_m, 0.5);
  const double p95_mm = 1000.0 * percentile(figures.position_errors_m, 0.95);
  const double max_mm = 1000.0 * percentile(figures.position_errors_m, 1.0);
  const double yaw_median = percentile(figures.yaw_errors_deg, 0.5);
  const double yaw_p95 = percentile(figures.yaw_errors_deg, 0.95);
  const double detection_rate = static_cast<double>(figures.detected) / figures.fully_visible;
  std::cout << "accuracy: " << figures.position_errors_m.size() << " element poses, markers at " << figures.min_depth
            << "-" << figures.max_depth << " m (smallest " << figures.min_side_px << " px a side)\n"
            << "  position error median " << median_mm << " mm, 95th percentile " << p95_mm << " mm, max " << max_mm
            << " mm\n"
            << "  yaw error median " << yaw_median << " deg, 95th percentile " << yaw_p95 << " deg\n"
            << "  detected " << figures.detected << " of " << figures.fully_visible << " fully visible markers ("
            << 100.0 * detection_rate << " %)\n";
  EXPECT_LE(median_mm, 3.0);
  EXPECT_LE(p95_mm, 10.0);
  EXPECT_LE(yaw_median, 1.0);
  EXPECT_GE(detection_rate, 0.98);
}

// The scripted clip perceived with and without the temporal filter: rows only where the element
// was in view, either way; the still cup's jitter smaller filtered; the sliding book not far
// behind. (The hand sweeps at 0.4 m/s, a 7 px smear; at 0.6 m/s cv::aruco starts to miss it.)
TEST(PerceptionPipeline, TheFilterSmoothsJitterAndNeverFillsAGap) {
  const auto clip = testing::scripted_clip(45, 15, 27);
  video_synthesis::DemonstrationRenderer renderer(clip.poses, clip.scene, video_synthesis::RenderOptions{});
  const auto calibration = video_synthesis::calibration_of(video_synthesis::RenderOptions{}.camera);
  PerceptionOptions filtered_options;
  filtered_options.filter.enabled = true;
  PerceptionPipeline raw(calibration, renderer.marker_map());
  PerceptionPipeline filtered(calibration, renderer.marker_map(), filtered_options);
  std::map<std::pair<std::int64_t, std::string>, Pose> truth;
  for (const auto& sample : clip.poses.samples) truth[{sample.frame, sample.element}] = sample.pose;
  std::vector<Eigen::Vector3d> raw_cup;
  std::vector<Eigen::Vector3d> filtered_cup;
  double raw_book_error = 0.0;
  double filtered_book_error = 0.0;
  for (std::int64_t frame = 0; frame < clip.frames; ++frame) {
    const VideoFrame video{frame, static_cast<double>(frame) / testing::kFps, renderer.render(frame)};
    const FramePoses a = raw.perceive(video);
    const FramePoses b = filtered.perceive(video);
    std::set<std::string> expected;
    for (const auto& [key, pose] : truth) {
      if (key.first == frame) expected.insert(key.second);
    }
    for (const FramePoses* poses : {&a, &b}) {
      std::set<std::string> seen;
      for (const auto& element : poses->elements) seen.insert(element.name);
      EXPECT_EQ(seen, expected) << "frame " << frame;
      EXPECT_EQ(poses->frame, static_cast<std::uint64_t>(frame));
    }
    const auto pose_of = [](const FramePoses& poses, const std::string& name) {
      return std::find_if(poses.elements.begin(), poses.elements.end(),
                          [&](const ElementPose& e) { return e.name == name; })
          ->pose;
    };
    raw_cup.push_back(pose_of(a, "cup").position);
    filtered_cup.push_back(pose_of(b, "cup").position);
    if (frame >= 5) {  // past the filter's start
      const Eigen::Vector3d book = truth.at({frame, "book"}).position;
      raw_book_error = std::max(raw_book_error, (pose_of(a, "book").position - book).norm());
      filtered_book_error = std::max(filtered_book_error, (pose_of(b, "book").position - book).norm());
    }
  }
  // Jitter as the RMS step from frame to frame: the slow drift all poses share (the light, the
  // table frame's running estimate settling) is no jitter and no filter's business.
  const auto jitter = [](const std::vector<Eigen::Vector3d>& positions) {
    double sum = 0.0;
    for (std::size_t i = 1; i < positions.size(); ++i) sum += (positions[i] - positions[i - 1]).squaredNorm();
    return std::sqrt(sum / static_cast<double>(positions.size() - 1));
  };
  std::cout << "still cup: jitter " << 1000.0 * jitter(raw_cup) << " mm/frame raw, " << 1000.0 * jitter(filtered_cup)
            << " mm/frame filtered; book sliding at 0.1 m/s: worst error " << 1000.0 * raw_book_error << " mm raw, "
            << 1000.0 * filtered_book_error << " mm filtered\n";
  EXPECT_LT(jitter(filtered_cup), 0.5 * jitter(raw_cup));
  EXPECT_LT(filtered_book_error, raw_book_error + 0.003);
}

TEST(PerceptionPipeline, ReportsUnknownIdsAndRefusesFramesOfAnotherSize) {
  const auto clip = testing::scripted_clip(45, 45, 45);
  video_synthesis::DemonstrationRenderer renderer(clip.poses, clip.scene, video_synthesis::RenderOptions{});
  MarkerMap map = renderer.marker_map();
  const int plate = map.markers_of("plate").front().id;
  std::erase_if(map.markers, [](const MarkerPlacement& m) { return m.element == "plate"; });
  PerceptionPipeline pipeline(video_synthesis::calibration_of(video_synthesis::RenderOptions{}.camera), map);
  for (std::int64_t frame = 0; frame < 3; ++frame) {
    const FramePoses poses =
        pipeline.perceive({frame, static_cast<double>(frame) / testing::kFps, renderer.render(frame)});
    EXPECT_EQ(poses.elements.size(), 3U);  // hand, cup, book
  }
  const PerceptionReport report = pipeline.report();
  EXPECT_EQ(report.frames, 3);
  EXPECT_EQ(report.unknown_ids, (std::map<int, std::int64_t>{{plate, 3}}));
  EXPECT_EQ(report.frames_per_element.at("book"), 3);
  EXPECT_EQ(report.detections_per_id.at(map.markers_of("book").front().id), 3);
  EXPECT_EQ(report.frames_without_table_reference, 0);
  cv::Mat small;
  cv::resize(renderer.render(0), small, cv::Size(640, 360));
  EXPECT_THROW((void)pipeline.perceive({3, 0.1, small}), InvalidInputError);
  EXPECT_EQ(pipeline.report().frames, 3) << "a refused frame is not counted";
}

}  // namespace
}  // namespace showme::perception
