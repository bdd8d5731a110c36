// The report of the bundled demonstration: every section there, and its curves the numbers of
// signals.csv, read back from the SVG through the ranges each chart declares.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "bundled_analysis.hpp"
#include "showme/report/analysis_report.hpp"
#include "showme/report/svg_chart.hpp"

namespace showme::report {
namespace {

using testing::kDemonstration;

const analysis::AnalysisResult& bundled() { return testing::bundled_analysis(); }

std::string attribute(const std::string& element, const std::string& name) {
  const std::regex pattern(name + "=\"([^\"]*)\"");
  std::smatch match;
  return std::regex_search(element, match, pattern) ? match[1].str() : "";
}

ReportInputs inputs_named(std::string source_name) {
  ReportInputs inputs;
  inputs.source_name = std::move(source_name);
  inputs.keyframes_note = "no video given";
  inputs.replica_note = "none was run";
  return inputs;
}

TEST(AnalysisReport, HasEverySectionWithItsPlots) {
  const std::string html = analysis_report_html(bundled(), inputs_named("poses.csv"));
  for (const char* id : {"activities", "timeline", "keyframes", "behavior-tree", "replica", "parameters"}) {
    EXPECT_NE(html.find(std::string("<section id=\"") + id + "\""), std::string::npos) << id;
  }
  EXPECT_NE(html.find("id=\"activity-1\""), std::string::npos);
  EXPECT_NE(html.find("id=\"activity-2\""), std::string::npos);
  EXPECT_NE(html.find("HO: right_hand – cup_1"), std::string::npos);
  EXPECT_NE(html.find("OO: cup_1 – tray"), std::string::npos);
  EXPECT_NE(html.find("manipulation"), std::string::npos) << "the HO phases are shaded";
  EXPECT_NE(html.find("significant OO"), std::string::npos);
  EXPECT_NE(html.find("class=\"unit\""), std::string::npos) << "the units on the time axis";
  EXPECT_NE(html.find("class=\"bt-node\" data-kind=\"MoveTo\""), std::string::npos) << "the tree's action nodes";
  EXPECT_NE(html.find("No keyframes: no video given."), std::string::npos) << "a section without its input says why";
  EXPECT_NE(html.find("No replica: none was run."), std::string::npos);
  EXPECT_NE(html.find("&quot;hand_object_distance&quot;: 0.15"), std::string::npos) << "the parameters";
  EXPECT_EQ(html.find("<script"), std::string::npos) << "nothing runs";
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg")) << "nothing is fetched";
}

TEST(AnalysisReport, ItsCurvesAreTheNumbersOfTheSignals) {
  const auto& result = bundled();
  const std::string html = analysis_report_html(result, inputs_named("poses.csv"));
  // The first chart: activity 1's HO, right_hand with cup_1.
  const auto start = html.find("<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\"");
  ASSERT_NE(start, std::string::npos);
  const std::string chart = html.substr(start, html.find("</svg>", start) - start);
  const double x_min = std::stod(attribute(chart, "data-x-min")), x_max = std::stod(attribute(chart, "data-x-max"));
  std::istringstream plot(attribute(chart, "data-plot"));
  double left = 0, top = 0, width = 0, height = 0;
  plot >> left >> top >> width >> height;
  std::map<std::string, std::pair<double, double>> ranges{
      {"d_avg", {std::stod(attribute(chart, "data-left-min")), std::stod(attribute(chart, "data-left-max"))}},
      {"MI", {std::stod(attribute(chart, "data-right-min")), std::stod(attribute(chart, "data-right-max"))}}};

  std::map<std::pair<std::string, std::int64_t>, const infotheory::SignalRow*> rows;
  for (const auto& row : result.signals) {
    if ((row.a == "right_hand" && row.b == "cup_1") || (row.a == "cup_1" && row.b == "right_hand"))
      rows[{"", row.frame}] = &row;
  }
  std::size_t compared = 0;
  const std::regex polyline("<polyline data-series=\"([^\"]+)\"[^>]* points=\"([^\"]*)\"");
  for (auto match = std::sregex_iterator(chart.begin(), chart.end(), polyline); match != std::sregex_iterator();
       ++match) {
    const std::string series = (*match)[1];
    ASSERT_TRUE(ranges.count(series)) << series;
    const auto [low, high] = ranges[series];
    std::istringstream points((*match)[2]);
    std::string point;
    while (points >> point) {
      const auto comma = point.find(',');
      const double px = std::stod(point.substr(0, comma)), py = std::stod(point.substr(comma + 1));
      const double frame = x_min + (px - left) / width * (x_max - x_min);
      const double value = low + (top + height - py) / height * (high - low);
      const auto row = rows.find({"", std::llround(frame)});
      ASSERT_NE(row, rows.end()) << "a point at frame " << frame << " with no signal row";
      EXPECT_NEAR(frame, static_cast<double>(row->first.second), 0.01 / width * (x_max - x_min) + 1e-9);
      const double expected = series == "d_avg" ? row->second->average_distance : row->second->mutual_information_bits;
      // Pixels are written to 0.01: the value is known to that fraction of the axis.
      EXPECT_NEAR(value, expected, 0.006 / height * (high - low)) << series << " at frame " << frame;
      ++compared;
    }
  }
  EXPECT_GT(compared, 100U) << "both curves, every frame of the activity";
}

TEST(SvgChart, DecimatesForDisplayOnlyKeepingEnds) {
  std::vector<ChartPoint> points;
  for (int i = 0; i < 9000; ++i)
    points.push_back({static_cast<double>(i), std::sin(i * 0.01) + (i == 4321 ? 5.0 : 0.0)});
  const auto shown = decimate_for_display(points);
  EXPECT_LE(shown.size(), kMaxDisplayPoints);
  EXPECT_EQ(shown.front().x, 0.0);
  EXPECT_EQ(shown.back().x, 8999.0);
  EXPECT_TRUE(std::any_of(shown.begin(), shown.end(), [](const ChartPoint& p) { return p.x == 4321.0; }))
      << "a spike stays";
  EXPECT_TRUE(
      std::is_sorted(shown.begin(), shown.end(), [](const ChartPoint& a, const ChartPoint& b) { return a.x < b.x; }));
  const std::vector<ChartPoint> few{{0, 1}, {1, 2}};
  EXPECT_EQ(decimate_for_display(few).size(), 2U);
}

TEST(SvgChart, EscapesNamesAndBreaksCurvesAtMissingValues) {
  Chart chart;
  chart.title = "HO: <hand> & \"cup\"";
  chart.series.push_back({"d", "#000", {{0, 1}, {1, std::nan("")}, {2, 2}, {3, 3}}, false});
  const std::string svg = to_svg(chart);
  EXPECT_NE(svg.find("HO: &lt;hand&gt; &amp; &quot;cup&quot;"), std::string::npos);
  std::size_t polylines = 0;
  for (auto at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++polylines;
  EXPECT_EQ(polylines, 2U) << "the curve breaks where the value is missing";
}

TEST(SvgChart, ItsLegendKeysTheShadingAsWellAsTheCurves) {
  Chart chart;
  chart.series.push_back({"d_avg", "#1f77b4", {{0, 1}, {10, 2}}, false});
  chart.spans = {
      {"manipulation", 1, 3, "#2ca02c"}, {"contact only", 3, 4, "#ff7f0e"}, {"manipulation", 6, 8, "#2ca02c"}};
  const std::string svg = to_svg(chart);
  const std::regex key(
      R"re(<g class="span-legend" data-span="([^"]*)"><rect [^>]*fill="([^"]*)" fill-opacity="0.25")re");
  std::vector<std::pair<std::string, std::string>> keys;
  for (auto match = std::sregex_iterator(svg.begin(), svg.end(), key); match != std::sregex_iterator(); ++match)
    keys.emplace_back((*match)[1], (*match)[2]);
  const std::vector<std::pair<std::string, std::string>> expected{{"manipulation", "#2ca02c"},
                                                                  {"contact only", "#ff7f0e"}};
  EXPECT_EQ(keys, expected) << "one key per kind of span, in the order they first occur";
  EXPECT_EQ(to_svg(Chart{}).find("span-legend"), std::string::npos) << "no shading, no key";
  // The bundled report's charts key their phases.
  const std::string html = analysis_report_html(bundled(), inputs_named("poses.csv"));
  for (const char* phase : {"manipulation", "significant OO"})
    EXPECT_NE(html.find(std::string("<g class=\"span-legend\" data-span=\"") + phase + "\""), std::string::npos)
        << phase;
}

TEST(AnalysisReport, NamesAndMarksTheNodeWhereTheReplicaFailed) {
  ReportInputs inputs = inputs_named("poses.csv");
  nlohmann::ordered_json pose{{"position", {0.0, 0.0, 0.0}}, {"orientation", {0.0, 0.0, 0.0, 1.0}}, {"yaw_deg", 0.0}};
  nlohmann::ordered_json record{
      {"succeeded", false},
      {"failure", "move_to(cup_1): planning failed"},
      {"initial_object_poses", nlohmann::ordered_json::array()},
      {"final_object_poses", nlohmann::ordered_json::array()},
      {"placements", nlohmann::ordered_json::array()},
      {"cell", {{"robot_base", pose}, {"table", nullptr}, {"objects", nlohmann::ordered_json::array()}}}};
  // The root and the first activity fail with their child, the action node 2.
  record["nodes"] = {{{"id", 0}, {"name", "showme_task"}, {"state", "failure"}},
                     {{"id", 1}, {"name", "activity_1"}, {"state", "failure"}},
                     {{"id", 2}, {"name", "move_to(cup_1)"}, {"state", "failure"}},
                     {{"id", 3}, {"name", "grasp(cup_1)"}, {"state", "idle"}}};
  inputs.replica = record;
  const std::string html = analysis_report_html(bundled(), inputs);
  EXPECT_NE(html.find(R"(data-index="2" data-role="action" data-state="failure")"), std::string::npos);
  EXPECT_EQ(html.find("data-state=\"failure\""), html.rfind("data-state=\"failure\"")) << "one node marked";
  EXPECT_NE(html.find("Outlined in red: move_to(cup_1) (node 2), the action where the replica failed."),
            std::string::npos);
  record["succeeded"] = true;
  for (auto& node : record["nodes"]) node["state"] = "success";
  inputs.replica = record;
  const std::string succeeded = analysis_report_html(bundled(), inputs);
  EXPECT_EQ(succeeded.find("data-state"), std::string::npos);
  EXPECT_EQ(succeeded.find("Outlined in red"), std::string::npos);
}

}  // namespace
}  // namespace showme::report
