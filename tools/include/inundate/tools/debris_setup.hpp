#pragma once
// Rigid bodies of a scenario's debris nodes, coupled to its case: one RigidBody per node with mass, centre
// of mass and inertia exact from the node's geometry (box: closed form; mesh: divergence-theorem volume
// integrals), given density or scaled to the given mass; initial pose from the node's frame, velocity and
// spin rotated into the simulation frame; contact material by name. The statics the bodies collide with are
// the case's wall particles as a grid signed distance (domain walls, ground, buildings: what the fluid sees).
#include <memory>
#include <string>
#include <vector>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/scenarios/scenario.hpp"
#include "inundate/simulation/bodies/body_particles.hpp"
#include "inundate/simulation/bodies/body_system.hpp"
#include "inundate/simulation/bodies/fluid_coupling.hpp"
#include "inundate/simulation/io/checkpoint.hpp"

namespace inundate::tools {

struct DebrisSetup {
  std::unique_ptr<sim::BodySystem> system;
  sim::BodyParticleFrames frames;
  sim::AddedMassState added_mass;  // μ/m = ρ_fluid/ρ_body per body (fluid_coupling.hpp; 0 for drag bodies)
  std::vector<sim::DragBody> drag;  // the sub-resolution bodies (coupling: drag, or auto and small), no particles
  std::vector<std::string> names;  // per body: the node's name, or "body<i>"
  // Body-frame outline of each body for the PLY meshes (box or mesh triangles, centred at the centre of mass).
  std::vector<std::vector<sim::Vec3>> mesh_vertices;
  std::vector<std::vector<std::array<std::uint32_t, 3>>> mesh_triangles;
  std::vector<std::unique_ptr<sim::StaticDistance>> static_storage;
  std::vector<const sim::StaticDistance*> statics;
  bool empty() const { return !system || system->bodies().empty(); }
};

// Throws std::runtime_error naming the node when a resolved body has no particles, a drag-coupled one has
// some, or the particle count disagrees with the seeded body ids. With no debris nodes, an empty setup.
// Drag-coupled bodies (scenarios::debris_resolved false) meet the flow through their box (a cylinder's or a
// mesh's bounding box in the node frame) for the drag area and submergence; their volume is m / ρ_body.
DebrisSetup make_debris_setup(const scenarios::Scenario& scenario, const sim::Particles& particles);

// The bodies' poses, velocities and contact memory for checkpoint.h5, and back (throws naming `file` when the
// body count differs).
sim::io::BodiesCheckpoint body_checkpoint(const DebrisSetup& debris);
void restore_bodies(DebrisSetup& debris, const sim::io::BodiesCheckpoint& c, const std::string& file);

}  // namespace inundate::tools
