// read_mesh: OBJ/PLY/STL/OFF via CGAL::IO::read_polygon_soup, repaired (PMP::repair_polygon_soup,
// orient_polygon_soup, stitch_borders, remove_degenerate_faces) when asked, triangulated, checked closed,
// oriented outward (orient_to_bound_a_volume) and scaled.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "city_data.hpp"

namespace inundate::geometry {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::size_t border_edges(const Mesh& m) {
  std::size_t n = 0;
  for (auto h : m.halfedges())
    if (m.is_border(h)) ++n;
  return n;
}
}  // namespace

TriangleMesh read_mesh(const std::string& file, double scale, bool repair, const Warn& warn) {
  std::string ext = std::filesystem::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".obj" && ext != ".ply" && ext != ".stl" && ext != ".off")
    throw CityDataError(file + ": unknown mesh format '" + ext + "'; supported: .obj, .ply, .stl, .off");
  if (!(scale > 0)) throw CityDataError(file + ": mesh scale must be positive");
  if (std::error_code ec; !std::filesystem::exists(file, ec)) throw CityDataError(file + ": no such file");
  if (!std::ifstream(file)) throw CityDataError(file + ": cannot open the mesh file (not readable)");
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(file, points, polygons) || polygons.empty())
    throw CityDataError(file + ": cannot read a mesh from the file (no faces, or not valid " + ext + ")");

  if (repair) {
    const std::size_t before = points.size() + polygons.size();
    PMP::repair_polygon_soup(points, polygons);
    if (const std::size_t after = points.size() + polygons.size(); after < before)
      warn(file + ": repaired the polygon soup (" + std::to_string(before - after) + " points/faces removed)");
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    if (!PMP::orient_polygon_soup(points, polygons))
      warn(file + ": the mesh is not manifold; vertices were duplicated to orient it");
  }
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (repair) {
    const std::size_t stitched = PMP::stitch_borders(mesh);
    if (stitched > 0) warn(file + ": stitched " + std::to_string(stitched) + " border edge pairs");
  }
  if (!PMP::triangulate_faces(mesh)) throw CityDataError(file + ": some faces cannot be triangulated");
  if (repair) {
    PMP::remove_degenerate_faces(mesh);
    mesh.collect_garbage();
  }
  if (const std::size_t b = border_edges(mesh); b > 0)
    throw CityDataError(file + ": the mesh is not closed: " + std::to_string(b) + " border edges" +
                        (repair ? " after repair" : " (repair is off)"));
  PMP::orient_to_bound_a_volume(mesh);

  TriangleMesh out;
  std::vector<std::uint32_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  for (auto v : mesh.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(out.vertices.size());
    const auto& p = mesh.point(v);
    out.vertices.push_back({p.x() * scale, p.y() * scale, p.z() * scale});
  }
  for (auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if (k < 3) t[k++] = index[v.idx()];
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace inundate::geometry
