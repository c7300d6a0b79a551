#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "steps.hpp"

namespace inundate::sim::isph {
namespace {

// L = M⁻¹ for the symmetric d×d block of m (M = Σ_j V ∇W_ij ⊗ (x_j − x_i) is symmetric for radial kernels),
// with M's eigenvalues held at or above `floor`: a half-space support has eigenvalues near 1 and 1/2, which
// are corrected exactly; sparser supports (spray, a particle in a corner) would otherwise be amplified
// without bound, and an amplified wall push reverses a particle's normal velocity with a gain above one.
Mat3 bounded_inverse(const Mat3& m, int d, double floor) {
  Mat3 inv{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c) a(r, c) = 0.5 * (m[3 * r + c] + m[3 * c + r]);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(a);
  Eigen::Vector3d lambda = es.eigenvalues();
  for (int k = 0; k < 3; ++k) lambda[k] = 1.0 / std::max(lambda[k], floor);
  const Eigen::Matrix3d l = es.eigenvectors() * lambda.asDiagonal() * es.eigenvectors().transpose();
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c) inv[3 * r + c] = l(r, c);
  return inv;
}

}  // namespace

void gradient_correction(const std::vector<Vec3>& x, const Particles& p, const StepContext& c,
                         const std::vector<std::uint8_t>& select, std::vector<Mat3>& L) {
  const auto N = static_cast<std::int64_t>(x.size());
  L.resize(x.size());
  const int d = c.config.dimension;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < N; ++i) {
    if (!(p.kind[i] == Kind::Fluid && (select.empty() || (select[i] & 1)))) {
      L[i] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
      continue;
    }
    Mat3 m{};
    for (std::int64_t q = c.list.begin(i); q < c.list.end(i); ++q) {
      const auto j = c.list.index[q];
      const Vec3 xij = x[i] - x[j];
      const Vec3 g = c.kernel.gradient(xij, norm(xij)) * c.volume;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) m[3 * a + b] -= g[a] * xij[b];  // ∇W ⊗ (x_j − x_i)
    }
    L[i] = bounded_inverse(m, d, 0.4);
  }
}

}  // namespace inundate::sim::isph
