// Kernels: normalised (∫W dV = 1), gradient consistent with the value, compact support 2h.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "inundate/simulation/kernels.hpp"

using namespace inundate::sim;

namespace {
// ∫ W dV by the radial integral, 2D: 2π∫W r dr; 3D: 4π∫W r² dr.
double radial_integral(const Kernel& k) {
  const int n = 20000;
  const double R = k.support(), dr = R / n;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    s += k.value(r) * (k.dimension() == 2 ? 2.0 * std::numbers::pi * r : 4.0 * std::numbers::pi * r * r) * dr;
  }
  return s;
}
}  // namespace

class KernelTest : public ::testing::TestWithParam<std::tuple<KernelType, int>> {};

TEST_P(KernelTest, IntegratesToOne) {
  const auto [type, dim] = GetParam();
  const Kernel k(type, 0.013, dim);
  EXPECT_NEAR(radial_integral(k), 1.0, 1e-6);
}

TEST_P(KernelTest, GradientFactorMatchesFiniteDifference) {
  const auto [type, dim] = GetParam();
  const Kernel k(type, 0.5, dim);
  for (double r = 0.05; r < 1.0; r += 0.0731) {
    const double e = 1e-6;
    const double dwdr = (k.value(r + e) - k.value(r - e)) / (2 * e);
    EXPECT_NEAR(k.gradient_factor(r) * r, dwdr, 1e-6 * std::abs(dwdr) + 1e-9) << "r=" << r;
  }
}

TEST_P(KernelTest, CompactSupport) {
  const auto [type, dim] = GetParam();
  const Kernel k(type, 0.1, dim);
  EXPECT_EQ(k.value(0.2), 0.0);
  EXPECT_EQ(k.value(0.25), 0.0);
  EXPECT_EQ(k.gradient_factor(0.2), 0.0);
  EXPECT_GT(k.value(0.199), 0.0);
  EXPECT_TRUE(std::isfinite(k.gradient_factor(0.0)));
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelTest,
                         ::testing::Combine(::testing::Values(KernelType::WendlandC2, KernelType::CubicSpline),
                                            ::testing::Values(2, 3)));

TEST(LatticeNumberDensity, CloseToOneOverCellVolume) {
  // Σ W over a lattice ≈ 1/Δx^d (the kernel integral), within the lattice error of h = 1.2 Δx.
  const double dx = 0.01;
  const Kernel k2(KernelType::WendlandC2, 1.2 * dx, 2);
  const Kernel k3(KernelType::WendlandC2, 1.2 * dx, 3);
  EXPECT_NEAR(lattice_number_density(k2, dx) * dx * dx, 1.0, 0.03);
  EXPECT_NEAR(lattice_number_density(k3, dx) * dx * dx * dx, 1.0, 0.03);
}
