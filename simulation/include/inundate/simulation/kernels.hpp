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

  // W(r)
  double value(double r) const;
  // (1/r) dW/dr, finite at r = 0, so that ∇_i W_ij = gradient_factor(r_ij) * (x_i - x_j).
  double gradient_factor(double r) const;
  Vec3 gradient(const Vec3& xij, double r) const { return xij * gradient_factor(r); }

 private:
  KernelType type_;
  double h_;
  int dimension_;
  double sigma_;  // normalisation constant
};

// Σ_j W(|x_i - x_j|) over a perfect lattice of spacing dx, self included: the reference number density n0.
double lattice_number_density(const Kernel& kernel, double dx);

}  // namespace inundate::sim
