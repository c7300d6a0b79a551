// LocalFrame: the scenario CRS and origin; reprojection of source coordinates with OGR/PROJ.
#include <gdal.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <filesystem>
#include <mutex>
#include <tuple>

#include "gis_internal.hpp"

namespace inundate::geometry {
namespace gis {

void ensure_gdal_registered() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

std::string open_error(const std::string& file, const std::string& kind) {
  std::string why = CPLGetLastErrorMsg();
  // GDAL also opens virtual paths (/vsizip/...) and connection strings (PG:..., WFS:...): no file to look for.
  const std::size_t colon = file.find(':');
  const bool plain = file.rfind("/vsi", 0) != 0 && (colon == std::string::npos || colon < 2 ||
                                                     file.find('/') < colon);
  std::error_code ec;
  if (plain && !std::filesystem::exists(file, ec)) return file + ": no such file";
  while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
  return file + ": cannot open as " + kind + " (not a format GDAL reads, or a damaged file" +
         (why.empty() ? "" : "; GDAL: " + why) + ")";
}

void parse_crs(const std::string& crs, OGRSpatialReference& srs, const std::string& what) {
  ensure_gdal_registered();
  if (crs.empty()) throw CityDataError(what + ": no CRS given");
  CPLErrorReset();
  CPLPushErrorHandler(CPLQuietErrorHandler);  // the reason goes into the exception instead
  const OGRErr err = srs.SetFromUserInput(crs.c_str());
  CPLPopErrorHandler();
  if (err != OGRERR_NONE) {
    const std::string why = CPLGetLastErrorMsg();
    throw CityDataError(what + ": cannot parse the CRS '" + crs + "'" + (why.empty() ? "" : " (" + why + ")"));
  }
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
}

struct ToLocal::Impl {
  std::unique_ptr<OGRCoordinateTransformation> ct;
  double ox = 0, oy = 0;
  std::string what;
};

namespace {
std::string crs_text(const OGRSpatialReference& s) {
  const char* name = s.GetName();
  const char* auth = s.GetAuthorityName(nullptr);
  const char* code = s.GetAuthorityCode(nullptr);
  std::string t = name ? name : "unnamed CRS";
  if (auth && code) t += std::string(" (") + auth + ":" + code + ")";
  return t;
}
}  // namespace

ToLocal::ToLocal(const OGRSpatialReference& source, const LocalFrame& frame, const std::string& what)
    : impl_(std::make_unique<Impl>()) {
  OGRSpatialReference target;
  parse_crs(frame.wkt(), target, what);
  CPLErrorReset();
  CPLPushErrorHandler(CPLQuietErrorHandler);  // PROJ's reason goes into the exception instead
  impl_->ct.reset(OGRCreateCoordinateTransformation(&source, &target));
  CPLPopErrorHandler();
  if (!impl_->ct) {
    const std::string why = CPLGetLastErrorMsg();
    throw CityDataError(what + ": no transformation from " + crs_text(source) + " to the scenario CRS " +
                        crs_text(target) + (why.empty() ? "" : " (" + why + ")"));
  }
  impl_->ox = frame.origin()[0];
  impl_->oy = frame.origin()[1];
  impl_->what = what;
}
ToLocal::~ToLocal() = default;

void ToLocal::apply(std::vector<std::array<double, 3>>& points) const {
  if (points.empty()) return;
  std::vector<double> x(points.size()), y(points.size()), z(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) std::tie(x[i], y[i], z[i]) = std::tuple(points[i][0], points[i][1], points[i][2]);
  std::vector<int> ok(points.size(), 0);
  if (!impl_->ct->Transform(points.size(), x.data(), y.data(), z.data(), ok.data()))
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!ok[i] || !std::isfinite(x[i]) || !std::isfinite(y[i]))
        throw CityDataError(impl_->what + ": the point (" + std::to_string(points[i][0]) + ", " +
                            std::to_string(points[i][1]) + ") cannot be transformed into the scenario CRS");
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = {x[i] - impl_->ox, y[i] - impl_->oy, z[i]};
}

}  // namespace gis

struct LocalFrame::Impl {
  OGRSpatialReference srs;
  std::array<double, 2> origin{0, 0};
  std::string crs;
};

LocalFrame::LocalFrame(const std::string& crs, std::array<double, 2> origin) : impl_(std::make_unique<Impl>()) {
  gis::parse_crs(crs, impl_->srs, "scenario crs");
  if (!impl_->srs.IsProjected())
    throw CityDataError("scenario crs: '" + crs + "' is not a projected CRS (the local frame needs metres)");
  impl_->origin = origin;
  impl_->crs = crs;
}
LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(LocalFrame&&) noexcept = default;
LocalFrame& LocalFrame::operator=(LocalFrame&&) noexcept = default;

std::string LocalFrame::wkt() const {
  char* w = nullptr;
  const char* opts[] = {"FORMAT=WKT2_2019", nullptr};
  impl_->srs.exportToWkt(&w, opts);
  std::string s = w ? w : "";
  CPLFree(w);
  return s;
}

std::array<double, 2> LocalFrame::origin() const { return impl_->origin; }

void LocalFrame::to_local(const std::string& source_crs, std::vector<std::array<double, 3>>& points,
                          const std::string& what) const {
  OGRSpatialReference src;
  gis::parse_crs(source_crs, src, what);
  gis::ToLocal(src, *this, what + " (CRS '" + source_crs + "')").apply(points);
}

std::array<double, 2> LocalFrame::lonlat_to_local(double lon, double lat) const {
  std::vector<std::array<double, 3>> p{{lon, lat, 0.0}};
  to_local("EPSG:4326", p, "lon/lat");
  return {p[0][0], p[0][1]};
}

}  // namespace inundate::geometry
