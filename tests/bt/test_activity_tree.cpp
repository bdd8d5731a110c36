#include <gtest/gtest.h>

#include "cashier_example.hpp"
#include "showme/bt/activity_tree.hpp"
#include "showme/core/error.hpp"

namespace showme::bt {
namespace {

TEST(ActivityTree, IsARootSequenceOfOneSequencePerActivityWithOneActionPerPrimitive) {
  const auto plan = testing::cashier_plan();
  const BehaviorTree tree = build_behavior_tree(plan);
  EXPECT_EQ(tree.id, "showme_task");
  EXPECT_EQ(tree.root.kind, "Sequence");
  ASSERT_EQ(tree.root.children.size(), 2U);
  EXPECT_EQ(tree.root.children[0].name, "activity_1(right_hand, bottle)");
  EXPECT_EQ(tree.root.children[1].name, "activity_2(left_hand, cup)");
  std::vector<std::string> kinds;
  for (const auto& activity : tree.root.children) {
    EXPECT_EQ(activity.kind, "Sequence");
    EXPECT_TRUE(activity.ports.empty());
    for (const auto& action : activity.children) {
      kinds.push_back(action.kind);
    }
  }
  EXPECT_EQ(kinds, (std::vector<std::string>{"MoveTo", "Grasp", "MoveTo", "MovePattern", "MoveTo", "Release", "MoveTo",
                                             "Grasp", "MoveAway", "Release"}));
}

TEST(ActivityTree, ActivitiesOfRecoversThePlan) {
  const auto plan = testing::cashier_plan();
  EXPECT_EQ(activities_of(build_behavior_tree(plan, "cashier")), plan);
}

TEST(ActivityTree, RejectsPlansItCannotRepresent) {
  EXPECT_THROW(static_cast<void>(build_behavior_tree({})), InvalidInputError);
  auto empty_activity = testing::cashier_plan();
  empty_activity[1].primitives.clear();
  EXPECT_THROW(static_cast<void>(build_behavior_tree(empty_activity)), InvalidInputError);
  for (const char* hand : {"", "hand(1)", "left,right", "two\nlines"}) {
    auto plan = testing::cashier_plan();
    plan[0].hand = hand;
    EXPECT_THROW(static_cast<void>(build_behavior_tree(plan)), InvalidInputError) << hand;
  }
  EXPECT_THROW(static_cast<void>(build_behavior_tree(testing::cashier_plan(), "")), InvalidInputError);
}

TEST(ActivityTree, ErrorNamesTheActivityAndPrimitive) {
  auto plan = testing::cashier_plan();
  plan[1].primitives[2].relative_pose.reset();  // move_away without its release pose
  try {
    static_cast<void>(build_behavior_tree(plan));
    FAIL() << "no exception";
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find("activity 2: primitive 3"), std::string::npos) << error.what();
  }
}

TEST(ActivityTree, ActivitiesOfRejectsTreesOfAnotherShape) {
  const auto good = build_behavior_tree(testing::cashier_plan());
  auto fallback_root = good;
  fallback_root.root.kind = "Fallback";
  EXPECT_THROW(static_cast<void>(activities_of(fallback_root)), InvalidInputError);
  for (const char* name :
       {"", "activity_1", "activity_(right_hand, bottle)", "activity_1(right_hand bottle)",
        "activity_x(right_hand, bottle)", "step_1(right_hand, bottle)", "activity_1(right_hand, )"}) {
    auto renamed = good;
    renamed.root.children[0].name = name;
    EXPECT_THROW(static_cast<void>(activities_of(renamed)), InvalidInputError) << name;
  }
  auto nested = good;
  nested.root.children[0].children[0] = good.root.children[1];
  EXPECT_THROW(static_cast<void>(activities_of(nested)), InvalidInputError);
}

}  // namespace
}  // namespace showme::bt
