#include "inundate/simulation/fields/max_fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace inundate::sim::fields {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double sample_ground(const GroundSamples& g, double x, double y) {
  if (g.height == nullptr || g.height->empty() || g.nx <= 0 || g.ny <= 0 || !(g.cell > 0)) return kNaN;
  const auto at = [&](int i, int j) { return static_cast<double>((*g.height)[static_cast<std::size_t>(j) * g.nx + i]); };
  const double fx = std::clamp((x - g.x0) / g.cell, 0.0, static_cast<double>(g.nx - 1));
  const double fy = g.ny == 1 ? 0.0 : std::clamp((y - g.y0) / g.cell, 0.0, static_cast<double>(g.ny - 1));
  const int i0 = std::min(static_cast<int>(std::floor(fx)), std::max(g.nx - 2, 0));
  const int j0 = std::min(static_cast<int>(std::floor(fy)), std::max(g.ny - 2, 0));
  const int i1 = std::min(i0 + 1, g.nx - 1), j1 = std::min(j0 + 1, g.ny - 1);
  const double tx = fx - i0, ty = fy - j0;
  const double south = at(i0, j0) * (1 - tx) + at(i1, j0) * tx;
  if (g.ny == 1) return south;
  const double north = at(i0, j1) * (1 - tx) + at(i1, j1) * tx;
  return south * (1 - ty) + north * ty;
}

bool inside_footprint(const Footprint& footprint, double x, double y) {
  bool inside = false;
  for (const Ring& ring : footprint) {
    const std::size_t n = ring.size();
    for (std::size_t a = 0, b = n - 1; a < n; b = a++) {
      const auto& p = ring[a];
      const auto& q = ring[b];
      if ((p[1] > y) != (q[1] > y) && x < (q[0] - p[0]) * (y - p[1]) / (q[1] - p[1]) + p[0]) inside = !inside;
    }
  }
  return inside;
}

double footprint_distance(const Footprint& footprint, double x, double y) {
  if (inside_footprint(footprint, x, y)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (const Ring& ring : footprint)
    for (std::size_t a = 0; a < ring.size(); ++a) {
      const auto& p = ring[a];
      const auto& q = ring[(a + 1) % ring.size()];
      const double vx = q[0] - p[0], vy = q[1] - p[1];
      const double len2 = vx * vx + vy * vy;
      const double t = len2 > 0 ? std::clamp(((x - p[0]) * vx + (y - p[1]) * vy) / len2, 0.0, 1.0) : 0.0;
      d = std::min(d, std::hypot(x - (p[0] + t * vx), y - (p[1] + t * vy)));
    }
  return d;
}

MapGrid grid_over(double lo_x, double lo_y, double hi_x, double hi_y, double cell, int dimension) {
  if (!(cell > 0)) throw std::invalid_argument("map cell size " + std::to_string(cell) + " is not positive");
  MapGrid g;
  g.cell = cell;
  g.x0 = lo_x;
  g.nx = std::max(1, static_cast<int>(std::ceil((hi_x - lo_x) / cell - 1e-9)));
  if (dimension == 3) {
    g.y0 = lo_y;
    g.ny = std::max(1, static_cast<int>(std::ceil((hi_y - lo_y) / cell - 1e-9)));
  } else {
    g.y0 = 0;
    g.ny = 1;
  }
  return g;
}

MaxFields::MaxFields(const MapGrid& grid, int dimension, double dx, double threshold, const GroundSamples& ground,
                     double floor, const std::vector<Footprint>& buildings) {
  s_.grid = grid;
  s_.dimension = dimension;
  s_.dx = dx;
  s_.threshold = threshold;
  s_.last_update_time = kNaN;
  const std::size_t n = grid.size();
  s_.ground.assign(n, floor);
  s_.building.assign(n, 0);
  s_.depth_max.assign(n, kNaN);
  s_.speed_max.assign(n, kNaN);
  s_.momentum_flux_max.assign(n, kNaN);
  s_.arrival_time.assign(n, kNaN);
  s_.duration.assign(n, 0.0);
  const bool has_ground = ground.height != nullptr && !ground.height->empty();
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * grid.nx + i;
      const double x = grid.centre_x(i), y = grid.centre_y(j);
      if (has_ground) s_.ground[k] = sample_ground(ground, x, y);
      if (dimension != 3) continue;
      for (const Footprint& f : buildings) {
        if (inside_footprint(f, x, y)) {
          s_.building[k] = 1;
          break;
        }
      }
    }
  }
}

void MaxFields::update(const Particles& p, double time) {
  const MapGrid& g = s_.grid;
  const std::size_t n = g.size();
  const int up = s_.dimension == 3 ? 2 : 1;
  top_.assign(n, -std::numeric_limits<double>::infinity());
  speed_.assign(n, 0.0);
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (!p.is_water(a)) continue;  // open-boundary buffers are water too
    const Vec3& x = p.position[a];
    const double fi = std::floor((x[0] - g.x0) / g.cell);
    if (!(fi >= 0 && fi < g.nx)) continue;
    int j = 0;
    if (s_.dimension == 3) {
      const double fj = std::floor((x[1] - g.y0) / g.cell);
      if (!(fj >= 0 && fj < g.ny)) continue;
      j = static_cast<int>(fj);
    }
    const std::size_t k = static_cast<std::size_t>(j) * g.nx + static_cast<std::size_t>(fi);
    top_[k] = std::max(top_[k], x[up]);
    speed_[k] = std::max(speed_[k], norm(p.velocity[a]));
  }
  const double since = std::isnan(s_.last_update_time) ? 0.0 : time - s_.last_update_time;
  for (std::size_t k = 0; k < n; ++k) {
    if (s_.building[k] || !std::isfinite(top_[k]) || std::isnan(s_.ground[k])) continue;
    const double h = top_[k] + 0.5 * s_.dx - s_.ground[k];
    const double u = speed_[k];
    const double flux = std::max(h, 0.0) * u * u;
    s_.depth_max[k] = std::isnan(s_.depth_max[k]) ? h : std::max(s_.depth_max[k], h);
    s_.speed_max[k] = std::isnan(s_.speed_max[k]) ? u : std::max(s_.speed_max[k], u);
    s_.momentum_flux_max[k] = std::isnan(s_.momentum_flux_max[k]) ? flux : std::max(s_.momentum_flux_max[k], flux);
    if (h > s_.threshold) {
      if (std::isnan(s_.arrival_time[k])) s_.arrival_time[k] = time;
      s_.duration[k] += since;
    }
  }
  s_.last_update_time = time;
  ++s_.updates;
}

}  // namespace inundate::sim::fields
