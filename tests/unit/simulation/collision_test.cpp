// The collision of close fluid pairs (IsphConfig::collision_distance; isph/collision.cpp), through a whole solver
// step on two free particles without gravity or viscosity, so that nothing else changes their velocities (both
// are free-surface particles at the same pressure): a pair closer than the distance that approaches leaves
// separating at e = 0.2 of its approach speed along the line between the particles, with its momentum kept and its
// kinetic energy lower; a receding pair, a pair further apart and a step with collisions off leave it as it was.
#include <gtest/gtest.h>

#include <cmath>

#include "inundate/simulation/isph/isph_solver.hpp"

using namespace inundate::sim;

namespace {

constexpr double kDx = 0.01;

struct PairAfter {
  Vec3 ua, ub;
  std::int64_t collided = 0;
};

PairAfter step_pair(double distance, const Vec3& ua, const Vec3& ub, double collision_distance) {
  IsphConfig c;
  c.dimension = 2;
  c.dx = kDx;
  c.h = 1.3 * kDx;
  c.gravity = {0, 0, 0};
  c.viscosity = 0.0;
  c.shifting = false;
  c.collision_distance = collision_distance;
  IsphSolver solver(c);
  Particles p;
  p.dimension = 2;
  const std::size_t a = p.add({0.5, 0.5, 0}, Kind::Fluid);
  const std::size_t b = p.add({0.5 + 0.6 * distance, 0.5 + 0.8 * distance, 0}, Kind::Fluid);  // along (0.6, 0.8)
  p.velocity[a] = ua;
  p.velocity[b] = ub;
  PhaseTimes times;
  // A short step: the pair's line turns by 3e-6 rad while they move, so n below is the collision's line.
  const StepReport r = solver.step(p, 1e-8, 1, times);
  // The step may reorder the particles: find them by id.
  PairAfter out;
  out.ua = p.id[0] < p.id[1] ? p.velocity[0] : p.velocity[1];
  out.ub = p.id[0] < p.id[1] ? p.velocity[1] : p.velocity[0];
  out.collided = r.collided;
  return out;
}

}  // namespace

TEST(CloseFluidPairs, ApproachingPairSeparatesAtTheRestitutionKeepingMomentum) {
  const Vec3 n{0.6, 0.8, 0};  // from a to b
  const Vec3 ua{1.0, 0.5, 0}, ub{-0.5, 0.2, 0};
  const PairAfter r = step_pair(0.5 * kDx, ua, ub, 0.8);
  EXPECT_EQ(r.collided, 2);
  const double before = dot(ub - ua, n), after = dot(r.ub - r.ua, n);
  ASSERT_LT(before, 0.0);
  EXPECT_NEAR(after, -0.2 * before, 1e-5);
  const Vec3 t{-0.8, 0.6, 0};  // tangential relative velocity untouched
  EXPECT_NEAR(dot(r.ub - r.ua, t), dot(ub - ua, t), 1e-5);
  EXPECT_NEAR(norm(r.ua + r.ub - (ua + ub)), 0.0, 1e-12);
  EXPECT_LT(norm2(r.ua) + norm2(r.ub), norm2(ua) + norm2(ub));
}

TEST(CloseFluidPairs, RecedingDistantOrDisabledPairsAreLeftAlone) {
  const Vec3 ua{-1.0, -0.5, 0}, ub{0.5, 0.2, 0};  // receding
  PairAfter r = step_pair(0.5 * kDx, ua, ub, 0.8);
  EXPECT_EQ(r.collided, 0);
  EXPECT_EQ(r.ua.x, ua.x);
  EXPECT_EQ(r.ub.y, ub.y);
  r = step_pair(0.9 * kDx, ub, ua, 0.8);  // approaching, but further apart than 0.8 dx
  EXPECT_EQ(r.collided, 0);
  EXPECT_EQ(r.ua.x, ub.x);
  r = step_pair(0.5 * kDx, ub, ua, 0.0);  // approaching and close, collisions off
  EXPECT_EQ(r.collided, 0);
  EXPECT_EQ(r.ub.x, ua.x);
}
