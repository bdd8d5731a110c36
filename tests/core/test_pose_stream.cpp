// The pose-stream CSV of docs/formats.md: what it accepts, and one clear line for each kind of bad input.
#include <gtest/gtest.h>

#include <sstream>

#include "showme/core/error.hpp"
#include "showme/core/pose_stream.hpp"

namespace showme {
namespace {

constexpr const char* kHeader = "frame,time_s,element,x,y,z,qx,qy,qz,qw\n";

PoseStream read(const std::string& text) {
  std::istringstream input(text);
  return read_pose_stream(input, "poses.csv");
}

std::string error_of(const std::string& text) {
  try {
    (void)read(text);
  } catch (const InvalidInputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(PoseStream, ReadsRowsCommentsAndNegativeCoordinates) {
  const auto stream =
      read(std::string("# a comment\n") + kHeader + "0,0.0,hand,-0.05,0.1,0.08,0,0,0,1\n\n" +
           "0,0.0,cup,0.02,-0.05,0,0,0,0.7071068,0.7071068\n# another\n1,0.0333,hand,-0.04,0.1,0.08,0,0,0,1\n");
  ASSERT_EQ(stream.samples.size(), 3u);
  EXPECT_EQ(stream.samples[1].element, "cup");
  EXPECT_DOUBLE_EQ(stream.samples[0].pose.position.x(), -0.05);
  EXPECT_NEAR(stream.samples[1].pose.orientation.norm(), 1.0, 1e-15);
  EXPECT_EQ(stream.frame_count(), 2);
}

TEST(PoseStream, WriteThenReadGivesTheSameNumbers) {
  const auto stream = read(std::string(kHeader) + "0,0.1,hand,0.1234567890123,-3e-9,1,0,0,0,1\n");
  std::ostringstream output;
  write_pose_stream(output, stream);
  EXPECT_EQ(read(output.str()), stream);
}

TEST(PoseStream, BadInputNamesFileLineAndProblem) {
  EXPECT_EQ(error_of(""), "poses.csv: empty pose stream (no header line)");
  EXPECT_EQ(error_of(kHeader), "poses.csv:1: pose stream has no rows");
  EXPECT_EQ(error_of("frame,time_s,element,x,y,z,qx,qy,qz\n"), "poses.csv:1: header: missing column 'qw'");
  EXPECT_EQ(error_of(std::string(kHeader) + "0,0,hand,0.1,0.2,0.3,0,0,1\n"),
            "poses.csv:2: 9 fields, expected 10 (frame,time_s,element,x,y,z,qx,qy,qz,qw)");
  EXPECT_EQ(error_of(std::string(kHeader) + "0,0,hand,abc,0.2,0.3,0,0,0,1\n"),
            "poses.csv:2: column x: 'abc' is not a number");
  EXPECT_EQ(error_of(std::string(kHeader) + "0,0,hand,nan,0.2,0.3,0,0,0,1\n"),
            "poses.csv:2: column x: nan is not finite");
  EXPECT_EQ(error_of(std::string(kHeader) + "0,0,hand,0.1,0.2,0.3,0,0,0,0.5\n"),
            "poses.csv:2: quaternion norm 0.500000 is not 1");
  EXPECT_EQ(error_of(std::string(kHeader) + "3,0,hand,0.1,0.2,0.3,0,0,0,1\n2,0,hand,0.1,0.2,0.3,0,0,0,1\n"),
            "poses.csv:3: frame 2 comes after frame 3: frames out of order");
  EXPECT_EQ(error_of(std::string(kHeader) + "1,0,hand,0.1,0.2,0.3,0,0,0,1\n1,0,hand,0.1,0.2,0.3,0,0,0,1\n"),
            "poses.csv:3: element 'hand' appears twice in frame 1");
  EXPECT_EQ(error_of(std::string(kHeader) + "1.5,0,hand,0.1,0.2,0.3,0,0,0,1\n"),
            "poses.csv:2: column frame: '1.5' is not a whole number");
}

}  // namespace
}  // namespace showme
