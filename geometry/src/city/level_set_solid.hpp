#pragma once
// A level set as a solid of the seeder. In a 2D scenario the level set lives in the local 3D frame and is
// sampled in the vertical section: the 2D point (s, z) is the 3D point from + s·direction at height z.
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "../solids.hpp"
#include "level_set.hpp"
#include "union_surface.hpp"

namespace inundate::geometry {

struct LevelSetSolid final : Solid {
  LevelSetSolid(LevelSet set, int dimension, std::optional<sc::VerticalSection> section, Vec3 lo, Vec3 hi)
      : set_(std::move(set)), dimension_(dimension), section_(std::move(section)), lo_(lo), hi_(hi) {
    if (section_) {
      const double ex = section_->to[0] - section_->from[0], ey = section_->to[1] - section_->from[1];
      const double length = std::hypot(ex, ey);
      direction_ = {ex / length, ey / length};
    }
  }
  Vec3 to_3d(const Vec3& x) const {
    if (dimension_ == 3 || !section_) return x;
    return {section_->from[0] + x.x * direction_[0], section_->from[1] + x.x * direction_[1], x.y};
  }
  double distance(const Vec3& x) const { return set_.distance(to_3d(x)); }

  // Near two or more parts, min(φ) may read a face hidden inside the union (module note in level_set.cpp).
  // There the depth is taken from the exterior, where φ is exact: for any lattice point y outside, the
  // segment from x to y leaves the union at least φ(y) before y, so depth(x) ≤ |x − y| − φ(y), with
  // equality for y on x's normal; the smallest bound over the lattice points within the layer thickness is
  // the depth, and the normal points at that y.
  struct Junction {
    double depth;
    Vec3 normal;
  };
  // The seeder asks for the depth and then the normal of the same point: the last answer is kept.
  std::optional<Junction> junction(const Vec3& x) const {
    if (cached_ && cached_x_.x == x.x && cached_x_.y == x.y && cached_x_.z == x.z) return cached_junction_;
    cached_junction_ = search_junction(x);
    cached_x_ = x;
    cached_ = true;
    return cached_junction_;
  }
  std::optional<Junction> search_junction(const Vec3& x) const {
    // Junctions: x is near (within one spacing of) the surfaces of two parts, e.g. inside a building whose wall
    // touches the next building or stands in the ground.
    if (lattice_dx <= 0 || set_.parts_below(to_3d(x), lattice_dx, 2) < 2) return std::nullopt;
    // The depth at x and at x ± e along each axis, from one pass over the exterior lattice points: the normal is
    // −∇depth by central differences (step e ≈ Δx/2), the gradient of the corrected distance field itself. At a
    // corner or edge, where several exterior points are about as near, it averages their directions instead of
    // picking one lattice direction.
    // e just under half a spacing: at exactly Δx/2 a probe sits midway between two rows of exterior points, the
    // nearest one switches row and exact face normals tilt (box-building test); smaller e averages fewer near-ties
    // at edges (Yokosuka, independent check: 200 normals under dot 0.9 at 0.1Δx, 38 at 0.45Δx).
    const double e = 0.45 * lattice_dx;
    const int probes = 1 + 2 * dimension_;
    std::array<Vec3, 7> probe{};
    for (int d = 0; d < dimension_; ++d) {
      probe[1 + 2 * d][d] = e;
      probe[2 + 2 * d][d] = -e;
    }
    std::array<double, 7> best;
    best.fill(std::numeric_limits<double>::max());
    Vec3 best_y = x;
    const double radius = search_radius + lattice_dx + e;
    const double step = lattice_dx;
    const int reach = static_cast<int>(std::ceil(radius / step));
    for (int k = dimension_ == 3 ? -reach : 0; k <= (dimension_ == 3 ? reach : 0); ++k)
      for (int j = -reach; j <= reach; ++j)
        for (int i = -reach; i <= reach; ++i) {
          const Vec3 offset{i * step, j * step, k * step};
          if (sim::norm(offset) > radius) continue;
          const Vec3 y = x + offset;
          const double phi = distance(y);
          if (phi < -surface_tolerance) continue;
          for (int q = 0; q < probes; ++q) {
            const double bound = sim::norm(offset - probe[q]) - std::max(phi, 0.0);
            if (bound < best[q]) {
              best[q] = bound;
              if (q == 0) best_y = y;
            }
          }
        }
    if (best[0] == std::numeric_limits<double>::max()) return Junction{search_radius + lattice_dx, {}};
    Vec3 n{};
    bool complete = true;
    for (int d = 0; d < dimension_; ++d) {
      complete = complete && best[1 + 2 * d] < std::numeric_limits<double>::max() &&
                 best[2 + 2 * d] < std::numeric_limits<double>::max();
      n[d] = (best[2 + 2 * d] - best[1 + 2 * d]) / (2 * e);  // −∂depth/∂x_d
    }
    double nn = sim::norm(n);
    if (!complete || nn < 1e-6) {  // no gradient: point at the nearest exterior point
      n = best_y - x;
      nn = sim::norm(n);
    }
    return Junction{best[0], nn > 0 ? n / nn : n};
  }
  // Level sets store floats: a lattice point within `surface_tolerance` of the surface is on it, and counts
  // as outside (as it does for the analytic solids), whatever the sign of its rounding.
  bool contains(const Vec3& x) const override { return distance(x) < -surface_tolerance; }
  double wet_depth(const Vec3& x) const override {
    const double depth = -distance(x);
    // min(φ) only ever underestimates a depth (the union's boundary is no nearer than a part's), so a point
    // deeper than the layers needs no correction.
    if (depth > search_radius) return depth;
    if (const auto j = junction(x)) return j->depth;
    return depth;
  }
  Vec3 outward_normal(const Vec3& x, double e, int dim) const override {
    // 3D, several parts: the exact gradient of the union's signed distance, from the nearest point of the union's
    // boundary on the parts' own faces. min(φ) of the level sets, sampled at Δx, rounds edges and reads hidden faces
    // near junctions; the exact direction does neither (checked against an independent exact union by
    // wall_normal_check.hpp: on Yokosuka every wall normal within 0.9 of it, against 672 below before; all 97 257 now).
    if (const auto n = nearest_boundary_direction(x)) return *n;
    if (const auto j = junction(x)) return j->normal;
    Vec3 n{};  // ∇φ of the union by central differences
    for (int d = 0; d < dim; ++d) {
      Vec3 a = x, b = x;
      a[d] += e;
      b[d] -= e;
      n[d] = (distance(a) - distance(b)) / (2 * e);
    }
    const double nn = sim::norm(n);
    return nn > 0 ? n / nn : n;
  }

  // ∇φ of the union at x, exactly: the direction from x to its nearest point p of the union's boundary (x inside),
  // or from p to x (x outside), inside decided exactly on the parts' faces; on the boundary itself, the outward
  // direction there. 3D with a union surface only (else nullopt; also when no boundary is within the layers).
  std::optional<Vec3> nearest_boundary_direction(const Vec3& x) const {
    if (!union_surface || dimension_ != 3) return std::nullopt;
    // A small search first (the level set's |φ| plus a spacing), the whole layer only when that finds nothing:
    // the first visible point within the small radius is the nearest of all.
    const double full = search_radius + lattice_dx, small = std::abs(distance(x)) + lattice_dx;
    auto p = small < full ? nearest_boundary(x, small) : std::nullopt;
    if (!p) p = nearest_boundary(x, full);
    if (!p) return std::nullopt;
    if (p->distance < 1e-6 * lattice_dx) return p->out;
    const Vec3 m = union_surface->inside(x) ? p->point - x : x - p->point;
    return m / sim::norm(m);
  }
  // A point of a part's face is on the union's boundary unless it lies inside another part: just in front of it
  // (a thousandth of a spacing along its outward direction) is then inside that part, tested exactly. Gaps
  // between parts stay open however narrow, as the data have them.
  std::optional<UnionSurface::Nearest> nearest_boundary(const Vec3& y, double radius) const {
    const double t = 1e-3 * lattice_dx;
    const auto hidden = [this, t](const Vec3& q, const Vec3& out, int a, int b) {
      return union_surface->inside_part_other_than(q + out * t, a, b);
    };
    return union_surface->nearest_boundary_point(y, radius, hidden);
  }
  std::shared_ptr<const UnionSurface> union_surface;  // the parts' faces (city solids, 3D; null: none)
  double surface_tolerance = 0.0;
  double lattice_dx = 0.0;      // > 0: correct depths inside two parts (junction())
  double search_radius = 0.0;   // the deepest depth that matters (the solid layer thickness)
  double clearance(const Vec3& x) const override { return distance(x); }
  void bounds(Vec3& a, Vec3& b) const override { a = lo_; b = hi_; }

 private:
  LevelSet set_;
  int dimension_;
  std::optional<sc::VerticalSection> section_;
  std::array<double, 2> direction_{1, 0};
  Vec3 lo_, hi_;
  mutable bool cached_ = false;
  mutable Vec3 cached_x_;
  mutable std::optional<Junction> cached_junction_;
};

}  // namespace inundate::geometry
