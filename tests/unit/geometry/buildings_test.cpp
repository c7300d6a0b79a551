// read_buildings: PLATEAU CityGML solids, extruded GeoJSON footprints, repairs, height-attribute errors.
#include <gtest/gtest.h>

#include <cmath>

#include "city_test_util.hpp"

using namespace inundate;
using namespace inundate::geometry;

namespace {
const Rect kEverywhere{-1e7, -1e7, 1e7, 1e7};
auto flat_ground(double z) {
  return [z](double, double) { return z; };
}

// A GeoJSON FeatureCollection in EPSG:32605 (metres), one feature per (properties, coordinates) pair.
std::string geojson(const std::vector<std::pair<std::string, std::string>>& features) {
  std::string s =
      R"({"type":"FeatureCollection","crs":{"type":"name","properties":{"name":"urn:ogc:def:crs:EPSG::32605"}},"features":[)";
  for (std::size_t k = 0; k < features.size(); ++k)
    s += std::string(k ? "," : "") + R"({"type":"Feature","properties":)" + features[k].first +
         R"(,"geometry":{"type":"Polygon","coordinates":)" + features[k].second + "}}";
  return s + "]}";
}
const LocalFrame& utm() {
  static LocalFrame f("EPSG:32605", {500000.0, 2000000.0});
  return f;
}
scenarios::BuildingsNode attribute_node() {
  scenarios::BuildingsNode n;
  n.height_rule = scenarios::HeightRule::Attribute;
  n.height_attribute = "height";
  n.id_attribute = "name";
  return n;
}
}  // namespace

TEST(ReadBuildings, YokosukaPlateauSolidsAreClosedAndInTheFileZRange) {
  LocalFrame frame("EPSG:6677", {-53000.0, -43000.0});
  scenarios::BuildingsNode node;
  node.height_rule = scenarios::HeightRule::Solid;
  node.id_attribute = "gml_id";
  std::vector<std::string> notes;
  const auto r = read_buildings(node, city_test::data("cities/yokosuka_plateau/52397519_bldg_6697_op.gml"), frame,
                                kEverywhere, flat_ground(0.0), [&](const std::string& s) { notes.push_back(s); });
  EXPECT_EQ(r.read, 13);
  EXPECT_EQ(r.skipped, 0);
  ASSERT_EQ(r.buildings.size(), 13u);
  for (const auto& b : r.buildings) {
    EXPECT_TRUE(city_test::closed(b.solid)) << b.id;
    EXPECT_GT(mesh_volume(b.solid), 0.0) << b.id;
    EXPECT_GE(b.ground, 2.19 - 0.01) << b.id;
    EXPECT_LE(b.roof, 21.73 + 0.01) << b.id;
    EXPECT_GT(b.roof - b.ground, 1.0) << b.id;
    EXPECT_FALSE(b.footprint.empty()) << b.id;
    EXPECT_EQ(b.attributes.at("gml_id"), b.id);
  }
  for (const auto& n : notes) std::printf("note: %s\n", n.c_str());
}

TEST(ReadBuildings, BoxFootprintExtrudesToAreaTimesHeight) {
  const auto dir = city_test::scratch("bldg_box");
  const double x0 = 500010, y0 = 2000020;  // 20 m × 10 m
  char ring[256];
  std::snprintf(ring, sizeof ring, "[[[%.1f,%.1f],[%.1f,%.1f],[%.1f,%.1f],[%.1f,%.1f],[%.1f,%.1f]]]", x0, y0, x0 + 20,
                y0, x0 + 20, y0 + 10, x0, y0 + 10, x0, y0);
  const auto f = city_test::write(dir / "box.geojson", geojson({{R"({"name":"box","height":12.5})", ring}}));
  const auto r = read_buildings(attribute_node(), f, utm(), kEverywhere, flat_ground(1.5), [](const std::string&) {});
  ASSERT_EQ(r.buildings.size(), 1u);
  const auto& b = r.buildings[0];
  EXPECT_EQ(b.id, "box");
  EXPECT_TRUE(city_test::closed(b.solid));
  EXPECT_NEAR(mesh_volume(b.solid) / (200.0 * 12.5), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(b.ground, 1.5);
  EXPECT_DOUBLE_EQ(b.roof, 14.0);
  ASSERT_EQ(b.footprint.size(), 1u);
  EXPECT_NEAR(b.footprint[0][0][0], 10.0, 1e-6);  // local x = easting − origin
  EXPECT_EQ(r.repaired, 0);

  // The same footprint outside the area: an error naming both extents; a storeys rule multiplies.
  try {
    read_buildings(attribute_node(), f, utm(), Rect{100, 100, 200, 200}, flat_ground(0), {});
    FAIL() << "a layer entirely outside the area was accepted";
  } catch (const CityDataError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("no footprint lies in the area read, local [100, 100] – [200, 200]"), std::string::npos) << w;
    EXPECT_NE(w.find("span local [10, 20] – [30, 30]"), std::string::npos) << w;
  }
  // One footprint inside is enough: the others are filtered.
  const auto two = city_test::write(
      dir / "two.geojson", geojson({{R"({"name":"in","height":3})", ring},
                                    {R"({"name":"out","height":3})",
                                     "[[[501000,2000000],[501010,2000000],[501010,2000010],[501000,2000000]]]"}}));
  const auto out = read_buildings(attribute_node(), two, utm(), Rect{0, 0, 100, 100}, flat_ground(0), {});
  EXPECT_EQ(out.buildings.size(), 1u);
  EXPECT_EQ(out.filtered, 1);
  auto storeys = attribute_node();
  storeys.height_rule = scenarios::HeightRule::Storeys;
  storeys.storey_height = 3.0;
  const auto s = read_buildings(storeys, f, utm(), kEverywhere, flat_ground(0), {});
  ASSERT_EQ(s.buildings.size(), 1u);
  EXPECT_NEAR(mesh_volume(s.buildings[0].solid), 200.0 * 12.5 * 3.0, 1e-6);
}

TEST(ReadBuildings, FootprintWithAHoleKeepsTheHole) {
  const auto dir = city_test::scratch("bldg_hole");
  const auto f = city_test::write(
      dir / "court.geojson",
      geojson({{R"({"name":"court","height":4})",
                "[[[500000,2000000],[500030,2000000],[500030,2000030],[500000,2000030],[500000,2000000]],"
                "[[500010,2000010],[500010,2000020],[500020,2000020],[500020,2000010],[500010,2000010]]]"}}));
  const auto r = read_buildings(attribute_node(), f, utm(), kEverywhere, flat_ground(0), [](const std::string&) {});
  ASSERT_EQ(r.buildings.size(), 1u);
  EXPECT_TRUE(city_test::closed(r.buildings[0].solid));
  EXPECT_NEAR(mesh_volume(r.buildings[0].solid), (900.0 - 100.0) * 4.0, 1e-6);
  EXPECT_EQ(r.buildings[0].footprint.size(), 2u);
}

TEST(ReadBuildings, BowtieIsRepairedAndCounted) {
  const auto dir = city_test::scratch("bldg_bowtie");
  const auto f = city_test::write(
      dir / "bowtie.geojson",
      geojson({{R"({"name":"bowtie","height":3})",
                "[[[500000,2000000],[500010,2000010],[500010,2000000],[500000,2000010],[500000,2000000]]]"}}));
  std::vector<std::string> notes;
  const auto r = read_buildings(attribute_node(), f, utm(), kEverywhere, flat_ground(0),
                                [&](const std::string& s) { notes.push_back(s); });
  EXPECT_EQ(r.repaired, 1);
  ASSERT_EQ(r.buildings.size(), 1u);
  const auto& b = r.buildings[0];
  EXPECT_TRUE(city_test::closed(b.solid));
  EXPECT_NEAR(mesh_volume(b.solid), 2 * 25.0 * 3.0, 1e-6);  // two triangles of 25 m²
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("bowtie"), std::string::npos) << notes[0];
}

TEST(ReadBuildings, MissingHeightAttributeListsTheAttributes) {
  const auto dir = city_test::scratch("bldg_attr");
  const auto f = city_test::write(
      dir / "b.geojson",
      geojson({{R"({"name":"a","height":3})",
                "[[[500000,2000000],[500010,2000000],[500010,2000010],[500000,2000000]]]"}}));
  auto node = attribute_node();
  node.height_attribute = "hgt";
  try {
    read_buildings(node, f, utm(), kEverywhere, flat_ground(0), {});
    FAIL();
  } catch (const CityDataError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("'hgt' does not exist"), std::string::npos) << w;
    EXPECT_NE(w.find("attributes: name, height"), std::string::npos) << w;
    EXPECT_NE(w.find("b.geojson"), std::string::npos) << w;
  }
  node.layer = "nope";
  try {
    read_buildings(node, f, utm(), kEverywhere, flat_ground(0), {});
    FAIL();
  } catch (const CityDataError& e) {
    EXPECT_NE(std::string(e.what()).find("layers: b"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_buildings(attribute_node(), (dir / "none.geojson").string(), utm(), kEverywhere,
                              flat_ground(0), {}),
               CityDataError);
}

TEST(ReadBuildings, NegativeHeightIsSkippedOrAnError) {
  const auto dir = city_test::scratch("bldg_neg");
  const std::string tri = "[[[500000,2000000],[500010,2000000],[500010,2000010],[500000,2000000]]]";
  const auto f = city_test::write(dir / "neg.geojson", geojson({{R"({"name":"ok","height":3})", tri},
                                                                 {R"({"name":"sunk","height":-2})", tri},
                                                                 {R"({"name":"word","height":"tall"})", tri}}));
  std::vector<std::string> notes;
  const auto r = read_buildings(attribute_node(), f, utm(), kEverywhere, flat_ground(0),
                                [&](const std::string& s) { notes.push_back(s); });
  EXPECT_EQ(r.read, 3);
  EXPECT_EQ(r.skipped, 2);
  ASSERT_EQ(r.buildings.size(), 1u);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_NE(notes[0].find("'sunk'"), std::string::npos) << notes[0];
  EXPECT_NE(notes[1].find("'word'"), std::string::npos) << notes[1];
  auto node = attribute_node();
  node.bad_height = scenarios::BadHeight::Error;
  try {
    read_buildings(node, f, utm(), kEverywhere, flat_ground(0), {});
    FAIL();
  } catch (const CityDataError& e) {
    EXPECT_NE(std::string(e.what()).find("'sunk'"), std::string::npos) << e.what();
  }
}

TEST(ReadBuildings, GroundNotCoveringTheFootprintIsAnError) {
  const auto dir = city_test::scratch("bldg_ground");
  const auto f = city_test::write(
      dir / "g.geojson", geojson({{R"({"name":"edge","height":3})",
                                   "[[[500000,2000000],[500010,2000000],[500010,2000010],[500000,2000000]]]"}}));
  auto ground = [](double x, double) { return x < 5 ? 0.0 : std::nan(""); };
  try {
    read_buildings(attribute_node(), f, utm(), kEverywhere, ground, {});
    FAIL();
  } catch (const CityDataError& e) {
    EXPECT_NE(std::string(e.what()).find("'edge'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("terrain does not cover"), std::string::npos) << e.what();
  }
}
