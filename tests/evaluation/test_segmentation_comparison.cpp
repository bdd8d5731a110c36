// The success criterion: same activities, same primitives in order; the first difference named.
#include <gtest/gtest.h>

#include "segmentation_examples.hpp"
#include "showme/evaluation/segmentation_comparison.hpp"

namespace showme::testing {
namespace {

using evaluation::compare_segmentations;

Segmentation two_cups() {
  return segmentation_of({placement("cup_1", "tray", 30, 200), placement("cup_2", "tray", 260, 420)}, 480);
}

TEST(SegmentationComparison, IdenticalSegmentationsSucceedWithZeroBoundaryErrors) {
  const auto comparison = compare_segmentations(two_cups(), two_cups());
  EXPECT_TRUE(comparison.success);
  EXPECT_TRUE(comparison.first_difference.empty());
  EXPECT_EQ(comparison.boundary_errors_frames, (std::vector<std::uint64_t>{0, 0, 0, 0}));
}

TEST(SegmentationComparison, PosesAndUnitsAreIgnored) {
  auto got = two_cups();
  got.activities[0].primitives[0].relative_pose = Pose{};
  got.activities[0].units.push_back({30, 200, UnitKind::kHO, "cup_1", {}, std::nullopt, OoType::kNone, false});
  EXPECT_TRUE(compare_segmentations(two_cups(), got).success);
}

TEST(SegmentationComparison, BoundaryErrorsAreAbsoluteFrameDifferencesPerActivity) {
  auto got = two_cups();
  got.activities[0].start_frame = 36;
  got.activities[0].end_frame = 190;
  got.activities[1].end_frame = 425;
  const auto comparison = compare_segmentations(two_cups(), got);
  EXPECT_TRUE(comparison.success);
  EXPECT_EQ(comparison.boundary_errors_frames, (std::vector<std::uint64_t>{6, 10, 0, 5}));
}

TEST(SegmentationComparison, ASwappedPrimitiveFailsNamingActivityAndPrimitive) {
  auto got = two_cups();
  got.activities[1].primitives[2] = move_away("cup_2");
  const auto comparison = compare_segmentations(two_cups(), got);
  EXPECT_FALSE(comparison.success);
  EXPECT_EQ(comparison.first_difference,
            "activity 2 (cup_2), primitive 3: expected move_to(cup_2, tray), got move_away(cup_2)");
}

TEST(SegmentationComparison, AnExtraPrimitiveOrAMissingOneFails) {
  auto got = two_cups();
  got.activities[0].primitives.push_back(move_away("cup_1"));
  EXPECT_EQ(compare_segmentations(two_cups(), got).first_difference,
            "activity 1 (cup_1), primitive 5: expected the end of the activity, got move_away(cup_1)");
  got = two_cups();
  got.activities[0].primitives.pop_back();
  EXPECT_EQ(compare_segmentations(two_cups(), got).first_difference,
            "activity 1 (cup_1), primitive 4: expected release(cup_1), got the end of the activity");
}

TEST(SegmentationComparison, AnExtraActivityFailsAndTheRestStillMatchForBoundaries) {
  auto got = two_cups();
  got.activities.push_back(placement("cup_1", "tray", 430, 470));
  const auto comparison = compare_segmentations(two_cups(), got);
  EXPECT_FALSE(comparison.success);
  EXPECT_EQ(comparison.first_difference,
            "activity count: expected 2, got 3 (extra activity 3: cup_1 frames 430-470: move_to(cup_1), grasp(cup_1), "
            "move_to(cup_1, tray), release(cup_1))");
  EXPECT_EQ(comparison.boundary_errors_frames, (std::vector<std::uint64_t>{0, 0, 0, 0}));
}

TEST(SegmentationComparison, AMissingActivityFails) {
  const auto got = segmentation_of({placement("cup_1", "tray", 30, 200)}, 480);
  const auto comparison = compare_segmentations(two_cups(), got);
  EXPECT_FALSE(comparison.success);
  EXPECT_EQ(comparison.first_difference.rfind("activity count: expected 2, got 1 (missing activity 2: cup_2", 0), 0u)
      << comparison.first_difference;
}

TEST(SegmentationComparison, AnotherHeldObjectIsTheFirstDifference) {
  auto got = two_cups();
  got.activities[0] = placement("tray", "cup_2", 30, 200);
  EXPECT_EQ(compare_segmentations(two_cups(), got)
                .first_difference.rfind("activity 1 (cup_1): expected held object cup_1, got tray", 0),
            0u);
}

TEST(SegmentationComparison, ASplitActivityMatchesTheLargestOverlapForBoundaries) {
  const auto expected = segmentation_of({placement("cup_1", "tray", 30, 200)}, 300);
  const auto got = segmentation_of({placement("cup_1", "tray", 30, 80), placement("cup_1", "tray", 90, 205)}, 300);
  const auto matches = evaluation::match_activities(expected, got);
  ASSERT_EQ(matches.size(), 1u);
  EXPECT_EQ(matches[0].got, 1u);
  EXPECT_EQ(compare_segmentations(expected, got).boundary_errors_frames, (std::vector<std::uint64_t>{60, 5}));
}

TEST(SegmentationComparison, PrimitivesAreDescribedAsInTheSpec) {
  EXPECT_EQ(evaluation::describe_primitive(move_to("cup")), "move_to(cup)");
  EXPECT_EQ(evaluation::describe_primitive(move_to("cup", "tray")), "move_to(cup, tray)");
  EXPECT_EQ(evaluation::describe_primitive({PrimitiveType::kMovePattern, "sponge", "cooker", std::nullopt, {}}),
            "move_pattern(sponge, cooker)");
}

}  // namespace
}  // namespace showme::testing
