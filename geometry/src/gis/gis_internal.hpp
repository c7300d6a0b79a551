#pragma once
// Helpers shared by the city-data readers (src/gis/*.cpp). Plain types only: GDAL and CGAL headers stay in
// the .cpp files (OGRSpatialReference is only forward-declared).
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "city_data.hpp"

class OGRSpatialReference;

namespace inundate::geometry::gis {

using Ring = std::vector<std::array<double, 2>>;
// One polygon: the outer ring first (counter-clockwise), then its holes (clockwise); rings not closed
// (the first vertex is not repeated at the end).
using Polygon2 = std::vector<Ring>;

// GDALAllRegister(), once per process, thread-safely.
void ensure_gdal_registered();

// The message for a GDALDataset::Open of `file` that failed: "FILE: no such file" when `file` is a plain path
// that does not exist, else "FILE: cannot open as KIND (GDAL: last error message)". Call CPLErrorReset() before
// the Open so that the last error is the Open's.
std::string open_error(const std::string& file, const std::string& kind);

// Parses a CRS given as "EPSG:n", WKT, PROJ string, ... into `srs` with the traditional GIS axis order.
// Throws CityDataError naming `what` and the CRS text.
void parse_crs(const std::string& crs, OGRSpatialReference& srs, const std::string& what);

// A coordinate transformation from a source CRS into a local frame (x, y minus the origin; z kept).
class ToLocal {
 public:
  // `source` keeps its own data-axis mapping (use the layer's SRS as OGR gives it).
  ToLocal(const OGRSpatialReference& source, const LocalFrame& frame, const std::string& what);
  ~ToLocal();
  ToLocal(const ToLocal&) = delete;
  ToLocal& operator=(const ToLocal&) = delete;
  void apply(std::vector<std::array<double, 3>>& points) const;  // throws CityDataError on failure

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Constrained Delaunay triangulation (CGAL) of the area bounded by `rings` (outer ring(s) and holes, in any
// orientation; nesting decides what is inside). Triangles index the rings' vertices in order of appearance
// (ring 0 first) and are counter-clockwise.
std::vector<std::array<std::uint32_t, 3>> triangulate_rings(const std::vector<Ring>& rings);

// Cleans a polygon with CGAL: drops repeated and collinear consecutive vertices, orients the outer ring
// counter-clockwise and the holes clockwise, drops degenerate holes; false when the outer ring is not a simple
// polygon with an area afterwards. `changed` is set when vertices were removed.
bool clean_polygon(Polygon2& polygon, bool& changed);
double polygon_area(const Polygon2& polygon);  // outer area minus holes (m²)

// Closed outward mesh of the prism over `polygons` from z0 to z1 (z1 > z0), appended to `mesh`.
void extrude_polygons(const std::vector<Polygon2>& polygons, double z0, double z1, TriangleMesh& mesh);

// Planar 3D faces (outer ring then holes each, rings not closed) → a triangle soup → duplicate vertices
// merged → oriented (CGAL PMP) → a closed, outward-oriented mesh. Returns the number of border edges left
// (0 = closed); the mesh is filled either way.
std::size_t faces_to_closed_mesh(const std::vector<std::vector<std::vector<std::array<double, 3>>>>& faces,
                                 TriangleMesh& mesh);

}  // namespace inundate::geometry::gis
