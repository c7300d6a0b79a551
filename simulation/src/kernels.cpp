#include "inundate/simulation/kernels.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace inundate::sim {

Kernel::Kernel(KernelType type, double h, int dimension) : type_(type), h_(h), dimension_(dimension) {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("Kernel: dimension must be 2 or 3");
  if (!(h > 0.0)) throw std::invalid_argument("Kernel: h must be positive");
  const double pi = std::numbers::pi;
  switch (type) {
    case KernelType::WendlandC2:  // Wendland (1995); 2D 7/(4πh²), 3D 21/(16πh³)
      sigma_ = dimension == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h);
      break;
    case KernelType::CubicSpline:  // Monaghan & Lattanzio (1985); 2D 10/(7πh²), 3D 1/(πh³)
      sigma_ = dimension == 2 ? 10.0 / (7.0 * pi * h * h) : 1.0 / (pi * h * h * h);
      break;
  }
  inv_h_ = 1.0 / h;
  sigma_over_h2_ = sigma_ / (h * h);
  wendland_gradient_ = -5.0 * sigma_over_h2_;
}

double lattice_number_density(const Kernel& kernel, double dx) {
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx));
  const int kz = kernel.dimension() == 3 ? reach : 0;
  double n = 0.0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int k = -kz; k <= kz; ++k) n += kernel.value(dx * std::sqrt(double(i * i + j * j + k * k)));
  return n;
}

}  // namespace inundate::sim
