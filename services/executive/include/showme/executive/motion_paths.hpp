// Where a replica's tip and objects went, for drawing the replica (the visual report) from its
// record: kept by whoever watches the motion (the simulated cell in `showme run`).
#pragma once

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace showme::executive {

// Positions in the table frame, a point whenever one moved a millimetre.
struct MotionPaths {
  std::vector<Eigen::Vector3d> tip;
  std::vector<double> tip_time_s;  // when the world saw each point of `tip` (the robot's clock)
  std::map<std::string, std::vector<Eigen::Vector3d>> objects;
};

}  // namespace showme::executive
