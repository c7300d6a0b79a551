#include "inundate/geometry/seed_particles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

#include "inundate/simulation/neighbours.hpp"
#include "city/city_scene.hpp"
#include "city/wall_normal_check.hpp"
#include "solids.hpp"
#include "wave_maker_plate.hpp"

namespace inundate::geometry {
namespace {

struct WaterRegion {
  Affine frame;
  Vec3 lo, hi, velocity;
  std::string name;
  std::size_t count = 0;
};

struct Scene {
  std::vector<std::unique_ptr<Solid>> solids;
  std::vector<WaterRegion> water;
  std::vector<PlateSolid> plates;  // wave makers' pistons, seeded before the other solids
  std::vector<PlacedNode> city;  // terrain, buildings, mesh, sea, domain, debris, gauge nodes
  std::vector<const sc::Region*> clips;  // of the node being collected and its ancestors
};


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
    case sc::NodeType::Clip:
      out.clips.push_back(&node.clip.region);
      break;
    case sc::NodeType::WaveMaker:
      out.plates.push_back(make_plate_solid(node, frame, dim, thickness));
      break;
    case sc::NodeType::Terrain:
    case sc::NodeType::Buildings:
    case sc::NodeType::Mesh:
    case sc::NodeType::Sea:
    case sc::NodeType::Bore:
    case sc::NodeType::Domain:
    case sc::NodeType::Debris:
    case sc::NodeType::Gauge:
      out.city.push_back({&node, frame, out.clips});
      break;
    case sc::NodeType::Inflow:   // open boundaries: buffers made by the run (simulation/forcing/open_boundary.hpp)
    case sc::NodeType::Outflow:
      break;
  }
  for (const auto& child : node.children) collect(child, frame, s, thickness, out);
  if (node.type == sc::NodeType::Clip) out.clips.pop_back();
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

SeedResult seed_particles(const sc::Scenario& s, const SeedOptions& options) {
  const int dim = s.dimension;
  const double dx = s.dx;
  const int layers = solid_layers(s.solver.h_over_dx);
  const double thickness = layers * dx;
  Scene scene;
  for (const auto& node : s.scene) collect(node, Affine{}, s, thickness, scene);

  // City data: read, the particle estimate checked (build_city_scene throws above the limit), voxelised.
  SeedResult out;
  CityScene city;
  if (!scene.city.empty()) {
    city = build_city_scene(s, scene.city, thickness, options);
    for (auto& solid : city.solids) scene.solids.push_back(std::move(solid));
    out.crs_wkt = city.info.crs_wkt;
    out.origin = city.info.origin;
    out.ground = std::move(city.info.ground);
    out.buildings = std::move(city.info.buildings);
    out.gauges = std::move(city.info.gauges);
    out.input_files = std::move(city.info.input_files);
    out.estimated_particles = city.info.estimated_particles;
    out.debris_bodies = city.info.debris_bodies;
  }

  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), 0};
  Vec3 hi{-lo.x, -lo.y, 0};
  if (dim == 3) { lo.z = lo.x; hi.z = hi.x; }
  if (city.has_domain) {
    // Nothing outside the domain and its walls.
    lo = city.domain_lo - Vec3{thickness, thickness, dim == 3 ? thickness : 0.0};
    hi = city.domain_hi + Vec3{thickness, thickness, dim == 3 ? thickness : 0.0};
  } else {
    for (const auto& solid : scene.solids) {
      Vec3 a, b;
      solid->bounds(a, b);
      grow(lo, hi, solid->frame, a, b, dim);
    }
    for (const auto& w : scene.water) grow(lo, hi, w.frame, w.lo, w.hi, dim);
    for (const auto& plate : scene.plates) grow(lo, hi, plate.frame, plate.lo, plate.hi, dim);
    for (const auto& body : city.bodies) {
      Vec3 a, b;
      body->bounds(a, b);
      grow(lo, hi, body->frame, a, b, dim);
    }
  }
  const int vertical = dim == 3 ? 2 : 1;
  auto inside_domain = [&](const Vec3& x) {
    if (!city.has_domain) return true;
    for (int d = 0; d < dim; ++d)
      if (x[d] < city.domain_lo[d] || x[d] > city.domain_hi[d]) return false;
    return true;
  };
  auto outward_normal = [&](const Solid& solid, const Vec3& x) {
    return solid.frame.rotate(solid.outward_normal(solid.frame.inverse(x), 0.25 * dx, dim));
  };

  // Lattice index range covering the bounds.
  std::array<long, 3> i0{0, 0, 0}, i1{0, 0, 0};
  for (int d = 0; d < dim; ++d) {
    i0[d] = static_cast<long>(std::floor(lo[d] / dx - 0.5)) - 1;
    i1[d] = static_cast<long>(std::ceil(hi[d] / dx - 0.5)) + 1;
  }
  sim::Particles& p = out.particles;
  p.dimension = dim;
  std::vector<std::size_t> body_count(out.debris_bodies, 0);  // by body id (sub-resolution bodies stay at 0)
  for (long k = i0[2]; k <= i1[2]; ++k)
    for (long j = i0[1]; j <= i1[1]; ++j)
      for (long i = i0[0]; i <= i1[0]; ++i) {
        const Vec3 x{(i + 0.5) * dx, (j + 0.5) * dx, dim == 3 ? (k + 0.5) * dx : 0.0};
        if (city.has_domain && (x[0] < lo[0] || x[0] > hi[0] || x[1] < lo[1] || x[1] > hi[1] ||
                                (dim == 3 && (x[2] < lo[2] || x[2] > hi[2]))))
          continue;
        bool in_solid = false;
        double depth = -std::numeric_limits<double>::max();
        const Solid* deepest = nullptr;
        double clearance = std::numeric_limits<double>::max();
        double static_clearance = std::numeric_limits<double>::max();
        const Solid* nearest_static = nullptr;
        // Debris bodies first: every lattice point inside one is a body particle.
        const Solid* body = nullptr;
        for (const auto& b : city.bodies) {
          const Vec3 l = b->frame.inverse(x);
          if (b->contains(l)) { body = b.get(); break; }
          clearance = std::min(clearance, b->clearance(l));
        }
        if (body != nullptr) {
          p.add(x, sim::Kind::Body, outward_normal(*body, x), body->body);
          ++body_count[static_cast<std::size_t>(body->body)];
          continue;
        }
        // A wave maker's plate: wall and dummy layers behind its front face, apart from every other solid.
        const PlateSolid* plate = nullptr;
        for (const auto& candidate : scene.plates) {
          const Vec3 l = candidate.frame.inverse(x);
          if (candidate.contains(l)) { plate = &candidate; break; }
          clearance = std::min(clearance, candidate.clearance(l));
        }
        if (plate != nullptr) {
          for (const auto& solid : scene.solids)
            if (solid->contains(solid->frame.inverse(x)))
              throw std::runtime_error(plate->name + " overlaps the solid " + solid->name + " at (" +
                                       format_metres(x.x) + ", " + format_metres(x.y) +
                                       (dim == 3 ? ", " + format_metres(x.z) : std::string()) +
                                       "); expected the plate and the space it sweeps free of other solids");
          const double depth = plate->wet_depth(plate->frame.inverse(x));
          p.add(x, depth < dx * (1 - 1e-4) ? sim::Kind::Wall : sim::Kind::Dummy, outward_normal(*plate, x));
          continue;
        }
        for (const auto& solid : scene.solids) {
          const Vec3 l = solid->frame.inverse(x);
          if (solid->contains(l)) {
            in_solid = true;
            const double dd = solid->wet_depth(l);
            if (dd > depth) { depth = dd; deepest = solid.get(); }
          } else {
            const double cl = solid->clearance(l);
            clearance = std::min(clearance, cl);
            if (cl < static_clearance) { static_clearance = cl; nearest_static = solid.get(); }
          }
        }
        if (in_solid) {
          if (depth > thickness) continue;  // deep inside: outside every kernel support
          // (the tolerance: level-set depths are floats; analytic ones are never near Δx on the lattice)
          p.add(x, depth < dx * (1 - 1e-4) ? sim::Kind::Wall : sim::Kind::Dummy, outward_normal(*deepest, x));
          continue;
        }
        if (clearance < 0.5 * dx - 1e-4 * dx) {  // tolerance: level sets store floats
          // Within Δx/2 outside a static solid: a wall particle, so that the lattice stays complete. Where a face
          // is not along the lattice (a slope, a building at an angle) these sites would otherwise be holes
          // between the fluid and the wall: the fluid next to them would read a number-density deficit, be taken
          // for free surface (p = 0) and let the water above fall (still water over a 1:10 slope reached
          // 0.5 m/s in 0.1 s). Faces along the lattice have no such sites.
          if (nearest_static != nullptr && static_clearance < 0.5 * dx - 1e-4 * dx)
            p.add(x, sim::Kind::Wall, outward_normal(*nearest_static, x));
          continue;
        }
        bool seeded = false;
        for (auto& w : scene.water) {
          const Vec3 l = w.frame.inverse(x);
          bool inside = true;
          for (int d = 0; d < dim; ++d) inside = inside && l[d] >= w.lo[d] && l[d] < w.hi[d];
          if (!inside || !inside_domain(x)) continue;
          const std::size_t idx = p.add(x, sim::Kind::Fluid);
          p.velocity[idx] = w.velocity;
          ++w.count;
          seeded = true;
          break;
        }
        if (seeded || !inside_domain(x)) continue;
        for (auto& sea : city.seas) {
          if (x[vertical] >= sea.level) continue;
          const auto xy = horizontal_of(city, x);
          if (!region_contains(*sea.region, xy[0], xy[1])) continue;
          const std::size_t idx = p.add(x, sim::Kind::Fluid);
          p.velocity[idx] = sea.velocity;
          ++sea.count;
          break;
        }
      }
  for (const auto& w : scene.water)
    if (w.count == 0)
      throw std::runtime_error("water node " + w.name + " holds no fluid particle (outside solids, at spacing " +
                               std::to_string(dx) + " m)");
  for (const auto& sea : city.seas)
    if (sea.count == 0)
      throw std::runtime_error(sea.name + " holds no fluid particle: inside the domain and its region, "
                               "the water below the level " + format_metres(sea.level) + " is nowhere deeper than about "
                               "dx = " + format_metres(dx) + " (fluid particles keep dx/2 from the ground); lower the "
                               "ground, raise the level, widen the region, or refine dx");
  for (const auto& b : city.bodies)
    if (body_count[static_cast<std::size_t>(b->body)] == 0)
      throw std::runtime_error(b->name + " holds no particle at spacing " + std::to_string(dx) +
                               " m (coupling: resolved; `auto` or `drag` moves a body this small by the local flow)");

  // Wall particles per building: those above its ground, inside its footprint or within Δx/2 of it.
  if (!out.buildings.empty() && dim == 3) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != sim::Kind::Wall) continue;
      const Vec3& x = p.position[i];
      for (BuildingRecord& b : out.buildings) {
        if (x.z < b.ground || x.z > b.roof + dx || b.footprint.empty()) continue;
        const auto& ring = b.footprint.front();
        double best = std::numeric_limits<double>::max();
        bool in = false;
        for (std::size_t q = 0, r = ring.size() - 1; q < ring.size(); r = q++) {
          const double ex = ring[q][0] - ring[r][0], ey = ring[q][1] - ring[r][1];
          const double len2 = ex * ex + ey * ey;
          double t = len2 > 0 ? ((x.x - ring[r][0]) * ex + (x.y - ring[r][1]) * ey) / len2 : 0.0;
          t = std::clamp(t, 0.0, 1.0);
          best = std::min(best, std::hypot(x.x - ring[r][0] - t * ex, x.y - ring[r][1] - t * ey));
          if ((ring[q][1] > x.y) != (ring[r][1] > x.y) &&
              x.x < (ring[r][0] - ring[q][0]) * (x.y - ring[q][1]) / (ring[r][1] - ring[q][1]) + ring[q][0])
            in = !in;
        }
        if (in || best < 0.5 * dx) { ++b.wall_particles; break; }
      }
    }
  }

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
  if (options.check_normals && !city.static_meshes.empty()) {
    NormalCheckFrame frame;
    frame.dimension = dim;
    frame.section = city.section;
    const double far = std::numeric_limits<double>::max();
    frame.domain_lo = city.has_domain ? city.domain_lo : Vec3{-far, -far, -far};
    frame.domain_hi = city.has_domain ? city.domain_hi : Vec3{far, far, far};
    frame.dx = dx;
    try {
      out.normal_check = check_wall_normals(city.static_meshes, p, frame, 0.9);
    } catch (const std::exception& e) {  // a diagnostic: the case itself is good
      if (options.warn) options.warn(std::string("the wall normals were not checked: ") + e.what());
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
