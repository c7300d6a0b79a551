#include "transforms.hpp"

#include <cmath>
#include <numbers>

namespace inundate::scenarios {

namespace {

// Rotates about coordinate axis `axis` by `degrees` (right-handed).
Vec rotate_about(const Vec& p, int axis, double degrees) {
  if (degrees == 0.0) return p;
  const double radians = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(radians);
  const double s = std::sin(radians);
  const int u = (axis + 1) % 3;
  const int v = (axis + 2) % 3;
  Vec rotated = p;
  rotated[u] = c * p[u] - s * p[v];
  rotated[v] = s * p[u] + c * p[v];
  return rotated;
}

}  // namespace

Vec rotate(const Vec& point, const Vec& rotation_deg) {
  Vec p = rotate_about(point, 0, rotation_deg[0]);
  p = rotate_about(p, 1, rotation_deg[1]);
  return rotate_about(p, 2, rotation_deg[2]);
}

Vec apply_transform(const Transform& transform, const Vec& point) {
  Vec p = rotate(point, transform.rotation_deg);
  for (int axis = 0; axis < 3; ++axis) p[axis] += transform.translation[axis];
  return p;
}

Vec apply_chain(const std::vector<const Transform*>& chain, const Vec& point) {
  Vec p = point;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) p = apply_transform(**it, p);
  return p;
}

}  // namespace inundate::scenarios
