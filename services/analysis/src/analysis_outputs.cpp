#include "showme/analysis/analysis_outputs.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "showme/core/error.hpp"
#include "showme/core/segmentation_json.hpp"
#include "showme/core/version.hpp"

namespace showme::analysis {

namespace {

const char* name_of(Topology topology) {
  switch (topology) {
    case Topology::kA:
      return "A";
    case Topology::kB:
      return "B";
    case Topology::kC:
      return "C";
    case Topology::kD:
      return "D";
  }
  return "?";
}

const char* name_of(NodeKind kind) {
  switch (kind) {
    case NodeKind::kHand:
      return "hand";
    case NodeKind::kObject:
      return "object";
    case NodeKind::kUnity:
      return "unity";
  }
  return "?";
}

const char* name_of(HoType type) { return type == HoType::kManipulation ? "manipulation" : "contact-only"; }

nlohmann::ordered_json name_of(OoType type) {
  switch (type) {
    case OoType::kNone:
      return nullptr;
    case OoType::kSignificant:
      return "significant";
    case OoType::kTemporary:
      return "temporary";
  }
  return nullptr;
}

constexpr std::array<std::string_view, 4> kOutputFiles{"segmentation.json", "task.xml", "scene_graphs.jsonl",
                                                       "signals.csv"};

bool holds_only_outputs(const std::filesystem::path& directory) {
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    const auto name = entry.path().filename().string();
    if (std::find(kOutputFiles.begin(), kOutputFiles.end(), name) == kOutputFiles.end()) return false;
  }
  return true;
}

void write_file(const std::filesystem::path& path, const std::string& contents) {
  std::ofstream output(path, std::ios::binary);
  output << contents;
  output.flush();
  if (!output) throw Error(fmt::format("{}: cannot write", path.string()));
}

}  // namespace

nlohmann::ordered_json to_json(const SceneGraph& graph) {
  nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
  for (const auto& node : graph.nodes) {
    nlohmann::ordered_json json{{"name", node.name}, {"kind", name_of(node.kind)}, {"pose", pose_json(node.pose)}};
    if (node.kind == NodeKind::kUnity) json["members"] = node.members;
    nodes.push_back(std::move(json));
  }
  nlohmann::ordered_json oo = nullptr;
  if (graph.oo) oo = {{"source", graph.oo->source}, {"target", graph.oo->target}, {"type", name_of(graph.oo->type)}};
  return {
      {"frame", graph.frame},
      {"time_s", graph.time_s},
      {"hand", graph.hand},
      {"topology", name_of(graph.topology)},
      {"nodes", nodes},
      {"ho",
       {{"hand", graph.ho.hand}, {"target", graph.ho.target}, {"type", name_of(graph.ho.type)}, {"mi", graph.ho.mi}}},
      {"oo", oo}};
}

std::string signals_csv(const AnalysisResult& result) {
  std::string text = fmt::format("# showme {} signals (SPEC §3)\n# hands: {}\n# objects: {}\n# parameters: {}\n",
                                 version(), fmt::join(result.scene.hands, ","),
                                 fmt::join(result.scene.object_names(), ","), to_json(result.parameters).dump());
  text += "frame,a,b,d_avg,mi,h_d\n";
  for (const auto& row : result.signals) {
    text += fmt::format("{},{},{},{:.17g},{:.17g},{:.17g}\n", row.frame, row.a, row.b, row.average_distance,
                        row.mutual_information_bits, row.distance_entropy_bits);
  }
  return text;
}

void write_analysis_outputs(const AnalysisResult& result, const std::filesystem::path& directory) {
  namespace fs = std::filesystem;
  const fs::path target = fs::absolute(directory);
  const fs::path staging = target.parent_path() / fmt::format(".{}.partial-{}", target.filename().string(), getpid());
  std::error_code ignored;
  fs::remove_all(staging, ignored);
  try {
    fs::create_directories(staging);
    nlohmann::ordered_json segmentation = segmentation_json(result.segmentation);
    segmentation["showme_version"] = std::string(version());
    segmentation["parameters"] = to_json(result.parameters);
    if (!result.ignored_elements.empty()) segmentation["ignored_elements"] = result.ignored_elements;
    if (const auto& noise = result.noise_adaptation) {
      segmentation["noise_adaptation"] = {{"jitter_m", noise->jitter_m},
                                          {"smoothing_half_width", noise->smoothing_half_width},
                                          {"residual_jitter_m", noise->residual_jitter_m},
                                          {"quantum_m", noise->quantum_m},
                                          {"speed_span_frames", noise->speed_span_frames}};
    }
    if (!result.occlusion_bridges.empty()) {
      auto& bridges = segmentation["occlusion_bridges"] = nlohmann::ordered_json::array();
      for (const auto& bridge : result.occlusion_bridges) {
        bridges.push_back({{"object", bridge.object},
                           {"hand", bridge.hand},
                           {"first_frame", bridge.first_frame},
                           {"last_frame", bridge.last_frame}});
      }
    }
    write_file(staging / "segmentation.json", segmentation.dump(2) + "\n");
    write_file(staging / "task.xml", result.task_plan.behavior_tree_xml);
    std::string lines;
    for (const auto& graph : result.scene_graphs) lines += to_json(graph).dump() + "\n";
    write_file(staging / "scene_graphs.jsonl", lines);
    write_file(staging / "signals.csv", signals_csv(result));
    if (fs::exists(target) && !fs::is_directory(target)) {
      throw Error(fmt::format("{}: exists and is not a directory", target.string()));
    }
    // Earlier outputs step aside whole and come back if the new ones cannot take their place: a
    // reader sees the old set or the new one, never a mix. A directory that also holds files of
    // the user's keeps them: then each output is renamed in on its own.
    const bool replacing = fs::exists(target);
    if (replacing && !holds_only_outputs(target)) {
      for (const auto& entry : fs::directory_iterator(staging))
        fs::rename(entry.path(), target / entry.path().filename());
      fs::remove(staging);
      return;
    }
    const fs::path previous =
        target.parent_path() / fmt::format(".{}.previous-{}", target.filename().string(), getpid());
    if (replacing) fs::rename(target, previous);
    try {
      fs::rename(staging, target);
    } catch (...) {
      if (replacing) fs::rename(previous, target);
      throw;
    }
    if (replacing) fs::remove_all(previous, ignored);
  } catch (const fs::filesystem_error& error) {
    fs::remove_all(staging, ignored);
    throw Error(fmt::format("{}: cannot write the outputs: {}", target.string(), error.code().message()));
  } catch (...) {
    fs::remove_all(staging, ignored);
    throw;
  }
}

}  // namespace showme::analysis
