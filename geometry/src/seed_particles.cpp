#include "inundate/geometry/seed_particles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

#include "inundate/simulation/neighbours.hpp"

namespace inundate::geometry {
namespace {

using sim::Vec3;
namespace sc = scenarios;

Vec3 to_vec(const sc::Vec& v) { return {v[0], v[1], v[2]}; }

// x_world = R x_local + t
struct Affine {
  std::array<double, 9> R{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 t{};
  Vec3 apply(const Vec3& x) const {
    return Vec3{R[0] * x.x + R[1] * x.y + R[2] * x.z, R[3] * x.x + R[4] * x.y + R[5] * x.z,
                R[6] * x.x + R[7] * x.y + R[8] * x.z} + t;
  }
  Vec3 rotate(const Vec3& x) const { return apply(x) - t; }
  Vec3 inverse(const Vec3& y) const {  // Rᵀ (y − t)
    const Vec3 d = y - t;
    return {R[0] * d.x + R[3] * d.y + R[6] * d.z, R[1] * d.x + R[4] * d.y + R[7] * d.z,
            R[2] * d.x + R[5] * d.y + R[8] * d.z};
  }
  Affine then(const Affine& local) const {  // this ∘ local
    Affine out;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double s = 0.0;
        for (int k = 0; k < 3; ++k) s += R[3 * i + k] * local.R[3 * k + j];
        out.R[3 * i + j] = s;
      }
    out.t = apply(local.t);
    return out;
  }
};

Affine from_transform(const sc::Transform& tr) {
  const double d2r = std::numbers::pi / 180.0;
  const double ax = tr.rotation_deg[0] * d2r, ay = tr.rotation_deg[1] * d2r, az = tr.rotation_deg[2] * d2r;
  const std::array<double, 9> Rx{1, 0, 0, 0, std::cos(ax), -std::sin(ax), 0, std::sin(ax), std::cos(ax)};
  const std::array<double, 9> Ry{std::cos(ay), 0, std::sin(ay), 0, 1, 0, -std::sin(ay), 0, std::cos(ay)};
  const std::array<double, 9> Rz{std::cos(az), -std::sin(az), 0, std::sin(az), std::cos(az), 0, 0, 0, 1};
  auto mul = [](const std::array<double, 9>& a, const std::array<double, 9>& b) {
    std::array<double, 9> c{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
    return c;
  };
  Affine a;
  a.R = mul(Rz, mul(Ry, Rx));
  a.t = to_vec(tr.translation);
  return a;
}

// Signed distance to an axis-aligned box (negative inside).
double box_sdf(const Vec3& x, const Vec3& lo, const Vec3& hi, int dim) {
  double outside2 = 0.0, inside = -std::numeric_limits<double>::max();
  for (int d = 0; d < dim; ++d) {
    const double c = 0.5 * (lo[d] + hi[d]), e = 0.5 * (hi[d] - lo[d]);
    const double q = std::abs(x[d] - c) - e;
    if (q > 0) outside2 += q * q;
    inside = std::max(inside, q);
  }
  return outside2 > 0 ? std::sqrt(outside2) : inside;
}

// One solid of the scene, in its own frame. `wet_depth` is the distance from the side where fluid may
// be (for a tank: the cavity), used to tell wall from dummy layers and to orient normals.
struct Solid {
  virtual ~Solid() = default;
  virtual bool contains(const Vec3& local) const = 0;
  virtual double wet_depth(const Vec3& local) const = 0;
  virtual double clearance(const Vec3& local) const = 0;  // distance from a point outside to the solid
  virtual void bounds(Vec3& lo, Vec3& hi) const = 0;
  Affine frame;
  std::string name;
};

struct SolidBox final : Solid {
  Vec3 lo, hi;
  int dim;
  bool contains(const Vec3& x) const override { return box_sdf(x, lo, hi, dim) < 0.0; }
  double wet_depth(const Vec3& x) const override { return -box_sdf(x, lo, hi, dim); }
  double clearance(const Vec3& x) const override { return box_sdf(x, lo, hi, dim); }
  void bounds(Vec3& a, Vec3& b) const override { a = lo; b = hi; }
};

// A tank: the walls around a cavity, `thickness` thick, open on the chosen faces.
struct HollowBox final : Solid {
  Vec3 lo, hi, outer_lo, outer_hi;
  int dim;
  bool contains(const Vec3& x) const override {
    return box_sdf(x, outer_lo, outer_hi, dim) < 0.0 && box_sdf(x, lo, hi, dim) >= 0.0;
  }
  double wet_depth(const Vec3& x) const override { return box_sdf(x, lo, hi, dim); }
  double clearance(const Vec3& x) const override {
    return std::max(box_sdf(x, outer_lo, outer_hi, dim), -box_sdf(x, lo, hi, dim));
  }
  void bounds(Vec3& a, Vec3& b) const override { a = outer_lo; b = outer_hi; }
};

struct SolidPolygon final : Solid {
  std::vector<std::array<double, 2>> v;
  bool inside(const Vec3& x) const {  // even-odd rule
    bool in = false;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
      if ((v[i][1] > x.y) != (v[j][1] > x.y) &&
          x.x < (v[j][0] - v[i][0]) * (x.y - v[i][1]) / (v[j][1] - v[i][1]) + v[i][0])
        in = !in;
    }
    return in;
  }
  double edge_distance(const Vec3& x) const {
    double best = std::numeric_limits<double>::max();
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
      const double ex = v[i][0] - v[j][0], ey = v[i][1] - v[j][1];
      const double len2 = ex * ex + ey * ey;
      double t = len2 > 0 ? ((x.x - v[j][0]) * ex + (x.y - v[j][1]) * ey) / len2 : 0.0;
      t = std::clamp(t, 0.0, 1.0);
      const double dx = x.x - (v[j][0] + t * ex), dy = x.y - (v[j][1] + t * ey);
      best = std::min(best, std::sqrt(dx * dx + dy * dy));
    }
    return best;
  }
  bool contains(const Vec3& x) const override { return inside(x); }
  double wet_depth(const Vec3& x) const override { return inside(x) ? edge_distance(x) : -edge_distance(x); }
  double clearance(const Vec3& x) const override { return inside(x) ? -edge_distance(x) : edge_distance(x); }
  void bounds(Vec3& a, Vec3& b) const override {
    a = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), 0};
    b = {-a.x, -a.y, 0};
    for (const auto& p : v) {
      a.x = std::min(a.x, p[0]); a.y = std::min(a.y, p[1]);
      b.x = std::max(b.x, p[0]); b.y = std::max(b.y, p[1]);
    }
  }
};

struct WaterRegion {
  Affine frame;
  Vec3 lo, hi, velocity;
  std::string name;
  std::size_t count = 0;
};

struct Scene {
  std::vector<std::unique_ptr<Solid>> solids;
  std::vector<WaterRegion> water;
};

std::string node_label(const sc::SceneNode& n) {
  return (n.name.empty() ? std::string("(unnamed)") : "'" + n.name + "'") + " (line " +
         std::to_string(n.source_line) + ")";
}

void collect(const sc::SceneNode& node, const Affine& parent, const sc::Scenario& s, double thickness, Scene& out) {
  const Affine frame = parent.then(from_transform(node.transform));
  const int dim = s.dimension;
  switch (node.type) {
    case sc::NodeType::Group: break;
    case sc::NodeType::Box: {
      const Vec3 lo = to_vec(node.box.min), hi = to_vec(node.box.max);
      if (node.box.hollow) {
        auto b = std::make_unique<HollowBox>();
        b->lo = lo; b->hi = hi; b->dim = dim;
        b->outer_lo = lo; b->outer_hi = hi;
        const char* names[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
        for (int d = 0; d < dim; ++d) {
          auto open = [&](const char* f) {
            return std::find(node.box.open_faces.begin(), node.box.open_faces.end(), f) != node.box.open_faces.end();
          };
          if (!open(names[2 * d])) b->outer_lo[d] -= thickness;
          if (!open(names[2 * d + 1])) b->outer_hi[d] += thickness;
        }
        b->frame = frame; b->name = node_label(node);
        out.solids.push_back(std::move(b));
      } else {
        auto b = std::make_unique<SolidBox>();
        b->lo = lo; b->hi = hi; b->dim = dim; b->frame = frame; b->name = node_label(node);
        out.solids.push_back(std::move(b));
      }
      break;
    }
    case sc::NodeType::Polygon: {
      auto p = std::make_unique<SolidPolygon>();
      p->v = node.polygon.vertices; p->frame = frame; p->name = node_label(node);
      out.solids.push_back(std::move(p));
      break;
    }
    case sc::NodeType::Water: {
      WaterRegion w;
      w.frame = frame; w.lo = to_vec(node.water.min); w.hi = to_vec(node.water.max);
      w.velocity = frame.rotate(to_vec(node.water.velocity)); w.name = node_label(node);
      out.water.push_back(w);
      break;
    }
  }
  for (const auto& child : node.children) collect(child, frame, s, thickness, out);
}

void grow(Vec3& lo, Vec3& hi, const Affine& f, const Vec3& a, const Vec3& b, int dim) {
  for (int c = 0; c < (dim == 3 ? 8 : 4); ++c) {
    const Vec3 corner{(c & 1) ? b.x : a.x, (c & 2) ? b.y : a.y, (c & 4) ? b.z : a.z};
    const Vec3 w = f.apply(corner);
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], w[d]);
      hi[d] = std::max(hi[d], w[d]);
    }
  }
}

}  // namespace

int solid_layers(double h_over_dx) { return static_cast<int>(std::ceil(2.0 * h_over_dx - 1e-9)); }

SeedResult seed_particles(const sc::Scenario& s) {
  const int dim = s.dimension;
  const double dx = s.dx;
  const int layers = solid_layers(s.solver.h_over_dx);
  const double thickness = layers * dx;
  Scene scene;
  for (const auto& node : s.scene) collect(node, Affine{}, s, thickness, scene);

  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), 0};
  Vec3 hi{-lo.x, -lo.y, 0};
  if (dim == 3) { lo.z = lo.x; hi.z = hi.x; }
  for (const auto& solid : scene.solids) {
    Vec3 a, b;
    solid->bounds(a, b);
    grow(lo, hi, solid->frame, a, b, dim);
  }
  for (const auto& w : scene.water) grow(lo, hi, w.frame, w.lo, w.hi, dim);

  // Lattice index range covering the bounds.
  std::array<long, 3> i0{0, 0, 0}, i1{0, 0, 0};
  for (int d = 0; d < dim; ++d) {
    i0[d] = static_cast<long>(std::floor(lo[d] / dx - 0.5)) - 1;
    i1[d] = static_cast<long>(std::ceil(hi[d] / dx - 0.5)) + 1;
  }
  SeedResult out;
  sim::Particles& p = out.particles;
  p.dimension = dim;
  for (long k = i0[2]; k <= i1[2]; ++k)
    for (long j = i0[1]; j <= i1[1]; ++j)
      for (long i = i0[0]; i <= i1[0]; ++i) {
        const Vec3 x{(i + 0.5) * dx, (j + 0.5) * dx, dim == 3 ? (k + 0.5) * dx : 0.0};
        bool in_solid = false;
        double depth = -std::numeric_limits<double>::max();
        const Solid* deepest = nullptr;
        double clearance = std::numeric_limits<double>::max();
        for (const auto& solid : scene.solids) {
          const Vec3 l = solid->frame.inverse(x);
          if (solid->contains(l)) {
            in_solid = true;
            const double dd = solid->wet_depth(l);
            if (dd > depth) { depth = dd; deepest = solid.get(); }
          } else {
            clearance = std::min(clearance, solid->clearance(l));
          }
        }
        if (in_solid) {
          if (depth > thickness) continue;  // deep inside: outside every kernel support
          // Outward normal: −∇(wet depth) by central differences.
          Vec3 n{};
          const double e = 0.25 * dx;
          for (int d = 0; d < dim; ++d) {
            Vec3 a = x, b = x;
            a[d] += e; b[d] -= e;
            n[d] = -(deepest->wet_depth(deepest->frame.inverse(a)) - deepest->wet_depth(deepest->frame.inverse(b))) / (2 * e);
          }
          const double nn = sim::norm(n);
          if (nn > 0) n = n / nn;
          p.add(x, depth < dx ? sim::Kind::Wall : sim::Kind::Dummy, n);
          continue;
        }
        if (clearance < 0.5 * dx - 1e-9 * dx) continue;
        for (auto& w : scene.water) {
          const Vec3 l = w.frame.inverse(x);
          bool inside = true;
          for (int d = 0; d < dim; ++d) inside = inside && l[d] >= w.lo[d] && l[d] < w.hi[d];
          if (!inside) continue;
          const std::size_t idx = p.add(x, sim::Kind::Fluid);
          p.velocity[idx] = w.velocity;
          ++w.count;
          break;
        }
      }
  for (const auto& w : scene.water)
    if (w.count == 0)
      throw std::runtime_error("water node " + w.name + " holds no fluid particle (outside solids, at spacing " +
                               std::to_string(dx) + " m)");

  // Each dummy takes its pressure from the nearest wall particle.
  std::vector<sim::Vec3> wall_x;
  std::vector<std::uint32_t> wall_index;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sim::Kind::Wall) {
      wall_x.push_back(p.position[i]);
      wall_index.push_back(static_cast<std::uint32_t>(i));
    }
  if (!wall_x.empty()) {
    const double cell = thickness + dx;
    const sim::CellGrid g = sim::build_cell_grid(wall_x, cell, dim);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != sim::Kind::Dummy) continue;
      const Vec3 x = p.position[i];
      const std::size_t c = g.cell_of(x);
      const long cx = static_cast<long>(c % g.nx), cy = static_cast<long>((c / g.nx) % g.ny),
                 cz = static_cast<long>(c / (static_cast<std::size_t>(g.nx) * g.ny));
      double best = std::numeric_limits<double>::max();
      std::int32_t ref = -1;
      for (long kz = std::max(0L, cz - 1); kz <= std::min<long>(g.nz - 1, cz + 1); ++kz)
        for (long ky = std::max(0L, cy - 1); ky <= std::min<long>(g.ny - 1, cy + 1); ++ky)
          for (long kx = std::max(0L, cx - 1); kx <= std::min<long>(g.nx - 1, cx + 1); ++kx) {
            const std::size_t cc = (static_cast<std::size_t>(kz) * g.ny + ky) * g.nx + kx;
            for (std::uint32_t q = g.cell_start[cc]; q < g.cell_start[cc + 1]; ++q) {
              const double d2 = sim::norm2(wall_x[g.sorted[q]] - x);
              if (d2 < best) { best = d2; ref = static_cast<std::int32_t>(wall_index[g.sorted[q]]); }
            }
          }
      p.wall_ref[i] = ref;
    }
  }
  out.bounds_min = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), 0};
  out.bounds_max = {-out.bounds_min.x, -out.bounds_min.y, 0};
  if (dim == 3) { out.bounds_min.z = out.bounds_min.x; out.bounds_max.z = out.bounds_max.x; }
  for (const Vec3& x : p.position)
    for (int d = 0; d < dim; ++d) {
      out.bounds_min[d] = std::min(out.bounds_min[d], x[d]);
      out.bounds_max[d] = std::max(out.bounds_max[d], x[d]);
    }
  return out;
}

}  // namespace inundate::geometry
