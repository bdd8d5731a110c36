// The files of `showme analyze` (docs/formats.md): segmentation.json, task.xml, scene_graphs.jsonl and
// signals.csv, written so that they appear complete or not at all.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "showme/analysis/demonstration_analysis.hpp"

namespace showme::analysis {

[[nodiscard]] nlohmann::ordered_json to_json(const SceneGraph& graph);
[[nodiscard]] std::string signals_csv(const AnalysisResult& result);

// Writes every output into a staging directory beside `directory`, then renames it into place
// (an existing `directory` is replaced whole). On failure `directory` is left as it was.
void write_analysis_outputs(const AnalysisResult& result, const std::filesystem::path& directory);

}  // namespace showme::analysis
