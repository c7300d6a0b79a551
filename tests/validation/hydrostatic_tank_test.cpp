// Hydrostatic tank (foundation issue, validation 1): water at rest in an open tank.
// First projection: one step from rest must give the hydrostatic pressure (checks the PPE, its free-surface
// condition and the wall mirrors together).
// After 2 s: pressure at depth d within 3% of ρgd below the top two particle layers, max speed under
// 0.5% of √(gH), free surface flat within Δx/2. Depth is measured from the surface the water fills, half a
// spacing above the top row's centres (solver.free_surface_pressure: half_spacing, the default, prescribes
// ρ0 g Δx/2 there); with `zero` (p = 0 at the centres) the pressures are those of the depth below the top row.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "inundate/simulation/isph/isph_solver.hpp"
#include "inundate/tools/solver_setup.hpp"

using namespace inundate;

namespace {

struct TankResult {
  double pressure_error = 0.0;          // max |p − ρgd|/(ρgd), d from the water's surface (top row + Δx/2)
  double max_speed = 0.0;               // after the last step
  double max_speed_any = 0.0;           // after any step
  double surface_spread = 0.0;          // highest minus lowest particle of the top row
};

scenarios::Scenario still_tank(int dim, double dx, double H, double W, double duration) {
  scenarios::Scenario s;
  s.name = "hydrostatic_tank";
  s.dimension = dim;
  s.dx = dx;
  s.duration = duration;
  s.gravity = dim == 2 ? scenarios::Vec{0, -9.81, 0} : scenarios::Vec{0, 0, -9.81};
  scenarios::SceneNode tank;
  tank.type = scenarios::NodeType::Box;
  tank.box.min = {0, 0, 0};
  tank.box.max = {W, dim == 2 ? 1.4 * H : W, dim == 3 ? 1.4 * H : 0};
  tank.box.hollow = true;
  tank.box.open_faces = {dim == 2 ? "ymax" : "zmax"};
  scenarios::SceneNode water;
  water.type = scenarios::NodeType::Water;
  water.water.min = {0, 0, 0};
  water.water.max = {W, dim == 2 ? H : W, dim == 3 ? H : 0};
  s.scene = {tank, water};
  return s;
}

TankResult run_tank(int dim, double dx, double H, double W, double duration) {
  const scenarios::Scenario s = still_tank(dim, dx, H, W, duration);
  const int v = dim - 1;
  auto seed = geometry::seed_particles(s);
  sim::IsphSolver solver(tools::make_isph_config(s, seed));
  sim::Particles& p = seed.particles;
  sim::PhaseTimes times;
  double t = 0.0;
  std::int64_t step = 0;
  TankResult r;
  while (t < duration) {
    const sim::StepReport rep = solver.step(p, solver.stable_time_step(p), step++, times);
    t += rep.dt;
    r.max_speed = rep.max_speed;
    r.max_speed_any = std::max(r.max_speed_any, rep.max_speed);
  }
  double top = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sim::Kind::Fluid) top = std::max(top, p.position[i][v]);
  double lowest_top = top;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sim::Kind::Fluid) continue;
    const double z = p.position[i][v];
    if (z > top - 0.5 * dx) lowest_top = std::min(lowest_top, z);
    if (top - z < 2.5 * dx) continue;  // below the top two layers
    const double rho_g = 1000.0 * 9.81;
    const double d = top + 0.5 * dx - z;
    r.pressure_error = std::max(r.pressure_error, std::abs(p.pressure[i] - rho_g * d) / (rho_g * d));
  }
  r.surface_spread = top - lowest_top;
  return r;
}

void check(int dim, double dx) {
  const double H = 0.5;
  const TankResult r = run_tank(dim, dx, H, 0.5, 2.0);
  const double speed_limit = 0.005 * std::sqrt(9.81 * H);
  std::printf("[hydrostatic tank %dD, dx=%.3f, t=2 s] pressure error %.4f (threshold 0.03); max speed %.2e m/s "
              "(threshold %.2e); surface spread %.2e m (threshold %.2e)\n",
              dim, dx, r.pressure_error, r.max_speed, speed_limit, r.surface_spread, 0.5 * dx);
  EXPECT_LT(r.pressure_error, 0.03);
  EXPECT_LT(r.max_speed, speed_limit);
  EXPECT_LT(r.surface_spread, 0.5 * dx);
}

// One step from rest, Δx = 0.05 m: the pressure below the top two layers within 3% of ρgd, d from the water's
// level H (half_spacing) or from the top row's centres (zero), and the speed after the step under 0.5% of √(gH).
void check_first_projection(int dim, scenarios::FreeSurfacePressure condition) {
  const double H = 0.5, dx = 0.05;
  scenarios::Scenario s = still_tank(dim, dx, H, 0.5, 1.0);
  s.solver.free_surface_pressure = condition;
  auto seed = geometry::seed_particles(s);
  sim::IsphSolver solver(tools::make_isph_config(s, seed));
  sim::Particles& p = seed.particles;
  sim::PhaseTimes times;
  const sim::StepReport r = solver.step(p, solver.stable_time_step(p), 1, times);
  const bool zero = condition == scenarios::FreeSurfacePressure::Zero;
  const double surface = zero ? H - 0.5 * dx : H;
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sim::Kind::Fluid) continue;
    const double d = surface - p.position[i][dim - 1];
    if (H - p.position[i][dim - 1] < 3.0 * dx) continue;  // below the top two layers
    const double exact = 1000.0 * 9.81 * d;
    worst = std::max(worst, std::abs(p.pressure[i] - exact) / exact);
  }
  const double speed_limit = 0.005 * std::sqrt(9.81 * H);
  std::printf("[first projection %dD, free_surface_pressure %s] max |p - rho g d|/(rho g d) = %.4f (threshold 0.03); "
              "max speed after the step %.2e m/s (threshold %.2e); PPE iterations %d\n", dim,
              zero ? "zero, d from the top row" : "half_spacing, d from the level", worst, r.max_speed, speed_limit,
              r.ppe_iterations);
  EXPECT_LT(worst, 0.03);
  EXPECT_LT(r.max_speed, speed_limit);
}

}  // namespace

TEST(HydrostaticProjection, TwoD) { check_first_projection(2, scenarios::FreeSurfacePressure::HalfSpacing); }
TEST(HydrostaticProjection, ThreeD) { check_first_projection(3, scenarios::FreeSurfacePressure::HalfSpacing); }
TEST(HydrostaticProjection, TwoDWithZeroAtTheSurfaceParticles) {
  check_first_projection(2, scenarios::FreeSurfacePressure::Zero);
}

TEST(HydrostaticTank, TwoDimensionsAfterTwoSeconds) { check(2, 0.025); }

// The same tank held for 14 s (what the Synolakis runup case waits before its wave reaches the beach), with the
// largest speed of any step. With shifting at constant strength (solver.shifting_scale: constant) it does not
// hold: 3.8e-3 m/s by 3 s, 0.36 m/s by 5 s, and a particle leaves the tank at 8.5 s (measured 2026-12-17).
TEST(HydrostaticTank, TwoDimensionsStaysStillForFourteenSeconds) {
  const double H = 0.5, dx = 0.025;
  const TankResult r = run_tank(2, dx, H, 0.5, 14.0);
  const double speed_limit = 0.005 * std::sqrt(9.81 * H);
  std::printf("[hydrostatic tank 2D, dx=%.3f, 14 s] largest speed over the run %.2e m/s (threshold %.2e); pressure "
              "error at the end %.4f (threshold 0.03); surface spread %.2e m (threshold %.2e)\n",
              dx, r.max_speed_any, speed_limit, r.pressure_error, r.surface_spread, 0.5 * dx);
  EXPECT_LT(r.max_speed_any, speed_limit);
  EXPECT_LT(r.pressure_error, 0.03);
  EXPECT_LT(r.surface_spread, 0.5 * dx);
}
TEST(HydrostaticTank, ThreeDimensionsCoarseAfterTwoSeconds) { check(3, 0.05); }
