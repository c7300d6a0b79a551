#pragma once
// An independent check of the seeder's wall normals against the exact geometry. The seeder takes a normal from
// the nearest point of the union's boundary on the parts' own faces, hiding faces inside other parts
// (level_set_solid.hpp, union_surface.hpp). This check builds the union another way — one closed surface by
// Boolean union (CGAL corefinement, exact constructions), hidden faces gone — and takes the gradient of its
// signed distance (AABB tree and ray parity on that surface) at each wall particle. No voxel is involved, so
// narrow gaps stay open and concave edges sharp, as the data have them.
#include <optional>
#include <vector>

#include "../gis/city_data.hpp"
#include "inundate/geometry/seed_particles.hpp"

namespace inundate::geometry {

struct NormalCheckFrame {
  int dimension = 3;
  std::optional<scenarios::VerticalSection> section;  // 2D: the section the particles lie in
  sim::Vec3 domain_lo, domain_hi;              // simulation frame; only particles inside are checked
  double dx = 0;
};

// Fills every field of WallNormalCheck (threshold as given). Wall particles farther than Δx outside the
// union (walls of other solids inside the domain) are not checked. Throws std::runtime_error when a part is
// not closed or the union is not a closed 2-manifold.
WallNormalCheck check_wall_normals(const std::vector<TriangleMesh>& meshes, const sim::Particles& particles,
                                   const NormalCheckFrame& frame, double threshold);

}  // namespace inundate::geometry
