#pragma once
// One rigid body: mass properties, pose (centre of mass + unit quaternion), velocities, force and torque
// accumulators, and its shape for contacts (a body-frame signed distance and surface sample points).
// Body frame: origin at the centre of mass. 2D: motion in x–y, rotation about z only.
#include <memory>
#include <string>
#include <vector>

#include "inundate/simulation/bodies/mass_properties.hpp"
#include "inundate/simulation/bodies/mat3.hpp"
#include "inundate/simulation/bodies/signed_distance.hpp"
#include "inundate/simulation/vec3.hpp"

namespace inundate::sim {

struct RigidBody {
  int dimension = 3;
  double mass = 0.0;
  double inverse_mass = 0.0;       // 0 for a fixed (kinematic) body
  Mat3 inertia_body;               // about the centre of mass, body axes
  Mat3 inverse_inertia_body;       // zero for a fixed body; in 2D only (2,2) is non-zero

  Vec3 position;                   // centre of mass, world
  Quat orientation;                // body → world
  Vec3 velocity;                   // of the centre of mass
  Vec3 angular_velocity;           // world frame; 2D: (0, 0, ω)

  Vec3 force;                      // accumulated external force (world), cleared by BodySystem::clear_forces
  Vec3 torque;                     // accumulated external torque about the centre of mass (world)

  int material = 0;                // index into a MaterialTable
  std::shared_ptr<const SignedDistance> shape;  // body frame, for other bodies' sample points
  std::vector<Vec3> samples;       // body-frame surface sample points tested against others
  std::vector<Vec3> sample_normals;  // their outward normals (body frame; zero: unknown). A sample is a
                                     // contact only where the other surface faces it (n_other·n_sample < −0.2),
                                     // which rejects the ill-defined normal of a point lying on an edge.
  double bounding_radius = 0.0;    // max |sample| and beyond the shape's extent from the centre
  Vec3 local_half_extents;         // body-frame box |x_i| ≤ h_i around the shape (broad-phase culling);
                                   // make_body takes it from the samples: enlarge it for shapes reaching beyond them

  // false: a sub-resolution body with no particles, moved by the drag and buoyancy of the local flow
  // (drag_coupling.hpp); the fluid passes through it.
  bool resolved = true;

  bool fixed() const { return inverse_mass == 0.0; }
  Mat3 rotation() const { return rotation_matrix(orientation); }
  Vec3 to_world(const Vec3& local) const { return position + rotate(orientation, local); }
  Vec3 to_body(const Vec3& world) const { return rotate(conjugate(orientation), world - position); }
  // I⁻¹ in world axes: R I_b⁻¹ Rᵀ.
  Mat3 inverse_inertia_world() const;
  Mat3 inertia_world() const;
  // Velocity of the material point at world position x: v + ω × (x − c).
  Vec3 point_velocity(const Vec3& x) const { return velocity + cross(angular_velocity, x - position); }
  double kinetic_energy() const;
  Vec3 angular_momentum() const;  // about the centre of mass, world
  // Applies an impulse J at world point x (changes v and ω at once).
  void apply_impulse(const Vec3& J, const Vec3& x);
};

// Builds a body from mass properties given in some geometry frame: the body frame is that frame moved
// to the centre of mass (samples are shifted; `shape` must be given in the geometry frame and is
// wrapped). `fixed` gives a body of infinite mass that other bodies rest on.
RigidBody make_body(const MassProperties& props, std::shared_ptr<const SignedDistance> shape,
                    std::vector<Vec3> samples, std::vector<Vec3> sample_normals, int dimension, bool fixed = false);
// Box of half extents `half` (2D: a rectangle), density ρ; `samples_per_edge` ≥ 2 points on each edge
// (corners included) and the same lattice on each face. With 4 (the default) each face has interior
// samples, which carry a face-on-face contact between equal aligned boxes whose corners lie on edges.
RigidBody make_box_body(const Vec3& half, double density, int dimension, int samples_per_edge = 4);
// Cylinder with axis along body z (2D: a disc); samples on both rims, the side and the end faces.
RigidBody make_cylinder_body(double radius, double half_height, double density, int dimension,
                             int samples_around = 24);
// Closed triangle mesh (3D): exact mass properties, vertices and edge midpoints as samples, and a
// body-frame grid distance of spacing `sdf_spacing`.
RigidBody make_mesh_body(const std::vector<Vec3>& vertices, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                         double density, double sdf_spacing);

// Surface sample points from a body's particles (body frame): those with fewer than 2·dim face
// neighbours at distance Δx, i.e. the outer layer; `normals` gets the sum of the missing neighbour
// directions, normalised.
std::vector<Vec3> outer_layer_samples(const std::vector<Vec3>& local_positions, double dx, int dimension,
                                      std::vector<Vec3>* normals = nullptr);

// Kick and drift halves of integrate_body (BodySystem::step puts the contacts between them).
void kick_body(RigidBody& body, double dt, const Vec3& gravity);
void drift_body(RigidBody& body, double dt);

// Newton–Euler step of one body over Δt with gravity g and its force/torque accumulators:
// v ← v + Δt (g + F/m); L ← L + Δt τ; then the rotation with L fixed by the implicit midpoint rule on the
// body-frame momentum Π, Π' = Π + Δt Π_m × I⁻¹Π_m, whose rotation is the Cayley map q' = q ⊗ (1, Δt ω_m/2)/‖·‖:
// it keeps both ½ Π·I⁻¹Π and |L| exactly for torque-free motion (quadratic invariants of the midpoint rule);
// x ← x + Δt v (semi-implicit Euler). 2D: ω_z ← ω_z + Δt τ_z / I_zz and a rotation about z.
void integrate_body(RigidBody& body, double dt, const Vec3& gravity);

}  // namespace inundate::sim
