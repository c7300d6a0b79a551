#include "inundate/simulation/bodies/drag_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace inundate::sim {
namespace {

int vertical_axis(int dimension) { return dimension == 3 ? 2 : 1; }

// Body axis a of the box in world coordinates.
Vec3 body_axis(const RigidBody& b, int a) {
  Vec3 e{};
  e[a] = 1.0;
  return rotate(b.orientation, e);
}

// The box's half extent along world axis w.
double world_half_extent(const RigidBody& b, const DragBody& d, int w) {
  double e = 0.0;
  for (int a = 0; a < b.dimension; ++a) e += d.half_extents[a] * std::abs(body_axis(b, a)[w]);
  return e;
}

double horizontal_half_diagonal(const RigidBody& b, const DragBody& d) {
  const double ex = world_half_extent(b, d, 0);
  const double ey = b.dimension == 3 ? world_half_extent(b, d, 1) : 0.0;
  return std::sqrt(ex * ex + ey * ey);
}

}  // namespace

VerticalExtent vertical_extent(const RigidBody& body, const DragBody& d) {
  const int v = vertical_axis(body.dimension);
  const double half = world_half_extent(body, d, v);
  return {body.position[v] - half, 2.0 * half};
}

double submerged_fraction(const RigidBody& body, const DragBody& d, const LocalFlow& flow) {
  if (!flow.wet) return 0.0;
  const VerticalExtent e = vertical_extent(body, d);
  if (!(e.height > 0.0)) return 0.0;
  return std::clamp((flow.surface - e.bottom) / e.height, 0.0, 1.0);
}

double projected_area(const RigidBody& body, const DragBody& d, const Vec3& direction, double fraction) {
  const int dim = body.dimension, v = vertical_axis(dim);
  double area = 0.0;
  for (int a = 0; a < dim; ++a) {
    // The face normal to body axis a: its area (2D: length per metre) and how much of it is under water; a
    // face turned up or down (|a·vertical| = 1) is wet as a whole, an upright one over the fraction φ.
    double face = 1.0;
    for (int b = 0; b < dim; ++b)
      if (b != a) face *= 2.0 * d.half_extents[b];
    const Vec3 axis = body_axis(body, a);
    const double up = std::abs(axis[v]);
    area += face * std::abs(dot(direction, axis)) * (fraction * (1.0 - up) + up);
  }
  return area;
}

Vec3 drag_and_buoyancy(const RigidBody& body, const DragBody& d, const LocalFlow& flow, double rho,
                       const Vec3& gravity, double dt) {
  const double phi = submerged_fraction(body, d, flow);
  if (phi <= 0.0 || body.fixed()) return {};
  Vec3 force = gravity * (-rho * d.volume * phi);
  Vec3 relative = flow.velocity - body.velocity;
  if (body.dimension == 2) relative.z = 0.0;
  const double speed = norm(relative);
  if (speed > 0.0) {
    const double area = projected_area(body, d, relative / speed, phi);
    const double k = 0.5 * rho * d.drag_coefficient * area * speed * body.inverse_mass;  // 1/s
    force += relative * (body.mass * k / (1.0 + k * dt));
  }
  return force;
}

std::vector<LocalFlow> sample_local_flows(const Particles& p, const std::vector<RigidBody>& bodies,
                                          std::span<const DragBody> drag, double dx) {
  std::vector<LocalFlow> flows(drag.size());
  if (drag.empty()) return flows;
  const int dim = p.dimension, v = vertical_axis(dim), horizontal = dim - 1;
  // The bodies' sampling discs on a dense horizontal grid of cells as wide as the largest radius: a particle
  // can only be within reach of the bodies whose centre is in its cell or in the cells around it.
  std::vector<double> radius(drag.size());
  double cell = dx;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (std::size_t k = 0; k < drag.size(); ++k) {
    const RigidBody& b = bodies.at(static_cast<std::size_t>(drag[k].body));
    radius[k] = horizontal_half_diagonal(b, drag[k]) + 1.5 * dx;
    cell = std::max(cell, radius[k]);
    for (int a = 0; a < horizontal; ++a) lo[a] = std::min(lo[a], b.position[a]), hi[a] = std::max(hi[a], b.position[a]);
  }
  const int nx = static_cast<int>(std::floor((hi[0] - lo[0]) / cell)) + 1;
  const int ny = horizontal == 2 ? static_cast<int>(std::floor((hi[1] - lo[1]) / cell)) + 1 : 1;
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(nx) * ny);
  auto cell_index = [&](double x, int a) { return static_cast<int>(std::floor((x - lo[a]) / cell)); };
  for (std::size_t k = 0; k < drag.size(); ++k) {
    const Vec3& c = bodies[static_cast<std::size_t>(drag[k].body)].position;
    const int i = cell_index(c[0], 0), j = horizontal == 2 ? cell_index(c[1], 1) : 0;
    grid[static_cast<std::size_t>(j) * nx + i].push_back(static_cast<int>(k));
  }

  std::vector<std::vector<std::uint32_t>> near(drag.size());
  for (std::size_t s = 0; s < p.size(); ++s) {
    if (!p.is_water(s)) continue;
    const Vec3& x = p.position[s];
    const int i = cell_index(x[0], 0), j = horizontal == 2 ? cell_index(x[1], 1) : 0;
    for (int dj = (horizontal == 2 ? -1 : 0); dj <= (horizontal == 2 ? 1 : 0); ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int ci = i + di, cj = j + dj;
        if (ci < 0 || cj < 0 || ci >= nx || cj >= ny) continue;
        for (int k : grid[static_cast<std::size_t>(cj) * nx + ci]) {
          const Vec3& c = bodies[static_cast<std::size_t>(drag[k].body)].position;
          double r2 = 0.0;
          for (int a = 0; a < horizontal; ++a) r2 += (x[a] - c[a]) * (x[a] - c[a]);
          if (r2 < radius[k] * radius[k]) near[k].push_back(static_cast<std::uint32_t>(s));
        }
      }
  }

  const double link2 = 1.5 * dx * 1.5 * dx;
  for (std::size_t k = 0; k < drag.size(); ++k) {
    const RigidBody& b = bodies[static_cast<std::size_t>(drag[k].body)];
    const std::vector<std::uint32_t>& list = near[k];
    LocalFlow& f = flows[k];
    // The surface: the highest particle with two others within 1.5 Δx (a lone splash particle is not the sea),
    // tried from the top down, so only the splash above it is tested (ties: the first in particle order).
    std::vector<char> rejected(list.size(), 0);
    double top = -1e300;
    for (std::size_t tries = 0; tries < list.size(); ++tries) {
      std::size_t best = list.size();
      for (std::size_t a = 0; a < list.size(); ++a)
        if (!rejected[a] && (best == list.size() || p.position[list[a]][v] > p.position[list[best]][v])) best = a;
      if (best == list.size()) break;
      const std::uint32_t s = list[best];
      int links = 0;
      for (std::uint32_t t : list)
        if (t != s && norm2(p.position[t] - p.position[s]) < link2 && ++links >= 2) break;
      if (links >= 2) {
        top = p.position[s][v];
        break;
      }
      rejected[best] = 1;
    }
    if (top < -1e299) continue;
    f.wet = true;
    f.surface = top + 0.5 * dx;
    // The velocity: the water beside the body, from 1.5 Δx below its bottom to Δx/2 above its top.
    const VerticalExtent e = vertical_extent(b, drag[k]);
    const double ceiling = e.bottom + e.height + 0.5 * dx, floor = e.bottom - 1.5 * dx;
    double sw = 0.0;
    Vec3 su{};
    for (std::uint32_t s : list) {
      const Vec3& x = p.position[s];
      if (x[v] > ceiling || x[v] < floor) continue;
      double r2 = 0.0;
      for (int a = 0; a < horizontal; ++a) r2 += (x[a] - b.position[a]) * (x[a] - b.position[a]);
      const double q = 1.0 - std::sqrt(r2) / radius[k];
      const double w = q * q;
      sw += w;
      su += p.velocity[s] * w;
      ++f.samples;
    }
    if (sw > 0.0) f.velocity = su / sw;
  }
  return flows;
}

}  // namespace inundate::sim
