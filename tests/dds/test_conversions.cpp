// Conversions between domain types and C samples, in one process: values that no sane writer
// sends are refused with a clear error instead of becoming invalid C++ values.
#include <gtest/gtest.h>

#include "sample_values.hpp"
#include "showme/dds/conversions.hpp"
#include "showme/dds/detail/owned_sample.hpp"
#include "showme/dds/topic_traits.hpp"

namespace showme::testing {
namespace {

template <class T>
T through_c(const T& value) {
  dds::detail::OwnedSample<typename dds::TopicTraits<T>::CType> sample(dds::TopicTraits<T>::descriptor());
  dds::to_c(value, sample.get());
  T back;
  dds::from_c(sample.get(), back);
  return back;
}

TEST(Conversions, EveryTopicTypeSurvivesTheCStruct) {
  EXPECT_EQ(through_c(sample_frame_poses()), sample_frame_poses());
  EXPECT_EQ(through_c(sample_scene_graph()), sample_scene_graph());
  EXPECT_EQ(through_c(sample_segmentation()), sample_segmentation());
  EXPECT_EQ(through_c(sample_task_plan()), sample_task_plan());
  EXPECT_EQ(through_c(sample_plan_request()), sample_plan_request());
  EXPECT_EQ(through_c(sample_plan_reply()), sample_plan_reply());
  const dds::Ping ping{3, 41, {0, 1, 0xee, 0xff}};
  EXPECT_EQ(through_c(ping), ping);
  EXPECT_EQ(through_c(dds::Ping{}), dds::Ping{});
}

TEST(Conversions, EnumValueOutOfRangeIsRefused) {
  dds::detail::OwnedSample<showme_v2_SceneGraph> sample(&showme_v2_SceneGraph_desc);
  dds::to_c(sample_scene_graph(), sample.get());
  sample.get().graph_topology = static_cast<showme_v2_Topology>(7);
  SceneGraph back;
  try {
    dds::from_c(sample.get(), back);
    FAIL() << "an out-of-range topology was accepted";
  } catch (const InvalidInputError& error) {
    EXPECT_STREQ(error.what(), "received Topology value 7 is out of range 0..3");
  }
}

TEST(Conversions, EmptyBackgroundMeansNoBackground) {
  InteractionUnit unit{1, 2, UnitKind::kHO, "cup", {}, std::nullopt, OoType::kNone, false};
  showme_v2_InteractionUnit c_unit{};
  dds::to_c(unit, c_unit);
  InteractionUnit back;
  dds::from_c(c_unit, back);
  dds_sample_free(&c_unit, &showme_v2_InteractionUnit_desc, DDS_FREE_CONTENTS);
  EXPECT_EQ(back, unit);
}

}  // namespace
}  // namespace showme::testing
