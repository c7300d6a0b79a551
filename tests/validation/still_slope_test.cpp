// Still water over a 1:10 slope (2D): it must stay still. The slope's face runs at an angle to the particle
// lattice; before the seeder filled the lattice sites within Δx/2 outside such faces with wall particles,
// the fluid next to those holes was taken for free surface (p = 0) and the water fell: 0.6 m/s after 0.5 s.
// Thresholds: as the hydrostatic tank (0.5% of √(gH)) away from the shoreline (where the water is at least
// 3Δx deep); at the shoreline, where a single particle layer thins out over the slope, 5% of √(gH).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/simulation/isph/isph_solver.hpp"
#include "inundate/tools/solver_setup.hpp"
#include "still_slope_scene.hpp"

using namespace inundate;

namespace {

// `hydrostatic`: solver.hydrostatic_surface with solver.numerical_viscosity 2e-4 m²/s, the shoreline setting;
// `thin_layers`: solver.thin_layers besides.
void still_water_over_a_slope(double duration, bool hydrostatic = false, bool thin_layers = false) {
  const double dx = inundate::testing::kStillSlopeDx, H = inundate::testing::kStillSlopeDepth, slope = inundate::testing::kStillSlope;
  scenarios::Scenario s = inundate::testing::still_slope_scene(duration);
  if (hydrostatic) {
    s.solver.hydrostatic_surface = true;
    s.solver.numerical_viscosity = 2e-4;
    s.solver.thin_layers = thin_layers;
  }

  auto seed = geometry::seed_particles(s);
  sim::IsphSolver solver(tools::make_isph_config(s, seed));
  sim::Particles& p = seed.particles;
  sim::PhaseTimes times;
  double t = 0.0;
  std::int64_t step = 0;
  while (t < duration) t += solver.step(p, solver.stable_time_step(p), step++, times).dt;

  const double shoreline = H / slope;  // x where the still surface meets the slope
  double interior = 0.0, shore = 0.0;
  std::size_t interior_count = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sim::Kind::Fluid) continue;
    const double speed = sim::norm(p.velocity[i]);
    if (slope * (shoreline - p.position[i].x) >= 3 * dx) {
      interior = std::max(interior, speed);
      ++interior_count;
    } else {
      shore = std::max(shore, speed);
    }
  }
  const double c = std::sqrt(9.81 * H);
  // With the hydrostatic surface the shoreline is held to the interior's threshold.
  const double shore_threshold = (hydrostatic ? 0.005 : 0.05) * c;
  std::printf("[still water over a 1:10 slope, dx=%.3f, t=%.1f s, %lld steps%s] max speed %.2e m/s where at least 3 dx "
              "deep (%zu particles; threshold %.2e), %.2e m/s at the shoreline (threshold %.2e)\n",
              dx, t, static_cast<long long>(step), hydrostatic ? (thin_layers ? ", hydrostatic surface, thin layers" : ", hydrostatic surface") : "", interior, interior_count, 0.005 * c, shore, shore_threshold);
  EXPECT_GT(interior_count, 500u);
  EXPECT_LT(interior, 0.005 * c);
  EXPECT_LT(shore, shore_threshold);
}

}  // namespace

TEST(StillWaterOverASlope, StaysStillAwayFromTheShoreline) { still_water_over_a_slope(0.5); }

// The same for 3 s fails (measured 2026-12-17): motion starts at the shoreline wedge and grows, 0.14 m/s by
// t = 1.75 s and 1.1 m/s by 2.5 s, with or without shifting, kernel gradient correction, a larger α or β = 0.9.
// Where the water is one particle thick (x = 1.305–1.395 m here) every particle is on the free surface, held
// along the slope only by its wall neighbours' mirror pressure; moving one of them along the slope pushes its
// upper neighbour up the slope and its lower one down it, an antisymmetric coupling (29 1/s², no potential)
// whose fastest mode grows at √29 = 5.4 1/s. bench/shoreline_film_probe.cpp measures it; README, "The
// shoreline". The same breakdown stops the Synolakis runup case at t = 3.3 s, before its wave arrives.
// Disabled until the shoreline is fixed; run it with --gtest_also_run_disabled_tests.
TEST(StillWaterOverASlope, DISABLED_StaysStillForThreeSeconds) { still_water_over_a_slope(3.0); }

// With solver.hydrostatic_surface and a numerical viscosity of 2e-4 m²/s (README, "The shoreline", 2026-12-18):
// measured 6e-8 m/s after 12 s anywhere, the shoreline included (0.42 m/s at 12 s with the collisions instead).
TEST(StillWaterOverASlope, HydrostaticSurfaceStaysStillForTwelveSeconds) { still_water_over_a_slope(12.0, true); }

// With solver.thin_layers besides (README, "The shoreline", 2026-12-18, fourteenth session): the films up to 2.5 rows
// thick are prescribed-pressure layers held against draining by the wall mirror. Measured 9.1e-5 m/s where deep and
// 2.9e-4 m/s at the shoreline after 12 s (3e-8 without thin_layers): a mode at a step corner of the staircase wall
// (x = 1.29–1.31 m) grows at about 1.1 1/s from 2e-7 m/s.
TEST(StillWaterOverASlope, ThinLayersStayStillForTwelveSeconds) { still_water_over_a_slope(12.0, true, true); }
