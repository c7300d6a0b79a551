#pragma once
#include <array>

namespace inundate::sim::isph {

// A symmetric 3×3 matrix (the bracket of the gradient correction and its inverse, one per particle): its upper
// triangle stored, 48 bytes instead of 72, read and written by the row-major index k = 3r + c of the full matrix
// (m[3] and m[1] are the same entry).
class SymmetricMatrix3 {
 public:
  SymmetricMatrix3() = default;
  // From the nine entries of a full row-major matrix: its upper triangle is kept.
  SymmetricMatrix3(double m00, double m01, double m02, double /*m10*/, double m11, double m12, double /*m20*/,
                   double /*m21*/, double m22)
      : s_{m00, m01, m02, m11, m12, m22} {}
  static SymmetricMatrix3 identity() { return {1, 0, 0, 0, 1, 0, 0, 0, 1}; }
  double operator[](int k) const { return s_[kSlot[k]]; }
  double& operator[](int k) { return s_[kSlot[k]]; }

 private:
  static constexpr int kSlot[9] = {0, 1, 2, 1, 3, 4, 2, 4, 5};
  std::array<double, 6> s_{};
};

}  // namespace inundate::sim::isph
