#include "showme/evaluation/evaluation_summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "showme/bench/percentile.hpp"

namespace showme::evaluation {
namespace {

void add_outcome(GroupSummary& group, const DemonstrationOutcome& outcome) {
  if (outcome.showme) group.showme.add(*outcome.showme);
  if (outcome.velocity) group.velocity.add(*outcome.velocity);
}

void add_pass_bys(std::map<long, PassByBand>& bands, const DemonstrationOutcome& outcome) {
  for (std::size_t i = 0; i < outcome.pass_bys.size(); ++i) {
    const long index = std::lround(std::floor(outcome.pass_bys[i].speed_mps / kPassByBandWidthMps));
    auto& band = bands[index];
    band.low_mps = static_cast<double>(index) * kPassByBandWidthMps;
    band.high_mps = band.low_mps + kPassByBandWidthMps;
    ++band.pass_bys;
    const auto count = [i](PassByBand::Counts& counts, const std::optional<MethodOutcome>& method) {
      if (!method) return;
      if (i < method->passed_object_absent.size() && method->passed_object_absent[i]) ++counts.passed_object_absent;
      if (method->comparison.success) ++counts.demonstration_successes;
    };
    count(band.showme, outcome.showme);
    count(band.velocity, outcome.velocity);
  }
}

}  // namespace

void MethodSummary::add(const MethodOutcome& outcome) {
  ++demonstrations;
  successes += outcome.comparison.success ? 1 : 0;
  boundary_errors_frames.insert(boundary_errors_frames.end(), outcome.comparison.boundary_errors_frames.begin(),
                                outcome.comparison.boundary_errors_frames.end());
  confusion.merge(outcome.confusion);
}

double MethodSummary::success_rate() const {
  return demonstrations == 0 ? 0.0 : static_cast<double>(successes) / static_cast<double>(demonstrations);
}

std::optional<double> MethodSummary::boundary_error_median() const {
  return bench::percentile(std::vector<double>(boundary_errors_frames.begin(), boundary_errors_frames.end()), 50.0);
}
std::optional<double> MethodSummary::boundary_error_p95() const {
  return bench::percentile(std::vector<double>(boundary_errors_frames.begin(), boundary_errors_frames.end()), 95.0);
}

NoiseLevelSummary summarize(double noise_sigma_m, double dropout_rate,
                            std::vector<DemonstrationOutcome> demonstrations) {
  NoiseLevelSummary summary;
  summary.noise_sigma_m = noise_sigma_m;
  summary.dropout_rate = dropout_rate;
  summary.overall.name = "overall";
  std::map<std::pair<int, std::string>, GroupSummary> tasks;
  GroupSummary paper_tasks{"tasks 3-5", {}, {}};
  std::map<long, PassByBand> pass_by_bands;
  for (const auto& outcome : demonstrations) {
    add_pass_bys(pass_by_bands, outcome);
    const auto& labels = outcome.labels;
    auto& task = tasks[{labels.task_order, labels.task}];
    task.name = labels.task;
    add_outcome(task, outcome);
    auto context = std::find_if(summary.contexts.begin(), summary.contexts.end(),
                                [&](const GroupSummary& group) { return group.name == labels.context; });
    if (context == summary.contexts.end()) {
      summary.contexts.push_back({labels.context, {}, {}});
      context = summary.contexts.end() - 1;
    }
    add_outcome(*context, outcome);
    if (labels.task_number >= 3 && labels.task_number <= 5) add_outcome(paper_tasks, outcome);
    add_outcome(summary.overall, outcome);
  }
  for (auto& [key, group] : tasks) summary.tasks.push_back(std::move(group));
  for (auto& [key, band] : pass_by_bands) summary.pass_by_bands.push_back(band);
  if (paper_tasks.showme.demonstrations + paper_tasks.velocity.demonstrations > 0) summary.extra.push_back(paper_tasks);
  summary.demonstrations = std::move(demonstrations);
  return summary;
}

}  // namespace showme::evaluation
