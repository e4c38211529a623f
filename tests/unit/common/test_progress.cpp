// Progress reporting on stderr (common/include/runout/common/progress.hpp). Under ctest stderr
// is not a terminal, so the plain mode applies: a line every 10 % of the simulated time.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "runout/common/progress.hpp"

TEST(Progress, QuietPrintsNothing) {
  testing::internal::CaptureStderr();
  runout::common::Progress progress("sh", 1.0, true);
  for (int step = 1; step <= 100; ++step) progress.update(0.01 * step, step, 0.01);
  progress.finish(1.0, 100);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(Progress, PlainLineEveryTenPercent) {
  if (isatty(fileno(stderr))) GTEST_SKIP() << "stderr is a terminal: redraw mode";
  testing::internal::CaptureStderr();
  runout::common::Progress progress("sph", 2.0, false);
  for (int step = 1; step <= 400; ++step) progress.update(0.005 * step, step, 0.005);
  progress.finish(2.0, 400);
  const std::string output = testing::internal::GetCapturedStderr();
  // 10 %, 20 %, ..., 90 % and the final line: ten lines, each ending in a newline.
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 10) << output;
  EXPECT_NE(output.find("50 %"), std::string::npos) << output;
  EXPECT_NE(output.find("done"), std::string::npos) << output;
}
