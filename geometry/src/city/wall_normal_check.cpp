#include "wall_normal_check.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace inundate::geometry {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<Exact::Point_3>;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;

ExactMesh exact_mesh(const TriangleMesh& part, std::size_t index) {
  std::vector<Exact::Point_3> points;
  points.reserve(part.vertices.size());
  for (const auto& v : part.vertices) points.emplace_back(v[0], v[1], v[2]);
  std::vector<std::vector<std::size_t>> faces;
  faces.reserve(part.triangles.size());
  for (const auto& t : part.triangles) faces.push_back({t[0], t[1], t[2]});
  ExactMesh m;
  PMP::polygon_soup_to_polygon_mesh(points, faces, m);
  if (!CGAL::is_closed(m))
    throw std::runtime_error("wall normal check: solid part " + std::to_string(index) + " is not closed");
  if (!PMP::is_outward_oriented(m)) PMP::reverse_face_orientations(m);
  return m;
}

// The union of the parts as one closed surface, exactly: Boolean union by corefinement (CGAL Polygon Mesh
// Processing, exact constructions, so that a chain of unions stays free of rounding), then rounded to doubles
// for the distance queries. Faces hidden inside another part are gone, gaps between parts stay open however
// narrow, and concave edges stay sharp: the geometry as the data give it, with no voxel of its own.
Mesh exact_union(const std::vector<TriangleMesh>& meshes) {
  // Small parts first, the terrain (the largest) last: each union then corefines a small mesh with the result.
  std::vector<std::size_t> order(meshes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return meshes[a].triangles.size() < meshes[b].triangles.size(); });
  ExactMesh united;
  bool first = true;
  for (std::size_t k : order) {
    if (meshes[k].triangles.empty()) continue;
    ExactMesh part = exact_mesh(meshes[k], k);
    if (first) {
      united = std::move(part);
      first = false;
    } else if (!PMP::corefine_and_compute_union(united, part, united)) {
      throw std::runtime_error("wall normal check: the union with solid part " + std::to_string(k) +
                               " is not a closed 2-manifold (parts touching along an edge or at a vertex only)");
    }
  }
  Mesh out;
  std::vector<Mesh::Vertex_index> map(united.number_of_vertices());
  for (auto v : united.vertices()) {
    const Exact::Point_3& q = united.point(v);
    map[v.idx()] = out.add_vertex(K::Point_3(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())));
  }
  for (auto f : united.faces()) {
    std::vector<Mesh::Vertex_index> ring;
    for (auto v : CGAL::vertices_around_face(united.halfedge(f), united)) ring.push_back(map[v.idx()]);
    out.add_face(ring);
  }
  return out;
}

// The union's signed distance at any point, exact to the rounding of its vertices: the distance to the
// nearest face (AABB tree), negative inside (ray parity, CGAL::Side_of_triangle_mesh).
class UnionDistance {
 public:
  explicit UnionDistance(Mesh mesh)
      : mesh_(std::move(mesh)), tree_(faces(mesh_).first, faces(mesh_).second, mesh_), side_(tree_) {
    tree_.accelerate_distance_queries();
  }
  double operator()(const sim::Vec3& x) const {
    const K::Point_3 q(x.x, x.y, x.z);
    const double d = std::sqrt(tree_.squared_distance(q));
    return side_(q) == CGAL::ON_BOUNDED_SIDE ? -d : d;
  }
  // ∇φ at x, exactly: the unit direction from the nearest boundary point c (outside: x − c; inside: c − x); on
  // the surface itself, the normal of the face it lies on. On the medial axis (several nearest points) it is
  // the direction to the one the tree returns.
  sim::Vec3 gradient(const sim::Vec3& x) const {
    const K::Point_3 q(x.x, x.y, x.z);
    const auto [c, face] = tree_.closest_point_and_primitive(q);
    const sim::Vec3 v{x.x - c.x(), x.y - c.y(), x.z - c.z()};
    const double d = sim::norm(v);
    if (d > 1e-9 * (1.0 + sim::norm(x))) return side_(q) == CGAL::ON_BOUNDED_SIDE ? v * (-1.0 / d) : v / d;
    const auto n = PMP::compute_face_normal(face, mesh_);
    return {n.x(), n.y(), n.z()};
  }

 private:
  Mesh mesh_;
  Tree tree_;
  CGAL::Side_of_triangle_mesh<Mesh, K, CGAL::Default, Tree> side_;
};

}  // namespace

WallNormalCheck check_wall_normals(const std::vector<TriangleMesh>& meshes, const sim::Particles& p,
                                   const NormalCheckFrame& frame, double threshold) {
  WallNormalCheck out;
  out.done = true;
  out.threshold = threshold;
  if (std::all_of(meshes.begin(), meshes.end(), [](const TriangleMesh& m) { return m.triangles.empty(); })) return out;
  const UnionDistance phi(exact_union(meshes));
  const int dim = frame.dimension;
  std::array<double, 2> dir{1, 0};
  if (frame.section) {
    const double ex = frame.section->to[0] - frame.section->from[0], ey = frame.section->to[1] - frame.section->from[1];
    const double length = std::hypot(ex, ey);
    dir = {ex / length, ey / length};
  }
  // The simulation frame → the local 3D frame of the meshes (2D: (s, z) → from + s·direction at height z).
  auto to_3d = [&](const sim::Vec3& x) -> sim::Vec3 {
    if (dim == 3 || !frame.section) return {x.x, x.y, x.z};
    return {frame.section->from[0] + x.x * dir[0], frame.section->from[1] + x.x * dir[1], x.y};
  };
  auto sample = [&](const sim::Vec3& x) { return phi(to_3d(x)); };
  // ∇φ (in 2D its part in the section's plane, (s, z)).
  auto gradient = [&](const sim::Vec3& x) {
    const sim::Vec3 g = phi.gradient(to_3d(x));
    if (dim == 3 || !frame.section) return g;
    return sim::Vec3{g.x * dir[0] + g.y * dir[1], g.z, 0};
  };
  auto unit_dot = [](const sim::Vec3& g, const sim::Vec3& n) {
    const double gg = sim::norm(g), nn = sim::norm(n);
    return gg >= 0.5 && nn > 0 ? sim::dot(g, n) / (gg * nn) : -2.0;
  };
  const double reach = 0.25 * frame.dx;
  std::vector<std::pair<double, std::size_t>> scored;
  double sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sim::Kind::Wall) continue;
    const sim::Vec3& x = p.position[i];
    const sim::Vec3& n = p.normal[i];
    bool inside = true;
    for (int d = 0; d < dim - 1; ++d) inside = inside && x[d] >= frame.domain_lo[d] && x[d] <= frame.domain_hi[d];
    // The city's wall particles: inside the union, or in the outer layer the seeder adds at lattice sites within
    // Δx/2 outside a face (by its own level set, so allow a spacing). Walls of the domain lie outside it.
    if (!inside || sample(x) > frame.dx) continue;
    ++out.checked;
    double d = unit_dot(gradient(x), n);
    if (d < threshold) {
      // Near an edge, a corner or the middle of a thin part φ has a kink, and its gradient there is set-valued
      // (Clarke's generalised gradient: the convex hull of the limits of nearby gradients), and which side of the
      // kink a lattice point reads may turn on rounding. So the normal passes when it matches the gradient at a
      // point within Δx/4 (near_kink), or a direction in the hull of two or three of those gradients (medial:
      // between the faces meeting there); opposite gradients (the middle of a thin part) span no direction.
      std::vector<sim::Vec3> near{gradient(x)};
      for (int a = 0; a < dim; ++a)
        for (double side : {-1.0, 1.0}) {
          sim::Vec3 y = x;
          y[a] += side * reach;
          near.push_back(gradient(y));
        }
      double best = d;
      for (const sim::Vec3& g : near) best = std::max(best, unit_dot(g, n));
      if (best >= threshold) {
        ++out.near_kink;
        d = best;
      } else {
        double hull = best;
        const std::size_t m = near.size();
        for (std::size_t a = 0; a < m; ++a)
          for (std::size_t b = a + 1; b < m; ++b)
            for (std::size_t c = b; c < m; ++c)  // c == b: the pair a, b
              for (int u = 0; u <= 10; ++u)
                for (int v = 0; u + v <= 10; ++v) {
                  const double wa = u / 10.0, wb = v / 10.0, wc = 1.0 - wa - wb;
                  hull = std::max(hull, unit_dot(near[a] * wa + near[b] * wb + near[c] * wc, n));
                }
        if (hull >= threshold) {
          ++out.medial;
          d = hull;
        }
      }
    }
    sum += d;
    if (d < threshold) ++out.below;
    out.min_dot = std::min(out.min_dot, d);
    scored.emplace_back(d, i);
  }
  out.mean_dot = out.checked > 0 ? sum / static_cast<double>(out.checked) : 1.0;
  const std::size_t keep = std::min<std::size_t>(20, scored.size());
  std::partial_sort(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(keep), scored.end());
  for (std::size_t k = 0; k < keep; ++k) {
    out.worst.push_back(scored[k].second);
    out.worst_dot.push_back(scored[k].first);
  }
  return out;
}

}  // namespace inundate::geometry
