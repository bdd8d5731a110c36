#include "showme/analysis/analysis_parameters.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <nlohmann/json.hpp>

#include "showme/core/error.hpp"
#include "showme/core/text_file.hpp"
#include "showme/core/yaml_reader.hpp"

namespace showme::analysis {
namespace {

using Setter = std::function<void(AnalysisParameters&, const YAML::Node&)>;

template <class Group, class Value>
Setter member(Group AnalysisParameters::*group, Value Group::*field) {
  return [group, field](AnalysisParameters& parameters, const YAML::Node& node) {
    parameters.*group.*field = node.as<Value>();
  };
}

}  // namespace

DetectionMode mode_from_name(const std::string& name) {
  if (name == "paper") return DetectionMode::kPaper;
  if (name == "robust") return DetectionMode::kRobust;
  throw InvalidInputError(fmt::format("mode '{}' is not paper or robust", name));
}

std::string_view mode_name(DetectionMode mode) { return mode == DetectionMode::kRobust ? "robust" : "paper"; }

namespace {

infotheory::Axis axis_of(const std::string& name) {
  if (name == "x") return infotheory::Axis::kX;
  if (name == "y") return infotheory::Axis::kY;
  if (name == "z") return infotheory::Axis::kZ;
  throw InvalidInputError(fmt::format("axis '{}' is not x, y or z", name));
}

const std::map<std::string, Setter>& setters() {
  using P = AnalysisParameters;
  using I = infotheory::InformationParameters;
  using S = scene::SceneGraphParameters;
  using G = segmentation::SegmentationParameters;
  using R = RobustParameters;
  static const std::map<std::string, Setter> kSetters{
      {"quantum", member(&P::information, &I::quantum)},
      {"window_size", member(&P::information, &I::window_size)},
      {"window_before", member(&P::information, &I::window_before)},
      {"max_gap", member(&P::information, &I::max_gap)},
      {"trend_length", member(&P::information, &I::trend_length)},
      {"axes",
       [](P& parameters, const YAML::Node& node) {
         parameters.information.axes.clear();
         for (const auto& axis : node) parameters.information.axes.push_back(axis_of(axis.as<std::string>()));
       }},
      {"epsilon_mi_bits", member(&P::scene_graph, &S::epsilon_mi_bits)},
      {"hand_object_distance", member(&P::scene_graph, &S::hand_object_distance)},
      {"object_object_distance", member(&P::scene_graph, &S::object_object_distance)},
      {"same_direction_degrees", member(&P::scene_graph, &S::same_direction_degrees)},
      {"minimum_displacement", member(&P::scene_graph, &S::minimum_displacement)},
      {"frame_rate_hz",
       [](P& parameters, const YAML::Node& node) {
         parameters.scene_graph.frame_rate_hz = node.as<double>();
         parameters.segmentation.frame_rate_hz = parameters.scene_graph.frame_rate_hz;
       }},
      {"complexity_tolerance_bits", member(&P::segmentation, &G::complexity_tolerance_bits)},
      {"pattern_stride", member(&P::segmentation, &G::pattern_stride)},
      {"strict_elements", [](P& parameters, const YAML::Node& node) { parameters.strict_elements = node.as<bool>(); }},
      {"mode", [](P& parameters, const YAML::Node& node) { parameters.mode = mode_from_name(node.as<std::string>()); }},
      {"quantum_per_jitter", member(&P::robust, &R::quantum_per_jitter)},
      {"max_smoothing_half_width", member(&P::robust, &R::max_smoothing_half_width)},
      {"settle_speed_m_s", member(&P::robust, &R::settle_speed_m_s)},
      {"minimum_unit_frames", member(&P::robust, &R::minimum_unit_frames)},
      {"minimum_motion_m", member(&P::robust, &R::minimum_motion_m)},
  };
  return kSetters;
}

}  // namespace

void AnalysisParameters::validate() const {
  information.validate();
  if (!(robust.quantum_per_jitter > 0.0) || robust.max_smoothing_half_width < 0 || !(robust.settle_speed_m_s >= 0.0) ||
      robust.minimum_unit_frames < 0) {
    throw InvalidInputError("robust parameters must be positive (quantum_per_jitter) or >= 0 (the others)");
  }
  scene_graph.validate();
  segmentation.validate();
}

AnalysisParameters parse_analysis_parameters(const std::string& yaml_text, const std::string& source_name,
                                             AnalysisParameters defaults) {
  const YamlReader reader(source_name);
  const YAML::Node root = reader.load(yaml_text);
  if (root.IsNull()) return defaults;
  if (!root.IsMap()) reader.fail_at_line(1, "parameters must be a mapping of name: value");
  std::vector<std::string> names;
  for (const auto& [name, setter] : setters()) names.push_back(name);
  reader.expect_keys(root, names);
  for (const auto& entry : root) {
    const auto name = entry.first.as<std::string>();
    const auto line = entry.first.Mark().line + 1;
    const auto& setter = setters().at(name);
    try {
      setter(defaults, entry.second);
      defaults.validate();
    } catch (const YAML::Exception&) {
      reader.fail_at_line(line, fmt::format("parameter '{}' has an unusable value", name));
    } catch (const InvalidInputError& error) {
      reader.fail_at_line(line, error.what());
    }
  }
  return defaults;
}

AnalysisParameters read_analysis_parameters(const std::filesystem::path& path) {
  return parse_analysis_parameters(read_text_file(path, "parameter file"), path.string());
}

nlohmann::ordered_json to_json(const AnalysisParameters& parameters) {
  nlohmann::ordered_json axes = nlohmann::ordered_json::array();
  for (const auto axis : parameters.information.axes) axes.push_back(std::string(1, "xyz"[static_cast<int>(axis)]));
  return {
      {"quantum", parameters.information.quantum},
      {"window_size", parameters.information.window_size},
      {"window_before", parameters.information.window_before},
      {"max_gap", parameters.information.max_gap},
      {"trend_length", parameters.information.trend_length},
      {"axes", axes},
      {"epsilon_mi_bits", parameters.scene_graph.epsilon_mi_bits},
      {"hand_object_distance", parameters.scene_graph.hand_object_distance},
      {"object_object_distance", parameters.scene_graph.object_object_distance},
      {"same_direction_degrees", parameters.scene_graph.same_direction_degrees},
      {"minimum_displacement", parameters.scene_graph.minimum_displacement},
      {"frame_rate_hz", parameters.scene_graph.frame_rate_hz},
      {"complexity_tolerance_bits", parameters.segmentation.complexity_tolerance_bits},
      {"pattern_stride", parameters.segmentation.pattern_stride},
      {"strict_elements", parameters.strict_elements},
      {"mode", std::string(mode_name(parameters.mode))},
      {"quantum_per_jitter", parameters.robust.quantum_per_jitter},
      {"max_smoothing_half_width", parameters.robust.max_smoothing_half_width},
      {"settle_speed_m_s", parameters.robust.settle_speed_m_s},
      {"minimum_unit_frames", parameters.robust.minimum_unit_frames},
      {"minimum_motion_m", parameters.robust.minimum_motion_m},
  };
}

}  // namespace showme::analysis
