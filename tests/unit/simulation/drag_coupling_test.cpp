// Sub-resolution debris (drag_coupling.hpp): the local flow read from the particles, the projected area, and a
// car-sized box on a floor in a uniform stream: it floats at the draft of Archimedes, sticks or slides by the
// balance of drag against friction (the ETI contacts' Coulomb friction with the normal force less buoyancy),
// at the analytic sliding speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "inundate/simulation/bodies/body_system.hpp"
#include "inundate/simulation/bodies/drag_coupling.hpp"

using namespace inundate::sim;

namespace {

constexpr double kRho = 1000.0, kG = 9.81;
const Vec3 kGravity{0, 0, -kG};
const Vec3 kCar{2.25, 0.9, 0.75};  // half extents: 4.5 × 1.8 × 1.5 m

// Water of depth `depth` (surface at the top row's centre + dx/2) moving at u, on a lattice over |x|, |y| ≤ L.
Particles stream(double depth, const Vec3& u, double dx, double L) {
  Particles p;
  p.dimension = 3;
  const int n = static_cast<int>(std::lround(2 * L / dx)), layers = static_cast<int>(std::lround(depth / dx));
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::size_t s = p.add({-L + (i + 0.5) * dx, -L + (j + 0.5) * dx, (k + 0.5) * dx}, Kind::Fluid);
        p.velocity[s] = u;
      }
  return p;
}

struct Car {
  BodySystem system{3, kGravity};
  DragBody drag;
  HalfSpace floor{{0, 0, 0}, {0, 0, 1}};
  const StaticDistance* statics[1] = {&floor};

  explicit Car(double mass) {
    const double volume = 8.0 * kCar.x * kCar.y * kCar.z;
    RigidBody b = make_box_body(kCar, mass / volume, 3);
    b.resolved = false;
    b.position = {0, 0, kCar.z};
    system.add(std::move(b));
    drag = {0, kCar, volume, 1.1};
  }
  RigidBody& body() { return system.body(0); }
  // One step: the flow at the body, its drag and buoyancy, then contacts and motion.
  void step(const Particles& water, double dx, double dt) {
    system.clear_forces();
    const LocalFlow flow = sample_local_flows(water, system.bodies(), {&drag, 1}, dx)[0];
    system.add_force(0, drag_and_buoyancy(body(), drag, flow, kRho, kGravity, dt));
    system.step(dt, statics);
  }
};

}  // namespace

TEST(DragCoupling, LocalFlowIsTheSurfaceAndTheStreamAroundTheBody) {
  const double dx = 0.1;
  const Particles water = stream(0.6, {2.0, -0.5, 0.0}, dx, 4.0);
  Car car(1200.0);
  const LocalFlow f = sample_local_flows(water, car.system.bodies(), {&car.drag, 1}, dx)[0];
  std::printf("[DragCoupling] surface %.4f m (0.6), velocity (%.4f, %.4f, %.4f) m/s from %d particles\n", f.surface,
              f.velocity.x, f.velocity.y, f.velocity.z, f.samples);
  ASSERT_TRUE(f.wet);
  EXPECT_NEAR(f.surface, 0.6, 1e-9);
  EXPECT_NEAR(f.velocity.x, 2.0, 1e-9);
  EXPECT_NEAR(f.velocity.y, -0.5, 1e-9);
  EXPECT_GT(f.samples, 100);
  // Away from the water: dry.
  car.body().position = {20, 0, kCar.z};
  EXPECT_FALSE(sample_local_flows(water, car.system.bodies(), {&car.drag, 1}, dx)[0].wet);
}

TEST(DragCoupling, ProjectedAreaCountsTheSubmergedSidesAndTheWholeBottom) {
  Car car(1200.0);
  const double phi = 0.4;
  EXPECT_NEAR(projected_area(car.body(), car.drag, {1, 0, 0}, phi), 1.8 * 1.5 * phi, 1e-12);
  EXPECT_NEAR(projected_area(car.body(), car.drag, {0, 1, 0}, phi), 4.5 * 1.5 * phi, 1e-12);
  EXPECT_NEAR(projected_area(car.body(), car.drag, {0, 0, 1}, phi), 4.5 * 1.8, 1e-12);
  // Turned 90° about z, the stream along x meets its long side.
  car.body().orientation = Quat::from_axis_angle({0, 0, 1}, M_PI / 2);
  EXPECT_NEAR(projected_area(car.body(), car.drag, {1, 0, 0}, phi), 4.5 * 1.5 * phi, 1e-9);
  LocalFlow still;
  still.wet = true;
  still.surface = 0.5;
  car.body().position = {0, 0, kCar.z};
  EXPECT_NEAR(submerged_fraction(car.body(), car.drag, still), 0.5 / 1.5, 1e-12);
  const Vec3 F = drag_and_buoyancy(car.body(), car.drag, still, kRho, kGravity, 0.01);
  EXPECT_NEAR(F.z, kRho * kG * 4.5 * 1.8 * 0.5, 1e-6);  // buoyancy of the submerged 0.5 m, no drag at rest
}

TEST(DragCoupling, CarFloatsAtTheDraftOfArchimedes) {
  const double dx = 0.1, dt = 0.01, mass = 1200.0;
  const Particles water = stream(1.0, {}, dx, 4.0);
  Car car(mass);
  // It rises off the floor and heaves; the vertical drag on its bottom is the only damping (no radiated waves).
  double mean = 0.0, first_heave = 0.0, last_heave = 0.0;
  int n = 0;
  for (int k = 0; k < 1000; ++k) {
    car.step(water, dx, dt);
    const double vz = std::abs(car.body().velocity.z);
    if (k >= 100 && k < 200) first_heave = std::max(first_heave, vz);
    if (k >= 900) mean += car.body().position.z - kCar.z, ++n, last_heave = std::max(last_heave, vz);
  }
  const double bottom = mean / n, draft = 1.0 - bottom;
  const double expected = mass / (kRho * 4.5 * 1.8);
  const double error = std::abs(draft - expected) / expected;
  std::printf("[DragCoupling] floating car: mean draft %.4f m over the last second against m/(rho A) = %.4f m, error "
              "%.4f (threshold 0.02); heave speed %.3f m/s in the 2nd second, %.3f m/s in the 10th (at most a fifth)\n",
              draft, expected, error, first_heave, last_heave);
  EXPECT_LT(error, 0.02);
  EXPECT_LT(last_heave, 0.2 * first_heave);
  EXPECT_LT(norm(car.body().angular_velocity), 1e-6);
}

TEST(DragCoupling, HeavyBoxSticksInASlowStreamAndSlidesAtTheAnalyticSpeedInAFastOne) {
  // 6000 kg in 0.3 m of water: normal force N = m g − ρ g V φ; friction μ_s N holds it until the drag on the
  // submerged front ½ ρ C_d (W · 0.3) U² exceeds it; sliding, ½ ρ C_d A (U − v)² = μ_k N (default material
  // μ_s 0.5, μ_k 0.4).
  const double dx = 0.1, dt = 0.01, mass = 6000.0, depth = 0.3;
  const double volume = 4.5 * 1.8 * 1.5, phi = depth / 1.5, A = 1.8 * depth;
  const double normal = mass * kG - kRho * kG * volume * phi;
  for (const double U : {5.0, 8.0}) {
    // The approach to the sliding speed has the time scale m / (ρ C_d A (U − v)) ≈ 1.5 s: 10 s, the last 2 taken.
    const Particles water = stream(depth, {U, 0, 0}, dx, 8.0);
    Car car(mass);
    car.body().position.x = -6.0;
    double v_mean = 0.0;
    int n = 0;
    for (int k = 0; k < 1000; ++k) {
      car.step(water, dx, dt);
      if (k >= 800) v_mean += car.body().velocity.x, ++n;
    }
    v_mean /= n;
    const double drag_at_rest = 0.5 * kRho * 1.1 * A * U * U;
    if (drag_at_rest < 0.5 * normal) {
      std::printf("[DragCoupling] U = %.1f m/s: drag at rest %.0f N < mu_s N = %.0f N; moved %.2e m (threshold 1e-3)\n",
                  U, drag_at_rest, 0.5 * normal, car.body().position.x + 6.0);
      EXPECT_LT(std::abs(car.body().position.x + 6.0), 1e-3);
    } else {
      const double v = U - std::sqrt(2.0 * 0.4 * normal / (kRho * 1.1 * A));
      const double error = std::abs(v_mean - v) / v;
      std::printf("[DragCoupling] U = %.1f m/s: sliding at %.4f m/s against %.4f m/s, error %.4f (threshold 0.03)\n", U,
                  v_mean, v, error);
      EXPECT_LT(error, 0.03);
    }
    EXPECT_LT(std::abs(car.body().velocity.z), 1e-3);
    EXPECT_LT(norm(car.body().angular_velocity), 1e-6);
  }
}
