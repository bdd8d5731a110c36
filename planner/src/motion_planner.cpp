#include "showme/planner/motion_planner.hpp"

#include <fmt/format.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>

#include "showme/core/error.hpp"

namespace showme::planner {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using PlannerFactory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class Planner>
PlannerFactory factory() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<Planner>(si); };
}

const std::map<std::string, PlannerFactory>& planners() {
  static const std::map<std::string, PlannerFactory> kPlanners{
      {"RRTConnect", factory<og::RRTConnect>()},
      {"RRT", factory<og::RRT>()},
      {"RRTstar", factory<og::RRTstar>()},
      {"BiTRRT", factory<og::BiTRRT>()},
      {"TRRT", factory<og::TRRT>()},
      {"LazyRRT", factory<og::LazyRRT>()},
      {"PRM", factory<og::PRM>()},
      {"LazyPRM", factory<og::LazyPRM>()},
      {"KPIECE1", factory<og::KPIECE1>()},
      {"BKPIECE1", factory<og::BKPIECE1>()},
      {"LBKPIECE1", factory<og::LBKPIECE1>()},
      {"EST", factory<og::EST>()},
      {"BiEST", factory<og::BiEST>()},
      {"SBL", factory<og::SBL>()},
  };
  return kPlanners;
}

Eigen::VectorXd to_vector(const ob::State* state, std::size_t dof) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const Eigen::VectorXd>(values, static_cast<Eigen::Index>(dof));
}

class ValidityChecker : public ob::StateValidityChecker {
 public:
  ValidityChecker(const ob::SpaceInformationPtr& si, StateValidity valid, std::size_t dof)
      : ob::StateValidityChecker(si), valid_(std::move(valid)), dof_(dof) {}
  bool isValid(const ob::State* state) const override { return valid_(to_vector(state, dof_)); }

 private:
  StateValidity valid_;
  std::size_t dof_;
};

// OMPL logs to stdout by default; a library's caller decides what is printed.
void quiet_ompl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

// The second pass checks at a quarter of the planner's step: the controller's 1 kHz samples of
// the timed path (at most 2.6 mrad apart on the Panda) then lie within about a millimetre of
// joint motion of a checked state.
constexpr double kSecondPassFraction = 0.25;
// Rounds of vertex reduction and shortcutting at most (each tries as many shortcuts as the path has states).
constexpr int kSimplificationRounds = 4;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A bounded effort: vertex reduction and shortcutting converge in a few rounds, and the rest of
// the time limit is for the next request. OMPL's simplify() would also B-spline smooth the path,
// which adds dozens of waypoints (corners the timing has to blend) for little length.
void simplify(const ob::SpaceInformationPtr& si, og::PathGeometric& path, double budget_s) {
  const auto started = std::chrono::steady_clock::now();
  og::PathSimplifier simplifier(si);
  for (int round = 0; round < kSimplificationRounds && seconds_since(started) < budget_s; ++round) {
    const bool reduced = simplifier.reduceVertices(path);
    const bool shortened = seconds_since(started) < budget_s && simplifier.shortcutPath(path);
    if (!reduced && !shortened) break;
  }
}

}  // namespace

const char* to_string(MotionPlanStatus status) {
  switch (status) {
    case MotionPlanStatus::kSolved:
      return "solved";
    case MotionPlanStatus::kStartInvalid:
      return "start in collision or outside the limits";
    case MotionPlanStatus::kGoalInvalid:
      return "goal in collision or outside the limits";
    case MotionPlanStatus::kTimeout:
      return "timeout";
    case MotionPlanStatus::kUnknownPlanner:
      return "unknown planner";
    case MotionPlanStatus::kInvalidInput:
      return "invalid input";
  }
  return "unknown";
}

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const auto& [name, make] : planners()) names.push_back(name);
  return names;
}

MotionPlan plan_joint_motion(const std::vector<JointLimits>& limits, const StateValidity& valid,
                             const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                             const MotionPlanningOptions& options, const PathValidity& certified) {
  const std::size_t dof = limits.size();
  if (static_cast<std::size_t>(start.size()) != dof || static_cast<std::size_t>(goal.size()) != dof) {
    throw InvalidInputError(
        fmt::format("start has {} and goal {} joint positions, the arm has {} joints", start.size(), goal.size(), dof));
  }
  MotionPlan plan;
  const auto refuse = [&plan](MotionPlanStatus status, std::string message) {
    plan.status = status;
    plan.message = std::move(message);
    return plan;
  };
  if (!start.allFinite() || !goal.allFinite())
    return refuse(MotionPlanStatus::kInvalidInput, "a joint position is not finite");
  if (!(options.time_limit_s > 0.0) || !(options.check_step_rad > 0.0) || !(options.certified_check_step_rad > 0.0) ||
      !(options.range_rad >= 0.0) || !(options.restart_after_s >= 0.0)) {
    return refuse(MotionPlanStatus::kInvalidInput,
                  "the time limit and the check steps must be positive, the range and the restart time not negative");
  }
  const auto found = planners().find(options.planner);
  if (found == planners().end()) {
    return refuse(MotionPlanStatus::kUnknownPlanner, fmt::format("no OMPL planner named '{}'", options.planner));
  }
  if (!valid(start))
    return refuse(MotionPlanStatus::kStartInvalid, "the start state is in collision or outside the joint limits");
  if (!valid(goal))
    return refuse(MotionPlanStatus::kGoalInvalid, "the goal state is in collision or outside the joint limits");

  quiet_ompl();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(dof));
  ob::RealVectorBounds bounds(static_cast<unsigned int>(dof));
  double widest = 0.0;
  for (std::size_t j = 0; j < dof; ++j) {
    bounds.setLow(static_cast<unsigned int>(j), limits[j].lower);
    bounds.setHigh(static_cast<unsigned int>(j), limits[j].upper);
    widest = std::max(widest, limits[j].upper - limits[j].lower);
  }
  space->setBounds(bounds);
  // OMPL's resolution is a fraction of the space's extent (the L2 diagonal). An L2 step of
  // check_step_rad bounds every joint's step by it as well.
  const double step = certified && options.second_check ? options.certified_check_step_rad : options.check_step_rad;
  space->setLongestValidSegmentFraction(step / space->getMaximumExtent());
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ValidityChecker>(si, valid, dof));
  si->setup();

  ob::ScopedState<> from(space);
  ob::ScopedState<> to(space);
  for (std::size_t j = 0; j < dof; ++j) {
    from[j] = start[static_cast<Eigen::Index>(j)];
    to[j] = goal[static_cast<Eigen::Index>(j)];
  }
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(from, to);
  ob::PlannerPtr planner = found->second(si);
  planner->setProblemDefinition(problem);
  if (options.range_rad > 0.0 && planner->params().hasParam("range")) {
    planner->params().setParam("range", fmt::format("{}", options.range_rad));
  }
  planner->setup();

  const auto started = std::chrono::steady_clock::now();
  const auto left = [&] { return options.time_limit_s - seconds_since(started); };
  const auto waypoints_of = [dof](const og::PathGeometric& path) {
    std::vector<Eigen::VectorXd> waypoints;
    for (std::size_t i = 0; i < path.getStateCount(); ++i) waypoints.push_back(to_vector(path.getState(i), dof));
    return waypoints;
  };
  // OMPL checks a motion at its resolution; a second, independent check of every segment refuses a
  // path on which a collision hid between two checked states, and planning starts over.
  const auto passes_second_check = [&](const og::PathGeometric& candidate) {
    const auto waypoints = waypoints_of(candidate);
    if (!options.second_check) return true;
    if (certified) return certified(waypoints);
    return !first_invalid_state(waypoints, valid, kSecondPassFraction * options.check_step_rad).has_value();
  };
  // A candidate is simplified first and the shorter path proven; only when that fails is the
  // candidate itself checked (shortcuts are sampled at the planner's step, so they may graze).
  std::optional<og::PathGeometric> path;
  double simplification_s = 0.0;
  const auto accept = [&](og::PathGeometric candidate) {
    if (options.simplify && candidate.getStateCount() > 2) {
      const auto simplifying = std::chrono::steady_clock::now();
      og::PathGeometric simplified(candidate);
      simplify(si, simplified, std::clamp(left(), 0.005, options.simplification_time_s));
      const bool passed = passes_second_check(simplified);
      simplification_s += seconds_since(simplifying);
      if (passed) {
        path.emplace(std::move(simplified));
        return;
      }
    }
    if (passes_second_check(candidate)) path.emplace(std::move(candidate));
  };
  if (si->checkMotion(from.get(), to.get())) accept(og::PathGeometric(si, from.get(), to.get()));
  // Restarts with doubling time slices: a tree that has grown into a dead end of a narrow passage
  // is slower to finish than a fresh one (the planners' times are heavy-tailed).
  double slice = options.restart_after_s;
  while (!path && left() > 0.0) {
    planner->clear();
    problem->clearSolutionPaths();
    const double budget = slice > 0.0 ? std::min(slice, left()) : left();
    slice *= 2.0;
    const ob::PlannerStatus solved = planner->solve(ob::timedPlannerTerminationCondition(budget));
    if (solved != ob::PlannerStatus::EXACT_SOLUTION) continue;
    accept(*problem->getSolutionPath()->as<og::PathGeometric>());
  }
  plan.simplification_time_s = simplification_s;
  plan.planning_time_s = seconds_since(started) - simplification_s;
  if (!path) {
    return refuse(MotionPlanStatus::kTimeout,
                  fmt::format("{} found no path within {} s", options.planner, options.time_limit_s));
  }
  for (std::size_t i = 0; i < path->getStateCount(); ++i) plan.path.push_back(to_vector(path->getState(i), dof));
  plan.status = MotionPlanStatus::kSolved;
  return plan;
}

std::optional<Eigen::VectorXd> first_invalid_state(const std::vector<Eigen::VectorXd>& path, const StateValidity& valid,
                                                   double max_step_rad) {
  if (path.empty()) return std::nullopt;
  if (!valid(path.front())) return path.front();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd step = path[i] - path[i - 1];
    const auto count = std::max<long>(1, static_cast<long>(std::ceil(step.cwiseAbs().maxCoeff() / max_step_rad)));
    // The interpolated states are kept inside the box the segment spans: rounding would otherwise
    // put a state a few ulp beyond a joint limit that both waypoints respect.
    const Eigen::VectorXd low = path[i - 1].cwiseMin(path[i]);
    const Eigen::VectorXd high = path[i - 1].cwiseMax(path[i]);
    for (long k = 1; k <= count; ++k) {
      const Eigen::VectorXd q =
          k == count ? path[i]
                     : Eigen::VectorXd((path[i - 1] + step * (static_cast<double>(k) / static_cast<double>(count)))
                                           .cwiseMax(low)
                                           .cwiseMin(high));
      if (!valid(q)) return q;
    }
  }
  return std::nullopt;
}

double path_length(const std::vector<Eigen::VectorXd>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace showme::planner
