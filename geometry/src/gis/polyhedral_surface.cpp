// faces_to_closed_mesh: planar 3D faces (PolyhedralSurface / TIN / Solid faces) → triangles (each face
// projected to its best-fit plane and triangulated by CGAL CDT) → a polygon soup repaired, oriented and turned
// into a mesh (CGAL Polygon_mesh_processing), oriented to bound a volume.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>

#include "gis_internal.hpp"

namespace inundate::geometry::gis {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
using V3 = std::array<double, 3>;

V3 newell_normal(const std::vector<V3>& ring) {
  V3 n{0, 0, 0};
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const V3& a = ring[k];
    const V3& b = ring[(k + 1) % ring.size()];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (l > 0)
    for (double& c : n) c /= l;
  return n;
}

}  // namespace

std::size_t faces_to_closed_mesh(const std::vector<std::vector<std::vector<V3>>>& faces, TriangleMesh& out) {
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& face : faces) {
    if (face.empty() || face[0].size() < 3) continue;
    const V3 n = newell_normal(face[0]);
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) continue;  // degenerate face
    // Plane basis (u, v) with u × v = n: counter-clockwise in (u, v) is the face's own orientation.
    const V3 t = std::abs(n[0]) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
    V3 u{t[1] * n[2] - t[2] * n[1], t[2] * n[0] - t[0] * n[2], t[0] * n[1] - t[1] * n[0]};
    const double lu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& c : u) c /= lu;
    const V3 v{n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
    const V3& o = face[0][0];
    std::vector<Ring> rings;
    std::vector<std::size_t> ids;
    for (const auto& ring3 : face) {
      rings.emplace_back();
      for (const auto& p : ring3) {
        const V3 d{p[0] - o[0], p[1] - o[1], p[2] - o[2]};
        rings.back().push_back({d[0] * u[0] + d[1] * u[1] + d[2] * u[2], d[0] * v[0] + d[1] * v[1] + d[2] * v[2]});
        ids.push_back(points.size());
        points.emplace_back(p[0], p[1], p[2]);
      }
    }
    for (const auto& tri : triangulate_rings(rings)) polygons.push_back({ids[tri[0]], ids[tri[1]], ids[tri[2]]});
  }
  out.vertices.clear();
  out.triangles.clear();
  if (polygons.empty()) return 1;
  PMP::repair_polygon_soup(points, polygons);  // merges duplicate points, drops degenerate/duplicate triangles
  PMP::orient_polygon_soup(points, polygons);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  std::size_t border = 0;
  for (auto h : mesh.halfedges())
    if (mesh.is_border(h)) ++border;
  if (border == 0) PMP::orient_to_bound_a_volume(mesh);
  std::vector<std::uint32_t> index(mesh.number_of_vertices());
  for (auto vtx : mesh.vertices()) {
    index[vtx.idx()] = static_cast<std::uint32_t>(out.vertices.size());
    const auto& p = mesh.point(vtx);
    out.vertices.push_back({p.x(), p.y(), p.z()});
  }
  for (auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (auto vtx : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if (k < 3) t[k++] = index[vtx.idx()];
    out.triangles.push_back(t);
  }
  return border;
}

}  // namespace inundate::geometry::gis
