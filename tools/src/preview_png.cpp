#include "preview_png.hpp"

#include <gdal_priv.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace inundate::tools {

void write_kind_preview(const sim::Particles& p, double dx, const std::filesystem::path& path, int max_pixels) {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
  if (p.size() == 0) throw std::runtime_error(path.string() + ": no particles to draw");
  const int up = p.dimension == 3 ? 2 : 1;  // the axis that is not drawn (3D) or drawn upwards (2D)
  const int ax = 0, ay = p.dimension == 3 ? 1 : 1;
  double lo[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  double hi[2] = {-lo[0], -lo[1]};
  for (const auto& x : p.position) {
    lo[0] = std::min(lo[0], x[ax]); hi[0] = std::max(hi[0], x[ax]);
    lo[1] = std::min(lo[1], x[ay]); hi[1] = std::max(hi[1], x[ay]);
  }
  double cell = dx;
  const double longest = std::max(hi[0] - lo[0], hi[1] - lo[1]) + dx;
  if (longest / cell > max_pixels) cell = longest / max_pixels;
  const int w = std::max(1, static_cast<int>(std::ceil((hi[0] - lo[0] + dx) / cell)));
  const int h = std::max(1, static_cast<int>(std::ceil((hi[1] - lo[1] + dx) / cell)));
  std::vector<double> top(static_cast<std::size_t>(w) * h, -std::numeric_limits<double>::max());
  std::vector<int> kind(static_cast<std::size_t>(w) * h, -1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& x = p.position[i];
    const int c = std::clamp(static_cast<int>((x[ax] - lo[0] + 0.5 * dx) / cell), 0, w - 1);
    const int r = std::clamp(h - 1 - static_cast<int>((x[ay] - lo[1] + 0.5 * dx) / cell), 0, h - 1);
    const std::size_t k = static_cast<std::size_t>(r) * w + c;
    // 3D: the highest particle of the column; 2D: fluid over solids where both fall in one pixel.
    const double rank = p.dimension == 3 ? x[up] : (p.kind[i] == sim::Kind::Fluid ? 1.0 : 0.0);
    if (rank > top[k]) {
      top[k] = rank;
      kind[k] = static_cast<int>(p.kind[i]);
    }
  }
  static constexpr std::array<std::array<unsigned char, 3>, 4> colours{
      {{30, 110, 220}, {170, 170, 170}, {90, 90, 90}, {220, 60, 40}}};
  // 3D: solids shaded by the height of their top (dark low, light high), so buildings stand out.
  double zlo = std::numeric_limits<double>::max(), zhi = -zlo;
  if (p.dimension == 3)
    for (std::size_t k = 0; k < kind.size(); ++k)
      if (kind[k] == 1 || kind[k] == 2) { zlo = std::min(zlo, top[k]); zhi = std::max(zhi, top[k]); }
  std::vector<unsigned char> bands(static_cast<std::size_t>(w) * h * 3, 255);
  for (std::size_t k = 0; k < kind.size(); ++k) {
    if (kind[k] < 0) continue;
    double shade = 1.0;
    if (p.dimension == 3 && (kind[k] == 1 || kind[k] == 2) && zhi > zlo) shade = 0.55 + 0.45 * (top[k] - zlo) / (zhi - zlo);
    for (int b = 0; b < 3; ++b) {
      const double c = colours[static_cast<std::size_t>(kind[k])][b] * (kind[k] == 1 || kind[k] == 2 ? shade / 0.75 : 1.0);
      bands[b * kind.size() + k] = static_cast<unsigned char>(std::clamp(c, 0.0, 255.0));
    }
  }
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  GDALDriver* png = GetGDALDriverManager()->GetDriverByName("PNG");
  if (mem == nullptr || png == nullptr) throw std::runtime_error(path.string() + ": GDAL has no MEM or PNG driver");
  GDALDataset* image = mem->Create("", w, h, 3, GDT_Byte, nullptr);
  if (image == nullptr) throw std::runtime_error(path.string() + ": GDAL could not create the image");
  for (int b = 0; b < 3; ++b) {
    if (image->GetRasterBand(b + 1)->RasterIO(GF_Write, 0, 0, w, h, bands.data() + b * kind.size(), w, h, GDT_Byte, 0,
                                              0) != CE_None) {
      GDALClose(image);
      throw std::runtime_error(path.string() + ": GDAL could not fill the image");
    }
  }
  const std::string tmp = path.string() + ".tmp.png";
  GDALDataset* out = png->CreateCopy(tmp.c_str(), image, FALSE, nullptr, nullptr, nullptr);
  GDALClose(image);
  if (out == nullptr) throw std::runtime_error(path.string() + ": " + CPLGetLastErrorMsg());
  GDALClose(out);
  std::error_code ec;
  std::filesystem::remove(tmp + ".aux.xml", ec);
  std::filesystem::rename(tmp, path);
}

}  // namespace inundate::tools
