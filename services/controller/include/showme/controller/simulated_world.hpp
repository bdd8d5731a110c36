// The simulated tabletop the controller's Panda works in: boxes on a table, the one the fingers close
// on carried with the hand and put down where it is let go. Its object poses stand in for
// perception's, so nothing downstream can tell the simulation from a camera.
#pragma once

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

#include "showme/core/element_poses.hpp"
#include "showme/core/planning.hpp"
#include "showme/core/workcell.hpp"

namespace showme::controller {

// An object the fingers would meet when they close: its name and the width (m) at which both
// fingers touch it (its extent across the fingers).
struct FingerContact {
  std::string name;
  double width{0.0};
};

struct WorldOptions {
  // z (m, base frame) of the table's top: what a released object with nothing else below falls to.
  double table_top_z{0.0};
  // m: the fingers meet an object only if the tool centre point is within this of its shape, as
  // the planner's grasp(o) requires (the tip is held 2 cm below a tall box's top, so the distance
  // to its centre would not do).
  double grasp_reach{0.01};
  // m: a released object whose bottom is within this of what is below it stays where it is.
  double support_gap{0.002};
  // Objects that are open boxes: what is let go inside one rests on its floor.
  std::vector<OpenBox> open_boxes;
};

class SimulatedWorld {
 public:
  SimulatedWorld() = default;
  // Throws InvalidInputError for an empty or repeated name, a non-finite pose, a non-positive
  // dimension or non-finite options.
  explicit SimulatedWorld(std::vector<SceneObject> objects, WorldOptions options = {});

  // Every object with its current pose (base frame), the held one included.
  [[nodiscard]] const std::vector<SceneObject>& objects() const { return objects_; }
  // The objects not in the hand: the scene a planning request takes.
  [[nodiscard]] std::vector<SceneObject> free_objects() const;
  // Every object's pose (base frame), as perception reports element poses.
  [[nodiscard]] std::vector<ElementPose> object_poses() const;
  // Throws InvalidInputError for an unknown name.
  [[nodiscard]] const SceneObject& object(const std::string& name) const;

  [[nodiscard]] std::optional<std::string> held() const;
  // The held object with its pose in the tip frame: a planning request's attached_object.
  [[nodiscard]] std::optional<SceneObject> held_in_tip() const;
  [[nodiscard]] const WorldOptions& options() const { return options_; }

  // What SimulatedPanda calls every tick. The fingers close along the tip's y axis, symmetric
  // about the tool centre point `tip` (T_base_tip).
  //
  // The object the fingers, now `opening` apart, would meet if they closed: of the objects whose
  // shape is within grasp_reach of the tip and whose extent across the fingers lies between
  // them, the widest (the one touched first). Nothing while an object is held.
  [[nodiscard]] std::optional<FingerContact> contact(const Eigen::Isometry3d& tip, double opening) const;
  // The fingers have closed on `name`: it is pushed along the fingers until centred between them
  // (the fingers of the Franka Hand move together) and held with that pose in the tip frame.
  // Throws InvalidInputError for an unknown name or when something is already held.
  void grip(const std::string& name, const Eigen::Isometry3d& tip);
  // The held object follows the hand.
  void follow(const Eigen::Isometry3d& tip);
  // A state restored (simulation_state.hpp): `name` is moved to `pose` (base frame), or is held
  // with `in_tip` as its pose in the tip frame, following the hand from the next follow(). Throw
  // InvalidInputError for an unknown name, a non-finite pose, or moving the held object.
  void place(const std::string& name, const Pose& pose);
  void hold(const std::string& name, const Pose& in_tip);
  // The fingers have opened: the held object (if any) is let go where it is, orientation
  // unchanged, and comes to rest on the highest support under its centre: the table, or the top
  // of an object (an open box's floor) below the object's centre. Within support_gap of it, it
  // stays; above, it drops straight down onto it; a little inside it (placed a few millimetres
  // low), it rests on top of it.
  void release();

 private:
  std::vector<SceneObject> objects_;
  WorldOptions options_;
  std::optional<std::size_t> held_;
  Pose held_in_tip_;
};

}  // namespace showme::controller
