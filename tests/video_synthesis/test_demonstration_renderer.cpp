// Rendered frames judged as perception would judge them: OpenCV's ArUco detector must find the
// markers, and solvePnP with the written calibration must put them where the pose stream says.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>

#include "marker_measurement.hpp"
#include "showme/core/error.hpp"
#include "showme/video_synthesis/demonstration_renderer.hpp"

namespace showme::video_synthesis {
namespace {

using testing::angle_difference_deg;
using testing::detect_markers;
using testing::marker_pose_in_table;
using testing::pose_at;
using testing::yaw_of;

SceneDescription three_element_scene() {
  SceneDescription scene;
  scene.hands = {"hand"};
  scene.objects = {{"cup", std::array<double, 3>{0.08, 0.08, 0.10}}, {"book", std::array<double, 3>{0.12, 0.09, 0.03}}};
  return scene;
}

struct Placement {
  std::string element;
  Pose pose;
};

// Frames 0..n-1; element i moves by velocity[i] metres per frame from its pose at the middle frame.
PoseStream stream_of(const std::vector<Placement>& placements, int frames = 1,
                     const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero()) {
  PoseStream stream;
  for (int frame = 0; frame < frames; ++frame) {
    for (const auto& placement : placements) {
      PoseSample sample;
      sample.frame = frame;
      sample.time_s = frame / 30.0;
      sample.element = placement.element;
      sample.pose = placement.pose;
      sample.pose.position += velocity * (frame - frames / 2);
      stream.samples.push_back(sample);
    }
  }
  return stream;
}

constexpr int kHandId = 0;  // default map: hands first, then objects in scene order
constexpr int kCupId = 1;

const std::vector<Placement> kPlacements = {
    {"hand", pose_at(0.25, -0.05, 0.12, 30.0)},
    {"cup", pose_at(-0.30, -0.05, 0.05, -20.0)},  // objects: box centres, resting on the table
    {"book", pose_at(-0.05, 0.20, 0.015, 65.0)},
};

struct Accuracy {
  double worst_position_m{0.0};
  double worst_lateral_m{0.0};
  double worst_yaw_deg{0.0};
  int found{0};
};

// Every marker of the map, and the table reference, compared with where the stream puts it.
Accuracy measure(const cv::Mat& image, const PoseStream& stream, std::int64_t frame, const perception::MarkerMap& map,
                 const CameraModel& camera) {
  const auto detections = detect_markers(image);
  Accuracy accuracy;
  const auto compare = [&](int id, double side, const Pose& truth, const std::string& what) {
    const auto found = detections.find(id);
    EXPECT_NE(found, detections.end()) << "marker " << id << " (" << what << ") not detected";
    if (found == detections.end()) return;
    ++accuracy.found;
    const Pose measured = marker_pose_in_table(found->second, side, camera);
    const Eigen::Vector3d error = measured.position - truth.position;
    const double yaw_error = angle_difference_deg(yaw_of(measured), yaw_of(truth));
    std::cout << "  marker " << id << " (" << what << "): position error " << error.transpose() * 1000.0
              << " mm, yaw error " << yaw_error << " deg\n";
    accuracy.worst_position_m = std::max(accuracy.worst_position_m, error.norm());
    accuracy.worst_lateral_m = std::max(accuracy.worst_lateral_m, error.head<2>().norm());
    accuracy.worst_yaw_deg = std::max(accuracy.worst_yaw_deg, yaw_error);
  };
  for (const auto& marker : map.markers) {
    for (const auto& sample : stream.samples) {
      if (sample.frame == frame && sample.element == marker.element) {
        compare(marker.id, marker.side, sample.pose * marker.element_from_marker, marker.element);
      }
    }
  }
  if (map.table_reference)
    compare(map.table_reference->id, map.table_reference->side, map.table_reference->table_from_marker, "table");
  return accuracy;
}

std::filesystem::path written_calibration(const CameraModel& camera) {
  const auto path =
      std::filesystem::temp_directory_path() / ("showme_vs_renderer_" + std::to_string(::getpid()) + ".yaml");
  write_calibration(camera, path);
  return path;
}

TEST(DemonstrationRenderer, CleanFrameMarkersAreDetectedAndSolvePnpRecoversTheirPoses) {
  RenderOptions options;
  options.effects = RenderEffects::none();
  const auto stream = stream_of(kPlacements);
  DemonstrationRenderer renderer(stream, three_element_scene(), options);
  const cv::Mat image = renderer.render(0);
  ASSERT_EQ(image.size(), cv::Size(1280, 720));
  ASSERT_EQ(image.type(), CV_8UC3);

  // Perception's view: the calibration as read back from the file.
  const auto path = written_calibration(options.camera);
  const CameraModel camera = read_calibration(path);
  std::filesystem::remove(path);
  const Accuracy accuracy = measure(image, stream, 0, renderer.marker_map(), camera);
  std::cout << "clean: worst position error " << accuracy.worst_position_m * 1000.0 << " mm (lateral "
            << accuracy.worst_lateral_m * 1000.0 << " mm), worst yaw error " << accuracy.worst_yaw_deg << " deg\n";
  EXPECT_EQ(accuracy.found, 4);  // hand, cup, book, table reference
  // Depth is the weak axis: cv::aruco's sub-pixel corners sit ~0.1 px inside the black square's
  // true edge (the rendered edges are within 0.07 px of the projection), so markers read a few
  // millimetres too far from the camera, and lateral errors follow along the viewing ray.
  EXPECT_LT(accuracy.worst_lateral_m, 0.002);
  EXPECT_LT(accuracy.worst_position_m, 0.006);
  EXPECT_LT(accuracy.worst_yaw_deg, 1.0);
}

TEST(DemonstrationRenderer, MovingMarkersWithBlurNoiseLightAndJpegAreStillFoundAndMeasured) {
  RenderOptions options;  // every effect on, at its default
  options.effects.frame_jpeg_quality = 85;
  // 12 cm/s diagonally: about 4 px/frame, so a 2 px smear at half-frame shutter.
  const auto stream = stream_of(kPlacements, 3, Eigen::Vector3d(0.003, 0.002, 0.0));
  DemonstrationRenderer renderer(stream, three_element_scene(), options);
  const Accuracy accuracy = measure(renderer.render(1), stream, 1, renderer.marker_map(), options.camera);
  std::cout << "effects: worst position error " << accuracy.worst_position_m * 1000.0 << " mm (lateral "
            << accuracy.worst_lateral_m * 1000.0 << " mm), worst yaw error " << accuracy.worst_yaw_deg << " deg\n";
  EXPECT_EQ(accuracy.found, 4);
  EXPECT_LT(accuracy.worst_lateral_m, 0.004);
  EXPECT_LT(accuracy.worst_position_m, 0.010);
  EXPECT_LT(accuracy.worst_yaw_deg, 2.0);
}

TEST(DemonstrationRenderer, FastMotionSmearsTheMarkerAlongItsPath) {
  RenderOptions options;
  options.effects = RenderEffects::none();
  options.effects.motion_blur.enabled = true;
  const std::vector<Placement> cup_only = {{"cup", pose_at(0.0, 0.0, 0.05, 0.0)}};
  const cv::Mat still = render_frame(stream_of(cup_only, 3), three_element_scene(), options, 1);
  // 1 m/s along table x: 30 px/frame, a 15 px smear along the image rows.
  const cv::Mat moving =
      render_frame(stream_of(cup_only, 3, Eigen::Vector3d(0.033, 0.0, 0.0)), three_element_scene(), options, 1);
  cv::Mat gx_still;
  cv::Mat gx_moving;
  cv::Mat grey_still;
  cv::Mat grey_moving;
  cv::cvtColor(still, grey_still, cv::COLOR_BGR2GRAY);
  cv::cvtColor(moving, grey_moving, cv::COLOR_BGR2GRAY);
  cv::Sobel(grey_still, gx_still, CV_32F, 1, 0);
  cv::Sobel(grey_moving, gx_moving, CV_32F, 1, 0);
  const cv::Rect centre(560, 280, 160, 160);
  cv::Mat gy_moving;
  cv::Sobel(grey_moving, gy_moving, CV_32F, 0, 1);
  // A smear keeps the total rise of an edge (L1) but spreads it out, so the gradient's energy drops.
  const double sharp = cv::norm(gx_still(centre), cv::NORM_L2);
  const double smeared = cv::norm(gx_moving(centre), cv::NORM_L2);
  EXPECT_LT(smeared, 0.5 * sharp) << "edges across the motion should soften";
  EXPECT_GT(cv::norm(gy_moving(centre), cv::NORM_L2), smeared) << "edges along the motion should stay sharper";
  EXPECT_TRUE(detect_markers(still).contains(kCupId));
}

TEST(DemonstrationRenderer, AHandOverAnObjectHidesItsMarker) {
  RenderOptions options;
  options.effects = RenderEffects::none();
  const auto scene = three_element_scene();
  const Pose cup = pose_at(0.05, 0.0, 0.05, 10.0);
  const cv::Mat uncovered = render_frame(stream_of({{"cup", cup}}), scene, options, 0);
  ASSERT_TRUE(detect_markers(uncovered).contains(kCupId));
  // The hand hovers just above the cup, its palm over the cup's marker.
  const cv::Mat covered =
      render_frame(stream_of({{"cup", cup}, {"hand", pose_at(0.05, 0.0, 0.15, 80.0)}}), scene, options, 0);
  const auto detections = detect_markers(covered);
  EXPECT_FALSE(detections.contains(kCupId));
  EXPECT_TRUE(detections.contains(kHandId));  // the hand's own marker is on top
  // Half covered by the fingers (the hand 6 cm to the side, fingers over the cup): still hidden,
  // because a marker with a cut-off border is not a marker.
  const cv::Mat fingers =
      render_frame(stream_of({{"cup", cup}, {"hand", pose_at(-0.04, 0.0, 0.15, 0.0)}}), scene, options, 0);
  EXPECT_FALSE(detect_markers(fingers).contains(kCupId));
}

TEST(DemonstrationRenderer, AnElementWithoutARowHasLeftTheViewAndIsNotDrawn) {
  RenderOptions options;
  options.effects = RenderEffects::none();
  PoseStream stream = stream_of(kPlacements, 2);
  std::erase_if(stream.samples, [](const PoseSample& sample) { return sample.frame == 1 && sample.element == "cup"; });
  DemonstrationRenderer renderer(stream, three_element_scene(), options);
  EXPECT_TRUE(detect_markers(renderer.render(0)).contains(kCupId));
  const auto later = detect_markers(renderer.render(1));
  EXPECT_FALSE(later.contains(kCupId));
  EXPECT_TRUE(later.contains(kHandId));
  EXPECT_THROW((void)renderer.render(2), InvalidInputError);
}

TEST(DemonstrationRenderer, SameSeedSamePixelsOtherSeedOtherNoise) {
  RenderOptions options;
  const auto stream = stream_of(kPlacements, 3, Eigen::Vector3d(0.002, 0.0, 0.0));
  const auto scene = three_element_scene();
  const cv::Mat a = render_frame(stream, scene, options, 1);
  const cv::Mat b = render_frame(stream, scene, options, 1);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  options.effects.seed = 2;
  const cv::Mat c = render_frame(stream, scene, options, 1);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
}

TEST(DemonstrationRenderer, ElementsFarOutsideTheFieldAreNotFoldedBackIntoTheImage) {
  RenderOptions options;
  options.effects = RenderEffects::none();
  const auto scene = three_element_scene();
  // An element the scene does not list is not drawn: the bare table.
  const cv::Mat empty = render_frame(stream_of({{"ghost", pose_at(0.0, 0.0, 0.0, 0.0)}}), scene, options, 0);
  for (const double x : {1.5, 2.5, 4.0}) {
    const cv::Mat far = render_frame(stream_of({{"book", pose_at(x, 0.3, 0.0, 0.0)}}), scene, options, 0);
    EXPECT_EQ(cv::norm(far, empty, cv::NORM_INF), 0.0) << "at x = " << x;
  }
  const cv::Mat above =
      render_frame(stream_of({{"book", pose_at(0.0, 0.0, 1.5, 0.0)}}), scene, options, 0);  // behind the camera
  EXPECT_EQ(cv::norm(above, empty, cv::NORM_INF), 0.0);
}

TEST(DemonstrationRenderer, RendersSeveralFramesPerSecondWithEveryEffect) {
  RenderOptions options;
  const auto stream = stream_of(kPlacements, 12, Eigen::Vector3d(0.004, -0.002, 0.0));
  DemonstrationRenderer renderer(stream, three_element_scene(), options);
  (void)renderer.render(0);  // marker images cached
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t frame = 1; frame < renderer.frame_count(); ++frame) (void)renderer.render(frame);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  const double per_frame = elapsed.count() / static_cast<double>(renderer.frame_count() - 1);
  std::cout << "render: " << per_frame * 1000.0 << " ms per 1280x720 frame (" << 1.0 / per_frame << " fps)\n";
  EXPECT_LT(per_frame, 0.5);  // loose: the machine is shared
}

}  // namespace
}  // namespace showme::video_synthesis
