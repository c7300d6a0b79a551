#pragma once
// The pressure solve behind one small interface, so that a distributed backend (PETSc/hypre) can
// replace the shared-memory one: assemble a PoissonSystem, solve it warm-started from the last pressure.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "inundate/simulation/work_buffer.hpp"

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
  std::vector<double> diagonal;
  std::vector<double> rhs;
  std::int64_t upper_entries = 0;  // stored pairs (escapes counted once)

  std::int64_t rows() const { return static_cast<std::int64_t>(rhs.size()); }
  // Entries of the full matrix, the diagonal included.
  std::int64_t nonzeros() const { return 2 * upper_entries + rows(); }

  // The entries' slots: the column steps and the values, `slots()` of each, in one WorkBuffer (steps first).
  std::int64_t slots() const { return slots_; }
  std::uint16_t* step() { return storage_.array<std::uint16_t>(0, static_cast<std::size_t>(slots_)).data(); }
  const std::uint16_t* step() const { return storage_.array<std::uint16_t>(0, static_cast<std::size_t>(slots_)).data(); }
  float* value() { return storage_.array<float>(value_offset(capacity_), static_cast<std::size_t>(slots_)).data(); }
  const float* value() const {
    return storage_.array<float>(value_offset(capacity_), static_cast<std::size_t>(slots_)).data();
  }
  // Room for `slots` slots, the previous entries dropped (the assembly fills a new matrix in the block of the
  // spent one, so that two matrices never coexist in memory).
  void reset_slots(std::int64_t slots) {
    slots_ = 0;
    capacity_ = slots;
    storage_.reserve(value_offset(slots) + WorkBuffer::bytes_for<float>(static_cast<std::size_t>(slots)));
    slots_ = slots;
  }
  // The entries' block once the system is spent (after its solve, before the next assembly): the caller's arrays
  // may live in it. The entries are gone; the rows' structure (row_start, diagonal, rhs, upper_entries) stays.
  WorkBuffer& lend_storage() {
    slots_ = 0;
    capacity_ = 0;
    return storage_;
  }

  // f(column, value) for each stored entry of row i, in increasing column.
  template <class F>
  void for_each_upper(std::int64_t i, F&& f) const {
    const std::uint16_t* steps = step();
    const float* values = value();
    std::int32_t column = static_cast<std::int32_t>(i);
    for (std::int32_t e = row_start[i]; e < row_start[i + 1]; ++e) {
      const std::uint16_t d = steps[e];
      if (d == 0) [[unlikely]] {
        column = std::bit_cast<std::int32_t>(values[e]);
        ++e;
      } else {
        column += d;
      }
      f(column, values[e]);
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
    std::uint16_t* steps = step();
    float* slot_values = value();
    const std::int64_t first = at;
    std::int64_t previous = row;
    for (std::int64_t k = 0; k < count; ++k) {
      const std::int64_t d = columns[k] - previous;
      if (d > kMaxStep) {
        steps[at] = 0;
        slot_values[at++] = std::bit_cast<float>(columns[k]);
        steps[at] = 0;
      } else {
        steps[at] = static_cast<std::uint16_t>(d);
      }
      slot_values[at++] = values[k];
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
    grow_slots(at + slots);
    encode_row(columns.data(), values.data(), count, row, at);
    row_start.push_back(static_cast<std::int32_t>(at + slots));
    upper_entries += count;
    diagonal.push_back(diag);
    rhs.push_back(b);
  }

 private:
  // Byte offset of the values in a layout for `capacity` slots (the steps before them).
  static std::size_t value_offset(std::int64_t capacity) {
    return WorkBuffer::bytes_for<std::uint16_t>(static_cast<std::size_t>(capacity));
  }
  // `slots` slots, the entries kept (capacity doubled when it runs out).
  void grow_slots(std::int64_t slots) {
    if (slots > capacity_) {
      const std::vector<std::uint16_t> steps(step(), step() + slots_);
      const std::vector<float> values(value(), value() + slots_);
      const std::int64_t kept = slots_;
      reset_slots(std::max(slots, 2 * capacity_));
      std::copy(steps.begin(), steps.end(), step());
      std::copy(values.begin(), values.end(), value());
      slots_ = kept;
    }
    slots_ = slots;
  }

  WorkBuffer storage_;
  std::int64_t slots_ = 0, capacity_ = 0;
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
