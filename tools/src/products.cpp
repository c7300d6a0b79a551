#include "inundate/tools/products.hpp"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>

#include "case_json.hpp"
#include "inundate/simulation/io/case_file.hpp"
#include "inundate/simulation/io/checkpoint.hpp"
#include "inundate/tools/building_impacts.hpp"
#include "inundate/tools/gauge_log.hpp"
#include "inundate/tools/run_summary.hpp"

namespace inundate::tools {

namespace fs = std::filesystem;
using sim::fields::MapGrid;
using sim::fields::MaxFieldsState;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void register_gdal() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

struct Product {
  const char* name;
  const char* units;
  const std::vector<double> MaxFieldsState::*values;
};

const std::vector<Product>& products() {
  static const std::vector<Product> list{
      {"depth_max", "m", &MaxFieldsState::depth_max},
      {"arrival_time", "s", &MaxFieldsState::arrival_time},
      {"speed_max", "m/s", &MaxFieldsState::speed_max},
      {"momentum_flux_max", "m3/s2", &MaxFieldsState::momentum_flux_max},
      {"duration", "s", &MaxFieldsState::duration},
  };
  return list;
}

bool wet(const MaxFieldsState& m, std::size_t k) { return !m.building[k] && !std::isnan(m.arrival_time[k]); }

std::string tmp_name(const fs::path& path) { return path.string() + ".tmp" + path.extension().string(); }

void finish_file(const std::string& tmp, const fs::path& path) {
  std::error_code ec;
  fs::remove(tmp + ".aux.xml", ec);
  fs::rename(tmp, path);
}

// Row 0 north: GDAL row r is internal row ny - 1 - r.
void write_geotiff(const fs::path& path, const ProductInputs& in, const Product& product) {
  const MaxFieldsState& m = in.maps;
  const MapGrid& g = m.grid;
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  if (driver == nullptr) throw std::runtime_error(path.string() + ": GDAL has no GTiff driver");
  const std::string tmp = tmp_name(path);
  GDALDataset* ds = driver->Create(tmp.c_str(), g.nx, g.ny, 1, GDT_Float32, nullptr);
  if (ds == nullptr) throw std::runtime_error(path.string() + ": " + CPLGetLastErrorMsg());
  const bool crs = !in.crs_wkt.empty();
  const double ox = crs ? in.origin[0] : 0.0, oy = crs ? in.origin[1] : 0.0;
  double transform[6] = {g.x0 + ox, g.cell, 0.0, g.y0 + g.ny * g.cell + oy, 0.0, -g.cell};
  ds->SetGeoTransform(transform);
  if (crs) ds->SetProjection(in.crs_wkt.c_str());
  std::vector<float> rows(g.size());
  const auto& values = m.*(product.values);
  for (int r = 0; r < g.ny; ++r)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(g.ny - 1 - r) * g.nx + i;
      rows[static_cast<std::size_t>(r) * g.nx + i] = wet(m, k) ? static_cast<float>(values[k]) : kProductNodata;
    }
  GDALRasterBand* band = ds->GetRasterBand(1);
  band->SetNoDataValue(kProductNodata);
  band->SetDescription(product.name);
  band->SetUnitType(product.units);
  const CPLErr err = band->RasterIO(GF_Write, 0, 0, g.nx, g.ny, rows.data(), g.nx, g.ny, GDT_Float32, 0, 0);
  GDALClose(ds);
  if (err != CE_None) throw std::runtime_error(path.string() + ": writing the raster failed");
  finish_file(tmp, path);
}

// --- PNG quicklook ------------------------------------------------------------------------------------

using Rgb = std::array<unsigned char, 3>;

// Viridis, 5 stops.
Rgb ramp(double t) {
  static constexpr std::array<std::array<double, 3>, 5> stops{
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
  const int a = std::min(static_cast<int>(t), 3);
  const double f = t - a;
  Rgb c;
  for (int b = 0; b < 3; ++b) c[b] = static_cast<unsigned char>(std::lround(stops[a][b] * (1 - f) + stops[a + 1][b] * f));
  return c;
}

// A 5x7 pixel font: rows top to bottom, 5 bits each (bit 4 = left column).
const std::array<unsigned char, 7>* glyph(char c) {
  static const std::pair<char, std::array<unsigned char, 7>> font[] = {
      {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}}, {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
      {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}}, {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
      {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}}, {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
      {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}}, {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
      {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}}, {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
      {'.', {0, 0, 0, 0, 0, 0x0C, 0x0C}},                {'-', {0, 0, 0, 0x1F, 0, 0, 0}},
      {'+', {0, 0x04, 0x04, 0x1F, 0x04, 0x04, 0}},       {'e', {0, 0, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},
      {'m', {0, 0, 0x1A, 0x15, 0x15, 0x11, 0x11}},       {'s', {0, 0, 0x0E, 0x10, 0x0E, 0x01, 0x1E}},
      {'/', {0, 0x01, 0x02, 0x04, 0x08, 0x10, 0}},       {' ', {0, 0, 0, 0, 0, 0, 0}},
  };
  for (const auto& [ch, bits] : font)
    if (ch == c) return &bits;
  return nullptr;
}

class Image {
 public:
  Image(int w, int h) : w_(w), h_(h), rgb_(static_cast<std::size_t>(w) * h * 3, 255) {}
  int width() const { return w_; }
  int height() const { return h_; }
  void set(int x, int y, const Rgb& c) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    const std::size_t k = static_cast<std::size_t>(y) * w_ + x;
    const std::size_t n = static_cast<std::size_t>(w_) * h_;
    for (int b = 0; b < 3; ++b) rgb_[b * n + k] = c[b];
  }
  void line(double x0, double y0, double x1, double y1, const Rgb& c) {
    const int steps = std::max(1, static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))));
    for (int s = 0; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      set(static_cast<int>(std::floor(x0 + (x1 - x0) * t)), static_cast<int>(std::floor(y0 + (y1 - y0) * t)), c);
    }
  }
  // Text at scale `s`; returns the width drawn.
  int text(int x, int y, const std::string& t, int s, const Rgb& c) {
    int cx = x;
    for (char ch : t) {
      const auto* bits = glyph(ch);
      if (bits != nullptr)
        for (int r = 0; r < 7; ++r)
          for (int col = 0; col < 5; ++col)
            if ((*bits)[r] & (0x10 >> col))
              for (int dy = 0; dy < s; ++dy)
                for (int dx = 0; dx < s; ++dx) set(cx + col * s + dx, y + r * s + dy, c);
      cx += 6 * s;
    }
    return cx - x;
  }
  static int text_width(const std::string& t, int s) { return static_cast<int>(t.size()) * 6 * s; }
  const std::vector<unsigned char>& bands() const { return rgb_; }

 private:
  int w_, h_;
  std::vector<unsigned char> rgb_;
};

std::string legend_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

void write_png(const fs::path& path, const ProductInputs& in, const Product& product) {
  const MaxFieldsState& m = in.maps;
  const MapGrid& g = m.grid;
  const auto& values = m.*(product.values);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < g.size(); ++k)
    if (wet(m, k)) {
      lo = std::min(lo, values[k]);
      hi = std::max(hi, values[k]);
    }
  const bool any = lo <= hi;
  if (!any) lo = hi = 0;
  const int longest = std::max(g.nx, g.ny);
  const int s = std::clamp(512 / std::max(longest, 1), 1, 16);
  const int map_w = g.nx * s, map_h = g.ny * s;
  const int font = 2, legend_h = 14 + 4 + 7 * font + 8;
  const int w = std::max(map_w, 240), h = map_h + legend_h;
  Image image(w, h);
  const Rgb never{235, 235, 235}, building{150, 150, 150}, black{0, 0, 0};
  for (int r = 0; r < g.ny; ++r)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(g.ny - 1 - r) * g.nx + i;
      const Rgb c = m.building[k] ? building : !wet(m, k) ? never : ramp(hi > lo ? (values[k] - lo) / (hi - lo) : 0.5);
      for (int dy = 0; dy < s; ++dy)
        for (int dx = 0; dx < s; ++dx) image.set(i * s + dx, r * s + dy, c);
    }
  // Building outlines, in pixels of the map.
  const double top = g.y0 + g.ny * g.cell;
  if (m.dimension == 3)
    for (const auto& b : in.buildings)
      for (const auto& ring : b.footprint)
        for (std::size_t a = 0; a < ring.size(); ++a) {
          const auto& p = ring[a];
          const auto& q = ring[(a + 1) % ring.size()];
          image.line((p[0] - g.x0) / g.cell * s, (top - p[1]) / g.cell * s, (q[0] - g.x0) / g.cell * s,
                     (top - q[1]) / g.cell * s, black);
        }
  // Debris tracks: red lines, a square where each starts.
  const Rgb track_colour{220, 30, 30};
  for (const DebrisTrack& t : in.tracks) {
    auto px = [&](const std::array<double, 4>& p) { return std::array<double, 2>{(p[1] - g.x0) / g.cell * s, (top - p[2]) / g.cell * s}; };
    for (std::size_t k = 1; k < t.points.size(); ++k) {
      const auto a = px(t.points[k - 1]), b = px(t.points[k]);
      image.line(a[0], a[1], b[0], b[1], track_colour);
    }
    if (!t.points.empty()) {
      const auto a = px(t.points.front());
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) image.set(static_cast<int>(a[0]) + dx, static_cast<int>(a[1]) + dy, track_colour);
    }
  }
  // The colour bar and its min and max.
  const int bar_x0 = 8, bar_x1 = w - 8, bar_y = map_h + 4;
  for (int x = bar_x0; x < bar_x1; ++x) {
    const Rgb c = ramp(static_cast<double>(x - bar_x0) / std::max(bar_x1 - bar_x0 - 1, 1));
    for (int y = bar_y; y < bar_y + 14; ++y) image.set(x, y, c);
  }
  const int text_y = bar_y + 14 + 4;
  const std::string min_text = any ? legend_number(lo) : "-";
  const std::string max_text = any ? legend_number(hi) + " " + product.units : "-";
  image.text(bar_x0, text_y, min_text, font, black);
  image.text(bar_x1 - Image::text_width(max_text, font), text_y, max_text, font, black);

  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  GDALDriver* png = GetGDALDriverManager()->GetDriverByName("PNG");
  if (mem == nullptr || png == nullptr) throw std::runtime_error(path.string() + ": GDAL has no MEM or PNG driver");
  GDALDataset* ds = mem->Create("", w, h, 3, GDT_Byte, nullptr);
  if (ds == nullptr) throw std::runtime_error(path.string() + ": GDAL could not create the image");
  const std::size_t n = static_cast<std::size_t>(w) * h;
  for (int b = 0; b < 3; ++b)
    if (ds->GetRasterBand(b + 1)->RasterIO(GF_Write, 0, 0, w, h, const_cast<unsigned char*>(image.bands().data()) + b * n,
                                           w, h, GDT_Byte, 0, 0) != CE_None) {
      GDALClose(ds);
      throw std::runtime_error(path.string() + ": GDAL could not fill the image");
    }
  ds->SetMetadataItem("field", product.name);
  ds->SetMetadataItem("units", product.units);
  ds->SetMetadataItem("legend_min", any ? legend_number(lo).c_str() : "none");
  ds->SetMetadataItem("legend_max", any ? legend_number(hi).c_str() : "none");
  const std::string tmp = tmp_name(path);
  const char* options[] = {"WRITE_METADATA_AS_TEXT=YES", nullptr};
  GDALDataset* out = png->CreateCopy(tmp.c_str(), ds, FALSE, const_cast<char**>(options), nullptr, nullptr);
  GDALClose(ds);
  if (out == nullptr) throw std::runtime_error(path.string() + ": " + CPLGetLastErrorMsg());
  GDALClose(out);
  finish_file(tmp, path);
}

// --- CSV ----------------------------------------------------------------------------------------------

std::string num(double v) {
  if (std::isnan(v)) return "nan";
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void write_profiles(const fs::path& path, const MaxFieldsState& m) {
  std::string text = "x,ground,depth_max,speed_max,momentum_flux_max,arrival_time,duration\n";
  for (int i = 0; i < m.grid.nx; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const bool w = wet(m, k);
    text += num(m.grid.centre_x(i)) + "," + num(m.ground[k]) + "," + num(w ? m.depth_max[k] : kNaN) + "," +
            num(w ? m.speed_max[k] : kNaN) + "," + num(w ? m.momentum_flux_max[k] : kNaN) + "," +
            num(m.arrival_time[k]) + "," + num(w ? m.duration[k] : 0.0) + "\n";
  }
  write_file_atomically(path, text);
}

// --- Exposure -----------------------------------------------------------------------------------------

struct Exposure {
  double depth = 0, flux = 0;
};

// Over the wet cells whose centre is inside the footprint or within one cell of it.
Exposure exposure_of(const geometry::BuildingRecord& b, const MaxFieldsState& m) {
  const MapGrid& g = m.grid;
  double lx = 1e300, ly = 1e300, hx = -1e300, hy = -1e300;
  for (const auto& ring : b.footprint)
    for (const auto& v : ring) {
      lx = std::min(lx, v[0]); ly = std::min(ly, v[1]);
      hx = std::max(hx, v[0]); hy = std::max(hy, v[1]);
    }
  Exposure e;
  if (lx > hx) return e;
  const int i0 = std::max(0, static_cast<int>(std::floor((lx - g.cell - g.x0) / g.cell)));
  const int i1 = std::min(g.nx - 1, static_cast<int>(std::floor((hx + g.cell - g.x0) / g.cell)));
  const int j0 = std::max(0, static_cast<int>(std::floor((ly - g.cell - g.y0) / g.cell)));
  const int j1 = std::min(g.ny - 1, static_cast<int>(std::floor((hy + g.cell - g.y0) / g.cell)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * g.nx + i;
      if (!wet(m, k)) continue;
      const double x = g.centre_x(i), y = g.centre_y(j);
      if (sim::fields::footprint_distance(b.footprint, x, y) > g.cell) continue;
      e.depth = std::max(e.depth, m.depth_max[k]);
      e.flux = std::max(e.flux, m.momentum_flux_max[k]);
    }
  return e;
}

// Outer rings (even containment depth) as polygons, each with the holes directly inside it.
nlohmann::json footprint_geometry(const geometry::BuildingRecord& b, double ox, double oy) {
  using nlohmann::json;
  const auto& rings = b.footprint;
  const auto ring_json = [&](const sim::fields::Ring& r) {
    json out = json::array();
    for (const auto& v : r) out.push_back({v[0] + ox, v[1] + oy});
    if (!r.empty() && (r.front() != r.back())) out.push_back({r.front()[0] + ox, r.front()[1] + oy});
    return out;
  };
  std::vector<int> depth(rings.size(), 0), parent(rings.size(), -1);
  for (std::size_t a = 0; a < rings.size(); ++a) {
    if (rings[a].empty()) continue;
    for (std::size_t c = 0; c < rings.size(); ++c)
      if (c != a && sim::fields::inside_footprint({rings[c]}, rings[a][0][0], rings[a][0][1])) {
        ++depth[a];
        parent[a] = static_cast<int>(c);  // good enough for one level of holes
      }
  }
  json polygons = json::array();
  std::vector<int> index(rings.size(), -1);
  for (std::size_t a = 0; a < rings.size(); ++a)
    if (depth[a] % 2 == 0 && !rings[a].empty()) {
      index[a] = static_cast<int>(polygons.size());
      polygons.push_back(json::array({ring_json(rings[a])}));
    }
  for (std::size_t a = 0; a < rings.size(); ++a)
    if (depth[a] % 2 == 1 && parent[a] >= 0 && index[static_cast<std::size_t>(parent[a])] >= 0)
      polygons[static_cast<std::size_t>(index[static_cast<std::size_t>(parent[a])])].push_back(ring_json(rings[a]));
  if (polygons.size() == 1) return {{"type", "Polygon"}, {"coordinates", polygons[0]}};
  return {{"type", "MultiPolygon"}, {"coordinates", polygons}};
}

// The (old-style, still read by QGIS and GDAL) `crs` member naming the EPSG code of the case's CRS.
void add_geojson_crs(nlohmann::json& collection, const std::string& wkt) {
  if (wkt.empty()) return;
  OGRSpatialReference srs;
  if (srs.importFromWkt(wkt.c_str()) != OGRERR_NONE) return;
  srs.AutoIdentifyEPSG();
  const char* authority = srs.GetAuthorityName(nullptr);
  const char* code = srs.GetAuthorityCode(nullptr);
  if (authority != nullptr && code != nullptr)
    collection["crs"] = {{"type", "name"},
                         {"properties", {{"name", std::string("urn:ogc:def:crs:") + authority + "::" + code}}}};
}

void write_exposure(const fs::path& csv, const fs::path& geojson, const ProductInputs& in) {
  using nlohmann::json;
  std::set<std::string> keys;
  for (const auto& b : in.buildings)
    for (const auto& [k, v] : b.attributes) keys.insert(k);
  std::string text = "id";
  for (const auto& k : keys) text += "," + csv_quote(k);
  const bool debris = in.debris_force_max.size() == in.buildings.size() && !in.buildings.empty();
  text += ",depth_max_around,momentum_flux_max_around";
  text += debris ? ",debris_force_max,debris_impulse\n" : "\n";
  const bool crs = !in.crs_wkt.empty();
  const double ox = crs ? in.origin[0] : 0.0, oy = crs ? in.origin[1] : 0.0;
  json features = json::array();
  for (std::size_t index = 0; index < in.buildings.size(); ++index) {
    const geometry::BuildingRecord& b = in.buildings[index];
    const Exposure e = exposure_of(b, in.maps);
    text += csv_quote(b.id);
    json properties = {{"id", b.id}};
    for (const auto& k : keys) {
      const auto it = b.attributes.find(k);
      text += "," + (it == b.attributes.end() ? std::string() : csv_quote(it->second));
      if (it != b.attributes.end()) properties[k] = it->second;
    }
    text += "," + num(e.depth) + "," + num(e.flux);
    properties["depth_max_around"] = e.depth;
    properties["momentum_flux_max_around"] = e.flux;
    if (debris) {
      text += "," + num(in.debris_force_max[index]) + "," + num(in.debris_impulse[index]);
      properties["debris_force_max"] = in.debris_force_max[index];
      properties["debris_impulse"] = in.debris_impulse[index];
    }
    text += "\n";
    features.push_back({{"type", "Feature"}, {"properties", properties}, {"geometry", footprint_geometry(b, ox, oy)}});
  }
  json collection = {{"type", "FeatureCollection"}, {"name", "exposure"}, {"features", features}};
  add_geojson_crs(collection, in.crs_wkt);
  write_file_atomically(csv, text);
  write_file_atomically(geojson, collection.dump(1) + "\n");
}

// debris_tracks.geojson: one LineString Z per body (CRS coordinates, z local), its figures as properties.
void write_debris_tracks(const fs::path& geojson, const ProductInputs& in) {
  using nlohmann::json;
  const bool crs = !in.crs_wkt.empty();
  const double ox = crs ? in.origin[0] : 0.0, oy = crs ? in.origin[1] : 0.0;
  json features = json::array();
  for (const DebrisTrack& t : in.tracks) {
    json line = json::array();
    for (const auto& p : t.points) line.push_back({p[1] + ox, p[2] + oy, p[3]});
    if (line.size() == 1) line.push_back(line.front());  // a LineString needs two positions
    const json properties = {{"body", t.body},
                             {"t_start", t.points.front()[0]},
                             {"t_end", t.points.back()[0]},
                             {"distance", t.distance},
                             {"displacement", t.displacement},
                             {"speed_max", t.speed_max}};
    features.push_back(
        {{"type", "Feature"}, {"properties", properties}, {"geometry", {{"type", "LineString"}, {"coordinates", line}}}});
  }
  json collection = {{"type", "FeatureCollection"}, {"name", "debris_tracks"}, {"features", features}};
  add_geojson_crs(collection, in.crs_wkt);
  write_file_atomically(geojson, collection.dump(1) + "\n");
}

}  // namespace

sim::fields::MaxFields make_max_fields(const scenarios::Scenario& scenario, const geometry::SeedResult& seed) {
  const scenarios::MapSettings& s = scenario.outputs.maps;
  const double cell = s.cell > 0 ? s.cell : 2.0 * scenario.dx;
  const geometry::GroundGrid& gg = seed.ground;
  MapGrid grid;
  sim::fields::GroundSamples ground;
  if (!gg.empty()) {
    const double h = 0.5 * gg.cell;
    grid = sim::fields::grid_over(gg.x0 - h, gg.y0 - h, gg.x0 + (gg.nx - 0.5) * gg.cell, gg.y0 + (gg.ny - 0.5) * gg.cell,
                                  cell, scenario.dimension);
    ground = {gg.x0, gg.y0, gg.cell, gg.nx, gg.ny, &gg.z};
  } else {
    grid = sim::fields::grid_over(seed.bounds_min[0], seed.bounds_min[1], seed.bounds_max[0], seed.bounds_max[1], cell,
                                  scenario.dimension);
  }
  std::vector<sim::fields::Footprint> footprints;
  for (const auto& b : seed.buildings) footprints.push_back(b.footprint);
  return sim::fields::MaxFields(grid, scenario.dimension, scenario.dx, s.arrival_threshold, ground, 0.0, footprints);
}

std::vector<fs::path> write_products(const fs::path& dir, const ProductInputs& in) {
  register_gdal();
  const MaxFieldsState& m = in.maps;
  if (m.grid.size() == 0 || m.depth_max.size() != m.grid.size())
    throw std::runtime_error(dir.string() + ": no inundation maps to write");
  std::vector<fs::path> written;
  if (m.dimension != 3) {
    written.push_back(dir / "profiles.csv");
    write_profiles(written.back(), m);
    return written;
  }
  for (const Product& p : products()) {
    written.push_back(dir / (std::string(p.name) + ".tif"));
    write_geotiff(written.back(), in, p);
    written.push_back(dir / (std::string(p.name) + ".png"));
    write_png(written.back(), in, p);
  }
  if (!in.buildings.empty()) {
    written.push_back(dir / "exposure.csv");
    written.push_back(dir / "exposure.geojson");
    write_exposure(written[written.size() - 2], written.back(), in);
  }
  if (!in.tracks.empty()) {
    written.push_back(dir / "debris_tracks.geojson");
    write_debris_tracks(written.back(), in);
  }
  return written;
}

void read_impact_totals(const fs::path& impacts_csv, std::size_t building_count, ProductInputs& in) {
  in.debris_force_max.clear();
  in.debris_impulse.clear();
  if (!fs::exists(impacts_csv)) return;
  const GaugeTable t = read_gauge_table(impacts_csv);
  if (t.names != impact_columns())
    throw std::runtime_error(impacts_csv.string() + ": expected the columns time,building,body,fx,fy,fz,impulse");
  in.debris_force_max.assign(building_count, 0.0);
  in.debris_impulse.assign(building_count, 0.0);
  // The rows of one step share its time: the bodies' forces on a building add up before the largest is taken.
  std::map<std::pair<double, std::size_t>, sim::Vec3> per_step;
  for (const auto& row : t.rows) {
    const double b = row[1];
    if (!(b >= 0.0) || b >= static_cast<double>(building_count) || b != std::floor(b))
      throw std::runtime_error(impacts_csv.string() + ": a row at time " + num(row[0]) + " names building " + num(b) +
                               ", but the case has " + std::to_string(building_count) + " buildings");
    const auto k = static_cast<std::size_t>(b);
    per_step[{row[0], k}] += sim::Vec3{row[3], row[4], row[5]};
    in.debris_impulse[k] += row[6];
  }
  for (const auto& [key, f] : per_step) in.debris_force_max[key.second] = std::max(in.debris_force_max[key.second], sim::norm(f));
}

ProductInputs read_product_inputs(const fs::path& run_dir) {
  const fs::path case_path = run_dir / "case.h5", checkpoint = run_dir / "checkpoint.h5";
  if (!fs::exists(case_path)) throw std::runtime_error("no case.h5 in " + run_dir.string());
  if (!fs::exists(checkpoint))
    throw std::runtime_error("no checkpoint.h5 in " + run_dir.string() + ": the run has not taken a step yet");
  sim::io::CheckpointFields c = sim::io::read_checkpoint_fields(checkpoint);
  if (!c.fields && !c.fields_end)
    throw std::runtime_error(checkpoint.string() + ": has no inundation maps (/fields); it was written by an older "
                             "inundate: run the scenario again");
  const sim::io::CaseData data = sim::io::read_case(case_path);
  ProductInputs in;
  in.maps = std::move(c.fields_end ? *c.fields_end : *c.fields);
  in.crs_wkt = data.crs_wkt;
  in.origin = data.origin;
  in.buildings = buildings_from_json(data.buildings_json);
  read_impact_totals(run_dir / "impacts.csv", in.buildings.size(), in);
  in.tracks = read_debris_tracks(run_dir / "bodies.csv");
  return in;
}

}  // namespace inundate::tools
