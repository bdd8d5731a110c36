# showme workcell: the bundled demonstration's objects for a replica — the cups swapped sides; the tray in front of the robot.
# Table frame as in the pose stream (x to the subject's right, y away, z up from the table top);
# the Panda stands where the subject stood, facing away from them (its x along the table's y).
# The robot's cups are 6.5 cm across: the Franka Hand opens to 8 cm, so the demonstration's 8 cm
# cups could not be held; everything else has the scene's size.
robot_base: {position: [0.6, -0.1, 0.0], yaw_deg: 90}
table: {position: [0.6, 0.3], size: [1.1, 1.0]}
objects:
  - {name: tray, position: [0.6, 0.5], yaw_deg: -5}
  - {name: cup_1, position: [0.3, 0.28], yaw_deg: -20, size: [0.065, 0.065, 0.1]}
  - {name: cup_2, position: [0.9, 0.3], yaw_deg: 10, size: [0.065, 0.065, 0.1]}
