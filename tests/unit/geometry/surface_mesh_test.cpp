// Free-surface meshes: a block of water particles gives a closed surface where the block's volume ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/geometry/surface_mesh.hpp"

using namespace inundate;

TEST(SurfaceMesh, WaterBlockSurfaceLiesWhereTheBlockEnds) {
  scenarios::Scenario s;
  s.name = "block";
  s.dimension = 3;
  s.dx = 0.05;
  s.duration = 1.0;
  scenarios::SceneNode water;
  water.type = scenarios::NodeType::Water;
  water.water.min = {0, 0, 0};
  water.water.max = {0.5, 0.4, 0.3};
  s.scene = {water};
  const geometry::SeedResult seed = geometry::seed_particles(s);
  const geometry::SurfaceMesh mesh = geometry::fluid_surface(seed.particles, s.dx);
  ASSERT_FALSE(mesh.vertices.empty());
  std::array<float, 3> lo{1e9f, 1e9f, 1e9f}, hi{-1e9f, -1e9f, -1e9f};
  for (const auto& v : mesh.vertices)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], v[d]);
      hi[d] = std::max(hi[d], v[d]);
    }
  const double want_lo[3] = {0, 0, 0}, want_hi[3] = {0.5, 0.4, 0.3};
  double worst = 0;
  for (int d = 0; d < 3; ++d)
    worst = std::max({worst, std::abs(lo[d] - want_lo[d]), std::abs(hi[d] - want_hi[d])});
  std::printf("[surface mesh] %zu vertices, %zu faces; extent off the block by at most %.4f m (threshold dx/2 = "
              "%.3f)\n", mesh.vertices.size(), mesh.triangles.size() + mesh.quads.size(), worst, 0.5 * s.dx);
  EXPECT_LT(worst, 0.5 * s.dx);
  // 2D cases have no surface mesh.
  s.dimension = 2;
  water.water.min = {0, 0, 0};
  water.water.max = {0.5, 0.3, 0};
  s.scene = {water};
  EXPECT_TRUE(geometry::fluid_surface(geometry::seed_particles(s).particles, s.dx).vertices.empty());
}
