#include "inundate/tools/building_impacts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "inundate/simulation/fields/max_fields.hpp"

namespace inundate::tools {

const std::vector<std::string>& impact_columns() {
  static const std::vector<std::string> columns{"building", "body", "fx", "fy", "fz", "impulse"};
  return columns;
}

BuildingLocator::BuildingLocator(const std::vector<geometry::BuildingRecord>& buildings, double tolerance)
    : buildings_(&buildings), tolerance_(tolerance) {
  for (const auto& b : buildings) {
    Box box{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const auto& ring : b.footprint)
      for (const auto& v : ring) {
        box.x0 = std::min(box.x0, v[0] - tolerance);
        box.y0 = std::min(box.y0, v[1] - tolerance);
        box.x1 = std::max(box.x1, v[0] + tolerance);
        box.y1 = std::max(box.y1, v[1] + tolerance);
      }
    bounds_.push_back(box);
  }
}

int BuildingLocator::building_at(const sim::Vec3& point, const sim::Vec3& normal) const {
  if (empty()) return -1;
  int best = -1;
  double nearest = tolerance_;
  for (std::size_t k = 0; k < buildings_->size(); ++k) {
    const Box& box = bounds_[k];
    if (point.x < box.x0 || point.x > box.x1 || point.y < box.y0 || point.y > box.y1) continue;
    const geometry::BuildingRecord& b = (*buildings_)[k];
    if (point.z < b.ground - tolerance_ || point.z > b.roof + tolerance_) continue;
    if (normal.z > 0.7 && point.z < b.ground + tolerance_) continue;  // the ground
    const double d = sim::fields::footprint_distance(b.footprint, point.x, point.y);
    if (d <= nearest) {
      nearest = d;
      best = static_cast<int>(k);
      if (d == 0.0) break;
    }
  }
  return best;
}

std::vector<BuildingImpact> building_impacts(const sim::BodySystem& bodies, const BuildingLocator& locator, double dt) {
  std::vector<BuildingImpact> out;
  if (locator.empty() || dt <= 0.0) return out;
  const auto& contacts = bodies.contacts();
  const auto& normal = bodies.contact_normal_impulses();
  const auto& tangent = bodies.contact_tangent_impulses();
  std::map<std::pair<int, int>, sim::Vec3> impulse;  // on the body, per (building, body)
  for (std::size_t k = 0; k < contacts.size() && k < normal.size(); ++k) {
    const sim::Contact& c = contacts[k];
    if (!sim::is_static(c.b)) continue;
    const sim::Vec3 j = c.normal * normal[k] + (k < tangent.size() ? tangent[k] : sim::Vec3{});
    if (j.x == 0.0 && j.y == 0.0 && j.z == 0.0) continue;
    const int building = locator.building_at(c.point, c.normal);
    if (building < 0) continue;
    impulse[{building, c.a}] += j;
  }
  for (const auto& [key, j] : impulse) out.push_back({key.first, key.second, j * (-1.0 / dt), sim::norm(j)});
  return out;
}

}  // namespace inundate::tools
