// A tsunami bore over a real coast in 2D: scenarios/yokosuka/yokosuka_section_bore.yaml (the PLATEAU buildings of
// the Yokosuka scenario cut along local y = 127 m, a 1:50 sea bed, a 6 m bore released at t = 0), dx = 0.5 m,
// 12 s. It must run to its end, and no fluid particle may move faster than a dam break of the bore's full depth
// can make it: the front speed U + 2√(g h0) of Ritter's solution for water released at speed U = 4 m/s, h0 the
// bore's level above the deepest bed under it (11.0 m: 24.8 m/s). Without the collision of close pairs
// (solver.collision_distance: 0) it diverged at t = 7.4 s, single particles having been thrown out at 20–50 m/s
// from t = 3 s and 2100 m/s at the end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/simulation/isph/isph_solver.hpp"
#include "inundate/tools/solver_setup.hpp"

using namespace inundate;
namespace fs = std::filesystem;

TEST(CitySection, YokosukaBoreRunsTwelveSecondsWithinTheDamBreakSpeed) {
  const fs::path file = fs::path(INUNDATE_SOURCE_DIR) / "scenarios" / "yokosuka" / "yokosuka_section_bore.yaml";
  const scenarios::Scenario s = scenarios::load_scenario(file, {});
  auto seed = geometry::seed_particles(s);
  sim::IsphSolver solver(tools::make_isph_config(s, seed));
  sim::Particles& p = seed.particles;
  double deepest_bed = 1e300;  // the lowest wall particle under the bore's region (section x >= 470 m)
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sim::Kind::Wall && p.position[i].x >= 470.0 && p.position[i].x <= 600.0)
      deepest_bed = std::min(deepest_bed, p.position[i].y + 0.5 * s.dx);
  const double h0 = 6.0 - deepest_bed;
  const double released = 4.0;  // the bore's initial speed (m/s)
  const double limit = released + 2.0 * std::sqrt(9.81 * h0);
  sim::PhaseTimes times;
  double t = 0.0, fastest = 0.0, fastest_at = 0.0;
  std::int64_t step = 0, collided = 0;
  while (t < s.duration) {
    const sim::StepReport r = solver.step(p, solver.stable_time_step(p), step++, times);
    t += r.dt;
    if (r.max_speed > fastest) fastest = r.max_speed, fastest_at = t;
    collided = std::max(collided, r.collided);
  }
  std::printf("[Yokosuka section with the bore, dx = %.2f m, %.0f s, %lld steps] fastest fluid particle %.2f m/s at "
              "t = %.2f s (threshold U + 2 sqrt(g h0) = %.2f m/s, h0 = %.2f m); at most %lld particles in close-pair "
              "collisions in a step\n",
              s.dx, s.duration, static_cast<long long>(step), fastest, fastest_at, limit, h0,
              static_cast<long long>(collided));
  EXPECT_LT(fastest, limit);
}
