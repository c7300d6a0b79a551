// read_buildings: the features of an OGR layer → building solids in the local frame. Footprints are made valid
// by OGR's MakeValid (GEOS) and cleaned with CGAL (clean_polygon), then extruded (extrude_polygons); the
// `solid` rule triangulates the 3D faces as they are (faces_to_closed_mesh).
#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "gis_internal.hpp"

namespace inundate::geometry {
namespace {

using gis::Polygon2;
using gis::Ring;
using V3 = std::array<double, 3>;
using Face3 = std::vector<std::vector<V3>>;

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
struct FeatureDeleter {
  void operator()(OGRFeature* f) const { OGRFeature::DestroyFeature(f); }
};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "(none)" : s;
}

std::vector<V3> ring_points(const OGRLinearRing* ring) {
  std::vector<V3> pts;
  if (!ring) return pts;
  for (int k = 0; k < ring->getNumPoints(); ++k) pts.push_back({ring->getX(k), ring->getY(k), ring->getZ(k)});
  while (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
  return pts;
}

// Every polygon of a geometry (polygons, multi-polygons, surfaces, collections; curves linearised).
void collect_polygons(const OGRGeometry* g, std::vector<const OGRPolygon*>& out,
                      std::vector<std::unique_ptr<OGRGeometry>>& keep) {
  if (!g || g->IsEmpty()) return;
  const auto t = wkbFlatten(g->getGeometryType());
  if (t == wkbPolygon || t == wkbTriangle) {
    out.push_back(g->toPolygon());
  } else if (t == wkbCurvePolygon) {
    keep.emplace_back(g->getLinearGeometry());
    collect_polygons(keep.back().get(), out, keep);
  } else if (OGR_GT_IsSubClassOf(t, wkbPolyhedralSurface)) {
    const auto* s = g->toPolyhedralSurface();
    for (int k = 0; k < s->getNumGeometries(); ++k) collect_polygons(s->getGeometryRef(k), out, keep);
  } else if (OGR_GT_IsSubClassOf(t, wkbGeometryCollection)) {
    const auto* c = g->toGeometryCollection();
    for (int k = 0; k < c->getNumGeometries(); ++k) collect_polygons(c->getGeometryRef(k), out, keep);
  }
}

// CityGML (GML driver): OGR's reader gives no geometry for buildings whose lod2Solid uses xlinks or that
// consist of BuildingParts. Their lod1Solid elements are read from the file text (OGRGeometryFactory::createFromGML).
class CityGmlFallback {
 public:
  CityGmlFallback(std::string file, bool swap_xy) : file_(std::move(file)), swap_(swap_xy) {}
  std::vector<std::unique_ptr<OGRGeometry>> lod1_solids(const std::string& gml_id) {
    std::vector<std::unique_ptr<OGRGeometry>> out;
    if (!loaded_) {
      std::ifstream in(file_, std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      text_ = ss.str();
      loaded_ = true;
    }
    const std::size_t start = text_.find("gml:id=\"" + gml_id + "\"");
    if (start == std::string::npos) return out;
    const std::size_t end = text_.find("</bldg:Building>", start);
    const std::string open = "<bldg:lod1Solid>", close = "</bldg:lod1Solid>";
    for (std::size_t p = text_.find(open, start); p != std::string::npos && p < end; p = text_.find(open, p)) {
      const std::size_t q = text_.find(close, p);
      if (q == std::string::npos || q > end) break;
      const std::string inner = text_.substr(p + open.size(), q - p - open.size());
      p = q;
      std::unique_ptr<OGRGeometry> g(OGRGeometryFactory::createFromGML(inner.c_str()));
      if (!g) continue;
      if (swap_) g->swapXY();
      out.push_back(std::move(g));
    }
    return out;
  }

 private:
  std::string file_;
  bool swap_;
  bool loaded_ = false;
  std::string text_;
};

std::optional<double> numeric(const OGRFeature& f, int field) {
  if (!f.IsFieldSetAndNotNull(field)) return std::nullopt;
  const OGRFieldType t = f.GetFieldDefnRef(field)->GetType();
  if (t == OFTInteger || t == OFTInteger64 || t == OFTReal) return f.GetFieldAsDouble(field);
  const char* s = f.GetFieldAsString(field);
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s) return std::nullopt;
  while (*end == ' ') ++end;
  if (*end != '\0') return std::nullopt;
  return v;
}

Rect bbox_of(const std::vector<Polygon2>& polygons) {
  Rect r{1e300, 1e300, -1e300, -1e300};
  for (const auto& p : polygons)
    for (const auto& q : p[0]) {
      r.xmin = std::min(r.xmin, q[0]);
      r.ymin = std::min(r.ymin, q[1]);
      r.xmax = std::max(r.xmax, q[0]);
      r.ymax = std::max(r.ymax, q[1]);
    }
  return r;
}
bool overlaps(const Rect& a, const Rect& b) {
  return a.xmin <= b.xmax && b.xmin <= a.xmax && a.ymin <= b.ymax && b.ymin <= a.ymax;
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
std::string rect_text(const Rect& r) {
  return "[" + fmt(r.xmin) + ", " + fmt(r.ymin) + "] – [" + fmt(r.xmax) + ", " + fmt(r.ymax) + "]";
}


}  // namespace

BuildingsResult read_buildings(const scenarios::BuildingsNode& node, const std::string& file,
                               const LocalFrame& frame, const Rect& area,
                               const std::function<double(double, double)>& ground, const Warn& warn) {
  gis::ensure_gdal_registered();
  CPLErrorReset();
  std::unique_ptr<GDALDataset, DatasetCloser> ds(
      GDALDataset::Open(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
  if (!ds) throw CityDataError(gis::open_error(file, "an OGR vector source"));
  std::vector<std::string> layers;
  for (int k = 0; k < ds->GetLayerCount(); ++k) layers.push_back(ds->GetLayer(k)->GetName());
  OGRLayer* layer = node.layer.empty() ? (ds->GetLayerCount() > 0 ? ds->GetLayer(0) : nullptr)
                                       : ds->GetLayerByName(node.layer.c_str());
  if (!layer)
    throw CityDataError(file + ": layer '" + node.layer + "' not found; layers: " + join(layers));
  const std::string lname = layer->GetName();
  const std::string where = file + ": layer '" + lname + "'";
  if (layer->GetFeatureCount(TRUE) == 0) throw CityDataError(where + ": the layer has no features");

  OGRFeatureDefn* defn = layer->GetLayerDefn();
  std::vector<std::string> fields;
  for (int k = 0; k < defn->GetFieldCount(); ++k) fields.push_back(defn->GetFieldDefn(k)->GetNameRef());
  auto field_index = [&](const std::string& name, const std::string& role) {
    const int i = defn->GetFieldIndex(name.c_str());
    if (i < 0)
      throw CityDataError(where + ": " + role + " attribute '" + name + "' does not exist; attributes: " + join(fields));
    return i;
  };
  const bool solid_rule = node.height_rule == scenarios::HeightRule::Solid;
  const int height_field = solid_rule ? -1 : field_index(node.height_attribute, "height");
  const int id_field = node.id_attribute.empty() ? -1 : field_index(node.id_attribute, "id");
  const int filter_field = node.filter.attribute.empty() ? -1 : field_index(node.filter.attribute, "filter");

  OGRSpatialReference override_srs;
  const OGRSpatialReference* srs = layer->GetSpatialRef();
  if (!node.source_crs.empty()) {
    gis::parse_crs(node.source_crs, override_srs, where);
    srs = &override_srs;
  } else if (!srs || srs->IsEmpty()) {
    throw CityDataError(where + ": the layer stores no CRS; set source_crs");
  }
  gis::ToLocal to_local(*srs, frame, where);
  const bool gml = std::string(ds->GetDriverName()) == "GML";
  const auto& mapping = srs->GetDataAxisToSRSAxisMapping();
  CityGmlFallback fallback(file, srs->EPSGTreatsAsLatLong() && mapping.size() >= 2 && mapping[0] == 2);
  const int gml_id_field = defn->GetFieldIndex("gml_id");

  BuildingsResult result;
  int inside = 0, outside = 0;  // features whose footprint overlaps `area`, and those that do not
  Rect extent{1e300, 1e300, -1e300, -1e300};  // of every footprint read, local frame
  layer->ResetReading();
  for (std::unique_ptr<OGRFeature, FeatureDeleter> f(layer->GetNextFeature()); f; f.reset(layer->GetNextFeature())) {
    ++result.read;
    Building b;
    b.id = id_field >= 0 ? f->GetFieldAsString(id_field) : std::to_string(f->GetFID());
    const std::string what = where + ": feature '" + b.id + "'";
    for (int k = 0; k < defn->GetFieldCount(); ++k)
      if (f->IsFieldSetAndNotNull(k)) b.attributes[fields[k]] = f->GetFieldAsString(k);
    auto skip = [&](const std::string& why) {
      warn(what + ": skipped: " + why);
      ++result.skipped;
    };
    if (filter_field >= 0) {
      const std::string v = f->IsFieldSetAndNotNull(filter_field) ? f->GetFieldAsString(filter_field) : "";
      if (std::find(node.filter.values.begin(), node.filter.values.end(), v) == node.filter.values.end()) {
        ++result.filtered;
        continue;
      }
    }

    const OGRGeometry* geom = f->GetGeometryRef();
    std::vector<std::unique_ptr<OGRGeometry>> keep;
    if ((!geom || geom->IsEmpty()) && solid_rule && gml && gml_id_field >= 0) {
      auto solids = fallback.lod1_solids(f->GetFieldAsString(gml_id_field));
      if (!solids.empty()) {
        auto* c = new OGRGeometryCollection;
        for (auto& s : solids) c->addGeometryDirectly(s.release());
        keep.emplace_back(c);
        geom = c;
        warn(what + ": OGR gave no geometry (CityGML lod2Solid xlinks or BuildingParts); using its " +
             std::to_string(c->getNumGeometries()) + " lod1Solid(s) from the file");
      }
    }
    if (!geom || geom->IsEmpty()) {
      skip("no geometry");
      continue;
    }

    std::vector<Polygon2> footprint;
    bool repaired = false;
    if (solid_rule) {
      std::vector<const OGRPolygon*> polys;
      collect_polygons(geom, polys, keep);
      std::vector<Face3> faces;
      std::vector<V3> all;
      for (const OGRPolygon* p : polys) {
        Face3 face{ring_points(p->getExteriorRing())};
        for (int k = 0; k < p->getNumInteriorRings(); ++k) face.push_back(ring_points(p->getInteriorRing(k)));
        for (auto& r : face) {
          to_local.apply(r);
          all.insert(all.end(), r.begin(), r.end());
        }
        faces.push_back(std::move(face));
      }
      if (!geom->Is3D()) {
        skip("the `solid` height rule needs 3D geometry (PolyhedralSurface, TIN, 3D multipolygon)");
        continue;
      }
      const std::size_t border = gis::faces_to_closed_mesh(faces, b.solid);
      if (border > 0 || b.solid.triangles.empty()) {
        skip("its 3D surface is not closed (" + std::to_string(border) + " border edges)");
        continue;
      }
      // Footprint: the union (GEOS) of the downward-facing triangles projected to the plane.
      OGRMultiPolygon bottoms;
      b.ground = std::numeric_limits<double>::infinity();
      b.roof = -b.ground;
      for (const auto& v : b.solid.vertices) {
        b.ground = std::min(b.ground, v[2]);
        b.roof = std::max(b.roof, v[2]);
      }
      for (const auto& t : b.solid.triangles) {
        const auto &p = b.solid.vertices[t[0]], &q = b.solid.vertices[t[1]], &r = b.solid.vertices[t[2]];
        const double nz = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
        if (nz >= 0) continue;  // only faces looking down (clockwise seen from above)
        OGRLinearRing ring;
        for (const auto* v : {&p, &r, &q, &p}) ring.addPoint((*v)[0], (*v)[1]);
        OGRPolygon tri;
        tri.addRing(&ring);
        bottoms.addGeometry(&tri);
      }
      std::unique_ptr<OGRGeometry> outline;
      if (!bottoms.IsEmpty()) outline.reset(bottoms.UnionCascaded());
      if (!outline || outline->IsEmpty()) {
        OGRMultiPoint pts;
        for (const auto& v : b.solid.vertices) {
          OGRPoint pt(v[0], v[1]);
          pts.addGeometry(&pt);
        }
        outline.reset(pts.ConvexHull());
        warn(what + ": no downward faces to take the footprint from; using the convex hull of the solid");
      }
      std::vector<const OGRPolygon*> op;
      collect_polygons(outline.get(), op, keep);
      for (const OGRPolygon* p : op) {
        Polygon2 poly;
        for (int k = -1; k < p->getNumInteriorRings(); ++k) {
          const auto pts = ring_points(k < 0 ? p->getExteriorRing() : p->getInteriorRing(k));
          Ring r;
          for (const auto& v : pts) r.push_back({v[0], v[1]});
          poly.push_back(std::move(r));
        }
        bool changed = false;
        if (gis::clean_polygon(poly, changed)) footprint.push_back(std::move(poly));
      }
      keep.emplace_back(outline.release());
      if (footprint.empty()) {
        skip("its solid has no footprint with an area");
        continue;
      }
    } else {
      std::unique_ptr<OGRGeometry> g2(geom->clone());
      g2->flattenTo2D();
      CPLPushErrorHandler(CPLQuietErrorHandler);  // GEOS reports the self-intersection; we warn below
      const bool valid_as_read = g2->IsValid();
      CPLPopErrorHandler();
      if (!valid_as_read) {
        std::unique_ptr<OGRGeometry> valid(g2->MakeValid());
        if (!valid || valid->IsEmpty()) {
          skip("its footprint is invalid and MakeValid cannot repair it");
          continue;
        }
        g2 = std::move(valid);
        repaired = true;
      }
      std::vector<const OGRPolygon*> polys;
      collect_polygons(g2.get(), polys, keep);
      bool dropped = false;
      for (const OGRPolygon* p : polys) {
        Polygon2 poly;
        for (int k = -1; k < p->getNumInteriorRings(); ++k) {
          auto pts = ring_points(k < 0 ? p->getExteriorRing() : p->getInteriorRing(k));
          to_local.apply(pts);
          Ring r;
          for (const auto& v : pts) r.push_back({v[0], v[1]});
          poly.push_back(std::move(r));
        }
        bool changed = false;
        if (gis::clean_polygon(poly, changed)) {
          footprint.push_back(std::move(poly));
          repaired = repaired || changed;
        } else {
          dropped = true;
        }
      }
      if (footprint.empty()) {
        skip("its footprint cannot be repaired into a simple polygon with an area");
        continue;
      }
      if (dropped) {
        repaired = true;
        warn(what + ": dropped degenerate parts of its footprint");
      }
      keep.emplace_back(g2.release());
    }

    // Filters on the footprint: the area, the node's bbox, min_area.
    const Rect box = bbox_of(footprint);
    extent = {std::min(extent.xmin, box.xmin), std::min(extent.ymin, box.ymin), std::max(extent.xmax, box.xmax),
              std::max(extent.ymax, box.ymax)};
    ++(overlaps(box, area) ? inside : outside);
    double farea = 0;
    for (const auto& p : footprint) farea += gis::polygon_area(p);
    const auto& fb = node.filter.bbox;
    if (!overlaps(box, area) || (fb && !overlaps(box, Rect{(*fb)[0], (*fb)[1], (*fb)[2], (*fb)[3]})) ||
        farea < node.filter.min_area) {
      ++result.filtered;
      continue;
    }

    if (!solid_rule) {
      const auto value = numeric(*f, height_field);
      const char* expected = node.height_rule == scenarios::HeightRule::Storeys     ? "a storey count > 0"
                             : node.height_rule == scenarios::HeightRule::RoofElevation ? "a roof elevation (m)"
                                                                                       : "a height (m) > 0";
      auto bad = [&](const std::string& why) {
        if (node.bad_height == scenarios::BadHeight::Error) throw CityDataError(what + ": " + why);
        skip(why);
      };
      if (!value || !std::isfinite(*value)) {
        bad("attribute '" + node.height_attribute + "' is missing or not a number ('" +
            (f->IsFieldSetAndNotNull(height_field) ? std::string(f->GetFieldAsString(height_field)) : "") +
            "'); expected " + expected);
        continue;
      }
      if (node.height_rule != scenarios::HeightRule::RoofElevation && *value <= 0) {
        bad("height attribute '" + node.height_attribute + "' = " + f->GetFieldAsString(height_field) +
            " is not positive; expected " + expected);
        continue;
      }
      // Ground: the lowest terrain under the footprint's vertices and its cap triangles' centroids.
      double g = std::numeric_limits<double>::infinity();
      auto probe = [&](double x, double y) {
        const double z = ground(x, y);
        if (!std::isfinite(z)) {
          std::ostringstream s;
          s.precision(10);
          s << what << ": the terrain does not cover the building (no ground at local (" << x << ", " << y << "))";
          throw CityDataError(s.str());
        }
        g = std::min(g, z);
      };
      for (const auto& p : footprint) {
        for (const auto& r : p)
          for (const auto& v : r) probe(v[0], v[1]);
        std::vector<std::array<double, 2>> flat;
        for (const auto& r : p) flat.insert(flat.end(), r.begin(), r.end());
        const auto tris = gis::triangulate_rings(p);
        const std::size_t step = std::max<std::size_t>(1, tris.size() / 8);
        for (std::size_t k = 0; k < tris.size(); k += step) {
          const auto &a = flat[tris[k][0]], &c = flat[tris[k][1]], &d = flat[tris[k][2]];
          probe((a[0] + c[0] + d[0]) / 3, (a[1] + c[1] + d[1]) / 3);
        }
      }
      b.ground = g;
      switch (node.height_rule) {
        case scenarios::HeightRule::Storeys: b.roof = g + *value * node.storey_height; break;
        case scenarios::HeightRule::RoofElevation: b.roof = *value; break;
        default: b.roof = g + *value; break;
      }
      if (!(b.roof > b.ground)) {
        std::ostringstream s;
        s << "roof elevation " << *value << " is not above the ground " << g;
        bad(s.str());
        continue;
      }
      gis::extrude_polygons(footprint, b.ground, b.roof, b.solid);
    }

    // Footprint rings: outer rings first, then the holes.
    for (const auto& p : footprint) b.footprint.push_back(p[0]);
    for (const auto& p : footprint)
      for (std::size_t k = 1; k < p.size(); ++k) b.footprint.push_back(p[k]);
    if (repaired) {
      ++result.repaired;
      warn(what + ": footprint repaired (self-intersections, repeated or collinear vertices)");
    }
    result.buildings.push_back(std::move(b));
  }
  if (inside == 0 && outside > 0) {
    // Nothing to build from: almost always a wrong CRS, origin or domain rather than data really elsewhere.
    throw CityDataError(where + ": no footprint lies in the area read, local " + rect_text(area) +
                        " (the domain plus a margin, within any clip region); the " + std::to_string(outside) +
                        " footprint(s) read span local " + rect_text(extent) +
                        "; check source_crs, the scenario's crs and origin, and the domain");
  }
  return result;
}

}  // namespace inundate::geometry
