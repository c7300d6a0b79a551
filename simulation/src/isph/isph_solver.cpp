#include "inundate/simulation/isph/isph_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "inundate/simulation/block_sums.hpp"
#include "steps.hpp"

namespace inundate::sim {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::vector<std::size_t> worst(const std::vector<double>& score, std::size_t count) {
  std::vector<std::size_t> idx(score.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  count = std::min(count, idx.size());
  std::partial_sort(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(count), idx.end(),
                    [&](std::size_t a, std::size_t b) { return score[a] > score[b]; });
  idx.resize(count);
  return idx;
}

}  // namespace

IsphSolver::PostSolveArrays IsphSolver::post_solve_arrays(std::size_t n) {
  const bool shift = config_.shifting, du = config_.shifting || config_.collision_distance > 0.0;
  const std::size_t at_L = WorkBuffer::bytes_for<double>(n);
  const std::size_t at_x = at_L + WorkBuffer::bytes_for<isph::Mat3>(n);
  const std::size_t at_shift = at_x + WorkBuffer::bytes_for<Vec3>(n);
  const std::size_t at_du = at_shift + (shift ? WorkBuffer::bytes_for<Vec3f>(n) : 0);
  const std::size_t end = at_du + (du ? WorkBuffer::bytes_for<Vec3f>(n) : 0);
  WorkBuffer& spent = system_.lend_storage();
  spent.reserve(end);
  return {spent.array<double>(0, n), spent.array<isph::Mat3>(at_L, n), spent.array<Vec3>(at_x, n),
          spent.array<Vec3f>(at_shift, shift ? n : 0), spent.array<Vec3f>(at_du, du ? n : 0)};
}

IsphSolver::IsphSolver(IsphConfig config, std::unique_ptr<PressureSolver> pressure_solver)
    : config_(config),
      kernel_(config.kernel, config.h, config.dimension),
      n0_(lattice_number_density(kernel_, config.dx)),
      pressure_solver_(pressure_solver ? std::move(pressure_solver)
                                       : make_pressure_solver(PressureSolverType::TwoLevelConjugateGradient)) {}

IsphSolver::~IsphSolver() = default;

double IsphSolver::stable_time_step(const Particles& p) const {
  double umax2 = 0.0;
  const auto N = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static) reduction(max : umax2)
  for (std::int64_t i = 0; i < N; ++i)
    if (p.is_water(static_cast<std::size_t>(i))) umax2 = std::max(umax2, norm2(p.velocity[i]));
  const double h = kernel_.h();
  double dt = config_.dt_max;
  const double umax = std::max(std::sqrt(umax2), config_.reference_speed);
  if (umax > 0.0) dt = std::min(dt, config_.cfl * h / umax);                          // CFL
  const double nu = config_.viscosity + config_.numerical_viscosity;
  if (nu > 0.0) dt = std::min(dt, 0.125 * h * h / nu);  // viscous
  const double g = norm(config_.gravity);
  if (g > 0.0) dt = std::min(dt, 0.25 * std::sqrt(h / g));                             // body force
  return dt;
}

StepReport IsphSolver::step(Particles& p, double dt, std::int64_t step_index, PhaseTimes& times) {
  auto t0 = Clock::now();
  const int dim = config_.dimension;
  const double support = kernel_.support();
  if (config_.reorder_interval > 0 && step_index % config_.reorder_interval == 0) {
    const CellGrid g = build_cell_grid(p.position, support, dim);
    p.permute(cell_order(g));
  }
  {
    // Dummy particles need no row: no operator sums over a dummy's neighbours (their pressure is their wall
    // particle's, scatter_pressure). In a city most particles are dummies deep in the ground and buildings.
    // Wall and body particles need only their water neighbours (scatter_pressure, solid_reaction_forces), and in a
    // city most rows are walls: their solid neighbours would be most of the list.
    owners_.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      owners_[i] = p.kind[i] == Kind::Dummy ? 0 : p.is_water(i) ? 1 : 2;
    const CellGrid g = build_cell_grid(p.position, 0.5 * support, dim);
    // The positions in the grid's order in the block of the last step's system, spent since its solve.
    WorkBuffer& spent = system_.lend_storage();
    spent.reserve(WorkBuffer::bytes_for<Vec3>(p.size()));
    build_neighbour_list(p.position, g, support, dim, list_, &owners_, spent.array<Vec3>(0, p.size()));
  }
  times.neighbours += seconds_since(t0);
  t0 = Clock::now();

  isph::StepContext c{config_, kernel_, list_, std::pow(config_.dx, dim), n0_, 0.01 * config_.h * config_.h};
  isph::lattice_operator_scales(kernel_, config_.dx, c.eta2, c.gradient_scale, c.laplacian_scale);
  c.surface_asymmetry = isph::lattice_surface_asymmetry(kernel_, config_.dx);
  c.surface_pressure = config_.surface_pressure;
  const auto N = static_cast<std::int64_t>(p.size());
  StepReport report;
  report.dt = dt;

  report.free_surface = isph::kernel_sums(p, c, number_density_, surface_, wall_layers_);
  report.free_surface += isph::complete_free_surface(p, number_density_, c, surface_);
  if (config_.hydrostatic_surface && config_.thin_layers) {
    isph::thin_layer_pressures(p, c, surface_, wall_layers_, surface_value_);
    c.surface_value = surface_value_;
    c.wall_layers = wall_layers_;
  }
  // The interior's |n/n0 − 1| (largest and sum), Σ n0/n and the count: statistics only, but summed over fixed
  // blocks so that summary.json and the checkpoint do not depend on the thread count either.
  auto interior_fluid = [&](std::int64_t i) { return p.kind[i] == Kind::Fluid && surface_[i] == 0; };
  double volume_error = 0.0;
#pragma omp parallel for schedule(static) reduction(max : volume_error)
  for (std::int64_t i = 0; i < N; ++i)
    if (interior_fluid(i)) volume_error = std::max(volume_error, std::abs(number_density_[i] / n0_ - 1.0));
  const auto [volume_error_sum, volume_sum, interior] = block_sums<3>(N, [&](std::int64_t i) {
    return interior_fluid(i) ? std::array<double, 3>{std::abs(number_density_[i] / n0_ - 1.0), n0_ / number_density_[i], 1.0}
                             : std::array<double, 3>{};
  });
  report.volume_error = volume_error;
  report.volume_error_mean = interior > 0 ? volume_error_sum / interior : 0.0;
  report.interior_volume_error =
      interior > 0 ? std::abs(volume_sum / interior - 1.0) : 0.0;

  eddy_viscosity_.clear();
  if (config_.smagorinsky) isph::smagorinsky_viscosity(p, c, eddy_viscosity_);
  if (config_.wall_function) isph::wall_shear(p, c, dt, wall_accel_, in_band_);
  isph::predict_velocity(p, c, dt, eddy_viscosity_, wall_accel_, in_band_, u_star_);
  times.other += seconds_since(t0);
  t0 = Clock::now();

  isph::assemble_pressure_poisson(p, number_density_, surface_, u_star_, c, dt, unknown_, system_);
  solution_.assign(static_cast<std::size_t>(system_.rows()), 0.0);
  for (std::int64_t i = 0; i < N; ++i)
    if (unknown_[i] >= 0) solution_[unknown_[i]] = p.pressure[i];  // warm start
  times.ppe_assembly += seconds_since(t0);
  t0 = Clock::now();

  const SolveResult solved =
      pressure_solver_->solve(system_, solution_, config_.ppe_tolerance, config_.ppe_max_iterations);
  times.ppe_solve += seconds_since(t0);
  t0 = Clock::now();
  report.ppe_iterations = solved.iterations;
  report.ppe_residual = solved.relative_residual;
  report.ppe_unknowns = system_.rows();
  if (!solved.converged || !std::isfinite(solved.relative_residual)) {
    // Offending particles: the rows with the largest residual.
    std::vector<double> score(p.size(), 0.0);
    std::vector<double> ax;
    multiply(system_, solution_, ax);
    for (std::int64_t i = 0; i < N; ++i) {
      const std::int32_t r = unknown_[i];
      if (r < 0) continue;
      const double res = std::abs(system_.rhs[r] - ax[r]);
      score[i] = std::isfinite(res) ? res : 1e300;
    }
    std::ostringstream m;
    m << "pressure Poisson equation did not converge: relative residual " << solved.relative_residual
      << " after " << solved.iterations << " iterations (tolerance " << config_.ppe_tolerance << ", limit "
      << config_.ppe_max_iterations << ")";
    throw SimulationFailure(m.str(), worst(score, 100));
  }

  const PostSolveArrays a = post_solve_arrays(p.size());
  const std::span<double> pressure = a.pressure;
  isph::scatter_pressure(p, unknown_, solution_, u_star_, c, dt, pressure);
  const bool corrected = config_.kernel_gradient_correction;
  const std::span<isph::Mat3> L = a.L;
  // The bodies' reactions need L before the corrector; without bodies the corrector sums it in its own pair loop.
  const bool bodies = p.count(Kind::Body) > 0;
  if (bodies) isph::correction_matrices(p, c, corrected ? std::vector<std::uint8_t>{} : surface_, surface_, L);
  // Before the fluid velocities and positions change: the reaction of the same pair terms on body particles.
  if (bodies)
    isph::solid_reaction_forces(p, pressure, L, surface_, corrected, u_star_, eddy_viscosity_, dt, c, body_force_);
  else
    std::vector<Vec3>().swap(body_force_);  // none: no memory for it

  // Corrector (Asai et al. 2012, step 3): uⁿ⁺¹ = u* − (Δt/ρ0) ∇pⁿ⁺¹ (in place of u*), xⁿ⁺¹ = xⁿ + Δt uⁿ⁺¹.
  std::vector<Vec3>& u_new = u_star_;
  isph::apply_pressure_gradient(p, pressure, L, bodies, surface_, corrected, dt, c, u_new);
  const std::span<Vec3> x_new = a.x_new;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < N; ++i) x_new[i] = p.kind[i] == Kind::Fluid ? p.position[i] + u_new[i] * dt : p.position[i];
  if (config_.shifting)
    isph::shift_particles(p, x_new, u_new, surface_, corrected ? L : std::span<const isph::Mat3>{}, c, dt, a.shift,
                          a.du);
  if (config_.collision_distance > 0.0) report.collided = isph::collide_close_pairs(p, x_new, u_new, c, dt, a.du);
  if (constraint_) constraint_(p, x_new, u_new);

  // Failure checks before anything is committed.
  std::vector<std::uint8_t>& bad = bad_;
  bad.assign(p.size(), 0);
  std::int64_t nonfinite = 0, outside = 0;
  double umax2 = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : nonfinite, outside) reduction(max : umax2)
  for (std::int64_t i = 0; i < N; ++i) {
    const Vec3& x = x_new[i];
    const Vec3& u = u_new[i];
    if (!(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z) && std::isfinite(u.x) &&
          std::isfinite(u.y) && std::isfinite(u.z) && std::isfinite(pressure[i]))) {
      bad[i] = 2;
      ++nonfinite;
      continue;
    }
    if (x.x < config_.domain_min.x || x.y < config_.domain_min.y || x.z < config_.domain_min.z ||
        x.x > config_.domain_max.x || x.y > config_.domain_max.y || x.z > config_.domain_max.z) {
      bad[i] = 1;
      ++outside;
    }
    if (p.kind[i] == Kind::Fluid) umax2 = std::max(umax2, norm2(u));
  }
  if (nonfinite > 0 || outside > 0) {
    std::ostringstream m;
    if (nonfinite > 0) m << nonfinite << " particle(s) with NaN or Inf position, velocity or pressure";
    if (nonfinite > 0 && outside > 0) m << "; ";
    if (outside > 0)
      m << outside << " particle(s) left the domain [" << config_.domain_min.x << ", " << config_.domain_max.x
        << "] x [" << config_.domain_min.y << ", " << config_.domain_max.y << "]"
        << (dim == 3 ? " x [" + std::to_string(config_.domain_min.z) + ", " + std::to_string(config_.domain_max.z) + "]" : "");
    std::vector<std::size_t> idx;
    for (std::int64_t i = 0; i < N; ++i)
      if (bad[i] != 0) idx.push_back(static_cast<std::size_t>(i));
    throw SimulationFailure(m.str(), idx);
  }
  report.max_speed = std::sqrt(umax2);

#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < N; ++i) {
    p.position[i] = x_new[i];
    if (p.kind[i] == Kind::Fluid) p.velocity[i] = u_new[i];
    p.pressure[i] = pressure[i];
  }
  times.other += seconds_since(t0);
  return report;
}

}  // namespace inundate::sim
