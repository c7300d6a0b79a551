// clean_polygon / polygon_area: CGAL Polygon_2 checks of a footprint after OGR's MakeValid (GEOS): repeated and
// collinear consecutive vertices removed, outer ring counter-clockwise, holes clockwise, simplicity checked.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <cmath>

#include "gis_internal.hpp"

namespace inundate::geometry::gis {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using CPolygon = CGAL::Polygon_2<K>;

// Drops repeated and collinear consecutive vertices (and a closing repeat of the first); true if any went.
bool simplify_ring(Ring& ring) {
  const std::size_t before = ring.size();
  Ring out;
  for (const auto& p : ring)
    if (out.empty() || p != out.back()) out.push_back(p);
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  bool removed = true;
  while (removed && out.size() >= 3) {
    removed = false;
    for (std::size_t k = 0; k < out.size() && out.size() >= 3; ++k) {
      const auto& a = out[(k + out.size() - 1) % out.size()];
      const auto& b = out[k];
      const auto& c = out[(k + 1) % out.size()];
      if (CGAL::collinear(K::Point_2(a[0], a[1]), K::Point_2(b[0], b[1]), K::Point_2(c[0], c[1]))) {
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(k));
        removed = true;
        break;
      }
    }
  }
  ring = std::move(out);
  return ring.size() != before;
}

CPolygon to_cgal(const Ring& ring) {
  CPolygon p;
  for (const auto& v : ring) p.push_back(K::Point_2(v[0], v[1]));
  return p;
}

}  // namespace

bool clean_polygon(Polygon2& polygon, bool& changed) {
  changed = false;
  if (polygon.empty()) return false;
  Polygon2 out;
  for (std::size_t r = 0; r < polygon.size(); ++r) {
    Ring ring = polygon[r];
    const std::size_t n = ring.size();
    const bool closing = n > 1 && ring.front() == ring.back();
    if (simplify_ring(ring) && !(closing && ring.size() + 1 == n)) changed = true;
    if (ring.size() < 3) {
      if (r == 0) return false;
      changed = true;  // a degenerate hole: dropped
      continue;
    }
    CPolygon p = to_cgal(ring);
    if (!p.is_simple()) {
      if (r == 0) return false;
      changed = true;  // a self-intersecting hole is dropped rather than the building
      continue;
    }
    const bool ccw = p.orientation() == CGAL::COUNTERCLOCKWISE;
    if ((r == 0) != ccw) std::reverse(ring.begin(), ring.end());
    out.push_back(std::move(ring));
  }
  polygon = std::move(out);
  return std::abs(to_cgal(polygon[0]).area()) > 0;
}

double polygon_area(const Polygon2& polygon) {
  double a = 0;
  for (std::size_t r = 0; r < polygon.size(); ++r) {
    const double ar = std::abs(CGAL::to_double(to_cgal(polygon[r]).area()));
    a += r == 0 ? ar : -ar;
  }
  return a;
}

}  // namespace inundate::geometry::gis
