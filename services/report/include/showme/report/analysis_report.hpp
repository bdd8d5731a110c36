// The visual report of one demonstration (issue: the paper's figures for any demonstration): one
// self-contained HTML file with the HO and OO signals of every activity and their thresholds and
// phases, the interaction units and activities on one time axis, the Behavior Tree, and the
// parameters and version. Works offline: no script, no fetched resource.
#pragma once

#include <filesystem>
#include <string>

#include "showme/analysis/demonstration_analysis.hpp"

namespace showme::report {

// Throws InvalidInputError when the result's task plan does not load as a Behavior Tree.
[[nodiscard]] std::string analysis_report_html(const analysis::AnalysisResult& result, const std::string& source_name);

// Written beside `path` and renamed into place; throws OutputError when it cannot be.
void write_analysis_report(const analysis::AnalysisResult& result, const std::string& source_name,
                           const std::filesystem::path& path);

}  // namespace showme::report
