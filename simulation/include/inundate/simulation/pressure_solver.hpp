#pragma once
// The pressure solve behind one small interface, so that a distributed backend (PETSc/hypre) can
// replace the shared-memory one: assemble a PoissonSystem, solve it warm-started from the last pressure.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace inundate::sim {

// A square sparse system A x = b: the diagonal in double, the off-diagonal entries in compressed rows (column
// indices sorted within a row, the diagonal not among them) in single precision, 8 bytes per entry with its
// column instead of 12 (memory per particle; most of the PPE's memory is these entries). The assembly makes the
// diagonal from the rounded off-diagonals, so that the rows still sum exactly as the Laplacian's do: the system
// is the Laplacian of weights rounded by 6e-8, not a perturbation of its near-null hydrostatic mode.
struct PoissonSystem {
  std::vector<std::int32_t> row_start;  // size rows+1
  std::vector<std::int32_t> column;
  std::vector<float> value;
  std::vector<double> diagonal;
  std::vector<double> rhs;
  std::int64_t rows() const { return static_cast<std::int64_t>(rhs.size()); }
  // Stored entries, the diagonal included.
  std::int64_t nonzeros() const { return static_cast<std::int64_t>(column.size()) + rows(); }
};

struct SolveResult {
  int iterations = 0;
  double relative_residual = 0.0;  // |b - A x| / |b|
  bool converged = false;
};

class PressureSolver {
 public:
  virtual ~PressureSolver() = default;
  // `x` holds the initial guess (warm start) on entry and the solution on exit.
  virtual SolveResult solve(const PoissonSystem& system, std::vector<double>& x, double tolerance,
                            int max_iterations) = 0;
  virtual std::string name() const = 0;
};

enum class PressureSolverType { ConjugateGradientJacobi, BiCGStabJacobi, BiCGStabIlu, TwoLevelConjugateGradient };
std::unique_ptr<PressureSolver> make_pressure_solver(PressureSolverType type);

}  // namespace inundate::sim
