#include <cmath>

#include "steps.hpp"

namespace inundate::sim::isph {
namespace {

// Inverse of the top-left d×d block of m (row-major 3×3); false when ill-conditioned.
bool invert(const Mat3& m, int d, Mat3& inv) {
  inv = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (d == 2) {
    const double det = m[0] * m[4] - m[1] * m[3];
    if (!(std::abs(det) > 0.25)) return false;  // lattice value is 1; truncated support gives less
    inv[0] = m[4] / det;
    inv[1] = -m[1] / det;
    inv[3] = -m[3] / det;
    inv[4] = m[0] / det;
    return true;
  }
  const double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                     m[2] * (m[3] * m[7] - m[4] * m[6]);
  if (!(std::abs(det) > 0.125)) return false;
  inv[0] = (m[4] * m[8] - m[5] * m[7]) / det;
  inv[1] = (m[2] * m[7] - m[1] * m[8]) / det;
  inv[2] = (m[1] * m[5] - m[2] * m[4]) / det;
  inv[3] = (m[5] * m[6] - m[3] * m[8]) / det;
  inv[4] = (m[0] * m[8] - m[2] * m[6]) / det;
  inv[5] = (m[2] * m[3] - m[0] * m[5]) / det;
  inv[6] = (m[3] * m[7] - m[4] * m[6]) / det;
  inv[7] = (m[1] * m[6] - m[0] * m[7]) / det;
  inv[8] = (m[0] * m[4] - m[1] * m[3]) / det;
  return true;
}

}  // namespace

void gradient_correction(const std::vector<Vec3>& x, const Particles& p, const StepContext& c,
                         const std::vector<std::uint8_t>& select, std::vector<Mat3>& L) {
  const auto N = static_cast<std::int64_t>(x.size());
  L.resize(x.size());
  const int d = c.config.dimension;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < N; ++i) {
    Mat3 m{};
    if (p.kind[i] == Kind::Fluid && (select.empty() || (select[i] & 1))) {
      for (std::int64_t q = c.list.begin(i); q < c.list.end(i); ++q) {
        const auto j = c.list.index[q];
        const Vec3 xij = x[i] - x[j];
        const Vec3 g = c.kernel.gradient(xij, norm(xij)) * c.volume;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) m[3 * a + b] -= g[a] * xij[b];  // ∇W ⊗ (x_j − x_i)
      }
    }
    if (!invert(m, d, L[i])) L[i] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  }
}

}  // namespace inundate::sim::isph
