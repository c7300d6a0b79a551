#include "union_surface.hpp"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>

namespace inundate::geometry {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<K::Triangle_3>;
using Segments = std::vector<K::Segment_3>;
using TriangleTree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>>>;
using SegmentTree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_segment_primitive<K, Segments::const_iterator>>>;
using PartMesh = CGAL::Surface_mesh<K::Point_3>;
using Side = CGAL::Side_of_triangle_mesh<PartMesh, K>;
using sim::Vec3;

Vec3 vec(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }
K::Point_3 point(const Vec3& v) { return {v.x, v.y, v.z}; }

// The closest point of the triangle abc to p (Ericson, Real-Time Collision Detection, 2005, §5.1.5: by the
// Voronoi region of p among the triangle's vertices, edges and face).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = sim::dot(ab, ap), d2 = sim::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = sim::dot(ab, bp), d4 = sim::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = sim::dot(ab, cp), d6 = sim::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = sim::norm2(ab);
  const double t = len2 > 0 ? std::clamp(sim::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return a + ab * t;
}

// Where the triangle t crosses the plane through o with normal n: two points (equal when it touches in one).
bool plane_crossing(const std::array<Vec3, 3>& t, const Vec3& o, const Vec3& n, double tolerance, Vec3& p, Vec3& q) {
  std::array<double, 3> d{};
  for (int i = 0; i < 3; ++i) {
    d[i] = sim::dot(t[i] - o, n);
    if (std::abs(d[i]) < tolerance) d[i] = 0;
  }
  if ((d[0] > 0 && d[1] > 0 && d[2] > 0) || (d[0] < 0 && d[1] < 0 && d[2] < 0)) return false;
  if (d[0] == 0 && d[1] == 0 && d[2] == 0) return false;  // coplanar: their edges meet the other faces
  int found = 0;
  Vec3 points[2];
  auto add = [&](const Vec3& v) {
    if (found < 2) points[found++] = v;
    else if (sim::norm2(v - points[0]) > sim::norm2(points[1] - points[0])) points[1] = v;
  };
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (d[i] == 0) add(t[i]);
    if ((d[i] < 0 && d[j] > 0) || (d[i] > 0 && d[j] < 0)) add(t[i] + (t[j] - t[i]) * (d[i] / (d[i] - d[j])));
  }
  if (found == 0) return false;
  p = points[0];
  q = found > 1 ? points[1] : points[0];
  return true;
}

// The segment where two triangles cross (Möller, "A fast triangle-triangle intersection test", 1997: each
// triangle cut by the other's plane, the two cuts overlapped along the planes' common line). false: they do
// not cross, touch in a point, or are coplanar.
bool crossing_segment(const std::array<Vec3, 3>& t, const Vec3& nt, const std::array<Vec3, 3>& u, const Vec3& nu,
                      double tolerance, Vec3& a, Vec3& b) {
  Vec3 line = sim::cross(nt, nu);
  const double ln = sim::norm(line);
  if (!(ln > 1e-9)) return false;  // parallel planes
  line = line / ln;
  Vec3 p0, p1, q0, q1;
  if (!plane_crossing(t, u[0], nu, tolerance, p0, p1) || !plane_crossing(u, t[0], nt, tolerance, q0, q1)) return false;
  double s0 = sim::dot(p0, line), s1 = sim::dot(p1, line);
  if (s1 < s0) { std::swap(p0, p1); std::swap(s0, s1); }
  const double r0 = std::min(sim::dot(q0, line), sim::dot(q1, line)), r1 = std::max(sim::dot(q0, line), sim::dot(q1, line));
  const double lo = std::max(s0, r0), hi = std::min(s1, r1);
  if (!(hi - lo > tolerance) || !(s1 - s0 > 0)) return false;
  a = p0 + (p1 - p0) * ((lo - s0) / (s1 - s0));
  b = p0 + (p1 - p0) * ((hi - s0) / (s1 - s0));
  return true;
}

// Six times the signed volume of a closed mesh: > 0 when its faces are wound with outward normals.
double signed_volume6(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) {
    const auto& a = m.vertices[t[0]];
    const auto& b = m.vertices[t[1]];
    const auto& c = m.vertices[t[2]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v;
}

}  // namespace

struct UnionSurface::Impl {
  Triangles triangles;
  std::vector<int> triangle_part;
  std::vector<Vec3> triangle_normal;  // unit, outward of its part
  TriangleTree triangle_tree;
  // Where the faces of two parts cross: the union's concave edges (and, inside the union, hidden crossings).
  Segments segments;
  std::vector<std::array<int, 2>> segment_parts;
  std::vector<Vec3> segment_out;  // unit: between the two faces' outward normals, into the exterior wedge
  SegmentTree segment_tree;
  // Each part as a face graph, for the exact inside test, with its bounding box.
  std::vector<std::unique_ptr<PartMesh>> part_meshes;
  std::vector<std::unique_ptr<Side>> part_sides;
  std::vector<CGAL::Bbox_3> part_boxes;
};

UnionSurface::UnionSurface(const std::vector<const TriangleMesh*>& parts) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  int part = 0, largest = -1;
  std::size_t largest_size = 0;
  for (const TriangleMesh* mesh : parts) {
    if (mesh == nullptr || mesh->triangles.empty()) continue;
    const double orientation = signed_volume6(*mesh) < 0 ? -1.0 : 1.0;
    for (const auto& t : mesh->triangles) {
      const auto& a = mesh->vertices[t[0]];
      const auto& b = mesh->vertices[t[1]];
      const auto& c = mesh->vertices[t[2]];
      const Vec3 va{a[0], a[1], a[2]}, vb{b[0], b[1], b[2]}, vc{c[0], c[1], c[2]};
      const Vec3 n = sim::cross(vb - va, vc - va);
      const double nn = sim::norm(n);
      if (!(nn > 1e-12)) continue;  // degenerate: no face of its own
      m.triangles.emplace_back(point(va), point(vb), point(vc));
      m.triangle_part.push_back(part);
      m.triangle_normal.push_back(n * (orientation / nn));
    }
    {
      std::vector<K::Point_3> points;
      for (const auto& v : mesh->vertices) points.emplace_back(v[0], v[1], v[2]);
      std::vector<std::vector<std::size_t>> faces;
      for (const auto& t : mesh->triangles) faces.push_back({t[0], t[1], t[2]});
      auto pm = std::make_unique<PartMesh>();
      CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, *pm);
      CGAL::Bbox_3 box;
      for (const auto& q : points) box += q.bbox();
      m.part_boxes.push_back(box);
      m.part_sides.push_back(std::make_unique<Side>(*pm));
      m.part_meshes.push_back(std::move(pm));
    }
    if (mesh->triangles.size() > largest_size) {
      largest_size = mesh->triangles.size();
      largest = part;
    }
    ++part;
  }
  m.triangle_tree.insert(m.triangles.cbegin(), m.triangles.cend());
  m.triangle_tree.build();
  m.triangle_tree.accelerate_distance_queries();
  // The crossing curves, pair by pair of triangles of different parts. Each pair once: from the lower part's
  // side, and the largest part's (the terrain's many triangles) never walked, only found.
  auto corners = [&m](std::size_t i) {
    const K::Triangle_3& t = m.triangles[i];
    return std::array<Vec3, 3>{vec(t.vertex(0)), vec(t.vertex(1)), vec(t.vertex(2))};
  };
  const CGAL::Bbox_3 all = m.triangles.empty() ? CGAL::Bbox_3() : m.triangle_tree.bbox();
  const double scale = std::max({1.0, all.xmax() - all.xmin(), all.ymax() - all.ymin(), all.zmax() - all.zmin()});
  std::vector<Triangles::const_iterator> hits;
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const int pi = m.triangle_part[i];
    if (pi == largest) continue;
    hits.clear();
    m.triangle_tree.all_intersected_primitives(m.triangles[i], std::back_inserter(hits));
    for (const auto& it : hits) {
      const std::size_t j = static_cast<std::size_t>(it - m.triangles.cbegin());
      const int pj = m.triangle_part[j];
      if (pj == pi || (pj != largest && pj < pi)) continue;
      Vec3 a, b;
      if (!crossing_segment(corners(i), m.triangle_normal[i], corners(j), m.triangle_normal[j], 1e-9 * scale, a, b))
        continue;
      Vec3 out = m.triangle_normal[i] + m.triangle_normal[j];
      const double on = sim::norm(out);
      if (!(on > 1e-9)) continue;  // opposite faces touching: no exterior between them
      m.segments.emplace_back(point(a), point(b));
      m.segment_parts.push_back({pi, pj});
      m.segment_out.push_back(out / on);
    }
  }
  if (!m.segments.empty()) {
    m.segment_tree.insert(m.segments.cbegin(), m.segments.cend());
    m.segment_tree.build();
  }
}

UnionSurface::~UnionSurface() = default;
UnionSurface::UnionSurface(UnionSurface&&) noexcept = default;
UnionSurface& UnionSurface::operator=(UnionSurface&&) noexcept = default;

std::size_t UnionSurface::crossing_segments() const { return impl_->segments.size(); }

bool UnionSurface::inside_part_other_than(const Vec3& x, int a, int b) const {
  const Impl& m = *impl_;
  const K::Point_3 q = point(x);
  for (std::size_t k = 0; k < m.part_sides.size(); ++k) {
    if (static_cast<int>(k) == a || static_cast<int>(k) == b) continue;
    const CGAL::Bbox_3& box = m.part_boxes[k];
    if (x.x < box.xmin() || x.x > box.xmax() || x.y < box.ymin() || x.y > box.ymax() || x.z < box.zmin() ||
        x.z > box.zmax())
      continue;
    if ((*m.part_sides[k])(q) == CGAL::ON_BOUNDED_SIDE) return true;
  }
  return false;
}

std::optional<UnionSurface::Nearest> UnionSurface::nearest_boundary_point(const Vec3& x, double radius,
                                                                          const Hidden& hidden) const {
  const Impl& m = *impl_;
  struct Candidate {
    double d2;
    Vec3 p;
    int a, b;
    Vec3 out;
  };
  // Fast path: the nearest point of all the faces (the tree's distance query), when it is not hidden. No
  // candidate can be nearer: a crossing curve lies on faces too.
  if (!m.triangles.empty()) {
    const auto [q, it] = m.triangle_tree.closest_point_and_primitive(point(x));
    const std::size_t i = static_cast<std::size_t>(it - m.triangles.cbegin());
    const Vec3 p = vec(q);
    const double d = sim::norm(p - x);
    if (d > radius) return std::nullopt;
    if (!hidden(p, m.triangle_normal[i], m.triangle_part[i], -1)) return Nearest{p, d, m.triangle_normal[i]};
  }
  std::vector<Candidate> candidates;
  const CGAL::Bbox_3 box(x.x - radius, x.y - radius, x.z - radius, x.x + radius, x.y + radius, x.z + radius);
  const double r2 = radius * radius;
  std::vector<Triangles::const_iterator> triangles;
  m.triangle_tree.all_intersected_primitives(box, std::back_inserter(triangles));
  for (const auto& it : triangles) {
    const std::size_t i = static_cast<std::size_t>(it - m.triangles.cbegin());
    const Vec3 p = closest_on_triangle(x, vec(it->vertex(0)), vec(it->vertex(1)), vec(it->vertex(2)));
    const double d2 = sim::norm2(p - x);
    if (d2 <= r2) candidates.push_back({d2, p, m.triangle_part[i], -1, m.triangle_normal[i]});
  }
  if (!m.segments.empty()) {
    std::vector<Segments::const_iterator> segments;
    m.segment_tree.all_intersected_primitives(box, std::back_inserter(segments));
    for (const auto& it : segments) {
      const std::size_t i = static_cast<std::size_t>(it - m.segments.cbegin());
      const Vec3 p = closest_on_segment(x, vec(it->source()), vec(it->target()));
      const double d2 = sim::norm2(p - x);
      if (d2 <= r2) candidates.push_back({d2, p, m.segment_parts[i][0], m.segment_parts[i][1], m.segment_out[i]});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& u, const Candidate& v) { return u.d2 < v.d2; });
  for (const Candidate& c : candidates)
    if (!hidden(c.p, c.out, c.a, c.b)) return Nearest{c.p, std::sqrt(c.d2), c.out};
  return std::nullopt;
}

}  // namespace inundate::geometry
