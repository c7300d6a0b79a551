#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "steps.hpp"

namespace inundate::sim::isph {
namespace {

// A_ij = 2V (x_ij·∇W_ij)/(|x_ij|² + η²): ⟨∇²φ⟩_i = Σ_j A_ij (φ_i − φ_j) (standard SPH Laplacian, METHODS.md),
// with F = gradient_factor(|x_ij|) (∇W_ij = F x_ij) and r2 = |x_ij|².
inline double laplacian_weight(double r2, double F, const StepContext& c) {
  return 2.0 * c.laplacian_scale * c.volume * F * r2 / (r2 + c.eta2);
}

// Sorts a row's columns (and its values with them, when given) by insertion: the rows are short and nearly sorted
// (the list follows the cells, and the particles are in cell order).
void sort_rows_by_column(std::vector<std::int32_t>& column, std::vector<float>* value) {
  for (std::size_t a = 1; a < column.size(); ++a) {
    const std::int32_t col = column[a];
    const float val = value ? (*value)[a] : 0.0f;
    std::size_t b = a;
    for (; b > 0 && column[b - 1] > col; --b) {
      column[b] = column[b - 1];
      if (value) (*value)[b] = (*value)[b - 1];
    }
    column[b] = col;
    if (value) (*value)[b] = val;
  }
}

}  // namespace

void assemble_pressure_poisson(const Particles& p, const std::vector<double>& n,
                               const std::vector<std::uint8_t>& surface, const std::vector<Vec3>& u_star,
                               const StepContext& c, double dt,
                               std::vector<std::int32_t>& unknown, PoissonSystem& s) {
  const auto N = static_cast<std::int64_t>(p.size());
  unknown.assign(p.size(), -1);
  std::int64_t rows = 0;
  for (std::int64_t i = 0; i < N; ++i)
    if (p.kind[i] == Kind::Fluid && !(surface[i] & 1)) unknown[i] = static_cast<std::int32_t>(rows++);
  if (rows >= std::numeric_limits<std::int32_t>::max())
    throw std::runtime_error("pressure Poisson system: more than 2^31 unknowns");
  std::vector<std::uint32_t> row_particle(static_cast<std::size_t>(rows));  // particles < 2^32 (the list's indices)
  for (std::int64_t i = 0; i < N; ++i)
    if (unknown[i] >= 0) row_particle[unknown[i]] = static_cast<std::uint32_t>(i);

  // Each row's stored length exactly (its unknown fluid neighbours with a later row: the system keeps the upper
  // triangle; escapes take two slots), so that the rows are written in their final place: an upper bound (all
  // neighbours) followed by compaction kept about 1.6 times the entries' memory. The lengths, then their offsets,
  // go straight into the system's row_start.
  std::vector<std::int32_t>& start = s.row_start;
  start.assign(static_cast<std::size_t>(rows) + 1, 0);
  std::int64_t entries = 0;
#pragma omp parallel reduction(+ : entries)
  {
    std::vector<std::int32_t> columns;
#pragma omp for schedule(static)
    for (std::int64_t r = 0; r < rows; ++r) {
      std::int64_t count = 0, far = 0;
      for (const std::uint32_t j : c.list.row(row_particle[r])) {
        count += unknown[j] > r;
        far += unknown[j] > r + PoissonSystem::kMaxStep;
      }
      entries += count;
      if (far == 0) {  // no column more than a step from the row: no escapes
        start[r + 1] = static_cast<std::int32_t>(count);
        continue;
      }
      columns.clear();
      for (const std::uint32_t j : c.list.row(row_particle[r]))
        if (unknown[j] > r) columns.push_back(unknown[j]);
      sort_rows_by_column(columns, nullptr);
      start[r + 1] = static_cast<std::int32_t>(PoissonSystem::encoded_length(columns.data(), count, r));
    }
  }
  std::int64_t total = 0;
  for (std::int64_t r = 0; r < rows; ++r) {
    total += start[r + 1];
    if (total >= std::numeric_limits<std::int32_t>::max())
      throw std::runtime_error("pressure Poisson system: more than 2^31 nonzeros");
    start[r + 1] = static_cast<std::int32_t>(total);
  }
  // Filled in the block of the previous step's matrix, so that two matrices never coexist in memory.
  s.reset_slots(start[rows]);
  s.upper_entries = entries;
  s.diagonal.resize(static_cast<std::size_t>(rows));
  s.rhs.assign(static_cast<std::size_t>(rows), 0.0);

  const double rho0 = c.config.density;
  const double alpha = c.config.alpha;
  const Vec3 g = c.config.gravity;
  const bool hydrostatic_surface = c.config.hydrostatic_surface;
#pragma omp parallel
  {
    std::vector<std::int32_t> columns;
    std::vector<float> values;
#pragma omp for schedule(static)
    for (std::int64_t r = 0; r < rows; ++r) {
      const auto i = row_particle[r];
      columns.clear();
      values.clear();
      double diagonal_sum = 0.0, known = 0.0, divergence = 0.0, hydrostatic = 0.0;
      bool surface_neighbour = false;
      for (const std::uint32_t j : c.list.row(i)) {
        const Vec3 xij = p.position[i] - p.position[j];
        const double r2 = norm2(xij);
        const double F = c.kernel.gradient_factor(std::sqrt(r2));
        // ∇·u*_i = Σ_j V (u*_j − u*_i)·∇W_ij over water neighbours, lattice-scaled (open-boundary particles bring
        // their prescribed velocity in); summed here, where the pair's F is at hand, instead of in a pass of its own.
        if (p.is_water(j)) divergence += dot(u_star[j] - u_star[i], xij) * F;
        double a = laplacian_weight(r2, F, c);
        if (p.is_water(j) && unknown[j] >= 0) a = static_cast<float>(a);  // as stored (see PoissonSystem)
        diagonal_sum += a;
        if (hydrostatic_surface) hydrostatic += a * dot(g, xij);
        if (p.kind[j] == Kind::Open) {
          // An open-boundary particle: its pressure is prescribed (Dirichlet), A_ij (p_i − p_j) with p_j known.
          known -= a * p.pressure[j];
        } else if (p.kind[j] != Kind::Fluid) {
          // A_ij (p_i − p_j) with p_j = p_i + ρ0 c_ij: a known term.
          known -= a * solid_pressure_offset(p, static_cast<std::size_t>(i), j, u_star[i], dt, c.config);
          diagonal_sum -= a;
        } else if (unknown[j] < 0) {
          known -= a * c.surface_pressure_of(j);  // a free-surface particle: p_j prescribed
          surface_neighbour = true;
        } else if (unknown[j] > r) {  // the upper triangle; A_ji of an earlier row is the same float
          columns.push_back(unknown[j]);
          values.push_back(static_cast<float>(a));  // row scaled by −1: positive diagonal
        }
      }
      s.diagonal[r] = -diagonal_sum;
      // Every unknown fluid particle, those just below the surface included: if the free-surface row lifts
      // off, the density deficit of the row below lowers its pressure and pulls the surface back.
      const double rho_n = rho0 * n[i] / c.n0;
      const double div = divergence * c.volume * c.gradient_scale;
      // hydrostatic_surface: Σ_j A_ij (q_i − q_j) with q = p − ρ0 g·x, i.e. ρ0 Σ_j A_ij g·x_ij on the source (zero
      // where the support is full), and no α term in the rows under the surface (config.hpp).
      const bool hydrostatic_row = hydrostatic_surface && surface_neighbour;
      const double a_row = hydrostatic_row ? 0.0 : alpha;
      double source = (rho0 + a_row * rho_n) / dt * div + a_row * (rho0 - rho_n) / (dt * dt);
      if (hydrostatic_row) source += rho0 * hydrostatic;
      s.rhs[r] = -(source - known);
      sort_rows_by_column(columns, &values);
      s.encode_row(columns.data(), values.data(), static_cast<std::int64_t>(columns.size()), r, start[r]);
    }
  }
}

void scatter_pressure(const Particles& p, const std::vector<std::int32_t>& unknown,
                      const std::vector<double>& solution, const std::vector<Vec3>& u_star, const StepContext& c,
                      double dt, std::span<double> pressure) {
  const auto N = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < N; ++i)
    pressure[i] = unknown[i] >= 0              ? solution[unknown[i]]
                  : p.kind[i] == Kind::Open    ? p.pressure[i]
                  : p.kind[i] == Kind::Fluid   ? c.surface_pressure_of(static_cast<std::size_t>(i))
                                               : 0.0;
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t s = 0; s < N; ++s) {
    if (p.is_water(static_cast<std::size_t>(s))) continue;
    double wsum = 0.0, psum = 0.0;
    for (const std::uint32_t f : c.list.row(s)) {
      if (p.kind[f] != Kind::Fluid) continue;
      const double w = c.kernel.value(norm(p.position[s] - p.position[f]));
      wsum += w;
      psum += w * (pressure[f] + solid_pressure_offset(p, f, static_cast<std::size_t>(s), u_star[f], dt, c.config));
    }
    pressure[s] = wsum > 0.0 ? psum / wsum : 0.0;
  }
  // Dummy particles (no neighbour row): their wall particle's pressure.
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < N; ++s)
    if (p.kind[s] == Kind::Dummy) pressure[s] = p.wall_ref[s] >= 0 ? pressure[p.wall_ref[s]] : 0.0;
}

}  // namespace inundate::sim::isph
