#include "showme/bt/pose_text.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "showme/core/error.hpp"

namespace showme::bt {
namespace {

constexpr char kNumberSeparator = ';';
constexpr char kPoseSeparator = '|';
constexpr std::size_t kPoseNumbers = 7;

std::string_view trim_spaces(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

// Why a pose cannot be written or read, or empty when it can.
std::string pose_problem(const Pose& pose) {
  if (!pose.is_finite()) {
    return "pose has a non-finite number";
  }
  const double norm = pose.orientation.norm();
  if (!(std::abs(norm - 1.0) <= kUnitQuaternionTolerance)) {
    return fmt::format("quaternion is not unit (norm {})", norm);
  }
  return {};
}

double parse_number(std::string_view text, std::string_view whole) {
  const auto number = trim_spaces(text);
  double value = 0.0;
  // from_chars is locale-independent and correctly rounded, which stod is not guaranteed to be.
  const auto* const end = number.data() + number.size();
  const auto [stop, error] = std::from_chars(number.data(), end, value);
  if (number.empty() || error != std::errc{} || stop != end) {
    throw InvalidInputError(fmt::format("malformed pose \"{}\": \"{}\" is not a number", whole, text));
  }
  if (!std::isfinite(value)) {
    throw InvalidInputError(fmt::format("malformed pose \"{}\": \"{}\" is not a finite number", whole, text));
  }
  return value;
}

}  // namespace

std::string format_pose(const Pose& pose) {
  if (const auto problem = pose_problem(pose); !problem.empty()) {
    throw InvalidInputError("cannot encode pose: " + problem);
  }
  const auto& q = pose.orientation;
  return fmt::format("{:.17g};{:.17g};{:.17g};{:.17g};{:.17g};{:.17g};{:.17g}", pose.position.x(), pose.position.y(),
                     pose.position.z(), q.x(), q.y(), q.z(), q.w());
}

std::string format_pose_list(const std::vector<Pose>& poses) {
  std::string text;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i > 0) {
      text += kPoseSeparator;
    }
    text += format_pose(poses[i]);
  }
  return text;
}

Pose parse_pose(std::string_view text) {
  std::array<double, kPoseNumbers> numbers{};
  std::size_t count = 0;
  std::size_t start = 0;
  while (true) {
    const auto stop = text.find(kNumberSeparator, start);
    const auto field = text.substr(start, stop == std::string_view::npos ? stop : stop - start);
    if (count == kPoseNumbers) {
      throw InvalidInputError(
          fmt::format("malformed pose \"{}\": more than {} ';'-separated numbers", text, kPoseNumbers));
    }
    numbers[count++] = parse_number(field, text);
    if (stop == std::string_view::npos) {
      break;
    }
    start = stop + 1;
  }
  if (count != kPoseNumbers) {
    throw InvalidInputError(fmt::format("malformed pose \"{}\": {} numbers, expected x;y;z;qx;qy;qz;qw", text, count));
  }
  Pose pose;
  pose.position = {numbers[0], numbers[1], numbers[2]};
  // Eigen's four-number constructor takes w first; coeffs() stores x, y, z, w.
  pose.orientation = Eigen::Quaterniond(numbers[6], numbers[3], numbers[4], numbers[5]);
  if (const auto problem = pose_problem(pose); !problem.empty()) {
    throw InvalidInputError(fmt::format("malformed pose \"{}\": {}", text, problem));
  }
  return pose;
}

std::vector<Pose> parse_pose_list(std::string_view text) {
  std::vector<Pose> poses;
  if (trim_spaces(text).empty()) {
    return poses;
  }
  std::size_t start = 0;
  while (true) {
    const auto stop = text.find(kPoseSeparator, start);
    poses.push_back(parse_pose(text.substr(start, stop == std::string_view::npos ? stop : stop - start)));
    if (stop == std::string_view::npos) {
      return poses;
    }
    start = stop + 1;
  }
}

}  // namespace showme::bt
