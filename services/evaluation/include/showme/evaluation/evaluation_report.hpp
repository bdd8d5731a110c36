// An evaluation's figures as a person reads them (a table per noise level, for the terminal or
// docs/results.md), as a machine reads them (JSON), and the explanation of each failure.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "showme/evaluation/evaluation_summary.hpp"

namespace showme::evaluation {

struct EvaluationReport {
  std::string benchmark;        // the definition's name
  std::vector<Method> methods;  // the methods that were run, showme first
  std::vector<NoiseLevelSummary> levels;
};

// "noise sigma = 0.010 m, dropouts 0.0% (250 demonstrations)", or what the poses came from.
[[nodiscard]] std::string level_title(const NoiseLevelSummary& level);
// One table per noise level: rows are tasks, contexts, the paper's tasks 3-5 and overall; columns
// each method's success rate and boundary error median / p95 (frames at 30 Hz).
[[nodiscard]] std::string text_tables(const EvaluationReport& report);
[[nodiscard]] std::string markdown_tables(const EvaluationReport& report);
// Per noise level, the pass-bys by carrying speed (bands of kPassByBandWidthMps): how many, and
// per method the share whose passed object is named by no primitive and the share of their
// demonstrations that are right as a whole. Empty when no demonstration has a pass-by.
[[nodiscard]] std::string text_pass_bys(const EvaluationReport& report);
[[nodiscard]] std::string markdown_pass_bys(const EvaluationReport& report);
// Frames by ground-truth class (rows) and predicted class (columns), with row percentages.
[[nodiscard]] std::string text_confusion(const ConfusionTable& table);
[[nodiscard]] std::string markdown_confusion(const ConfusionTable& table);
// For each noise level and failed demonstration: its id and, per failing method, the first point
// where its output departs from the ground truth.
[[nodiscard]] std::string explanations(const EvaluationReport& report);
// Failure reasons reduced to their kind (names and numbers dropped), most frequent first.
struct FailureReason {
  std::string reason;
  std::size_t count{0};
};
[[nodiscard]] std::vector<FailureReason> failure_reasons(const NoiseLevelSummary& level, Method method);

[[nodiscard]] nlohmann::ordered_json to_json(const EvaluationReport& report);

}  // namespace showme::evaluation
