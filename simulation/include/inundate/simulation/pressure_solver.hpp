#pragma once
// The pressure solve behind one small interface, so that a distributed backend (PETSc/hypre) can
// replace the shared-memory one: assemble a PoissonSystem, solve it warm-started from the last pressure.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace inundate::sim {

// A symmetric sparse system A x = b: the diagonal in double, and the off-diagonal entries of the strictly upper
// triangle (column > row) in compressed rows, column indices sorted within a row, in single precision: 8 bytes per
// stored entry with its column, and each pair stored once (the PPE is symmetric: A_ij = A_ji bitwise), so that the
// entries take a quarter of the memory that full rows in double did and a product reads half as many. The assembly
// makes the diagonal from the rounded off-diagonals, so that the rows still sum exactly as the Laplacian's do: the
// system is the Laplacian of weights rounded by 6e-8, not a perturbation of its near-null hydrostatic mode.
struct PoissonSystem {
  std::vector<std::int32_t> row_start;  // size rows+1
  std::vector<std::int32_t> column;     // > the row
  std::vector<float> value;
  std::vector<double> diagonal;
  std::vector<double> rhs;
  std::int64_t rows() const { return static_cast<std::int64_t>(rhs.size()); }
  // Entries of the full matrix, the diagonal included.
  std::int64_t nonzeros() const { return 2 * static_cast<std::int64_t>(column.size()) + rows(); }
};

// out = A in for the symmetric system: blocks of rows in parallel, each adding both A_ij in_j to row i and A_ji in_i
// to row j; what falls into later blocks' rows is kept apart and added after, in block order. The blocks do not
// depend on the thread count, so neither does the result, to the bit.
void multiply(const PoissonSystem& s, const std::vector<double>& in, std::vector<double>& out);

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
