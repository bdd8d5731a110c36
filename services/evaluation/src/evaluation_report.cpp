#include "showme/evaluation/evaluation_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <functional>
#include <map>
#include <regex>

namespace showme::evaluation {
namespace {

constexpr std::array kClasses{InteractionClass::kIdle, InteractionClass::kHO, InteractionClass::kHOO};

std::string percent(const MethodSummary& summary) {
  return summary.demonstrations == 0 ? "-" : fmt::format("{:.1f}%", 100.0 * summary.success_rate());
}

std::string boundary(const MethodSummary& summary) {
  const auto median = summary.boundary_error_median();
  const auto p95 = summary.boundary_error_p95();
  return median ? fmt::format("{:.0f} / {:.0f}", *median, *p95) : "-";
}

}  // namespace

std::string level_title(const NoiseLevelSummary& level) {
  if (level.through_video) {
    return fmt::format("rendered videos through perception ({} demonstrations)", level.demonstrations.size());
  }
  return fmt::format("noise sigma = {:.3f} m, dropouts {:.1f}% ({} demonstrations)", level.noise_sigma_m,
                     100.0 * level.dropout_rate, level.demonstrations.size());
}

namespace {

std::vector<const GroupSummary*> rows_of(const NoiseLevelSummary& level) {
  std::vector<const GroupSummary*> rows;
  for (const auto& group : level.tasks) rows.push_back(&group);
  for (const auto& group : level.contexts) rows.push_back(&group);
  for (const auto& group : level.extra) rows.push_back(&group);
  rows.push_back(&level.overall);
  return rows;
}

std::vector<std::string> header_of(const EvaluationReport& report) {
  std::vector<std::string> header{"group", "n"};
  for (const auto method : report.methods) header.push_back(fmt::format("{} success", to_string(method)));
  for (const auto method : report.methods) header.push_back(fmt::format("{} boundary med / p95", to_string(method)));
  return header;
}

std::vector<std::string> row_of(const EvaluationReport& report, const GroupSummary& group) {
  const auto& any = report.methods.empty() ? group.showme : group.of(report.methods.front());
  std::vector<std::string> row{group.name, fmt::format("{}", any.demonstrations)};
  for (const auto method : report.methods) row.push_back(percent(group.of(method)));
  for (const auto method : report.methods) row.push_back(boundary(group.of(method)));
  return row;
}

using Table = std::vector<std::vector<std::string>>;  // header first

// Columns aligned, the first to the left and the others to the right, indented by two.
std::string text_of(const Table& table) {
  std::vector<std::size_t> widths(table.front().size(), 0);
  for (const auto& row : table) {
    for (std::size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], row[i].size());
  }
  std::string text;
  for (const auto& row : table) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
      line += i == 0 ? fmt::format("  {:<{}}", row[i], widths[i]) : fmt::format("  {:>{}}", row[i], widths[i]);
    }
    text += line + "\n";
  }
  return text;
}

// `emphasized(r)` for the data row r (0 = the first after the header) makes its cells bold.
std::string markdown_of(const Table& table, const std::function<bool(std::size_t)>& emphasized = {}) {
  std::string text = "|";
  for (const auto& cell : table.front()) text += " " + cell + " |";
  text += "\n|";
  for (std::size_t i = 0; i < table.front().size(); ++i) text += i == 0 ? "---|" : "---:|";
  text += "\n";
  for (std::size_t r = 1; r < table.size(); ++r) {
    const bool bold = emphasized && emphasized(r - 1);
    text += "|";
    for (const auto& cell : table[r]) text += bold ? " **" + cell + "** |" : " " + cell + " |";
    text += "\n";
  }
  return text;
}

Table group_table(const EvaluationReport& report, const NoiseLevelSummary& level) {
  Table table{header_of(report)};
  for (const auto* group : rows_of(level)) table.push_back(row_of(report, *group));
  return table;
}

std::string share(std::size_t part, std::size_t whole) {
  return whole == 0 ? "-"
                    : fmt::format("{:.1f}% ({}/{})", 100.0 * static_cast<double>(part) / static_cast<double>(whole),
                                  part, whole);
}

Table pass_by_table(const EvaluationReport& report, const NoiseLevelSummary& level) {
  Table table{{"carrying speed (m/s)", "pass-bys"}};
  for (const auto method : report.methods)
    table.front().push_back(fmt::format("{}: passed object absent", to_string(method)));
  for (const auto method : report.methods)
    table.front().push_back(fmt::format("{}: demonstration right", to_string(method)));
  for (const auto& band : level.pass_by_bands) {
    std::vector<std::string> row{fmt::format("{:.1f}-{:.1f}", band.low_mps, band.high_mps),
                                 fmt::format("{}", band.pass_bys)};
    for (const auto method : report.methods) row.push_back(share(band.of(method).passed_object_absent, band.pass_bys));
    for (const auto method : report.methods)
      row.push_back(share(band.of(method).demonstration_successes, band.pass_bys));
    table.push_back(std::move(row));
  }
  return table;
}

}  // namespace

std::string text_tables(const EvaluationReport& report) {
  std::string text;
  for (const auto& level : report.levels) {
    text += fmt::format("{}: {}\n", report.benchmark, level_title(level)) + text_of(group_table(report, level)) + "\n";
  }
  return text;
}

std::string markdown_tables(const EvaluationReport& report) {
  std::string text;
  for (const auto& level : report.levels) {
    const auto rows = rows_of(level);
    const auto emphasized = [&](std::size_t r) {
      return rows[r] == &level.overall || (!level.extra.empty() && rows[r] == &level.extra.front());
    };
    text += fmt::format("#### {}\n\n", level_title(level)) + markdown_of(group_table(report, level), emphasized) + "\n";
  }
  return text;
}

std::string text_pass_bys(const EvaluationReport& report) {
  std::string text;
  for (const auto& level : report.levels) {
    if (level.pass_by_bands.empty()) continue;
    text += fmt::format("pass-bys by carrying speed, {}:\n", level_title(level)) +
            text_of(pass_by_table(report, level)) + "\n";
  }
  return text;
}

std::string markdown_pass_bys(const EvaluationReport& report) {
  std::string text;
  for (const auto& level : report.levels) {
    if (level.pass_by_bands.empty()) continue;
    text += fmt::format("#### pass-bys by carrying speed, {}\n\n", level_title(level)) +
            markdown_of(pass_by_table(report, level)) + "\n";
  }
  return text;
}

std::string text_confusion(const ConfusionTable& table) {
  std::string text = fmt::format("  {:<14}", "truth \\ found");
  for (const auto found : kClasses) text += fmt::format("  {:>16}", to_string(found));
  text += "\n";
  for (const auto truth : kClasses) {
    text += fmt::format("  {:<14}", to_string(truth));
    for (const auto found : kClasses) {
      text += fmt::format("  {:>8} ({:>5.1f}%)", table.count(truth, found), 100.0 * table.row_fraction(truth, found));
    }
    text += "\n";
  }
  text += fmt::format("  frame accuracy {:.1f}% of {} frames\n", 100.0 * table.accuracy(), table.total());
  return text;
}

std::string markdown_confusion(const ConfusionTable& table) {
  std::string text = "| truth \\ found |";
  for (const auto found : kClasses) text += fmt::format(" {} |", to_string(found));
  text += "\n|---|---:|---:|---:|\n";
  for (const auto truth : kClasses) {
    text += fmt::format("| {} |", to_string(truth));
    for (const auto found : kClasses) {
      text += fmt::format(" {} ({:.1f}%) |", table.count(truth, found), 100.0 * table.row_fraction(truth, found));
    }
    text += "\n";
  }
  text += fmt::format("\nFrame accuracy {:.1f}% of {} frames.\n", 100.0 * table.accuracy(), table.total());
  return text;
}

std::string explanations(const EvaluationReport& report) {
  std::string text;
  for (const auto& level : report.levels) {
    for (const auto& outcome : level.demonstrations) {
      for (const auto method : report.methods) {
        const auto& result = outcome.of(method);
        if (!result || result->comparison.success) continue;
        const std::string where = level.through_video ? std::string("through video")
                                                      : fmt::format("sigma {:.3f} m, dropouts {:.1f}%",
                                                                    level.noise_sigma_m, 100.0 * level.dropout_rate);
        text += fmt::format("{}: {} [{}]: {}\n", where, outcome.labels.id, to_string(method),
                            result->comparison.first_difference);
      }
    }
  }
  return text;
}

std::vector<FailureReason> failure_reasons(const NoiseLevelSummary& level, Method method) {
  static const std::vector<std::pair<std::regex, std::string>> kGeneralizations{
      {std::regex(R"(demonstration not generated: .*)"), "demonstration not generated"},
      {std::regex(R"(analysis failed: .*nothing to program.*)"), "analysis failed: nothing to program"},
      {std::regex(R"(activity \d+ \([^)]*\))"), "activity"},
      {std::regex(R"(\(extra activity .*)"), "(extra activity)"},
      {std::regex(R"(\(missing activity .*)"), "(missing activity)"},
      {std::regex(R"(expected \d+, got \d+)"), "expected n, got m"},
      {std::regex(R"(primitive \d+)"), "primitive"},
      {std::regex(R"(move_to\([^,()]+, [^()]+\))"), "move_to(o, bg)"},
      {std::regex(R"(move_pattern\([^()]+\))"), "move_pattern(o, bg)"},
      {std::regex(R"(move_to\([^,()]+\))"), "move_to(o)"},
      {std::regex(R"((grasp|release|move_away)\([^()]+\))"), "$1(o)"},
      {std::regex(R"(held object \S+, got \S+ \(.*\))"), "held object o, got another"},
      {std::regex(R"(\d+(\.\d+)?)"), "#"},
  };
  std::map<std::string, std::size_t> counts;
  for (const auto& outcome : level.demonstrations) {
    const auto& result = outcome.of(method);
    if (!result || result->comparison.success) continue;
    std::string reason = result->comparison.first_difference;
    for (const auto& [pattern, replacement] : kGeneralizations)
      reason = std::regex_replace(reason, pattern, replacement);
    // The same action on both sides once names are dropped: what differed was a name.
    static const std::regex kSameShape(R"(expected ([a-z_]+\([^()]*\)), got \1$)");
    reason = std::regex_replace(reason, kSameShape, "expected $1, got $1 with another name");
    ++counts[reason];
  }
  std::vector<FailureReason> reasons;
  for (const auto& [reason, count] : counts) reasons.push_back({reason, count});
  std::stable_sort(reasons.begin(), reasons.end(),
                   [](const FailureReason& a, const FailureReason& b) { return a.count > b.count; });
  return reasons;
}

namespace {

nlohmann::ordered_json to_json(const ConfusionTable& table) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::object();
  for (const auto truth : kClasses) {
    nlohmann::ordered_json row = nlohmann::ordered_json::object();
    for (const auto found : kClasses) row[std::string(to_string(found))] = table.count(truth, found);
    rows[std::string(to_string(truth))] = row;
  }
  return rows;
}

nlohmann::ordered_json to_json(const MethodSummary& summary) {
  nlohmann::ordered_json json{{"demonstrations", summary.demonstrations},
                              {"successes", summary.successes},
                              {"success_rate", summary.success_rate()}};
  const auto median = summary.boundary_error_median();
  json["boundary_error_median_frames"] = median ? nlohmann::ordered_json(*median) : nlohmann::ordered_json();
  const auto p95 = summary.boundary_error_p95();
  json["boundary_error_p95_frames"] = p95 ? nlohmann::ordered_json(*p95) : nlohmann::ordered_json();
  json["confusion"] = to_json(summary.confusion);
  return json;
}

nlohmann::ordered_json to_json(const EvaluationReport& report, const GroupSummary& group) {
  nlohmann::ordered_json json{{"name", group.name}};
  for (const auto method : report.methods) json[to_string(method)] = to_json(group.of(method));
  return json;
}

}  // namespace

nlohmann::ordered_json to_json(const EvaluationReport& report) {
  nlohmann::ordered_json json{{"benchmark", report.benchmark}};
  json["methods"] = nlohmann::ordered_json::array();
  for (const auto method : report.methods) json["methods"].push_back(to_string(method));
  json["levels"] = nlohmann::ordered_json::array();
  for (const auto& level : report.levels) {
    nlohmann::ordered_json entry{{"noise_sigma_m", level.noise_sigma_m},
                                 {"dropout_rate", level.dropout_rate},
                                 {"through_video", level.through_video}};
    const auto groups = [&](const std::vector<GroupSummary>& list) {
      nlohmann::ordered_json array = nlohmann::ordered_json::array();
      for (const auto& group : list) array.push_back(to_json(report, group));
      return array;
    };
    entry["tasks"] = groups(level.tasks);
    entry["contexts"] = groups(level.contexts);
    entry["subsets"] = groups(level.extra);
    entry["overall"] = to_json(report, level.overall);
    entry["pass_by_bands"] = nlohmann::ordered_json::array();
    for (const auto& band : level.pass_by_bands) {
      nlohmann::ordered_json item{{"low_mps", band.low_mps}, {"high_mps", band.high_mps}, {"pass_bys", band.pass_bys}};
      for (const auto method : report.methods) {
        item[to_string(method)] = {{"passed_object_absent", band.of(method).passed_object_absent},
                                   {"demonstration_successes", band.of(method).demonstration_successes}};
      }
      entry["pass_by_bands"].push_back(item);
    }
    nlohmann::ordered_json demonstrations = nlohmann::ordered_json::array();
    for (const auto& outcome : level.demonstrations) {
      nlohmann::ordered_json item{
          {"id", outcome.labels.id}, {"task", outcome.labels.task}, {"context", outcome.labels.context}};
      for (const auto method : report.methods) {
        const auto& result = outcome.of(method);
        if (!result) continue;
        item[to_string(method)] = {{"success", result->comparison.success},
                                   {"first_difference", result->comparison.first_difference},
                                   {"boundary_errors_frames", result->comparison.boundary_errors_frames}};
      }
      demonstrations.push_back(item);
    }
    entry["demonstrations"] = demonstrations;
    json["levels"].push_back(entry);
  }
  return json;
}

}  // namespace showme::evaluation
