// Every parameter of the analysis (docs/algorithm.md, "Parameters") in one place, with its default; a YAML file
// overrides any of them, and the values in force are written into every output.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "showme/analysis/noise_adaptation.hpp"
#include "showme/infotheory/information_parameters.hpp"
#include "showme/scene/scene_graph_parameters.hpp"
#include "showme/segmentation/segmentation_parameters.hpp"

namespace showme::analysis {

// kPaper decides with the measures of docs/algorithm.md exactly as the paper does; kRobust decides on tracks
// smoothed to their measured jitter, with bins widened to match and bias-corrected (Miller–Madow)
// entropies, and lets an OO count only where the held object settles (docs/analysis.md).
enum class DetectionMode { kPaper, kRobust };

struct AnalysisParameters {
  DetectionMode mode{DetectionMode::kRobust};
  infotheory::InformationParameters information;
  RobustParameters robust;
  scene::SceneGraphParameters scene_graph;
  segmentation::SegmentationParameters segmentation;
  // Unknown elements in the pose stream are an error instead of a warning.
  bool strict_elements{false};

  // Throws showme::InvalidInputError naming the first unusable parameter.
  void validate() const;
};

// "paper" or "robust"; throws InvalidInputError for another name.
[[nodiscard]] DetectionMode mode_from_name(const std::string& name);
[[nodiscard]] std::string_view mode_name(DetectionMode mode);

// A flat YAML mapping of parameter names (as to_json writes them) to values. Throws
// InvalidInputError "<file>:<line>: ..." for an unknown name or an unusable value.
[[nodiscard]] AnalysisParameters parse_analysis_parameters(const std::string& yaml_text, const std::string& source_name,
                                                           AnalysisParameters defaults = {});
[[nodiscard]] AnalysisParameters read_analysis_parameters(const std::filesystem::path& path);

[[nodiscard]] nlohmann::ordered_json to_json(const AnalysisParameters& parameters);

}  // namespace showme::analysis
