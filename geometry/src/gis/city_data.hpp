#pragma once
// City data in the local frame, read through GDAL/OGR (and repaired with CGAL): what the seeding pipeline
// (OpenVDB) consumes. No GDAL, CGAL or OpenVDB type appears here; they stay in the .cpp files.
//
// Local frame: x = easting − origin[0], y = northing − origin[1], z = CRS height (m), in the scenario CRS.
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "inundate/scenarios/scenario.hpp"

namespace inundate::geometry {

// Every problem with city input. what() names the file, the layer/feature where there is one, and what
// was expected, e.g. "buildings.gpkg: layer 'bldg': attribute 'hgt' does not exist; attributes: id, height, name".
class CityDataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Warn = std::function<void(const std::string&)>;  // non-fatal notes (skipped features, repairs)

// A horizontal axis-aligned box in the local frame.
struct Rect {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
};

// The scenario CRS and origin; converts coordinates of any source CRS into the local frame.
class LocalFrame {
 public:
  // `crs`: "EPSG:6677", a WKT, or anything OGRSpatialReference::SetFromUserInput takes. Throws CityDataError.
  LocalFrame(const std::string& crs, std::array<double, 2> origin);
  ~LocalFrame();
  LocalFrame(LocalFrame&&) noexcept;
  LocalFrame& operator=(LocalFrame&&) noexcept;

  std::string wkt() const;  // WKT2 of the scenario CRS
  std::array<double, 2> origin() const;

  // Source CRS (same input forms) → local frame, in place, for points given in the source CRS's
  // traditional GIS order (lon, lat / easting, northing). Throws CityDataError naming `what` when the
  // CRS cannot be parsed or transformed.
  void to_local(const std::string& source_crs, std::vector<std::array<double, 3>>& points,
                const std::string& what) const;
  // WGS 84 longitude/latitude (degrees) → local x, y.
  std::array<double, 2> lonlat_to_local(double lon, double lat) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Ground elevation on a regular grid in the local frame. z is row-major (j * nx + i), cell centres at
// (x0 + i·cell, y0 + j·cell); NaN where there is no data.
struct HeightGrid {
  double x0 = 0, y0 = 0, cell = 1;
  int nx = 0, ny = 0;
  std::vector<float> z;
  // Bilinear (or nearest) sample; NaN outside the grid or next to a NaN.
  double sample(double x, double y, scenarios::Sampling sampling = scenarios::Sampling::Bilinear) const;
};

// The terrain of a `terrain` node over `area` (local frame) at spacing `cell`: rasters are warped by GDAL
// from their CRS into the scenario CRS (bilinear or nearest as the node says); the node's vertical_offset is
// applied; analytic terrains are evaluated. A raster with no CRS needs node.source_crs (else an error saying
// so); a geographic raster with 0–360 longitudes is shifted to −180–180 with a warning. NoData inside
// `area`: filled (GDALFillNodata) when node.fill_nodata, else CityDataError with the count and the place.
// A raster that does not overlap `area`: CityDataError naming both extents.
HeightGrid terrain_grid(const scenarios::TerrainNode& node, const std::string& file, const LocalFrame& frame,
                        const Rect& area, double cell, const Warn& warn);

// A plane or slope terrain evaluated at the cell centres of the grid over `area` (what terrain_grid does for
// them; no CRS needed).
HeightGrid analytic_terrain_grid(const scenarios::TerrainNode& node, const Rect& area, double cell);

// A closed, outward-oriented triangle mesh in the local frame.
struct TriangleMesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

struct Building {
  std::string id;                                  // id_attribute value, or the FID
  std::map<std::string, std::string> attributes;   // every attribute of the feature, as text
  std::vector<std::vector<std::array<double, 2>>> footprint;  // outer ring(s) then holes, local x, y
  double ground = 0, roof = 0;                     // z range of the solid (m)
  TriangleMesh solid;
};

struct BuildingsResult {
  std::vector<Building> buildings;
  int read = 0, skipped = 0, filtered = 0, repaired = 0;
};

// The buildings of a `buildings` node inside `area` (and the node's filter): footprints validated and
// repaired (orientation, duplicate vertices, self-intersections, holes), extruded from the lowest ground
// under the footprint (`ground(x, y)`, NaN where unknown → error naming the feature) to the roof by the
// node's height rule; `solid` rule: PolyhedralSurfaces/TINs/solids triangulated and used as they are.
// Footprints were read but none overlaps `area`: CityDataError naming both extents (a wrong CRS or origin).
BuildingsResult read_buildings(const scenarios::BuildingsNode& node, const std::string& file,
                               const LocalFrame& frame, const Rect& area,
                               const std::function<double(double, double)>& ground, const Warn& warn);

// An OBJ/PLY/STL/OFF file as a closed, outward-oriented triangle mesh (vertices × scale, in the file's own
// frame). Open meshes are repaired when `repair` and still-open ones are a CityDataError with the count of
// border edges.
TriangleMesh read_mesh(const std::string& file, double scale, bool repair, const Warn& warn);

// Signed volume of a closed mesh (positive when outward-oriented).
double mesh_volume(const TriangleMesh& mesh);

}  // namespace inundate::geometry
