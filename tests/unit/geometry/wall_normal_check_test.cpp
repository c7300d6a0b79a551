// The exact union's nearest boundary point (union_surface.hpp, what the seeder's normals come from) and the
// independent normal check (wall_normal_check.hpp) on three boxes whose exact answers are known: A and B overlap
// (A's face y = 2 is hidden inside B beyond x = 2), C stands 0.3 m beyond B's face x = 4 (a gap narrower than a
// spacing, which stays open).
#include <gtest/gtest.h>

#include <vector>

#include "../../../geometry/src/city/union_surface.hpp"
#include "../../../geometry/src/city/wall_normal_check.hpp"
#include "city_test_util.hpp"

using namespace inundate;
using geometry::TriangleMesh;
using sim::Vec3;

namespace {

// An axis-aligned box as a closed triangle mesh, faces wound outwards.
TriangleMesh box(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
  // Each face as a quad a b c d counter-clockwise seen from outside.
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

const std::vector<TriangleMesh> kParts = {box({0, 0, 0}, {4, 2, 2}), box({2, 0, 0}, {4, 4, 2}),
                                          box({4.3, 0, 0}, {5, 4, 2})};

struct Probe {
  Vec3 x;
  Vec3 exact;  // the exact outward normal (∇φ of the union)
};
// Inside A near its face y = 0; inside A and B where A's hidden face y = 2 is nearer than any boundary; inside B
// next to the gap to C; in the gap itself (outside every part, nearest to B's face); inside B under its roof.
const std::vector<Probe> kProbes = {{{1.0, 0.25, 1.0}, {0, -1, 0}},
                                    {{3.75, 1.9, 1.0}, {1, 0, 0}},
                                    {{3.9, 3.0, 1.0}, {1, 0, 0}},
                                    {{4.1, 3.0, 1.0}, {1, 0, 0}},
                                    {{3.0, 3.0, 1.8}, {0, 0, 1}}};

}  // namespace

TEST(UnionSurface, NearestBoundaryPointSkipsHiddenFacesAndKeepsNarrowGapsOpen) {
  std::vector<const TriangleMesh*> parts;
  for (const auto& m : kParts) parts.push_back(&m);
  const geometry::UnionSurface u(parts);
  EXPECT_GT(u.crossing_segments(), 0u);  // where A's faces cross B's
  const auto hidden = [&u](const Vec3& q, const Vec3& out, int a, int b) {
    return u.inside_part_other_than(q + out * 1e-3, a, b);
  };
  for (const Probe& probe : kProbes) {
    const auto p = u.nearest_boundary_point(probe.x, 3.0, hidden);
    ASSERT_TRUE(p.has_value());
    const bool inside = u.inside(probe.x);
    const Vec3 n = inside ? (p->point - probe.x) / p->distance : (probe.x - p->point) / p->distance;
    EXPECT_GT(sim::dot(n, probe.exact), 1 - 1e-9) << "at (" << probe.x.x << ", " << probe.x.y << ", " << probe.x.z
                                                  << "): (" << n.x << ", " << n.y << ", " << n.z << ")";
  }
  EXPECT_TRUE(u.inside({3.0, 1.0, 1.0}));
  EXPECT_FALSE(u.inside({4.1, 1.0, 1.0}));  // in the gap
  EXPECT_FALSE(u.inside_part_other_than({1.0, 1.0, 1.0}, 0, -1));  // only in A
}

TEST(WallNormalCheck, CountsExactlyTheNormalsThatDoNotPointOutOfTheUnion) {
  sim::Particles p;
  p.dimension = 3;
  for (const Probe& probe : kProbes) p.add(probe.x, sim::Kind::Wall, probe.exact);
  // Wrong on purpose: towards A's hidden face, along the gap, and along B's roof. (In the gap, within Δx/4 of its
  // middle, a normal towards C would pass: the gradient there is set-valued.)
  p.add({3.75, 1.9, 1.0}, sim::Kind::Wall, {0, 1, 0});
  p.add({4.1, 3.0, 1.0}, sim::Kind::Wall, {0, 1, 0});
  p.add({3.0, 3.0, 1.8}, sim::Kind::Wall, {0, 1, 0});
  p.add({1.0, 1.0, 1.0}, sim::Kind::Fluid);  // not a wall: not checked
  geometry::NormalCheckFrame frame;
  frame.dimension = 3;
  frame.domain_lo = {-10, -10, -10};
  frame.domain_hi = {10, 10, 10};
  frame.dx = 1.0;
  const geometry::WallNormalCheck c = geometry::check_wall_normals(kParts, p, frame, 0.9);
  EXPECT_TRUE(c.done);
  EXPECT_EQ(c.checked, kProbes.size() + 3);
  EXPECT_EQ(c.below, 3u);
  ASSERT_GE(c.worst.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_GE(c.worst[k], kProbes.size()) << "a right normal among the lowest";
}
