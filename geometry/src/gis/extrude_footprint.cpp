// extrude_polygons: a footprint (polygons with holes) as a closed prism: a wall of two triangles per ring edge,
// floor and roof caps from the constrained Delaunay triangulation (triangulate_rings) honouring the holes.
#include <map>
#include <utility>

#include "gis_internal.hpp"

namespace inundate::geometry::gis {

void extrude_polygons(const std::vector<Polygon2>& polygons, double z0, double z1, TriangleMesh& mesh) {
  for (const auto& polygon : polygons) {
    // Plan vertices, repeated points merged (rings may touch after MakeValid) so that walls and caps share them.
    std::map<std::pair<double, double>, std::uint32_t> index;
    std::vector<std::array<double, 2>> plan;
    std::vector<std::vector<std::uint32_t>> rings;
    for (const auto& ring : polygon) {
      rings.emplace_back();
      for (const auto& p : ring) {
        auto [it, fresh] = index.try_emplace({p[0], p[1]}, static_cast<std::uint32_t>(plan.size()));
        if (fresh) plan.push_back(p);
        rings.back().push_back(it->second);
      }
    }
    std::vector<std::uint32_t> flat;  // ring-vertex order → plan index
    for (const auto& r : rings) flat.insert(flat.end(), r.begin(), r.end());
    const auto caps = triangulate_rings(polygon);

    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    const auto n = static_cast<std::uint32_t>(plan.size());
    for (const auto& p : plan) mesh.vertices.push_back({p[0], p[1], z0});
    for (const auto& p : plan) mesh.vertices.push_back({p[0], p[1], z1});
    auto lo = [&](std::uint32_t i) { return base + i; };
    auto hi = [&](std::uint32_t i) { return base + n + i; };
    for (const auto& t : caps) {
      const std::uint32_t a = flat[t[0]], b = flat[t[1]], c = flat[t[2]];
      mesh.triangles.push_back({lo(a), lo(c), lo(b)});  // floor faces down
      mesh.triangles.push_back({hi(a), hi(b), hi(c)});  // roof faces up
    }
    // Outer rings are counter-clockwise and holes clockwise: the solid lies left of every edge, so the wall
    // (a0, b0, b1) faces right, outward.
    for (const auto& r : rings)
      for (std::size_t k = 0; k < r.size(); ++k) {
        const std::uint32_t a = r[k], b = r[(k + 1) % r.size()];
        if (a == b) continue;
        mesh.triangles.push_back({lo(a), lo(b), hi(b)});
        mesh.triangles.push_back({lo(a), hi(b), hi(a)});
      }
  }
}

}  // namespace inundate::geometry::gis
