#include "inundate/tools/bench.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "inundate/geometry/seed_particles.hpp"
#include "process_memory.hpp"
#include "inundate/simulation/isph/isph_solver.hpp"
#include "inundate/tools/solver_setup.hpp"
#include "inundate/tools/usable_cpus.hpp"

namespace inundate::tools {
namespace {

// A 3D dam break: tank 4 × 1 × 1.2 (in units of the column height a), water column a × 1 × 2a... scaled so
// that the total particle count is about `target`.
scenarios::Scenario dam_break_3d(long target) {
  scenarios::Scenario s;
  s.name = "bench_dam_break_3d";
  s.dimension = 3;
  s.duration = 1.0;
  s.gravity = {0, 0, -9.81};
  // Particles ≈ fluid (1 × 0.5 × 0.6 = 0.3) + walls (3 layers over the tank's 2×0.5 + 2×(2+0.5)×0.8 faces).
  // Solve for dx with both terms: fluid/dx³ + 3·walls/dx² ≈ target (walls area ≈ 4.6 m²).
  double dx = std::cbrt(0.3 / static_cast<double>(target));
  for (int it = 0; it < 30; ++it) dx = std::cbrt((0.3 + 3.0 * 4.6 * dx) / static_cast<double>(target));
  s.dx = dx;
  scenarios::SceneNode tank;
  tank.type = scenarios::NodeType::Box;
  tank.box.min = {0, 0, 0};
  tank.box.max = {2.0, 0.5, 0.8};
  tank.box.hollow = true;
  tank.box.open_faces = {"zmax"};
  scenarios::SceneNode water;
  water.type = scenarios::NodeType::Water;
  water.water.min = {0, 0, 0};
  water.water.max = {1.0, 0.5, 0.6};
  s.scene = {tank, water};
  return s;
}

}  // namespace

int run_bench(const BenchOptions& o) {
  omp_set_num_threads(o.threads > 0 ? o.threads : default_threads());
  std::printf("inundate bench: 3D dam break, %d steps per size, %d threads, pressure solver %s\n", o.steps,
              omp_get_max_threads(), o.pressure_solver.c_str());
  std::printf("%10s %8s %9s %10s %10s %10s %10s %10s %8s %12s %10s\n", "particles", "dx[mm]", "first[s]", "step[s]",
              "neigh[s]", "ppe_asm[s]", "ppe_sol[s]", "other[s]", "ppe_it", "pairs/s", "B/particle");
  for (long target : o.particles) {
    const scenarios::Scenario s = dam_break_3d(target);
    geometry::SeedResult seed = geometry::seed_particles(s);
    const sim::PressureSolverType type = o.pressure_solver == "bicgstab"        ? sim::PressureSolverType::BiCGStabJacobi
                                         : o.pressure_solver == "bicgstab-ilut" ? sim::PressureSolverType::BiCGStabIlu
                                         : o.pressure_solver == "cg-two-level" ? sim::PressureSolverType::TwoLevelConjugateGradient
                                                                                : sim::PressureSolverType::ConjugateGradientJacobi;
    sim::IsphSolver solver(make_isph_config(s, seed), sim::make_pressure_solver(type));
    sim::Particles& p = seed.particles;
    sim::PhaseTimes times;
    double iterations = 0.0, pairs = 0.0;
    // The first step is timed on its own: it touches every work array's pages for the first time, counts the
    // neighbour pairs before it lists them and reorders the particles, which later steps do not (or every 20th).
    const auto t_first = std::chrono::steady_clock::now();
    {
      sim::PhaseTimes first_times;
      solver.step(p, solver.stable_time_step(p), 0, first_times);
    }
    const double first = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_first).count();
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 1; k <= o.steps; ++k) {
      const sim::StepReport r = solver.step(p, solver.stable_time_step(p), k, times);
      iterations += r.ppe_iterations;
      pairs += static_cast<double>(solver.neighbours().pairs());
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double n = static_cast<double>(p.size()), steps = o.steps;
    std::printf("%10.0f %8.2f %9.3f %10.3f %10.3f %10.3f %10.3f %10.3f %8.1f %12.3e %10.0f\n", n, s.dx * 1e3, first, wall / steps,
                times.neighbours / steps, times.ppe_assembly / steps, times.ppe_solve / steps, times.other / steps,
                iterations / steps, pairs / times.neighbours, peak_rss_bytes() / n);
    std::fflush(stdout);
  }
  std::printf("first = the first step (first touch of every array, pairs counted, particles reordered); the\n"
              "columns after it are the means over the steps after the first;\n"
              "step = whole ISPH step; pairs/s = neighbour pairs found per second of neighbour search;\n"
              "B/particle = peak resident memory of the process / particles of that size (peak so far).\n");
  return 0;
}

}  // namespace inundate::tools
