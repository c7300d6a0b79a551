// The run's last steps: equal shares of what is left, never longer than the stable step, never a sliver.
#include "inundate/tools/landing.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace inundate::tools {
namespace {

TEST(Landing, FarFromTheEndTakesTheStableStep) {
  const LandingStep s = landing_time_step(1.0, 0.01);
  EXPECT_EQ(s.dt, 0.01);
  EXPECT_FALSE(s.landing);
  EXPECT_FALSE(s.last);
}

TEST(Landing, TheLastTenStepsShareWhatIsLeftEqually) {
  // 9.5 stable steps left: ten steps of 0.95 each, then the run ends exactly on the duration.
  double remaining = 0.095, steps = 0;
  const double stable = 0.01;
  double smallest = 1.0;
  while (remaining > 1e-15) {
    const LandingStep s = landing_time_step(remaining, stable);
    EXPECT_TRUE(s.landing);
    EXPECT_LE(s.dt, stable);
    smallest = std::min(smallest, s.dt);
    if (s.last) {
      EXPECT_EQ(s.dt, remaining);
      remaining = 0;
    } else {
      remaining -= s.dt;
    }
    ++steps;
  }
  EXPECT_EQ(steps, 10);
  EXPECT_NEAR(smallest, 0.0095, 1e-12);
}

TEST(Landing, AHairMoreThanTenStepsIsStillOneStableStep) {
  const LandingStep s = landing_time_step(0.1 + 1e-9, 0.01);
  EXPECT_FALSE(s.landing);
  EXPECT_EQ(s.dt, 0.01);
}

TEST(Landing, LessThanOneStableStepIsTheLast) {
  const LandingStep s = landing_time_step(0.004, 0.01);
  EXPECT_TRUE(s.last);
  EXPECT_TRUE(s.landing);
  EXPECT_EQ(s.dt, 0.004);
  // What rounding leaves of a stable step is one step, not two.
  EXPECT_TRUE(landing_time_step(0.01 * (1 + 1e-14), 0.01).last);
}

}  // namespace
}  // namespace inundate::tools
