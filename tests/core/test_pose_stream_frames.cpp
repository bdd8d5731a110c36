// A pose stream replayed frame by frame: frames without a detection kept, sample times kept, an
// end of stream one frame after the last.
#include <gtest/gtest.h>

#include <algorithm>

#include "showme/core/pose_stream_frames.hpp"

namespace showme::testing {
namespace {

TEST(PoseStreamFrames, OneFramePerFrameThenTheEndOfStream) {
  PoseStream poses;
  PoseSample hand;
  hand.frame = 0;
  hand.time_s = 0.0;
  hand.element = "hand";
  poses.samples.push_back(hand);
  PoseSample cup = hand;
  cup.element = "cup";
  poses.samples.push_back(cup);
  PoseSample late = hand;  // frame 1 has no detection
  late.frame = 2;
  late.time_s = 0.07;  // the sample's own time, not frame / fps
  poses.samples.push_back(late);

  const auto frames = frames_of(poses, "demo", 30.0);
  ASSERT_EQ(frames.size(), 4U);
  EXPECT_EQ(frames[0].elements.size(), 2U);
  EXPECT_EQ(frames[0].elements[1].name, "cup");
  EXPECT_TRUE(frames[1].elements.empty());
  EXPECT_DOUBLE_EQ(frames[1].time_s, 1.0 / 30.0);
  EXPECT_EQ(frames[2].time_s, 0.07);
  EXPECT_TRUE(frames[3].end_of_stream);
  EXPECT_EQ(frames[3].frame, 3U);
  EXPECT_DOUBLE_EQ(frames[3].time_s, 0.1);
  for (const auto& frame : frames) EXPECT_EQ(frame.demonstration, "demo");
  EXPECT_EQ(std::count_if(frames.begin(), frames.end(), [](const FramePoses& f) { return f.end_of_stream; }), 1);
}

}  // namespace
}  // namespace showme::testing
