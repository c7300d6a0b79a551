// Shared-memory pressure solves.
//  - bicgstab-jacobi: BiCGSTAB (van der Vorst 1992) with a Jacobi preconditioner, written over our
//    compressed rows with OpenMP; reductions and the product are summed over fixed blocks of rows, so the
//    result is bitwise the same on any thread count.
//  - cg-jacobi: conjugate gradients with Jacobi, for the symmetric fluid-only PPE.
//  - cg-two-level (what runs use): conjugate gradients with Jacobi plus a coarse correction on aggregates of the
//    matrix graph.
//  - bicgstab-ilut: Eigen's BiCGSTAB with an incomplete LU (ILUT) preconditioner, on a copy of the
//    rows in an Eigen::SparseMatrix (Eigen 3.4's solvers do not accept a Map of the rows).
#include <omp.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

#include "inundate/simulation/block_sums.hpp"
#include "inundate/simulation/pressure_solver.hpp"

namespace inundate::sim {
namespace {

// Σ a_i b_i in fixed blocks (block_sums.hpp): reproducible for any thread count.
double dot(const std::vector<double>& a, const std::vector<double>& b) {
  return block_sums<1>(static_cast<std::int64_t>(a.size()), [&](std::int64_t i) { return std::array<double, 1>{a[i] * b[i]}; })[0];
}

// 1/a_ii per row (1 where the diagonal is zero).
void jacobi_inverse_diagonal(const PoissonSystem& s, std::vector<double>& inv) {
  const std::int64_t n = s.rows();
  inv.assign(static_cast<std::size_t>(n), 1.0);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    if (s.diagonal[i] != 0.0) inv[i] = 1.0 / s.diagonal[i];
}

// Sizes x; answers an empty system or b = 0 at once (true). Otherwise sets |b| and returns false.
bool solved_trivially(const PoissonSystem& s, std::vector<double>& x, double& bnorm, SolveResult& out) {
  x.resize(static_cast<std::size_t>(s.rows()), 0.0);
  bnorm = s.rows() == 0 ? 0.0 : std::sqrt(dot(s.rhs, s.rhs));
  if (bnorm > 0.0) return false;
  std::fill(x.begin(), x.end(), 0.0);
  out.converged = true;
  return true;
}

// The true residual |b − A x|/|b| (not the recursive one) and the convergence verdict.
void finish(const PoissonSystem& s, const std::vector<double>& x, int iterations, double bnorm, double tolerance,
            std::vector<double>& work, SolveResult& out) {
  const std::int64_t n = s.rows();
  multiply(s, x, work);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) work[i] = s.rhs[i] - work[i];
  out.iterations = iterations;
  out.relative_residual = std::sqrt(dot(work, work)) / bnorm;
  out.converged = std::isfinite(out.relative_residual) && out.relative_residual <= 10.0 * tolerance;
}

class JacobiBiCGStab final : public PressureSolver {
 public:
  SolveResult solve(const PoissonSystem& s, std::vector<double>& x, double tolerance,
                    int max_iterations) override {
    SolveResult out;
    double bnorm = 0.0;
    if (solved_trivially(s, x, bnorm, out)) return out;
    const std::int64_t n = s.rows();
    jacobi_inverse_diagonal(s, inv_diag_);
    r_.resize(n); r0_.resize(n); p_.resize(n); v_.resize(n); y_.resize(n); z_.resize(n); t_.resize(n);
    multiply(s, x, r_);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) r_[i] = s.rhs[i] - r_[i];
    r0_ = r_;
    double rho = 1.0, alpha = 1.0, omega = 1.0;
    std::fill(p_.begin(), p_.end(), 0.0);
    std::fill(v_.begin(), v_.end(), 0.0);
    double rnorm = std::sqrt(dot(r_, r_));
    int it = 0;
    const double target = tolerance * bnorm;
    while (rnorm > target && it < max_iterations) {
      const double rho_new = dot(r0_, r_);
      if (rho_new == 0.0 || omega == 0.0) break;  // breakdown
      const double beta = (rho_new / rho) * (alpha / omega);
      rho = rho_new;
#pragma omp parallel for schedule(static)
      for (std::int64_t i = 0; i < n; ++i) {
        p_[i] = r_[i] + beta * (p_[i] - omega * v_[i]);
        y_[i] = inv_diag_[i] * p_[i];
      }
      multiply(s, y_, v_);
      const double r0v = dot(r0_, v_);
      if (r0v == 0.0) break;
      alpha = rho / r0v;
#pragma omp parallel for schedule(static)
      for (std::int64_t i = 0; i < n; ++i) {
        r_[i] -= alpha * v_[i];  // r now holds s = r - αv
        z_[i] = inv_diag_[i] * r_[i];
      }
      multiply(s, z_, t_);
      const double tt = dot(t_, t_);
      omega = tt > 0.0 ? dot(t_, r_) / tt : 0.0;
#pragma omp parallel for schedule(static)
      for (std::int64_t i = 0; i < n; ++i) {
        x[i] += alpha * y_[i] + omega * z_[i];
        r_[i] -= omega * t_[i];
      }
      rnorm = std::sqrt(dot(r_, r_));
      ++it;
    }
    finish(s, x, it, bnorm, tolerance, t_, out);
    return out;
  }
  std::string name() const override { return "bicgstab-jacobi"; }

 private:
  std::vector<double> inv_diag_, r_, r0_, p_, v_, y_, z_, t_;
};

// Preconditioned conjugate gradients (Hestenes & Stiefel 1952) for the symmetric positive definite system that the
// fluid-only PPE is: `precondition(r, z)` applies M⁻¹; reductions as above. Work vectors are the caller's.
template <class Precondition>
SolveResult preconditioned_cg(const PoissonSystem& s, std::vector<double>& x, double tolerance, int max_iterations,
                              double bnorm, Precondition&& precondition, std::vector<double>& r,
                              std::vector<double>& z, std::vector<double>& p, std::vector<double>& q) {
  SolveResult out;
  const std::int64_t n = s.rows();
  r.resize(n); z.resize(n); p.resize(n); q.resize(n);
  multiply(s, x, r);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) r[i] = s.rhs[i] - r[i];
  precondition(r, z);
  p = z;
  double rz = dot(r, z);
  double rnorm = std::sqrt(dot(r, r));
  const double target = tolerance * bnorm;
  int it = 0;
  while (rnorm > target && it < max_iterations) {
    multiply(s, p, q);
    const double pq = dot(p, q);
    if (!(pq > 0.0)) break;  // not positive definite along p: give up, reported as not converged
    const double alpha = rz / pq;
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      x[i] += alpha * p[i];
      r[i] -= alpha * q[i];
    }
    precondition(r, z);
    const double rz_new = dot(r, z);
    const double beta = rz_new / rz;
    rz = rz_new;
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
    rnorm = std::sqrt(dot(r, r));
    ++it;
  }
  finish(s, x, it, bnorm, tolerance, q, out);
  return out;
}

// z = D⁻¹ r.
void apply_jacobi(const std::vector<double>& inv_diag, const std::vector<double>& r, std::vector<double>& z) {
  const auto n = static_cast<std::int64_t>(r.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) z[i] = inv_diag[i] * r[i];
}

// Conjugate gradients with Jacobi (cg-jacobi) or with a two-level additive preconditioner, M⁻¹ = D⁻¹ + P A_c⁻¹ Pᵀ
// (cg-two-level): Jacobi for the rough error and an exact solve on aggregates for the smooth error that Jacobi-CG
// spends most of its iterations on (the pressure's long waves across the water). P is constant on each aggregate
// (unsmoothed aggregation, after Vaněk, Mandel & Brezina 1996): greedy over the matrix graph, a row and its still
// free later neighbours, leftovers joined to a neighbouring aggregate; A_c = Pᵀ A P is symmetric positive definite
// and factorised by sparse LDLᵀ (Eigen, AMD ordering). Aggregation, restriction and the coarse solve are serial and
// in a fixed order: deterministic.
class ConjugateGradient final : public PressureSolver {
 public:
  explicit ConjugateGradient(bool two_level) : two_level_(two_level) {}
  SolveResult solve(const PoissonSystem& s, std::vector<double>& x, double tolerance,
                    int max_iterations) override {
    SolveResult out;
    double bnorm = 0.0;
    if (solved_trivially(s, x, bnorm, out)) return out;
    jacobi_inverse_diagonal(s, inv_diag_);
    coarse_ok_ = two_level_ && setup_coarse(s);
    return preconditioned_cg(
        s, x, tolerance, max_iterations, bnorm,
        [&](const std::vector<double>& r, std::vector<double>& z) { precondition(r, z); }, r_, z_, p_, q_);
  }
  std::string name() const override { return two_level_ ? "cg-two-level" : "cg-jacobi"; }

 private:
  // Aggregates, members grouped by aggregate (member_start/member), and the factorised coarse matrix.
  bool setup_coarse(const PoissonSystem& s) {
    const std::int64_t n = s.rows();
    // Greedy aggregation over the matrix graph, from the upper triangle alone: a row is a root when it and all its
    // neighbours are free. Its later neighbours (its stored entries) join it; its earlier ones were not roots
    // themselves and join a neighbouring aggregate in the second pass. `joined[j]`: the first aggregate that an
    // earlier neighbour of j went to (j, with a neighbour taken, is then no root).
    aggregate_.assign(static_cast<std::size_t>(n), -1);
    std::vector<std::int32_t> joined(static_cast<std::size_t>(n), -1);
    auto assign = [&](std::int64_t i, std::int32_t a) {
      aggregate_[i] = a;
      s.for_each_upper(i, [&](std::int32_t j, float) {
        if (joined[j] < 0) joined[j] = a;
      });
    };
    std::int32_t nc = 0;
    for (std::int64_t i = 0; i < n; ++i) {
      if (aggregate_[i] >= 0 || joined[i] >= 0) continue;
      bool free = true;
      s.for_each_upper(i, [&](std::int32_t j, float) { free = free && aggregate_[j] < 0; });
      if (!free) continue;
      assign(i, nc);
      s.for_each_upper(i, [&](std::int32_t j, float) { assign(j, nc); });
      ++nc;
    }
    for (std::int64_t i = 0; i < n; ++i) {
      if (aggregate_[i] >= 0) continue;
      s.for_each_upper(i, [&](std::int32_t j, float) {
        if (aggregate_[i] < 0) aggregate_[i] = aggregate_[j];
      });
      if (aggregate_[i] < 0) aggregate_[i] = joined[i] >= 0 ? joined[i] : nc++;
    }
    member_start_.assign(static_cast<std::size_t>(nc) + 1, 0);
    for (std::int64_t i = 0; i < n; ++i) ++member_start_[aggregate_[i] + 1];
    for (std::int32_t a = 0; a < nc; ++a) member_start_[a + 1] += member_start_[a];
    member_.resize(static_cast<std::size_t>(n));
    std::vector<std::int64_t> fill(member_start_.begin(), member_start_.end() - 1);
    for (std::int64_t i = 0; i < n; ++i) member_[fill[aggregate_[i]]++] = static_cast<std::int32_t>(i);
    // A_c = Pᵀ A P = S + Sᵀ, with S(b, a) = Σ of the stored entries (i, j) with i in aggregate a and j in b, plus half
    // the diagonals of a's members at (a, a): one coarse column at a time through a dense accumulator.
    std::vector<double> acc(static_cast<std::size_t>(nc), 0.0);
    std::vector<std::int32_t> touched;
    std::vector<int> outer(static_cast<std::size_t>(nc) + 1, 0);
    std::vector<int> inner;
    std::vector<double> values;
    for (std::int32_t a = 0; a < nc; ++a) {
      touched.clear();
      auto add = [&](std::int32_t b, double v) {
        if (acc[b] == 0.0) touched.push_back(b);
        acc[b] += v;
        if (acc[b] == 0.0) acc[b] = 1e-300;  // keep it marked as touched
      };
      for (std::int64_t k = member_start_[a]; k < member_start_[a + 1]; ++k) {
        const std::int64_t i = member_[k];
        add(a, 0.5 * s.diagonal[i]);
        s.for_each_upper(i, [&](std::int32_t j, float v) { add(aggregate_[j], static_cast<double>(v)); });
      }
      std::sort(touched.begin(), touched.end());
      for (std::int32_t b : touched) {
        inner.push_back(b);
        values.push_back(acc[b]);
        acc[b] = 0.0;
      }
      outer[a + 1] = static_cast<int>(inner.size());
    }
    const Eigen::Map<const Eigen::SparseMatrix<double>> S(nc, nc, static_cast<Eigen::Index>(inner.size()),
                                                          outer.data(), inner.data(), values.data());
    const Eigen::SparseMatrix<double> Ac = S + Eigen::SparseMatrix<double>(S.transpose());
    coarse_.compute(Ac);
    coarse_rhs_.resize(nc);
    return coarse_.info() == Eigen::Success;
  }

  void precondition(const std::vector<double>& r, std::vector<double>& z) {
    const auto n = static_cast<std::int64_t>(r.size());
    apply_jacobi(inv_diag_, r, z);
    if (!coarse_ok_) return;
    const auto nc = static_cast<std::int64_t>(coarse_rhs_.size());
    for (std::int64_t a = 0; a < nc; ++a) {
      double sum = 0.0;
      for (std::int64_t k = member_start_[a]; k < member_start_[a + 1]; ++k) sum += r[member_[k]];
      coarse_rhs_[a] = sum;
    }
    coarse_solution_ = coarse_.solve(coarse_rhs_);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) z[i] += coarse_solution_[aggregate_[i]];
  }

  std::vector<double> inv_diag_, r_, z_, p_, q_;
  std::vector<std::int32_t> aggregate_;
  std::vector<std::int64_t> member_start_;
  std::vector<std::int32_t> member_;  // rows, grouped by aggregate
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> coarse_;
  Eigen::VectorXd coarse_rhs_, coarse_solution_;
  bool two_level_ = true;
  bool coarse_ok_ = false;
};

class IlutBiCGStab final : public PressureSolver {
 public:
  SolveResult solve(const PoissonSystem& s, std::vector<double>& x, double tolerance,
                    int max_iterations) override {
    using SpMat = Eigen::SparseMatrix<double, Eigen::RowMajor, std::int32_t>;
    SolveResult out;
    const auto n = static_cast<Eigen::Index>(s.rows());
    x.resize(static_cast<std::size_t>(n), 0.0);
    if (n == 0) {
      out.converged = true;
      return out;
    }
    // Full rows in double from the upper triangle and its mirror, the diagonal among them.
    std::vector<Eigen::Triplet<double, std::int32_t>> entries;
    entries.reserve(static_cast<std::size_t>(s.nonzeros()));
    for (Eigen::Index i = 0; i < n; ++i) {
      entries.emplace_back(static_cast<std::int32_t>(i), static_cast<std::int32_t>(i), s.diagonal[i]);
      s.for_each_upper(i, [&](std::int32_t j, float v) {
        entries.emplace_back(static_cast<std::int32_t>(i), j, static_cast<double>(v));
        entries.emplace_back(j, static_cast<std::int32_t>(i), static_cast<double>(v));
      });
    }
    SpMat A(n, n);
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::Map<const Eigen::VectorXd> b(s.rhs.data(), n);
    Eigen::Map<Eigen::VectorXd> xv(x.data(), n);
    const double bnorm = b.norm();
    if (bnorm == 0.0) {
      xv.setZero();
      out.converged = true;
      return out;
    }
    Eigen::BiCGSTAB<SpMat, Eigen::IncompleteLUT<double, std::int32_t>> solver;
    solver.setTolerance(tolerance);
    solver.setMaxIterations(max_iterations);
    solver.compute(A);
    const Eigen::VectorXd sol = solver.solveWithGuess(b, xv);
    xv = sol;
    out.iterations = static_cast<int>(solver.iterations());
    out.relative_residual = (b - A * xv).norm() / bnorm;
    out.converged = std::isfinite(out.relative_residual) && out.relative_residual <= 10.0 * tolerance;
    return out;
  }
  std::string name() const override { return "bicgstab-ilut"; }
};

}  // namespace

void multiply(const PoissonSystem& s, const std::vector<double>& in, std::vector<double>& out) {
  // Fixed blocks of rows, whatever the thread count, so that every sum is taken in the same order: bitwise the
  // same result on any number of threads. Block b adds A_ij in_j to its rows i and A_ji in_i to rows j of its own;
  // what it gives to later rows goes to spill[b], from the row after the block to its largest column, and each
  // block then adds the spills of the blocks before it, in block order.
  constexpr std::int64_t kBlock = 32768;
  const std::int64_t n = s.rows();
  out.resize(static_cast<std::size_t>(n));
  const std::int64_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<std::vector<double>> spill(static_cast<std::size_t>(blocks));
#pragma omp parallel
  {
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t b = 0; b < blocks; ++b) {
      const std::int64_t begin = b * kBlock, end = std::min(n, begin + kBlock);
      // The spill grows to one past the largest column of the block as the rows reach further. Raw pointers, so
      // that the stores to `out` do not make the compiler reload the vectors' bounds (this loop is the solve).
      std::vector<double>& mine = spill[static_cast<std::size_t>(b)];
      mine.assign(kBlock, 0.0);
      double* spilled = mine.data();
      std::size_t spill_size = mine.size();
      const std::int32_t* row_start = s.row_start.data();
      const std::uint16_t* step = s.step();
      const float* value = s.value();
      const double* x = in.data();
      double* y = out.data();
      for (std::int64_t i = begin; i < end; ++i) y[i] = 0.0;
      for (std::int64_t i = begin; i < end; ++i) {
        const double xi = x[i];
        double a = s.diagonal[i] * xi;
        std::int32_t j = static_cast<std::int32_t>(i);
        const std::int32_t last = row_start[i + 1];
        for (std::int32_t e = row_start[i]; e < last; ++e) {
          const std::uint16_t d = step[e];
          if (d == 0) [[unlikely]] {  // an escaped column (PoissonSystem)
            j = std::bit_cast<std::int32_t>(value[e]);
            ++e;
          } else {
            j += d;
          }
          const double v = static_cast<double>(value[e]);
          a += v * x[j];
          if (j < end) {
            y[j] += v * xi;
          } else {
            const auto k = static_cast<std::size_t>(j - end);
            if (k >= spill_size) [[unlikely]] {
              mine.resize(std::max(k + 1, 2 * spill_size), 0.0);
              spilled = mine.data();
              spill_size = mine.size();
            }
            spilled[k] += v * xi;
          }
        }
        y[i] += a;
      }
    }
    // (the implicit barrier of the loop above: every spill is complete)
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t b = 1; b < blocks; ++b) {
      const std::int64_t begin = b * kBlock, end = std::min(n, begin + kBlock);
      for (std::int64_t u = 0; u < b; ++u) {
        const std::int64_t from = std::min(n, (u + 1) * kBlock);
        const std::vector<double>& theirs = spill[static_cast<std::size_t>(u)];
        const std::int64_t hi = std::min<std::int64_t>(end, from + static_cast<std::int64_t>(theirs.size()));
        for (std::int64_t j = begin; j < hi; ++j) out[j] += theirs[j - from];
      }
    }
  }
}

std::unique_ptr<PressureSolver> make_pressure_solver(PressureSolverType type) {
  switch (type) {
    case PressureSolverType::BiCGStabIlu: return std::make_unique<IlutBiCGStab>();
    case PressureSolverType::BiCGStabJacobi: return std::make_unique<JacobiBiCGStab>();
    case PressureSolverType::ConjugateGradientJacobi: return std::make_unique<ConjugateGradient>(false);
    case PressureSolverType::TwoLevelConjugateGradient: break;
  }
  return std::make_unique<ConjugateGradient>(true);
}

}  // namespace inundate::sim
