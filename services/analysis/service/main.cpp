// showme-analysis: the analysis service. Subscribes to showme/v2/element_poses, analyses every
// demonstration (the DDS key) at once with its own StreamingAnalysis, publishes each frame's scene
// graphs as they become final, and at the end of a stream the segmentation and the task plan,
// latched; with --state-dir those survive a restart of the service and are published again.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "showme/analysis/analysis_outputs.hpp"
#include "showme/analysis/analysis_parameters.hpp"
#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/analysis/streaming_analysis.hpp"
#include "showme/core/error.hpp"
#include "showme/core/program_command_line.hpp"
#include "showme/core/program_main.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/scene_graph.hpp"
#include "showme/core/segmentation_json.hpp"
#include "showme/core/shutdown_signal.hpp"
#include "showme/core/text_file.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/dds/writer.hpp"

namespace showme {
namespace {

namespace fs = std::filesystem;

struct ServiceOptions {
  std::string scene;
  std::vector<std::string> scene_for;
  std::string config;
  std::string state_dir;
  std::string out_dir;
  int domain_id{-1};
};

class AnalysisService {
 public:
  AnalysisService(const ServiceOptions& options, dds::Participant& participant)
      : options_(options),
        parameters_(options.config.empty() ? analysis::AnalysisParameters{}
                                           : analysis::read_analysis_parameters(options.config)),
        poses_(participant, dds::topics::kElementPoses, dds::QosProfile::kStream),
        graphs_(participant, dds::topics::kSceneGraphs, dds::QosProfile::kStream),
        segmentations_(participant, dds::topics::kSegmentations, dds::QosProfile::kLatched),
        plans_(participant, dds::topics::kTaskPlans, dds::QosProfile::kLatched) {
    if (!options.scene.empty()) default_scene_ = read_scene_description(options.scene);
    for (const auto& entry : options.scene_for) {
      const auto equals = entry.find('=');
      if (equals == std::string::npos || equals == 0 || equals + 1 == entry.size()) {
        throw InvalidInputError(fmt::format("--scene-for '{}': expected DEMONSTRATION=FILE", entry));
      }
      scenes_[entry.substr(0, equals)] = read_scene_description(entry.substr(equals + 1));
    }
    if (!options.state_dir.empty()) republish_state();
  }

  // Takes what arrived within the timeout and analyses it.
  void step(std::chrono::milliseconds timeout) {
    (void)poses_.wait_for_data(timeout);
    for (const auto& [frame, writer] : poses_.take_with_writers()) {
      if (!resumed(frame, writer)) continue;
      handle(frame);
    }
    report_lost_sources();
  }

  void report_unfinished() const {
    for (const auto& [name, analysis] : running_) {
      spdlog::warn("'{}': stopped after frame {} before its end of stream; nothing published for it but its graphs", name,
                   analysis->final_frames());
    }
  }

 private:
  void handle(const FramePoses& frame) {
    const std::string& name = frame.demonstration;
    auto running = running_.find(name);
    if (running == running_.end()) {
      if (refused_.contains(name)) {
        if (frame.end_of_stream) refused_.erase(name);  // a later stream of that name starts afresh
        return;
      }
      const auto* scene = scene_for(name);
      if (scene == nullptr) {
        spdlog::error("'{}': no scene for this demonstration (give --scene or --scene-for {}=FILE); its frames are ignored",
                      name, name);
        refuse(name, frame);
        return;
      }
      spdlog::info("'{}': stream starts at frame {}", name, frame.frame);
      running = running_.emplace(name, std::make_unique<analysis::StreamingAnalysis>(*scene, parameters_, name)).first;
    }
    auto& analysis = *running->second;
    try {
      for (auto& graph : analysis.add(frame)) {
        graphs_.write(graph);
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
  void report_lost_sources() {
    const auto change = poses_.take_liveliness_change();
    if (change.lost.empty() && change.alive_writers > 0) return;
    for (auto& [name, source] : sources_) {
      if (source.interrupted || !running_.contains(name)) continue;
      if (change.alive_writers > 0 && std::find(change.lost.begin(), change.lost.end(), source.writer) == change.lost.end()) continue;
      source.interrupted = true;
      spdlog::warn("'{}': its publisher was lost after frame {}, before the end of its stream; waiting for it to come back "
                   "(frames up to {} sent again are skipped)",
                   name, source.last_frame, source.last_frame);
    }
  }

  // False for a frame of a running demonstration it already had from a publisher that came back
  // (or a new one that replays the stream from its start): skipped, counted, reported once.
  // Repeats from the publisher it has are the analysis's to warn of.
  bool resumed(const FramePoses& frame, dds_instance_handle_t writer) {
    if (!running_.contains(frame.demonstration)) {
      sources_[frame.demonstration] = Source{writer, frame.frame};
      return true;
    }
    Source& source = sources_[frame.demonstration];
    const bool replaying = source.interrupted || writer != source.writer;
    if (replaying && frame.frame <= source.last_frame && !frame.end_of_stream) {
      if (source.skipped++ == 0 && !source.interrupted) {
        spdlog::warn("'{}': a new publisher sends its stream again from frame {}; frames up to {} are skipped", frame.demonstration,
                     frame.frame, source.last_frame);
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

  void refuse(const std::string& name, const FramePoses& frame) {
    sources_.erase(name);
    if (!frame.end_of_stream) refused_.insert(name);
  }

  const SceneDescription* scene_for(const std::string& name) const {
    if (const auto found = scenes_.find(name); found != scenes_.end()) return &found->second;
    return default_scene_ ? &*default_scene_ : nullptr;
  }

  void finish(const analysis::StreamingAnalysis& analysis) {
    const analysis::AnalysisResult result = analysis.finish();
    // The last frames' graphs, and every graph the whole analysis gives otherwise than the
    // stream did (robust mode estimates from the whole demonstration): a subscriber keeps the
    // last graph it got of a frame.
    const std::vector<SceneGraph> streamed = std::move(streamed_[analysis.demonstration()]);
    streamed_.erase(analysis.demonstration());
    std::size_t corrections = 0;
    for (const auto& graph : result.scene_graphs) {
      if (graph.frame >= analysis.final_frames()) {
        graphs_.write(graph);
        continue;
      }
      const auto same = std::find_if(streamed.begin(), streamed.end(), [&](const SceneGraph& sent) { return same_interaction(sent, graph); });
      if (same == streamed.end()) {
        graphs_.write(graph);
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
    segmentations_.write(result.segmentation);
    plans_.write(result.task_plan);
    if (!options_.out_dir.empty()) analysis::write_analysis_outputs(result, fs::path(options_.out_dir) / file);
    fmt::print("showme-analysis: '{}': {} activities, {} scene graphs\n", analysis.demonstration(),
               result.segmentation.activities.size(), result.scene_graphs.size());
    std::fflush(stdout);
  }

  void republish_state() {
    const fs::path directory(options_.state_dir);
    fs::create_directories(directory);
    std::size_t republished = 0;
    for (const auto& entry : fs::directory_iterator(directory)) {
      if (entry.path().extension() != ".json" || !entry.is_regular_file()) continue;
      try {
        const Segmentation segmentation = read_segmentation_json(entry.path());
        segmentations_.write(segmentation);
        plans_.write(analysis::task_plan_of(segmentation));
        ++republished;
      } catch (const Error& error) {
        spdlog::error("{}: not republished: {}", entry.path().string(), error.what());
      }
    }
    spdlog::info("{}: {} finished demonstrations republished", directory.string(), republished);
  }

  const ServiceOptions& options_;
  analysis::AnalysisParameters parameters_;
  std::optional<SceneDescription> default_scene_;
  std::map<std::string, SceneDescription> scenes_;
  dds::Reader<FramePoses> poses_;
  dds::Writer<SceneGraph> graphs_;
  std::map<std::string, std::vector<SceneGraph>> streamed_;  // by demonstration, until it ends
  dds::Writer<Segmentation> segmentations_;
  dds::Writer<TaskPlan> plans_;
  std::map<std::string, std::unique_ptr<analysis::StreamingAnalysis>> running_;
  std::set<std::string> refused_;  // failed or without a scene: ignored until their end of stream
  // Where each running demonstration's stream is and who publishes it.
  struct Source {
    dds_instance_handle_t writer{0};
    std::uint64_t last_frame{0};
    bool interrupted{false};
    std::uint64_t skipped{0};  // frames sent again since the interruption
  };
  std::map<std::string, Source> sources_;
};

int run(const ServiceOptions& options) {
  const auto domain =
      options.domain_id >= 0 ? static_cast<dds_domainid_t>(options.domain_id) : dds::domain_id_from_environment(0);
  dds::Participant participant(domain);
  const ShutdownSignal shutdown;
  AnalysisService service(options, participant);
  fmt::print("showme-analysis: analysing {} on domain {}\n", dds::topics::kElementPoses, domain);
  std::fflush(stdout);
  while (!shutdown.requested()) service.step(std::chrono::milliseconds(100));
  service.report_unfinished();
  fmt::print("showme-analysis: stopped by a signal\n");
  return EXIT_SUCCESS;
}

}  // namespace
}  // namespace showme

int main(int argc, char** argv) {
  CLI::App app{"showme-analysis: scene graphs, segmentation and task plan of every demonstration on DDS"};
  showme::ServiceOptions options;
  app.add_option("--scene", options.scene, "Scene YAML of every demonstration without a --scene-for")
      ->check(CLI::ExistingFile);
  app.add_option("--scene-for", options.scene_for, "DEMONSTRATION=FILE: the scene of one demonstration (repeatable)");
  app.add_option("--config", options.config, "YAML file overriding analysis parameters")->check(CLI::ExistingFile);
  app.add_option("--state-dir", options.state_dir,
                 "Directory keeping each finished segmentation, published again (with its plan) at start-up");
  app.add_option("--out-dir", options.out_dir, "Directory receiving `showme analyze`'s outputs per demonstration");
  app.add_option("--domain", options.domain_id, "DDS domain id (default: SHOWME_DOMAIN_ID or 0)")->check(CLI::Range(0, 232));
  bool verbose = false;
  showme::add_program_options(app, "showme-analysis", verbose);
  CLI11_PARSE(app, argc, argv);
  return showme::run_program("showme-analysis", verbose, [&options] { return showme::run(options); });
}
