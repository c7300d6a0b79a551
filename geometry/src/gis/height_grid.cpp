// HeightGrid::sample: bilinear (or nearest) interpolation between cell centres.
#include <cmath>
#include <limits>

#include "city_data.hpp"

namespace inundate::geometry {

double HeightGrid::sample(double x, double y, scenarios::Sampling sampling) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (nx <= 0 || ny <= 0) return nan;
  // Fractional cell-centre index; the grid covers half a cell beyond the outer centres.
  const double fx = (x - x0) / cell, fy = (y - y0) / cell;
  if (!(fx >= -0.5 && fx <= nx - 0.5 && fy >= -0.5 && fy <= ny - 0.5)) return nan;
  auto at = [&](int i, int j) { return static_cast<double>(z[static_cast<std::size_t>(j) * nx + i]); };
  if (sampling == scenarios::Sampling::Nearest) {
    const int i = std::min(nx - 1, std::max(0, static_cast<int>(std::lround(fx))));
    const int j = std::min(ny - 1, std::max(0, static_cast<int>(std::lround(fy))));
    return at(i, j);
  }
  const double cx = std::min<double>(nx - 1, std::max(0.0, fx)), cy = std::min<double>(ny - 1, std::max(0.0, fy));
  const int i0 = std::min(nx - 2 < 0 ? 0 : nx - 2, static_cast<int>(std::floor(cx)));
  const int j0 = std::min(ny - 2 < 0 ? 0 : ny - 2, static_cast<int>(std::floor(cy)));
  const int i1 = std::min(nx - 1, i0 + 1), j1 = std::min(ny - 1, j0 + 1);
  const double tx = cx - i0, ty = cy - j0;
  const double v = (1 - tx) * (1 - ty) * at(i0, j0) + tx * (1 - ty) * at(i1, j0) + (1 - tx) * ty * at(i0, j1) +
                   tx * ty * at(i1, j1);
  return v;  // NaN propagates from any NaN neighbour
}

}  // namespace inundate::geometry
