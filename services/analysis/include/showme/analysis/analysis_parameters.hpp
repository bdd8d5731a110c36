// Every parameter of the analysis (SPEC §3–§5) in one place, with the SPEC's defaults; a YAML file
// overrides any of them, and the values in force are written into every output.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "showme/infotheory/information_parameters.hpp"
#include "showme/scene/scene_graph_parameters.hpp"
#include "showme/segmentation/segmentation_parameters.hpp"

namespace showme::analysis {

struct AnalysisParameters {
  infotheory::InformationParameters information;
  scene::SceneGraphParameters scene_graph;
  segmentation::SegmentationParameters segmentation;
  // Unknown elements in the pose stream are an error instead of a warning.
  bool strict_elements{false};

  // Throws showme::InvalidInputError naming the first unusable parameter.
  void validate() const;
};

// A flat YAML mapping of parameter names (as to_json writes them) to values. Throws
// InvalidInputError "<file>:<line>: ..." for an unknown name or an unusable value.
[[nodiscard]] AnalysisParameters parse_analysis_parameters(const std::string& yaml_text, const std::string& source_name,
                                                           AnalysisParameters defaults = {});
[[nodiscard]] AnalysisParameters read_analysis_parameters(const std::filesystem::path& path);

[[nodiscard]] nlohmann::ordered_json to_json(const AnalysisParameters& parameters);

}  // namespace showme::analysis
