#include "showme/evaluation/demonstration_evaluation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "showme/analysis/demonstration_analysis.hpp"

namespace showme::evaluation {
namespace {

// Planar positions per element and frame, for the proximity test of the confusion table.
class PositionTable {
 public:
  explicit PositionTable(const PoseStream& poses) {
    const auto frames = static_cast<std::size_t>(poses.frame_count());
    for (const auto& sample : poses.samples) {
      auto& track = tracks_[sample.element];
      track.resize(frames);
      track[static_cast<std::size_t>(sample.frame)] = sample.pose.position.head<2>();
    }
  }

  [[nodiscard]] bool near(const std::string& a, const std::string& b, std::uint64_t frame, double distance) const {
    const auto first = tracks_.find(a);
    const auto second = tracks_.find(b);
    if (first == tracks_.end() || second == tracks_.end() || frame >= first->second.size()) return false;
    const auto& p = first->second[frame];
    const auto& q = second->second[frame];
    return p && q && (*p - *q).norm() < distance;
  }

 private:
  std::map<std::string, std::vector<std::optional<Eigen::Vector2d>>> tracks_;
};

bool names(const Segmentation& segmentation, const std::string& element) {
  for (const auto& activity : segmentation.activities) {
    for (const auto& primitive : activity.primitives) {
      if (primitive.object == element || primitive.target == element) return true;
    }
  }
  return false;
}

struct Judge {
  const Segmentation& truth;
  NearBackground near_background;
  const std::vector<PassByCase>& pass_bys;

  [[nodiscard]] MethodOutcome operator()(const Segmentation& found) const {
    MethodOutcome outcome;
    outcome.comparison = compare_segmentations(truth, found);
    outcome.confusion.add(truth, found, near_background);
    for (const auto& pass : pass_bys) outcome.passed_object_absent.push_back(!names(found, pass.passed));
    return outcome;
  }

  // A method that could not segment the demonstration found nothing in any frame.
  [[nodiscard]] MethodOutcome failed(const std::string& message) const {
    Segmentation nothing;
    nothing.frames = truth.frames;
    MethodOutcome outcome = (*this)(nothing);
    outcome.comparison.success = false;
    outcome.comparison.first_difference = fmt::format("analysis failed: {}", message);
    return outcome;
  }

  template <class Segment>
  [[nodiscard]] MethodOutcome run(Segment&& segment) const {
    try {
      return (*this)(segment());
    } catch (const std::exception& error) {
      return failed(error.what());
    }
  }
};

}  // namespace

const char* to_string(Method method) { return method == Method::kShowme ? "showme" : "velocity"; }

DemonstrationOutcome evaluate_demonstration(const DemonstrationInput& input, const EvaluationSettings& settings) {
  DemonstrationOutcome outcome;
  outcome.labels = input.labels;
  outcome.pass_bys = input.pass_bys;
  const PositionTable positions(input.reference_poses ? *input.reference_poses : input.poses);
  const double distance = settings.analysis.scene_graph.object_object_distance;
  const Judge judge{
      input.ground_truth,
      [&positions, distance](const std::string& object, const std::string& background, std::uint64_t frame) {
        return positions.near(object, background, frame, distance);
      },
      input.pass_bys};
  if (settings.run_showme) {
    outcome.showme = judge.run([&] {
      return analysis::analyze_demonstration(input.poses, input.labels.id, input.scene, settings.analysis).segmentation;
    });
  }
  if (settings.run_velocity) {
    outcome.velocity =
        judge.run([&] { return analyze_by_velocity(input.poses, input.scene, settings.velocity).segmentation; });
  }
  return outcome;
}

std::vector<DemonstrationOutcome> evaluate_demonstrations(std::size_t count, const InputFactory& make_input,
                                                          const LabelsOf& labels_of, const EvaluationSettings& settings,
                                                          int threads, const std::function<void(std::size_t)>& done) {
  std::vector<DemonstrationOutcome> outcomes(count);
  std::atomic<std::size_t> next{0};
  std::mutex progress;
  std::size_t finished = 0;
  const auto work = [&] {
    for (auto index = next++; index < count; index = next++) {
      try {
        outcomes[index] = evaluate_demonstration(make_input(index), settings);
      } catch (const std::exception& error) {
        // The demonstration itself could not be made: both methods fail on it, the run goes on.
        DemonstrationOutcome outcome;
        outcome.labels = labels_of(index);
        MethodOutcome failure;
        failure.comparison = {false, fmt::format("demonstration not generated: {}", error.what()), {}};
        if (settings.run_showme) outcome.showme = failure;
        if (settings.run_velocity) outcome.velocity = failure;
        outcomes[index] = std::move(outcome);
      }
      const std::scoped_lock lock(progress);
      ++finished;
      if (done) done(finished);
    }
  };
  const auto workers = static_cast<std::size_t>(std::clamp(threads, 1, 64));
  std::vector<std::thread> pool;
  for (std::size_t i = 1; i < std::min(workers, count); ++i) pool.emplace_back(work);
  work();
  for (auto& thread : pool) thread.join();
  return outcomes;
}

}  // namespace showme::evaluation
