// Rigid debris bodies coupled to the ISPH fluid (debris issue, validations 5 and 6), 2D.
// 5. Buoyancy: a box of density 500 kg/m³ released in still water comes to rest with a draft of half its
//    height, within 5%.
// 6. Dam break carrying boxes at the seed's scale (50 mm bodies, Δx = 1/20 of the body = 2.5 mm): stable, no
//    penetration of walls or other bodies beyond 0.1Δx, and the total energy (fluid kinetic + potential + bodies)
//    never rises by more than the stated tolerance of the discrete energy measure.
// Both use the symmetric (momentum-conserving) pressure gradient: solver.kernel_gradient_correction: false
// (see README, "Debris bodies": the reaction of the corrected difference form is not the surface pressure force),
// and the collision of close fluid pairs, solver.collision_distance: 0.8, the setting for flows with debris (without
// it the dam break fails at CFL 0.2, a clump in the pit between the second box and the wall blowing up, and the
// floating box settles 5–6% high).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/simulation/bodies/fluid_coupling.hpp"
#include "inundate/simulation/isph/isph_solver.hpp"
#include "inundate/tools/debris_setup.hpp"
#include "inundate/tools/solver_setup.hpp"

using namespace inundate;

namespace {

// A tank open at the top with its inner cavity from the origin to `max` (2D: x, y up; 3D: z up), and water in it.
scenarios::SceneNode tank_node(scenarios::Vec max, int dimension) {
  scenarios::SceneNode tank;
  tank.type = scenarios::NodeType::Box;
  tank.box.min = {0, 0, 0};
  tank.box.max = max;
  tank.box.hollow = true;
  tank.box.open_faces = {dimension == 3 ? "zmax" : "ymax"};
  return tank;
}
scenarios::SceneNode water_node(scenarios::Vec min, scenarios::Vec max) {
  scenarios::SceneNode water;
  water.type = scenarios::NodeType::Water;
  water.water.min = min;
  water.water.max = max;
  return water;
}
scenarios::SceneNode box_body(const std::string& name, scenarios::Vec lo, scenarios::Vec hi, double density) {
  scenarios::SceneNode b;
  b.type = scenarios::NodeType::Debris;
  b.name = name;
  b.debris.shape = scenarios::DebrisShape::Box;
  b.debris.min = lo;
  b.debris.max = hi;
  b.debris.density = density;
  return b;
}
scenarios::Scenario base_2d(double dx, double duration) {
  scenarios::Scenario s;
  s.name = "eti_coupling";
  s.dimension = 2;
  s.dx = dx;
  s.duration = duration;
  s.gravity = {0, -9.81, 0};
  s.solver.kernel_gradient_correction = false;
  s.solver.collision_distance = 0.8;
  return s;
}

// Σ_fluid m (½|u|² − g·x) + the bodies' kinetic and potential energy (J per metre).
double total_energy(const sim::Particles& p, const sim::BodySystem& bodies, double mass, const sim::Vec3& g) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sim::Kind::Fluid) e += mass * (0.5 * norm2(p.velocity[i]) - dot(g, p.position[i]));
  return e + bodies.mechanical_energy();
}

// Deepest penetration of any body into the statics or another body now (m; ≤ 0: none).
double deepest_penetration(const sim::BodySystem& bodies, const std::vector<const sim::StaticDistance*>& statics) {
  double deepest = -1e300;
  const auto& B = bodies.bodies();
  for (std::size_t a = 0; a < B.size(); ++a)
    for (const sim::Vec3& local : B[a].samples) {
      const sim::Vec3 x = B[a].to_world(local);
      for (const auto* s : statics) deepest = std::max(deepest, -s->signed_distance(x));
      for (std::size_t b = 0; b < B.size(); ++b)
        if (b != a) deepest = std::max(deepest, -B[b].shape->signed_distance(B[b].to_body(x)));
    }
  return deepest;
}

// Runs one coupled step; on a SimulationFailure prints the first offending particles (kind, position,
// velocity, pressure) and rethrows.
sim::CoupledStepReport step_or_explain(sim::IsphSolver& solver, sim::Particles& p, tools::DebrisSetup& debris, double dt,
                                       std::int64_t step, sim::PhaseTimes& times, double t) {
  try {
    return sim::coupled_step(solver, p, *debris.system, debris.frames, debris.statics, debris.added_mass, debris.drag, dt, step, times);
  } catch (const sim::SimulationFailure& f) {
    std::printf("failure at t = %.4f s, step %lld: %s\n", t, static_cast<long long>(step), f.what());
    for (std::size_t k = 0; k < f.offending().size() && k < 3; ++k) {
      const std::size_t i = f.offending()[k];
      std::printf("  particle %zu kind %d at (%.4f, %.4f) u (%.3f, %.3f) p %.1f\n", i, static_cast<int>(p.kind[i]),
                  p.position[i].x, p.position[i].y, p.velocity[i].x, p.velocity[i].y, p.pressure[i]);
    }
    for (const auto& b : debris.system->bodies())
      std::printf("  body at (%.4f, %.4f) v (%.3f, %.3f) ω %.3f\n", b.position.x, b.position.y, b.velocity.x,
                  b.velocity.y, b.angular_velocity.z);
    throw;
  }
}

}  // namespace

// Box 100 mm × 50 mm (width × height; a flat box is upright-stable at half density, a square one is not),
// density 500, released with a draft of 15 mm (30% of its height) in a tank 0.3 m wide with 0.1 m of water;
// Δx = 5 mm (the body's height / 10) so that the test runs in seconds on two shared cores; 4 s, the draft and the
// speed taken over the last second.
TEST(eti_buoyancy, BoxOfDensity500FloatsAtHalfItsHeight) {
  const auto t0 = std::chrono::steady_clock::now();
  const double dx = 5e-3, W = 0.3, H = 0.1, bw = 0.1, bh = 0.05, draft0 = 0.015, rho_b = 500.0;
  scenarios::Scenario s = base_2d(dx, 4.0);
  s.scene = {tank_node({W, 0.25, 0}, 2), water_node({0, 0, 0}, {W, H, 0}),
             box_body("float", {0.5 * (W - bw), H - draft0, 0}, {0.5 * (W + bw), H - draft0 + bh, 0}, rho_b)};
  auto seed = geometry::seed_particles(s);
  sim::Particles& p = seed.particles;
  sim::IsphSolver solver(tools::make_isph_config(s, seed));
  tools::DebrisSetup debris = tools::make_debris_setup(s, p);
  ASSERT_EQ(debris.system->bodies().size(), 1u);
  sim::update_body_particles(debris.system->bodies(), debris.frames, p);
  sim::PhaseTimes times;
  double t = 0.0, draft_sum = 0.0, speed_max_late = 0.0, angle_max = 0.0;
  int samples = 0;
  std::int64_t step = 0;
  const double average_from = 3.0;  // the last second: the heave decays from ±3 mm at 0.5 s to ±0.4 mm at 2.5 s
  while (t < s.duration) {
    const double dt = sim::coupled_time_step(solver, p);
    const sim::CoupledStepReport r = step_or_explain(solver, p, debris, dt, step++, times, t);
    t += r.fluid.dt;
    const sim::RigidBody& b = debris.system->bodies()[0];
    if (std::floor(t / 0.1) > std::floor((t - r.fluid.dt) / 0.1))
      std::printf("  t = %.2f s: body bottom %.4f m, v_y %.4f m/s, fluid force y %.3f N/m (weight %.3f N/m)\n", t,
                  b.position.y - 0.5 * bh, b.velocity.y, r.loads.force[0].y, b.mass * 9.81);
    angle_max = std::max(angle_max, std::abs(2.0 * std::atan2(b.orientation.z, b.orientation.w)));
    if (t >= average_from) {
      // Still-water level away from the body: the top fluid particle of the columns within 0.06 m of the
      // walls, plus Δx/2 (the free surface lies half a spacing above the top row).
      double level_sum = 0.0;
      int columns = 0;
      for (double xc = 0.5 * dx; xc < W; xc += dx) {
        if (xc > 0.06 && xc < W - 0.06) continue;
        double top = -1e300;
        for (std::size_t i = 0; i < p.size(); ++i)
          if (p.kind[i] == sim::Kind::Fluid && std::abs(p.position[i].x - xc) < 0.5 * dx) top = std::max(top, p.position[i].y);
        if (top > -1e299) level_sum += top + 0.5 * dx, ++columns;
      }
      const double level = level_sum / columns;
      draft_sum += level - (b.position.y - 0.5 * bh);
      ++samples;
      speed_max_late = std::max(speed_max_late, std::abs(b.velocity.y));
    }
  }
  const double draft = draft_sum / samples;
  const double error = std::abs(draft / (0.5 * bh) - 1.0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("eti_buoyancy: draft %.4f m (mean over t = %.1f–%.1f s), expected %.4f m (ρ_b/ρ h): error %.2f%% "
              "(threshold 5%%); |v_y| max over that window %.4f m/s; max tilt %.3f rad; %lld steps, %.0f s\n",
              draft, average_from, s.duration, 0.5 * bh, 100.0 * error, speed_max_late, angle_max,
              static_cast<long long>(step), seconds);
  EXPECT_LT(error, 0.05);
  EXPECT_LT(speed_max_late, 0.01);  // at rest: slower than 1 cm/s (the initial release is at ~0.05 m/s)
}

namespace {

// Runs a dam break carrying boxes to its duration and checks validation 6: no penetration beyond 0.1 Δx, the total
// energy never above its lowest earlier value by more than 1% of `released` (the energy the column can release),
// and the first box carried at least 20 mm.
void dam_break_with_boxes(const scenarios::Scenario& s, double released, const char* label) {
  const auto t0 = std::chrono::steady_clock::now();
  const double dx = s.dx;
  auto seed = geometry::seed_particles(s);
  sim::Particles& p = seed.particles;
  sim::IsphSolver solver(tools::make_isph_config(s, seed));
  tools::DebrisSetup debris = tools::make_debris_setup(s, p);
  ASSERT_EQ(debris.system->bodies().size(), 2u);
  sim::update_body_particles(debris.system->bodies(), debris.frames, p);
  const double m = s.fluid.density * std::pow(dx, s.dimension);
  const sim::Vec3 g{s.gravity[0], s.gravity[1], s.gravity[2]};
  const double e0 = total_energy(p, *debris.system, m, g);
  double lowest = e0, rise_max = 0.0, rise_time = 0.0, penetration_max = -1e300;
  const sim::Vec3 start = debris.system->bodies()[0].position;
  sim::PhaseTimes times;
  double t = 0.0;
  std::int64_t step = 0;
  while (t < s.duration) {
    const double dt = sim::coupled_time_step(solver, p);
    const sim::CoupledStepReport r = step_or_explain(solver, p, debris, dt, step++, times, t);
    t += r.fluid.dt;
    const double e = total_energy(p, *debris.system, m, g);
    if (e - lowest > rise_max) rise_max = e - lowest, rise_time = t;
    lowest = std::min(lowest, e);
    penetration_max = std::max(penetration_max, deepest_penetration(*debris.system, debris.statics));
    if (std::floor(t / 0.1) > std::floor((t - r.fluid.dt) / 0.1)) {
      const sim::Vec3 a = debris.system->bodies()[0].position;
      std::printf("  t = %.2f s: E - E0 %.4g J%s, rise max %.3g, penetration max %.3g dx, body a at (%.3f, %.3f, %.3f)\n",
                  t, e - e0, s.dimension == 2 ? "/m" : "", rise_max, penetration_max / dx, a.x, a.y, a.z);
    }
  }
  const double moved = norm(debris.system->bodies()[0].position - start);
  const double e1 = total_energy(p, *debris.system, m, g);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double tolerance = 0.01 * released;
  const char* unit = s.dimension == 2 ? "J/m" : "J";
  std::printf("%s: penetration max %.3g m = %.3f dx (threshold 0.1 dx); energy rise max %.4g %s at t = %.3f s "
              "= %.3f%% of the releasable %.4g %s (tolerance 1%%); E0 %.4g, E_end %.4g %s; body a moved %.3f m; "
              "%zu particles, %lld steps, %.0f s\n",
              label, penetration_max, penetration_max / dx, rise_max, unit, rise_time, 100.0 * rise_max / released,
              released, unit, e0, e1, unit, moved, p.size(), static_cast<long long>(step), seconds);
  EXPECT_LT(penetration_max, 0.1 * dx);
  EXPECT_LT(rise_max, tolerance);
  EXPECT_GT(moved, 0.02);  // the flow carried the body (not a test that cannot fail)
}

}  // namespace

// Dam break carrying boxes: tank 0.3 m × 0.2 m, water column 0.08 m × 0.08 m at the left, two boxes 50 × 25 mm
// (density 800) on the floor downstream, Δx = 2.5 mm (the body's length / 20, the seed's scale); 0.5 s (the front
// reaches the boxes, pushes them into each other and against the right wall).
TEST(eti_dam_break, TwoBoxesCarriedStableNoPenetrationEnergyNeverRises) {
  const double dx = 2.5e-3, W = 0.3, Hc = 0.08, Lc = 0.08;
  scenarios::Scenario s = base_2d(dx, 0.5);
  s.scene = {tank_node({W, 0.2, 0}, 2), water_node({0, 0, 0}, {Lc, Hc, 0}),
             box_body("a", {0.14, 0, 0}, {0.19, 0.025, 0}, 800.0),
             box_body("b", {0.21, 0, 0}, {0.26, 0.025, 0}, 800.0)};
  // Energy scale: the potential energy the column can release, ρ g Lc Hc²/2 (J per metre).
  dam_break_with_boxes(s, s.fluid.density * 9.81 * Lc * Hc * Hc * 0.5, "eti_dam_break 2D");
}

// The same in 3D (z up): the tank 75 mm wide, the boxes 50 × 50 × 25 mm in its middle, 12.5 mm from each side wall.
TEST(eti_dam_break, ThreeDimensionalTwoBoxesCarriedStableNoPenetrationEnergyNeverRises) {
  const double dx = 2.5e-3, W = 0.3, B = 0.075, Hc = 0.08, Lc = 0.08;
  scenarios::Scenario s = base_2d(dx, 0.5);
  s.dimension = 3;
  s.gravity = {0, 0, -9.81};
  const double y0 = 0.5 * (B - 0.05), y1 = 0.5 * (B + 0.05);
  s.scene = {tank_node({W, B, 0.2}, 3), water_node({0, 0, 0}, {Lc, B, Hc}), box_body("a", {0.14, y0, 0}, {0.19, y1, 0.025}, 800.0),
             box_body("b", {0.21, y0, 0}, {0.26, y1, 0.025}, 800.0)};
  // ρ g B Lc Hc²/2 (J).
  dam_break_with_boxes(s, s.fluid.density * 9.81 * B * Lc * Hc * Hc * 0.5, "eti_dam_break 3D");
}
