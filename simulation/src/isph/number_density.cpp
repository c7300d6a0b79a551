#include <cmath>

#include "steps.hpp"

namespace inundate::sim::isph {

void lattice_operator_scales(const Kernel& kernel, double dx, double eta2, double& gradient_scale,
                             double& laplacian_scale) {
  const int d = kernel.dimension();
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx));
  const int kz = d == 3 ? reach : 0;
  const double V = std::pow(dx, d);
  double gx = 0.0, lap = 0.0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int k = -kz; k <= kz; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        const double x = i * dx, r2 = dx * dx * double(i * i + j * j + k * k), r = std::sqrt(r2);
        const double f = kernel.gradient_factor(r);
        gx += V * f * x * x;                       // Σ V (∇W)_x (x_j − x_i)_x → should be −1... sign below
        lap += 2.0 * V * f * r2 / (r2 + eta2) * r2;  // ⟨∇²|x|²⟩ → should be −2d with this sign
      }
  gradient_scale = -1.0 / gx;
  laplacian_scale = -2.0 * d / lap;
}

void number_density(const std::vector<Vec3>& x, const StepContext& c, std::vector<double>& n) {
  const auto N = static_cast<std::int64_t>(x.size());
  n.resize(x.size());
  const double w0 = c.kernel.value(0.0);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < N; ++i) {
    double s = w0;
    for (std::int64_t q = c.list.begin(i); q < c.list.end(i); ++q) s += c.kernel.value(norm(x[i] - x[c.list.index[q]]));
    n[i] = s;
  }
}

std::int64_t detect_free_surface(const Particles& p, const std::vector<double>& n, const StepContext& c,
                                 std::vector<std::uint8_t>& surface) {
  const auto N = static_cast<std::int64_t>(p.size());
  surface.assign(p.size(), 0);
  const double limit = c.config.beta * c.n0;
  std::int64_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::int64_t i = 0; i < N; ++i) {
    const Kind k = p.kind[i];
    if ((k == Kind::Fluid || k == Kind::Wall || k == Kind::Body) && n[i] < limit) {
      surface[i] = 1;
      if (k == Kind::Fluid) ++count;
    }
  }
  // Fluid particles within the support of a free-surface fluid particle: "near the surface".
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < N; ++i) {
    if (p.kind[i] != Kind::Fluid || surface[i] & 1) continue;
    for (std::int64_t q = c.list.begin(i); q < c.list.end(i); ++q) {
      const auto j = c.list.index[q];
      if (p.kind[j] == Kind::Fluid && (surface[j] & 1)) {
        surface[i] = 2;
        break;
      }
    }
  }
  return count;
}

}  // namespace inundate::sim::isph
