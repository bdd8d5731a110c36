// The progress line's text, on hand-worked counts: 150 of 600 frames in 10 s leaves 450 frames
// at 15 frames/s, an ETA of 30 s.
#include <gtest/gtest.h>

#include "showme/core/progress.hpp"

namespace showme {
namespace {

TEST(ProgressLine, GivesTheShareAndAnEtaAtTheRateSoFar) {
  EXPECT_EQ(progress_line("perceiving v.mp4", 150, 600, "frames", 10.0),
            "perceiving v.mp4  150/600 frames  25 %  ETA 30 s");
  EXPECT_EQ(progress_line("eval", 1, 100, "demonstrations", 2.0), "eval  1/100 demonstrations  1 %  ETA 3 min 18 s");
  EXPECT_EQ(progress_line("eval", 1, 1000, "demonstrations", 20.0), "eval  1/1000 demonstrations  0 %  ETA 5 h 33 min");
}

TEST(ProgressLine, HasNoEtaBeforeTheFirstStepOrAfterTheLast) {
  EXPECT_EQ(progress_line("run", 0, 10, "steps", 1.0), "run  0/10 steps  0 %");
  EXPECT_EQ(progress_line("run", 10, 10, "steps", 1.0), "run  10/10 steps  100 %");
}

TEST(ProgressLine, WithoutATotalCountsAndGivesTheTimeSpent) {
  EXPECT_EQ(progress_line("perceiving /dev/video0", 42, std::nullopt, "frames", 75.0),
            "perceiving /dev/video0  42 frames  1 min 15 s");
}

TEST(Progress, IsNotShownWhenStderrIsNotATerminal) {
  // ctest's stderr is a pipe or a file.
  Progress progress("test", 10, "steps");
  progress.update(5);
  EXPECT_FALSE(progress.shown());
}

}  // namespace
}  // namespace showme
