// Gap filling (docs/algorithm.md, "Pose tracks and gaps"): up to max_gap = 10 missing frames
// between detections are interpolated exactly as p1 + (p2 - p1) * ((j - f1) / (f2 - f1)); 11 are
// not; nothing is extrapolated.
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "random_tracks.hpp"
#include "showme/core/error.hpp"
#include "showme/infotheory/gap_filler.hpp"

namespace showme::infotheory {
namespace {

constexpr int kMaxGap = 10;

Pose pose_at(double x, double y, double z) { return Pose{Eigen::Vector3d(x, y, z), Eigen::Quaterniond::Identity()}; }

// Detections at `first` and `second` only, in a track of `length` frames.
Track two_detections(std::size_t length, std::size_t first, const Pose& first_pose, std::size_t second,
                     const Pose& second_pose) {
  Track track(length);
  track[first] = first_pose;
  track[second] = second_pose;
  return track;
}

TEST(GapFiller, TenMissingFramesAreInterpolatedWithTheExactFormula) {
  // Frames 3 and 14: frames 4 ... 13 (ten) are missing.
  const Pose p1 = pose_at(0.013, -0.271, 0.05);
  const Pose p2 = pose_at(-0.117, 0.093, 0.0);
  const Track filled = fill_gaps(two_detections(20, 3, p1, 14, p2), kMaxGap);
  for (int j = 4; j < 14; ++j) {
    ASSERT_TRUE(filled[static_cast<std::size_t>(j)].has_value()) << "frame " << j;
    const double fraction = static_cast<double>(j - 3) / static_cast<double>(14 - 3);
    for (int axis = 0; axis < 3; ++axis) {
      // Bit-exact: the method fixes the arithmetic, not just the value.
      const double expected = p1.position[axis] + (p2.position[axis] - p1.position[axis]) * fraction;
      EXPECT_EQ(filled[static_cast<std::size_t>(j)]->position[axis], expected) << "frame " << j << " axis " << axis;
    }
  }
  EXPECT_EQ(filled[3]->position, p1.position);
  EXPECT_EQ(filled[14]->position, p2.position);
}

TEST(GapFiller, TheFormulaIsNotTheAlgebraicallyEqualOne) {
  // Guard that the test above can tell the formulas apart: for these values
  // p1 * (1 - t) + p2 * t differs from p1 + (p2 - p1) * t in the last bit for some frame.
  const double p1 = 0.013;
  const double p2 = -0.117;
  bool any_differs = false;
  for (int j = 4; j < 14; ++j) {
    const double t = static_cast<double>(j - 3) / 11.0;
    any_differs = any_differs || (p1 * (1.0 - t) + p2 * t != p1 + (p2 - p1) * t);
  }
  EXPECT_TRUE(any_differs);
}

TEST(GapFiller, ElevenMissingFramesStayMissing) {
  // Frames 3 and 15: frames 4 ... 14 (eleven) are missing.
  const Track filled = fill_gaps(two_detections(20, 3, pose_at(0, 0, 0), 15, pose_at(1, 1, 1)), kMaxGap);
  EXPECT_TRUE(filled[3].has_value());
  for (std::size_t j = 4; j < 15; ++j) {
    EXPECT_FALSE(filled[j].has_value()) << "frame " << j;
  }
  EXPECT_TRUE(filled[15].has_value());
}

TEST(GapFiller, NothingIsExtrapolated) {
  const Track filled = fill_gaps(two_detections(20, 5, pose_at(0, 0, 0), 7, pose_at(0.02, 0, 0)), kMaxGap);
  for (std::size_t j = 0; j < 5; ++j) {
    EXPECT_FALSE(filled[j].has_value()) << "frame " << j;
  }
  ASSERT_TRUE(filled[6].has_value());
  EXPECT_EQ(filled[6]->position.x(), 0.0 + (0.02 - 0.0) * 0.5);
  for (std::size_t j = 8; j < 20; ++j) {
    EXPECT_FALSE(filled[j].has_value()) << "frame " << j;
  }
}

TEST(GapFiller, OrientationIsSlerped) {
  Pose p1 = pose_at(0, 0, 0);
  Pose p2 = pose_at(0, 0, 0);
  p2.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()));
  const Track filled = fill_gaps(two_detections(5, 0, p1, 4, p2), kMaxGap);
  ASSERT_TRUE(filled[1].has_value());
  // A quarter of the way through a 90 degree turn about z.
  const Eigen::AngleAxisd turned(filled[1]->orientation);
  EXPECT_NEAR(turned.angle(), M_PI / 8.0, 1e-12);
  EXPECT_NEAR(std::abs(turned.axis().z()), 1.0, 1e-12);
}

TEST(GapFiller, StreamingDecidesAsSoonAsPossible) {
  GapFiller filler(kMaxGap);
  // Before the first detection: decided (missing) at once.
  std::vector<TrackSample> decided = filler.push(std::nullopt);
  ASSERT_EQ(decided.size(), 1U);
  EXPECT_FALSE(decided[0].pose.has_value());
  // A detection is final at once.
  decided = filler.push(pose_at(0, 0, 0));
  ASSERT_EQ(decided.size(), 1U);
  EXPECT_EQ(decided[0].frame, 1);
  // Ten missing frames wait...
  for (int i = 0; i < kMaxGap; ++i) {
    EXPECT_TRUE(filler.push(std::nullopt).empty());
  }
  // ...the eleventh settles all eleven as missing, and later ones come out one by one.
  decided = filler.push(std::nullopt);
  ASSERT_EQ(decided.size(), static_cast<std::size_t>(kMaxGap + 1));
  EXPECT_EQ(decided.front().frame, 2);
  EXPECT_EQ(decided.back().frame, 12);
  EXPECT_EQ(filler.push(std::nullopt).size(), 1U);
  // A short gap is filled when its closing detection arrives.
  EXPECT_EQ(filler.push(pose_at(1, 0, 0)).size(), 1U);
  EXPECT_TRUE(filler.push(std::nullopt).empty());
  decided = filler.push(pose_at(3, 0, 0));
  ASSERT_EQ(decided.size(), 2U);
  EXPECT_EQ(decided[0].frame, 15);
  EXPECT_EQ(decided[0].pose->position.x(), 2.0);
  // A trailing gap is missing at the end of the stream.
  EXPECT_TRUE(filler.push(std::nullopt).empty());
  decided = filler.finish();
  ASSERT_EQ(decided.size(), 1U);
  EXPECT_FALSE(decided[0].pose.has_value());
}

TEST(GapFiller, RandomTracksKeepDetectionsAndFillOnlyShortGaps) {
  testing::RandomTrackShape shape;
  shape.frames = 5000;
  shape.gap_start_probability = 0.05;
  for (const std::uint64_t seed : {3U, 11U, 99U}) {
    const Track detections = testing::random_detections(seed, shape);
    const Track filled = fill_gaps(detections, kMaxGap);
    ASSERT_EQ(filled.size(), detections.size());
    std::optional<std::size_t> previous;
    for (std::size_t frame = 0; frame < detections.size(); ++frame) {
      if (!detections[frame]) {
        continue;
      }
      EXPECT_EQ(filled[frame]->position, detections[frame]->position);
      if (previous) {
        const std::size_t missing = frame - *previous - 1;
        for (std::size_t j = *previous + 1; j < frame; ++j) {
          EXPECT_EQ(filled[j].has_value(), missing <= static_cast<std::size_t>(kMaxGap))
              << "seed " << seed << " frame " << j;
        }
      }
      previous = frame;
    }
  }
}

TEST(GapFiller, RejectsNonFinitePoses) {
  Track track(3);
  track[1] = pose_at(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_THROW((void)fill_gaps(track, kMaxGap), InvalidInputError);
  EXPECT_THROW(GapFiller(-1), InvalidInputError);
}

}  // namespace
}  // namespace showme::infotheory
