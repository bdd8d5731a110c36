#include "showme/analysis/analysis_service.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>

#include "showme/analysis/analysis_outputs.hpp"
#include "showme/core/error.hpp"
#include "showme/core/segmentation_json.hpp"
#include "showme/core/text_file.hpp"

namespace showme::analysis {

namespace fs = std::filesystem;

std::pair<std::string, SceneDescription> read_scene_for(const std::string& entry) {
  const auto equals = entry.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == entry.size()) {
    throw InvalidInputError(fmt::format("--scene-for '{}': expected DEMONSTRATION=FILE", entry));
  }
  return {entry.substr(0, equals), read_scene_description(entry.substr(equals + 1))};
}

AnalysisService::AnalysisService(AnalysisServiceOptions options, FrameSource& frames, AnalysisPublisher& publisher)
    : options_(std::move(options)), frames_(frames), publisher_(publisher) {
  if (!options_.state_dir.empty()) republish_state();
}

void AnalysisService::step(std::chrono::milliseconds timeout) {
  for (const auto& [frame, writer] : frames_.take(timeout)) {
    if (!resumed(frame, writer)) continue;
    handle(frame);
  }
  report_lost_sources();
}

void AnalysisService::report_unfinished() const {
  for (const auto& [name, analysis] : running_) {
    spdlog::warn("'{}': stopped after frame {} before its end of stream; nothing published for it but its graphs", name,
                 analysis->final_frames());
  }
}

void AnalysisService::handle(const FramePoses& frame) {
  const std::string& name = frame.demonstration;
  auto running = running_.find(name);
  if (running == running_.end()) {
    if (refused_.contains(name)) {
      if (frame.end_of_stream) refused_.erase(name);  // a later stream of that name starts afresh
      return;
    }
    const auto* scene = scene_for(name);
    if (scene == nullptr) {
      spdlog::error(
          "'{}': no scene for this demonstration (give --scene or --scene-for {}=FILE); its frames are ignored", name,
          name);
      refuse(name, frame);
      return;
    }
    spdlog::info("'{}': stream starts at frame {}", name, frame.frame);
    running = running_.emplace(name, std::make_unique<StreamingAnalysis>(*scene, options_.parameters, name)).first;
  }
  auto& analysis = *running->second;
  try {
    for (auto& graph : analysis.add(frame)) {
      publisher_.publish(graph);
      streamed_[name].push_back(std::move(graph));
    }
    if (analysis.ended()) finish(analysis);
  } catch (const Error& error) {
    spdlog::error("'{}' not analysed: {}", name, error.what());
    running_.erase(running);
    streamed_.erase(name);
    sources_.erase(name);
    refuse(name, frame);
    return;
  }
  if (analysis.ended()) {
    running_.erase(running);
    sources_.erase(name);
  }
}

// A demonstration's publisher died before the end of its stream (kill -9, a cable pulled: its
// participant's lease ran out). Everything received stays; a publisher that comes back and
// replays the stream from its start (perception re-reading the video) continues it, the frames
// already analysed skipped.
void AnalysisService::report_lost_sources() {
  const SourceLiveliness change = frames_.take_liveliness();
  if (!change.any_lost()) return;
  for (auto& [name, source] : sources_) {
    if (source.interrupted || !running_.contains(name)) continue;
    if (!change.lost_source(source.writer)) continue;
    source.interrupted = true;
    spdlog::warn(
        "'{}': its publisher was lost after frame {}, before the end of its stream; waiting for it to come back "
        "(frames up to {} sent again are skipped)",
        name, source.last_frame, source.last_frame);
  }
}

// False for a frame of a running demonstration it already had from a publisher that came back
// (or a new one that replays the stream from its start): skipped, counted, reported once.
// Repeats from the publisher it has are the analysis's to warn of.
bool AnalysisService::resumed(const FramePoses& frame, SourceId writer) {
  if (!running_.contains(frame.demonstration)) {
    sources_[frame.demonstration] = Source{writer, frame.frame};
    return true;
  }
  Source& source = sources_[frame.demonstration];
  const bool replaying = source.interrupted || writer != source.writer;
  if (replaying && frame.frame <= source.last_frame && !frame.end_of_stream) {
    if (source.skipped++ == 0 && !source.interrupted) {
      spdlog::warn("'{}': a new publisher sends its stream again from frame {}; frames up to {} are skipped",
                   frame.demonstration, frame.frame, source.last_frame);
    }
    return false;
  }
  if (replaying) {
    spdlog::info("'{}': its stream resumed at frame {} ({} frames already analysed were sent again and skipped)",
                 frame.demonstration, frame.frame, source.skipped);
    source.interrupted = false;
    source.skipped = 0;
  }
  source.writer = writer;
  source.last_frame = std::max(source.last_frame, frame.frame);
  return true;
}

void AnalysisService::refuse(const std::string& name, const FramePoses& frame) {
  sources_.erase(name);
  if (!frame.end_of_stream) refused_.insert(name);
}

const SceneDescription* AnalysisService::scene_for(const std::string& name) const {
  if (const auto found = options_.scene_for.find(name); found != options_.scene_for.end()) return &found->second;
  return options_.scene ? &*options_.scene : nullptr;
}

void AnalysisService::finish(const StreamingAnalysis& analysis) {
  const AnalysisResult result = analysis.finish();
  // The last frames' graphs, and every graph the whole analysis gives otherwise than the
  // stream did (robust mode estimates from the whole demonstration): a subscriber keeps the
  // last graph it got of a frame.
  const std::vector<SceneGraph> streamed = std::move(streamed_[analysis.demonstration()]);
  streamed_.erase(analysis.demonstration());
  std::size_t corrections = 0;
  for (const auto& graph : result.scene_graphs) {
    if (graph.frame >= analysis.final_frames()) {
      publisher_.publish(graph);
      continue;
    }
    const auto same = std::find_if(streamed.begin(), streamed.end(),
                                   [&](const SceneGraph& sent) { return same_interaction(sent, graph); });
    if (same == streamed.end()) {
      publisher_.publish(graph);
      ++corrections;
    }
  }
  if (corrections > 0) {
    spdlog::info("'{}': {} scene graphs of the whole analysis differed from the streamed ones and were sent again",
                 analysis.demonstration(), corrections);
  }
  // Stored before it is published, so a plan a subscriber has seen is one a restart publishes
  // again; a state that cannot be stored is no reason to withhold the plan now.
  const std::string file = file_name_of(analysis.demonstration());
  if (!options_.state_dir.empty()) {
    try {
      write_text_file(fs::path(options_.state_dir) / (file + ".json"),
                      segmentation_json(result.segmentation).dump(2) + "\n", "analysis state");
    } catch (const Error& error) {
      spdlog::error("'{}': {} (a restart will not publish it again)", analysis.demonstration(), error.what());
    }
  }
  publisher_.publish(result.segmentation);
  publisher_.publish(result.task_plan);
  if (!options_.out_dir.empty()) write_analysis_outputs(result, fs::path(options_.out_dir) / file);
  publisher_.finished(analysis.demonstration(), result);
}

void AnalysisService::republish_state() {
  const fs::path directory(options_.state_dir);
  fs::create_directories(directory);
  std::size_t republished = 0;
  for (const auto& entry : fs::directory_iterator(directory)) {
    if (entry.path().extension() != ".json" || !entry.is_regular_file()) continue;
    try {
      const Segmentation segmentation = read_segmentation_json(entry.path());
      publisher_.publish(segmentation);
      publisher_.publish(task_plan_of(segmentation));
      ++republished;
    } catch (const Error& error) {
      spdlog::error("{}: not republished: {}", entry.path().string(), error.what());
    }
  }
  spdlog::info("{}: {} finished demonstrations republished", directory.string(), republished);
}

}  // namespace showme::analysis
