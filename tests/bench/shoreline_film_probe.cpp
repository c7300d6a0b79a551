// Diagnostic (not a test): how the single particle layer at a shoreline couples along the slope.
//
// Still water 0.15 m deep over a 1:10 slope, Δx = 0.01 m (StillWaterOverASlope). Where the water is one particle
// thick, every particle is on the free surface (p = 0) with the slope's wall particles below it. The probe
// moves one of those particles along the slope by ±δs, takes one solver step from rest, and prints the
// along-slope accelerations of it and its neighbours: a_k = Σ K_kj s_j. A coupling with K_{j+1,j} = −K_{j−1,j}
// (antisymmetric) has no potential energy; for F_i = c (s_{i−1} − s_{i+1}) + k s_i the modes s ∝ e^{iθi} grow
// at Im √(−k + 2ic sin θ), largest at θ = π/2. Then it runs the case for `seconds` (argument 1, default 4) and
// prints the largest speed and where it is every `report` seconds (argument 2, default 0.5), whose growth rate
// can be compared with the prediction (it also holds
// the other shoreline disturbances of README "The shoreline", so it grows faster and sooner than the film mode alone).
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/simulation/isph/isph_solver.hpp"
#include "inundate/tools/solver_setup.hpp"
#include "../validation/still_slope_scene.hpp"

using namespace inundate;

namespace {

std::size_t index_of(const sim::Particles& p, std::int64_t id) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.id[i] == id) return i;
  return p.size();
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 4.0;
  const scenarios::Scenario s = testing::still_slope_scene(1.0);
  const geometry::SeedResult seed = geometry::seed_particles(s);
  const double tx = 1 / std::sqrt(1.01), ty = 0.1 / std::sqrt(1.01);  // along the slope, upwards

  // The single layer: top-row fluid particles (y = 0.145) with no fluid particle one spacing below them.
  const sim::Particles& p0 = seed.particles;
  std::vector<std::int64_t> layer;  // ids, by x
  std::vector<double> layer_x;
  for (std::size_t i = 0; i < p0.size(); ++i) {
    if (p0.kind[i] != sim::Kind::Fluid || std::abs(p0.position[i].y - 0.145) > 1e-6) continue;
    bool below = false;
    for (std::size_t j = 0; j < p0.size(); ++j)
      below = below || (p0.kind[j] == sim::Kind::Fluid && std::abs(p0.position[j].x - p0.position[i].x) < 1e-6 &&
                        std::abs(p0.position[j].y - 0.135) < 1e-6);
    if (below) continue;
    std::size_t k = 0;
    while (k < layer_x.size() && layer_x[k] < p0.position[i].x) ++k;
    layer.insert(layer.begin() + static_cast<std::ptrdiff_t>(k), p0.id[i]);
    layer_x.insert(layer_x.begin() + static_cast<std::ptrdiff_t>(k), p0.position[i].x);
  }
  std::printf("single layer: %zu particles from x = %.3f to %.3f m\n", layer.size(), layer_x.front(), layer_x.back());
  if (layer.size() < 5) return 1;

  const std::size_t mid = layer.size() / 2;
  const double ds = 1e-4, dt = 1e-3;
  double a[2][3];  // [+ds, -ds][left neighbour, itself, right neighbour]
  for (int sign = 0; sign < 2; ++sign) {
    sim::IsphSolver solver(tools::make_isph_config(s, seed));
    sim::Particles p = seed.particles;
    const std::size_t k = index_of(p, layer[mid]);
    const double d = sign == 0 ? ds : -ds;
    p.position[k].x += d * tx;
    p.position[k].y += d * ty;
    sim::PhaseTimes times;
    solver.step(p, dt, 1, times);
    for (int n = -1; n <= 1; ++n) {
      const std::size_t q = index_of(p, layer[mid + n]);
      a[sign][n + 1] = (p.velocity[q].x * tx + p.velocity[q].y * ty) / dt;
    }
  }
  // Linear parts (odd in ds), per metre of displacement.
  const double k_left = (a[0][0] - a[1][0]) / (2 * ds), k_self = (a[0][1] - a[1][1]) / (2 * ds),
               k_right = (a[0][2] - a[1][2]) / (2 * ds);
  std::printf("moving particle %lld (x = %.3f m) along the slope: d(accel)/ds of its lower neighbour %+.2f, itself "
              "%+.2f, its upper neighbour %+.2f (1/s^2)\n",
              static_cast<long long>(layer[mid]), layer_x[mid], k_left, k_self, k_right);
  const double c = 0.5 * (k_right - k_left);  // antisymmetric part
  const std::complex<double> w = std::sqrt(std::complex<double>(-k_self, 2 * c));
  std::printf("antisymmetric coupling c = %.2f 1/s^2, symmetric part %.2f: predicted growth of the fastest mode "
              "%.2f 1/s\n", c, 0.5 * (k_right + k_left), std::abs(w.imag()));

  sim::IsphSolver solver(tools::make_isph_config(s, seed));
  sim::Particles p = seed.particles;
  sim::PhaseTimes times;
  const double report = argc > 2 ? std::atof(argv[2]) : 0.5;  // seconds between the speed reports
  double t = 0.0, next = report;
  std::int64_t step = 0;
  double previous = 0.0;
  std::fflush(stdout);
  while (t < seconds) {
    try {
      t += solver.step(p, solver.stable_time_step(p), step++, times).dt;
    } catch (const std::exception& e) {
      std::printf("t = %.2f s: the run failed: %s\n", t, e.what());
      return 0;
    }
    if (t >= next) {
      double umax = 0.0;
      std::size_t fastest = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == sim::Kind::Fluid && sim::norm(p.velocity[i]) > umax) umax = sim::norm(p.velocity[i]), fastest = i;
      std::printf("t = %.2f s: largest speed %.2e m/s at (%.3f, %.3f)%s", t, umax, p.position[fastest].x,
                  p.position[fastest].y, previous > 0 ? "" : "\n");
      if (previous > 0) std::printf(" (growth %.2f 1/s since the last report)\n", std::log(umax / previous) / report);
      previous = umax;
      next += report;
      std::fflush(stdout);
    }
  }
  return 0;
}
