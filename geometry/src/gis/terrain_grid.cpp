// terrain_grid: a terrain node (GDAL raster, or analytic) sampled onto a local-frame grid. Rasters are warped
// by GDAL's warper (GDALCreateGenImgProjTransformer2 + GDALWarpOperation) into an in-memory (MEM) grid.
#include <gdal_alg.h>
#include <gdal_priv.h>
#include <gdalwarper.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "gis_internal.hpp"

namespace inundate::geometry {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
std::string rect_text(const Rect& r) {
  return "[" + fmt(r.xmin) + ", " + fmt(r.ymin) + "] – [" + fmt(r.xmax) + ", " + fmt(r.ymax) + "]";
}

HeightGrid empty_grid(const Rect& area, double cell) {
  HeightGrid g;
  g.cell = cell;
  g.nx = std::max(1, static_cast<int>(std::ceil((area.xmax - area.xmin) / cell - 1e-9)));
  g.ny = std::max(1, static_cast<int>(std::ceil((area.ymax - area.ymin) / cell - 1e-9)));
  g.x0 = area.xmin + 0.5 * cell;
  g.y0 = area.ymin + 0.5 * cell;
  g.z.assign(static_cast<std::size_t>(g.nx) * g.ny, 0.0f);
  return g;
}

// The raster's extent in the local frame: its outline sampled (21 points a side) and transformed.
std::optional<Rect> local_extent(const double gt[6], int w, int h, const gis::ToLocal& to_local) {
  std::vector<std::array<double, 3>> pts;
  constexpr int n = 20;
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    for (auto [p, l] : {std::pair{t * w, 0.0}, {t * w, 1.0 * h}, {0.0, t * h}, {1.0 * w, t * h}})
      pts.push_back({gt[0] + p * gt[1] + l * gt[2], gt[3] + p * gt[4] + l * gt[5], 0.0});
  }
  try {
    to_local.apply(pts);
  } catch (const CityDataError&) {
    return std::nullopt;  // some outline points do not transform: skip the check, the warp decides
  }
  Rect r{1e300, 1e300, -1e300, -1e300};
  for (const auto& p : pts) {
    r.xmin = std::min(r.xmin, p[0]);
    r.ymin = std::min(r.ymin, p[1]);
    r.xmax = std::max(r.xmax, p[0]);
    r.ymax = std::max(r.ymax, p[1]);
  }
  return r;
}

}  // namespace

HeightGrid analytic_terrain_grid(const scenarios::TerrainNode& node, const Rect& area, double cell) {
  HeightGrid g = empty_grid(area, cell);
  const bool slope = node.source == scenarios::TerrainSource::Slope;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double x = g.x0 + i * cell, y = g.y0 + j * cell;
      double z = node.elevation + node.vertical_offset;
      if (slope) z += node.gradient[0] * (x - node.at[0]) + node.gradient[1] * (y - node.at[1]);
      g.z[static_cast<std::size_t>(j) * g.nx + i] = static_cast<float>(z);
    }
  return g;
}


HeightGrid terrain_grid(const scenarios::TerrainNode& node, const std::string& file, const LocalFrame& frame,
                        const Rect& area, double cell, const Warn& warn) {
  if (!(cell > 0)) throw CityDataError(file + ": terrain cell size must be positive");
  if (!(area.xmax > area.xmin && area.ymax > area.ymin))
    throw CityDataError(file + ": terrain area " + rect_text(area) + " is empty");
  if (node.source != scenarios::TerrainSource::Raster) return analytic_terrain_grid(node, area, cell);

  gis::ensure_gdal_registered();
  CPLErrorReset();
  DatasetPtr src(GDALDataset::Open(file.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
  if (!src) throw CityDataError(gis::open_error(file, "a GDAL raster"));
  if (node.band < 1 || node.band > src->GetRasterCount())
    throw CityDataError(file + ": band " + std::to_string(node.band) + " does not exist (the raster has " +
                        std::to_string(src->GetRasterCount()) + ")");
  double gt[6];
  if (src->GetGeoTransform(gt) != CE_None) throw CityDataError(file + ": the raster has no geotransform");

  OGRSpatialReference srs;
  if (!node.source_crs.empty()) {
    gis::parse_crs(node.source_crs, srs, file);
  } else if (const OGRSpatialReference* s = src->GetSpatialRef(); s && !s->IsEmpty()) {
    srs = *s;
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  } else {
    throw CityDataError(file + ": the file stores no CRS; set source_crs");
  }

  // A VRT copy (in memory) carries the CRS override and, for 0–360 longitudes, the shifted geotransform.
  GDALDriver* vrt = GetGDALDriverManager()->GetDriverByName("VRT");
  DatasetPtr view(vrt->CreateCopy("", src.get(), FALSE, nullptr, nullptr, nullptr));
  if (!view) throw CityDataError(file + ": cannot build a VRT view of the raster");
  const double lon_max = gt[0] + src->GetRasterXSize() * gt[1];
  if (srs.IsGeographic() && std::min(gt[0], lon_max) >= 180.0 - 1e-9) {
    gt[0] -= 360.0;
    warn(file + ": longitudes in the 0–360 convention (" + fmt(std::min(gt[0] + 360, lon_max)) + "–" +
         fmt(std::max(gt[0] + 360, lon_max)) + "); shifted by −360°");
  } else if (srs.IsGeographic() && lon_max > 180.0) {
    warn(file + ": the raster crosses the antimeridian (longitudes up to " + fmt(lon_max) +
         "); used as it is");
  }
  view->SetGeoTransform(gt);
  view->SetSpatialRef(&srs);

  const char* srs_name = srs.GetName();
  const std::string what =
      file + " (CRS " + (node.source_crs.empty() ? std::string(srs_name ? srs_name : "of the file") : node.source_crs) + ")";
  gis::ToLocal to_local(srs, frame, what);
  if (auto ext = local_extent(gt, src->GetRasterXSize(), src->GetRasterYSize(), to_local)) {
    if (ext->xmax <= area.xmin || ext->xmin >= area.xmax || ext->ymax <= area.ymin || ext->ymin >= area.ymax)
      throw CityDataError(file + ": the raster (local extent " + rect_text(*ext) +
                          ") does not overlap the terrain area " + rect_text(area));
  }

  // The destination: north-up MEM grid in the scenario CRS covering `area`.
  HeightGrid g = empty_grid(area, cell);
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  DatasetPtr dst(mem->Create("", g.nx, g.ny, 1, GDT_Float32, nullptr));
  const auto o = frame.origin();
  double dgt[6] = {o[0] + area.xmin, cell, 0.0, o[1] + area.ymin + g.ny * cell, 0.0, -cell};
  dst->SetGeoTransform(dgt);
  OGRSpatialReference dsrs;
  gis::parse_crs(frame.wkt(), dsrs, "scenario crs");
  dst->SetSpatialRef(&dsrs);
  GDALRasterBand* dband = dst->GetRasterBand(1);
  dband->SetNoDataValue(kNaN);
  dband->Fill(kNaN);

  GDALRasterBand* sband = view->GetRasterBand(node.band);
  int has_nodata = 0;
  const double src_nodata = sband->GetNoDataValue(&has_nodata);

  GDALWarpOptions* wo = GDALCreateWarpOptions();
  wo->hSrcDS = GDALDataset::ToHandle(view.get());
  wo->hDstDS = GDALDataset::ToHandle(dst.get());
  wo->nBandCount = 1;
  wo->panSrcBands = static_cast<int*>(CPLMalloc(sizeof(int)));
  wo->panSrcBands[0] = node.band;
  wo->panDstBands = static_cast<int*>(CPLMalloc(sizeof(int)));
  wo->panDstBands[0] = 1;
  wo->eResampleAlg = node.sampling == scenarios::Sampling::Nearest ? GRA_NearestNeighbour : GRA_Bilinear;
  wo->eWorkingDataType = GDT_Float64;
  if (has_nodata) {
    wo->padfSrcNoDataReal = static_cast<double*>(CPLMalloc(sizeof(double)));
    wo->padfSrcNoDataReal[0] = src_nodata;
  }
  wo->padfDstNoDataReal = static_cast<double*>(CPLMalloc(sizeof(double)));
  wo->padfDstNoDataReal[0] = kNaN;
  wo->papszWarpOptions = CSLSetNameValue(wo->papszWarpOptions, "INIT_DEST", "NO_DATA");
  wo->pTransformerArg = GDALCreateGenImgProjTransformer2(wo->hSrcDS, wo->hDstDS, nullptr);
  if (!wo->pTransformerArg) {
    GDALDestroyWarpOptions(wo);
    throw CityDataError(what + ": GDAL cannot transform the raster into the scenario CRS");
  }
  wo->pfnTransformer = GDALGenImgProjTransform;
  CPLErr err = CE_Failure;
  {
    GDALWarpOperation op;
    if (op.Initialize(wo) == CE_None) err = op.ChunkAndWarpImage(0, 0, g.nx, g.ny);
  }
  GDALDestroyGenImgProjTransformer(wo->pTransformerArg);
  GDALDestroyWarpOptions(wo);
  if (err != CE_None) throw CityDataError(what + ": GDAL warp failed: " + CPLGetLastErrorMsg());

  std::vector<float> rows(g.z.size());
  if (dband->RasterIO(GF_Read, 0, 0, g.nx, g.ny, rows.data(), g.nx, g.ny, GDT_Float32, 0, 0, nullptr) != CE_None)
    throw CityDataError(what + ": cannot read the warped grid");
  auto missing = [&](std::size_t& count, std::size_t& first) {
    count = 0;
    first = rows.size();
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (!std::isfinite(rows[k])) {
        if (count++ == 0) first = k;
      }
  };
  std::size_t count = 0, first = 0;
  missing(count, first);
  if (count == rows.size())
    throw CityDataError(file + ": the raster has no data inside the terrain area " + rect_text(area));
  if (count > 0) {
    const int r = static_cast<int>(first / g.nx), i = static_cast<int>(first % g.nx);
    const double x = g.x0 + i * cell, y = g.y0 + (g.ny - 1 - r) * cell;
    if (!node.fill_nodata)
      throw CityDataError(file + ": " + std::to_string(count) + " terrain cells inside the area have no data, e.g. at (" +
                          fmt(x) + ", " + fmt(y) + "); set fill_nodata to interpolate them");
    // Fill by inverse-distance interpolation from the valid cells (GDALFillNodata with an explicit mask).
    DatasetPtr mask(mem->Create("", g.nx, g.ny, 1, GDT_Byte, nullptr));
    std::vector<std::uint8_t> m(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) m[k] = std::isfinite(rows[k]) ? 255 : 0;
    GDALRasterBand* mband = mask->GetRasterBand(1);
    if (mband->RasterIO(GF_Write, 0, 0, g.nx, g.ny, m.data(), g.nx, g.ny, GDT_Byte, 0, 0, nullptr) != CE_None)
      throw CityDataError(file + ": cannot write the nodata mask");
    if (GDALFillNodata(GDALRasterBand::ToHandle(dband), GDALRasterBand::ToHandle(mband),
                       static_cast<double>(std::max(g.nx, g.ny)) * 2.0, 0, 0, nullptr, nullptr, nullptr) != CE_None)
      throw CityDataError(file + ": GDALFillNodata failed: " + CPLGetLastErrorMsg());
    if (dband->RasterIO(GF_Read, 0, 0, g.nx, g.ny, rows.data(), g.nx, g.ny, GDT_Float32, 0, 0, nullptr) != CE_None)
      throw CityDataError(file + ": cannot read the filled grid");
    std::size_t left = 0;
    missing(left, first);
    if (left > 0)
      throw CityDataError(file + ": " + std::to_string(left) + " terrain cells still have no data after filling");
    warn(file + ": filled " + std::to_string(count) + " terrain cells without data (GDALFillNodata), first at (" +
         fmt(x) + ", " + fmt(y) + ")");
  }
  for (int r = 0; r < g.ny; ++r)
    for (int i = 0; i < g.nx; ++i)
      g.z[static_cast<std::size_t>(g.ny - 1 - r) * g.nx + i] =
          static_cast<float>(rows[static_cast<std::size_t>(r) * g.nx + i] + node.vertical_offset);
  return g;
}

}  // namespace inundate::geometry
