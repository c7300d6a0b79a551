#pragma once
// The pressure solve behind one small interface, so that a distributed backend (PETSc/hypre) can
// replace the shared-memory one: assemble a PoissonSystem, solve it warm-started from the last pressure.
#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace inundate::sim {

// A symmetric sparse system A x = b: the diagonal in double, and the off-diagonal entries of the strictly upper
// triangle (column > row) in compressed rows, columns increasing within a row, each pair stored once (the PPE is
// symmetric: A_ij = A_ji bitwise). An entry is its value in single precision and its column as the step from the
// column before it (from the row itself for the first) in 16 bits: 6 bytes an entry, where full rows in double
// with their columns took 24. A step too large for 16 bits is stored as step 0, the entry's value slot then holding
// the column (its 32 bits) and the next entry its value; with the particles in cell order that is at most a few
// entries a row (where the neighbours jump from one layer of cells to the next in a wide domain).
// The assembly makes the diagonal from the rounded off-diagonals, so that the rows still sum exactly as the
// Laplacian's do: the system is the Laplacian of weights rounded by 6e-8, not a perturbation of its near-null
// hydrostatic mode.
struct PoissonSystem {
  static constexpr std::int64_t kMaxStep = 0xffff;

  std::vector<std::int32_t> row_start;  // size rows+1, into step and value (escapes take two slots)
  std::vector<std::uint16_t> step;
  std::vector<float> value;
  std::vector<double> diagonal;
  std::vector<double> rhs;
  std::int64_t upper_entries = 0;  // stored pairs (escapes counted once)

  std::int64_t rows() const { return static_cast<std::int64_t>(rhs.size()); }
  // Entries of the full matrix, the diagonal included.
  std::int64_t nonzeros() const { return 2 * upper_entries + rows(); }

  // f(column, value) for each stored entry of row i, in increasing column.
  template <class F>
  void for_each_upper(std::int64_t i, F&& f) const {
    std::int32_t column = static_cast<std::int32_t>(i);
    for (std::int32_t e = row_start[i]; e < row_start[i + 1]; ++e) {
      const std::uint16_t d = step[e];
      if (d == 0) [[unlikely]] {
        column = std::bit_cast<std::int32_t>(value[e]);
        ++e;
      } else {
        column += d;
      }
      f(column, value[e]);
    }
  }

  // Slots that the sorted columns of a row take (one per entry, two per escaped one).
  static std::int64_t encoded_length(const std::int32_t* columns, std::int64_t count, std::int64_t row) {
    std::int64_t slots = count, previous = row;
    for (std::int64_t k = 0; k < count; ++k) {
      slots += columns[k] - previous > kMaxStep;
      previous = columns[k];
    }
    return slots;
  }
  // Writes a row's entries (columns increasing, > row) into the slots from `at`; returns the slots written.
  std::int64_t encode_row(const std::int32_t* columns, const float* values, std::int64_t count, std::int64_t row,
                          std::int64_t at) {
    const std::int64_t first = at;
    std::int64_t previous = row;
    for (std::int64_t k = 0; k < count; ++k) {
      const std::int64_t d = columns[k] - previous;
      if (d > kMaxStep) {
        step[at] = 0;
        value[at++] = std::bit_cast<float>(columns[k]);
        step[at] = 0;
      } else {
        step[at] = static_cast<std::uint16_t>(d);
      }
      value[at++] = values[k];
      previous = columns[k];
    }
    return at - first;
  }
  // Appends row rows() (for systems built by hand): its stored entries, columns increasing and > the row.
  void append_row(const std::vector<std::int32_t>& columns, const std::vector<float>& values, double diag,
                  double b) {
    if (row_start.empty()) row_start.push_back(0);
    const std::int64_t row = rows();
    const auto count = static_cast<std::int64_t>(columns.size());
    const std::int64_t at = row_start.back();
    const std::int64_t slots = encoded_length(columns.data(), count, row);
    step.resize(static_cast<std::size_t>(at + slots));
    value.resize(static_cast<std::size_t>(at + slots));
    encode_row(columns.data(), values.data(), count, row, at);
    row_start.push_back(static_cast<std::int32_t>(at + slots));
    upper_entries += count;
    diagonal.push_back(diag);
    rhs.push_back(b);
  }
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
