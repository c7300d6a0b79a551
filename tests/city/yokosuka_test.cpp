// The bundled Yokosuka case (13 PLATEAU buildings on an analytic slope by the sea): every building present
// as wall particles, no fluid inside a building or below the ground, every wall normal pointing out of its
// solid; and a vertical section through the same data as a 2D case.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <tuple>

#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/tools/build_case.hpp"

using namespace inundate;
namespace fs = std::filesystem;

namespace {

const fs::path kScenario = fs::path(INUNDATE_SOURCE_DIR) / "scenarios" / "yokosuka" / "yokosuka.yaml";

// The scenario's analytic ground (see its README): z = 3.5 − 0.02 x.
double ground(double x) { return 3.5 - 0.02 * x; }

bool inside_ring(const std::vector<std::array<double, 2>>& v, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i][1] > y) != (v[j][1] > y) && x < (v[j][0] - v[i][0]) * (y - v[i][1]) / (v[j][1] - v[i][1]) + v[i][0])
      in = !in;
  }
  return in;
}

tools::PreparedCase build(const std::vector<scenarios::Override>& overrides, const std::string& name,
                          bool check_normals = false) {
  const scenarios::Scenario s = scenarios::load_scenario(kScenario, overrides);
  const fs::path out = fs::temp_directory_path() / ("inundate_yokosuka_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(out);
  tools::CaseBuildOptions options;
  options.log = [](std::string) {};
  options.check_normals = check_normals;
  tools::PreparedCase c = tools::prepare_case(s, out, options);
  EXPECT_TRUE(fs::exists(out / "case.h5"));
  EXPECT_TRUE(fs::exists(out / "preview.png"));
  fs::remove_all(out);
  return c;
}

}  // namespace

TEST(Yokosuka, BuildingsPresentNoFluidInsideSolidsNormalsOutward) {
  const tools::PreparedCase c = build({}, "3d", true);
  const sim::Particles& p = c.seed.particles;
  const double dx = 2.0;

  // Every wall normal against the gradient of the exact signed distance of the solids' union, built independently
  // of the seeder (CGAL Boolean union, AABB distance; geometry/src/city/wall_normal_check.hpp).
  const geometry::WallNormalCheck& nc = c.seed.normal_check;
  ASSERT_TRUE(nc.done);
  std::printf("[yokosuka] wall normals: %zu checked against the exact SDF of the union: %zu with dot(n, grad phi) < "
              "%.2f (threshold 0; %zu matched the gradient within dx/4 of an edge, %zu between the gradients there), "
              "min dot %.4f, mean %.5f\n",
              nc.checked, nc.below, nc.threshold, nc.near_kink, nc.medial, nc.min_dot, nc.mean_dot);
  for (std::size_t k = 0; k < nc.worst.size() && k < 10 && nc.worst_dot[k] < nc.threshold; ++k) {
    const auto& x = p.position[nc.worst[k]];
    const auto& n = p.normal[nc.worst[k]];
    std::printf("  dot %.3f at (%.1f, %.1f, %.1f), normal (%.3f, %.3f, %.3f)\n", nc.worst_dot[k], x.x, x.y, x.z,
                n.x, n.y, n.z);
  }
  EXPECT_GT(nc.checked, 50000u);
  EXPECT_EQ(nc.below, 0u);

  ASSERT_EQ(c.seed.buildings.size(), 13u);
  std::size_t without_walls = 0;
  for (const auto& b : c.seed.buildings) {
    if (b.wall_particles == 0) {
      ++without_walls;
      ADD_FAILURE() << "building " << b.id << " has no wall particle";
    }
  }
  std::printf("[yokosuka] %zu buildings, %zu without wall particles (threshold 0)\n", c.seed.buildings.size(),
              without_walls);

  // Fluid: never inside a building (its footprint, below its roof) nor below the ground.
  std::size_t fluid = 0, in_building = 0, below_ground = 0;
  for (std::size_t q = 0; q < p.size(); ++q) {
    if (p.kind[q] != sim::Kind::Fluid) continue;
    ++fluid;
    const auto& x = p.position[q];
    if (x.z < ground(x.x) + 0.5 * dx - 1e-6) ++below_ground;
    for (const auto& b : c.seed.buildings)
      if (x.z < b.roof && !b.footprint.empty() && inside_ring(b.footprint.front(), x.x, x.y)) ++in_building;
  }
  std::printf("[yokosuka] %zu fluid particles: %zu inside a building, %zu closer than dx/2 to the ground or below "
              "it (threshold 0 each)\n", fluid, in_building, below_ground);
  EXPECT_GT(fluid, 10000u);
  EXPECT_EQ(in_building, 0u);
  EXPECT_EQ(below_ground, 0u);

  // Normals, checked against the particles rather than the distance field they came from: two lattice steps
  // along the normal leave the solid (no solid particle there: one step may land in the outer wall layer that
  // fills the lattice sites within Δx/2 outside a face at an angle to the lattice), one step against it stays
  // inside (a solid particle there, or the solid's deep interior, which holds none: then two steps hold one).
  std::set<std::tuple<long, long, long>> solid;
  auto cell = [dx](const sim::Vec3& x) {
    return std::tuple<long, long, long>{std::lround(x.x / dx - 0.5), std::lround(x.y / dx - 0.5),
                                        std::lround(x.z / dx - 0.5)};
  };
  for (std::size_t q = 0; q < p.size(); ++q)
    if (p.kind[q] != sim::Kind::Fluid) solid.insert(cell(p.position[q]));
  std::size_t walls = 0, outward_blocked = 0, foot_blocked = 0, gap_blocked = 0, inward_empty = 0, ground_checked = 0, ground_off = 0;
  const sim::Vec3 up_slope = sim::Vec3{0.02, 0, 1} / std::sqrt(1 + 0.02 * 0.02);  // the ground's normal
  for (std::size_t q = 0; q < p.size(); ++q) {
    if (p.kind[q] != sim::Kind::Wall) continue;
    const auto& x = p.position[q];
    const auto& n = p.normal[q];
    // Domain walls face inwards; the side walls of the box are not the city's solids.
    if (x.x < -170 || x.x > 430 || x.y < -200 || x.y > 200) continue;
    ++walls;
    // At a building's foot (the concave edge where its walls meet the ground) the exact normal inside is the
    // nearer face's, not the diagonal of the edge, and two steps along it may meet the other face's layers:
    // counted apart, not failed.
    bool at_foot = false;
    for (const auto& b : c.seed.buildings)
      if (!b.footprint.empty() && x.z < ground(x.x) + 1.5 * dx && x.z > ground(x.x) - 2.5 * dx) {
        double edge = 1e9;
        const auto& ring = b.footprint.front();
        for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
          const double ex = ring[i][0] - ring[j][0], ey = ring[i][1] - ring[j][1], len2 = ex * ex + ey * ey;
          const double t = len2 > 0 ? std::clamp(((x.x - ring[j][0]) * ex + (x.y - ring[j][1]) * ey) / len2, 0.0, 1.0) : 0;
          edge = std::min(edge, std::hypot(x.x - ring[j][0] - t * ex, x.y - ring[j][1] - t * ey));
        }
        at_foot = at_foot || edge < 1.5 * dx || inside_ring(ring, x.x, x.y);
      }
    // Two steps along the normal may also cross a gap between buildings narrower than that (the normal, exact,
    // faces the gap): the ray passes through open air (above the ground, outside every footprint) on the way.
    auto in_open_air = [&](const sim::Vec3& y) {
      if (y.z < ground(y.x)) return false;
      for (const auto& b : c.seed.buildings)
        if (!b.footprint.empty() && y.z < b.roof && inside_ring(b.footprint.front(), y.x, y.y)) return false;
      return true;
    };
    bool across_gap = false;
    for (int k = 1; k < 20 && !across_gap; ++k) across_gap = in_open_air(x + n * (0.1 * k * dx));
    if (solid.count(cell(x + n * (2 * dx)))) {
      if (at_foot) {
        ++foot_blocked;
      } else if (across_gap) {
        ++gap_blocked;
      } else {
        if (std::getenv("INUNDATE_DEBUG"))
          std::printf("blocked: x %.1f %.1f %.1f n %.3f %.3f %.3f ground %.2f\n", x.x, x.y, x.z, n.x, n.y, n.z,
                      ground(x.x));
        ++outward_blocked;
      }
    }
    if (!solid.count(cell(x - n * dx)) && !solid.count(cell(x - n * (2 * dx)))) ++inward_empty;
    // Ground away from buildings: the normal is the plane's (dot > 0.9 asked; it is exact to rounding).
    bool near_building = false;
    for (const auto& b : c.seed.buildings)
      for (const auto& v : b.footprint.front())
        near_building = near_building || std::hypot(v[0] - x.x, v[1] - x.y) < 4 * dx + 60;
    if (!near_building && std::abs(x.z - ground(x.x)) < dx) {
      ++ground_checked;
      if (sim::dot(n, up_slope) < 0.9) ++ground_off;
    }
  }
  std::printf("[yokosuka] %zu wall particles of the city's solids: %zu with a solid particle two steps along the "
              "normal (threshold 0.5%%), %zu more at a building's foot and %zu across a gap narrower than 2 dx (not "
              "asserted); %zu with no solid one or two "
              "steps against it (thin parts, threshold 0.1%%); ground normals: %zu of %zu off the plane's normal by "
              "more than dot 0.9 (threshold 0)\n",
              walls, outward_blocked, foot_blocked, gap_blocked, inward_empty, ground_off, ground_checked);
  EXPECT_LT(static_cast<double>(outward_blocked), 5e-3 * static_cast<double>(walls));
  EXPECT_LT(static_cast<double>(inward_empty), 1e-3 * static_cast<double>(walls));
  EXPECT_GT(ground_checked, 1000u);
  EXPECT_EQ(ground_off, 0u);

  ASSERT_EQ(c.seed.gauges.size(), 1u);
  EXPECT_EQ(c.seed.gauges[0].name, "museum_front");
  EXPECT_FALSE(c.seed.crs_wkt.empty());
  EXPECT_EQ(c.seed.origin[0], -8600.0);
  EXPECT_EQ(c.seed.ground.nx * c.seed.ground.ny, static_cast<int>(c.seed.ground.z.size()));
}

TEST(Yokosuka, VerticalSectionIsATwoDimensionalCase) {
  // scenarios/yokosuka/yokosuka_section.yaml: west to east along local y = 127 m, through the two northern
  // buildings and down to the sea.
  const scenarios::Scenario s = scenarios::load_scenario(kScenario.parent_path() / "yokosuka_section.yaml");
  const fs::path out = fs::temp_directory_path() / ("inundate_yokosuka_2d_" + std::to_string(::getpid()));
  fs::remove_all(out);
  tools::CaseBuildOptions options;
  options.log = [](std::string) {};
  const tools::PreparedCase c = tools::prepare_case(s, out, options);
  fs::remove_all(out);
  const sim::Particles& p = c.seed.particles;
  ASSERT_EQ(p.dimension, 2);
  const double dx = 0.5;
  std::size_t above_ground_walls = 0, fluid = 0, misplaced = 0;
  double s_min = 1e9, s_max = -1e9;
  for (std::size_t q = 0; q < p.size(); ++q) {
    const auto& x = p.position[q];
    const double g = ground(x.x - 170.0);  // local x = s − 170 along this section
    if (p.kind[q] == sim::Kind::Fluid) {
      ++fluid;
      if (x.y < g + 0.5 * dx - 1e-6 || x.y > 0.0 || x.x - 170.0 < 175.0 - 1e-9) ++misplaced;
    } else if (p.kind[q] == sim::Kind::Wall && x.y > g + dx && x.x > 1.0 && x.x < 599.0) {
      ++above_ground_walls;
      s_min = std::min(s_min, x.x);
      s_max = std::max(s_max, x.x);
    }
  }
  std::printf("[yokosuka section] %zu particles, %zu fluid (%zu misplaced, threshold 0); building walls above the "
              "ground at s = %.1f .. %.1f m (%zu particles)\n",
              p.size(), fluid, misplaced, s_min, s_max, above_ground_walls);
  EXPECT_GT(fluid, 1000u);
  EXPECT_EQ(misplaced, 0u);
  EXPECT_GT(above_ground_walls, 100u);
  // Where the line crosses the buildings' footprints (s = local x + 170).
  double cut_min = 1e9, cut_max = -1e9;
  for (const auto& b : c.seed.buildings)
    for (double xs = -170; xs <= 430; xs += 0.05)
      if (!b.footprint.empty() && inside_ring(b.footprint.front(), xs, 127.0)) {
        cut_min = std::min(cut_min, xs + 170.0);
        cut_max = std::max(cut_max, xs + 170.0);
      }
  std::printf("[yokosuka section] the footprints span s = %.1f .. %.1f m on the line\n", cut_min, cut_max);
  EXPECT_NEAR(s_min, cut_min, dx);
  EXPECT_NEAR(s_max, cut_max, dx);
  EXPECT_EQ(c.seed.ground.ny, 1);
}
