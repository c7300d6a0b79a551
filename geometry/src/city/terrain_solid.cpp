#include "terrain_solid.hpp"

#include <cmath>
#include <string>

namespace inundate::geometry {

TriangleMesh terrain_solid(const HeightGrid& grid, double bottom_z) {
  const int nx = grid.nx, ny = grid.ny;
  if (nx < 2 || ny < 2) {
    throw CityDataError("terrain grid of " + std::to_string(nx) + " x " + std::to_string(ny) +
                        " cells is too small to make a solid; expected at least 2 x 2");
  }
  TriangleMesh mesh;
  const auto top = [nx](int i, int j) { return static_cast<std::uint32_t>(j * nx + i); };
  const std::uint32_t offset = static_cast<std::uint32_t>(nx * ny);
  const auto bottom = [&](int i, int j) { return offset + top(i, j); };
  mesh.vertices.reserve(2 * static_cast<std::size_t>(nx) * ny);
  for (int pass = 0; pass < 2; ++pass)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double z = grid.z[static_cast<std::size_t>(j) * nx + i];
        if (pass == 0 && !std::isfinite(z)) {
          throw CityDataError("terrain grid has no elevation at local (" + std::to_string(grid.x0 + i * grid.cell) +
                              ", " + std::to_string(grid.y0 + j * grid.cell) + ")");
        }
        mesh.vertices.push_back({grid.x0 + i * grid.cell, grid.y0 + j * grid.cell, pass == 0 ? z : bottom_z});
      }
  auto quad = [&mesh](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {  // a b c d counter-clockwise
    mesh.triangles.push_back({a, b, c});
    mesh.triangles.push_back({a, c, d});
  };
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      quad(top(i, j), top(i + 1, j), top(i + 1, j + 1), top(i, j + 1));                   // up
      quad(bottom(i, j), bottom(i, j + 1), bottom(i + 1, j + 1), bottom(i + 1, j));       // down
    }
  // Sides, outward: south (j = 0), east (i = nx−1), north (j = ny−1), west (i = 0).
  for (int i = 0; i + 1 < nx; ++i) {
    quad(bottom(i, 0), bottom(i + 1, 0), top(i + 1, 0), top(i, 0));
    quad(bottom(i + 1, ny - 1), bottom(i, ny - 1), top(i, ny - 1), top(i + 1, ny - 1));
  }
  for (int j = 0; j + 1 < ny; ++j) {
    quad(bottom(nx - 1, j), bottom(nx - 1, j + 1), top(nx - 1, j + 1), top(nx - 1, j));
    quad(bottom(0, j + 1), bottom(0, j), top(0, j), top(0, j + 1));
  }
  return mesh;
}

}  // namespace inundate::geometry
