#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "steps.hpp"

namespace inundate::sim::isph {

// L = M⁻¹ for the symmetric d×d block of m (M = Σ_j V ∇W_ij ⊗ (x_j − x_i) is symmetric for radial kernels),
// with M's eigenvalues held at or above `floor`: a half-space support has eigenvalues near 1 and 1/2, which
// are corrected exactly; sparser supports (spray, a particle in a corner) would otherwise be amplified
// without bound, and an amplified wall push reverses a particle's normal velocity with a gain above one.
// Most supports are full or half-spaces, whose eigenvalues are all above the floor: then L is M⁻¹ itself, taken
// from the cofactors (exact to rounding), and only the rest pay for the eigen-decomposition (at 10⁶ particles it
// was most of this pass's cost).
Mat3 bounded_inverse(const Mat3& m, int d, double floor) {
  Mat3 inv = Mat3::identity();
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c) a(r, c) = 0.5 * (m[3 * r + c] + m[3 * c + r]);
  // Every eigenvalue of M above the floor ⇔ M − floor·I positive definite ⇔ its leading minors are positive.
  const Eigen::Matrix3d b = a - floor * Eigen::Matrix3d::Identity();
  const double minor1 = b(0, 0), minor2 = b(0, 0) * b(1, 1) - b(0, 1) * b(1, 0);
  if (d == 2 && minor1 > 0.0 && minor2 > 0.0) {
    const double det = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
    inv[0] = a(1, 1) / det;
    inv[1] = -a(0, 1) / det;  // = inv[3]
    inv[4] = a(0, 0) / det;
    return inv;
  }
  if (d == 3 && minor1 > 0.0 && minor2 > 0.0 && b.determinant() > 0.0) {
    const Eigen::Matrix3d l = a.inverse();  // cofactors for a fixed-size 3×3
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c) inv[3 * r + c] = l(r, c);  // the upper triangle (Mat3 is symmetric)
    return inv;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(a);
  Eigen::Vector3d lambda = es.eigenvalues();
  for (int k = 0; k < 3; ++k) lambda[k] = 1.0 / std::max(lambda[k], floor);
  const Eigen::Matrix3d l = es.eigenvectors() * lambda.asDiagonal() * es.eigenvectors().transpose();
  for (int r = 0; r < d; ++r)
    for (int c = r; c < d; ++c) inv[3 * r + c] = l(r, c);
  return inv;
}

void correction_matrices(const Particles& p, const StepContext& c, const std::vector<std::uint8_t>& select,
                         const std::vector<std::uint8_t>& surface, std::span<Mat3> L) {
  const auto N = static_cast<std::int64_t>(p.size());
  const int d = c.config.dimension;
  const bool hydrostatic = c.config.hydrostatic_surface;
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < N; ++i) {
    if (!(p.kind[i] == Kind::Fluid && (select.empty() || (select[i] & 1)))) {
      L[i] = Mat3::identity();
      continue;
    }
    const Vec3 xi = p.position[i];
    CorrectionBracket bracket;
    for (const std::uint32_t j : c.list.row(i)) {
      if (omitted_from_correction(p, surface, c, static_cast<std::size_t>(i), j)) continue;
      const Vec3 xij = xi - p.position[j];
      bracket.add(xij, c.kernel.gradient_factor(norm(xij)), c.volume, d == 3);
    }
    L[i] = bounded_inverse(bracket.matrix(), d, correction_floor(surface, hydrostatic, static_cast<std::size_t>(i)));
  }
}

}  // namespace inundate::sim::isph
