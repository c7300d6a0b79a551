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

std::int64_t kernel_sums(const Particles& p, const StepContext& c, std::vector<double>& n,
                         std::vector<std::uint8_t>& surface, std::vector<Mat3>& bracket) {
  const auto N = static_cast<std::int64_t>(p.size());
  const std::vector<Vec3>& x = p.position;
  n.resize(p.size());
  surface.assign(p.size(), 0);
  bracket.resize(p.size());
  const double w0 = c.kernel.value(0.0);
  const double limit = c.config.beta * c.n0, sparse = 0.8 * c.n0;
  const double lopsided = 0.25 * c.surface_asymmetry;
  std::int64_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::int64_t i = 0; i < N; ++i) {
    const Vec3 xi = x[i];
    double s = w0;
    if (p.kind[i] != Kind::Fluid) {
      for (std::int64_t q = c.list.begin(i); q < c.list.end(i); ++q) s += c.kernel.value(norm(xi - x[c.list.index[q]]));
      n[i] = s;
      continue;
    }
    Vec3 g{};   // Σ_j ∇W_ij
    Mat3 m{};   // Σ_j V ∇W_ij ⊗ (x_j − x_i)
    for (std::int64_t q = c.list.begin(i); q < c.list.end(i); ++q) {
      const Vec3 xij = xi - x[c.list.index[q]];
      const double r = norm(xij);
      s += c.kernel.value(r);
      const Vec3 gw = c.kernel.gradient(xij, r);
      g += gw;
      const Vec3 gv = gw * c.volume;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) m[3 * a + b] -= gv[a] * xij[b];
    }
    n[i] = s;
    bracket[i] = m;
    if (s < limit && (s < sparse || norm(g) * c.volume > lopsided)) {
      surface[i] = 1;
      ++count;
    }
  }
  return count;
}

double lattice_surface_asymmetry(const Kernel& kernel, double dx) {
  const int d = kernel.dimension();
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx));
  const int kz = d == 3 ? reach : 0;
  const double V = std::pow(dx, d);
  double g = 0.0;  // vertical component; the others cancel
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int k = -kz; k <= kz; ++k) {
        const int vertical = d == 3 ? k : j;
        if (vertical > 0 || (i == 0 && j == 0 && k == 0)) continue;  // the lattice below and beside
        const double r = dx * std::sqrt(double(i * i + j * j + k * k));
        g += V * kernel.gradient_factor(r) * (-vertical * dx);  // ∇W_ij = F(r) (x_i − x_j)
      }
  return std::abs(g);
}

namespace {

std::int64_t anchor_sealed_groups(const Particles& p, const std::vector<double>& n, const StepContext& c,
                                  std::vector<std::uint8_t>& surface) {
  const std::size_t N = p.size();
  std::vector<std::int32_t> group(N, -1);
  std::vector<std::size_t> stack;
  std::int64_t anchored = 0;
  std::int32_t groups = 0;
  for (std::size_t seed = 0; seed < N; ++seed) {
    if (p.kind[seed] != Kind::Fluid || (surface[seed] & 1) || group[seed] >= 0) continue;
    bool touches_surface = false;
    std::size_t sparsest = seed;
    stack.assign(1, seed);
    group[seed] = groups;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      if (n[i] < n[sparsest]) sparsest = i;
      for (std::int64_t q = c.list.begin(i); q < c.list.end(i); ++q) {
        const auto j = c.list.index[q];
        if (p.kind[j] != Kind::Fluid) continue;
        if (surface[j] & 1) {
          touches_surface = true;
        } else if (group[j] < 0) {
          group[j] = groups;
          stack.push_back(j);
        }
      }
    }
    if (!touches_surface) {
      surface[sparsest] = 1;
      ++anchored;
    }
    ++groups;
  }
  return anchored;
}

}  // namespace

std::int64_t complete_free_surface(const Particles& p, const std::vector<double>& n, const StepContext& c,
                                   std::vector<std::uint8_t>& surface) {
  const auto N = static_cast<std::int64_t>(p.size());
  std::int64_t count = 0;
  // Every connected group of interior fluid particles must touch the free surface, or its pressure is fixed
  // only up to a constant (a pure Neumann problem: the PPE is singular). A group that does not — fluid sealed
  // in by walls, or a clump that the criteria above left without surface — gets its sparsest particle as p = 0.
  count += anchor_sealed_groups(p, n, c, surface);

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
