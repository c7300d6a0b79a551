#include "inundate/simulation/bodies/fluid_coupling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace inundate::sim {

BodyFluidLoads sum_fluid_loads(const Particles& p, const std::vector<Vec3>& f, const std::vector<RigidBody>& bodies) {
  BodyFluidLoads loads;
  loads.force.assign(bodies.size(), Vec3{});
  loads.torque.assign(bodies.size(), Vec3{});
  // Sequential in particle order: the sums are the same on every run and thread count (bitwise resume).
  for (std::size_t s = 0; s < p.size(); ++s) {
    if (p.kind[s] != Kind::Body || p.body[s] < 0 || s >= f.size()) continue;
    const auto b = static_cast<std::size_t>(p.body[s]);
    if (b >= bodies.size()) continue;
    loads.force[b] += f[s];
    loads.torque[b] += cross(p.position[s] - bodies[b].position, f[s]);
  }
  return loads;
}

std::vector<Vec3> contact_impulse_per_body(const BodySystem& bodies) {
  std::vector<Vec3> J(bodies.bodies().size(), Vec3{});
  const auto& contacts = bodies.contacts();
  const auto& ln = bodies.contact_normal_impulses();
  const auto& lt = bodies.contact_tangent_impulses();
  for (std::size_t k = 0; k < contacts.size() && k < ln.size(); ++k) {
    const Contact& c = contacts[k];
    const Vec3 j = c.normal * ln[k] + (k < lt.size() ? lt[k] : Vec3{});
    J[static_cast<std::size_t>(c.a)] += j;
    if (!is_static(c.b)) J[static_cast<std::size_t>(c.b)] -= j;
  }
  return J;
}

namespace {

// The solid nearest to being entered at y: the least of (signed distance − clearance) over the bodies near y and
// the statics, with that solid's outward normal and surface velocity at y.
struct SolidGap {
  double gap = std::numeric_limits<double>::infinity();
  Vec3 normal{};
  Vec3 velocity{};
};
SolidGap solid_gap(const Vec3& y, const std::vector<RigidBody>& bodies, std::span<const StaticDistance* const> statics,
                   double clearance, bool with_normal) {
  SolidGap g;
  for (const RigidBody& b : bodies) {
    if (!b.resolved) continue;
    const double reach = b.bounding_radius + clearance;
    if (norm2(y - b.position) > reach * reach) continue;
    const Vec3 local = b.to_body(y);
    const double d = b.shape->signed_distance(local) - clearance;
    if (d >= g.gap) continue;
    g.gap = d;
    if (with_normal) g.normal = rotate(b.orientation, b.shape->normal(local)), g.velocity = b.point_velocity(y);
  }
  for (const StaticDistance* s : statics) {
    const double d = s->signed_distance(y) - clearance;
    if (d >= g.gap) continue;
    g.gap = d;
    if (with_normal) g.normal = s->normal(y), g.velocity = Vec3{};
  }
  return g;
}

}  // namespace

std::int64_t keep_fluid_out_of_solids(const Particles& p, const std::vector<RigidBody>& bodies,
                                      std::span<const StaticDistance* const> statics, double clearance,
                                      std::span<Vec3> x, std::vector<Vec3>& u) {
  std::int64_t moved = 0;
  const auto N = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static) reduction(+ : moved)
  for (std::int64_t i = 0; i < N; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    if (solid_gap(x[i], bodies, statics, clearance, false).gap >= 0.0) continue;
    ++moved;
    const Vec3 wanted = x[i], velocity = u[i];
    // Out along each solid's normal in turn (it keeps its motion along the surface).
    for (const RigidBody& b : bodies) {
      if (!b.resolved) continue;
      if (norm2(x[i] - b.position) > (b.bounding_radius + clearance) * (b.bounding_radius + clearance)) continue;
      const Vec3 local = b.to_body(x[i]);
      const double d = b.shape->signed_distance(local);
      if (d >= clearance) continue;
      const Vec3 n = rotate(b.orientation, b.shape->normal(local));
      x[i] += n * (clearance - d);
      const double vn = dot(u[i] - b.point_velocity(x[i]), n);
      if (vn < 0.0) u[i] -= n * vn;
    }
    for (const StaticDistance* s : statics) {
      const double d = s->signed_distance(x[i]);
      if (d >= clearance) continue;
      const Vec3 n = s->normal(x[i]);
      x[i] += n * (clearance - d);
      const double vn = dot(u[i], n);
      if (vn < 0.0) u[i] -= n * vn;
    }
    // In the wedge between a body and the floor it rests on, the body's normal can point into the floor and the
    // floor's back into the body: the particle ended inside the body (eti_dam_break: −1.8×10⁷ Pa there, and the run
    // diverged at t = 0.296 s). Such a particle, if it started clear, stops instead where its path first comes within
    // the clearance of a solid (bisection on the path), which is outside every solid at once.
    if (solid_gap(x[i], bodies, statics, clearance, false).gap >= -1e-3 * clearance) continue;
    const Vec3 from = p.position[i];
    if (solid_gap(from, bodies, statics, clearance, false).gap < 0.0) continue;
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < 30; ++k) {
      const double mid = 0.5 * (lo + hi);
      (solid_gap(from + (wanted - from) * mid, bodies, statics, clearance, false).gap >= 0.0 ? lo : hi) = mid;
    }
    const SolidGap entered = solid_gap(from + (wanted - from) * hi, bodies, statics, clearance, true);
    x[i] = from + (wanted - from) * lo;
    u[i] = velocity;
    const double vn = dot(u[i] - entered.velocity, entered.normal);
    if (vn < 0.0) u[i] -= entered.normal * vn;
  }
  return moved;
}

double coupled_time_step(const IsphSolver& solver, const Particles& p) {
  double dt = solver.stable_time_step(p);
  double vmax2 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Body) vmax2 = std::max(vmax2, norm2(p.velocity[i]));
  if (vmax2 > 0.0) dt = std::min(dt, solver.config().cfl * solver.kernel().h() / std::sqrt(vmax2));
  return dt;
}

CoupledStepReport coupled_step(IsphSolver& solver, Particles& p, BodySystem& bodies, const BodyParticleFrames& frames,
                               std::span<const StaticDistance* const> statics, AddedMassState& am,
                               std::span<const DragBody> drag, double dt, std::int64_t step_index, PhaseTimes& times) {
  CoupledStepReport r;
  // Fluid stays at least a quarter spacing from every solid surface (its particles sit half a spacing off it).
  const double clearance = 0.25 * solver.config().dx;
  const std::vector<RigidBody>& body_list = bodies.bodies();
  // Only resolved bodies displace fluid: with sub-resolution bodies alone the fluid steps exactly as without
  // bodies (one-way coupling).
  const bool displacing = std::any_of(body_list.begin(), body_list.end(), [](const RigidBody& b) { return b.resolved; });
  if (displacing)
    solver.set_position_constraint([&](const Particles& q, std::span<Vec3> x, std::vector<Vec3>& u) {
      keep_fluid_out_of_solids(q, body_list, statics, clearance, x, u);
    });
  r.fluid = solver.step(p, dt, step_index, times);
  solver.set_position_constraint({});
  const auto t0 = std::chrono::steady_clock::now();
  r.loads = sum_fluid_loads(p, solver.body_particle_forces(), bodies.bodies());
  // The forces were summed at the particles' positions of tⁿ; the step moved only fluid particles.
  bodies.clear_forces();
  const std::size_t B = bodies.bodies().size();
  am.ratio.resize(B, 0.0);
  am.acceleration.resize(B, Vec3{});
  am.angular_acceleration.resize(B, Vec3{});
  const Vec3 g = bodies.gravity();
  for (std::size_t b = 0; b < B; ++b) {
    const RigidBody& body = bodies.bodies()[b];
    Vec3 F = r.loads.force[b], T = r.loads.torque[b];
    if (!body.fixed() && am.ratio[b] > 0.0) {
      // (m + μ) aⁿ = F + m g + μ aⁿ⁻¹, μ = ratio·m; the kick applies g + F'/m, so F' = m (aⁿ − g).
      const double k = 1.0 + am.ratio[b];
      const Vec3 a = (F + g * body.mass + am.acceleration[b] * (am.ratio[b] * body.mass)) / k;
      F = a - g * body.mass;
      // Rotation alike with I_μ = ratio·I: τ' = (τ + ratio I αⁿ⁻¹)/k.
      T = (T + body.inertia_world() * am.angular_acceleration[b] * am.ratio[b]) / k;
      if (bodies.dimension() == 2) T.x = T.y = 0.0;
      am.acceleration[b] = a / body.mass;
      am.angular_acceleration[b] = body.inverse_inertia_world() * T;
    }
    bodies.add_force(static_cast<int>(b), F);
    bodies.add_torque(static_cast<int>(b), T);
  }
  // Sub-resolution bodies: drag and buoyancy of the flow at tⁿ⁺¹ around them (they have no particles).
  if (!drag.empty()) {
    const std::vector<LocalFlow> flows = sample_local_flows(p, bodies.bodies(), drag, solver.config().dx);
    for (std::size_t k = 0; k < drag.size(); ++k) {
      const int b = drag[k].body;
      const Vec3 F = drag_and_buoyancy(bodies.bodies()[static_cast<std::size_t>(b)], drag[k], flows[k],
                                       solver.config().density, g, dt);
      bodies.add_force(b, F);
      r.loads.force[static_cast<std::size_t>(b)] += F;
    }
  }
  r.bodies = bodies.step(dt, statics);
  r.contact_impulse = contact_impulse_per_body(bodies);
  update_body_particles(bodies.bodies(), frames, p);
  times.bodies += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace inundate::sim
