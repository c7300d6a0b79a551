// Gauges on a still water column of known depth moving at a known velocity: water level, depth over the bed,
// velocity and its column names.
#include <gtest/gtest.h>

#include <cmath>

#include "inundate/simulation/gauges.hpp"

using namespace inundate::sim;

namespace {

// 3D block of fluid on the lattice: x, y in [0, 2), z in [0, depth), all moving at u.
Particles water_block(double dx, double depth, const Vec3& u) {
  Particles p;
  p.dimension = 3;
  for (int k = 0; (k + 0.5) * dx < depth; ++k)
    for (int j = 0; (j + 0.5) * dx < 2.0; ++j)
      for (int i = 0; (i + 0.5) * dx < 2.0; ++i) {
        const std::size_t q = p.add({(i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx}, Kind::Fluid);
        p.velocity[q] = u;
      }
  return p;
}

}  // namespace

TEST(Gauges, DepthAndVelocityOfAMovingWaterColumn) {
  const double dx = 0.1, depth = 0.6;
  const Kernel kernel(KernelType::WendlandC2, 1.3 * dx, 3);
  const Particles p = water_block(dx, depth, {0.5, -0.25, 0.0});
  NeighbourList list;
  build_neighbour_list(p.position, build_cell_grid(p.position, kernel.support(), 3), kernel.support(), 3, list);

  GaugeDefinition level{"level", GaugeKind::WaterLevel, {1.0, 1.0, 0.0}};
  GaugeDefinition wet{"wet", GaugeKind::Depth, {1.0, 1.0, 0.0}};
  wet.bed = 0.1;
  GaugeDefinition dry{"dry", GaugeKind::Depth, {5.0, 5.0, 0.0}};
  GaugeDefinition flow{"flow", GaugeKind::Velocity, {1.0, 1.0, 0.3}};
  GaugeDefinition empty{"empty", GaugeKind::Velocity, {5.0, 5.0, 0.3}};
  const GaugeSampler sampler({level, wet, dry, flow, empty}, kernel, dx);

  const std::vector<std::string> names = sampler.column_names(3);
  const std::vector<std::string> want{"level", "wet", "dry", "flow.u", "flow.v", "flow.w", "empty.u", "empty.v",
                                      "empty.w"};
  EXPECT_EQ(names, want);
  const std::vector<double> v = sampler.sample(p, list);
  ASSERT_EQ(v.size(), names.size());
  EXPECT_NEAR(v[0], depth, 1e-12);        // top particle centre + Δx/2
  EXPECT_NEAR(v[1], depth - 0.1, 1e-12);  // over the bed at 0.1
  EXPECT_EQ(v[2], 0.0);                   // no water: dry
  EXPECT_NEAR(v[3], 0.5, 1e-12);
  EXPECT_NEAR(v[4], -0.25, 1e-12);
  EXPECT_NEAR(v[5], 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(v[6]) && std::isnan(v[7]) && std::isnan(v[8]));
}

TEST(Gauges, VelocityColumnsIn2D) {
  const Kernel kernel(KernelType::WendlandC2, 0.13, 2);
  const GaugeSampler sampler({{"u", GaugeKind::Velocity, {0, 0, 0}}}, kernel, 0.1);
  EXPECT_EQ(sampler.column_names(2), (std::vector<std::string>{"u.u", "u.v"}));
}

// The front is the edge of the largest body of water: a pair of particles that slid on ahead of it (each the
// other's neighbour, so each with a fluid neighbour, and a third beside them: two neighbours each) is not the
// water's edge; joined to the body by a chain of neighbours, it is.
TEST(Gauges, FrontIsTheEdgeOfTheLargestWaterBody) {
  const double dx = 0.1;
  const Kernel kernel(KernelType::WendlandC2, 1.3 * dx, 3);
  Particles p = water_block(dx, 0.3, {0.0, 0.0, 0.0});  // x up to 1.95 (centres)
  for (const Vec3& at : {Vec3{3.0, 1.0, 0.05}, Vec3{3.1, 1.0, 0.05}, Vec3{3.05, 1.05, 0.05}}) p.add(at, Kind::Fluid);
  auto front = [&](const Particles& q) {
    NeighbourList list;
    build_neighbour_list(q.position, build_cell_grid(q.position, kernel.support(), 3), kernel.support(), 3, list);
    const GaugeSampler sampler({{"front", GaugeKind::Front, {0, 0, 0}, 0, 1.0}}, kernel, dx);
    return sampler.sample(q, list).at(0);
  };
  EXPECT_NEAR(front(p), 1.95 + 0.5 * dx, 1e-12);
  for (double x = 2.05; x < 3.0; x += dx) p.add({x, 1.0, 0.05}, Kind::Fluid);  // a one-particle-wide film to the pair
  EXPECT_NEAR(front(p), 3.1 + 0.5 * dx, 1e-12);
}
