// Scene graphs of a scripted demonstration, and a compact text of their runs of equal graphs
// ("A hand>cup manipulation x50") for assertions that read like the scenario and print well.
#pragma once

#include <fmt/format.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scripted_demonstration.hpp"
#include "showme/infotheory/gap_filler.hpp"
#include "showme/scene/interaction_signals.hpp"
#include "showme/scene/scene_graph_builder.hpp"

namespace showme::testing {

inline scene::InteractionSignals signals_of(const ScriptedDemonstration& script, const SceneDescription& scene,
                                            const infotheory::InformationParameters& parameters = {}) {
  std::map<std::string, infotheory::Track> tracks;
  const auto stream = script.pose_stream();
  for (const auto& sample : stream.samples) {
    auto& track = tracks[sample.element];
    track.resize(static_cast<std::size_t>(stream.frame_count()));
    track[static_cast<std::size_t>(sample.frame)] = sample.pose;
  }
  std::vector<infotheory::NamedTrack> hands;
  std::vector<infotheory::NamedTrack> objects;
  for (const auto& hand : scene.hands)
    hands.push_back({hand, infotheory::fill_gaps(tracks.at(hand), parameters.max_gap)});
  for (const auto& object : scene.objects) {
    objects.push_back({object.name, infotheory::fill_gaps(tracks.at(object.name), parameters.max_gap)});
  }
  return scene::InteractionSignals(std::move(hands), std::move(objects), parameters);
}

inline std::string describe(const std::optional<SceneGraph>& graph) {
  if (!graph) return "none";
  static const char* kTopology[] = {"A", "B", "C", "D"};
  std::string text =
      fmt::format("{} {}>{} {}", kTopology[static_cast<int>(graph->topology)], graph->hand, graph->ho.target,
                  graph->ho.type == HoType::kManipulation ? "manipulation" : "contact-only");
  if (graph->oo)
    text += fmt::format(" >{} {}", graph->oo->target,
                        graph->oo->type == OoType::kSignificant ? "significant" : "temporary");
  return text;
}

// Runs of frames with the same description, "description xN", joined by " | ".
inline std::vector<std::string> runs_of(const std::vector<std::optional<SceneGraph>>& graphs) {
  std::vector<std::string> runs;
  std::string current;
  int count = 0;
  for (const auto& graph : graphs) {
    const auto text = describe(graph);
    if (text != current && count > 0) {
      runs.push_back(fmt::format("{} x{}", current, count));
      count = 0;
    }
    current = text;
    ++count;
  }
  if (count > 0) runs.push_back(fmt::format("{} x{}", current, count));
  return runs;
}

// The descriptions of the runs, without their lengths: the sequence of situations.
inline std::vector<std::string> situations_of(const std::vector<std::optional<SceneGraph>>& graphs) {
  std::vector<std::string> situations;
  for (const auto& graph : graphs) {
    const auto text = describe(graph);
    if (situations.empty() || situations.back() != text) situations.push_back(text);
  }
  return situations;
}

}  // namespace showme::testing
