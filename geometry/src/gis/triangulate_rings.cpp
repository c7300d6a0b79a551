// triangulate_rings: CGAL constrained Delaunay triangulation of a polygon with holes; faces are kept by
// their nesting level (odd = inside), as in CGAL's polygon-triangulation example.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <limits>
#include <list>

#include "gis_internal.hpp"

namespace inundate::geometry::gis {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int nesting = -1;
  bool inside() const { return nesting % 2 == 1; }
};
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
struct Index {
  std::uint32_t i = kNone;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<Index, K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

void mark(CDT& cdt, CDT::Face_handle start, int level, std::list<CDT::Edge>& border) {
  if (start->info().nesting != -1) return;
  std::list<CDT::Face_handle> queue{start};
  while (!queue.empty()) {
    auto f = queue.front();
    queue.pop_front();
    if (f->info().nesting != -1) continue;
    f->info().nesting = level;
    for (int i = 0; i < 3; ++i) {
      CDT::Edge e(f, i);
      auto n = f->neighbor(i);
      if (n->info().nesting != -1) continue;
      if (cdt.is_constrained(e)) border.push_back(e);
      else queue.push_back(n);
    }
  }
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> triangulate_rings(const std::vector<Ring>& rings) {
  CDT cdt;
  std::uint32_t index = 0;
  for (const auto& ring : rings) {
    if (ring.size() < 3) {
      index += static_cast<std::uint32_t>(ring.size());
      continue;
    }
    std::vector<CDT::Vertex_handle> vh;
    for (const auto& p : ring) {
      auto v = cdt.insert(K::Point_2(p[0], p[1]));
      if (v->info().i == kNone) v->info().i = index;  // a repeated point keeps its first index
      vh.push_back(v);
      ++index;
    }
    for (std::size_t k = 0; k < vh.size(); ++k) {
      auto a = vh[k], b = vh[(k + 1) % vh.size()];
      if (a != b) cdt.insert_constraint(a, b);
    }
  }
  for (auto f : cdt.all_face_handles()) f->info().nesting = -1;
  std::list<CDT::Edge> border;
  mark(cdt, cdt.infinite_face(), 0, border);
  while (!border.empty()) {
    CDT::Edge e = border.front();
    border.pop_front();
    auto n = e.first->neighbor(e.second);
    if (n->info().nesting == -1) mark(cdt, n, e.first->info().nesting + 1, border);
  }
  std::vector<std::array<std::uint32_t, 3>> out;
  for (auto f : cdt.finite_face_handles()) {
    if (!f->info().inside()) continue;
    std::array<std::uint32_t, 3> t{f->vertex(0)->info().i, f->vertex(1)->info().i, f->vertex(2)->info().i};
    if (t[0] == kNone || t[1] == kNone || t[2] == kNone) continue;  // a constraint crossing (not expected)
    out.push_back(t);  // CGAL faces are counter-clockwise
  }
  return out;
}

}  // namespace inundate::geometry::gis
