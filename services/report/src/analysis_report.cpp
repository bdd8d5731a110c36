#include "showme/report/analysis_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "showme/bt/behavior_tree_xml.hpp"
#include "showme/core/text_file.hpp"
#include "showme/core/version.hpp"
#include "showme/report/svg_chart.hpp"

namespace showme::report {
namespace {

// Frames shown before and after an activity, so its start and end are seen in context.
constexpr std::uint64_t kContextFrames = 30;
constexpr const char* kDistanceColour = "#1f77b4";
constexpr const char* kInformationColour = "#d62728";
constexpr const char* kThresholdColour = "#555";

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 24px; color: #222; }
section { margin-bottom: 32px; }
h2 { border-bottom: 1px solid #ccc; }
.tree ul { list-style: none; padding-left: 20px; border-left: 1px dashed #bbb; }
.tree .control { font-weight: bold; }
.tree .action { background: #eef5ff; border: 1px solid #9bc; border-radius: 4px; padding: 1px 6px; }
pre { background: #f6f6f6; padding: 8px; }
)";

using PairKey = std::pair<std::string, std::string>;

// Each pair's rows by frame, found whichever way round the pair was written.
class SignalIndex {
 public:
  explicit SignalIndex(const std::vector<infotheory::SignalRow>& rows) {
    for (const auto& row : rows) rows_[{row.a, row.b}][row.frame] = &row;
  }
  [[nodiscard]] const std::map<infotheory::Frame, const infotheory::SignalRow*>* find(const std::string& a, const std::string& b) const {
    if (auto found = rows_.find({a, b}); found != rows_.end()) return &found->second;
    if (auto found = rows_.find({b, a}); found != rows_.end()) return &found->second;
    return nullptr;
  }

 private:
  std::map<PairKey, std::map<infotheory::Frame, const infotheory::SignalRow*>> rows_;
};

ChartSeries series_of(const SignalIndex& signals, const std::string& a, const std::string& b, std::uint64_t from, std::uint64_t to,
                      double infotheory::SignalRow::*member, std::string label, const char* colour, bool right_axis) {
  ChartSeries series{std::move(label), colour, {}, right_axis};
  const auto* rows = signals.find(a, b);
  for (std::uint64_t frame = from; frame <= to; ++frame) {
    double value = std::numeric_limits<double>::quiet_NaN();
    if (rows != nullptr) {
      if (const auto row = rows->find(static_cast<infotheory::Frame>(frame)); row != rows->end()) value = row->second->*member;
    }
    series.points.push_back({static_cast<double>(frame), value});
  }
  return series;
}

// Runs of consecutive frames for which `label_of` gives the same non-empty label.
template <class LabelOf>
std::vector<ChartSpan> spans_of(std::uint64_t from, std::uint64_t to, LabelOf label_of,
                                const std::map<std::string, std::string>& colours) {
  std::vector<ChartSpan> spans;
  for (std::uint64_t frame = from; frame <= to; ++frame) {
    const std::string label = label_of(frame);
    if (label.empty()) continue;
    if (!spans.empty() && spans.back().label == label && spans.back().to == static_cast<double>(frame)) {
      spans.back().to = static_cast<double>(frame + 1);
    } else {
      spans.push_back({label, static_cast<double>(frame), static_cast<double>(frame + 1), colours.at(label)});
    }
  }
  return spans;
}

std::string activity_section(const analysis::AnalysisResult& result, const SignalIndex& signals, std::size_t number,
                             const Activity& activity) {
  const auto& parameters = result.parameters;
  const std::uint64_t from = activity.start_frame >= kContextFrames ? activity.start_frame - kContextFrames : 0;
  const std::uint64_t last = result.segmentation.frames > 0 ? result.segmentation.frames - 1 : 0;
  const std::uint64_t to = std::min(last, activity.end_frame + kContextFrames);
  std::map<std::uint64_t, const SceneGraph*> graphs;
  for (const auto& graph : result.scene_graphs) {
    if (graph.hand == activity.hand && graph.frame >= from && graph.frame <= to) graphs[graph.frame] = &graph;
  }

  std::string html = fmt::format(R"svg(<div class="activity" id="activity-{}"><h3>Activity {}: {} with {} (frames {}–{})</h3>)svg", number,
                                 number, escape_markup(activity.hand), escape_markup(activity.object), activity.start_frame,
                                 activity.end_frame);
  Chart ho;
  ho.title = fmt::format("HO: {} – {}", activity.hand, activity.object);
  ho.x_label = "frame";
  ho.left_label = "average distance (m)";
  ho.right_label = "MI (bit)";
  ho.series.push_back(series_of(signals, activity.hand, activity.object, from, to, &infotheory::SignalRow::average_distance,
                                "d_avg", kDistanceColour, false));
  ho.series.push_back(series_of(signals, activity.hand, activity.object, from, to, &infotheory::SignalRow::mutual_information_bits,
                                "MI", kInformationColour, true));
  ho.thresholds.push_back({fmt::format("d_ho = {} m", parameters.scene_graph.hand_object_distance),
                           parameters.scene_graph.hand_object_distance, kThresholdColour, false});
  ho.thresholds.push_back({fmt::format("ε = {} bit", parameters.scene_graph.epsilon_mi_bits), parameters.scene_graph.epsilon_mi_bits,
                           kInformationColour, true});
  ho.spans = spans_of(
      from, to,
      [&](std::uint64_t frame) -> std::string {
        const auto graph = graphs.find(frame);
        if (graph == graphs.end()) return "";
        return graph->second->ho.type == HoType::kManipulation ? "manipulation" : "contact only";
      },
      {{"manipulation", "#2ca02c"}, {"contact only", "#ff7f0e"}});
  html += to_svg(ho);

  std::set<std::string> backgrounds;
  for (const auto& unit : activity.units) {
    if (unit.background) backgrounds.insert(*unit.background);
  }
  for (const auto& background : backgrounds) {
    Chart oo;
    oo.title = fmt::format("OO: {} – {}", activity.object, background);
    oo.x_label = "frame";
    oo.left_label = "average distance (m)";
    oo.right_label = "entropy of d (bit)";
    oo.series.push_back(series_of(signals, activity.object, background, from, to, &infotheory::SignalRow::average_distance, "d_avg",
                                  kDistanceColour, false));
    oo.series.push_back(series_of(signals, activity.object, background, from, to, &infotheory::SignalRow::distance_entropy_bits,
                                  "h_d", kInformationColour, true));
    oo.thresholds.push_back({fmt::format("d_oo = {} m", parameters.scene_graph.object_object_distance),
                             parameters.scene_graph.object_object_distance, kThresholdColour, false});
    oo.spans = spans_of(
        from, to,
        [&](std::uint64_t frame) -> std::string {
          const auto graph = graphs.find(frame);
          if (graph == graphs.end() || !graph->second->oo || graph->second->oo->target != background) return "";
          return graph->second->oo->type == OoType::kSignificant ? "significant OO" : "temporary OO";
        },
        {{"significant OO", "#9467bd"}, {"temporary OO", "#7f7f7f"}});
    html += to_svg(oo);
  }
  html += "<p>Primitives: ";
  for (std::size_t i = 0; i < activity.primitives.size(); ++i) {
    html += (i == 0 ? "" : ", ") + escape_markup(primitive_notation(activity.primitives[i]));
  }
  return html + "</p></div>";
}

// Units and activities as blocks on one time axis (the paper's Fig. 12).
std::string timeline_svg(const Segmentation& segmentation) {
  constexpr double kWidth = 900.0, kLeft = 90.0, kRowHeight = 26.0;
  const double frames = std::max<double>(1.0, static_cast<double>(segmentation.frames));
  const auto px = [&](double frame) { return kLeft + frame / frames * (kWidth - kLeft - 10.0); };
  const double height = kRowHeight * 2 + 40.0;
  std::string svg = fmt::format(R"svg(<svg xmlns="http://www.w3.org/2000/svg" class="timeline" width="{:.0f}" height="{:.0f}">)svg", kWidth, height);
  svg += fmt::format(R"svg(<text x="4" y="{:.0f}" font-size="11">activities</text><text x="4" y="{:.0f}" font-size="11">units</text>)svg",
                     kRowHeight * 0.7, kRowHeight * 1.7 + 4);
  const std::map<UnitKind, const char*> colours{{UnitKind::kIdle, "#dddddd"}, {UnitKind::kHO, "#98df8a"}, {UnitKind::kHOO, "#c5b0d5"}};
  for (std::size_t a = 0; a < segmentation.activities.size(); ++a) {
    const auto& activity = segmentation.activities[a];
    svg += fmt::format(R"svg(<rect x="{:.1f}" y="2" width="{:.1f}" height="{:.0f}" fill="#aec7e8" stroke="#446"><title>activity {}: {} with {}</title></rect>)svg",
                       px(static_cast<double>(activity.start_frame)),
                       std::max(1.0, px(static_cast<double>(activity.end_frame + 1)) - px(static_cast<double>(activity.start_frame))),
                       kRowHeight - 6, a + 1, escape_markup(activity.hand), escape_markup(activity.object));
    svg += fmt::format(R"svg(<text x="{:.1f}" y="{:.0f}" font-size="10">{}</text>)svg", px(static_cast<double>(activity.start_frame)) + 3,
                       kRowHeight * 0.6, escape_markup(activity.object));
    for (const auto& unit : activity.units) {
      const std::string what = unit.kind == UnitKind::kHOO ? fmt::format("HOO {} on {}", unit.object, unit.background.value_or(""))
                                                           : fmt::format("HO {}", unit.object);
      svg += fmt::format(R"svg(<rect class="unit" x="{:.1f}" y="{:.0f}" width="{:.1f}" height="{:.0f}" fill="{}" stroke="#444"><title>{} (frames {}–{})</title></rect>)svg",
                         px(static_cast<double>(unit.start_frame)), kRowHeight + 2,
                         std::max(1.0, px(static_cast<double>(unit.end_frame + 1)) - px(static_cast<double>(unit.start_frame))),
                         kRowHeight - 6, colours.at(unit.kind), escape_markup(what), unit.start_frame, unit.end_frame);
    }
  }
  for (int tick = 0; tick <= 5; ++tick) {
    const double frame = frames * tick / 5.0;
    svg += fmt::format(R"svg(<text x="{:.1f}" y="{:.0f}" font-size="10" text-anchor="middle">{:.0f}</text>)svg", px(frame), kRowHeight * 2 + 16, frame);
  }
  svg += fmt::format(R"svg(<text x="{:.0f}" y="{:.0f}" font-size="11" text-anchor="middle">frame</text>)svg", kWidth / 2, kRowHeight * 2 + 32);
  return svg + "</svg>";
}

void tree_html(const bt::TreeNode& node, std::string& html) {
  const bool control = !node.children.empty();
  html += fmt::format(R"svg(<li><span class="{}">{}</span>)svg", control ? "control" : "action",
                      escape_markup(node.name.empty() ? node.kind : node.kind + ": " + node.name));
  if (!control && !node.ports.empty()) {
    html += " <small>";
    for (const auto& port : node.ports) html += escape_markup(port.name) + "=" + escape_markup(port.value.substr(0, 60)) + " ";
    html += "</small>";
  }
  if (control) {
    html += "<ul>";
    for (const auto& child : node.children) tree_html(child, html);
    html += "</ul>";
  }
  html += "</li>";
}

}  // namespace

std::string analysis_report_html(const analysis::AnalysisResult& result, const std::string& source_name) {
  const SignalIndex signals(result.signals);
  std::string html = fmt::format(R"svg(<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>showme report: {}</title><style>{}</style></head><body>)svg",
                                 escape_markup(source_name), kStyle);
  html += fmt::format("<h1>showme report: {}</h1><p>{} frames at {} frames/s, {} activities, {} scene graphs.</p>",
                      escape_markup(source_name), result.segmentation.frames, result.segmentation.fps,
                      result.segmentation.activities.size(), result.scene_graphs.size());
  html += R"svg(<section id="activities"><h2>Activities: hand–object and object–object signals</h2>)svg";
  for (std::size_t a = 0; a < result.segmentation.activities.size(); ++a) {
    html += activity_section(result, signals, a + 1, result.segmentation.activities[a]);
  }
  html += "</section>";
  html += R"svg(<section id="timeline"><h2>Interaction units and activities</h2>)svg" + timeline_svg(result.segmentation) + "</section>";
  html += R"svg(<section id="behavior-tree"><h2>Behavior Tree</h2><div class="tree"><ul>)svg";
  if (!result.task_plan.behavior_tree_xml.empty()) {
    const bt::BehaviorTree tree = bt::load_behavior_tree(result.task_plan.behavior_tree_xml, source_name + " (task plan)");
    tree_html(tree.root, html);
  }
  html += "</ul></div></section>";
  html += fmt::format(R"svg(<section id="parameters"><h2>Parameters and version</h2><p>showme {}</p><pre>{}</pre></section>)svg",
                      escape_markup(std::string(version())), escape_markup(analysis::to_json(result.parameters).dump(2)));
  return html + "</body></html>\n";
}

void write_analysis_report(const analysis::AnalysisResult& result, const std::string& source_name, const std::filesystem::path& path) {
  write_text_file(path, analysis_report_html(result, source_name), "report");
}

}  // namespace showme::report
