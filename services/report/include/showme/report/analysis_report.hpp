// The visual report of one demonstration (the paper's figures for any demonstration): one
// self-contained HTML file with the HO and OO signals of every activity with their thresholds and
// phases, the units and activities on one time axis, keyframes of the video, the Behavior Tree,
// the replica, and the parameters and version. Works offline: no script, no fetched resource.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/report/keyframes.hpp"

namespace showme::report {

// What the report shows beyond the analysis; a section whose input is missing says so.
struct ReportInputs {
  std::string source_name;  // the video or pose stream, for the title
  std::vector<Keyframe> keyframes;
  std::string keyframes_note;                     // why there are none, e.g. "no video given"
  std::optional<nlohmann::ordered_json> replica;  // a replica record (replica.json, docs/formats.md)
  std::string replica_note;                       // why there is none
  std::vector<std::string> unseen_elements;       // scene elements no frame of the demonstration showed
};

// Throws InvalidInputError when the task plan does not load as a Behavior Tree, or for a replica
// record that lacks what the replica section draws (naming the field).
[[nodiscard]] std::string analysis_report_html(const analysis::AnalysisResult& result, const ReportInputs& inputs);

// Written beside `path` and renamed into place; throws OutputError when it cannot be.
void write_analysis_report(const analysis::AnalysisResult& result, const ReportInputs& inputs,
                           const std::filesystem::path& path);

}  // namespace showme::report
