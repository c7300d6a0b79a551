#include "inundate/tools/debris_setup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "inundate/geometry/debris_shapes.hpp"
#include "inundate/simulation/bodies/mass_properties.hpp"
#include "inundate/simulation/bodies/solid_particle_distance.hpp"

namespace inundate::tools {
namespace {

// Unit quaternion of a rotation matrix (Shepperd's method: the largest of w, x, y, z first).
sim::Quat quaternion_of(const std::array<double, 9>& R) {
  const double t = R[0] + R[4] + R[8];
  sim::Quat q;
  if (t > 0.0) {
    const double s = 2.0 * std::sqrt(1.0 + t);
    q = {0.25 * s, (R[7] - R[5]) / s, (R[2] - R[6]) / s, (R[3] - R[1]) / s};
  } else if (R[0] > R[4] && R[0] > R[8]) {
    const double s = 2.0 * std::sqrt(1.0 + R[0] - R[4] - R[8]);
    q = {(R[7] - R[5]) / s, 0.25 * s, (R[1] + R[3]) / s, (R[2] + R[6]) / s};
  } else if (R[4] > R[8]) {
    const double s = 2.0 * std::sqrt(1.0 + R[4] - R[0] - R[8]);
    q = {(R[2] - R[6]) / s, (R[1] + R[3]) / s, 0.25 * s, (R[5] + R[7]) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + R[8] - R[0] - R[4]);
    q = {(R[3] - R[1]) / s, (R[2] + R[6]) / s, (R[5] + R[7]) / s, 0.25 * s};
  }
  return sim::normalized(q);
}

sim::Vec3 rotate_by(const std::array<double, 9>& R, const sim::Vec3& v) {
  return {R[0] * v.x + R[1] * v.y + R[2] * v.z, R[3] * v.x + R[4] * v.y + R[5] * v.z,
          R[6] * v.x + R[7] * v.y + R[8] * v.z};
}
sim::Vec3 to_vec3(const scenarios::Vec& v) { return {v[0], v[1], v[2]}; }

}  // namespace

DebrisSetup make_debris_setup(const scenarios::Scenario& s, const sim::Particles& particles) {
  DebrisSetup out;
  const int dim = s.dimension;
  out.system = std::make_unique<sim::BodySystem>(dim, to_vec3(s.gravity));
  const std::vector<geometry::DebrisShapeData> shapes = geometry::debris_shapes(s);
  if (shapes.empty()) return out;
  // Contact materials from the scenario: its default for unlisted pairs, then each named pair.
  auto material_of = [](const scenarios::ContactMaterialSettings& m) {
    return sim::ContactMaterial{m.restitution, m.static_friction, m.kinetic_friction};
  };
  out.system->materials().fallback = material_of(s.contacts.fallback);
  for (const scenarios::ContactPairSpec& pair : s.contacts.pairs)
    out.system->materials().set(pair.materials[0], pair.materials[1], material_of(pair.material));

  std::vector<std::size_t> count(shapes.size(), 0);
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.kind[i] == sim::Kind::Body && particles.body[i] >= 0) {
      if (static_cast<std::size_t>(particles.body[i]) >= shapes.size())
        throw std::runtime_error("the case has body particles of body " + std::to_string(particles.body[i]) +
                                 " but the scenario has " + std::to_string(shapes.size()) + " debris node(s)");
      ++count[static_cast<std::size_t>(particles.body[i])];
    }

  for (std::size_t b = 0; b < shapes.size(); ++b) {
    const geometry::DebrisShapeData& shape = shapes[b];
    const scenarios::DebrisNode& d = shape.node->debris;
    sim::RigidBody body;
    sim::Vec3 centre_node;  // centre of mass in the node frame
    double volume = 0.0;    // m³ (2D: m² per metre)
    sim::Vec3 box_half;     // half extents of the shape's bounding box in the node frame (2D: x, y)
    std::vector<sim::Vec3> verts;
    std::vector<std::array<std::uint32_t, 3>> tris;
    if (d.shape == scenarios::DebrisShape::Box) {
      const sim::Vec3 lo = to_vec3(d.min), hi = to_vec3(d.max);
      sim::Vec3 half = (hi - lo) * 0.5;
      if (dim == 2) half.z = 0.5;
      volume = dim == 3 ? 8.0 * half.x * half.y * half.z : 4.0 * half.x * half.y;
      box_half = half;
      const double density = d.density > 0.0 ? d.density : d.mass / volume;
      out.added_mass.ratio.push_back(s.fluid.density / density);
      body = sim::make_box_body(half, density, dim);
      centre_node = (lo + hi) * 0.5;
      sim::Vec3 outline = half;
      if (dim == 2) outline.z = 0.5 * s.dx;  // 2D: a slab one spacing thick, for viewing
      sim::box_mesh(outline, verts, tris);
    } else if (d.shape == scenarios::DebrisShape::Cylinder) {
      const double hh = dim == 3 ? 0.5 * d.height : 0.5;
      volume = dim == 3 ? std::numbers::pi * d.radius * d.radius * d.height : std::numbers::pi * d.radius * d.radius;
      box_half = {d.radius, d.radius, dim == 3 ? hh : 0.0};
      const double density = d.density > 0.0 ? d.density : d.mass / volume;
      out.added_mass.ratio.push_back(s.fluid.density / density);
      body = sim::make_cylinder_body(d.radius, hh, density, dim);
      centre_node = to_vec3(d.centre);
      sim::prism_mesh(d.radius, dim == 3 ? hh : 0.5 * s.dx, 48, verts, tris);
    } else {
      const sim::MassProperties unit = sim::mesh_mass_properties(shape.vertices, shape.triangles, 1.0);
      if (!(unit.mass > 0.0)) throw std::runtime_error(shape.label + ": the mesh encloses no volume");
      volume = unit.mass;
      sim::Vec3 lo = shape.vertices.front(), hi = lo;
      for (const sim::Vec3& v : shape.vertices)
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
      box_half = (hi - lo) * 0.5;
      const double density = d.density > 0.0 ? d.density : d.mass / unit.mass;
      out.added_mass.ratio.push_back(s.fluid.density / density);
      body = sim::make_mesh_body(shape.vertices, shape.triangles, density, 0.5 * s.dx);
      centre_node = unit.centre;
      for (const sim::Vec3& v : shape.vertices) verts.push_back(v - unit.centre);
      tris = shape.triangles;
    }
    double smallest = 2.0 * box_half.x;
    for (int a = 1; a < dim; ++a) smallest = std::min(smallest, 2.0 * box_half[a]);
    const bool resolved = scenarios::debris_resolved(d, smallest, s.dx);  // as the seeder decided
    if (resolved && count[b] == 0)
      throw std::runtime_error(shape.label + ": no body particles were seeded (smaller than dx = " +
                               std::to_string(s.dx) + " m?)");
    if (!resolved && count[b] != 0)
      throw std::runtime_error(shape.label + ": the case has " + std::to_string(count[b]) +
                               " particles of this drag-coupled body; rebuild the case");
    body.position = rotate_by(shape.rotation, centre_node) + shape.translation;
    if (dim == 2) {
      body.orientation = sim::Quat::from_axis_angle({0, 0, 1}, std::atan2(shape.rotation[3], shape.rotation[0]));
    } else {
      body.orientation = quaternion_of(shape.rotation);
    }
    body.velocity = rotate_by(shape.rotation, to_vec3(d.velocity));
    body.angular_velocity = rotate_by(shape.rotation, to_vec3(d.angular_velocity));
    if (dim == 2) body.velocity.z = 0.0, body.angular_velocity = {0, 0, body.angular_velocity.z};
    body.material = out.system->materials().id(d.material);
    if (!resolved) {
      // Drag and buoyancy of the local flow on its bounding box, no added mass.
      sim::DragBody drag;
      drag.body = static_cast<int>(b);
      drag.half_extents = box_half;
      drag.volume = d.buoyant_fraction * volume;
      drag.drag_coefficient = d.drag_coefficient;
      out.added_mass.ratio.back() = 0.0;
      body.resolved = false;
      out.drag.push_back(drag);
    }
    out.system->add(std::move(body));
    out.names.push_back(shape.node->name.empty() ? "body" + std::to_string(b) : shape.node->name);
    out.mesh_vertices.push_back(std::move(verts));
    out.mesh_triangles.push_back(std::move(tris));
  }
  out.frames = sim::attach_body_particles(particles, out.system->bodies());

  auto walls = std::make_unique<sim::GridDistance>(sim::distance_from_wall_particles(particles, s.dx, 0.5 * s.dx, 3.0 * s.dx));
  walls->material = scenarios::kStaticMaterial;
  out.statics.push_back(walls.get());
  out.static_storage.push_back(std::move(walls));
  return out;
}

sim::io::BodiesCheckpoint body_checkpoint(const DebrisSetup& debris) {
  sim::io::BodiesCheckpoint c;
  const auto& bodies = debris.system->bodies();
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const sim::RigidBody& b = bodies[k];
    const sim::Quat& q = b.orientation;
    c.state.insert(c.state.end(), {b.position.x, b.position.y, b.position.z, q.w, q.x, q.y, q.z, b.velocity.x,
                                   b.velocity.y, b.velocity.z, b.angular_velocity.x, b.angular_velocity.y,
                                   b.angular_velocity.z});
    const sim::AddedMassState& am = debris.added_mass;
    const sim::Vec3 a = k < am.acceleration.size() ? am.acceleration[k] : sim::Vec3{};
    const sim::Vec3 w = k < am.angular_acceleration.size() ? am.angular_acceleration[k] : sim::Vec3{};
    c.coupling.insert(c.coupling.end(), {a.x, a.y, a.z, w.x, w.y, w.z});
  }
  c.contact_memory = debris.system->contact_memory();
  return c;
}

void restore_bodies(DebrisSetup& debris, const sim::io::BodiesCheckpoint& c, const std::string& file) {
  sim::BodySystem& system = *debris.system;
  const std::size_t n = system.bodies().size();
  if (c.state.size() != 13 * n || c.coupling.size() != 6 * n)
    throw std::runtime_error("cannot resume from " + file + ": it holds " + std::to_string(c.state.size() / 13) +
                             " bodies, the scenario has " + std::to_string(n));
  debris.added_mass.acceleration.assign(n, sim::Vec3{});
  debris.added_mass.angular_acceleration.assign(n, sim::Vec3{});
  for (std::size_t k = 0; k < n; ++k) {
    sim::RigidBody& b = system.bodies()[k];
    const double* v = &c.state[13 * k];
    b.position = {v[0], v[1], v[2]};
    b.orientation = {v[3], v[4], v[5], v[6]};
    b.velocity = {v[7], v[8], v[9]};
    b.angular_velocity = {v[10], v[11], v[12]};
    const double* a = &c.coupling[6 * k];
    debris.added_mass.acceleration[k] = {a[0], a[1], a[2]};
    debris.added_mass.angular_acceleration[k] = {a[3], a[4], a[5]};
  }
  system.restore_contact_memory(c.contact_memory);
}

}  // namespace inundate::tools
