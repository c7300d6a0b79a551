// LocalFrame: PLATEAU footprints (EPSG:6697 lat/lon in the file) land where PROJ puts them in EPSG:6677;
// unparseable CRSs are errors naming the CRS.
#include <gtest/gtest.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>

#include "city_test_util.hpp"

using namespace inundate;
using namespace inundate::geometry;

namespace {
std::array<double, 2> centroid(const std::vector<std::array<double, 2>>& ring) {
  double a = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const auto& p = ring[k];
    const auto& q = ring[(k + 1) % ring.size()];
    const double c = p[0] * q[1] - q[0] * p[1];
    a += c;
    cx += (p[0] + q[0]) * c;
    cy += (p[1] + q[1]) * c;
  }
  return {cx / (3 * a), cy / (3 * a)};
}
}  // namespace

TEST(LocalFrame, PlateauFootprintCentroidsLandWhereProjPutsThem) {
  const std::array<double, 2> origin{-8600.0, -82000.0};
  LocalFrame frame("EPSG:6677", origin);
  scenarios::BuildingsNode node;
  node.height_rule = scenarios::HeightRule::Solid;
  node.id_attribute = "gml_id";
  const auto r = read_buildings(node, city_test::data("cities/yokosuka_plateau/52397519_bldg_6697_op.gml"), frame,
                                Rect{-1e7, -1e7, 1e7, 1e7}, [](double, double) { return 0.0; },
                                [](const std::string&) {});
  std::map<std::string, const Building*> by_id;
  for (const auto& b : r.buildings) by_id[b.id] = &b;

  // The reference: the lod0 footprints (lon lat WKT) of the csv beside the file, through a separate PROJ
  // transformation JGD2011 (EPSG:6668, lon/lat order) → EPSG:6677.
  OGRSpatialReference src, dst;
  ASSERT_EQ(src.importFromEPSG(6668), OGRERR_NONE);
  ASSERT_EQ(dst.importFromEPSG(6677), OGRERR_NONE);
  src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  dst.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&src, &dst));
  ASSERT_TRUE(ct);
  std::ifstream csv(city_test::data("cities/yokosuka_plateau/yokosuka_buildings_footprints_heights.csv"));
  std::string line;
  int checked = 0;
  double worst = 0;
  while (std::getline(csv, line)) {
    const auto q = line.find("\"POLYGON");
    if (line.rfind("bldg_", 0) != 0 || q == std::string::npos) continue;
    const std::string id = line.substr(0, line.find(','));
    const std::string wkt = line.substr(q + 1, line.find('"', q + 1) - q - 1);
    OGRGeometry* g = nullptr;
    ASSERT_EQ(OGRGeometryFactory::createFromWkt(wkt.c_str(), nullptr, &g), OGRERR_NONE) << wkt;
    std::unique_ptr<OGRGeometry> geom(g);
    std::unique_ptr<OGRPoint> c(new OGRPoint);
    ASSERT_EQ(geom->Centroid(c.get()), OGRERR_NONE);
    double x = c->getX(), y = c->getY();
    ASSERT_GT(x, 139.0);  // lon first
    ASSERT_TRUE(ct->Transform(1, &x, &y));
    ASSERT_TRUE(by_id.count(id)) << id;
    const auto mine = centroid(by_id[id]->footprint[0]);
    worst = std::max({worst, std::abs(mine[0] - (x - origin[0])), std::abs(mine[1] - (y - origin[1]))});
    EXPECT_NEAR(mine[0], x - origin[0], 0.1) << id;
    EXPECT_NEAR(mine[1], y - origin[1], 0.1) << id;
    ++checked;
  }
  std::printf("%d footprint centroids, largest offset from PROJ %.4f m\n", checked, worst);
  EXPECT_GE(checked, 10);
}

TEST(LocalFrame, LonLatAndOriginRoundTrip) {
  LocalFrame frame("EPSG:32605", {500000.0, 0.0});
  const auto p = frame.lonlat_to_local(-153.0, 0.0);  // the central meridian of UTM 5 on the equator
  EXPECT_NEAR(p[0], 0.0, 1e-6);
  EXPECT_NEAR(p[1], 0.0, 1e-6);
  EXPECT_NE(frame.wkt().find("UTM zone 5N"), std::string::npos);
  std::vector<std::array<double, 3>> pts{{500100.0, 200.0, 7.0}};
  frame.to_local("EPSG:32605", pts, "pts");
  EXPECT_NEAR(pts[0][0], 100.0, 1e-9);
  EXPECT_NEAR(pts[0][1], 200.0, 1e-9);
  EXPECT_EQ(pts[0][2], 7.0);
}

TEST(LocalFrame, BadCrsNamesTheCrs) {
  try {
    LocalFrame("EPSG:999999", {0, 0});
    FAIL();
  } catch (const CityDataError& e) {
    EXPECT_NE(std::string(e.what()).find("EPSG:999999"), std::string::npos) << e.what();
  }
  LocalFrame frame("EPSG:6677", {0, 0});
  std::vector<std::array<double, 3>> pts{{139.7, 35.2, 0}};
  try {
    frame.to_local("not a crs", pts, "roads.gpkg");
    FAIL();
  } catch (const CityDataError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("roads.gpkg"), std::string::npos) << w;
    EXPECT_NE(w.find("not a crs"), std::string::npos) << w;
  }
}
