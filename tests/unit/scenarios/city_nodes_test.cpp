// The city node types (domain, terrain, buildings, mesh, sea, bore, debris, gauge, clip) and the top-level keys of
// city scenarios (crs, origin, section, particle_limit): defaults, round trip, overrides and bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include "scenario_test_support.hpp"

namespace inundate::scenarios {
namespace {

using testing::expect_same_scenario;
using testing::parse_error;

// Every node type with only its required keys: the rest are defaults.
const char* const kCity3d = R"(name: city
dimension: 3
dx: 2
duration: 600
crs: EPSG:6677
outputs:
  gauges:
    - {name: offshore, type: water_level, position: [10, 20, 0]}
scene:
  - {type: domain, name: box, min: [0, 0, -20], max: [1000, 800, 60]}
  - {type: terrain, name: ground, file: dem/tokyo.tif}
  - {type: buildings, name: houses, file: plateau/bldg.gpkg}
  - {type: mesh, name: seawall, file: wall.stl}
  - {type: sea, name: sea, level: 1.5}
  - {type: debris, name: car, min: [0, 0, 0], max: [4, 2, 1.5], mass: 1200}
  - {type: gauge, name: station, kind: pressure, position: [100, 200, 5]}
  - type: clip
    name: district
    region: {min: [0, 0], max: [500, 400]}
    children:
      - {type: buildings, name: inner, file: inner.geojson}
)";

// Every key given, none at its default.
const char* const kCity3dFull = R"(name: city_full
dimension: 3
dx: 1
duration: 60
crs: EPSG:6677
origin: [-5000.5, -36000.25]
particle_limit: 2.5e7
scene:
  - {type: domain, name: box, min: [0, 0, -20], max: [100, 80, 60], walls: [xmin, zmin]}
  - type: terrain
    name: ground
    file: dem.tif
    source_crs: EPSG:6668
    band: 2
    sampling: nearest
    fill_nodata: true
    vertical_offset: -0.5
    elevation: 1
    at: [3, 4]
    bottom: 5
  - type: terrain
    name: ramp
    source: slope
    elevation: -2
    at: [10, 20]
    gradient: [0.01, -0.02]
  - type: buildings
    name: houses
    file: bldg.gpkg
    layer: buildings
    source_crs: EPSG:6668
    height: {rule: storeys, attribute: floors, storey_height: 3.2}
    bad_height: error
    id_attribute: gml_id
    filter: {attribute: usage, values: [house, 412], bbox: [0, 0, 50, 40], min_area: 12}
  - {type: mesh, name: seawall, file: wall.obj, scale: 0.001, repair: false}
  - {type: sea, name: sea, level: 1.5, region: {polygon: [[0, 0], [60, 0], [0, 60]]}, velocity: [1, 0, 0]}
  - type: debris
    name: log
    shape: mesh
    file: log.stl
    density: 600
    velocity: [0.5, 0, 0]
    angular_velocity: [0, 0, 0.25]
    material: wood
  - {type: gauge, name: front, kind: front, position: [0, 0, 0], axis: y, direction: -1}
  - {type: gauge, name: pier, kind: water_level, coordinates: lonlat, position: [139.77, 35.62, 0]}
  - {type: gauge, name: tower, kind: pressure, coordinates: crs, position: [-4990, -35990, 3]}
  - type: clip
    name: district
    region: {min: [0, 0], max: [50, 40]}
    children:
      - {type: mesh, name: kiosk, file: kiosk.ply}
)";

// A 2D vertical section of the same kind of city.
const char* const kSection2d = R"(name: section
dimension: 2
dx: 0.5
duration: 100
crs: EPSG:6677
section: {from: [0, 0], to: [300, 400]}
scene:
  - {type: domain, min: [0, -10], max: [500, 30], walls: []}
  - {type: terrain, name: ground, source: plane, elevation: -5}
  - {type: sea, name: sea, level: 0, region: {min: [0, 0], max: [100, 100]}, velocity: [1, 0]}
  - {type: debris, name: log, shape: mesh, file: log.obj, density: 600, angular_velocity: 0.5}
  - {type: debris, name: box, min: [1, 1], max: [2, 3], density: 500}
  - {type: gauge, name: pier, kind: water_level, coordinates: lonlat, position: [139.7, 35.6, 0]}
  - {type: gauge, name: probe, kind: pressure, position: [10, -1]}
)";

Scenario parse(const std::string& text, const std::vector<std::string>& settings = {}) {
  std::vector<Override> overrides;
  for (const std::string& setting : settings) overrides.push_back(parse_override(setting));
  return parse_scenario(text, "/data/city/city.yaml", overrides);
}

const SceneNode& node(const Scenario& scenario, std::size_t index) { return scenario.scene.at(index); }

TEST(CityNodes, ADefaultCityParsesWithEveryDefault) {
  const Scenario s = parse(kCity3d);
  EXPECT_EQ(s.crs, "EPSG:6677");
  EXPECT_EQ(s.origin, (std::array<double, 2>{0, 0}));
  EXPECT_FALSE(s.section.has_value());
  EXPECT_EQ(s.particle_limit, 5.0e7);
  ASSERT_EQ(s.scene.size(), 8u);

  const DomainNode& domain = node(s, 0).domain;
  EXPECT_EQ(node(s, 0).type, NodeType::Domain);
  EXPECT_EQ(domain.min, (Vec{0, 0, -20}));
  EXPECT_EQ(domain.max, (Vec{1000, 800, 60}));
  EXPECT_EQ(domain.walls, (std::vector<std::string>{"xmin", "xmax", "ymin", "ymax", "zmin"}));

  const TerrainNode& terrain = node(s, 1).terrain;
  EXPECT_EQ(node(s, 1).type, NodeType::Terrain);
  EXPECT_EQ(terrain.source, TerrainSource::Raster);
  EXPECT_EQ(terrain.file, "dem/tokyo.tif");
  EXPECT_EQ(resolve_path(s, terrain.file), "/data/city/dem/tokyo.tif");
  {  // a scenario named without a folder (`inundate run city.yaml` in its own folder): relative to the current one
    Scenario bare = s;
    bare.source_file = "city.yaml";
    EXPECT_EQ(resolve_path(bare, terrain.file), (std::filesystem::current_path() / "dem/tokyo.tif").lexically_normal().string());
  }
  EXPECT_EQ(terrain.source_crs, "");
  EXPECT_EQ(terrain.band, 1);
  EXPECT_EQ(terrain.sampling, Sampling::Bilinear);
  EXPECT_FALSE(terrain.fill_nodata);
  EXPECT_EQ(terrain.vertical_offset, 0.0);
  EXPECT_EQ(terrain.bottom, 0.0);

  const BuildingsNode& buildings = node(s, 2).buildings;
  EXPECT_EQ(node(s, 2).type, NodeType::Buildings);
  EXPECT_EQ(buildings.file, "plateau/bldg.gpkg");
  EXPECT_EQ(buildings.layer, "");
  EXPECT_EQ(buildings.height_rule, HeightRule::Attribute);
  EXPECT_EQ(buildings.height_attribute, "height");
  EXPECT_EQ(buildings.storey_height, 3.0);
  EXPECT_EQ(buildings.bad_height, BadHeight::Skip);
  EXPECT_EQ(buildings.id_attribute, "");
  EXPECT_EQ(buildings.filter.attribute, "");
  EXPECT_TRUE(buildings.filter.values.empty());
  EXPECT_FALSE(buildings.filter.bbox.has_value());
  EXPECT_EQ(buildings.filter.min_area, 0.0);

  const MeshNode& mesh = node(s, 3).mesh;
  EXPECT_EQ(node(s, 3).type, NodeType::Mesh);
  EXPECT_EQ(mesh.file, "wall.stl");
  EXPECT_EQ(mesh.scale, 1.0);
  EXPECT_TRUE(mesh.repair);

  const SeaNode& sea = node(s, 4).sea;
  EXPECT_EQ(node(s, 4).type, NodeType::Sea);
  EXPECT_EQ(sea.level, 1.5);
  EXPECT_TRUE(sea.region.empty());
  EXPECT_EQ(sea.velocity, (Vec{0, 0, 0}));

  const DebrisNode& debris = node(s, 5).debris;
  EXPECT_EQ(node(s, 5).type, NodeType::Debris);
  EXPECT_EQ(debris.shape, DebrisShape::Box);
  EXPECT_EQ(debris.max, (Vec{4, 2, 1.5}));
  EXPECT_EQ(debris.mass, 1200.0);
  EXPECT_EQ(debris.density, 0.0);
  EXPECT_EQ(debris.angular_velocity, (Vec{0, 0, 0}));
  EXPECT_EQ(debris.material, "default");

  const GaugeNode& gauge = node(s, 6).gauge;
  EXPECT_EQ(node(s, 6).type, NodeType::Gauge);
  EXPECT_EQ(gauge.coordinates, GaugeCoordinates::Local);
  EXPECT_EQ(gauge.gauge.name, "station");
  EXPECT_EQ(gauge.gauge.type, GaugeType::Pressure);
  EXPECT_EQ(gauge.gauge.position, (Vec{100, 200, 5}));
  EXPECT_EQ(gauge.gauge.axis, 0);
  EXPECT_EQ(gauge.gauge.direction, 1.0);
  EXPECT_EQ(gauge.gauge.source_line, 16);

  const SceneNode& clip = node(s, 7);
  EXPECT_EQ(clip.type, NodeType::Clip);
  EXPECT_EQ(clip.clip.region.min, (std::array<double, 2>{0, 0}));
  EXPECT_EQ(clip.clip.region.max, (std::array<double, 2>{500, 400}));
  EXPECT_TRUE(clip.clip.region.polygon.empty());
  ASSERT_EQ(clip.children.size(), 1u);
  EXPECT_EQ(clip.children[0].buildings.file, "inner.geojson");
}

TEST(CityNodes, EveryKeyIsRead) {
  const Scenario s = parse(kCity3dFull);
  EXPECT_EQ(s.origin, (std::array<double, 2>{-5000.5, -36000.25}));
  EXPECT_EQ(s.particle_limit, 2.5e7);
  EXPECT_EQ(node(s, 0).domain.walls, (std::vector<std::string>{"xmin", "zmin"}));
  const TerrainNode& raster = node(s, 1).terrain;
  EXPECT_EQ(raster.band, 2);
  EXPECT_EQ(raster.sampling, Sampling::Nearest);
  EXPECT_TRUE(raster.fill_nodata);
  EXPECT_EQ(raster.vertical_offset, -0.5);
  EXPECT_EQ(raster.bottom, 5.0);
  const TerrainNode& slope = node(s, 2).terrain;
  EXPECT_EQ(slope.source, TerrainSource::Slope);
  EXPECT_EQ(slope.at, (std::array<double, 2>{10, 20}));
  EXPECT_EQ(slope.gradient, (std::array<double, 2>{0.01, -0.02}));
  const BuildingsNode& buildings = node(s, 3).buildings;
  EXPECT_EQ(buildings.height_rule, HeightRule::Storeys);
  EXPECT_EQ(buildings.height_attribute, "floors");
  EXPECT_EQ(buildings.storey_height, 3.2);
  EXPECT_EQ(buildings.bad_height, BadHeight::Error);
  EXPECT_EQ(buildings.filter.values, (std::vector<std::string>{"house", "412"}));
  EXPECT_EQ(buildings.filter.bbox, (std::array<double, 4>{0, 0, 50, 40}));
  EXPECT_EQ(buildings.filter.min_area, 12.0);
  EXPECT_EQ(node(s, 5).sea.region.polygon.size(), 3u);
  const DebrisNode& log = node(s, 6).debris;
  EXPECT_EQ(log.shape, DebrisShape::Mesh);
  EXPECT_EQ(log.density, 600.0);
  EXPECT_EQ(log.angular_velocity, (Vec{0, 0, 0.25}));
  EXPECT_EQ(node(s, 7).gauge.gauge.axis, 1);
  EXPECT_EQ(node(s, 7).gauge.gauge.direction, -1.0);
  EXPECT_EQ(node(s, 8).gauge.coordinates, GaugeCoordinates::LonLat);
  EXPECT_EQ(node(s, 9).gauge.coordinates, GaugeCoordinates::Crs);
  EXPECT_EQ(node(s, 9).gauge.gauge.position, (Vec{-4990, -35990, 3}));
}

TEST(CityNodes, A2dSection) {
  const Scenario s = parse(kSection2d);
  ASSERT_TRUE(s.section.has_value());
  EXPECT_EQ(s.section->from, (std::array<double, 2>{0, 0}));
  EXPECT_EQ(s.section->to, (std::array<double, 2>{300, 400}));
  EXPECT_TRUE(node(s, 0).domain.walls.empty());
  EXPECT_EQ(node(s, 1).terrain.source, TerrainSource::Plane);
  EXPECT_EQ(node(s, 1).terrain.elevation, -5.0);
  EXPECT_EQ(node(s, 2).sea.region.max, (std::array<double, 2>{100, 100}));
  EXPECT_EQ(node(s, 2).sea.velocity, (Vec{1, 0, 0}));
  EXPECT_EQ(node(s, 3).debris.angular_velocity, (Vec{0, 0, 0.5}));
  EXPECT_EQ(node(s, 5).gauge.gauge.position, (Vec{139.7, 35.6, 0}));
  EXPECT_EQ(node(s, 6).gauge.gauge.position, (Vec{10, -1, 0}));
  // The default walls of a 2D domain: all but the top.
  const std::string without_walls = [] {
    std::string text = kSection2d;
    return text.replace(text.find(", walls: []"), 11, "");
  }();
  EXPECT_EQ(parse(without_walls).scene[0].domain.walls, (std::vector<std::string>{"xmin", "xmax", "ymin"}));
}

void expect_round_trip(const Scenario& scenario) {
  const std::string text = to_yaml(scenario);
  SCOPED_TRACE(text);
  const Scenario again = parse_scenario(text, scenario.source_file);
  expect_same_scenario(scenario, again);
  EXPECT_EQ(to_yaml(again), text);
}

TEST(CityNodes, RoundTrip) {
  for (const char* text : {kCity3d, kCity3dFull, kSection2d}) expect_round_trip(parse(text));
}

TEST(CityNodes, RoundTripWritesTheDefaults) {
  const std::string text = to_yaml(parse(kCity3d));
  for (const char* key : {"walls: [xmin, xmax, ymin, ymax, zmin]", "source: raster", "band: 1", "sampling: bilinear",
                          "rule: attribute", "storey_height: 3", "bad_height: skip", "scale: 1", "repair: true",
                          "shape: box", "material: default", "coordinates: local", "origin: [0, 0]",
                          "particle_limit: 5e+07"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key << " not in\n" << text;
  }
}

TEST(CityNodes, Overrides) {
  const Scenario s = parse(kCity3d, {"scene.sea.level=2.5", "particle_limit=1e6", "origin.1=-36000",
                                     "scene.houses.height.rule=storeys", "scene.houses.filter.min_area=10",
                                     "scene.district.region.max.0=600", "scene.district.inner.layer=roofs",
                                     "scene.car.angular_velocity.2=1", "scene.station.position.2=7",
                                     "scene.station.gauge.kind=water_level", "scene.ground.terrain.band=3"});
  EXPECT_EQ(node(s, 4).sea.level, 2.5);
  EXPECT_EQ(s.particle_limit, 1e6);
  EXPECT_EQ(s.origin, (std::array<double, 2>{0, -36000}));
  EXPECT_EQ(node(s, 2).buildings.height_rule, HeightRule::Storeys);
  EXPECT_EQ(node(s, 2).buildings.filter.min_area, 10.0);
  EXPECT_EQ(node(s, 7).clip.region.max, (std::array<double, 2>{600, 400}));
  EXPECT_EQ(node(s, 7).children[0].buildings.layer, "roofs");
  EXPECT_EQ(node(s, 5).debris.angular_velocity, (Vec{0, 0, 1}));
  EXPECT_EQ(node(s, 6).gauge.gauge.position, (Vec{100, 200, 7}));
  EXPECT_EQ(node(s, 6).gauge.gauge.type, GaugeType::WaterLevel);
  EXPECT_EQ(node(s, 1).terrain.band, 3);
  expect_round_trip(s);
}

TEST(CityNodes, OverridesAreCheckedLikeTheFile) {
  const auto error = testing::error_from([] { parse(kCity3d, {"scene.houses.height.rul=storeys"}); });
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(std::string(error->what()), "--set scene.houses.height.rul: unknown key 'rul' in scene.houses.height; "
                                        "did you mean 'rule'?");
  const auto range = testing::error_from([] { parse(kCity3d, {"particle_limit=0"}); });
  ASSERT_TRUE(range.has_value());
  EXPECT_EQ(std::string(range->what()),
            "--set particle_limit: 0 is out of range; allowed: particle_limit > 0");
}

// ---- Bad input: the whole message, and its line.

struct BadCity {
  std::string text;
  int line;
  std::string message;
};

void PrintTo(const BadCity& bad, std::ostream* out) { *out << bad.text; }

// A 3D city (crs on line 5 unless `top` says otherwise): scene on line 5 + lines of `top`, a domain and a sea
// node on the next two lines, then `nodes`.
std::string city(const std::string& nodes, const std::string& top = "crs: EPSG:6677\n",
                 const std::string& domain = "  - {type: domain, name: box, min: [0, 0, -10], max: [100, 100, 20]}\n") {
  return "name: city\ndimension: 3\ndx: 1\nduration: 10\n" + top + "scene:\n" + domain +
         "  - {type: sea, name: sea, level: 0}\n" + nodes;
}

// A 2D section (crs and section on lines 5 and 6): scene on line 7, domain and sea on 8 and 9, `nodes` from 10.
std::string section_2d(const std::string& nodes,
                       const std::string& top = "crs: EPSG:6677\nsection: {from: [0, 0], to: [10, 0]}\n") {
  return "name: cut\ndimension: 2\ndx: 0.1\nduration: 10\n" + top +
         "scene:\n  - {type: domain, min: [0, -5], max: [10, 5]}\n  - {type: sea, name: sea, level: 0}\n" + nodes;
}

class BadCityInput : public ::testing::TestWithParam<BadCity> {};

TEST_P(BadCityInput, IsRejectedWithTheReasonAndLine) {
  const auto error = parse_error(GetParam().text);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(std::string(error->what()), GetParam().message);
  EXPECT_EQ(error->line(), GetParam().line);
}

INSTANTIATE_TEST_SUITE_P(
    Cities, BadCityInput,
    ::testing::Values(
        BadCity{city("  - type: buildings\n    file: b.gpkg\n    filter: {atribute: usage, values: [house]}\n"), 11,
                "test.yaml:11:14: scene.2.filter.atribute: unknown key 'atribute' in filter; did you mean "
                "'attribute'?"},
        BadCity{city("  - {type: buildings, file: b.gpkg, height: {rule: storey}}\n"), 9,
                "test.yaml:9:52: scene.2.height.rule: unknown rule 'storey'; did you mean 'storeys'?"},
        BadCity{city("  - {type: debris, min: [0, 0, 0], max: [1, 1, 1], density: 500, mass: 20}\n"), 9,
                "test.yaml:9:72: scene.2.mass: both density and mass are given; expected one of them (the other "
                "follows from the body's volume)"},
        BadCity{city("  - {type: debris, min: [0, 0, 0], max: [1, 1, 1]}\n"), 9,
                "test.yaml:9:5: scene.2.density: missing density or mass in debris node scene.2; expected density: a "
                "number > 0 (kg/m³), or mass: a number > 0 (kg)"},
        BadCity{city("  - {type: terrain, file: dem.tif, transform: {rotation: [0, 0, 10]}}\n"), 9,
                "test.yaml:9:58: scene.2.transform.rotation: terrain nodes take no rotation (the ground is placed by "
                "its coordinates); expected rotation 0, or no rotation key"},
        BadCity{city("  - type: group\n    children:\n      - {type: buildings, name: houses, file: b.gpkg}\n", ""),
                10,
                "test.yaml:10:9: scene.2.houses: a buildings node needs the scenario's CRS, and there is none; set "
                "crs: (an EPSG code or WKT) at the top level"},
        BadCity{city("  - {type: gauge, name: pier, kind: water_level, coordinates: lonlat, position: [139, 35, 0]}\n",
                     ""),
                8,
                "test.yaml:8:5: scene.pier: a gauge node with coordinates: lonlat needs the scenario's CRS, and there "
                "is none; set crs: (an EPSG code or WKT) at the top level"},
        BadCity{city("", "crs: EPSG:6677\nsection: {from: [0, 0], to: [1, 1]}\n"), 6,
                "test.yaml:6:10: section: a section applies only to 2D scenarios (it is the vertical cut of the 3D "
                "city that a 2D scenario simulates); expected no section with dimension: 3"},
        BadCity{section_2d("  - {type: terrain, name: ground, source: plane}\n", "crs: EPSG:6677\n"), 8,
                "test.yaml:8:5: scene.sea: a sea node in a 2D scenario needs the vertical section of the city it is "
                "cut along; set section: {from: [x, y], to: [x, y]} at the top level"},
        BadCity{section_2d("", "section: {from: [1, 2], to: [1, 2]}\n"), 5,
                "test.yaml:5:29: section.to: to is the same point as from; expected two different points [x, y] (the "
                "section is the vertical plane through them)"},
        BadCity{city("  - {type: sea, level: 1, region: {min: [0, 0], max: [5, 5], polygon: [[0, 0], [1, 0], [0, "
                     "1]]}}\n"),
                9,
                "test.yaml:9:71: scene.2.region.polygon: a region is either a box (min, max) or a polygon, not both; "
                "expected min and max, or polygon"},
        BadCity{city("  - {type: clip, region: {min: [0, 0]}}\n"), 9,
                "test.yaml:9:26: scene.2.region.max: missing required key 'max' in region; expected max: a list of 2 "
                "numbers [x, y] (with min)"},
        BadCity{city("  - {type: clip, region: {polygon: [[0, 0], [1, 1], [2, 2]]}}\n"), 9,
                "test.yaml:9:36: scene.2.region.polygon: the polygon has no area (its vertices are repeated or on one "
                "line); expected at least 3 vertices enclosing an area"},
        BadCity{city("", "crs: EPSG:6677\n", ""), 7,
                "test.yaml:7:5: scene.sea: a sea node needs a domain node to bound the simulation; expected a node "
                "of type domain in the scene"},
        BadCity{city("  - type: group\n    children:\n      - {type: domain, min: [0, 0, 0], max: [1, 1, 1]}\n"), 11,
                "test.yaml:11:9: scene.2.0: a second domain node (the first is on line 7); expected at most one "
                "domain node in the scene"},
        BadCity{city("  - {type: gauge, name: a, kind: pressure, position: [1, 1, 1]}\n"
                     "  - {type: group, children: [{type: gauge, name: a, kind: front, position: [0, 0, 0]}]}\n"),
                10,
                "test.yaml:10:50: scene.3.a.name: duplicate gauge name 'a' (also on line 9); expected unique gauge "
                "names across outputs.gauges and gauge nodes"},
        BadCity{city("  - {type: gauge, name: toe, kind: pressure, position: [1, 1, 1]}\n",
                     "crs: EPSG:6677\noutputs:\n  gauges:\n    - {name: toe, type: front, position: [0, 0, 0]}\n"),
                12,
                "test.yaml:12:25: scene.toe.name: duplicate gauge name 'toe' (also on line 8); expected unique gauge "
                "names across outputs.gauges and gauge nodes"},
        BadCity{city("  - {type: gauge, kind: pressure, position: [1, 1, 1]}\n"), 9,
                "test.yaml:9:5: scene.2.name: missing required key 'name' in gauge node scene.2; expected name: a "
                "name without '.' that is not a number (the gauge's name, unique among gauges)"},
        BadCity{city("  - {type: gauge, name: g, kind: pressure, coordinates: lonlat, position: [139, 95, 0]}\n"), 9,
                "test.yaml:9:81: scene.g.position.1: latitude 95 is out of range; allowed: -90 <= latitude <= 90 "
                "(degrees)"},
        BadCity{city("  - {type: gauge, name: g, kind: pressure, coordinates: crs, position: [1, 2]}\n"), 9,
                "test.yaml:9:72: scene.g.position: expected a list of 3 numbers (easting, northing, z for "
                "coordinates: crs), got a list of 2"},
        BadCity{city("  - {type: terrain, source: plane, file: dem.tif}\n"), 9,
                "test.yaml:9:42: scene.2.file: file applies only to source: raster; expected no file with source: "
                "plane"},
        BadCity{city("  - {type: terrain, gradient: [0, 1], file: d.tif}\n"), 9,
                "test.yaml:9:31: scene.2.gradient: gradient applies only to source: slope; expected no gradient with "
                "source: raster"},
        BadCity{city("  - {type: terrain, source: slope, band: 0}\n"), 9,
                "test.yaml:9:42: scene.2.band: 0 is out of range; allowed: band >= 1"},
        BadCity{city("  - {type: terrain}\n"), 9,
                "test.yaml:9:5: scene.2.file: missing required key 'file' in terrain node scene.2; expected file: a "
                "file path (any GDAL raster), required with source: raster"},
        BadCity{city("  - {type: buildings, file: b.gpkg, filter: {bbox: [0, 0, -1, 5]}}\n"), 9,
                "test.yaml:9:59: scene.2.filter.bbox.2: bbox xmax (-1) is not above xmin (0); expected [xmin, ymin, "
                "xmax, ymax] with xmin < xmax and ymin < ymax"},
        BadCity{city("  - {type: buildings, file: b.gpkg, filter: {values: [house]}}\n"), 9,
                "test.yaml:9:54: scene.2.filter.values: values need the attribute they are compared with; expected "
                "attribute: <name> next to values"},
        BadCity{city("  - {type: mesh, file: m.stl, scale: 0}\n"), 9,
                "test.yaml:9:38: scene.2.scale: 0 is out of range; allowed: scale > 0"},
        BadCity{city("  - {type: debris, shape: mesh, file: a.obj, min: [0, 0, 0], mass: 1}\n"), 9,
                "test.yaml:9:51: scene.2.min: min applies only to shape: box; expected no min with shape: mesh (the "
                "mesh gives the body)"},
        BadCity{city("  - {type: domain, min: [0, 0, 0], max: [1, 1, 1], walls: [top]}\n", "crs: EPSG:6677\n", ""), 8,
                "test.yaml:8:60: scene.1.walls.0: unknown face 'top'; expected one of: xmin, xmax, ymin, ymax, zmin, "
                "zmax"},
        BadCity{section_2d("  - {type: debris, min: [0, 0], max: [1, 1], mass: 1, angular_velocity: [1, 0, 0]}\n"), 10,
                "test.yaml:10:74: scene.2.angular_velocity.0: a 2D scenario can only spin about z; expected 0 here "
                "(or a single number, the rate about z)"},
        BadCity{"name: dry\ndimension: 3\ndx: 1\nduration: 1\nscene:\n  - {type: domain, min: [0, 0, 0], max: [1, 1, "
                "1]}\n",
                6, "test.yaml:6:3: scene: the scene has no water node; expected at least one node of type water or sea"},
        BadCity{city("", "crs: \"\"\n"), 5,
                "test.yaml:5:6: crs: the crs is empty; expected an EPSG code (EPSG:6677) or WKT, or no crs key"},
        BadCity{city("", "crs: EPSG:6677\nparticle_limit: -1\n"), 6,
                "test.yaml:6:17: particle_limit: -1 is out of range; allowed: particle_limit > 0"}));

TEST(CityNodes, A2dScenarioWithCityDataNeedsASection) {
  for (const char* type : {"terrain", "buildings", "mesh", "clip"}) {
    SCOPED_TRACE(type);
    const std::string keys = std::string(type) == "clip"    ? "region: {min: [0, 0], max: [1, 1]}"
                             : std::string(type) == "terrain" ? "source: plane"
                                                              : "file: a.b";
    const auto error = parse_error(section_2d("  - {type: " + std::string(type) + ", name: x, " + keys + "}\n",
                                              "crs: EPSG:6677\n"));
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->line(), 8) << error->what();  // the sea node comes first
  }
  const auto terrain = parse_error(
      "name: cut\ndimension: 2\ndx: 0.1\nduration: 10\nscene:\n  - {type: domain, min: [0, -5], max: [10, 5]}\n"
      "  - {type: water, min: [0, 0], max: [1, 1]}\n  - {type: terrain, name: ground, source: plane}\n");
  ASSERT_TRUE(terrain.has_value());
  EXPECT_EQ(std::string(terrain->what()),
            "test.yaml:8:5: scene.ground: a terrain node in a 2D scenario needs the vertical section of the city it "
            "is cut along; set section: {from: [x, y], to: [x, y]} at the top level");
}

// The domain's corners bound the scene (a sea has no extent of its own).
TEST(CityNodes, DxIsCheckedAgainstTheDomain) {
  std::string text = city("");
  text.replace(text.find("dx: 1"), 5, "dx: 40");
  const auto too_large = parse_error(text);
  ASSERT_TRUE(too_large.has_value());
  EXPECT_EQ(std::string(too_large->what()),
            "test.yaml:3:5: dx: 40 is larger than the domain: the bounding box of the scene is 30 m along z; expected "
            "dx <= 30");
}

}  // namespace
}  // namespace inundate::scenarios

namespace inundate::scenarios {
namespace {

// Debris cylinders, and the body keys through --set.
TEST(DebrisNodes, CylinderKeysAndOverridesOfVelocitySpinAndMaterial) {
  const std::string text = city("  - {type: debris, name: log, shape: cylinder, centre: [5, 5, 1], radius: 0.3, height: 2, "
                                "density: 600, velocity: [1, 0, 0], angular_velocity: [0, 0, 0.5], material: wood}\n");
  const Scenario s = parse(text, {"scene.log.velocity.1=2", "scene.log.angular_velocity.2=1.5", "scene.log.radius=0.4",
                                  "scene.log.material=steel"});
  const DebrisNode& log = s.scene.at(2).debris;
  EXPECT_EQ(log.shape, DebrisShape::Cylinder);
  EXPECT_EQ(log.centre, (Vec{5, 5, 1}));
  EXPECT_EQ(log.radius, 0.4);
  EXPECT_EQ(log.height, 2.0);
  EXPECT_EQ(log.velocity, (Vec{1, 2, 0}));
  EXPECT_EQ(log.angular_velocity, (Vec{0, 0, 1.5}));
  EXPECT_EQ(log.material, "steel");
  // Round trip through the resolved YAML.
  const Scenario again = parse_scenario(to_yaml(s), s.source_file);
  EXPECT_EQ(again.scene.at(2).debris.radius, 0.4);
  EXPECT_EQ(again.scene.at(2).debris.centre, (Vec{5, 5, 1}));
  EXPECT_EQ(again.scene.at(2).debris.height, 2.0);
}

TEST(DebrisNodes, CylinderKeysAreCheckedWithTheirLine) {
  auto message = [](const std::string& text) {
    const auto e = parse_error(text);
    return e ? std::string(e->what()) : std::string("no error");
  };
  EXPECT_EQ(message(city("  - {type: debris, shape: cylinder, centre: [1, 1, 1], height: 1, mass: 5}\n")),
            "test.yaml:9:5: scene.2.radius: missing required key 'radius' in debris node scene.2; expected radius: a number > 0 "
            "(m), required with shape: cylinder");
  EXPECT_EQ(message(section_2d("  - {type: debris, shape: cylinder, centre: [1, 1], radius: 0.2, height: 1, mass: 5}\n")),
            "test.yaml:10:74: scene.2.height: height applies only in 3D; expected no height with shape: cylinder in 2D "
            "(a disc of the radius)");
  EXPECT_EQ(message(city("  - {type: debris, shape: cylinder, centre: [1, 1, 1], radius: 0.2, height: 1, min: [0, 0, 0], "
                         "mass: 5}\n")),
            "test.yaml:9:85: scene.2.min: min applies only to shape: box; expected no min with shape: cylinder");
}

// Contact materials: a default and named pairs of the debris materials and `walls`; errors with their line.
TEST(DebrisNodes, ContactMaterialsPerPair) {
  const std::string cars = "  - {type: debris, name: car, min: [0, 0, 0], max: [4, 2, 1.5], mass: 1200, material: steel}\n"
                           "  - {type: debris, name: log, min: [5, 0, 0], max: [9, 1, 1], density: 600, material: wood}\n";
  const std::string contacts = "contacts:\n  restitution: 0.3\n  pairs:\n"
                               "    - {name: car_ground, materials: [steel, walls], restitution: 0.1, static_friction: 0.7, kinetic_friction: 0.6}\n"
                               "    - {name: logs, materials: [wood, wood], restitution: 0.6}\n";
  const Scenario s = parse(city(cars) + contacts, {"contacts.pairs.logs.static_friction=0.9", "contacts.kinetic_friction=0.2"});
  EXPECT_EQ(s.contacts.fallback.restitution, 0.3);
  EXPECT_EQ(s.contacts.fallback.static_friction, 0.5);
  EXPECT_EQ(s.contacts.fallback.kinetic_friction, 0.2);
  ASSERT_EQ(s.contacts.pairs.size(), 2u);
  EXPECT_EQ(s.contacts.pairs[0].materials, (std::vector<std::string>{"steel", "walls"}));
  EXPECT_EQ(s.contacts.pairs[0].material.restitution, 0.1);
  EXPECT_EQ(s.contacts.pairs[0].material.kinetic_friction, 0.6);
  EXPECT_EQ(s.contacts.pairs[1].material.static_friction, 0.9);
  EXPECT_EQ(s.contacts.pairs[1].material.kinetic_friction, 0.4);
  const Scenario again = parse_scenario(to_yaml(s), s.source_file);
  ASSERT_EQ(again.contacts.pairs.size(), 2u);
  EXPECT_EQ(again.contacts.pairs[1].material.static_friction, 0.9);
  EXPECT_EQ(again.contacts.fallback.restitution, 0.3);
  EXPECT_EQ(parse(city(cars)).contacts.fallback.restitution, 0.5);

  auto message = [&](const std::string& text) {
    const auto e = parse_error(city(cars) + text);
    return e ? std::string(e->what()) : std::string("no error");
  };
  EXPECT_EQ(message("contacts:\n  pairs:\n    - {name: p, materials: [steal, walls]}\n"),
            "test.yaml:13:29: contacts.pairs.p.materials.0: unknown material 'steal' (no debris node has it); did you mean "
            "'steel'?");
  EXPECT_EQ(message("contacts:\n  pairs:\n    - {name: p, materials: [steel]}\n"),
            "test.yaml:13:28: contacts.pairs.p.materials: expected a list of two material names (the same name twice for a "
            "material against itself), got a list of 1");
  EXPECT_EQ(message("contacts:\n  restitution: 1.5\n"),
            "test.yaml:12:16: contacts.restitution: 1.5 is out of range; allowed: 0 <= restitution <= 1");
  EXPECT_EQ(message("contacts:\n  static_friction: 0.3\n  kinetic_friction: 0.5\n"),
            "test.yaml:13:21: contacts.kinetic_friction: kinetic_friction 0.5 exceeds static_friction 0.3; "
            "expected 0 <= kinetic_friction <= static_friction");
  EXPECT_EQ(message("contacts:\n  pairs:\n    - {name: a, materials: [steel, wood]}\n    - {name: b, materials: [wood, steel]}\n"),
            "test.yaml:14:7: contacts.pairs.b: the materials wood and steel are already paired on line 13; expected each pair "
            "once");
}

}  // namespace
}  // namespace inundate::scenarios
