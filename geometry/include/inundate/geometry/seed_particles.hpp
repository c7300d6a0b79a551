#pragma once
// Scene graph → particles on the lattice x = (i + ½) Δx: fluid in water regions and below the sea level
// (at least Δx/2 from any solid), solid particles in `layers` layers inside every solid — the first layer
// `wall`, deeper ones `dummy` — with outward normals, and body particles filling every debris node.
// City data (terrain, buildings, meshes) are read through GDAL/OGR/CGAL and voxelised by OpenVDB into one
// signed distance field in the local frame; see scenarios/FORMAT.md for the node types.
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "inundate/scenarios/scenario.hpp"
#include "inundate/simulation/particles.hpp"

namespace inundate::geometry {

// Solid layers needed to fill the kernel support 2h: ceil(2 h/Δx).
int solid_layers(double h_over_dx);

// Ground elevation without buildings on a regular grid of the local frame (row-major, j * nx + i; cell
// centres at (x0 + i·cell, y0 + j·cell)); in a 2D section, ny = 1 and x runs along the section.
struct GroundGrid {
  double x0 = 0, y0 = 0, cell = 0;
  int nx = 0, ny = 0;
  std::vector<float> z;
  bool empty() const { return z.empty(); }
};

// A building as the case keeps it (for exposure products later).
struct BuildingRecord {
  std::string id;
  std::map<std::string, std::string> attributes;
  std::vector<std::vector<std::array<double, 2>>> footprint;  // local x, y; outer ring(s) then holes
  double ground = 0, roof = 0;
  std::size_t wall_particles = 0;
};

struct SeedOptions {
  bool force = false;                              // seed even above scenario.particle_limit
  std::function<void(const std::string&)> warn;    // notes on skipped/repaired input; ignored when empty
  bool check_normals = false;                      // fill SeedResult::normal_check (city scenes)
};

// The wall normals of the city's solids against the exact signed distance of their union, computed
// independently of the seeder (check_wall_normals in geometry/src/city/wall_normal_check.hpp): for every wall
// particle inside the domain, dot(n, ∇φ) with ∇φ the direction from the union's nearest boundary point; next to a
// kink of φ (edges, corners, the middle of thin parts) the best match among the gradients within Δx/4.
struct WallNormalCheck {
  bool done = false;
  double threshold = 0.9;
  std::size_t checked = 0;   // wall particles of the city's solids inside the domain
  std::size_t below = 0;     // with dot < threshold
  std::size_t near_kink = 0; // of the checked: matched the gradient at a point within Δx/4, not at the particle
  std::size_t medial = 0;    // of the checked: matched a direction between the gradients within Δx/4 (an edge's
                             // or a corner's generalised gradient)
  double min_dot = 1.0;
  double mean_dot = 1.0;
  std::vector<std::size_t> worst;  // particle indices, lowest dot first (at most 20)
  std::vector<double> worst_dot;
};

struct SeedResult {
  sim::Particles particles;
  sim::Vec3 bounds_min, bounds_max;  // of all particles
  // City data (empty for analytic scenes):
  std::string crs_wkt;
  std::array<double, 2> origin{0, 0};
  GroundGrid ground;
  std::vector<BuildingRecord> buildings;
  std::vector<scenarios::GaugeSpec> gauges;  // from gauge nodes, in the simulation frame
  std::vector<std::string> input_files;      // every file read, absolute
  std::size_t estimated_particles = 0;       // the estimate made before seeding (city scenes; else 0)
  std::size_t debris_bodies = 0;
  WallNormalCheck normal_check;              // when SeedOptions::check_normals
};

// Throws std::runtime_error naming the node (or the file and feature for city data) when the input is
// unusable, a node yields no particles, or the estimate exceeds scenario.particle_limit without force.
SeedResult seed_particles(const scenarios::Scenario& scenario, const SeedOptions& options = {});

}  // namespace inundate::geometry
