// Frame classes from units or, without units, from activities and their placements; the
// confusion table counts every frame once.
#include <gtest/gtest.h>

#include "segmentation_examples.hpp"
#include "showme/evaluation/interaction_confusion.hpp"

namespace showme::testing {
namespace {

using evaluation::ConfusionTable;
using evaluation::InteractionClass;

InteractionUnit unit(std::uint64_t start, std::uint64_t end, UnitKind kind) {
  InteractionUnit result;
  result.start_frame = start;
  result.end_frame = end;
  result.kind = kind;
  result.object = "cup";
  if (kind == UnitKind::kHOO) {
    result.background = "tray";
    result.oo = OoType::kSignificant;
  }
  return result;
}

TEST(InteractionConfusion, FrameClassesComeFromUnitsWhenTheActivityHasThem) {
  auto activity = placement("cup", "tray", 2, 7);
  activity.units = {unit(2, 4, UnitKind::kHO), unit(5, 7, UnitKind::kHOO)};
  const auto classes = evaluation::frame_classes(segmentation_of({activity}, 10), 10);
  using enum InteractionClass;
  EXPECT_EQ(classes, (std::vector<InteractionClass>{kIdle, kIdle, kHO, kHO, kHO, kHOO, kHOO, kHOO, kIdle, kIdle}));
}

TEST(InteractionConfusion, WithoutUnitsFramesNearThePlacementTargetAreHOO) {
  const auto near = [](const std::string& object, const std::string& background, std::uint64_t frame) {
    EXPECT_EQ(object, "cup");
    EXPECT_EQ(background, "tray");
    return frame >= 5;
  };
  const auto segmentation = segmentation_of({placement("cup", "tray", 2, 7)}, 9);
  using enum InteractionClass;
  EXPECT_EQ(evaluation::frame_classes(segmentation, 9, near),
            (std::vector<InteractionClass>{kIdle, kIdle, kHO, kHO, kHO, kHOO, kHOO, kHOO, kIdle}));
  EXPECT_EQ(evaluation::frame_classes(segmentation, 9),
            (std::vector<InteractionClass>{kIdle, kIdle, kHO, kHO, kHO, kHO, kHO, kHO, kIdle}));
  auto carry = placement("cup", "tray", 1, 3);
  carry.primitives = {move_to("cup"), grasp("cup"), move_away("cup"), release("cup")};
  EXPECT_EQ(evaluation::frame_classes(segmentation_of({carry}, 5), 5, near),
            (std::vector<InteractionClass>{kIdle, kHO, kHO, kHO, kIdle}));
}

TEST(InteractionConfusion, CountsEveryFrameOfTheLongerSegmentation) {
  auto expected = placement("cup", "tray", 2, 7);
  expected.units = {unit(2, 4, UnitKind::kHO), unit(5, 7, UnitKind::kHOO)};
  auto got = placement("cup", "tray", 3, 8);
  got.units = {unit(3, 6, UnitKind::kHO), unit(7, 8, UnitKind::kHOO)};
  ConfusionTable table;
  table.add(segmentation_of({expected}, 10), segmentation_of({got}, 12));
  using enum InteractionClass;
  EXPECT_EQ(table.total(), 12u);
  EXPECT_EQ(table.count(kIdle, kIdle), 5u);  // 0, 1, 9, 10, 11
  EXPECT_EQ(table.count(kIdle, kHOO), 1u);   // 8
  EXPECT_EQ(table.count(kHO, kIdle), 1u);    // 2
  EXPECT_EQ(table.count(kHO, kHO), 2u);      // 3, 4
  EXPECT_EQ(table.count(kHOO, kHO), 2u);     // 5, 6
  EXPECT_EQ(table.count(kHOO, kHOO), 1u);    // 7
  EXPECT_DOUBLE_EQ(table.accuracy(), 8.0 / 12.0);
  EXPECT_DOUBLE_EQ(table.row_fraction(kHOO, kHO), 2.0 / 3.0);
  ConfusionTable twice = table;
  twice.merge(table);
  EXPECT_EQ(twice.count(kHOO, kHO), 4u);
  EXPECT_EQ(twice.total(), 24u);
}

}  // namespace
}  // namespace showme::testing
