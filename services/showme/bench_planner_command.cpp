// `showme bench planner`: MotionBenchMaker's Panda problems planned with the project's settings
// (RRTConnect, every returned path and timed trajectory proven free by the collision world's
// certificate, bounded shortcutting, time-optimal parameterization at 1 kHz) next to plain OMPL
// defaults on the same model in the same run, over every problem (those the project's model
// refuses counted unsolved, with why). Every
// returned path is re-checked by an independent dense pass (joint steps of at most 0.005 rad,
// each state against the full model), every trajectory against the joint limits at 1 kHz.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "showme/bench/percentile.hpp"
#include "showme/core/error.hpp"
#include "showme/core/progress.hpp"
#include "showme/core/text_file.hpp"
#include "showme/planner/collision_world.hpp"
#include "showme/planner/motion_bench_maker.hpp"
#include "showme/planner/motion_planner.hpp"
#include "showme/planner/robot_model.hpp"
#include "showme/planner/self_collision_model.hpp"
#include "showme/planner/trajectory_timing.hpp"

namespace showme::cli {
namespace {

namespace pl = showme::planner;

constexpr double kDenseStepRad = 0.005;
// Finite differences of 1 kHz samples and the parameterization's own rounding may exceed a limit
// by this fraction without the trajectory breaking it.
constexpr double kLimitTolerance = 1e-3;

struct BenchPlannerOptions {
  std::string problems;
  std::string planner{"RRTConnect"};
  double time_limit_s{1.0};
  int limit{0};  // problems per scenario, 0: all
  std::string json;
  bool profile{false};
  // Another robot model than the project's Panda, as the planner service takes one: the problems'
  // own model, for example, with its joint limits.
  std::string urdf;
  std::string base_link{"panda_link0"};
  std::string tip_link{"panda_hand_tcp"};
  std::string limits;
};

// Where the project's planning time goes: the state checks (collision queries of the sampling
// and the shortcutting) and the certificate's proofs (clearance queries), as the planner calls
// them. Only timed with --profile: the clock costs about as much as a box test.
struct Profile {
  std::size_t state_checks{0};
  double state_check_s{0.0};
  std::size_t proofs{0};
  double proof_s{0.0};
  double plan_s{0.0};  // plan_joint_motion as a whole, for the remainder (OMPL's own work)
};

// One method over every problem of a scenario (or of all of them). A problem the project's model
// refuses (start or goal invalid) is unsolved and not timed; every other problem the method was
// asked enters the time series, an unsolved one with the time it spent (its time limit).
struct MethodRun {
  std::size_t problems{0};
  std::size_t solved{0};
  std::size_t refused{0};    // start or goal invalid under the project's model
  std::size_t timed_out{0};  // asked, and no path proven within the time limit
  std::vector<double> planning_s;
  std::vector<double> simplification_s;
  std::vector<double> total_s;
  std::vector<double> length_rad;      // solved only
  std::size_t dense_collisions{0};     // solved paths the dense re-check found a collision on
  std::size_t executed_collisions{0};  // timed trajectories (blends included) found in collision
  std::size_t limit_violations{0};     // trajectories above a velocity or acceleration limit
  std::size_t not_parameterized{0};
  std::size_t stopped_at_corners{0};  // timed trajectories whose blends collided: they follow the path exactly
  std::size_t timed_not_proven{0};    // timed trajectories the certificate could not prove free

  void add(const MethodRun& other) {
    problems += other.problems;
    solved += other.solved;
    refused += other.refused;
    timed_out += other.timed_out;
    const auto append = [](std::vector<double>& to, const std::vector<double>& from) {
      to.insert(to.end(), from.begin(), from.end());
    };
    append(planning_s, other.planning_s);
    append(simplification_s, other.simplification_s);
    append(total_s, other.total_s);
    append(length_rad, other.length_rad);
    dense_collisions += other.dense_collisions;
    executed_collisions += other.executed_collisions;
    limit_violations += other.limit_violations;
    not_parameterized += other.not_parameterized;
    stopped_at_corners += other.stopped_at_corners;
    timed_not_proven += other.timed_not_proven;
  }
  [[nodiscard]] bool clean() const {
    return dense_collisions == 0 && executed_collisions == 0 && limit_violations == 0 && timed_not_proven == 0;
  }
};

struct RefusedProblem {
  int index{0};
  std::string reason;
};

struct ScenarioRun {
  std::string name;
  std::vector<RefusedProblem> refused;
  MethodRun project;
  MethodRun baseline;
};

// An empty series prints "nan" and is written as null, as before percentiles were optional.
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// True when every 1 kHz sample is within the limits (finite differences of positions included).
bool within_limits(const JointTrajectory& trajectory, const std::vector<pl::JointLimits>& limits) {
  const auto& points = trajectory.points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = 0; j < limits.size(); ++j) {
      if (std::abs(points[i].velocities[j]) > limits[j].velocity * (1.0 + kLimitTolerance)) return false;
      if (std::abs(points[i].accelerations[j]) > limits[j].acceleration * (1.0 + kLimitTolerance)) return false;
      if (i > 0) {
        const double dt = points[i].time_from_start - points[i - 1].time_from_start;
        if (dt > 0.0 && std::abs(points[i].positions[j] - points[i - 1].positions[j]) / dt >
                            limits[j].velocity * (1.0 + kLimitTolerance)) {
          return false;
        }
      }
    }
  }
  return true;
}

// Plans one problem (with plan_valid and plan_certified instead when given); false when the
// project's model refused it (start or goal invalid).
bool run_method(const pl::RobotModel& model, const pl::StateValidity& valid, const pl::PathValidity& certified,
                const pl::BenchmarkRequest& request, const pl::MotionPlanningOptions& options, bool parameterize,
                MethodRun& run, const pl::StateValidity& plan_valid = {}, const pl::PathValidity& plan_certified = {}) {
  ++run.problems;
  // The planner may get instrumented checks (--profile); the re-checks and the timing never do.
  const auto plan = pl::plan_joint_motion(model.limits(), plan_valid ? plan_valid : valid, request.start, request.goal,
                                          options, plan_certified ? plan_certified : certified);
  if (plan.status == pl::MotionPlanStatus::kStartInvalid || plan.status == pl::MotionPlanStatus::kGoalInvalid) {
    ++run.refused;
    return false;
  }
  run.planning_s.push_back(plan.planning_time_s);
  run.simplification_s.push_back(plan.simplification_time_s);
  run.total_s.push_back(plan.planning_time_s + plan.simplification_time_s);
  if (plan.status != pl::MotionPlanStatus::kSolved) {
    ++run.timed_out;
    return true;
  }
  ++run.solved;
  run.length_rad.push_back(pl::path_length(plan.path));
  if (pl::first_invalid_state(plan.path, valid, kDenseStepRad)) ++run.dense_collisions;
  if (!parameterize) return true;
  try {
    const pl::TimedPath timed = pl::time_path(model, plan.path, valid, 1.0, 1.0, kDenseStepRad, certified);
    if (!within_limits(timed.trajectory, model.limits())) ++run.limit_violations;
    if (!timed.blended) ++run.stopped_at_corners;
    if (!timed.collision_free) ++run.timed_not_proven;
    // Every 1 ms sample (at most kDenseStepRad apart) against the full model, independently of
    // time_path's own check.
    std::vector<Eigen::VectorXd> executed;
    for (const auto& point : timed.trajectory.points) {
      executed.push_back(
          Eigen::Map<const Eigen::VectorXd>(point.positions.data(), static_cast<Eigen::Index>(point.positions.size())));
    }
    if (pl::first_invalid_state(executed, valid, kDenseStepRad)) ++run.executed_collisions;
  } catch (const Error&) {
    ++run.not_parameterized;
  }
  return true;
}

std::vector<std::filesystem::path> scenario_directories(const std::filesystem::path& root) {
  std::vector<std::filesystem::path> directories;
  const auto has_problems = [](const std::filesystem::path& directory) {
    for (const auto& entry : std::filesystem::directory_iterator(directory)) {
      if (entry.path().filename().string().rfind("scene", 0) == 0) return true;
    }
    return false;
  };
  if (!std::filesystem::is_directory(root)) throw InvalidInputError(fmt::format("{}: not a directory", root.string()));
  if (has_problems(root)) return {root};
  for (const auto& entry : std::filesystem::directory_iterator(root)) {
    if (entry.is_directory() && has_problems(entry.path())) directories.push_back(entry.path());
  }
  std::sort(directories.begin(), directories.end());
  if (directories.empty()) {
    throw InvalidInputError(
        fmt::format("{}: no sceneNNNN.yaml / requestNNNN.yaml pairs in it or its subdirectories", root.string()));
  }
  return directories;
}

double median_ms(const std::vector<double>& seconds) { return 1e3 * bench::percentile(seconds, 50).value_or(kNone); }
double p95_ms(const std::vector<double>& seconds) { return 1e3 * bench::percentile(seconds, 95).value_or(kNone); }

nlohmann::ordered_json to_json(const MethodRun& run) {
  const auto number = [](double value) {
    return std::isnan(value) ? nlohmann::ordered_json() : nlohmann::ordered_json(value);
  };
  return {{"problems", run.problems},
          {"solved", run.solved},
          {"solved_fraction",
           run.problems == 0 ? 0.0 : static_cast<double>(run.solved) / static_cast<double>(run.problems)},
          {"refused", run.refused},
          {"timed_out", run.timed_out},
          {"timed_problems", run.total_s.size()},
          {"planning_s_median", number(bench::percentile(run.planning_s, 50).value_or(kNone))},
          {"planning_s_p95", number(bench::percentile(run.planning_s, 95).value_or(kNone))},
          {"simplification_s_median", number(bench::percentile(run.simplification_s, 50).value_or(kNone))},
          {"simplification_s_p95", number(bench::percentile(run.simplification_s, 95).value_or(kNone))},
          {"total_s_median", number(bench::percentile(run.total_s, 50).value_or(kNone))},
          {"total_s_p95", number(bench::percentile(run.total_s, 95).value_or(kNone))},
          {"path_length_rad_median", number(bench::percentile(run.length_rad, 50).value_or(kNone))},
          {"dense_recheck_collisions", run.dense_collisions},
          {"executed_trajectory_collisions", run.executed_collisions},
          {"limit_violations", run.limit_violations},
          {"not_parameterized", run.not_parameterized},
          {"stopped_at_corners", run.stopped_at_corners},
          {"timed_not_proven", run.timed_not_proven}};
}

void print_runs(const std::string& name, const MethodRun& p, const MethodRun& b) {
  fmt::print("{}: {} problems\n", name, p.problems);
  fmt::print(
      "  showme   solved {}/{} (refused {}, timed out {})  total median {:.1f} ms p95 {:.1f} ms  planning median "
      "{:.1f} ms p95 {:.1f} ms  simplification median {:.1f} ms p95 {:.1f} ms  path {:.2f} rad  dense re-check "
      "collisions {} (timed: {})  limit violations {}  stopped at corners {}  timed not proven {}\n",
      p.solved, p.problems, p.refused, p.timed_out, median_ms(p.total_s), p95_ms(p.total_s), median_ms(p.planning_s),
      p95_ms(p.planning_s), median_ms(p.simplification_s), p95_ms(p.simplification_s),
      bench::percentile(p.length_rad, 50).value_or(kNone), p.dense_collisions, p.executed_collisions,
      p.limit_violations, p.stopped_at_corners, p.timed_not_proven);
  fmt::print(
      "  baseline solved {}/{} (refused {}, timed out {})  planning median {:.1f} ms p95 {:.1f} ms  path {:.2f} rad  "
      "dense re-check collisions {}\n",
      b.solved, b.problems, b.refused, b.timed_out, median_ms(b.planning_s), p95_ms(b.planning_s),
      bench::percentile(b.length_rad, 50).value_or(kNone), b.dense_collisions);
}

int run_bench_planner(const BenchPlannerOptions& options) {
  const pl::RobotModel model = options.urdf.empty()
                                   ? pl::RobotModel::panda()
                                   : pl::RobotModel(options.urdf, options.base_link, options.tip_link, options.limits);
  const pl::SelfCollisionModel self_collision(model);
  pl::MotionPlanningOptions project;
  project.planner = options.planner;
  project.time_limit_s = options.time_limit_s;
  // Plain OMPL: its default motion resolution (1% of the space's extent) and range, one attempt,
  // no second check, no simplification.
  pl::MotionPlanningOptions baseline = project;
  baseline.simplify = false;
  baseline.range_rad = 0.0;
  baseline.restart_after_s = 0.0;
  baseline.second_check = false;
  {
    double extent_squared = 0.0;
    for (const auto& limit : model.limits()) extent_squared += std::pow(limit.upper - limit.lower, 2);
    baseline.check_step_rad = 0.01 * std::sqrt(extent_squared);
  }
  const auto names = pl::planner_names();
  if (std::find(names.begin(), names.end(), options.planner) == names.end()) {
    throw InvalidInputError(
        fmt::format("no OMPL planner named '{}' (have: {})", options.planner, fmt::join(names, ", ")));
  }

  std::vector<ScenarioRun> scenarios;
  for (const auto& directory : scenario_directories(options.problems)) {
    auto problems = pl::read_benchmark_scenario(directory);
    if (options.limit > 0 && problems.size() > static_cast<std::size_t>(options.limit))
      problems.resize(static_cast<std::size_t>(options.limit));
    ScenarioRun scenario;
    Profile profile;
    scenario.name = directory.filename().string();
    Progress progress(fmt::format("planning {}", scenario.name), static_cast<std::int64_t>(problems.size()),
                      "problems");
    for (const auto& problem : problems) {
      progress.update(static_cast<std::int64_t>(scenario.project.problems));
      pl::CollisionWorld world(model, self_collision);
      world.set_objects(problem.scene.objects);
      world.allow(problem.scene.allowed_collisions);
      const double width = std::clamp(problem.request.start_gripper_width, 0.0, model.hand().max_opening());
      const auto valid = world.validity_function(width);
      const pl::PathValidity certified = world.path_validity_function(width);
      pl::StateValidity project_valid;
      pl::PathValidity project_certified;
      if (options.profile) {
        project_valid = [&profile, valid](const Eigen::VectorXd& q) {
          const auto started = std::chrono::steady_clock::now();
          const bool free = valid(q);
          ++profile.state_checks;
          profile.state_check_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
          return free;
        };
        project_certified = [&profile, certified](const std::vector<Eigen::VectorXd>& path) {
          const auto started = std::chrono::steady_clock::now();
          const bool free = certified(path);
          ++profile.proofs;
          profile.proof_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
          return free;
        };
      }
      const std::size_t timed_before = scenario.project.total_s.size();
      const bool asked = run_method(model, valid, certified, problem.request, project, true, scenario.project,
                                    project_valid, project_certified);
      if (scenario.project.total_s.size() > timed_before) profile.plan_s += scenario.project.total_s.back();
      (void)run_method(model, valid, {}, problem.request, baseline, false, scenario.baseline);
      if (asked) continue;
      const auto invalid = [&](const Eigen::VectorXd& q, const char* which) -> std::optional<std::string> {
        if (!model.within_limits(q, 1e-9)) return fmt::format("{} outside the joint limits", which);
        if (const auto pair = world.first_collision(q, width))
          return fmt::format("{}: {} - {}", which, pair->first, pair->second);
        return std::nullopt;
      };
      auto reason = invalid(problem.request.start, "start");
      if (!reason) reason = invalid(problem.request.goal, "goal");
      scenario.refused.push_back({problem.index, reason.value_or("refused")});
    }
    progress.clear();
    print_runs(scenario.name, scenario.project, scenario.baseline);
    if (options.profile) {
      const double total = std::max(profile.plan_s, 1e-12);
      fmt::print(
          "  profile  planning + simplification {:.1f} ms: state checks {} ({:.1f} ms, {:.0f}%, {:.1f} us each), "
          "proofs {} ({:.1f} ms, {:.0f}%), the rest (OMPL's own work) {:.1f} ms\n",
          1e3 * profile.plan_s, profile.state_checks, 1e3 * profile.state_check_s,
          100.0 * profile.state_check_s / total,
          profile.state_checks == 0 ? 0.0 : 1e6 * profile.state_check_s / static_cast<double>(profile.state_checks),
          profile.proofs, 1e3 * profile.proof_s, 100.0 * profile.proof_s / total,
          1e3 * (profile.plan_s - profile.state_check_s - profile.proof_s));
    }
    for (const auto& refused : scenario.refused)
      fmt::print("  refused request{:04d}: {}\n", refused.index, refused.reason);
    std::fflush(stdout);
    scenarios.push_back(std::move(scenario));
  }
  MethodRun all_project;
  MethodRun all_baseline;
  for (const auto& scenario : scenarios) {
    all_project.add(scenario.project);
    all_baseline.add(scenario.baseline);
  }
  if (scenarios.size() > 1) print_runs("all scenarios", all_project, all_baseline);

  if (!options.json.empty()) {
    nlohmann::ordered_json json{{"planner", options.planner},
                                {"time_limit_s", options.time_limit_s},
                                {"dense_step_rad", kDenseStepRad},
                                {"scenarios", nlohmann::ordered_json::array()}};
    for (const auto& scenario : scenarios) {
      auto refused = nlohmann::ordered_json::array();
      for (const auto& problem : scenario.refused)
        refused.push_back({{"index", problem.index}, {"reason", problem.reason}});
      json["scenarios"].push_back({{"name", scenario.name},
                                   {"problems", scenario.project.problems},
                                   {"refused", refused},
                                   {"showme", to_json(scenario.project)},
                                   {"baseline", to_json(scenario.baseline)}});
    }
    json["all"] = {{"showme", to_json(all_project)}, {"baseline", to_json(all_baseline)}};
    write_text_file(options.json, json.dump(2) + "\n", "bench planner report");
  }
  return all_project.clean() ? EXIT_SUCCESS : EXIT_FAILURE;
}
}  // namespace

void add_bench_planner_command(CLI::App& bench, Action& action) {
  auto options = std::make_shared<BenchPlannerOptions>();
  CLI::App* command = bench.add_subcommand(
      "planner",
      "MotionBenchMaker Panda problems: solved, planning and simplification time, path length, dense re-check, "
      "next to plain OMPL defaults");
  command->footer(kProgressHelp);
  command
      ->add_option("--problems", options->problems,
                   "A directory of sceneNNNN.yaml / requestNNNN.yaml pairs, or of such directories (one per scenario)")
      ->required()
      ->check(CLI::ExistingDirectory);
  command->add_option("--planner", options->planner, "OMPL geometric planner")->capture_default_str();
  command->add_option("--time-limit", options->time_limit_s, "Seconds per problem and method")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--limit", options->limit, "Problems per scenario (0: all)")->check(CLI::NonNegativeNumber);
  command->add_option("--json", options->json, "Also write the figures to this JSON file");
  command->add_flag("--profile", options->profile,
                    "Also time the project's state checks and proofs (the clock adds to the times)");
  auto* urdf = command->add_option("--urdf", options->urdf, "Another arm's URDF (default: the project's Panda)")
                   ->check(CLI::ExistingFile);
  command->add_option("--base-link", options->base_link, "With --urdf: the chain's base link")
      ->needs(urdf)
      ->capture_default_str();
  command->add_option("--tip-link", options->tip_link, "With --urdf: the chain's tip link")
      ->needs(urdf)
      ->capture_default_str();
  command->add_option("--limits", options->limits, "With --urdf: acceleration limits YAML")
      ->needs(urdf)
      ->check(CLI::ExistingFile);
  command->callback([&action, options] { action = [options] { return run_bench_planner(*options); }; });
}

}  // namespace showme::cli
