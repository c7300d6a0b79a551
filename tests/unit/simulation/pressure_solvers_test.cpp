// The pressure solvers on a system with a known solution: the 5-point Laplacian on a 64 × 64 grid with zero
// Dirichlet values outside (SPD, the shape of the fluid-only PPE), for a smooth right-hand side. Every solver
// reaches the requested residual and the same solution; the two-level preconditioner needs far fewer iterations
// than Jacobi (the smooth error is what Jacobi-CG spends its iterations on).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "inundate/simulation/pressure_solver.hpp"

using namespace inundate::sim;

namespace {

PoissonSystem grid_laplacian(int m) {
  PoissonSystem s;
  const auto id = [m](int i, int j) { return static_cast<std::int32_t>(j * m + i); };
  s.row_start.push_back(0);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const int di[4] = {-1, 1, 0, 0}, dj[4] = {0, 0, -1, 1};
      for (int k : {2, 0, 1, 3}) {  // columns in increasing order: (i, j−1), (i−1, j), (i+1, j), (i, j+1)
        const int a = i + di[k], b = j + dj[k];
        if (a < 0 || b < 0 || a >= m || b >= m || id(a, b) < id(i, j)) continue;  // the upper triangle
        s.column.push_back(id(a, b));
        s.value.push_back(-1.0f);
      }
      s.row_start.push_back(static_cast<std::int32_t>(s.column.size()));
      s.diagonal.push_back(4.0);
      const double x = (i + 0.5) / m, y = (j + 0.5) / m;
      s.rhs.push_back(std::sin(M_PI * x) * std::sin(M_PI * y) + 0.3 * x);
    }
  return s;
}

}  // namespace

TEST(PressureSolvers, AllReachTheSameSolutionAndTwoLevelNeedsFarFewerIterations) {
  const PoissonSystem s = grid_laplacian(64);
  std::vector<double> reference;
  int jacobi_iterations = 0;
  for (PressureSolverType type : {PressureSolverType::ConjugateGradientJacobi, PressureSolverType::BiCGStabJacobi,
                                  PressureSolverType::TwoLevelConjugateGradient, PressureSolverType::BiCGStabIlu}) {
    auto solver = make_pressure_solver(type);
    std::vector<double> x(s.rhs.size(), 0.0);
    const SolveResult r = solver->solve(s, x, 1e-10, 5000);
    std::printf("[pressure solvers, 64x64 Laplacian] %s: %d iterations, relative residual %.2e\n",
                solver->name().c_str(), r.iterations, r.relative_residual);
    EXPECT_TRUE(r.converged) << solver->name();
    EXPECT_LE(r.relative_residual, 1e-9) << solver->name();
    if (reference.empty()) {
      reference = x;
      jacobi_iterations = r.iterations;
      continue;
    }
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      worst = std::max(worst, std::abs(x[i] - reference[i]));
      scale = std::max(scale, std::abs(reference[i]));
    }
    EXPECT_LT(worst, 1e-7 * scale) << solver->name();
    if (type == PressureSolverType::TwoLevelConjugateGradient) EXPECT_LT(2 * r.iterations, jacobi_iterations);
  }
}
