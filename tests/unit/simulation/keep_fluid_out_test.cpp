// keep_fluid_out_of_solids (bodies/fluid_coupling.hpp): fluid that would enter a solid ends outside every solid.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "inundate/simulation/bodies/fluid_coupling.hpp"

using namespace inundate::sim;

namespace {

struct Case {
  Particles p;
  std::vector<RigidBody> bodies;
  HalfSpace floor{{0, 0, 0}, {0, 1, 0}};
};

// A 50 × 25 mm box resting on the floor y = 0, its right face at x = 0.05; one fluid particle at `from`.
Case box_on_floor(const Vec3& from) {
  Case c;
  RigidBody b = make_box_body({0.025, 0.0125, 0.025}, 800.0, 2);
  b.position = {0.025, 0.0125, 0};
  c.bodies.push_back(std::move(b));
  c.p.resize(1);
  c.p.kind[0] = Kind::Fluid;
  c.p.position[0] = from;
  return c;
}

double gap_to_solids(const Case& c, const Vec3& x) {
  const RigidBody& b = c.bodies[0];
  return std::min(b.shape->signed_distance(b.to_body(x)), c.floor.signed_distance(x));
}

}  // namespace

// The wedge between a body and the floor it rests on: a particle moving left along the floor into the box's
// lower right corner. The box's nearest face is its bottom, whose normal points into the floor, and the floor's
// normal points back into the box: pushed along each normal in turn the particle ended inside the box. It stops
// where its path reaches the clearance instead.
TEST(KeepFluidOut, ParticleInTheWedgeUnderABodyEndsOutsideBoth) {
  const double clearance = 0.625e-3;
  Case c = box_on_floor({0.0509, 0.0010, 0});
  std::vector<Vec3> x{{0.0469, 0.0006, 0}}, u{{-3.0, -0.4, 0}};
  const StaticDistance* statics[] = {&c.floor};
  ASSERT_LT(gap_to_solids(c, x[0]), 0.0);  // inside the box
  EXPECT_EQ(keep_fluid_out_of_solids(c.p, c.bodies, statics, clearance, x, u), 1);
  const double gap = gap_to_solids(c, x[0]);
  std::printf("[keep out] wedge: ends at (%.5f, %.5f), %.3g m from the nearest solid (clearance %.3g); u (%.3f, %.3f)\n",
              x[0].x, x[0].y, gap, clearance, u[0].x, u[0].y);
  EXPECT_GE(gap, clearance * (1 - 1e-6));
  EXPECT_GE(u[0].x, -1e-12);  // no velocity into the box's face is left
  EXPECT_LE(u[0].x * u[0].x + u[0].y * u[0].y, 3.0 * 3.0 + 0.4 * 0.4);  // no kinetic energy added
}

// Away from the wedge the particle is pushed out along the face's normal and keeps its motion along the face.
TEST(KeepFluidOut, ParticleEnteringAFaceSlidesAlongIt) {
  const double clearance = 0.625e-3;
  Case c = box_on_floor({0.0520, 0.0150, 0});
  std::vector<Vec3> x{{0.0500, 0.0140, 0}}, u{{-2.0, -1.0, 0}};
  const StaticDistance* statics[] = {&c.floor};
  EXPECT_EQ(keep_fluid_out_of_solids(c.p, c.bodies, statics, clearance, x, u), 1);
  EXPECT_NEAR(x[0].x, 0.05 + clearance, 1e-12);
  EXPECT_NEAR(x[0].y, 0.0140, 1e-12);
  EXPECT_NEAR(u[0].x, 0.0, 1e-12);
  EXPECT_NEAR(u[0].y, -1.0, 1e-12);
}
