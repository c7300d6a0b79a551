#include "city_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "../gis/city_data.hpp"
#include "level_set_solid.hpp"
#include "terrain_solid.hpp"

namespace inundate::geometry {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool has_rotation(const Affine& frame) {
  const std::array<double, 9> identity{1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int i = 0; i < 9; ++i)
    if (std::abs(frame.R[i] - identity[i]) > 1e-12) return true;
  return false;
}

// A horizontal box of the local frame grown by `margin` on every side.
Rect grown(Rect r, double margin) { return {r.xmin - margin, r.ymin - margin, r.xmax + margin, r.ymax + margin}; }

bool overlaps(const Rect& a, const Rect& b) {
  return a.xmin <= b.xmax && b.xmin <= a.xmax && a.ymin <= b.ymax && b.ymin <= a.ymax;
}

Rect intersect(const Rect& a, const Rect& b) {
  return {std::max(a.xmin, b.xmin), std::max(a.ymin, b.ymin), std::min(a.xmax, b.xmax), std::min(a.ymax, b.ymax)};
}

Rect region_rect(const sc::Region& region) {
  if (region.min) return {(*region.min)[0], (*region.min)[1], (*region.max)[0], (*region.max)[1]};
  Rect r{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
         -std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()};
  for (const auto& v : region.polygon) {
    r.xmin = std::min(r.xmin, v[0]); r.ymin = std::min(r.ymin, v[1]);
    r.xmax = std::max(r.xmax, v[0]); r.ymax = std::max(r.ymax, v[1]);
  }
  return r;
}

bool polygon_contains(const std::vector<std::array<double, 2>>& v, double x, double y) {  // even-odd rule
  bool in = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i][1] > y) != (v[j][1] > y) && x < (v[j][0] - v[i][0]) * (y - v[i][1]) / (v[j][1] - v[i][1]) + v[i][0])
      in = !in;
  }
  return in;
}

std::array<double, 2> centroid(const std::vector<std::array<double, 2>>& ring) {
  double a = 0, cx = 0, cy = 0;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const double c = ring[j][0] * ring[i][1] - ring[i][0] * ring[j][1];
    a += c;
    cx += (ring[j][0] + ring[i][0]) * c;
    cy += (ring[j][1] + ring[i][1]) * c;
  }
  if (std::abs(a) < 1e-300) return ring.empty() ? std::array<double, 2>{0, 0} : ring[0];
  return {cx / (3 * a), cy / (3 * a)};
}

double mesh_area(const TriangleMesh& mesh) {
  double area = 0;
  for (const auto& t : mesh.triangles) {
    const auto& a = mesh.vertices[t[0]];
    const auto& b = mesh.vertices[t[1]];
    const auto& c = mesh.vertices[t[2]];
    const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    area += 0.5 * sim::norm(sim::cross(u, w));
  }
  return area;
}

// The closed shells of a mesh (connected through shared vertices), each a mesh of its own: a building made of
// parts is voxelised part by part, so that the faces where its parts touch stay inside the union.
std::vector<TriangleMesh> shells_of(const TriangleMesh& mesh) {
  std::vector<std::uint32_t> parent(mesh.vertices.size());
  for (std::uint32_t v = 0; v < parent.size(); ++v) parent[v] = v;
  auto root = [&parent](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& t : mesh.triangles) {
    parent[root(t[1])] = root(t[0]);
    parent[root(t[2])] = root(t[0]);
  }
  std::map<std::uint32_t, std::size_t> shell_of_root;
  std::vector<TriangleMesh> shells;
  std::vector<std::int64_t> local(mesh.vertices.size(), -1);
  for (const auto& t : mesh.triangles) {
    const std::uint32_t r = root(t[0]);
    auto [it, added] = shell_of_root.emplace(r, shells.size());
    if (added) shells.emplace_back();
    TriangleMesh& shell = shells[it->second];
    std::array<std::uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      if (local[t[k]] < 0) {
        local[t[k]] = static_cast<std::int64_t>(shell.vertices.size());
        shell.vertices.push_back(mesh.vertices[t[k]]);
      }
      tri[k] = static_cast<std::uint32_t>(local[t[k]]);
    }
    shell.triangles.push_back(tri);
  }
  return shells;
}

void transform_mesh(TriangleMesh& mesh, const Affine& frame) {
  for (auto& v : mesh.vertices) {
    const Vec3 w = frame.apply({v[0], v[1], v[2]});
    v = {w.x, w.y, w.z};
  }
}

// The smallest side of the mesh's axis-aligned bounding box (node frame), for the debris coupling's choice.
double mesh_smallest_extent(const TriangleMesh& mesh) {
  if (mesh.vertices.empty()) return 0.0;
  std::array<double, 3> lo = mesh.vertices.front(), hi = lo;
  for (const auto& v : mesh.vertices)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
  return std::min({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
}

bool clipped_out(const std::vector<const sc::Region*>& clips, double x, double y) {
  for (const sc::Region* clip : clips)
    if (!region_contains(*clip, x, y)) return true;
  return false;
}

}  // namespace

bool region_contains(const sc::Region& region, double x, double y) {
  if (region.min) {
    return x >= (*region.min)[0] && x <= (*region.max)[0] && y >= (*region.min)[1] && y <= (*region.max)[1];
  }
  if (!region.polygon.empty()) return polygon_contains(region.polygon, x, y);
  return true;
}

std::array<double, 2> horizontal_of(const CityScene& scene, const Vec3& x) {
  if (!scene.section) return {x.x, x.y};
  const auto& s = *scene.section;
  const double ex = s.to[0] - s.from[0], ey = s.to[1] - s.from[1], length = std::hypot(ex, ey);
  return {s.from[0] + x.x * ex / length, s.from[1] + x.x * ey / length};
}

CityScene build_city_scene(const sc::Scenario& scenario, const std::vector<PlacedNode>& nodes, double thickness,
                           const SeedOptions& options) {
  const int dim = scenario.dimension;
  const double dx = scenario.dx;
  const Warn warn = options.warn ? options.warn : Warn([](const std::string&) {});
  CityScene scene;
  if (dim == 2) scene.section = scenario.section;
  const int vertical = dim == 3 ? 2 : 1;

  std::optional<LocalFrame> frame;
  if (!scenario.crs.empty()) {
    try {
      frame.emplace(scenario.crs, scenario.origin);
    } catch (const CityDataError& e) {
      throw CityDataError(scenario.source_file + ": crs: " + e.what());
    }
    scene.info.crs_wkt = frame->wkt();
    scene.info.origin = scenario.origin;
  }
  auto need_frame = [&](const sc::SceneNode& node) -> const LocalFrame& {
    if (!frame) throw std::runtime_error("node " + node_label(node) + " needs the scenario's crs (set crs: at the top level)");
    return *frame;
  };

  // The domain, in the simulation frame.
  for (const PlacedNode& placed : nodes) {
    if (placed.node->type != sc::NodeType::Domain) continue;
    if (has_rotation(placed.frame)) {
      throw std::runtime_error("domain " + node_label(*placed.node) + " is rotated; the domain box must stay axis-aligned");
    }
    scene.has_domain = true;
    scene.domain_lo = placed.frame.apply(to_vec(placed.node->domain.min));
    scene.domain_hi = placed.frame.apply(to_vec(placed.node->domain.max));
    scene.domain_walls = placed.node->domain.walls;
  }

  // The horizontal area of data to read: the domain's footprint (2D: around the section) plus a margin,
  // so that no solid ends at the domain's edge.
  const double margin = thickness + 2 * dx;
  Rect footprint{};
  if (scene.has_domain) {
    if (dim == 3) {
      footprint = {scene.domain_lo.x, scene.domain_lo.y, scene.domain_hi.x, scene.domain_hi.y};
    } else if (scene.section) {
      const auto a = horizontal_of(scene, {scene.domain_lo.x, 0, 0});
      const auto b = horizontal_of(scene, {scene.domain_hi.x, 0, 0});
      footprint = {std::min(a[0], b[0]), std::min(a[1], b[1]), std::max(a[0], b[0]), std::max(a[1], b[1])};
    }
  }
  const Rect area = grown(footprint, margin);

  std::vector<TriangleMesh> meshes;  // every static solid, local frame
  double ground_min = std::numeric_limits<double>::max();
  HeightGrid terrain;
  bool has_terrain = false;
  const double floor_z = scene.has_domain ? scene.domain_lo[vertical] : 0.0;

  for (const PlacedNode& placed : nodes) {
    const sc::SceneNode& node = *placed.node;
    if (node.type != sc::NodeType::Terrain) continue;
    if (has_terrain) throw std::runtime_error("terrain " + node_label(node) + ": a scene takes one terrain node");
    if (!scene.has_domain) throw std::runtime_error("terrain " + node_label(node) + " needs a domain node");
    has_terrain = true;
    const sc::TerrainNode& t = node.terrain;
    if (t.source == sc::TerrainSource::Raster) {
      const std::string file = sc::resolve_path(scenario, t.file);
      scene.info.input_files.push_back(file);
      terrain = terrain_grid(t, file, need_frame(node), area, dx, warn);
    } else {
      terrain = analytic_terrain_grid(t, area, dx);
    }
    if (dim == 3) {
      terrain.x0 += placed.frame.t.x;
      terrain.y0 += placed.frame.t.y;
      for (float& z : terrain.z) z += static_cast<float>(placed.frame.t.z);
    }
    for (float z : terrain.z)
      if (std::isfinite(z)) ground_min = std::min(ground_min, static_cast<double>(z));
    const double depth = t.bottom > 0 ? t.bottom : thickness + 2 * dx;
    const double bottom_z = std::min(ground_min - depth, floor_z - thickness - dx);
    meshes.push_back(terrain_solid(terrain, bottom_z));
  }
  // The ground under a point. In a 2D section only a strip along the line is read: points off the line
  // (the corners of a building the section cuts) take the ground at their projection onto the line.
  auto ground_at = [&](double x, double y) {
    if (!has_terrain) return scene.has_domain ? floor_z : kNaN;
    if (scene.section) {
      const auto& sec = *scene.section;
      const double ex = sec.to[0] - sec.from[0], ey = sec.to[1] - sec.from[1], length = std::hypot(ex, ey);
      const double s = ((x - sec.from[0]) * ex + (y - sec.from[1]) * ey) / length;
      const auto xy = horizontal_of(scene, {s, 0, 0});
      return terrain.sample(xy[0], xy[1]);
    }
    return terrain.sample(x, y);
  };

  for (const PlacedNode& placed : nodes) {
    const sc::SceneNode& node = *placed.node;
    if (node.type == sc::NodeType::Buildings) {
      if (!scene.has_domain) throw std::runtime_error("buildings " + node_label(node) + " need a domain node");
      const std::string file = sc::resolve_path(scenario, node.buildings.file);
      scene.info.input_files.push_back(file);
      Rect read_area = area;
      for (const sc::Region* clip : placed.clips) read_area = intersect(read_area, region_rect(*clip));
      if (!overlaps(read_area, area)) continue;
      BuildingsResult result = read_buildings(node.buildings, file, need_frame(node), read_area, ground_at, warn);
      std::size_t kept = 0, lifted = 0;
      double largest_gap = 0.0;
      for (Building& b : result.buildings) {
        if (dim == 3) {
          transform_mesh(b.solid, placed.frame);
          for (auto& ring : b.footprint)
            for (auto& v : ring) {
              const Vec3 w = placed.frame.apply({v[0], v[1], 0});
              v = {w.x, w.y};
            }
        }
        if (!b.footprint.empty()) {
          const auto c = centroid(b.footprint.front());
          if (clipped_out(placed.clips, c[0], c[1])) continue;
        }
        BuildingRecord record;
        record.id = b.id;
        record.attributes = std::move(b.attributes);
        record.footprint = b.footprint;
        record.ground = b.ground;
        record.roof = b.roof;
        scene.info.buildings.push_back(std::move(record));
        // Each solid is voxelised on its own and the level sets are united by min(φ): exact outside, but inside
        // only where the part's own surface is the union's. A floor on the ground would read as a surface from
        // inside, so every building's lowest vertices are sunk a layer thickness below the lowest ground under
        // it. That also stands a solid whose base floats above this terrain (PLATEAU solids on an analytic
        // slope) on the ground, so no water passes under it.
        {
          double lowest = b.ground;
          for (const auto& ring : b.footprint)
            for (const auto& v : ring) {
              const double g = ground_at(v[0], v[1]);
              if (std::isfinite(g)) lowest = std::min(lowest, g);
            }
          double base = std::numeric_limits<double>::max();
          for (const auto& v : b.solid.vertices) base = std::min(base, v[2]);
          if (lowest < b.ground - 0.25 * dx) {
            largest_gap = std::max(largest_gap, b.ground - lowest);
            ++lifted;
          }
          const double tolerance = 1e-6 * std::max(1.0, std::abs(base));
          for (auto& v : b.solid.vertices)
            if (v[2] < base + tolerance) v[2] = lowest - thickness - dx;
        }
        for (TriangleMesh& shell : shells_of(b.solid)) meshes.push_back(std::move(shell));
        ++kept;
      }
      if (lifted > 0) {
        warn("buildings " + node_label(node) + ": " + std::to_string(lifted) + " solid(s) stand above the terrain (by up "
             "to " + format_metres(largest_gap) + "); their walls were extended down into the ground");
      }
      if (kept == 0) {
        throw std::runtime_error("buildings " + node_label(node) + ": no usable building in " + file + " (" +
                                 std::to_string(result.read) + " read, " + std::to_string(result.filtered) +
                                 " outside the domain or filtered out, " + std::to_string(result.skipped) +
                                 " skipped; see the warnings above)");
      }
    } else if (node.type == sc::NodeType::Mesh) {
      const std::string file = sc::resolve_path(scenario, node.mesh.file);
      scene.info.input_files.push_back(file);
      TriangleMesh mesh = read_mesh(file, node.mesh.scale, node.mesh.repair, warn);
      if (dim == 3) transform_mesh(mesh, placed.frame);
      meshes.push_back(std::move(mesh));
    }
  }

  // Estimate, before anything is voxelised or seeded: per column of the domain, the solid layers under the
  // ground plus the water above it below the sea level; plus the layers inside building envelopes.
  if (scene.has_domain) {
    const int layers = static_cast<int>(std::lround(thickness / dx));
    std::vector<std::pair<double, const sc::Region*>> seas;  // level, region
    for (const PlacedNode& placed : nodes)
      if (placed.node->type == sc::NodeType::Sea || placed.node->type == sc::NodeType::Bore)
        seas.emplace_back(placed.node->sea.level + placed.frame.t[vertical], &placed.node->sea.region);
    double level = -std::numeric_limits<double>::max();
    for (const auto& sea : seas) level = std::max(level, sea.first);
    double count = 0;
    const Vec3 extent = scene.domain_hi - scene.domain_lo;
    const long nx = std::max(1L, std::lround(extent.x / dx));
    const long ny = dim == 3 ? std::max(1L, std::lround(extent.y / dx)) : 1;
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i) {
        const Vec3 x{scene.domain_lo.x + (i + 0.5) * dx, dim == 3 ? scene.domain_lo.y + (j + 0.5) * dx : 0, 0};
        const auto xy = horizontal_of(scene, x);
        double g = has_terrain ? terrain.sample(xy[0], xy[1]) : floor_z;
        if (!std::isfinite(g)) g = floor_z;
        g = std::max(g, floor_z);
        count += layers;
        bool wet = false;
        for (const auto& sea : seas) wet = wet || region_contains(*sea.second, xy[0], xy[1]);
        if (wet && level > g) count += (std::min(level, scene.domain_hi[vertical]) - g) / dx;
      }
    if (dim == 3) {
      for (std::size_t m = has_terrain ? 1 : 0; m < meshes.size(); ++m) count += mesh_area(meshes[m]) * layers / (dx * dx);
      // Side walls of the domain, from the ground (about the floor) to the top.
      const double height = extent.z - (has_terrain ? std::max(0.0, ground_min - floor_z) : 0.0);
      count += 2.0 * (extent.x + extent.y) * height * layers / (dx * dx);
    }
    scene.info.estimated_particles = static_cast<std::size_t>(count);
    if (count > scenario.particle_limit && !options.force) {
      throw std::runtime_error("the scene would give about " + std::to_string(scene.info.estimated_particles) +
                               " particles, above particle_limit " +
                               std::to_string(static_cast<std::size_t>(scenario.particle_limit)) +
                               "; coarsen dx (the count scales as 1/dx^" + std::to_string(dim) +
                               "), clip the domain, raise particle_limit, or pass --force");
    }
  }

  // One level set of every static solid of the city data.
  if (!meshes.empty()) {
    std::vector<const TriangleMesh*> pointers;
    for (const TriangleMesh& m : meshes) pointers.push_back(&m);
    const int layers = static_cast<int>(std::lround(thickness / dx));
    LevelSet set(pointers, dx, layers + 2, 3);
    Vec3 lo, hi;
    if (!set.interior_bounds(lo, hi)) throw std::runtime_error("the city's solids voxelise to nothing at dx = " +
                                                               std::to_string(dx) + " m");
    if (dim == 2) {
      lo = {scene.domain_lo.x - thickness, lo.z, 0};
      hi = {scene.domain_hi.x + thickness, hi.z, 0};
    }
    auto solid = std::make_unique<LevelSetSolid>(std::move(set), dim, scene.section, lo, hi);
    solid->name = "city solids (terrain, buildings, meshes)";
    solid->surface_tolerance = 1e-4 * dx;
    solid->lattice_dx = dx;
    solid->search_radius = thickness;
    if (pointers.size() > 1) solid->union_surface = std::make_shared<const UnionSurface>(pointers);
    scene.solids.push_back(std::move(solid));
    if (options.check_normals) scene.static_meshes = std::move(meshes);
  }

  // Domain walls: a tank around the domain box, open where no wall is asked for.
  if (scene.has_domain) {
    auto tank = std::make_unique<HollowBox>();
    tank->lo = scene.domain_lo;
    tank->hi = scene.domain_hi;
    tank->outer_lo = tank->lo;
    tank->outer_hi = tank->hi;
    tank->dim = dim;
    const char* names[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
    for (int d = 0; d < dim; ++d) {
      auto wall = [&](const char* f) {
        return std::find(scene.domain_walls.begin(), scene.domain_walls.end(), f) != scene.domain_walls.end();
      };
      if (wall(names[2 * d])) tank->outer_lo[d] -= thickness;
      if (wall(names[2 * d + 1])) tank->outer_hi[d] += thickness;
    }
    tank->name = "domain walls";
    scene.solids.push_back(std::move(tank));
  }

  // Debris bodies, bores and seas, gauges.
  std::size_t bores_seen = 0, debris_nodes = 0;
  for (const PlacedNode& placed : nodes) {
    const sc::SceneNode& node = *placed.node;
    if (node.type == sc::NodeType::Debris) {
      const sc::DebrisNode& d = node.debris;
      // Body ids count every debris node; a sub-resolution (drag-coupled) body has no particles and leaves
      // the lattice as it is.
      const std::int32_t id = static_cast<std::int32_t>(debris_nodes++);
      if (d.shape != sc::DebrisShape::Mesh && !sc::debris_resolved(d, sc::debris_smallest_extent(d, dim), dx)) continue;
      if (d.shape == sc::DebrisShape::Box) {
        auto box = std::make_unique<SolidBox>();
        box->lo = to_vec(d.min);
        box->hi = to_vec(d.max);
        box->dim = dim;
        box->frame = placed.frame;
        box->name = "debris " + node_label(node);
        box->body = id;
        scene.bodies.push_back(std::move(box));
      } else if (d.shape == sc::DebrisShape::Cylinder) {
        auto cyl = std::make_unique<SolidCylinder>();
        cyl->centre = to_vec(d.centre);
        cyl->radius = d.radius;
        cyl->half_height = 0.5 * d.height;
        cyl->dim = dim;
        cyl->frame = placed.frame;
        cyl->name = "debris " + node_label(node);
        cyl->body = id;
        scene.bodies.push_back(std::move(cyl));
      } else {
        if (dim == 2) throw std::runtime_error("debris " + node_label(node) + ": mesh bodies are 3D only; use shape: box");
        const std::string file = sc::resolve_path(scenario, d.file);
        scene.info.input_files.push_back(file);
        TriangleMesh mesh = read_mesh(file, 1.0, true, warn);
        if (!sc::debris_resolved(d, mesh_smallest_extent(mesh), dx)) continue;
        transform_mesh(mesh, placed.frame);
        LevelSet set({&mesh}, dx, 2, 3);
        Vec3 lo, hi;
        if (!set.interior_bounds(lo, hi)) {
          throw std::runtime_error("debris " + node_label(node) + ": the mesh " + file + " is thinner than dx");
        }
        auto solid = std::make_unique<LevelSetSolid>(std::move(set), dim, std::nullopt, lo, hi);
        solid->name = "debris " + node_label(node);
        solid->surface_tolerance = 1e-4 * dx;
        solid->body = id;
        scene.bodies.push_back(std::move(solid));
      }
    } else if (node.type == sc::NodeType::Sea || node.type == sc::NodeType::Bore) {
      const bool bore = node.type == sc::NodeType::Bore;
      if (!scene.has_domain) throw std::runtime_error((bore ? "bore " : "sea ") + node_label(node) + " needs a domain node");
      SeaRegion sea;
      sea.level = node.sea.level + placed.frame.t[vertical];
      sea.region = &node.sea.region;
      sea.velocity = placed.frame.rotate(to_vec(node.sea.velocity));
      sea.name = (bore ? "bore " : "sea ") + node_label(node);
      // Bores first: a lattice point takes the first water body whose region and level hold it.
      if (bore) {
        scene.seas.insert(scene.seas.begin() + static_cast<std::ptrdiff_t>(bores_seen++), sea);
      } else {
        scene.seas.push_back(sea);
      }
    } else if (node.type == sc::NodeType::Gauge) {
      const sc::GaugeNode& g = node.gauge;
      sc::GaugeSpec spec = g.gauge;
      if (spec.name.empty()) spec.name = node.name;
      Vec3 local = to_vec(spec.position);
      if (g.coordinates != sc::GaugeCoordinates::Local) {
        const LocalFrame& f = need_frame(node);
        const double z = local[dim == 3 ? 2 : 1];
        std::array<double, 2> xy;
        if (g.coordinates == sc::GaugeCoordinates::LonLat) {
          xy = f.lonlat_to_local(local.x, local.y);
        } else {
          xy = {local.x - scenario.origin[0], local.y - scenario.origin[1]};
        }
        if (dim == 3) {
          local = {xy[0], xy[1], z};
        } else {
          if (!scene.section) throw std::runtime_error("gauge " + node_label(node) + " in 2D needs the scenario's section");
          const auto& s = *scene.section;
          const double ex = s.to[0] - s.from[0], ey = s.to[1] - s.from[1], length = std::hypot(ex, ey);
          local = {((xy[0] - s.from[0]) * ex + (xy[1] - s.from[1]) * ey) / length, z, 0};
        }
      } else {
        local = placed.frame.apply(local);
      }
      spec.position = {local.x, local.y, local.z};
      spec.source_line = node.source_line;
      scene.info.gauges.push_back(spec);
    }
  }

  // The ground grid kept with the case: the terrain (3D), or its profile along the section (2D).
  if (has_terrain) {
    GroundGrid& ground = scene.info.ground;
    if (dim == 3) {
      ground.x0 = terrain.x0; ground.y0 = terrain.y0; ground.cell = terrain.cell;
      ground.nx = terrain.nx; ground.ny = terrain.ny; ground.z = terrain.z;
    } else {
      ground.cell = dx;
      ground.x0 = scene.domain_lo.x + 0.5 * dx;
      ground.nx = std::max(1, static_cast<int>(std::round((scene.domain_hi.x - scene.domain_lo.x) / dx)));
      ground.ny = 1;
      for (int i = 0; i < ground.nx; ++i) {
        const auto xy = horizontal_of(scene, {ground.x0 + i * dx, 0, 0});
        ground.z.push_back(static_cast<float>(terrain.sample(xy[0], xy[1])));
      }
    }
  }

  scene.info.debris_bodies = debris_nodes;
  return scene;
}

}  // namespace inundate::geometry
