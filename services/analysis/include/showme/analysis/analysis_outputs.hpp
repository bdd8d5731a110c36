// The files of `showme analyze` (SPEC §2): segmentation.json, task.xml, scene_graphs.jsonl and
// signals.csv, written so that they appear complete or not at all.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "showme/analysis/demonstration_analysis.hpp"

namespace showme::analysis {

[[nodiscard]] nlohmann::ordered_json to_json(const Pose& pose);
[[nodiscard]] nlohmann::ordered_json to_json(const SceneGraph& graph);
[[nodiscard]] nlohmann::ordered_json to_json(const Segmentation& segmentation);
[[nodiscard]] std::string signals_csv(const AnalysisResult& result);

// Writes every output into a temporary directory beside `directory`, then moves each file into
// `directory` (created when missing) with an atomic rename. On failure nothing of it is left.
void write_analysis_outputs(const AnalysisResult& result, const std::filesystem::path& directory);

}  // namespace showme::analysis
