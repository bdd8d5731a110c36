// Aggregation per task, context and overall; a failing analysis is a failure, not an
// abort; results keep input order whatever the threads do.
#include <gtest/gtest.h>

#include <stdexcept>

#include "scripted_demonstration.hpp"
#include "segmentation_examples.hpp"
#include "showme/evaluation/evaluation_report.hpp"
#include "showme/evaluation/evaluation_summary.hpp"

namespace showme::testing {
namespace {

using namespace showme::evaluation;

MethodOutcome outcome(bool success, std::vector<std::uint64_t> errors, std::string difference = {}) {
  MethodOutcome result;
  result.comparison = {success, std::move(difference), std::move(errors)};
  return result;
}

DemonstrationOutcome demonstration(std::string id, std::string task, int order, std::string context, int number,
                                   bool showme_success, bool velocity_success) {
  DemonstrationOutcome result;
  result.labels = {std::move(id), std::move(task), std::move(context), order, number};
  result.showme = outcome(showme_success, {1, 3}, showme_success ? "" : "activity count: expected 1, got 0");
  result.velocity = outcome(velocity_success, {10, 20});
  return result;
}

TEST(EvaluationSummary, GroupsByTaskContextAndTheThreeToFiveSubset) {
  const auto summary = summarize(0.03, 0.0,
                                 {demonstration("a", "3 toast", 2, "kitchen", 3, true, false),
                                  demonstration("b", "1 move a cup", 0, "kitchen", 1, true, true),
                                  demonstration("c", "3 mark a profile", 7, "workshop", 3, false, false),
                                  demonstration("d", "3 toast", 2, "kitchen", 3, true, true)});
  ASSERT_EQ(summary.tasks.size(), 3u);
  EXPECT_EQ(summary.tasks[0].name, "1 move a cup");
  EXPECT_EQ(summary.tasks[1].name, "3 toast");
  EXPECT_EQ(summary.tasks[1].showme.demonstrations, 2u);
  EXPECT_DOUBLE_EQ(summary.tasks[1].velocity.success_rate(), 0.5);
  ASSERT_EQ(summary.contexts.size(), 2u);
  EXPECT_EQ(summary.contexts[0].name, "kitchen");
  EXPECT_EQ(summary.contexts[1].showme.successes, 0u);
  ASSERT_EQ(summary.extra.size(), 1u);
  EXPECT_EQ(summary.extra[0].showme.demonstrations, 3u);
  EXPECT_DOUBLE_EQ(summary.overall.showme.success_rate(), 0.75);
  EXPECT_EQ(summary.overall.showme.boundary_error_median(), 1.0);
  EXPECT_EQ(summary.overall.velocity.boundary_error_p95(), 20.0);
  EXPECT_EQ(summary.demonstrations[0].labels.id, "a");

  const EvaluationReport report{"test", {Method::kShowme, Method::kVelocity}, {summary}};
  const auto table = text_tables(report);
  EXPECT_NE(table.find("3 toast"), std::string::npos) << table;
  EXPECT_NE(table.find("75.0%"), std::string::npos) << table;
  EXPECT_NE(markdown_tables(report).find("| **overall** | **4** | **75.0%** | **50.0%** |"), std::string::npos)
      << markdown_tables(report);
  EXPECT_EQ(explanations(report).find("c [showme]: activity count: expected 1, got 0") != std::string::npos, true)
      << explanations(report);
  const auto reasons = failure_reasons(summary, Method::kShowme);
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_EQ(reasons[0].reason, "activity count: expected n, got m");
  DemonstrationOutcome renamed = demonstration("e", "4 cups_on_tray", 3, "kitchen", 4, false, true);
  renamed.showme->comparison.first_difference =
      "activity 1 (cup_1), primitive 3: expected move_to(cup_1, tray), got move_to(cup_1, bottle)";
  EXPECT_EQ(failure_reasons(summarize(0.0, 0.0, {renamed}), Method::kShowme).at(0).reason,
            "activity, primitive: expected move_to(o, bg), got move_to(o, bg) with another name");
}

TEST(EvaluationSummary, AnAnalysisThatThrowsIsAFailureWithItsMessageAndTheRunGoesOn) {
  // Nobody touches anything: showme's analysis refuses ("nothing to program").
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("cup", 0.3, 0.0).wait(120);
  DemonstrationInput input;
  input.labels = {"idle", "1 move a cup", "kitchen", 0, 1};
  input.poses = script.pose_stream();
  input.scene = scene_of({"hand"}, {"cup"});
  input.ground_truth =
      segmentation_of({placement("cup", "tray", 10, 100)}, static_cast<std::uint64_t>(script.frames()));
  const auto outcomes = evaluate_demonstrations(
      3,
      [&](std::size_t index) {
        if (index == 1) throw std::runtime_error("generator broke");
        return input;
      },
      [&](std::size_t index) {
        auto labels = input.labels;
        labels.id = index == 1 ? "broken" : labels.id;
        return labels;
      },
      EvaluationSettings{}, 2);
  ASSERT_EQ(outcomes.size(), 3u);
  ASSERT_TRUE(outcomes[0].showme);
  EXPECT_FALSE(outcomes[0].showme->comparison.success);
  EXPECT_NE(outcomes[0].showme->comparison.first_difference.find("analysis failed:"), std::string::npos);
  EXPECT_NE(outcomes[0].showme->comparison.first_difference.find("nothing to program"), std::string::npos);
  EXPECT_EQ(outcomes[0].showme->confusion.count(InteractionClass::kHO, InteractionClass::kIdle), 91u);
  ASSERT_TRUE(outcomes[0].velocity);
  EXPECT_EQ(outcomes[0].velocity->comparison.first_difference.rfind("activity count: expected 1, got 0", 0), 0u);
  EXPECT_EQ(outcomes[1].labels.id, "broken");
  EXPECT_EQ(outcomes[1].showme->comparison.first_difference, "demonstration not generated: generator broke");
  EXPECT_EQ(outcomes[2].labels.id, "idle");
}

TEST(EvaluationSummary, PassBysAreJudgedByWhetherThePassedObjectIsNamedAndBandedBySpeed) {
  // A cup carried to a tray past a bottle: the ground truth never names the bottle.
  ScriptedDemonstration script;
  script.place("hand", 0.0, -0.5, 0.08).place("cup", -0.4, 0.0).place("tray", 0.4, 0.0).place("bottle", 0.0, 0.12);
  script.wait(30).move_to({"hand"}, "hand", -0.4, 0.0, 40).wait(15);
  script.move_to({"hand", "cup"}, "cup", 0.33, 0.0, 70).wait(40);
  script.move({"hand"}, 0.0, -0.4, 40).wait(30);
  DemonstrationInput input;
  input.labels = {"pass", "1 move a cup", "kitchen", 0, 1};
  input.poses = script.pose_stream();
  input.scene = scene_of({"hand"}, {"cup", "tray", "bottle"});
  input.ground_truth =
      segmentation_of({placement("cup", "tray", 85, 195)}, static_cast<std::uint64_t>(script.frames()));
  input.pass_bys = {{"cup", "bottle", 0.35, 0.12}, {"cup", "tray", 0.05, 0.0}};
  const auto judged = evaluate_demonstration(input, EvaluationSettings{});
  ASSERT_TRUE(judged.showme);
  ASSERT_EQ(judged.showme->passed_object_absent.size(), 2u);
  EXPECT_TRUE(judged.showme->passed_object_absent[0]);   // the bottle is in no primitive
  EXPECT_FALSE(judged.showme->passed_object_absent[1]);  // the tray is: move_to(cup, tray)

  DemonstrationOutcome slow = demonstration("slow", "1 move_cup", 0, "kitchen", 1, true, false);
  slow.pass_bys = {{"cup", "bottle", 0.15, 0.1}};
  slow.showme->passed_object_absent = {true};
  slow.velocity->passed_object_absent = {false};
  DemonstrationOutcome fast = demonstration("fast", "1 move_cup", 0, "kitchen", 1, false, true);
  fast.pass_bys = {{"cup", "bottle", 0.72, 0.1}, {"cup", "plate", 0.78, 0.15}};
  fast.showme->passed_object_absent = {true, false};
  fast.velocity->passed_object_absent = {true, true};
  const auto summary =
      summarize(0.0, 0.0, {slow, fast, demonstration("none", "1 move_cup", 0, "kitchen", 1, true, true)});
  ASSERT_EQ(summary.pass_by_bands.size(), 2u);
  const auto& low = summary.pass_by_bands[0];
  EXPECT_NEAR(low.low_mps, 0.1, 1e-12);
  EXPECT_NEAR(low.high_mps, 0.2, 1e-12);
  EXPECT_EQ(low.pass_bys, 1u);
  EXPECT_EQ(low.showme.passed_object_absent, 1u);
  EXPECT_EQ(low.velocity.passed_object_absent, 0u);
  EXPECT_EQ(low.showme.demonstration_successes, 1u);
  const auto& high = summary.pass_by_bands[1];
  EXPECT_NEAR(high.low_mps, 0.7, 1e-12);
  EXPECT_EQ(high.pass_bys, 2u);
  EXPECT_EQ(high.showme.passed_object_absent, 1u);
  EXPECT_EQ(high.velocity.passed_object_absent, 2u);
  EXPECT_EQ(high.showme.demonstration_successes, 0u);
  EXPECT_EQ(high.velocity.demonstration_successes, 2u);

  EvaluationReport report{"bench", {Method::kShowme, Method::kVelocity}, {summary}};
  const std::string text = text_pass_bys(report);
  EXPECT_NE(text.find("0.7-0.8"), std::string::npos) << text;
  EXPECT_NE(text.find("50.0% (1/2)"), std::string::npos) << text;
}

}  // namespace
}  // namespace showme::testing
