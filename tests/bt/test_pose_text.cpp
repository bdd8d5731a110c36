#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "showme/bt/pose_text.hpp"
#include "showme/core/error.hpp"

namespace showme::bt {
namespace {

Pose random_pose(std::mt19937_64& random) {
  // Uniform bits over the finite doubles hit every exponent, which decimal shortcuts would miss.
  std::uniform_int_distribution<int> exponent(-300, 300);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  Pose pose;
  for (int i = 0; i < 3; ++i) {
    pose.position[i] = std::ldexp(mantissa(random), exponent(random));
  }
  pose.orientation =
      Eigen::Quaterniond(mantissa(random), mantissa(random), mantissa(random), mantissa(random)).normalized();
  return pose;
}

TEST(PoseText, FormatsInComponentOrderXyzThenQxQyQzQw) {
  Pose pose;
  pose.position = {1.0, 2.0, 3.0};
  pose.orientation = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);  // w, x, y, z
  EXPECT_EQ(format_pose(pose), "1;2;3;1;0;0;0");
}

TEST(PoseText, RoundTripsDoublesExactly) {
  std::mt19937_64 random(20240607);
  for (int i = 0; i < 2000; ++i) {
    const Pose pose = random_pose(random);
    const Pose parsed = parse_pose(format_pose(pose));
    ASSERT_EQ(parsed, pose) << format_pose(pose);
  }
}

TEST(PoseText, RoundTripsExtremeValues) {
  Pose pose;
  pose.position = {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(),
                   -std::numeric_limits<double>::min()};
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(1.0 / 3.0, Eigen::Vector3d(1, 1, 1).normalized()));
  const Pose parsed = parse_pose(format_pose(pose));
  EXPECT_EQ(parsed, pose);
  // The bits, not just ==, so that a sign of zero lost in the text would show.
  Pose negative_zero;
  negative_zero.position = {-0.0, 0.0, -0.0};
  const Pose zero_parsed = parse_pose(format_pose(negative_zero));
  EXPECT_TRUE(std::signbit(zero_parsed.position.x()));
  EXPECT_FALSE(std::signbit(zero_parsed.position.y()));
}

TEST(PoseText, PoseListRoundTripsAndEmptyTextIsTheEmptyList) {
  std::mt19937_64 random(7);
  std::vector<Pose> poses;
  for (int i = 0; i < 20; ++i) {
    poses.push_back(random_pose(random));
  }
  const auto text = format_pose_list(poses);
  EXPECT_EQ(std::count(text.begin(), text.end(), '|'), 19);
  EXPECT_EQ(parse_pose_list(text), poses);
  EXPECT_EQ(format_pose_list({}), "");
  EXPECT_TRUE(parse_pose_list("").empty());
}

TEST(PoseText, AcceptsSpacesAroundNumbers) {
  const Pose pose = parse_pose(" 1 ; 2;3 ;0;0;0; 1 ");
  EXPECT_EQ(pose.position, Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(pose.orientation.w(), 1.0);
}

TEST(PoseText, RejectsMalformedPoses) {
  for (const char* text : {"", "1;2;3;0;0;0", "1;2;3;0;0;0;1;4", "1;2;3;0;0;0;1;", "a;2;3;0;0;0;1", "1;;3;0;0;0;1",
                           "1,5;2;3;0;0;0;1", "nan;2;3;0;0;0;1", "1;inf;3;0;0;0;1", "1e999;2;3;0;0;0;1",
                           "1;2;3;0;0;0;2", "1;2;3;0;0;0;0", "0x1p3;2;3;0;0;0;1", "1 2;2;3;0;0;0;1"}) {
    EXPECT_THROW(static_cast<void>(parse_pose(text)), InvalidInputError) << text;
  }
}

TEST(PoseText, RejectsMalformedPoseLists) {
  for (const char* text : {"1;2;3;0;0;0;1|", "|1;2;3;0;0;0;1", "1;2;3;0;0;0;1||1;2;3;0;0;0;1", "1;2;3;0;0;0;1|1;2;3"}) {
    EXPECT_THROW(static_cast<void>(parse_pose_list(text)), InvalidInputError) << text;
  }
}

TEST(PoseText, RefusesToFormatAPoseThatCannotBeReadBack) {
  Pose pose;
  pose.position.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(static_cast<void>(format_pose(pose)), InvalidInputError);
  Pose unnormalized;
  unnormalized.orientation = Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0);
  EXPECT_THROW(static_cast<void>(format_pose(unnormalized)), InvalidInputError);
}

TEST(PoseText, ErrorMessageQuotesTheText) {
  try {
    static_cast<void>(parse_pose("1;2;x;0;0;0;1"));
    FAIL() << "no exception";
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find("\"x\""), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace showme::bt
