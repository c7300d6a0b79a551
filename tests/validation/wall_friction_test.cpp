// Bed friction by the log law (solver.wall_friction: log_law): a layer of water 5 cm deep sliding at 1 m/s over a
// smooth floor, one step. The floor's drag on the layer, from the change of the layer's momentum against the same
// step without friction and without viscosity (no drag at all), must be the wall shear stress of the log law at the first row (y = Δx/2, the first
// row's speed) over the wetted length, ρ u*² L, within 5%: the band of thickness Δx carries the stress.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/simulation/isph/isph_solver.hpp"
#include "inundate/simulation/isph/wall_function.hpp"
#include "inundate/tools/solver_setup.hpp"

using namespace inundate;

namespace {

constexpr double kDx = 0.005, kLength = 1.0, kSpeed = 1.0;

// x-momentum change of the fluid (per metre of thickness) over one step of length dt; without friction also
// without viscosity, so that nothing else takes momentum from the layer.
double momentum_change(bool friction, double dt) {
  const std::string yaml = std::string(R"(name: sliding_layer
dimension: 2
dx: 0.005
duration: 1
fluid: {kinematic_viscosity: )") + (friction ? "1.0e-6" : "0") + R"(}
solver: {wall_friction: )" + std::string(friction ? "log_law" : "none") + R"(}
scene:
  - {type: box, name: floor, min: [-0.2, -0.03], max: [1.2, 0]}
  - {type: water, name: layer, min: [0, 0], max: [1.0, 0.05], velocity: [1.0, 0]}
)";
  const scenarios::Scenario s = scenarios::parse_scenario(yaml, "sliding_layer.yaml");
  auto seed = geometry::seed_particles(s);
  sim::Particles& p = seed.particles;
  sim::IsphSolver solver(tools::make_isph_config(s, seed));
  double before = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sim::Kind::Fluid) before += p.velocity[i].x;
  sim::PhaseTimes times;
  solver.step(p, dt, 1, times);
  double after = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sim::Kind::Fluid) after += p.velocity[i].x;
  return 1000.0 * kDx * kDx * (after - before);
}

}  // namespace

TEST(WallFriction, OneStepDragIsTheLogLawStressOverTheWettedLength) {
  const double dt = 2e-4;
  const double drag = -(momentum_change(true, dt) - momentum_change(false, dt)) / dt;  // N/m
  const double us = sim::isph::log_law_friction_velocity(kSpeed, 0.5 * kDx, 1e-6, 0.0);
  const double expected = 1000.0 * us * us * kLength;
  const double error = std::abs(drag - expected) / expected;
  std::printf("[wall friction, smooth floor, 1 m/s at y = dx/2] drag %.4f N/m vs rho u*^2 L = %.4f N/m (u* = %.4f m/s): "
              "error %.4f (threshold 0.05)\n", drag, expected, us, error);
  EXPECT_LT(error, 0.05);
}
