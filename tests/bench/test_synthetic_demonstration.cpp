// The benches' synthetic demonstration: named tracks of the asked length, the same for the same
// seed, and gaps that filling closes (short dropouts) or leaves (long occlusions).
#include <gtest/gtest.h>

#include "showme/bench/synthetic_demonstration.hpp"

namespace showme::testing {
namespace {

using bench::synthetic_demonstration;

TEST(SyntheticDemonstration, NamedTracksOfTheAskedLength) {
  const infotheory::InformationParameters parameters;
  const auto demonstration = synthetic_demonstration(2, 3, 7, 900, parameters);
  ASSERT_EQ(demonstration.hands.size(), 2U);
  ASSERT_EQ(demonstration.objects.size(), 3U);
  EXPECT_EQ(demonstration.hands[1].name, "hand2");
  EXPECT_EQ(demonstration.objects[2].name, "object3");
  for (const auto& track : demonstration.objects) EXPECT_EQ(track.track.size(), 900U);
  // Gap filling closes every short dropout and no long one opens where there was none.
  EXPECT_GT(demonstration.detections_missing, 0U);
  EXPECT_LE(demonstration.frames_absent, demonstration.detections_missing);
}

TEST(SyntheticDemonstration, TheSameSeedGivesTheSameDemonstration) {
  const infotheory::InformationParameters parameters;
  const auto a = synthetic_demonstration(1, 4, 11, 600, parameters);
  const auto b = synthetic_demonstration(1, 4, 11, 600, parameters);
  const auto c = synthetic_demonstration(1, 4, 12, 600, parameters);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  bool differs_from_c = false;
  for (std::size_t o = 0; o < a.objects.size(); ++o) {
    for (std::size_t f = 0; f < 600; ++f) {
      const auto& pa = a.objects[o].track[f];
      const auto& pb = b.objects[o].track[f];
      ASSERT_EQ(pa.has_value(), pb.has_value());
      if (pa) {
        ASSERT_EQ(pa->position, pb->position);
      }
      const auto& pc = c.objects[o].track[f];
      if (pa.has_value() != pc.has_value() || (pa && pa->position != pc->position)) differs_from_c = true;
    }
  }
  EXPECT_TRUE(differs_from_c);
  EXPECT_EQ(a.detections_missing, b.detections_missing);
}

}  // namespace
}  // namespace showme::testing
