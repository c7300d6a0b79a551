#pragma once
// SPH smoothing kernels with support radius 2h, normalised per dimension (METHODS.md, "SPH basics").
#include "inundate/simulation/vec3.hpp"

namespace inundate::sim {

enum class KernelType { WendlandC2, CubicSpline };

class Kernel {
 public:
  Kernel(KernelType type, double h, int dimension);

  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  int dimension() const { return dimension_; }
  KernelType type() const { return type_; }

  // W(r). Inline: every operator calls it once per pair (out of line it took 18% of a city step). Reciprocals
  // instead of divisions: a division per pair and operator was 0.1–0.2 s of a step at 10⁶ particles.
  double value(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    if (type_ == KernelType::WendlandC2) {
      const double a = 1.0 - 0.5 * q;
      return sigma_ * a * a * a * a * (2.0 * q + 1.0);
    }
    if (q < 1.0) return sigma_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double b = 2.0 - q;
    return sigma_ * 0.25 * b * b * b;
  }
  // (1/r) dW/dr, finite at r = 0, so that ∇_i W_ij = gradient_factor(r_ij) * (x_i - x_j).
  double gradient_factor(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    if (type_ == KernelType::WendlandC2) {
      // dW/dq = -5 q (1 - q/2)^3 σ  →  (1/r) dW/dr = -5 (1 - q/2)^3 σ / h²
      const double a = 1.0 - 0.5 * q;
      return a * a * a * wendland_gradient_;
    }
    if (q < 1.0) return sigma_over_h2_ * (-3.0 + 2.25 * q);
    const double b = 2.0 - q;
    return -0.75 * sigma_over_h2_ * b * b / q;
  }
  Vec3 gradient(const Vec3& xij, double r) const { return xij * gradient_factor(r); }

 private:
  KernelType type_;
  double h_;
  int dimension_;
  double sigma_;  // normalisation constant
  double inv_h_;
  double sigma_over_h2_;   // σ/h²
  double wendland_gradient_;  // Wendland C2: −5σ/h²
};

// Σ_j W(|x_i - x_j|) over a perfect lattice of spacing dx, self included: the reference number density n0.
double lattice_number_density(const Kernel& kernel, double dx);

}  // namespace inundate::sim
