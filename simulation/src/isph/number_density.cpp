#include <atomic>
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
                         std::vector<std::uint8_t>& surface, std::vector<WallLayer>& layers) {
  const auto N = static_cast<std::int64_t>(p.size());
  const std::vector<Vec3>& x = p.position;
  n.resize(p.size());
  surface.assign(p.size(), 0);
  const double w0 = c.kernel.value(0.0);
  const double limit = c.config.beta * c.n0, sparse = 0.8 * c.n0;
  const double lopsided = 0.25 * c.surface_asymmetry;
  std::int64_t count = 0;
  const bool thin_layers = c.config.hydrostatic_surface && c.config.thin_layers;
  // thin_layers: each fluid particle's wall layer (its column over the wall); a particle is in a thin layer when
  // its column and every fluid neighbour's are thin, so that a film's edge next to a resolved column (a staircase
  // wall's riser, the deeper water) stays in the pressure equation.
  layers.clear();
  if (thin_layers) {
    layers.assign(p.size(), WallLayer{});
#pragma omp parallel for schedule(dynamic, 1024)
    for (std::int64_t i = 0; i < N; ++i)
      if (p.kind[i] == Kind::Fluid) layers[i] = wall_layer(p, c, static_cast<std::size_t>(i));
  }
  const auto thin_column = [&](std::size_t i) { return thin_layer_column(layers[i], c.config.dx); };
  const auto in_thin_layer = [&](std::int64_t i) {
    if (!thin_column(static_cast<std::size_t>(i))) return false;
    for (const std::uint32_t j : c.list.row(i))
      if (p.kind[j] == Kind::Fluid && !thin_column(j)) return false;
    return true;
  };
#pragma omp parallel for schedule(dynamic, 1024) reduction(+ : count)
  for (std::int64_t i = 0; i < N; ++i) {
    if (p.kind[i] != Kind::Fluid) {
      n[i] = w0;  // not used for other kinds
      continue;
    }
    const Vec3 xi = x[i];
    double s = w0;
    Vec3 g{};  // Σ_j ∇W_ij
    for (const std::uint32_t j : c.list.row(i)) {
      const Vec3 xij = xi - x[j];
      const double r = norm(xij);
      s += c.kernel.value(r);
      g += xij * c.kernel.gradient_factor(r);
    }
    n[i] = s;
    if ((s < limit && (s < sparse || norm(g) * c.volume > lopsided)) || (thin_layers && in_thin_layer(i))) {
      surface[i] = 1;
      ++count;
    }
  }
  return count;
}

WallLayer wall_layer(const Particles& p, const StepContext& c, std::size_t i) {
  WallLayer w;
  Vec3 sum{};
  for (const std::uint32_t j : c.list.row(i))
    if (p.kind[j] == Kind::Wall) sum += p.normal[j] * c.kernel.value(norm(p.position[i] - p.position[j]));
  const double length = norm(sum);
  if (length <= 0.0) return w;
  w.normal = sum / length;
  // The nearest wall particle's distance (not its offset along the mean normal, which a staircase wall's risers
  // make uneven) is the particle's height above the wall, Δx/2 less the wall's face.
  // `to_top`: over the fluid particles in the column over particle i (within 0.75Δx of its normal line), which a
  // lattice's column over a slope of up to about 1:1 stays in; a same-row neighbour downslope is not above it.
  double nearest = 1e300, above = 0.0;
  Vec3 to_top{};
  const double column2 = 0.5625 * c.config.dx * c.config.dx;
  for (const std::uint32_t j : c.list.row(i)) {
    const Vec3 xji = p.position[j] - p.position[i];
    if (p.kind[j] == Kind::Wall) {
      nearest = std::min(nearest, norm(xji));
    } else if (p.kind[j] == Kind::Fluid) {
      const double along = dot(xji, w.normal);
      if (norm2(xji - w.normal * along) <= column2 && along > above) {
        above = along;
        to_top = xji;
      }
    }
  }
  w.thickness = nearest + above;
  w.to_top = to_top;
  return w;
}

void thin_layer_pressures(const Particles& p, const StepContext& c, const std::vector<std::uint8_t>& surface,
                          std::span<const WallLayer> layers, std::vector<double>& value) {
  const auto N = static_cast<std::int64_t>(p.size());
  value.assign(p.size(), c.surface_pressure);
  const double rho0 = c.config.density;
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < N; ++i) {
    if (p.kind[i] != Kind::Fluid || !(surface[i] & 1)) continue;
    if (thin_layer_column(layers[i], c.config.dx))
      value[i] += rho0 * std::max(0.0, -dot(c.config.gravity, layers[i].to_top));
  }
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

// Two fluid particles are linked in the PPE, for the search for sealed groups, when their Laplacian weight is at
// least 1% of a lattice neighbour's (Wendland C2 with h = 1.3Δx: closer than 2.26Δx). A clump held to the rest of
// the water by weaker weights alone has a pressure that the solver fixes only up to a huge constant: three
// particles squeezed into a tank's corner by a dam-break front reached 2×10⁸ Pa with the symmetric gradient and
// left the tank. Returns the squared distance.
double link_radius2(const StepContext& c) {
  const double dx = c.config.dx;
  auto weight = [&](double r) { return c.kernel.gradient_factor(r) * r * r / (r * r + c.eta2); };
  const double target = 0.01 * weight(dx);
  double lo = dx, hi = c.kernel.support();
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (std::abs(weight(mid)) >= std::abs(target) ? lo : hi) = mid;
  }
  return lo * lo;
}

inline bool linked(const Particles& p, std::size_t i, std::size_t j, double link2) {
  return norm2(p.position[i] - p.position[j]) < link2;
}

// Marks (reached = 1) every interior fluid particle connected (closer than √link2) through interior fluid to a
// particle of `frontier`: a level-synchronous breadth-first search, each level's particles taken in parallel. The set reached does not
// depend on which thread gets there first, only the order of the next level does.
void reach_from(const Particles& p, const StepContext& c, const std::vector<std::uint8_t>& surface,
                double link2, std::vector<std::uint32_t> frontier, std::vector<std::uint8_t>& reached) {
  std::vector<std::uint32_t> next;
  while (!frontier.empty()) {
    next.clear();
    const auto F = static_cast<std::int64_t>(frontier.size());
#pragma omp parallel
    {
      std::vector<std::uint32_t> mine;
#pragma omp for schedule(dynamic, 256) nowait
      for (std::int64_t k = 0; k < F; ++k) {
        const std::uint32_t i = frontier[k];
        for (const std::uint32_t j : c.list.row(i)) {
          if (p.kind[j] != Kind::Fluid || (surface[j] & 1) || !linked(p, i, j, link2)) continue;
          std::atomic_ref<std::uint8_t> r(reached[j]);
          if (r.load(std::memory_order_relaxed) == 0 && r.exchange(1, std::memory_order_relaxed) == 0) mine.push_back(j);
        }
      }
#pragma omp critical
      next.insert(next.end(), mine.begin(), mine.end());
    }
    frontier.swap(next);
  }
}

// Each connected group (links closer than √link2) of the interior fluid particles not `reached` (so none touches the
// free surface) gets its sparsest particle as a free-surface particle (the first such in the search from the group's
// lowest index). The search marks the groups it walks as reached.
std::int64_t anchor_sealed_groups(const Particles& p, const std::vector<double>& n, const StepContext& c, double link2,
                                  std::vector<std::uint8_t>& reached, std::vector<std::uint8_t>& surface) {
  const std::size_t N = p.size();
  std::vector<std::size_t> stack;
  std::int64_t anchored = 0;
  for (std::size_t seed = 0; seed < N; ++seed) {
    if (p.kind[seed] != Kind::Fluid || (surface[seed] & 1) || reached[seed]) continue;
    std::size_t sparsest = seed;
    stack.assign(1, seed);
    reached[seed] = 1;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      if (n[i] < n[sparsest]) sparsest = i;
      for (const std::uint32_t j : c.list.row(i)) {
        if (p.kind[j] != Kind::Fluid || (surface[j] & 1) || reached[j] || !linked(p, i, j, link2)) continue;
        reached[j] = 1;
        stack.push_back(j);
      }
    }
    surface[sparsest] = 1;
    ++anchored;
    // Its neighbours are now next to the surface.
    for (const std::uint32_t j : c.list.row(sparsest)) {
      if (p.kind[j] == Kind::Fluid && !(surface[j] & 1)) surface[j] = 2;
    }
  }
  return anchored;
}

}  // namespace

std::int64_t complete_free_surface(const Particles& p, const std::vector<double>& n, const StepContext& c,
                                   std::vector<std::uint8_t>& surface) {
  const auto N = static_cast<std::int64_t>(p.size());
  // Fluid particles within the support of a free-surface fluid particle: "near the surface".
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < N; ++i) {
    if (p.kind[i] != Kind::Fluid || surface[i] & 1) continue;
    for (const std::uint32_t j : c.list.row(i)) {
      if (p.kind[j] == Kind::Fluid && (surface[j] & 1)) {
        surface[i] = 2;
        break;
      }
    }
  }
  // Every connected group of interior fluid particles must touch the free surface, or its pressure is fixed
  // only up to a constant (a pure Neumann problem: the PPE is singular). A group that does not — fluid sealed
  // in by walls, or a clump that the criteria above left without surface — gets its sparsest particle as a
  // free-surface (Dirichlet) particle.
  // The groups that do are found by a parallel search from the particles next to the surface (a serial search
  // over every group took 0.2 s a step at 10⁶ particles).
  std::vector<std::uint8_t> reached(p.size(), 0);
  std::vector<std::uint32_t> frontier;
  const double link2 = link_radius2(c);
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < N; ++i) {
    if (surface[i] != 2) continue;
    for (const std::uint32_t j : c.list.row(i)) {
      if (p.kind[j] == Kind::Fluid && (surface[j] & 1) && linked(p, static_cast<std::size_t>(i), j, link2)) {
        reached[i] = 1;
        break;
      }
    }
  }
  for (std::int64_t i = 0; i < N; ++i)
    if (reached[i]) frontier.push_back(static_cast<std::uint32_t>(i));
  reach_from(p, c, surface, link2, std::move(frontier), reached);
  return anchor_sealed_groups(p, n, c, link2, reached, surface);
}

}  // namespace inundate::sim::isph
