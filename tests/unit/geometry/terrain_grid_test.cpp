// terrain_grid: the Hilo DEM (no CRS, 0–360 longitudes) warped into UTM 5N; CRS, overlap and NoData errors;
// analytic terrains; HeightGrid sampling.
#include <gdal_priv.h>
#include <gtest/gtest.h>

#include <cmath>

#include "city_test_util.hpp"

using namespace inundate;
using namespace inundate::geometry;

namespace {
const std::string kHilo = city_test::data("cities/hilo_dem/hilo_grid_1_3_arsec.tif");

// A 10 × 10 ASCII grid, 1 m cells, lower-left corner (500000, 2000000), no .prj (no CRS); `hole` cells NoData.
std::string ascii_grid(const std::filesystem::path& dir, std::vector<std::pair<int, int>> holes) {
  std::string s = "ncols 10\nnrows 10\nxllcorner 500000\nyllcorner 2000000\ncellsize 1\nNODATA_value -9999\n";
  for (int r = 0; r < 10; ++r) {
    for (int c = 0; c < 10; ++c) {
      bool hole = std::find(holes.begin(), holes.end(), std::pair{r, c}) != holes.end();
      s += (hole ? std::string("-9999") : std::to_string(10 + c)) + " ";  // z = 10 + column: a slope along x
    }
    s += "\n";
  }
  return city_test::write(dir / "grid.asc", s);
}
const LocalFrame& utm() {
  static LocalFrame f("EPSG:32605", {500000.0, 2000000.0});
  return f;
}
scenarios::TerrainNode raster(const std::string& crs) {
  scenarios::TerrainNode n;
  n.source = scenarios::TerrainSource::Raster;
  n.source_crs = crs;
  return n;
}
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const CityDataError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(TerrainGrid, HiloDemIntoUtmMatchesADirectRead) {
  GDALAllRegister();
  std::unique_ptr<GDALDataset> ds(GDALDataset::Open(kHilo.c_str(), GDAL_OF_RASTER));
  ASSERT_TRUE(ds);
  double gt[6];
  ds->GetGeoTransform(gt);
  // A pixel in the town, its centre in lon/lat (−180..180) and its 3 × 3 neighbourhood.
  const int col = 300, row = 200;
  double v[9];
  ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Read, col - 1, row - 1, 3, 3, v, 3, 3, GDT_Float64, 0, 0, nullptr),
            CE_None);
  const double lon = gt[0] + (col + 0.5) * gt[1] - 360.0, lat = gt[3] + (row + 0.5) * gt[5];
  double lo = 1e300, hi = -1e300;
  for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x);

  const LocalFrame frame("EPSG:32605", {240000.0, 2186000.0});
  const auto at = frame.lonlat_to_local(lon, lat);
  const Rect area{std::floor(at[0]) - 100, std::floor(at[1]) - 100, std::floor(at[0]) + 100, std::floor(at[1]) + 100};
  std::vector<std::string> notes;
  const auto g = terrain_grid(raster("EPSG:4326"), kHilo, frame, area, 5.0, [&](const std::string& s) { notes.push_back(s); });
  EXPECT_EQ(g.nx, 40);
  EXPECT_EQ(g.ny, 40);
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("0–360"), std::string::npos) << notes[0];
  for (float z : g.z) {
    EXPECT_GE(z, -30.0f - 1e-3f);
    EXPECT_LE(z, 108.81f);
  }
  const double z = g.sample(at[0], at[1]);
  std::printf("pixel %.4f (3x3 range %.4f..%.4f), grid %.4f\n", v[4], lo, hi, z);
  EXPECT_GE(z, lo - 1e-6);
  EXPECT_LE(z, hi + 1e-6);
  EXPECT_NEAR(z, v[4], 0.5 * (hi - lo) + 1e-6);
}

TEST(TerrainGrid, RasterWithoutCrsNeedsSourceCrs) {
  const auto dir = city_test::scratch("terrain_nocrs");
  const auto f = ascii_grid(dir, {});
  const auto w = error_of([&] { terrain_grid(raster(""), f, utm(), Rect{1, 1, 9, 9}, 1.0, {}); });
  EXPECT_NE(w.find("the file stores no CRS; set source_crs"), std::string::npos) << w;
  EXPECT_NE(w.find("grid.asc"), std::string::npos) << w;
  const auto missing = error_of([&] { terrain_grid(raster(""), (dir / "none.tif").string(), utm(), Rect{1, 1, 9, 9}, 1.0, {}); });
  EXPECT_NE(missing.find("none.tif"), std::string::npos) << missing;
}

TEST(TerrainGrid, AsciiGridWithSourceCrsSamplesTheSlope) {
  const auto dir = city_test::scratch("terrain_slope");
  const auto f = ascii_grid(dir, {});
  auto node = raster("EPSG:32605");
  node.vertical_offset = 0.5;
  const auto g = terrain_grid(node, f, utm(), Rect{2, 2, 8, 8}, 1.0, {});
  ASSERT_EQ(g.nx, 6);
  // Cell centres coincide with the source pixel centres: z = 10 + column + offset.
  EXPECT_NEAR(g.z[0], 10 + 2 + 0.5, 1e-5);
  EXPECT_NEAR(g.sample(5.0, 5.0), 10 + 4.5 + 0.5, 1e-5);
  EXPECT_TRUE(std::isnan(g.sample(50.0, 5.0)));
}

TEST(TerrainGrid, AreaOutsideTheRasterIsAnError) {
  const auto dir = city_test::scratch("terrain_out");
  const auto f = ascii_grid(dir, {});
  const auto w = error_of([&] { terrain_grid(raster("EPSG:32605"), f, utm(), Rect{100, 100, 120, 120}, 1.0, {}); });
  EXPECT_NE(w.find("does not overlap"), std::string::npos) << w;
  EXPECT_NE(w.find("[100, 100]"), std::string::npos) << w;
  EXPECT_NE(w.find("[0, 0]"), std::string::npos) << w;  // the raster's local extent
}

TEST(TerrainGrid, NoDataHolesAreAnErrorOrFilled) {
  const auto dir = city_test::scratch("terrain_hole");
  const auto f = ascii_grid(dir, {{5, 4}, {5, 5}});  // rows count from the top: y = 10 − 5.5 = 4.5
  auto node = raster("EPSG:32605");
  node.sampling = scenarios::Sampling::Nearest;
  const auto w = error_of([&] { terrain_grid(node, f, utm(), Rect{1, 1, 9, 9}, 1.0, {}); });
  EXPECT_NE(w.find("2 terrain cells"), std::string::npos) << w;
  EXPECT_NE(w.find("(4.5, 4.5)"), std::string::npos) << w;
  node.fill_nodata = true;
  std::vector<std::string> notes;
  const auto g = terrain_grid(node, f, utm(), Rect{1, 1, 9, 9}, 1.0, [&](const std::string& s) { notes.push_back(s); });
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("filled 2"), std::string::npos) << notes[0];
  const double z = g.sample(4.5, 4.5, scenarios::Sampling::Nearest);
  EXPECT_GT(z, 12.0);
  EXPECT_LT(z, 17.0);
}

TEST(TerrainGrid, AnalyticSlope) {
  scenarios::TerrainNode n;
  n.source = scenarios::TerrainSource::Slope;
  n.elevation = 2.0;
  n.at = {10.0, 0.0};
  n.gradient = {0.1, -0.05};
  const auto g = terrain_grid(n, "", utm(), Rect{0, 0, 20, 10}, 2.0, {});
  ASSERT_EQ(g.nx, 10);
  ASSERT_EQ(g.ny, 5);
  EXPECT_NEAR(g.sample(1.0, 1.0), 2.0 + 0.1 * (1 - 10) - 0.05 * 1, 1e-6);
  EXPECT_NEAR(g.sample(10.0, 4.0), 2.0 - 0.05 * 4, 1e-5);  // bilinear is exact on a plane
  EXPECT_TRUE(std::isnan(g.sample(-2.0, 1.0)));
}
