#pragma once
// Sub-resolution debris: rigid bodies smaller than a few particle spacings (a car at a city's Δx = 2 m holds
// no particle) moved by the local flow instead of by the pressure on their particles. The flow around the
// body is sampled from the fluid particles, and the body gets
//   buoyancy   F_B = −ρ0 g V φ,                       φ = submerged fraction of its height, (η − z_bottom)/H;
//   drag       F_D = ½ ρ0 C_d A(ê) |u_rel| u_rel,      u_rel = u_fluid − v_body, ê = u_rel/|u_rel|,
// with A(ê) the body's box projected on the plane normal to ê, its side faces counted over their submerged
// part only: 4 (φ h_y h_z |ê·a_x| + φ h_x h_z |ê·a_y| + h_x h_y |ê·a_z|) for half extents h and body axes a
// (2D, per metre: 2 (φ h_y |ê·a_x| + h_x |ê·a_y|)). This is the force balance of the vehicle-stability
// studies of floodwater (drag, buoyancy and the friction of the ground, e.g. Shu et al. 2011, J. Hydraul.
// Res. 49(6):709) put on a rigid body whose friction and impacts are the ETI contacts with the ground and the
// buildings (contacts.hpp). The coupling is one-way: the flow does not feel the body.
//
// The drag is integrated implicitly (backward Euler in u_rel for the drag alone): with k = ½ ρ0 C_d A |u_rel|/m
// the force handed to the kick is m k u_rel/(1 + k Δt), so a light body in a fast flow relaxes to the flow's
// speed without overshoot at any Δt, where the explicit force would oscillate once k Δt > 2.
#include <span>
#include <vector>

#include "inundate/simulation/bodies/rigid_body.hpp"
#include "inundate/simulation/particles.hpp"

namespace inundate::sim {

// A body coupled by drag: its index in the BodySystem, its box (body-frame half extents about the centre of
// mass) and volume, and C_d.
struct DragBody {
  int body = -1;
  Vec3 half_extents;        // 2D: z unused
  double volume = 0.0;      // the volume that displaces water, m³ (2D: m² per metre): the box's, or a fraction of it
  double drag_coefficient = 1.1;
};

// The flow at a body: the free surface above it and the mean velocity of the water beside it.
struct LocalFlow {
  bool wet = false;
  double surface = 0.0;     // η: the highest fluid particle within `radius` with two fluid neighbours, + Δx/2
  Vec3 velocity;            // weighted mean (1 − r/R)² of the fluid velocity over the particles within R
                            // horizontally, from 1.5 Δx below the body's bottom to Δx/2 above its top
  int samples = 0;          // particles in that mean
};

// Samples the flow at every drag body from the fluid particles (one pass over the particles, bodies bucketed
// on a horizontal grid; sums in particle order, so the result is the same on every run).
// R = the body's horizontal half diagonal + 1.5 Δx.
std::vector<LocalFlow> sample_local_flows(const Particles& p, const std::vector<RigidBody>& bodies,
                                          std::span<const DragBody> drag, double dx);

// The world-frame extent of a body's box along the vertical: its lowest point and its height there.
struct VerticalExtent {
  double bottom = 0.0, height = 0.0;
};
VerticalExtent vertical_extent(const RigidBody& body, const DragBody& d);

// Submerged fraction φ ∈ [0, 1] of the body's height under the surface η (0 when dry).
double submerged_fraction(const RigidBody& body, const DragBody& d, const LocalFlow& flow);

// A(ê) above (m², 2D: m per metre).
double projected_area(const RigidBody& body, const DragBody& d, const Vec3& direction, double fraction);

// F_B + the implicit F_D of one step Δt for a body in `flow` (N, 2D: N/m), `gravity` the acceleration vector.
Vec3 drag_and_buoyancy(const RigidBody& body, const DragBody& d, const LocalFlow& flow, double fluid_density,
                       const Vec3& gravity, double dt);

}  // namespace inundate::sim
