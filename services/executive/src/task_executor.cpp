#include "showme/executive/task_executor.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <utility>

#include "showme/bt/behavior_tree_xml.hpp"
#include "showme/bt/node_registry.hpp"
#include "showme/core/error.hpp"
#include "showme/executive/execution_progress.hpp"
#include "showme/executive/grasp_choice.hpp"

namespace showme::executive {
namespace {

using Clock = std::chrono::steady_clock;

// The built-in control node the trees are made of (docs/algorithm.md, "Behavior Tree").
constexpr std::string_view kSequence = "Sequence";
// A finger width change smaller than this (m) is no motion worth commanding.
constexpr double kWidthTolerance = 1e-4;

std::chrono::milliseconds seconds(double value) {
  return std::chrono::milliseconds(static_cast<std::int64_t>(std::ceil(value * 1000.0)));
}

// One node of the tree in pre-order (its index is its node_id), with its primitive if it acts.
struct FlatNode {
  const bt::TreeNode* node{nullptr};
  std::vector<std::uint32_t> children;
  std::optional<Primitive> primitive;
};

void flatten(const bt::TreeNode& node, std::vector<FlatNode>& nodes) {
  const auto id = static_cast<std::uint32_t>(nodes.size());
  nodes.push_back({&node, {}, std::nullopt});
  if (node.kind == kSequence) {
    for (const auto& child : node.children) {
      nodes[id].children.push_back(static_cast<std::uint32_t>(nodes.size()));
      flatten(child, nodes);
    }
    return;
  }
  const bt::NodeModel* model = bt::default_node_registry().find(node.kind);
  if (model == nullptr) {
    throw InvalidInputError(fmt::format("node '{}' ({}): the executive runs Sequences and showme's action nodes only",
                                        node.name, node.kind));
  }
  nodes[id].primitive = model->read(node);
}

// The primitives after node `id` (in pre-order) while the object it names stays held: up to its
// release, or the approach to another grasp.
std::vector<Primitive> held_after(const std::vector<FlatNode>& nodes, std::uint32_t id) {
  std::vector<Primitive> later;
  const Primitive& first = *nodes[id].primitive;
  const std::string& name = first.object.empty() ? first.target : first.object;
  for (std::size_t next = id + 1; next < nodes.size(); ++next) {
    if (!nodes[next].primitive) continue;
    const Primitive& primitive = *nodes[next].primitive;
    if (primitive.type == PrimitiveType::kMoveTo && primitive.object.empty()) break;
    if (primitive.type == PrimitiveType::kRelease && primitive.object == name) break;
    later.push_back(primitive);
  }
  return later;
}

std::string display_name(const bt::TreeNode& node) { return node.name.empty() ? node.kind : node.name; }

// The services an action needs that may be lost and come back.
enum class Peer { kPlanner, kController };

std::string_view peer_name(Peer peer) { return peer == Peer::kPlanner ? "planner" : "controller"; }

// The planner or the controller did not answer: the action may be run again once it is back.
class PeerUnavailable : public Error {
 public:
  PeerUnavailable(Peer peer, const std::string& why)
      : Error(fmt::format("{} not available: {}", peer_name(peer), why)), peer_(peer) {}
  [[nodiscard]] Peer peer() const noexcept { return peer_; }

 private:
  Peer peer_;
};

struct ActionOutcome {
  std::string failure;              // empty on success
  std::optional<Peer> unavailable;  // the failure is that this peer did not answer
};

// Runs the action nodes against the clients; keeps what is held between them.
class ActionRunner {
 public:
  ActionRunner(const planner::RobotModel& model, const Workcell& cell, PlannerClient& planner, RobotClient& robot,
               WorldObserver& world, const ExecutiveOptions& options)
      : model_(model), cell_(cell), planner_(planner), robot_(robot), world_(world), options_(options) {}

  // Runs action node `node_id`; on failure why, and whether a peer was lost. `later` are the
  // primitives that follow it while its object is held (for a grasp's approach).
  ActionOutcome run(const Primitive& primitive, std::uint32_t node_id, const std::vector<Primitive>& later) {
    try {
      return {run_or_throw(primitive, node_id, later), std::nullopt};
    } catch (const PeerUnavailable& lost) {
      return {lost.what(), lost.peer()};
    } catch (const Error& error) {
      return {error.what(), std::nullopt};
    }
  }

  // True once `peer` answers again within `timeout` (the controller: a joint state arrives).
  bool wait_for(Peer peer, std::chrono::milliseconds timeout) {
    if (peer == Peer::kPlanner) return planner_.wait_until_available(timeout);
    return robot_.joint_state(timeout).has_value();
  }

  // What a restarted executive carries on from.
  void restore(const ExecutionProgress& progress) {
    if (!progress.initial_object_poses.empty()) first_observation_ = progress.initial_object_poses;
    fingers_done_ = progress.fingers_done;
    if (progress.held) {
      const SceneObject* geometry = cell_.find_object(*progress.held);
      if (geometry == nullptr)
        throw InvalidInputError(
            fmt::format("the saved progress holds '{}', which the workcell does not describe", *progress.held));
      SceneObject held = *geometry;
      held.pose = progress.held_in_tip;
      held_ = std::move(held);
    }
  }
  void save_to(ExecutionProgress& progress) const {
    progress.fingers_done = fingers_done_;
    progress.held.reset();
    if (held_) {
      progress.held = held_->name;
      progress.held_in_tip = held_->pose;
    }
    if (first_observation_) progress.initial_object_poses = *first_observation_;
  }
  // Called whenever what save_to() writes changes.
  void on_change(std::function<void()> callback) { on_change_ = std::move(callback); }

  std::optional<std::vector<ElementPose>> observe() {
    auto poses = world_.fresh_object_poses(options_.observation_timeout);
    if (poses && !first_observation_) {
      first_observation_ = *poses;
      changed();
    }
    return poses;
  }
  // What the objects were seen at before anything moved (the replica's initial arrangement).
  [[nodiscard]] const std::optional<std::vector<ElementPose>>& first_observation() const { return first_observation_; }

 private:
  std::string run_or_throw(const Primitive& primitive, std::uint32_t node_id, const std::vector<Primitive>& later) {
    if (primitive.type == PrimitiveType::kGrasp && fingers_done_ == node_id) {
      // Run again after its fingers closed: a grasp's trajectory is its start alone, nothing is left.
      fingers_done_.reset();
      changed();
      return "";
    }
    const JointState state = current_state();
    const std::vector<ElementPose> poses = observed_poses();
    const Pose base_from_table = cell_.robot_base.inverse();

    PlanRequest request;
    request.goal_kind = GoalKind::kPrimitive;
    request.goal_primitive = primitive;
    if (primitive.type == PrimitiveType::kMoveAway && primitive.relative_pose) {
      // The demonstrated release pose is where the object was put down on the table.
      request.goal_primitive.relative_pose = base_from_table * *primitive.relative_pose;
    }
    request.start_positions = state.positions;
    request.start_gripper_width = state.gripper_width;
    if (const auto table = cell_.table_in_base()) request.scene.push_back(*table);
    std::set<std::string> seen;
    for (const ElementPose& element : poses) {
      const SceneObject* geometry = cell_.find_object(element.name);
      if (geometry == nullptr || (held_ && held_->name == element.name)) continue;
      if (!element.pose.is_finite())
        throw InvalidInputError(fmt::format("the observed pose of '{}' is not finite", element.name));
      SceneObject object = *geometry;
      object.pose = base_from_table * element.pose;
      for (SceneObject& shape : cell_.collision_shapes(object)) request.scene.push_back(std::move(shape));
      seen.insert(element.name);
    }
    relative_to_shapes(request.goal_primitive);
    for (const std::string* name : {&primitive.object, &primitive.target}) {
      if (name->empty() || seen.count(*name) > 0 || (held_ && held_->name == *name)) continue;
      throw InvalidInputError(fmt::format("'{}' is not seen", *name));
    }
    if (primitive.type == PrimitiveType::kMoveTo && primitive.object.empty()) {
      // The demonstrated hand is a human's, whose yaw says nothing of the object's faces: ask for
      // the fingers off the faces a later primitive brings against its target, or for any grasp.
      request.goal_primitive.relative_pose = grasp_for(primitive.target, request.scene, later);
    }
    request.attached_object = held_;
    request.planner = options_.planner;
    request.time_limit_s = options_.planning_time_limit_s;

    PlanReply reply;
    try {
      reply = planner_.plan(request, seconds(options_.planning_time_limit_s) + options_.planner_margin);
    } catch (const Error& error) {
      throw PeerUnavailable(Peer::kPlanner, error.what());
    }
    if (reply.status != PlanStatus::kSuccess) {
      return fmt::format("planning failed ({}): {}", to_string(reply.status), reply.message);
    }
    spdlog::debug("{} (planned in {:.3f} s)", reply.message, reply.planning_time_s);

    const bool grasp = primitive.type == PrimitiveType::kGrasp;
    // A run again (after a lost peer or a restart) does not repeat a finger motion that ended.
    const bool fingers_done = fingers_done_ == node_id;
    if (!fingers_done && (grasp || std::abs(reply.gripper_width - state.gripper_width) > kWidthTolerance)) {
      const double travel_s = std::abs(reply.gripper_width - state.gripper_width) / options_.gripper_speed;
      const CommandOutcome fingers = call_robot([&] {
        return robot_.move_gripper(grasp ? GripperAction::kGrasp : GripperAction::kMove, reply.gripper_width,
                                   options_.gripper_speed, options_.grasp_force,
                                   seconds(travel_s) + options_.robot_margin);
      });
      if (fingers.outcome != TrajectoryOutcome::kSucceeded) {
        return fmt::format("gripper {}: {}", fingers.outcome == TrajectoryOutcome::kRejected ? "refused" : "failed",
                           fingers.message);
      }
      if (grasp) {
        if (fingers.hand && fingers.hand->held != primitive.object) {
          return fmt::format("the fingers closed without holding '{}' ({})", primitive.object,
                             fingers.hand->held ? fmt::format("'{}' is between them", *fingers.hand->held)
                                                : std::string("nothing is between them"));
        }
        hold(primitive.object);
        if (auto lost = lost_in_hand(fingers)) return *lost;
      }
      if (primitive.type == PrimitiveType::kRelease) held_.reset();
      fingers_done_ = node_id;
      changed();
    }

    const double duration_s = reply.trajectory.points.empty() ? 0.0 : reply.trajectory.points.back().time_from_start;
    const CommandOutcome motion =
        call_robot([&] { return robot_.execute(reply.trajectory, seconds(duration_s) + options_.robot_margin); });
    if (motion.outcome == TrajectoryOutcome::kRejected)
      return fmt::format("controller refused the trajectory: {}", motion.message);
    if (motion.outcome != TrajectoryOutcome::kSucceeded) return fmt::format("trajectory aborted: {}", motion.message);
    if (auto lost = lost_in_hand(motion)) return *lost;
    fingers_done_.reset();
    return "";
  }

  // The primitive's poses relative to its target made relative to the shape that carries the
  // target's name, as the planner's scene has it (a move_away's release pose is absolute).
  void relative_to_shapes(Primitive& primitive) const {
    if (primitive.target.empty() || primitive.object.empty()) return;
    const Pose shape_from_target = cell_.named_shape_offset(primitive.target).inverse();
    if (primitive.relative_pose && primitive.type != PrimitiveType::kMoveAway) {
      primitive.relative_pose = shape_from_target * *primitive.relative_pose;
    }
    for (Pose& pose : primitive.pattern) pose = shape_from_target * pose;
  }

  // The hand pose w.r.t. `name` to ask its grasp for (grasp_choice.hpp), from the placements and
  // patterns among `later` that bring it to a target in `scene`.
  [[nodiscard]] std::optional<Pose> grasp_for(const std::string& name, const std::vector<SceneObject>& scene,
                                              const std::vector<Primitive>& later) const {
    const auto find = [&](const std::string& wanted) -> const SceneObject* {
      const auto found =
          std::find_if(scene.begin(), scene.end(), [&](const SceneObject& object) { return object.name == wanted; });
      return found == scene.end() ? nullptr : &*found;
    };
    const SceneObject* object = find(name);
    if (object == nullptr) return std::nullopt;
    std::vector<LaterContact> contacts;
    for (Primitive next : later) {
      const bool placement = next.type == PrimitiveType::kMoveTo && next.relative_pose;
      if (next.object != name || next.target.empty() || (!placement && next.type != PrimitiveType::kMovePattern))
        continue;
      const SceneObject* target = find(next.target);
      if (target == nullptr) continue;
      relative_to_shapes(next);
      LaterContact contact{*target, next.pattern};
      if (placement) contact.object_in_target.push_back(*next.relative_pose);
      contacts.push_back(std::move(contact));
    }
    return grasp_clear_of(*object, contacts);
  }

  // Physical success: what the executive holds must still be in the hand, where it was put.
  [[nodiscard]] std::optional<std::string> lost_in_hand(const CommandOutcome& outcome) const {
    if (!held_ || !outcome.hand) return std::nullopt;
    for (const HandSlip& slip : outcome.hand->slips) {
      if (slip.object == held_->name) {
        return fmt::format("'{}' slipped {:.1f} mm in the hand at {:.3f} s", slip.object, slip.distance_m * 1000.0,
                           slip.time_s);
      }
    }
    if (outcome.hand->held != held_->name) {
      return fmt::format("'{}' was dropped: it is no longer between the fingers{}", held_->name,
                         outcome.hand->held ? fmt::format(" ('{}' is)", *outcome.hand->held) : std::string());
    }
    return std::nullopt;
  }

  void changed() const {
    if (on_change_) on_change_();
  }

  template <class Call>
  CommandOutcome call_robot(Call call) {
    try {
      return call();
    } catch (const TimeoutError& error) {
      throw PeerUnavailable(Peer::kController, error.what());
    }
  }

  // The arm's state once it is at rest.
  JointState current_state() {
    const auto deadline = Clock::now() + options_.rest_timeout;
    while (true) {
      auto state = robot_.joint_state(options_.observation_timeout);
      if (!state) {
        throw PeerUnavailable(Peer::kController, fmt::format("no joint state of '{}' within {} ms", options_.robot,
                                                             options_.observation_timeout.count()));
      }
      if (state->positions.size() != model_.dof()) {
        throw InvalidInputError(fmt::format("the joint state of '{}' has {} positions, the arm {} joints",
                                            options_.robot, state->positions.size(), model_.dof()));
      }
      const bool at_rest = std::all_of(state->velocities.begin(), state->velocities.end(),
                                       [&](double velocity) { return std::abs(velocity) < options_.rest_velocity; });
      if (at_rest) return *state;
      if (Clock::now() >= deadline) {
        throw Error(fmt::format("the arm of '{}' is still moving after {} ms: an action starts from rest",
                                options_.robot, options_.rest_timeout.count()));
      }
    }
  }

  std::vector<ElementPose> observed_poses() {
    auto poses = observe();
    if (!poses) {
      throw Error(fmt::format("no object poses observed within {} ms", options_.observation_timeout.count()));
    }
    return *poses;
  }

  // The fingers closed on `name`: it is held where the hand now has it.
  void hold(const std::string& name) {
    const SceneObject* geometry = cell_.find_object(name);
    const JointState state = current_state();
    for (const ElementPose& element : observed_poses()) {
      if (element.name != name) continue;
      const Eigen::VectorXd q =
          Eigen::Map<const Eigen::VectorXd>(state.positions.data(), static_cast<Eigen::Index>(state.positions.size()));
      SceneObject held = *geometry;
      held.pose =
          Pose::from_isometry(model_.tip_pose(q).inverse() * (cell_.robot_base.inverse() * element.pose).to_isometry());
      held_ = std::move(held);
      return;
    }
    throw Error(fmt::format("'{}' is no longer seen after the grasp", name));
  }

  const planner::RobotModel& model_;
  const Workcell& cell_;
  PlannerClient& planner_;
  RobotClient& robot_;
  WorldObserver& world_;
  const ExecutiveOptions& options_;
  std::optional<std::vector<ElementPose>> first_observation_;
  std::optional<SceneObject> held_;            // in the tip frame
  std::optional<std::uint32_t> fingers_done_;  // the action whose finger motion ended
  std::function<void()> on_change_;
};

}  // namespace

std::vector<std::optional<Primitive>> node_primitives(const TaskPlan& plan) {
  const bt::BehaviorTree tree =
      bt::load_behavior_tree(plan.behavior_tree_xml, fmt::format("task plan '{}'", plan.demonstration));
  std::vector<FlatNode> nodes;
  flatten(tree.root, nodes);
  std::vector<std::optional<Primitive>> primitives;
  primitives.reserve(nodes.size());
  for (FlatNode& node : nodes) primitives.push_back(std::move(node.primitive));
  return primitives;
}

std::string_view to_string(NodeState state) {
  switch (state) {
    case NodeState::kIdle:
      return "idle";
    case NodeState::kRunning:
      return "running";
    case NodeState::kSuccess:
      return "success";
    case NodeState::kFailure:
      return "failure";
  }
  return "unknown";
}

TaskExecutor::TaskExecutor(planner::RobotModel model, Workcell cell, PlannerClient& planner, RobotClient& robot,
                           WorldObserver& world, ExecutiveOptions options)
    : model_(std::move(model)),
      cell_(std::move(cell)),
      planner_(planner),
      robot_(robot),
      world_(world),
      options_(std::move(options)) {}

ExecutionReport TaskExecutor::run(const TaskPlan& plan, const StatusCallback& on_status) {
  const bt::BehaviorTree tree =
      bt::load_behavior_tree(plan.behavior_tree_xml, fmt::format("task plan '{}'", plan.demonstration));
  std::vector<FlatNode> nodes;
  flatten(tree.root, nodes);
  for (const FlatNode& flat : nodes) {
    if (!flat.primitive) continue;
    for (const std::string* name : {&flat.primitive->object, &flat.primitive->target}) {
      if (!name->empty() && cell_.find_object(*name) == nullptr) {
        throw InvalidInputError(
            fmt::format("node '{}': the workcell does not describe object '{}'", display_name(*flat.node), *name));
      }
    }
  }

  const auto start = Clock::now();
  ExecutionReport report;
  for (std::uint32_t id = 0; id < nodes.size(); ++id) {
    report.nodes.push_back(
        {plan.demonstration, id, display_name(*nodes[id].node), nodes[id].node->kind, NodeState::kIdle, "", 0.0});
  }
  const auto set_state = [&](std::uint32_t id, NodeState state, std::string reason) {
    NodeStatus& status = report.nodes[id];
    status.state = state;
    status.reason = std::move(reason);
    status.time_s = std::chrono::duration<double>(Clock::now() - start).count();
    spdlog::info("{} {}{}{}", status.node_name, to_string(state), status.reason.empty() ? "" : ": ", status.reason);
    if (on_status) on_status(status);
  };

  ActionRunner actions(model_, cell_, planner_, robot_, world_, options_);
  ExecutionProgress progress{plan.demonstration, plan_digest(plan), {}, std::nullopt, std::nullopt, {}, {}};
  if (!options_.progress_file.empty()) {
    if (auto saved = read_execution_progress(options_.progress_file)) {
      if (saved->demonstration == progress.demonstration && saved->plan_digest == progress.plan_digest) {
        spdlog::info("{}: carrying on after {} finished actions{}", options_.progress_file.string(), saved->done.size(),
                     saved->held ? fmt::format(", holding '{}'", *saved->held) : std::string());
        progress = std::move(*saved);
        actions.restore(progress);
      } else {
        spdlog::warn("{}: the progress of another plan ('{}'), not carried on", options_.progress_file.string(),
                     saved->demonstration);
      }
    }
  }
  const auto save_progress = [&] {
    if (options_.progress_file.empty()) return;
    actions.save_to(progress);
    try {
      write_execution_progress(options_.progress_file, progress);
    } catch (const Error& error) {
      spdlog::error("{} (a restart will start the plan over)", error.what());
    }
  };
  actions.on_change(save_progress);

  // An action whose planner or controller was lost waits for it and runs again, a few times.
  const auto run_action = [&](std::uint32_t id, const Primitive& primitive) -> std::string {
    const std::vector<Primitive> later = held_after(nodes, id);
    for (int recoveries = 0;; ++recoveries) {
      const ActionOutcome outcome = actions.run(primitive, id, later);
      if (outcome.failure.empty() || !outcome.unavailable || recoveries >= options_.max_recoveries)
        return outcome.failure;
      const auto peer = peer_name(*outcome.unavailable);
      set_state(id, NodeState::kRunning,
                fmt::format("{} lost: {}; waiting up to {} s for it to come back", peer, outcome.failure,
                            std::chrono::duration<double>(options_.recovery_timeout).count()));
      if (!actions.wait_for(*outcome.unavailable, options_.recovery_timeout)) {
        return fmt::format("{} (not back within {} s)", outcome.failure,
                           std::chrono::duration<double>(options_.recovery_timeout).count());
      }
      set_state(id, NodeState::kRunning, fmt::format("the {} is back: running the action again", peer));
    }
  };
  // A Sequence ticks its children in order and fails with the first that fails.
  const std::function<bool(std::uint32_t)> tick = [&](std::uint32_t id) -> bool {
    const FlatNode& flat = nodes[id];
    if (flat.primitive && std::find(progress.done.begin(), progress.done.end(), id) != progress.done.end()) {
      set_state(id, NodeState::kSuccess, "done before the executive restarted");
      return true;
    }
    set_state(id, NodeState::kRunning, "");
    if (flat.primitive) {
      const std::string failure = run_action(id, *flat.primitive);
      if (!failure.empty()) {
        report.failure = fmt::format("{}: {}", display_name(*flat.node), failure);
        set_state(id, NodeState::kFailure, failure);
        return false;
      }
      progress.done.push_back(id);
      save_progress();
      set_state(id, NodeState::kSuccess, "");
      return true;
    }
    for (std::uint32_t child : flat.children) {
      if (!tick(child)) {
        set_state(id, NodeState::kFailure, fmt::format("child '{}' failed", display_name(*nodes[child].node)));
        return false;
      }
    }
    set_state(id, NodeState::kSuccess, "");
    return true;
  };
  report.succeeded = tick(0);
  if (report.succeeded && !options_.progress_file.empty()) {
    std::error_code error;
    std::filesystem::remove(options_.progress_file, error);  // the next run of the plan starts it over
  }
  if (auto poses = actions.observe()) report.final_object_poses = std::move(*poses);
  if (actions.first_observation()) report.initial_object_poses = *actions.first_observation();
  report.duration_s = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace showme::executive
