// The progress line: counts, rate and ETA on one rewritten line; silence off a terminal.
#include "foothold/harness/progress_line.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace foothold {
namespace {

TEST(ProgressLine, FormatsDurations) {
  EXPECT_EQ(formatDuration(0.0), "0:00");
  EXPECT_EQ(formatDuration(59.4), "0:59");
  EXPECT_EQ(formatDuration(61.0), "1:01");
  EXPECT_EQ(formatDuration(3725.0), "1:02:05");
  EXPECT_EQ(formatDuration(-1.0), "?");
  EXPECT_EQ(formatDuration(NAN), "?");
}

TEST(ProgressLine, RewritesOneLineAndEndsIt) {
  std::ostringstream out;
  {
    ProgressLine line(&out, "collect random");
    line.update(0, 4, 0, "0 samples");
    line.update(4, 4, 1, "120 samples");  // the last update is always drawn
  }
  const std::string text = out.str();
  EXPECT_EQ(text.front(), '\r');
  EXPECT_NE(text.find("collect random: 0/4, 0 samples"), std::string::npos) << text;
  EXPECT_NE(text.find("collect random: 4/4, 120 samples"), std::string::npos) << text;
  EXPECT_NE(text.find("elapsed"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
}

}  // namespace
}  // namespace foothold
