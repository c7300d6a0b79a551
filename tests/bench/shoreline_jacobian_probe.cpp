// Diagnostic (not a test): the growth rates of still water over a slope, from the Jacobian of one solver step.
//
// Still water 0.15 m deep over a 1:10 slope, Δx = 0.01 m (StillWaterOverASlope). The probe takes the fluid
// particles in a window, perturbs each of their positions and velocities by ±ε in turn, takes one step of fixed
// Δt from rest (the other particles are held as they are) and so builds the step map's Jacobian J for the window.
// An eigenvalue λ of J with |λ| > 1 is a mode that grows at ln|λ|/Δt (1/s), oscillating at arg(λ)/Δt. The largest
// six are printed with the particles that carry each mode. Run it on a window where a time-domain run first
// moves (README, "The shoreline").
//
// Arguments (all optional): hydrostatic_surface (0/1, default 1), x0 x1 (m, default 1.20 1.40), y0 y1 (m,
// default 0.12 1), numerical_viscosity (m²/s, default 0), then in any order "stiffness" to print the window's
// along-slope stiffness matrix K_ab = ∂(along-slope acceleration of a)/∂(along-slope displacement of b) as well, and
// "thin_layers" to set solver.thin_layers (with hydrostatic_surface).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/simulation/isph/isph_solver.hpp"
#include "inundate/tools/solver_setup.hpp"
#include "../validation/still_slope_scene.hpp"

using namespace inundate;

namespace {

double arg_or(int argc, char** argv, int k, double fallback) { return argc > k ? std::atof(argv[k]) : fallback; }

}  // namespace

int main(int argc, char** argv) {
  const bool hydrostatic = arg_or(argc, argv, 1, 1) != 0;
  const double x0 = arg_or(argc, argv, 2, 1.20), x1 = arg_or(argc, argv, 3, 1.40);
  const double y0 = arg_or(argc, argv, 4, 0.12), y1 = arg_or(argc, argv, 5, 1.0);
  const double nu_num = arg_or(argc, argv, 6, 0.0);
  bool stiffness = false, thin_layers = false;
  for (int k = 7; k < argc; ++k) {
    stiffness = stiffness || std::strcmp(argv[k], "stiffness") == 0;
    thin_layers = thin_layers || std::strcmp(argv[k], "thin_layers") == 0;
  }

  const scenarios::Scenario s = testing::still_slope_scene(1.0);
  const geometry::SeedResult seed = geometry::seed_particles(s);
  sim::IsphConfig config = tools::make_isph_config(s, seed);
  config.hydrostatic_surface = hydrostatic;
  config.numerical_viscosity = nu_num;
  config.thin_layers = thin_layers && hydrostatic;
  config.ppe_tolerance = 1e-13;  // the perturbations are 1e-7: the solve's error must stay far below them
  const double dt = 1.5e-3, eps = 1e-7;

  const sim::Particles& p0 = seed.particles;
  std::vector<std::size_t> window;
  for (std::size_t i = 0; i < p0.size(); ++i)
    if (p0.kind[i] == sim::Kind::Fluid && p0.position[i].x > x0 && p0.position[i].x < x1 && p0.position[i].y > y0 &&
        p0.position[i].y < y1)
      window.push_back(i);
  const int M = static_cast<int>(window.size()), D = 4 * M;
  std::printf("%d fluid particles in x = %.3f..%.3f m, y = %.3f..%.3f m; hydrostatic_surface %d, numerical "
              "viscosity %.1e m^2/s, thin_layers %d, dt %.1e s\n", M, x0, x1, y0, y1, hydrostatic ? 1 : 0, nu_num,
              config.thin_layers ? 1 : 0, dt);
  if (M == 0) return 1;

  // The window's state (x, y, u, v per particle) after one step from the seeded state with one entry perturbed.
  // Step index 1: no reordering, so the particles keep their indices.
  auto step_from = [&](int dof, double e) {
    sim::IsphSolver solver(config);
    sim::Particles p = seed.particles;
    if (dof >= 0) {
      const std::size_t i = window[static_cast<std::size_t>(dof / 4)];
      double* entry[4] = {&p.position[i].x, &p.position[i].y, &p.velocity[i].x, &p.velocity[i].y};
      *entry[dof % 4] += e;
    }
    sim::PhaseTimes times;
    solver.step(p, dt, 1, times);
    Eigen::VectorXd out(D);
    for (int k = 0; k < M; ++k) {
      const std::size_t i = window[static_cast<std::size_t>(k)];
      out.segment<4>(4 * k) << p.position[i].x, p.position[i].y, p.velocity[i].x, p.velocity[i].y;
    }
    return out;
  };
  Eigen::MatrixXd J(D, D);
  for (int dof = 0; dof < D; ++dof) J.col(dof) = (step_from(dof, eps) - step_from(dof, -eps)) / (2 * eps);

  if (stiffness) {
    const double tx = 1 / std::sqrt(1.01), ty = 0.1 / std::sqrt(1.01);
    std::printf("K (1/s^2): row a, column b, particles as x/y(mm)\n         ");
    for (int b = 0; b < M; ++b) std::printf(" %5.3f/%3.0f", p0.position[window[b]].x, 1000 * p0.position[window[b]].y);
    std::printf("\n");
    for (int a = 0; a < M; ++a) {
      std::printf("%5.3f/%3.0f", p0.position[window[a]].x, 1000 * p0.position[window[a]].y);
      for (int b = 0; b < M; ++b) {
        const double along_x = J(4 * a + 2, 4 * b) * tx + J(4 * a + 3, 4 * b) * ty;
        const double along_y = J(4 * a + 2, 4 * b + 1) * tx + J(4 * a + 3, 4 * b + 1) * ty;
        std::printf(" %9.1f", (along_x * tx + along_y * ty) / dt);
      }
      std::printf("\n");
    }
  }

  Eigen::EigenSolver<Eigen::MatrixXd> es;
  es.setMaxIterations(2000);
  es.compute(J);
  if (es.info() != Eigen::Success) {
    std::printf("the eigen-decomposition did not converge\n");
    return 1;
  }
  const Eigen::VectorXcd lambda = es.eigenvalues();
  std::vector<std::pair<double, int>> order;
  for (int k = 0; k < D; ++k) order.push_back({std::abs(lambda[k]), k});
  std::sort(order.rbegin(), order.rend());
  for (int q = 0; q < 6 && q < D; ++q) {
    const int k = order[static_cast<std::size_t>(q)].second;
    std::printf("|lambda| %.8f: growth %+.3f 1/s, frequency %.3f rad/s\n", std::abs(lambda[k]),
                std::log(std::abs(lambda[k])) / dt, std::abs(std::arg(lambda[k])) / dt);
    const Eigen::VectorXcd v = es.eigenvectors().col(k);
    double largest = 0;
    for (int m = 0; m < M; ++m) largest = std::max(largest, std::hypot(std::abs(v[4 * m]), std::abs(v[4 * m + 1])));
    for (int m = 0; m < M; ++m) {
      const double amplitude = std::hypot(std::abs(v[4 * m]), std::abs(v[4 * m + 1])) / largest;
      if (amplitude > 0.3)
        std::printf("   (%.3f, %.3f) m: displacement %.2f of the largest\n", p0.position[window[m]].x,
                    p0.position[window[m]].y, amplitude);
    }
    if (std::abs(lambda[k].imag()) > 0) ++q;  // its conjugate is the same mode
  }
  return 0;
}
