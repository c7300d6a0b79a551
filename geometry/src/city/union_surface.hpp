#pragma once
// The boundary of a union of closed triangle meshes (the parts of the city's solids), for the exact nearest
// boundary point of a point inside the union: where building parts meet, or stand in the ground, the union's
// boundary is the parts' faces less what lies inside another part, and the nearest point of it may sit on a
// face, an edge, or on the curve where two parts' faces cross (the concave edge at a building's foot or where
// two parts join). The wall normal there is the gradient of the union's signed distance (negative inside):
// ∇φ = (x − p)/|x − p| outside, (p − x)/|p − x| inside, with inside decided exactly by ray parity on each part's
// own faces. CGAL stays in the .cpp.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "../gis/city_data.hpp"
#include "inundate/simulation/vec3.hpp"

namespace inundate::geometry {

class UnionSurface {
 public:
  // `parts`: the closed meshes, empty ones skipped, so that part k is the k-th non-empty mesh (as in LevelSet).
  explicit UnionSurface(const std::vector<const TriangleMesh*>& parts);
  ~UnionSurface();
  UnionSurface(UnionSurface&&) noexcept;
  UnionSurface& operator=(UnionSurface&&) noexcept;

  // Whether the boundary point p of part `a` (and of part `b` where two parts' faces cross; else b < 0) is
  // hidden by another part; `out` is p's outward direction (the face normal, or between the two faces').
  using Hidden = std::function<bool(const sim::Vec3& p, const sim::Vec3& out, int a, int b)>;

  // The nearest point of the union's boundary to x (inside or outside) within `radius`: the nearest of the
  // candidates — the closest point of each face, and of each curve where the faces of two parts cross — that
  // is not `hidden`. nullopt when none is within `radius`.
  struct Nearest {
    sim::Vec3 point;
    double distance;
    sim::Vec3 out;  // the outward direction there (its face's normal, or between the two faces' where they cross)
  };
  std::optional<Nearest> nearest_boundary_point(const sim::Vec3& x, double radius, const Hidden& hidden) const;
  // Whether x lies inside a part (exactly, by ray parity on the part's own faces; CGAL::Side_of_triangle_mesh).
  bool inside(const sim::Vec3& x) const { return inside_part_other_than(x, -1, -1); }
  // The same for the parts other than `a` and `b`.
  bool inside_part_other_than(const sim::Vec3& x, int a, int b) const;
  std::size_t crossing_segments() const;  // the curves where two parts' faces cross, as segments

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inundate::geometry
