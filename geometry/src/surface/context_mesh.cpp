#include <cmath>

#include "../gis/gis_internal.hpp"
#include "inundate/geometry/surface_mesh.hpp"

namespace inundate::geometry {

SurfaceMesh context_mesh(const GroundGrid& ground, const std::vector<BuildingRecord>& buildings) {
  SurfaceMesh mesh;
  // Terrain: the grid's cells as quads between cell centres (cells next to no-data are left out).
  if (ground.ny > 1 && ground.nx > 1) {
    for (int j = 0; j < ground.ny; ++j)
      for (int i = 0; i < ground.nx; ++i) {
        const float z = ground.z[static_cast<std::size_t>(j) * ground.nx + i];
        mesh.vertices.push_back({static_cast<float>(ground.x0 + i * ground.cell),
                                 static_cast<float>(ground.y0 + j * ground.cell), std::isfinite(z) ? z : 0.0f});
      }
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * ground.nx + i); };
    for (int j = 0; j + 1 < ground.ny; ++j)
      for (int i = 0; i + 1 < ground.nx; ++i) {
        bool valid = true;
        for (int k = 0; k < 4; ++k)
          valid = valid && std::isfinite(ground.z[static_cast<std::size_t>(j + k / 2) * ground.nx + i + k % 2]);
        if (valid) mesh.quads.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
  }
  // Buildings: footprints extruded from their ground to their roof.
  for (const BuildingRecord& b : buildings) {
    if (b.footprint.empty() || !(b.roof > b.ground)) continue;
    TriangleMesh solid;
    try {
      gis::extrude_polygons({b.footprint}, b.ground, b.roof, solid);
    } catch (const std::exception&) {
      continue;  // a footprint the triangulation refuses: left out of the picture
    }
    const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
    for (const auto& v : solid.vertices)
      mesh.vertices.push_back({static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])});
    for (const auto& t : solid.triangles) mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return mesh;
}

}  // namespace inundate::geometry
