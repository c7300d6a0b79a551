// Bad city input end to end, at the level of `inundate build` (tools::prepare_case): every case writes a small
// scenario and its input files into a scratch folder and checks that the error or warning names the file, the
// layer/feature where there is one, and what was expected; none may crash or hang. Each case prints the message
// it got ("message: ..." / "warning: ...") so that the wording can be reviewed in the test log.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/tools/build_case.hpp"

using namespace inundate;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  auto d = fs::temp_directory_path() / ("inundate_bad_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// A 3D scenario in UTM 5N, local origin at (500000, 2000000): a side × side × 12 m domain at dx = 2, the sea at
// z = 3; `nodes` are YAML list items (each starting with "  - ") put between the domain and the sea.
std::string scenario(const std::string& nodes, const std::string& top = "", const std::string& crs = "EPSG:32605",
                     int side = 20) {
  return "name: bad_input\ndimension: 3\ndx: 2\nduration: 1\ncrs: " + crs +
         "\norigin: [500000, 2000000]\n" + top +
         "scene:\n"
         "  - {type: domain, name: site, min: [0, 0, -4], max: [" + std::to_string(side) + ", " +
         std::to_string(side) + ", 8]}\n" +
         nodes + "  - {type: sea, name: bay, level: 3}\n";
}
const std::string kFlatGround = "  - {type: terrain, name: ground, source: plane, elevation: 0}\n";

std::string buildings_node(const std::string& file, const std::string& extra = "") {
  return "  - {type: buildings, name: houses, file: " + file + (extra.empty() ? "" : ", " + extra) + "}\n";
}

// A square footprint of side `side` m with its lower-left corner at local (x, y), as GeoJSON coordinates (UTM 5N).
std::string square(double x, double y, double side = 6) {
  char s[256];
  const double e = 500000 + x, n = 2000000 + y;
  std::snprintf(s, sizeof s, "[[[%.1f,%.1f],[%.1f,%.1f],[%.1f,%.1f],[%.1f,%.1f],[%.1f,%.1f]]]", e, n, e + side, n,
                e + side, n + side, e, n + side, e, n);
  return s;
}

struct Feature {
  int id;
  std::string properties;  // a JSON object
  std::string geometry;    // a JSON geometry object, or "null"
};
std::string polygon(const std::string& coordinates) { return R"({"type":"Polygon","coordinates":)" + coordinates + "}"; }

// A GeoJSON FeatureCollection in EPSG:32605; integer feature ids become OGR's FIDs (named in messages).
std::string geojson(const std::vector<Feature>& features) {
  std::string s =
      R"({"type":"FeatureCollection","crs":{"type":"name","properties":{"name":"urn:ogc:def:crs:EPSG::32605"}},"features":[)";
  for (std::size_t k = 0; k < features.size(); ++k)
    s += std::string(k ? "," : "") + R"({"type":"Feature","id":)" + std::to_string(features[k].id) +
         R"(,"properties":)" + features[k].properties + R"(,"geometry":)" + features[k].geometry + "}";
  return s + "]}";
}

// An ESRI ASCII grid (no .prj, so the node gives source_crs): 60 × 60 cells of 1 m, lower-left corner at local
// (x0, y0), z = −2 + 0.05·column; cells in [hx0, hx1) × [hy0, hy1) (local) are NoData.
std::string ascii_grid(const fs::path& p, double x0, double y0, double hx0 = 0, double hx1 = 0, double hy0 = 0,
                       double hy1 = 0) {
  constexpr int n = 60;
  std::string s = "ncols 60\nnrows 60\nxllcorner " + std::to_string(500000 + x0) + "\nyllcorner " +
                  std::to_string(2000000 + y0) + "\ncellsize 1\nNODATA_value -9999\n";
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double x = x0 + c + 0.5, y = y0 + n - r - 0.5;
      const bool hole = x >= hx0 && x < hx1 && y >= hy0 && y < hy1;
      char v[32];
      std::snprintf(v, sizeof v, "%g ", hole ? -9999.0 : -2 + 0.05 * c);
      s += v;
    }
    s += "\n";
  }
  return write(p, s);
}

// An OFF unit cube with `faces` of its 6 quads.
std::string cube(int faces) {
  const char* quads[] = {"4 0 3 2 1\n", "4 4 5 6 7\n", "4 0 1 5 4\n", "4 2 3 7 6\n", "4 1 2 6 5\n", "4 0 4 7 3\n"};
  std::string s = "OFF\n8 " + std::to_string(faces) + " 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
  for (int k = 0; k < faces; ++k) s += quads[k];
  return s;
}

struct Outcome {
  bool built = false;
  std::string error;               // what() of the std::runtime_error, when not built
  std::vector<std::string> warnings, lines;
  tools::CaseReport report;
  double seconds = 0;
  std::string all_warnings() const {
    std::string s;
    for (const auto& w : warnings) s += w + "\n";
    return s;
  }
};

// load_scenario + prepare_case into dir/out; every log line kept, warnings (and the error) printed.
Outcome build(const fs::path& yaml, bool force = false, const std::vector<scenarios::Override>& overrides = {}) {
  Outcome o;
  const auto s = scenarios::load_scenario(yaml, overrides);  // a scenario error is a broken test, not a case
  tools::CaseBuildOptions options;
  options.force = force;
  options.preview = false;
  options.log = [&o](std::string line) {
    if (line.rfind("warning: ", 0) == 0) {
      std::printf("  %s\n", line.c_str());
      o.warnings.push_back(line);
    }
    o.lines.push_back(std::move(line));
  };
  const auto t0 = std::chrono::steady_clock::now();
  try {
    o.report = tools::prepare_case(s, yaml.parent_path() / "out", options).report;
    o.built = true;
  } catch (const std::runtime_error& e) {
    o.error = e.what();
    std::printf("  message: %s\n", o.error.c_str());
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(o.seconds, 5.0) << "a bad-input case should fail (or build) fast";
  return o;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

#define EXPECT_HAS(text, part) EXPECT_TRUE(has(text, part)) << "expected \"" << (part) << "\" in:\n" << (text)

const std::string kHouse = R"({"height":6})";

}  // namespace

// 1. Missing input files: the message names the path.
TEST(CityBadInput, MissingBuildingsFileNamesThePath) {
  const auto dir = scratch("missing_bldg");
  const auto yaml = write(dir / "s.yaml", scenario(kFlatGround + buildings_node("data/nowhere.geojson")));
  const auto o = build(yaml);
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, (dir / "data/nowhere.geojson").string());
  EXPECT_HAS(o.error, "no such file");
}

TEST(CityBadInput, MissingTerrainRasterNamesThePath) {
  const auto dir = scratch("missing_dem");
  const auto yaml = write(dir / "s.yaml", scenario("  - {type: terrain, name: dem, file: dem/none.tif, "
                                                   "source_crs: EPSG:32605}\n"));
  const auto o = build(yaml);
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, (dir / "dem/none.tif").string());
  EXPECT_HAS(o.error, "no such file");
}

TEST(CityBadInput, MissingMeshFileNamesThePath) {
  const auto dir = scratch("missing_mesh");
  const auto o = build(write(dir / "s.yaml", scenario(kFlatGround + "  - {type: mesh, name: pier, file: pier.obj}\n")));
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, (dir / "pier.obj").string() + ": no such file");
}

// 2. An unreadable file and an empty layer.
TEST(CityBadInput, GarbageGeojsonIsAClearError) {
  const auto dir = scratch("garbage");
  const char garbage[] = "\x89\x01\xff\xfe garbage \x00\x13 not json {{{";
  write(dir / "b.geojson", std::string(garbage, sizeof garbage - 1));
  const auto yaml = write(dir / "s.yaml", scenario(kFlatGround + buildings_node("b.geojson")));
  const auto o = build(yaml);
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, (dir / "b.geojson").string());
  EXPECT_HAS(o.error, "cannot open as an OGR vector source (not a format GDAL reads, or a damaged file");
}

TEST(CityBadInput, EmptyLayerIsAClearError) {
  const auto dir = scratch("empty_layer");
  write(dir / "b.geojson", geojson({}));
  const auto yaml = write(dir / "s.yaml", scenario(kFlatGround + buildings_node("b.geojson")));
  const auto o = build(yaml);
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, "b.geojson: layer 'b'");
  EXPECT_HAS(o.error, "no features");
}

// 3. A height attribute that does not exist lists those that do.
TEST(CityBadInput, UnknownHeightAttributeListsTheAttributes) {
  const auto dir = scratch("attr");
  write(dir / "b.geojson", geojson({{1, R"({"height":6,"usage":"house"})", polygon(square(4, 4))}}));
  const auto yaml =
      write(dir / "s.yaml", scenario(kFlatGround + buildings_node("b.geojson", "height: {attribute: hgt}")));
  const auto o = build(yaml);
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, "b.geojson: layer 'b'");
  EXPECT_HAS(o.error, "'hgt' does not exist");
  EXPECT_HAS(o.error, "attributes: height, usage");
}

// 4. Non-numeric, zero and negative heights: skipped with a warning naming the feature, or an error.
TEST(CityBadInput, BadHeightsAreSkippedWithAWarningOrAnError) {
  const auto dir = scratch("heights");
  write(dir / "b.geojson", geojson({{1, kHouse, polygon(square(2, 2))},
                                    {2, R"({"height":"tall"})", polygon(square(12, 2))},
                                    {3, R"({"height":0})", polygon(square(2, 12))},
                                    {4, R"({"height":-2.5})", polygon(square(12, 12))}}));
  const auto skip = build(write(dir / "s.yaml", scenario(kFlatGround + buildings_node("b.geojson"))));
  ASSERT_TRUE(skip.built) << skip.error;
  const std::string w = skip.all_warnings();
  EXPECT_HAS(w, "warning: " + (dir / "b.geojson").string() + ": layer 'b': feature '2': skipped");
  EXPECT_HAS(w, "'tall'); expected a height (m) > 0");
  EXPECT_HAS(w, "feature '3': skipped");
  EXPECT_HAS(w, "= 0 is not positive");
  EXPECT_HAS(w, "feature '4': skipped");
  EXPECT_HAS(w, "= -2.5 is not positive");
  EXPECT_EQ(skip.warnings.size(), 3u) << w;

  const auto error =
      build(write(dir / "s.yaml", scenario(kFlatGround + buildings_node("b.geojson", "bad_height: error"))));
  ASSERT_FALSE(error.built);
  EXPECT_HAS(error.error, "b.geojson: layer 'b': feature '2'");
  EXPECT_HAS(error.error, "'tall'");
}

// 5. A bowtie is repaired (and the build goes on); a footprint of collinear vertices is named and skipped.
TEST(CityBadInput, BowtieIsRepairedAndACollinearFootprintSkipped) {
  const auto dir = scratch("invalid_polygon");
  write(dir / "b.geojson",
        geojson({{1, kHouse,
                  polygon("[[[500004,2000004],[500012,2000012],[500012,2000004],[500004,2000012],[500004,2000004]]]")},
                 {2, kHouse, polygon("[[[500002,2000016],[500008,2000016],[500014,2000016],[500002,2000016]]]")}}));
  const auto o = build(write(dir / "s.yaml", scenario(kFlatGround + buildings_node("b.geojson"))));
  ASSERT_TRUE(o.built) << o.error;
  const std::string w = o.all_warnings();
  EXPECT_HAS(w, "b.geojson: layer 'b': feature '1': footprint repaired");
  EXPECT_HAS(w, "b.geojson: layer 'b': feature '2': skipped");
  EXPECT_EQ(o.warnings.size(), 2u) << w;
}

// 6. A CRS that cannot be parsed or transformed, and a geographic scenario CRS.
TEST(CityBadInput, UnknownSourceCrsIsNamed) {
  const auto dir = scratch("crs_unknown");
  write(dir / "b.geojson", geojson({{1, kHouse, polygon(square(4, 4))}}));
  const auto o = build(write(dir / "s.yaml", scenario(kFlatGround + buildings_node("b.geojson", "source_crs: EPSG:999999"))));
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, "b.geojson: layer 'b'");
  EXPECT_HAS(o.error, "cannot parse the CRS 'EPSG:999999'");
}

TEST(CityBadInput, SourceCrsOfAnotherBodyCannotBeTransformed) {
  const auto dir = scratch("crs_mars");
  write(dir / "b.geojson", geojson({{1, kHouse, polygon(square(4, 4))}}));
  // Mars (IAU 2015) longitude/latitude: PROJ parses it but has no transformation to an Earth CRS.
  const auto o = build(write(dir / "s.yaml", scenario(kFlatGround + buildings_node("b.geojson", "source_crs: IAU_2015:49900"))));
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, "b.geojson: layer 'b'");
  EXPECT_HAS(o.error, "IAU_2015:49900");
  EXPECT_HAS(o.error, "scenario CRS");
}

TEST(CityBadInput, GeographicScenarioCrsIsRefused) {
  const auto dir = scratch("crs_geographic");
  const auto o = build(write(dir / "s.yaml", scenario(kFlatGround, "", "EPSG:4326")));
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, "'EPSG:4326' is not a projected CRS");
}

TEST(CityBadInput, UnparsableScenarioCrsIsNamed) {
  const auto dir = scratch("crs_scenario");
  const auto o = build(write(dir / "s.yaml", scenario(kFlatGround, "", "EPSG:999999")));
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, "scenario crs: cannot parse the CRS 'EPSG:999999'");
}

// 7. Data that does not overlap the domain: the error gives both extents.
TEST(CityBadInput, BuildingsFarAwayGiveTheExtents) {
  const auto dir = scratch("far_bldg");
  write(dir / "b.geojson", geojson({{1, kHouse, polygon(square(5000, 4))}, {2, kHouse, polygon(square(5010, 4))}}));
  const auto o = build(write(dir / "s.yaml", scenario(kFlatGround + buildings_node("b.geojson"))));
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, (dir / "b.geojson").string());
  EXPECT_HAS(o.error, "b.geojson: layer 'b': no footprint lies in the area read");
  EXPECT_HAS(o.error, "local [-10, -10] – [30, 30]");       // the domain grown by the read margin
  EXPECT_HAS(o.error, "span local [5000, 4] – [5016, 10]");  // the features
  EXPECT_HAS(o.error, "source_crs");
}

TEST(CityBadInput, RasterFarAwayGivesTheExtents) {
  const auto dir = scratch("far_dem");
  ascii_grid(dir / "dem.asc", 10000, 10000);
  const auto o = build(write(dir / "s.yaml", scenario("  - {type: terrain, name: dem, file: dem.asc, "
                                                      "source_crs: EPSG:32605}\n")));
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, (dir / "dem.asc").string());
  EXPECT_HAS(o.error, "does not overlap");
  EXPECT_HAS(o.error, "[10000, 10000] – [10060, 10060]");
  EXPECT_HAS(o.error, "[-10, -10] – [30, 30]");
}

// 8. A mesh that is not closed, without repair.
TEST(CityBadInput, OpenMeshWithoutRepairCountsTheBorderEdges) {
  const auto dir = scratch("open_mesh");
  write(dir / "box.off", cube(5));
  const auto o = build(write(dir / "s.yaml", scenario(kFlatGround + "  - {type: mesh, name: pier, file: box.off, scale: 4, "
                                                                    "repair: false, transform: {translation: [8, 8, 0]}}\n")));
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, (dir / "box.off").string());
  EXPECT_HAS(o.error, "not closed: 4 border edges (repair is off)");
}

// 9. NoData under the domain: an error with the count and a place, or filled with a warning.
TEST(CityBadInput, NoDataUnderTheDomainIsAnErrorOrFilled) {
  const auto dir = scratch("nodata");
  ascii_grid(dir / "dem.asc", -20, -20, 8, 12, 8, 12);
  const std::string dem = "  - {type: terrain, name: dem, file: dem.asc, source_crs: EPSG:32605, sampling: nearest";
  const auto o = build(write(dir / "s.yaml", scenario(dem + "}\n")));
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, (dir / "dem.asc").string());
  EXPECT_HAS(o.error, "4 terrain cells inside the area have no data, e.g. at (9, 11)");  // the first in rows from the north
  EXPECT_HAS(o.error, "fill_nodata");

  const auto filled = build(write(dir / "s.yaml", scenario(dem + ", fill_nodata: true}\n")));
  ASSERT_TRUE(filled.built) << filled.error;
  ASSERT_EQ(filled.warnings.size(), 1u) << filled.all_warnings();
  EXPECT_HAS(filled.warnings[0], "dem.asc: filled 4 terrain cells");
}

// 10. Above particle_limit: an error with the estimate and the advice; forced, it builds.
TEST(CityBadInput, ParticleLimitRefusesUnlessForced) {
  const auto dir = scratch("limit");
  const auto yaml = write(dir / "s.yaml", scenario(kFlatGround, "particle_limit: 1000\n", "EPSG:32605", 40));
  const auto o = build(yaml);
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, "particles, above particle_limit 1000");
  EXPECT_HAS(o.error, "coarsen dx");
  EXPECT_HAS(o.error, "clip the domain");
  EXPECT_HAS(o.error, "--force");
  const auto forced = build(yaml, true);
  ASSERT_TRUE(forced.built) << forced.error;
  EXPECT_GT(forced.report.estimated, 1000u);
  EXPECT_GT(forced.report.counts[0], 0u);  // fluid
}

// 11. Never a crash: features without geometry, a mesh of an unknown format.
TEST(CityBadInput, FeaturesWithoutGeometryAreSkippedAndNamed) {
  const auto dir = scratch("no_geometry");
  write(dir / "b.geojson", geojson({{1, kHouse, "null"}, {2, kHouse, "null"}}));
  const auto o = build(write(dir / "s.yaml", scenario(kFlatGround + buildings_node("b.geojson"))));
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, (dir / "b.geojson").string());
  EXPECT_HAS(o.error, "2 read, 0 outside the domain or filtered out, 2 skipped");
  const std::string w = o.all_warnings();
  EXPECT_HAS(w, "feature '1': skipped: no geometry");
  EXPECT_HAS(w, "feature '2': skipped: no geometry");
}

TEST(CityBadInput, MeshOfAnUnknownFormatListsTheFormats) {
  const auto dir = scratch("mesh_format");
  write(dir / "pier.dae", "<COLLADA/>");
  const auto o = build(write(dir / "s.yaml", scenario(kFlatGround + "  - {type: mesh, name: pier, file: pier.dae}\n")));
  ASSERT_FALSE(o.built);
  EXPECT_HAS(o.error, (dir / "pier.dae").string());
  EXPECT_HAS(o.error, "unknown mesh format '.dae'; supported: .obj, .ply, .stl, .off");
}

// case.h5 is reused while nothing that decides the particles changed; an input file or dx changing rebuilds it.
TEST(CityBadInput, CaseIsReusedUntilAnInputOrDxChanges) {
  const auto dir = scratch("reuse");
  write(dir / "b.geojson", geojson({{1, kHouse, polygon(square(4, 4))}}));
  const auto yaml = write(dir / "s.yaml", scenario(kFlatGround + buildings_node("b.geojson")));
  const auto first = build(yaml);
  ASSERT_TRUE(first.built) << first.error;
  EXPECT_FALSE(first.report.reused);
  EXPECT_TRUE(fs::exists(dir / "out/case.h5"));
  const auto second = build(yaml);
  ASSERT_TRUE(second.built) << second.error;
  EXPECT_TRUE(second.report.reused);
  EXPECT_EQ(second.report.counts, first.report.counts);

  write(dir / "b.geojson", geojson({{1, R"({"height":7})", polygon(square(4, 4))}}));  // same size, new bytes
  const auto changed = build(yaml);
  ASSERT_TRUE(changed.built) << changed.error;
  EXPECT_FALSE(changed.report.reused);
  EXPECT_TRUE(build(yaml).report.reused);

  const auto finer = build(yaml, false, {{"dx", "1.5"}});
  ASSERT_TRUE(finer.built) << finer.error;
  EXPECT_FALSE(finer.report.reused);
  EXPECT_GT(finer.report.counts[0], changed.report.counts[0]);
  EXPECT_TRUE(build(yaml, false, {{"dx", "1.5"}}).report.reused);
}
