// The first pressure projection of water at rest in a tank must give the hydrostatic pressure:
// p = ρ g d with d the depth below the Dirichlet (p = 0) row of free-surface particles.
// This checks the PPE, its free-surface condition and the wall boundary rows together, in 2D and 3D.
// (The 2 s hydrostatic run of the foundation issue is reported by tests/validation/report, not asserted.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "inundate/simulation/isph/isph_solver.hpp"
#include "inundate/tools/solver_setup.hpp"

using namespace inundate;

namespace {
void check_projection(int dim) {
  scenarios::Scenario s;
  s.name = "hydrostatic";
  s.dimension = dim;
  s.dx = 0.05;
  s.duration = 1.0;
  s.gravity = dim == 2 ? scenarios::Vec{0, -9.81, 0} : scenarios::Vec{0, 0, -9.81};
  const double H = 0.5, W = 0.5;
  const int v = dim - 1;
  scenarios::SceneNode tank;
  tank.type = scenarios::NodeType::Box;
  tank.box.min = {0, 0, 0};
  tank.box.max = {W, dim == 2 ? 0.6 : W, dim == 3 ? 0.6 : 0};
  tank.box.hollow = true;
  tank.box.open_faces = {dim == 2 ? "ymax" : "zmax"};
  scenarios::SceneNode water;
  water.type = scenarios::NodeType::Water;
  water.water.min = {0, 0, 0};
  water.water.max = {W, dim == 2 ? H : W, dim == 3 ? H : 0};
  s.scene = {tank, water};
  auto seed = geometry::seed_particles(s);
  sim::IsphSolver solver(tools::make_isph_config(s, seed));
  sim::Particles& p = seed.particles;
  sim::PhaseTimes times;
  const sim::StepReport r = solver.step(p, solver.stable_time_step(p), 1, times);
  const double surface = H - 0.5 * s.dx;  // centre of the top particle row, where p = 0 is imposed
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sim::Kind::Fluid) continue;
    const double d = surface - p.position[i][v];
    if (d < 2.5 * s.dx) continue;  // below the top two layers
    const double exact = 1000.0 * 9.81 * d;
    worst = std::max(worst, std::abs(p.pressure[i] - exact) / exact);
  }
  const double threshold = 0.03, speed_limit = 0.005 * std::sqrt(9.81 * H);
  std::printf("[hydrostatic projection %dD] max |p - rho g d|/(rho g d) = %.4f (threshold %.2f); "
              "max speed after the step %.2e m/s (threshold %.2e); PPE iterations %d\n",
              dim, worst, threshold, r.max_speed, speed_limit, r.ppe_iterations);
  EXPECT_LT(worst, threshold);
  EXPECT_LT(r.max_speed, speed_limit);
}
}  // namespace

TEST(HydrostaticProjection, TwoD) { check_projection(2); }
TEST(HydrostaticProjection, ThreeD) { check_projection(3); }
