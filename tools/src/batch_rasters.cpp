// The GeoTIFF side of a batch: statistics of a case's depth_max.tif, and the ensemble products.
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "inundate/tools/batch.hpp"

namespace inundate::tools {
namespace {

namespace fs = std::filesystem;

constexpr double kNodata = -9999.0;

void register_gdal() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

struct Closer {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Dataset = std::unique_ptr<GDALDataset, Closer>;

// Band 1 of a raster as float64, with its grid and a per-cell validity mask.
struct Grid {
  int width = 0, height = 0;
  double transform[6] = {0, 1, 0, 0, 0, 1};
  bool has_transform = false;
  std::string projection;
  std::vector<double> values;
  std::vector<unsigned char> valid;
};

Grid read_grid(const fs::path& file) {
  register_gdal();
  Dataset d(static_cast<GDALDataset*>(GDALOpen(file.c_str(), GA_ReadOnly)));
  if (!d) throw std::runtime_error(file.string() + ": cannot be opened as a raster");
  if (d->GetRasterCount() < 1) throw std::runtime_error(file.string() + ": no band");
  Grid g;
  g.width = d->GetRasterXSize();
  g.height = d->GetRasterYSize();
  g.has_transform = d->GetGeoTransform(g.transform) == CE_None;
  g.projection = d->GetProjectionRef() ? d->GetProjectionRef() : "";
  GDALRasterBand* band = d->GetRasterBand(1);
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  const std::size_t n = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);
  g.values.resize(n);
  if (band->RasterIO(GF_Read, 0, 0, g.width, g.height, g.values.data(), g.width, g.height, GDT_Float64, 0, 0) !=
      CE_None)
    throw std::runtime_error(file.string() + ": cannot read band 1");
  g.valid.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = g.values[i];
    // Float32 nodata compares equal after the widening to double.
    g.valid[i] = std::isfinite(v) && !(has_nodata && v == nodata);
  }
  return g;
}

void check_same_grid(const Grid& a, const fs::path& a_file, const Grid& b, const fs::path& b_file) {
  const std::string what = b_file.string() + " and " + a_file.string() + ": ";
  if (a.width != b.width || a.height != b.height)
    throw std::runtime_error(what + "the grids differ (" + std::to_string(b.width) + " x " + std::to_string(b.height) +
                             " cells against " + std::to_string(a.width) + " x " + std::to_string(a.height) + ")");
  if (a.has_transform != b.has_transform) throw std::runtime_error(what + "only one has a geotransform");
  const double scale = std::max(std::abs(a.transform[1]), std::abs(a.transform[5]));
  for (int k = 0; k < 6; ++k)
    if (std::abs(a.transform[k] - b.transform[k]) > 1e-9 * std::max(1.0, scale) &&
        std::abs(a.transform[k] - b.transform[k]) > 1e-12 * std::abs(a.transform[k]))
      throw std::runtime_error(what + "the geotransforms differ");
  if (a.projection != b.projection) {
    OGRSpatialReference sa, sb;
    const bool same = !a.projection.empty() && !b.projection.empty() &&
                      sa.importFromWkt(a.projection.c_str()) == OGRERR_NONE &&
                      sb.importFromWkt(b.projection.c_str()) == OGRERR_NONE && sa.IsSame(&sb);
    if (!same) throw std::runtime_error(what + "the projections differ");
  }
}

void write_grid(const fs::path& file, const Grid& like, const std::vector<float>& values, int members,
                const std::string& description) {
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  if (!driver) throw std::runtime_error("GDAL has no GTiff driver");
  const char* create_options[] = {"COMPRESS=DEFLATE", "TILED=YES", nullptr};
  std::error_code ec;
  fs::remove(file, ec);
  Dataset d(driver->Create(file.c_str(), like.width, like.height, 1, GDT_Float32, const_cast<char**>(create_options)));
  if (!d) throw std::runtime_error(file.string() + ": cannot be created");
  if (like.has_transform) {
    double t[6];
    std::copy(like.transform, like.transform + 6, t);
    d->SetGeoTransform(t);
  }
  if (!like.projection.empty()) d->SetProjection(like.projection.c_str());
  d->SetMetadataItem("ENSEMBLE_MEMBERS", std::to_string(members).c_str());
  GDALRasterBand* band = d->GetRasterBand(1);
  band->SetNoDataValue(kNodata);
  band->SetDescription(description.c_str());
  if (band->RasterIO(GF_Write, 0, 0, like.width, like.height, const_cast<float*>(values.data()), like.width,
                     like.height, GDT_Float32, 0, 0) != CE_None)
    throw std::runtime_error(file.string() + ": cannot be written");
  d.reset();  // flushes and closes
  if (!fs::is_regular_file(file)) throw std::runtime_error(file.string() + ": was not written");
}

}  // namespace

std::optional<DepthStats> depth_max_stats(const fs::path& tif) {
  if (!fs::is_regular_file(tif)) return std::nullopt;
  const Grid g = read_grid(tif);
  DepthStats s;
  double sum = 0.0, max = -INFINITY;
  std::int64_t valid = 0;
  for (std::size_t i = 0; i < g.values.size(); ++i) {
    if (!g.valid[i]) continue;
    ++valid;
    sum += g.values[i];
    max = std::max(max, g.values[i]);
    if (g.values[i] > 0.0) ++s.wet_cells;
  }
  s.max = valid > 0 ? max : NAN;
  s.mean = valid > 0 ? sum / static_cast<double>(valid) : NAN;
  return s;
}

std::string exceedance_file_name(double level) {
  char text[40];
  std::snprintf(text, sizeof text, "exceed_%gm.tif", level);
  return text;
}

std::vector<fs::path> write_ensemble(const std::vector<fs::path>& depth_max_files, const fs::path& dir,
                                     const std::vector<double>& levels) {
  if (depth_max_files.empty()) throw std::runtime_error("no depth_max.tif to combine");
  const Grid first = read_grid(depth_max_files.front());
  const std::size_t n = first.values.size();
  std::vector<double> max(n, -INFINITY), sum(n, 0.0);
  std::vector<int> any(n, 0);
  std::vector<std::vector<int>> exceed(levels.size(), std::vector<int>(n, 0));
  for (std::size_t m = 0; m < depth_max_files.size(); ++m) {
    const Grid g = m == 0 ? first : read_grid(depth_max_files[m]);
    if (m > 0) check_same_grid(first, depth_max_files.front(), g, depth_max_files[m]);
    for (std::size_t i = 0; i < n; ++i) {
      if (!g.valid[i]) continue;  // never wet (or outside): depth 0 for the mean and the fractions
      const double v = g.values[i];
      any[i] = 1;
      max[i] = std::max(max[i], v);
      sum[i] += v;
      for (std::size_t l = 0; l < levels.size(); ++l)
        if (v > levels[l]) ++exceed[l][i];
    }
  }
  const double members = static_cast<double>(depth_max_files.size());
  fs::create_directories(dir);
  std::vector<fs::path> written;
  std::vector<float> out(n);
  const int count = static_cast<int>(depth_max_files.size());

  for (std::size_t i = 0; i < n; ++i) out[i] = any[i] ? static_cast<float>(max[i]) : static_cast<float>(kNodata);
  written.push_back(dir / "depth_max_max.tif");
  write_grid(written.back(), first, out, count, "largest maximum depth over the cases (m)");

  for (std::size_t i = 0; i < n; ++i) out[i] = any[i] ? static_cast<float>(sum[i] / members) : static_cast<float>(kNodata);
  written.push_back(dir / "depth_max_mean.tif");
  write_grid(written.back(), first, out, count, "mean maximum depth over the cases, never wet = 0 (m)");

  for (std::size_t l = 0; l < levels.size(); ++l) {
    for (std::size_t i = 0; i < n; ++i)
      out[i] = any[i] ? static_cast<float>(exceed[l][i] / members) : static_cast<float>(kNodata);
    written.push_back(dir / exceedance_file_name(levels[l]));
    char description[80];
    std::snprintf(description, sizeof description, "fraction of the cases with a maximum depth > %g m", levels[l]);
    write_grid(written.back(), first, out, count, description);
  }
  return written;
}

}  // namespace inundate::tools
