// The log law of the wall (bed friction): u* against values solved independently (bisection in Python on the
// same law), its two limits (viscous sublayer, Nikuradse's fully rough wall) and where they meet.
#include <gtest/gtest.h>

#include <cmath>

#include "inundate/simulation/isph/wall_function.hpp"

using inundate::sim::isph::log_law_friction_velocity;

TEST(LogLawFrictionVelocity, SmoothWallInTheLogRegion) {
  // u_t = 1 m/s at y = 1 mm over a smooth wall in water: y⁺ = 64, u⁺ = 15.7.
  EXPECT_NEAR(log_law_friction_velocity(1.0, 1e-3, 1e-6, 0.0), 0.0637049, 1e-6);
}

TEST(LogLawFrictionVelocity, FullyRoughWallIsNikuradse) {
  // k_s = 1 cm, y = 5 cm, k_s⁺ ≈ 800: within 0.1% of u⁺ = (1/κ) ln(y/k_s) + 8.5.
  const double us = log_law_friction_velocity(1.0, 0.05, 1e-6, 0.01);
  EXPECT_NEAR(us, 0.0805351, 1e-6);
  const double nikuradse = 1.0 / (std::log(0.05 / 0.01) / 0.41 + 8.5);
  EXPECT_NEAR(us / nikuradse, 1.0, 1e-3);
}

TEST(LogLawFrictionVelocity, ViscousSublayerNearTheWall) {
  // y⁺ = 1: τ_w = ρ ν u_t / y exactly.
  EXPECT_DOUBLE_EQ(log_law_friction_velocity(0.01, 1e-4, 1e-6, 0.0), std::sqrt(1e-6 * 0.01 / 1e-4));
}

TEST(LogLawFrictionVelocity, RoughnessOnlyAddsFriction) {
  double previous = 0.0;
  for (double ks : {0.0, 1e-5, 1e-4, 1e-3, 1e-2}) {
    const double us = log_law_friction_velocity(2.0, 0.02, 1e-6, ks);
    EXPECT_GT(us, previous) << "k_s = " << ks;
    previous = us;
  }
}

TEST(LogLawFrictionVelocity, NoFlowNoFriction) {
  EXPECT_EQ(log_law_friction_velocity(0.0, 1e-3, 1e-6, 0.0), 0.0);
}
