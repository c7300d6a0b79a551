#pragma once
// Meshes for viewing a case or a run: the free surface of the fluid particles and the context (terrain and
// buildings), in the local frame. OpenVDB (particles → level set → mesh) and CGAL stay in the .cpp files.
#include <array>
#include <cstdint>
#include <vector>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/simulation/particles.hpp"

namespace inundate::geometry {

struct SurfaceMesh {
  std::vector<std::array<float, 3>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::array<std::uint32_t, 4>> quads;
};

// The free surface of the fluid particles (3D): spheres of radius 1.5Δx rasterised into a level set of
// voxel Δx/2 (openvdb::tools::ParticlesToLevelSet), eroded by Δx so that the surface lies Δx/2 beyond the
// outermost particle centres (where the fluid's volume ends), then meshed (openvdb::tools::volumeToMesh).
// Empty when there is no fluid or the case is 2D.
SurfaceMesh fluid_surface(const sim::Particles& particles, double dx);

// Terrain (the ground grid's surface) and buildings (footprints extruded from ground to roof) of a case.
SurfaceMesh context_mesh(const GroundGrid& ground, const std::vector<BuildingRecord>& buildings);

}  // namespace inundate::geometry
