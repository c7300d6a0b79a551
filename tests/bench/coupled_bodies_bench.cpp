// The share of a coupled fluid–body step spent on the bodies (issue 5, benchmark): a 2D tank of still water
// holding N neutrally buoyant boxes (10, 100, 1000) in a grid, at the same particle count for every N; a few
// coupled steps each, for resolved and for drag-coupled (sub-resolution) boxes, timed as the fluid step (IsphSolver::step, with the constraint that keeps fluid out of
// the bodies) and the body part (PhaseTimes::bodies: fluid loads, added mass, ETI contacts, body particles moved). Prints figures;
// not a test. Usage: bench_coupled_bodies [steps per case, default 5]
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/simulation/bodies/fluid_coupling.hpp"
#include "inundate/simulation/isph/isph_solver.hpp"
#include "inundate/tools/debris_setup.hpp"
#include "inundate/tools/solver_setup.hpp"

using namespace inundate;
using Clock = std::chrono::steady_clock;

namespace {

scenarios::SceneNode node(scenarios::NodeType type) {
  scenarios::SceneNode n;
  n.type = type;
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 5;
  const double dx = 0.005, W = 2.0, H = 1.0, b = 0.03;  // boxes 30 × 15 mm (6 × 3 particles), on a 50 mm grid
  std::printf("coupled step, 2D tank %.1f x %.1f m of water, dx = %.3f m, boxes %.0f x %.0f mm (density 1000), "
              "%d steps per case, %d threads\n", W, H, dx, 1000 * b, 500 * b, steps, omp_get_max_threads());
  std::printf("%9s %6s %10s %10s %14s %14s %8s\n", "coupling", "bodies", "particles", "body prt", "fluid step", "bodies",
              "share");
  // Resolved: body particles, moving walls of the fluid. Drag: the same boxes as sub-resolution bodies, moved by
  // the local flow (no particles; the fluid step is that of the tank alone).
  for (const auto coupling : {scenarios::DebrisCoupling::Resolved, scenarios::DebrisCoupling::Drag})
  for (const int count : {10, 100, 1000}) {
    scenarios::Scenario s;
    s.name = "bench_coupled";
    s.dimension = 2;
    s.dx = dx;
    s.duration = 1.0;
    s.gravity = {0, -9.81, 0};
    s.solver.kernel_gradient_correction = false;
    scenarios::SceneNode tank = node(scenarios::NodeType::Box);
    tank.box.min = {0, 0, 0};
    tank.box.max = {W, H + 0.1, 0};
    tank.box.hollow = true;
    tank.box.open_faces = {"ymax"};
    scenarios::SceneNode water = node(scenarios::NodeType::Water);
    water.water.min = {0, 0, 0};
    water.water.max = {W, H, 0};
    s.scene = {tank, water};
    const int columns = 38;  // 38 × 27 grid cells of 50 mm hold 1000 boxes
    for (int k = 0; k < count; ++k) {
      scenarios::SceneNode d = node(scenarios::NodeType::Debris);
      d.name = "box" + std::to_string(k);
      const double x0 = 0.05 + 0.05 * (k % columns), y0 = 0.05 + 0.035 * (k / columns);
      d.debris.min = {x0, y0, 0};
      d.debris.max = {x0 + b, y0 + 0.5 * b, 0};
      d.debris.density = 1000.0;
      d.debris.coupling = coupling;
      s.scene.push_back(d);
    }
    geometry::SeedResult seed = geometry::seed_particles(s);
    sim::Particles& p = seed.particles;
    tools::DebrisSetup debris = tools::make_debris_setup(s, p);
    sim::update_body_particles(debris.system->bodies(), debris.frames, p);
    sim::IsphSolver solver(tools::make_isph_config(s, seed));
    sim::PhaseTimes times;
    double total = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double dt = sim::coupled_time_step(solver, p);
      const auto t0 = Clock::now();
      sim::coupled_step(solver, p, *debris.system, debris.frames, debris.statics, debris.added_mass, debris.drag, dt, k, times);
      total += std::chrono::duration<double>(Clock::now() - t0).count();
    }
    // times.bodies: the body part of coupled_step; the rest is the fluid step (its constraint that keeps fluid
    // out of the bodies included).
    std::printf("%9s %6d %10zu %10zu %11.1f ms %11.1f ms %7.1f%%\n",
                coupling == scenarios::DebrisCoupling::Drag ? "drag" : "resolved", count, p.size(), p.count(sim::Kind::Body),
                1e3 * (total - times.bodies) / steps, 1e3 * times.bodies / steps, 100.0 * times.bodies / total);
  }
  return 0;
}
