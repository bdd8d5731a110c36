// The pose stream (docs/formats.md): CSV rows `frame,time_s,element,x,y,z,qx,qy,qz,qw`, one per detected
// element per frame, read with strict checks (bad input names file, line and problem) and written
// so that another tool reads back exactly the same numbers.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "showme/core/pose.hpp"

namespace showme {

struct PoseSample {
  std::int64_t frame{0};
  double time_s{0.0};
  std::string element;
  Pose pose;
  std::size_t source_line{0};  // line of the file it was read from (0: not read from a file)

  // Equal samples hold the same data, wherever they were read from.
  friend bool operator==(const PoseSample& a, const PoseSample& b) {
    return a.frame == b.frame && a.time_s == b.time_s && a.element == b.element && a.pose == b.pose;
  }
};

// Samples in file order: frames never decrease, an element appears at most once per frame.
struct PoseStream {
  std::vector<PoseSample> samples;
  [[nodiscard]] std::int64_t frame_count() const { return samples.empty() ? 0 : samples.back().frame + 1; }
  friend bool operator==(const PoseStream&, const PoseStream&) = default;
};

// A quaternion counts as unit when its norm is within this of 1 (CSV text carries ~6 digits).
inline constexpr double kUnitQuaternionTolerance = 1e-3;

// Throws InvalidInputError "<source>:<line>: <problem>" for a missing header or column, a
// non-numeric or non-finite field, a non-unit quaternion, frames out of order, a negative frame,
// an element twice in one frame, or a stream with no rows. Orientations are normalized.
[[nodiscard]] PoseStream read_pose_stream(std::istream& input, const std::string& source_name);
[[nodiscard]] PoseStream read_pose_stream(const std::filesystem::path& path);

void write_pose_stream(std::ostream& output, const PoseStream& stream);

}  // namespace showme
