#include "inundate/simulation/gauges.hpp"
#include "inundate/simulation/block_sums.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace inundate::sim {
namespace {

// The fluid particles of the largest body of water: the largest connected component of the graph whose edges
// are the fluid pairs closer than `support` (union–find, the smaller index as root, so the same on any number
// of threads). A front measured over it is the edge of the water body, not of spray or a few particles that
// detached from the runup tongue and slide on up the beach ahead of it.
std::vector<std::uint8_t> largest_water_body(const Particles& p, const NeighbourList& list, double support) {
  const std::size_t n = p.size();
  std::vector<std::uint32_t> root(n);
  std::iota(root.begin(), root.end(), 0u);
  auto find = [&](std::uint32_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    for (const std::uint32_t j : list.row(i)) {
      if (j <= i || p.kind[j] != Kind::Fluid || !(norm(p.position[i] - p.position[j]) < support)) continue;
      const std::uint32_t a = find(static_cast<std::uint32_t>(i)), b = find(j);
      if (a != b) root[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<std::uint32_t> size(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (p.kind[i] == Kind::Fluid) ++size[find(static_cast<std::uint32_t>(i))];
  const auto best = static_cast<std::uint32_t>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<std::uint8_t> in_body(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    in_body[i] = p.kind[i] == Kind::Fluid && find(static_cast<std::uint32_t>(i)) == best;
  return in_body;
}

// Σ over the particles closer than `support` to `at` of term(i, W(r)) (four components), in fixed blocks
// (block_sums.hpp): the same bits on any number of threads.
template <class Term>
std::array<double, 4> weighted_sums_near(const Particles& p, const Vec3& at, double support, const Kernel& kernel,
                                       Term term) {
  return block_sums<4>(static_cast<std::int64_t>(p.size()), [&](std::int64_t i) {
    const double r = norm(p.position[i] - at);
    return r < support ? term(static_cast<std::size_t>(i), kernel.value(r)) : std::array<double, 4>{};
  });
}

}  // namespace

GaugeSampler::GaugeSampler(std::vector<GaugeDefinition> gauges, const Kernel& kernel, double dx)
    : gauges_(std::move(gauges)), kernel_(kernel), dx_(dx) {}

std::vector<std::string> GaugeSampler::column_names(int dimension) const {
  std::vector<std::string> names;
  for (const auto& g : gauges_) {
    if (g.kind != GaugeKind::Velocity) {
      names.push_back(g.name);
      continue;
    }
    names.push_back(g.name + ".u");
    names.push_back(g.name + ".v");
    if (dimension == 3) names.push_back(g.name + ".w");
  }
  return names;
}

std::vector<double> GaugeSampler::sample(const Particles& p, const NeighbourList& list) const {
  const auto N = static_cast<std::int64_t>(p.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> out;
  if (gauges_.empty()) return out;
  const double support = kernel_.support();
  const int vertical = p.dimension - 1;

  // Connected fluid particles: at least two fluid neighbours within the support.
  std::vector<std::uint8_t> connected(p.size(), 0);
  bool need_connected = false;
  for (const auto& g : gauges_)
    need_connected = need_connected || (g.kind != GaugeKind::Pressure && g.kind != GaugeKind::Velocity);
  if (need_connected) {
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < N; ++i) {
      if (p.kind[i] != Kind::Fluid) continue;
      int count = 0;
      for (const std::uint32_t j : list.row(i)) {
        if (p.kind[j] == Kind::Fluid && norm(p.position[i] - p.position[j]) < support) ++count;
        if (count >= 2) break;
      }
      connected[i] = count >= 2;
    }
  }

  auto water_level = [&](const GaugeDefinition& def) {
    double top = -std::numeric_limits<double>::infinity();
    const double h = kernel_.h();
#pragma omp parallel for schedule(static) reduction(max : top)
    for (std::int64_t i = 0; i < N; ++i) {
      if (!connected[i]) continue;
      double d2 = 0.0;
      for (int a = 0; a < vertical; ++a) {
        const double d = p.position[i][a] - def.position[a];
        d2 += d * d;
      }
      if (d2 <= h * h) top = std::max(top, p.position[i][vertical]);
    }
    return std::isfinite(top) ? top + 0.5 * dx_ : nan;
  };
  std::vector<std::uint8_t> body;  // the largest water body, found at the first front gauge
  for (std::size_t g = 0; g < gauges_.size(); ++g) {
    const GaugeDefinition& def = gauges_[g];
    out.push_back(nan);
    switch (def.kind) {
      case GaugeKind::Front: {
        if (body.empty()) body = largest_water_body(p, list, support);
        double best = -std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(max : best)
        for (std::int64_t i = 0; i < N; ++i)
          if (connected[i] && body[i]) best = std::max(best, def.direction * (p.position[i][def.axis] - def.position[def.axis]));
        if (std::isfinite(best)) out.back() = best + 0.5 * dx_;
        break;
      }
      case GaugeKind::WaterLevel: out.back() = water_level(def); break;
      case GaugeKind::Depth: {
        const double level = water_level(def);
        out.back() = std::isfinite(level) ? std::max(0.0, level - def.bed) : 0.0;
        break;
      }
      case GaugeKind::Velocity: {
        // Σ w, Σ w u: sums over fixed blocks of particles, then the blocks in order (bitwise the same on any
        // number of threads, as the state is).
        const std::array<double, 4> sum = weighted_sums_near(p, def.position, support, kernel_, [&](std::size_t i, double w) {
          return p.kind[i] == Kind::Fluid ? std::array<double, 4>{w, w * p.velocity[i].x, w * p.velocity[i].y, w * p.velocity[i].z}
                                          : std::array<double, 4>{};
        });
        const double sw = sum[0];
        out.back() = sw > 0.0 ? sum[1] / sw : nan;
        out.push_back(sw > 0.0 ? sum[2] / sw : nan);
        if (p.dimension == 3) out.push_back(sw > 0.0 ? sum[3] / sw : nan);
        break;
      }
      case GaugeKind::Pressure: {
        const std::array<double, 4> sum = weighted_sums_near(p, def.position, support, kernel_, [&](std::size_t i, double w) {
          const Kind k = p.kind[i];
          return k == Kind::Fluid || k == Kind::Wall ? std::array<double, 4>{w, w * p.pressure[i], 0, 0}
                                                     : std::array<double, 4>{};
        });
        if (sum[0] > 0.0) out.back() = sum[1] / sum[0];
        break;
      }
    }
  }
  return out;
}

}  // namespace inundate::sim
