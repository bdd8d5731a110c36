#include "task_scripts.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>

#include "random_stream.hpp"
#include "showme/core/error.hpp"
#include "showme/dataset/motion_script.hpp"
#include "subject_habits.hpp"

namespace showme::dataset {
namespace {

constexpr double kPi = std::numbers::pi;
// Table frame: x to the subject's right, y away from the subject, z up, the table top at z = 0.
// An object's position is its box centre, so an object resting on the table has z = dz / 2.
constexpr double kTableWidth = 1.2;
constexpr double kHandRestHeight = 0.15;
// Farther than d_oo = 0.2 m from every place an object rests: a distractor never forms an OO
// there, and a free placement is away from every other object.
constexpr double kClearOfRestingPlaces = 0.28;
// The carried object's centre stays this far from a passed object's centre (markers apart).
constexpr double kMinimumPassClearance = 0.13;
constexpr double kMinimumDwellBeforeGrasp = 0.5;
constexpr double kMinimumRetreat = 0.25;
constexpr double kPassByProbability = 0.5;

Eigen::Quaterniond yaw_rotation(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

double yaw_of(const Pose& pose) {
  const Eigen::Vector3d x = pose.orientation * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

Eigen::Vector2d rotated(const Eigen::Vector2d& v, double yaw) {
  return {std::cos(yaw) * v.x() - std::sin(yaw) * v.y(), std::sin(yaw) * v.x() + std::cos(yaw) * v.y()};
}

struct TableObject {
  std::string name;
  Eigen::Vector3d size;
  Pose pose;
  [[nodiscard]] Eigen::Vector2d xy() const { return pose.position.head<2>(); }
  [[nodiscard]] double footprint_radius() const { return 0.5 * std::hypot(size.x(), size.y()); }
  [[nodiscard]] double top() const { return pose.position.z() + 0.5 * size.z(); }
  // A point given in this object's frame (x, y) at height z above the table.
  [[nodiscard]] Eigen::Vector3d point(const Eigen::Vector2d& local, double z) const {
    const Eigen::Vector2d world = xy() + rotated(local, yaw_of(pose));
    return {world.x(), world.y(), z};
  }
};

// A carry planned before the table is set, so that distractors are kept off its way or, for a
// pass-by, put beside it on purpose.
struct CarryPlan {
  std::string object;
  HandPath path;  // of the object's centre
  bool may_pass_by{false};
  std::optional<ViaPoint> pass;
  double reach_m{0.0};  // how far what rides along extends from the planned centre (a tray's cups)
};

double min_distance_to_path(const HandPath& path, const Eigen::Vector2d& point) {
  constexpr int kSamples = 200;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kSamples; ++i)
    best = std::min(best, (path.at(static_cast<double>(i) / kSamples).head<2>() - point).norm());
  return best;
}

// The table as the experimenter sets it, then the subject at work on it.
class TaskRun {
 public:
  TaskRun(Task task, int subject, int repetition, std::uint64_t seed)
      : info_(task_info(task)),
        habits_(habits_of_subject(subject)),
        random_(mix_seed({seed, static_cast<std::uint64_t>(task), static_cast<std::uint64_t>(subject),
                          static_cast<std::uint64_t>(repetition)})) {
    const double home_x = habits_.left_handed ? 0.25 : 0.95;
    home_ = Eigen::Vector3d(home_x + jitter(0.02), jitter(0.02), kHandRestHeight);
    hand_name_ = habits_.left_handed ? "left_hand" : "right_hand";
    // The experimenter sets a subject's table the same way for every repetition of a task; the
    // repetitions differ by a few centimetres only.
    setting_ = mix_seed({0x5E77ULL, static_cast<std::uint64_t>(task), static_cast<std::uint64_t>(subject)});
  }

  // Whether this subject's setting of the task is mirrored, drawn once per subject and task.
  [[nodiscard]] bool mirrored_setting(double probability) const { return RandomStream(setting_).chance(probability); }

  [[nodiscard]] bool left_handed() const { return habits_.left_handed; }
  [[nodiscard]] const SubjectHabits& habits() const { return habits_; }
  [[nodiscard]] RandomStream& random() { return random_; }
  [[nodiscard]] double jitter(double half_range) { return random_.uniform(-half_range, half_range); }
  [[nodiscard]] double vary(double seconds) { return seconds * random_.uniform(0.85, 1.15); }
  [[nodiscard]] Eigen::Vector2d jittered(double x, double y, double half_range = 0.03) {
    return {x + jitter(half_range), y + jitter(half_range)};
  }

  // --- setting the table ---------------------------------------------------------------------
  const TableObject& place(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector2d& xy, double yaw,
                           double support_top = 0.0) {
    TableObject object{name, size, {}};
    object.pose.position = Eigen::Vector3d(xy.x(), xy.y(), support_top + 0.5 * size.z());
    object.pose.orientation = yaw_rotation(yaw);
    objects_.push_back(object);
    return objects_.back();
  }

  [[nodiscard]] const TableObject& object(const std::string& name) const {
    const auto found =
        std::find_if(objects_.begin(), objects_.end(), [&](const TableObject& o) { return o.name == name; });
    if (found == objects_.end()) throw Error(fmt::format("task script: no object '{}'", name));
    return *found;
  }

  // The object's centre from where it rests to `target`, bowed by the subject's habit and lifted.
  std::size_t plan_carry(const std::string& name, const Eigen::Vector3d& from, const Eigen::Vector3d& target,
                         double minimum_lift = 0.0, bool may_pass_by = false, double reach = 0.0) {
    HandPath path;
    path.start = from;
    path.end = target;
    path.bow_m = habits_.bow_fraction * random_.uniform(0.7, 1.3) * (target - from).head<2>().norm();
    path.lift_m = std::max(minimum_lift, habits_.lift_height_m * random_.uniform(0.8, 1.2));
    plans_.push_back({name, path, may_pass_by, std::nullopt, reach});
    return plans_.size() - 1;
  }

  // Distractors never touched; in some repetitions one stands beside a carry, passed within d_oo.
  void place_distractors() {
    struct Candidate {
      std::string name;
      Eigen::Vector3d size;
      bool can_be_passed;
    };
    const std::vector<Candidate> candidates =
        info_.context == Context::kKitchen
            ? std::vector<Candidate>{{"bottle", {0.07, 0.07, 0.25}, true}, {"plate", {0.22, 0.22, 0.02}, false}}
            : std::vector<Candidate>{{"tape_measure", {0.07, 0.07, 0.04}, true},
                                     {"screwdriver", {0.20, 0.03, 0.03}, false}};
    const std::size_t task_objects = objects_.size();
    std::vector<std::size_t> eligible;
    for (std::size_t i = 0; i < plans_.size(); ++i) {
      if (plans_[i].may_pass_by) eligible.push_back(i);
    }
    const bool pass_by = !eligible.empty() && random_.chance(kPassByProbability);
    for (const auto& candidate : candidates) {
      const double yaw = random_.uniform(-kPi, kPi);
      if (pass_by && candidate.can_be_passed) {
        auto& plan =
            plans_[eligible[static_cast<std::size_t>(random_.integer(0, static_cast<int>(eligible.size()) - 1))]];
        if (const auto xy = pass_position(plan, candidate.size, task_objects)) {
          place(candidate.name, candidate.size, *xy, yaw);
          distractors_.push_back(candidate.name);
          continue;
        }
      }
      place(candidate.name, candidate.size, free_position(candidate.size), yaw);
      distractors_.push_back(candidate.name);
    }
  }

  // --- performing ----------------------------------------------------------------------------
  void begin() {
    Tremor tremor;
    tremor.amplitude_m = habits_.tremor_amplitude_m;
    tremor.frequency_hz = habits_.tremor_frequency_hz;
    tremor.phases =
        Eigen::Vector3d(random_.uniform(0, 2 * kPi), random_.uniform(0, 2 * kPi), random_.uniform(0, 2 * kPi));
    const double hand_yaw = kPi / 2 + (habits_.left_handed ? -0.35 : 0.35);
    script_.emplace(kFramesPerSecond, hand_name_, home_, hand_yaw, tremor);
    for (const auto& object : objects_) script_->add_object(object.name, object.pose);
    rest(random_.uniform(1.5, 2.5));
  }

  void rest(double seconds) { script_->hold(seconds); }
  void pause(double seconds) { script_->hold(vary(seconds)); }

  // Reach, dwell, grip: the activity (and its move_to, grasp) starts with the grip. `along` are
  // objects carried with the held one as a moving unity; `extra_offset` moves the grasp point
  // in the object's frame (a tray is held by its rim).
  void reach_and_grasp(const std::string& name, const std::vector<std::string>& along = {},
                       const Eigen::Vector2d& extra_offset = Eigen::Vector2d::Zero()) {
    const Pose& pose = script_->pose_of(name);
    const Eigen::Vector2d local = habits_.grasp_offset_m + extra_offset;
    const Eigen::Vector2d xy = pose.position.head<2>() + rotated(local, yaw_of(pose));
    const Eigen::Vector3d grasp(xy.x(), xy.y(), pose.position.z() + habits_.grasp_height_m);
    free_move(grasp, 0.03, true);
    rest(std::max(kMinimumDwellBeforeGrasp, vary(habits_.dwell_before_grasp_s)));
    script_->grip(name);
    for (const auto& member : along) script_->grip(member);
    held_ = name;
    along_ = along;
    activity_ = Activity{};
    activity_.start_frame = script_->frame();
    activity_.hand = hand_name_;
    activity_.object = name;
    activity_.primitives.push_back({PrimitiveType::kMoveTo, "", name, relative(hand_name_, name), {}});
    activity_.primitives.push_back({PrimitiveType::kGrasp, name, "", std::nullopt, {}});
  }

  void carry(std::size_t index) {
    const CarryPlan& plan = plans_.at(index);
    const Eigen::Vector3d offset = script_->hand_position() - script_->pose_of(plan.object).position;
    const double peak = habits_.peak_speed_mps * habits_.carry_speed_factor * random_.uniform(0.9, 1.1);
    std::vector<ViaPoint> via;
    if (plan.pass) via.push_back(*plan.pass);
    script_->travel(plan.path.shifted(offset), peak, via);
  }

  // A short straight motion of the held object to `target` (a stroke, a dab, a clink).
  void nudge(const Eigen::Vector3d& target, double seconds) {
    const Eigen::Vector3d offset = script_->hand_position() - script_->pose_of(held_).position;
    HandPath path{script_->hand_position(), target + offset, jitter(0.004), 0.0};
    script_->travel_timed(path, seconds);
  }

  void arrived_at(const std::string& background) {
    activity_.primitives.push_back({PrimitiveType::kMoveTo, held_, background, relative(held_, background), {}});
  }

  void patterned(const std::string& background) {
    activity_.primitives.push_back({PrimitiveType::kMovePattern, held_, background, std::nullopt, {}});
  }

  // The hand keeps the object a moment where it was put, lets go and withdraws from it toward
  // `toward` (at least kMinimumRetreat away), so the HO ends. `free`: put down away from
  // every other object (move_away).
  void release(bool free, const Eigen::Vector2d& toward, double distance) {
    rest(vary(habits_.dwell_after_release_s));
    if (free) activity_.primitives.push_back({PrimitiveType::kMoveAway, held_, "", script_->pose_of(held_), {}});
    activity_.primitives.push_back({PrimitiveType::kRelease, held_, "", std::nullopt, {}});
    activity_.end_frame = script_->frame();
    script_->let_go(held_);
    for (const auto& member : along_) script_->let_go(member);
    truth_.activities.push_back(activity_);
    const Eigen::Vector2d from = script_->pose_of(held_).position.head<2>();
    Eigen::Vector2d direction = toward - from;
    direction = direction.norm() < 1e-6 ? Eigen::Vector2d(0.0, -1.0) : direction.normalized();
    const Eigen::Vector2d xy = from + direction * std::max(kMinimumRetreat, distance);
    free_move(Eigen::Vector3d(xy.x(), xy.y(), kHandRestHeight), 0.02, false);
    held_.clear();
    along_.clear();
  }

  void release_and_go_home(bool free) {
    const Eigen::Vector2d from = script_->pose_of(held_).position.head<2>();
    release(free, home_.head<2>(), std::max(kMinimumRetreat, (home_.head<2>() - from).norm()));
  }

  [[nodiscard]] const MotionScript& script() const { return *script_; }
  [[nodiscard]] double retreat_distance() { return habits_.retreat_distance_m * random_.uniform(0.9, 1.1); }
  [[nodiscard]] Eigen::Vector3d held_position() const { return script_->pose_of(held_).position; }

  [[nodiscard]] PerformedTask finish() {
    rest(random_.uniform(1.5, 2.5));
    PerformedTask result;
    result.poses = script_->pose_stream();
    result.scene.hands = {hand_name_};
    for (const auto& object : objects_) {
      result.scene.objects.push_back(
          {object.name, std::array<double, 3>{object.size.x(), object.size.y(), object.size.z()}});
    }
    truth_.fps = kFramesPerSecond;
    truth_.frames = script_->frame() + 1;
    result.ground_truth = truth_;
    result.distractors = distractors_;
    result.pass_bys = pass_bys();
    return result;
  }

 private:
  // A reach or a withdrawal of the empty hand, with the subject's bow and maybe a hesitation.
  void free_move(const Eigen::Vector3d& target, double lift, bool may_hesitate) {
    HandPath path;
    path.start = script_->hand_position();
    path.end = target;
    path.bow_m = habits_.bow_fraction * random_.uniform(0.7, 1.3) * (target - path.start).head<2>().norm();
    path.lift_m = lift;
    std::vector<ViaPoint> via;
    if (may_hesitate && random_.chance(habits_.hesitation_probability)) {
      via.push_back({random_.uniform(0.35, 0.65), 0.0, vary(habits_.hesitation_s)});
    }
    script_->travel(path, habits_.peak_speed_mps * random_.uniform(0.9, 1.1), via);
  }

  [[nodiscard]] Pose relative(const std::string& element, const std::string& reference) const {
    return script_->pose_of(reference).inverse() * script_->pose_of(element);
  }

  // Places an object may rest: where objects stand at the start and where carries end.
  // Each with the reach of what rests there with the object.
  [[nodiscard]] std::vector<std::pair<Eigen::Vector2d, double>> resting_places() const {
    std::vector<std::pair<Eigen::Vector2d, double>> places;
    for (const auto& plan : plans_) {
      places.emplace_back(plan.path.start.head<2>(), plan.reach_m);
      places.emplace_back(plan.path.end.head<2>(), plan.reach_m);
    }
    return places;
  }

  [[nodiscard]] double clearance_score(const Eigen::Vector2d& xy, double radius, std::size_t objects_to_check,
                                       double path_clearance) const {
    double score = std::min(
        {xy.x() - radius - 0.02, kTableWidth - radius - 0.02 - xy.x(), xy.y() - 0.05 - radius, 0.9 - radius - xy.y()});
    for (std::size_t i = 0; i < objects_to_check && i < objects_.size(); ++i) {
      score = std::min(score, (xy - objects_[i].xy()).norm() -
                                  std::max(kClearOfRestingPlaces, objects_[i].footprint_radius() + radius + 0.03));
    }
    for (std::size_t i = objects_to_check; i < objects_.size(); ++i) {
      score = std::min(score, (xy - objects_[i].xy()).norm() - (objects_[i].footprint_radius() + radius + 0.05));
    }
    for (const auto& [place, reach] : resting_places())
      score = std::min(score, (xy - place).norm() - kClearOfRestingPlaces - reach);
    for (const auto& plan : plans_)
      score = std::min(score, min_distance_to_path(plan.path, xy) - path_clearance - plan.reach_m);
    return score;
  }

  [[nodiscard]] std::optional<Eigen::Vector2d> pass_position(CarryPlan& plan, const Eigen::Vector3d& size,
                                                             std::size_t task_objects) {
    const double radius = 0.5 * std::hypot(size.x(), size.y());
    for (int attempt = 0; attempt < 40; ++attempt) {
      const double u = random_.uniform(0.35, 0.65);
      const double side = random_.sign();
      const double clearance =
          std::clamp(habits_.pass_clearance_m + random_.uniform(-0.02, 0.02), kMinimumPassClearance, 0.19);
      const Eigen::Vector2d on_path = plan.path.at(u).head<2>();
      const Eigen::Vector2d tangent = plan.path.derivative(u).head<2>().normalized();
      const Eigen::Vector2d normal = Eigen::Vector2d(-tangent.y(), tangent.x()) * side;
      double distance = clearance;
      Eigen::Vector2d xy = on_path + normal * distance;
      for (int i = 0; i < 10; ++i) {
        const double closest = min_distance_to_path(plan.path, xy);
        if (std::abs(closest - clearance) < 5e-4) break;
        distance += clearance - closest;
        xy = on_path + normal * distance;
      }
      // Clear of every other carry and resting place; beside this carry only.
      bool clear = true;
      for (const auto& other : plans_) {
        if (&other != &plan && min_distance_to_path(other.path, xy) < kMinimumPassClearance) clear = false;
      }
      if (!clear || min_distance_to_path(plan.path, xy) < kMinimumPassClearance - 1e-4) continue;
      double score = std::min({xy.x() - radius - 0.02, kTableWidth - radius - 0.02 - xy.x(), xy.y() - 0.05 - radius,
                               0.9 - radius - xy.y()});
      for (std::size_t i = 0; i < task_objects; ++i) {
        score =
            std::min(score, (xy - objects_[i].xy()).norm() -
                                std::max(kClearOfRestingPlaces - 0.03, objects_[i].footprint_radius() + radius + 0.03));
      }
      for (const auto& [place, reach] : resting_places()) {
        score = std::min(score, (xy - place).norm() - (kClearOfRestingPlaces - 0.03) - reach);
      }
      if (score < 0.0) continue;
      plan.pass = ViaPoint{u, random_.uniform(0.1, 0.8), 0.0};
      return xy;
    }
    return std::nullopt;
  }

  [[nodiscard]] Eigen::Vector2d free_position(const Eigen::Vector3d& size) {
    const double radius = 0.5 * std::hypot(size.x(), size.y());
    Eigen::Vector2d best(0.1, 0.85);
    double best_score = -std::numeric_limits<double>::infinity();
    const std::size_t task_objects = objects_.size() - distractors_.size();
    for (int attempt = 0; attempt < 400; ++attempt) {
      const Eigen::Vector2d xy(random_.uniform(0.05, kTableWidth - 0.05), random_.uniform(0.08, 0.88));
      const double score = clearance_score(xy, radius, task_objects, 0.22 + radius);
      if (score > best_score) {
        best_score = score;
        best = xy;
      }
      if (score >= 0.0) break;
    }
    return best;
  }

  [[nodiscard]] std::vector<PassBy> pass_bys() const {
    std::vector<PassBy> found;
    std::vector<std::string> carried;
    for (const auto& activity : truth_.activities) {
      if (std::find(carried.begin(), carried.end(), activity.object) == carried.end())
        carried.push_back(activity.object);
    }
    for (const auto& name : carried) {
      const auto& track = script_->track(name);
      for (const auto& passed : distractors_) {
        const auto& still = script_->track(passed).front().position.head<2>();
        std::size_t closest = 0;
        for (std::size_t f = 0; f < track.size(); ++f) {
          if ((track[f].position.head<2>() - still).norm() < (track[closest].position.head<2>() - still).norm())
            closest = f;
        }
        const double distance = (track[closest].position.head<2>() - still).norm();
        if (distance >= 0.2) continue;
        const std::size_t before = closest == 0 ? 0 : closest - 1;
        const std::size_t after = std::min(track.size() - 1, closest + 1);
        const double speed = (track[after].position - track[before].position).head<2>().norm() * kFramesPerSecond /
                             std::max<double>(1.0, static_cast<double>(after - before));
        found.push_back({name, passed, closest, distance, speed});
      }
    }
    return found;
  }

  const TaskInfo& info_;
  SubjectHabits habits_;
  std::uint64_t setting_{0};
  RandomStream random_;
  Eigen::Vector3d home_;
  std::string hand_name_;
  std::vector<TableObject> objects_;
  std::vector<CarryPlan> plans_;
  std::vector<std::string> distractors_;
  std::optional<MotionScript> script_;
  Segmentation truth_;
  std::string held_;
  std::vector<std::string> along_;
  Activity activity_;
};

// Mirrors x about the middle of the table: the same setting seen from the other side.
Eigen::Vector2d mirrored(const Eigen::Vector2d& xy, bool mirror) {
  return mirror ? Eigen::Vector2d(kTableWidth - xy.x(), xy.y()) : xy;
}

double heading(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

Eigen::Vector3d at_height(const Eigen::Vector2d& xy, double z) { return {xy.x(), xy.y(), z}; }

// Tasks 1 and 2: one object (with what rides on it) carried to a free spot.
void move_to_free_spot(TaskRun& run, Task task) {
  const bool mirror = run.mirrored_setting(0.5);
  const Eigen::Vector2d from = mirrored(run.jittered(0.35, 0.30), mirror);
  const Eigen::Vector2d to = mirrored(run.jittered(0.85, 0.48), mirror);
  const double along_path = heading(from, to);
  std::string held;
  std::vector<std::string> along;
  Eigen::Vector2d grasp_extra = Eigen::Vector2d::Zero();
  bool may_pass_by = true;
  switch (task) {
    case Task::kMoveCup:
      held = "cup";
      run.place(held, {0.08, 0.08, 0.10}, from, run.jitter(kPi));
      break;
    case Task::kMoveProfile:
      held = "profile";
      run.place(held, {0.30, 0.03, 0.03}, from, along_path + run.jitter(0.3));
      break;
    case Task::kMoveTrayWithCups: {
      held = "tray";
      const TableObject tray = run.place(held, {0.40, 0.30, 0.02}, from, run.jitter(0.12));
      const Eigen::Vector3d first = tray.point({-0.09 + run.jitter(0.01), 0.03 + run.jitter(0.01)}, 0);
      const Eigen::Vector3d second = tray.point({0.09 + run.jitter(0.01), 0.03 + run.jitter(0.01)}, 0);
      run.place("cup_1", {0.08, 0.08, 0.10}, first.head<2>(), run.jitter(kPi), tray.top());
      run.place("cup_2", {0.08, 0.08, 0.10}, second.head<2>(), run.jitter(kPi), tray.top());
      along = {"cup_1", "cup_2"};
      grasp_extra = Eigen::Vector2d(0.0, -0.07);  // by the rim nearest the subject
      may_pass_by = false;                        // a 40 cm tray cannot pass within d_oo of a standing object
      break;
    }
    case Task::kMoveAssembly: {
      held = "profile";
      const TableObject profile = run.place(held, {0.30, 0.03, 0.03}, from, along_path + run.jitter(0.3));
      run.place("angle_joint", {0.05, 0.05, 0.05}, profile.point({0.165, 0.0}, 0).head<2>(), yaw_of(profile.pose));
      along = {"angle_joint"};
      may_pass_by = false;  // the joint at the profile's end would sweep over a passed object
      break;
    }
    default:
      throw Error("move_to_free_spot: not a task 1 or 2");
  }
  const Eigen::Vector3d start = run.object(held).pose.position;
  const double reach = task == Task::kMoveTrayWithCups ? 0.13 : task == Task::kMoveAssembly ? 0.17 : 0.0;
  const auto carry = run.plan_carry(held, start, at_height(to, start.z()), 0.0, may_pass_by, reach);
  run.place_distractors();
  run.begin();
  run.reach_and_grasp(held, along, grasp_extra);
  run.carry(carry);
  run.release_and_go_home(true);
}

// Task 3: carry the object beside (toast) or over (mark) the other, a pattern there, and back.
void pattern_and_back(TaskRun& run, Task task) {
  const bool mirror = run.mirrored_setting(0.5);
  const Eigen::Vector2d from = mirrored(run.jittered(0.88, 0.24), mirror);
  const Eigen::Vector2d other_xy = mirrored(run.jittered(0.40, 0.58), mirror);
  const bool toast = task == Task::kToast;
  const std::string held = toast ? "glass_1" : "profile";
  const std::string other = toast ? "glass_2" : "ink_pad";
  Eigen::Vector3d stop;
  if (toast) {
    run.place(held, {0.07, 0.07, 0.15}, from, run.jitter(kPi));
    const TableObject glass = run.place(other, {0.07, 0.07, 0.15}, other_xy, run.jitter(kPi));
    // Just short of touching (the glasses are 7 cm wide), slightly raised as in a toast.
    const Eigen::Vector2d away = (from - other_xy).normalized();
    stop = at_height(other_xy + away * run.random().uniform(0.10, 0.12),
                     glass.pose.position.z() + run.random().uniform(0.01, 0.03));
  } else {
    run.place(held, {0.30, 0.03, 0.03}, from, heading(from, other_xy) + run.jitter(0.3));
    const TableObject pad = run.place(other, {0.11, 0.07, 0.015}, other_xy, run.jitter(0.3));
    stop = pad.point({run.jitter(0.01), run.jitter(0.01)}, pad.top() + 0.015 + 0.02);  // hovering over it
  }
  const Eigen::Vector3d start = run.object(held).pose.position;
  const auto there = run.plan_carry(held, start, stop, 0.0, true);
  const Eigen::Vector3d back = at_height(from + Eigen::Vector2d(run.jitter(0.02), run.jitter(0.02)), start.z());
  const auto return_carry = run.plan_carry(held, stop, back);
  run.place_distractors();
  run.begin();
  run.reach_and_grasp(held);
  run.carry(there);
  run.arrived_at(other);
  run.pause(0.25);
  const int touches = run.random().integer(2, 3);
  const Eigen::Vector3d other_position = run.object(other).pose.position;
  for (int i = 0; i < touches; ++i) {
    if (toast) {
      const Eigen::Vector2d away = (stop - other_position).head<2>().normalized();
      const Eigen::Vector3d touch = at_height(other_position.head<2>() + away * 0.072, stop.z());
      run.nudge(touch, run.vary(0.25));
      run.nudge(stop, run.vary(0.30));
      run.pause(0.2);
    } else {
      // Dab: down onto the pad, press, up; the next dab a little further along the pad.
      const TableObject& pad = run.object(other);
      const double along = (i % 2 == 0 ? 1.0 : -1.0) * run.random().uniform(0.015, 0.025);
      const Eigen::Vector3d hover = run.held_position();
      run.nudge(hover - Eigen::Vector3d(0, 0, 0.023), run.vary(0.3));
      run.pause(0.3);
      const Eigen::Vector2d shift = rotated(Eigen::Vector2d(along, 0.0), yaw_of(pad.pose));
      run.nudge(i + 1 < touches ? at_height(hover.head<2>() + shift, hover.z()) : stop, run.vary(0.3));
    }
  }
  run.patterned(other);
  run.pause(0.25);
  run.carry(return_carry);
  run.release_and_go_home(true);
}

// Kitchen task 4: each cup in turn from the table onto the tray.
void cups_on_tray(TaskRun& run) {
  // The first cup stands on the side of the subject's hand.
  const bool mirror = run.left_handed();
  const TableObject tray =
      run.place("tray", {0.40, 0.30, 0.02}, mirrored(run.jittered(0.60, 0.60), mirror), run.jitter(0.12));
  const TableObject first =
      run.place("cup_1", {0.08, 0.08, 0.10}, mirrored(run.jittered(1.05, 0.18), mirror), run.jitter(kPi));
  const TableObject second =
      run.place("cup_2", {0.08, 0.08, 0.10}, mirrored(run.jittered(0.15, 0.18), mirror), run.jitter(kPi));
  const double side = mirror ? -1.0 : 1.0;
  const double cup_z = tray.top() + 0.05;
  const Eigen::Vector3d first_target = tray.point({side * 0.09 + run.jitter(0.01), run.jitter(0.02)}, cup_z);
  const Eigen::Vector3d second_target = tray.point({-side * 0.09 + run.jitter(0.01), run.jitter(0.02)}, cup_z);
  const auto carry_first = run.plan_carry("cup_1", first.pose.position, first_target, 0.0, true);
  const auto carry_second = run.plan_carry("cup_2", second.pose.position, second_target, 0.0, true);
  run.place_distractors();
  run.begin();
  run.reach_and_grasp("cup_1");
  run.carry(carry_first);
  run.arrived_at("tray");
  run.release(false, second.xy(), run.retreat_distance());
  run.pause(0.5);
  run.reach_and_grasp("cup_2");
  run.carry(carry_second);
  run.arrived_at("tray");
  run.release_and_go_home(false);
}

// Workshop task 4: the profile onto the scale, let go while it is weighed, then into the box.
void weigh_and_box(TaskRun& run) {
  const bool mirror = run.mirrored_setting(0.5);
  const Eigen::Vector2d from = mirrored(run.jittered(0.20, 0.22), mirror);
  const Eigen::Vector2d scale_xy = mirrored(run.jittered(0.58, 0.62), mirror);
  const TableObject scale = run.place("scale", {0.20, 0.20, 0.04}, scale_xy, run.jitter(0.2));
  const TableObject box =
      run.place("box", {0.36, 0.26, 0.08}, mirrored(run.jittered(1.00, 0.30), mirror), run.jitter(0.15));
  const double in_box_z = box.pose.position.z() - 0.5 * box.size.z() + 0.01 + 0.015;  // on its 1 cm floor
  run.place("profile_b1", {0.30, 0.03, 0.03}, box.point({run.jitter(0.01), -0.07}, 0).head<2>(), yaw_of(box.pose),
            in_box_z - 0.015);
  run.place("profile_b2", {0.30, 0.03, 0.03}, box.point({run.jitter(0.01), 0.07}, 0).head<2>(), yaw_of(box.pose),
            in_box_z - 0.015);
  // Lying parallel to the box, as stock does: it goes in without turning (nothing turns a carried
  // object here), and a 0.3 m profile fits the 0.26 m wide box only along it.
  const TableObject profile = run.place("profile_c", {0.30, 0.03, 0.03}, from, yaw_of(box.pose) + run.jitter(0.05));
  const Eigen::Vector3d on_scale = scale.point({run.jitter(0.015), run.jitter(0.015)}, scale.top() + 0.015);
  const Eigen::Vector3d in_box = box.point({run.jitter(0.015), run.jitter(0.005)}, in_box_z);
  const auto to_scale = run.plan_carry("profile_c", profile.pose.position, on_scale, 0.0, true);
  // Over the box wall.
  const auto to_box = run.plan_carry("profile_c", on_scale, in_box, box.size.z() + 0.05);
  run.place_distractors();
  run.begin();
  run.reach_and_grasp("profile_c");
  run.carry(to_scale);
  run.arrived_at("scale");
  const Eigen::Vector2d waiting_side = scale_xy + Eigen::Vector2d(0.0, -1.0);
  run.release(false, waiting_side, run.retreat_distance());
  run.pause(run.random().uniform(1.0, 2.0));  // reading the scale
  run.reach_and_grasp("profile_c");
  run.carry(to_box);
  run.arrived_at("box");
  run.release_and_go_home(false);
}

// Task 5: the tool onto the surface, back-and-forth strokes on it, then put down away from it.
void wipe_surface(TaskRun& run, Task task) {
  const bool kitchen = task == Task::kCleanCooker;
  const bool mirror = run.left_handed() != run.mirrored_setting(0.25);
  const std::string tool = kitchen ? "sponge" : "cloth";
  const std::string surface_name = kitchen ? "cooker" : "stone";
  const Eigen::Vector3d surface_size = kitchen ? Eigen::Vector3d(0.52, 0.30, 0.06) : Eigen::Vector3d(0.18, 0.14, 0.10);
  const Eigen::Vector3d tool_size = kitchen ? Eigen::Vector3d(0.10, 0.07, 0.04) : Eigen::Vector3d(0.12, 0.12, 0.01);
  const TableObject surface =
      run.place(surface_name, surface_size, mirrored(run.jittered(0.48, 0.60), mirror), run.jitter(0.1));
  const Eigen::Vector2d from = mirrored(run.jittered(1.02, 0.20), mirror);
  run.place(tool, tool_size, from, run.jitter(0.4));
  // The strokes stay within d_oo of the surface centre: centre shift + half stroke + drift < 0.18 m.
  const double half_stroke = run.habits().stroke_amplitude_fraction * (kitchen ? 0.11 : 0.05);
  const double shift_limit = kitchen ? 0.03 : 0.01;
  const double drift_step = kitchen ? 0.012 : 0.004;
  const Eigen::Vector2d centre(run.jitter(shift_limit), run.jitter(shift_limit));
  const double on_surface_z = surface.top() + 0.5 * tool_size.z();
  const int cycles = run.habits().stroke_cycles;
  const auto stroke_point = [&](double along, int cycle) {
    const double drift = drift_step * (cycle - 0.5 * cycles);
    return surface.point(centre + Eigen::Vector2d(along, drift), on_surface_z);
  };
  const Eigen::Vector3d start = run.object(tool).pose.position;
  const auto onto = run.plan_carry(tool, start, stroke_point(-half_stroke, 0), 0.0, true);
  const Eigen::Vector3d put_down = at_height(from + Eigen::Vector2d(run.jitter(0.03), run.jitter(0.03)), start.z());
  const auto away = run.plan_carry(tool, stroke_point(-half_stroke, cycles - 1), put_down);
  run.place_distractors();
  run.begin();
  run.reach_and_grasp(tool);
  run.carry(onto);
  run.arrived_at(surface_name);
  run.pause(0.2);
  const double half_period = 0.5 / (run.habits().stroke_frequency_hz * (kitchen ? 1.0 : 1.3));
  for (int cycle = 0; cycle < cycles; ++cycle) {
    run.nudge(stroke_point(half_stroke * run.random().uniform(0.9, 1.0), cycle),
              half_period * run.random().uniform(0.9, 1.1));
    run.nudge(stroke_point(-half_stroke, cycle), half_period * run.random().uniform(0.9, 1.1));
  }
  run.patterned(surface_name);
  run.pause(0.2);
  run.carry(away);
  run.release_and_go_home(true);
}

}  // namespace

PerformedTask perform_task(Task task, int subject, int repetition, std::uint64_t seed) {
  TaskRun run(task, subject, repetition, seed);
  switch (task) {
    case Task::kMoveCup:
    case Task::kMoveTrayWithCups:
    case Task::kMoveProfile:
    case Task::kMoveAssembly:
      move_to_free_spot(run, task);
      break;
    case Task::kToast:
    case Task::kMarkProfile:
      pattern_and_back(run, task);
      break;
    case Task::kCupsOnTray:
      cups_on_tray(run);
      break;
    case Task::kWeighAndBox:
      weigh_and_box(run);
      break;
    case Task::kCleanCooker:
    case Task::kPolishStone:
      wipe_surface(run, task);
      break;
  }
  return run.finish();
}

}  // namespace showme::dataset
