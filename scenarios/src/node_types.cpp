#include "node_types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fields.hpp"
#include "settings_sections.hpp"
#include "open_boundary_nodes.hpp"
#include "wave_maker_node.hpp"

namespace inundate::scenarios {

namespace {

const char* const kAxisNames[] = {"x", "y", "z"};

std::vector<std::string> face_names(int dimension) {
  std::vector<std::string> names{"xmin", "xmax", "ymin", "ymax"};
  if (dimension == 3) names.insert(names.end(), {"zmin", "zmax"});
  return names;
}

// The element of min or max to blame: the one an override set, if any, so the message names the --set.
Value min_max_culprit(const MapView& map, std::size_t axis) {
  const Value min = map.find("min")->element(axis);
  return min.where().override_path.empty() ? map.find("max")->element(axis) : min;
}

// `axes`: 0 = the scenario's dimension (vectors); 2 for horizontal (x, y) points.
void check_min_below_max(const MapView& map, const Vec& min, const Vec& max, int axes = 0) {
  for (int axis = 0; axis < (axes == 0 ? map.value().dimension() : axes); ++axis) {
    if (min[axis] < max[axis]) continue;
    min_max_culprit(map, axis).fail(std::string("min ") + kAxisNames[axis] + " (" + format_number(min[axis]) +
                                    ") is not below max " + kAxisNames[axis] + " (" + format_number(max[axis]) +
                                    "); expected min < max in every component");
  }
}

std::vector<Vec> box_corners(const Vec& min, const Vec& max, int dimension) {
  std::vector<Vec> corners;
  const int count = 1 << dimension;
  for (int corner = 0; corner < count; ++corner) {
    Vec point{0, 0, 0};
    for (int axis = 0; axis < dimension; ++axis) point[axis] = (corner >> axis & 1) ? max[axis] : min[axis];
    corners.push_back(point);
  }
  return corners;
}

std::string read_face_name(const Value& value, const std::vector<std::string>& allowed) {
  const std::string face = read_string(value);
  if (std::find(allowed.begin(), allowed.end(), face) != allowed.end()) return face;
  if (value.dimension() == 2 && (face == "zmin" || face == "zmax")) {
    value.fail("face '" + face + "' does not exist in 2D; expected one of " + join(allowed));
  }
  value.fail("unknown face '" + face + "'; " + did_you_mean_or_list(face, allowed, "expected one of"));
}

std::vector<std::string> read_faces(const Value& list) {
  if (list.is_null()) return {};
  if (!list.is_list()) list.fail("expected a list of face names (xmin, xmax, ...), got " + list.describe());
  const std::vector<std::string> allowed = face_names(list.dimension());
  std::vector<std::string> faces;
  for (const Value& element : list.elements()) {
    const std::string face = read_face_name(element, allowed);
    if (std::find(faces.begin(), faces.end(), face) != faces.end()) {
      element.fail("face '" + face + "' is listed twice; expected each face once");
    }
    faces.push_back(face);
  }
  return faces;
}

void emit_strings(YAML::Emitter& out, const std::vector<std::string>& strings) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const std::string& text : strings) out << text;
  out << YAML::EndSeq;
}

Field<BoxNode> open_faces_field() {
  Field<BoxNode> field;
  field.shape = {"open_faces", Shape::List, false, "a list of faces: xmin xmax ymin ymax (zmin zmax in 3D)"};
  field.read = [](const Value& value, BoxNode& box) { box.open_faces = read_faces(value); };
  field.write = [](YAML::Emitter& out, const BoxNode& box, int) { emit_strings(out, box.open_faces); };
  field.written_if = [](const BoxNode& box) { return box.hollow; };
  return field;
}

void check_box(const MapView& map, const BoxNode& box) {
  check_min_below_max(map, box.min, box.max);
  if (!box.hollow && !box.open_faces.empty()) {
    map.find("open_faces")->fail("open_faces applies only to hollow boxes (tanks); expected hollow: true, or no "
                                 "open_faces");
  }
}

const Section<BoxNode>& box_section() {
  static const Section<BoxNode> section("in a box node",
                                        {
                                            vector_field("min", &BoxNode::min, zeros, Need::Required),
                                            vector_field("max", &BoxNode::max, zeros, Need::Required),
                                            bool_field("hollow", &BoxNode::hollow),
                                            open_faces_field(),
                                        },
                                        check_box);
  return section;
}

std::vector<std::array<double, 2>> read_vertices(const Value& list) {
  if (!list.is_list() || list.size() < 3) {
    list.fail("expected a list of at least 3 vertices [[x, y], ...], got " + list.describe());
  }
  std::vector<std::array<double, 2>> vertices;
  for (const Value& element : list.elements()) {
    const Vec vertex = read_vector(element, 2, "a vertex [x, y]");
    vertices.push_back({vertex[0], vertex[1]});
  }
  return vertices;
}

double signed_area(const std::vector<std::array<double, 2>>& vertices) {
  double twice_area = 0.0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const auto& a = vertices[i];
    const auto& b = vertices[(i + 1) % vertices.size()];
    twice_area += a[0] * b[1] - b[0] * a[1];
  }
  return 0.5 * twice_area;
}

// Degenerate: no area compared with the square of the polygon's size (round-off aside).
bool is_degenerate(const std::vector<std::array<double, 2>>& vertices) {
  double size = 0.0;
  for (const auto& vertex : vertices) {
    for (int axis = 0; axis < 2; ++axis) size = std::max(size, std::abs(vertex[axis] - vertices[0][axis]));
  }
  return std::abs(signed_area(vertices)) <= 1e-12 * size * size || size == 0.0;
}

void check_polygon(const MapView& map, const PolygonNode& polygon) {
  if (!is_degenerate(polygon.vertices)) return;
  map.find("vertices")->fail("the polygon has no area (its vertices are repeated or on one line); expected at least 3 "
                             "vertices enclosing an area");
}

Field<PolygonNode> vertices_field() {
  Field<PolygonNode> field;
  field.shape = {"vertices", Shape::List, true, "a list of at least 3 vertices [[x, y], ...]"};
  field.read = [](const Value& value, PolygonNode& polygon) { polygon.vertices = read_vertices(value); };
  field.write = [](YAML::Emitter& out, const PolygonNode& polygon, int) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& vertex : polygon.vertices) emit_vector(out, Vec{vertex[0], vertex[1], 0.0}, 2);
    out << YAML::EndSeq;
  };
  return field;
}

const Section<PolygonNode>& polygon_section() {
  static const Section<PolygonNode> section("in a polygon node", {vertices_field()}, check_polygon);
  return section;
}

void check_water(const MapView& map, const WaterNode& water) { check_min_below_max(map, water.min, water.max); }

const Section<WaterNode>& water_section() {
  static const Section<WaterNode> section("in a water node",
                                          {
                                              vector_field("min", &WaterNode::min, zeros, Need::Required),
                                              vector_field("max", &WaterNode::max, zeros, Need::Required),
                                              vector_field("velocity", &WaterNode::velocity, zeros),
                                          },
                                          check_water);
  return section;
}

// ---- City node types.

std::vector<Vec> no_extent(const SceneNode&, int) { return {}; }

Vec as_vec(const std::optional<Point2>& point) { return point ? Vec{(*point)[0], (*point)[1], 0.0} : Vec{0, 0, 0}; }

Field<Region> region_polygon_field() {
  Field<Region> field;
  field.shape = {"polygon", Shape::List, false, "a list of at least 3 vertices [[x, y], ...]"};
  field.read = [](const Value& value, Region& region) { region.polygon = read_vertices(value); };
  field.write = [](YAML::Emitter& out, const Region& region, int) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& vertex : region.polygon) emit_point2(out, vertex);
    out << YAML::EndSeq;
  };
  field.written_if = [](const Region& region) { return !region.polygon.empty(); };
  return field;
}

void check_region(const MapView& map, const Region& region) {
  const bool box = region.min || region.max;
  if (box && !region.polygon.empty()) {
    map.find("polygon")->fail("a region is either a box (min, max) or a polygon, not both; expected min and max, or "
                              "polygon");
  }
  if (region.min && !region.max) map.require("max", "a list of 2 numbers [x, y] (with min)");
  if (region.max && !region.min) map.require("min", "a list of 2 numbers [x, y] (with max)");
  if (region.min && region.max) check_min_below_max(map, as_vec(region.min), as_vec(region.max), 2);
  if (!region.polygon.empty() && is_degenerate(region.polygon)) {
    map.find("polygon")->fail("the polygon has no area (its vertices are repeated or on one line); expected at least "
                              "3 vertices enclosing an area");
  }
}

// Horizontal, in local (x, y) of the 3D frame, also in 2D scenarios.
const Section<Region>& region_section() {
  static const Section<Region> section("in region",
                                       {
                                           optional_point2_field("min", &Region::min, "x, y"),
                                           optional_point2_field("max", &Region::max, "x, y"),
                                           region_polygon_field(),
                                       },
                                       check_region);
  return section;
}

Field<DomainNode> walls_field() {
  Field<DomainNode> field;
  field.shape = {"walls", Shape::List, false,
                 "a list of faces: xmin xmax ymin ymax (zmin zmax in 3D); [] for none"};
  field.read = [](const Value& value, DomainNode& domain) { domain.walls = read_faces(value); };
  field.set_default = [](DomainNode& domain, int dimension) {
    domain.walls = face_names(dimension);
    domain.walls.pop_back();  // every face but the top: ymax in 2D, zmax in 3D
  };
  field.write = [](YAML::Emitter& out, const DomainNode& domain, int) { emit_strings(out, domain.walls); };
  return field;
}

void check_domain(const MapView& map, const DomainNode& domain) { check_min_below_max(map, domain.min, domain.max); }

const Section<DomainNode>& domain_section() {
  static const Section<DomainNode> section("in a domain node",
                                           {
                                               vector_field("min", &DomainNode::min, zeros, Need::Required),
                                               vector_field("max", &DomainNode::max, zeros, Need::Required),
                                               walls_field(),
                                           },
                                           check_domain);
  return section;
}

Choices<TerrainSource> terrain_sources() {
  return {{"raster", TerrainSource::Raster}, {"plane", TerrainSource::Plane}, {"slope", TerrainSource::Slope}};
}

Choices<Sampling> samplings() { return {{"bilinear", Sampling::Bilinear}, {"nearest", Sampling::Nearest}}; }

void check_terrain(const MapView& map, const TerrainNode& terrain) {
  const std::string source = choice_name(terrain_sources(), terrain.source);
  if (terrain.source == TerrainSource::Raster) {
    map.require("file", "a file path (any GDAL raster), required with source: raster");
  } else if (const auto file = map.find("file")) {
    file->fail("file applies only to source: raster; expected no file with source: " + source);
  }
  if (terrain.source != TerrainSource::Slope) {
    if (const auto gradient = map.find("gradient")) {
      gradient->fail("gradient applies only to source: slope; expected no gradient with source: " + source);
    }
  }
}

const Section<TerrainNode>& terrain_section() {
  using T = TerrainNode;
  static const Section<T> section(
      "in a terrain node",
      {
          choice_field("source", &T::source, terrain_sources()),
          written_when(file_field("file", &T::file, "any GDAL raster"),
                       std::function<bool(const T&)>([](const T& t) { return t.source == TerrainSource::Raster; })),
          string_field("source_crs", &T::source_crs),
          integer_field("band", &T::band, Range::at_least(1)),
          choice_field("sampling", &T::sampling, samplings()),
          bool_field("fill_nodata", &T::fill_nodata),
          number_field("vertical_offset", &T::vertical_offset, Range::any()),
          number_field("elevation", &T::elevation, Range::any()),
          point2_field("at", &T::at, "x, y"),
          written_when(point2_field("gradient", &T::gradient, "dz/dx, dz/dy"),
                       std::function<bool(const T&)>([](const T& t) { return t.source == TerrainSource::Slope; })),
          number_field("bottom", &T::bottom, Range::non_negative()),
      },
      check_terrain);
  return section;
}

// The ground is placed by its own coordinates: a rotation would turn the city under the scene.
void check_no_rotation(const MapView& map, const SceneNode& node) {
  const Vec& rotation = node.transform.rotation_deg;
  if (rotation[0] == 0.0 && rotation[1] == 0.0 && rotation[2] == 0.0) return;
  const Value transform = *map.find("transform");
  const Value value(lookup(transform.node(), "rotation"), transform.child_path("rotation"), transform.where(),
                    transform.context());
  value.fail("terrain nodes take no rotation (the ground is placed by its coordinates); expected rotation 0, or no "
             "rotation key");
}

Field<VectorFilter> filter_values_field() {
  Field<VectorFilter> field;
  field.shape = {"values", Shape::List, false, "a list of strings or numbers (compared as text)"};
  field.read = [](const Value& list, VectorFilter& filter) {
    if (!list.is_list()) list.fail("expected a list of strings or numbers, got " + list.describe());
    filter.values.clear();
    for (const Value& element : list.elements()) {
      if (!element.is_scalar()) element.fail("expected a string or a number, got " + element.describe());
      filter.values.push_back(element.scalar());
    }
  };
  field.write = [](YAML::Emitter& out, const VectorFilter& filter, int) { emit_strings(out, filter.values); };
  field.written_if = [](const VectorFilter& filter) { return !filter.attribute.empty(); };
  return field;
}

Field<VectorFilter> bbox_field() {
  Field<VectorFilter> field;
  field.shape = {"bbox", Shape::Vector, false, "a list of 4 numbers [xmin, ymin, xmax, ymax]", nullptr,
                 [](int) { return std::vector<double>(4, 0.0); }};
  field.read = [](const Value& value, VectorFilter& filter) {
    const std::string expected = "a list of 4 numbers [xmin, ymin, xmax, ymax]";
    if (!value.is_list() || value.size() != 4) value.fail("expected " + expected + ", got " + value.describe());
    std::array<double, 4> box{};
    for (std::size_t i = 0; i < 4; ++i) box[i] = read_number(value.element(i));
    for (std::size_t axis = 0; axis < 2; ++axis) {
      if (box[axis] < box[axis + 2]) continue;
      value.element(axis + 2).fail(std::string("bbox ") + kAxisNames[axis] + "max (" + format_number(box[axis + 2]) +
                                   ") is not above " + kAxisNames[axis] + "min (" + format_number(box[axis]) +
                                   "); expected [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
    }
    filter.bbox = box;
  };
  field.write = [](YAML::Emitter& out, const VectorFilter& filter, int) {
    out << YAML::Flow << YAML::BeginSeq;
    for (double bound : *filter.bbox) emit_number(out, bound);
    out << YAML::EndSeq;
  };
  field.written_if = [](const VectorFilter& filter) { return filter.bbox.has_value(); };
  return field;
}

void check_filter(const MapView& map, const VectorFilter& filter) {
  const auto attribute = map.find("attribute");
  const auto values = map.find("values");
  if (values && filter.attribute.empty()) {
    values->fail("values need the attribute they are compared with; expected attribute: <name> next to values");
  }
  if (attribute && values && filter.values.empty()) {
    values->fail("the list of values is empty, so no feature would be kept; expected at least one value, or no "
                 "attribute and values");
  }
  if (attribute && !values) map.require("values", "a list of strings or numbers (with attribute)");
}

const Section<VectorFilter>& filter_section() {
  using F = VectorFilter;
  static const Section<F> section(
      "in filter",
      {
          written_when(string_field("attribute", &F::attribute),
                       std::function<bool(const F&)>([](const F& f) { return !f.attribute.empty(); })),
          filter_values_field(),
          bbox_field(),
          number_field("min_area", &F::min_area, Range::non_negative()),
      },
      check_filter);
  return section;
}

Choices<HeightRule> height_rules() {
  return {{"attribute", HeightRule::Attribute},
          {"storeys", HeightRule::Storeys},
          {"roof_elevation", HeightRule::RoofElevation},
          {"solid", HeightRule::Solid}};
}

Choices<BadHeight> bad_heights() { return {{"skip", BadHeight::Skip}, {"error", BadHeight::Error}}; }

// `height: {rule, attribute, storey_height}` fills members of BuildingsNode itself.
const Section<BuildingsNode>& height_section() {
  using B = BuildingsNode;
  static const Section<B> section("in height",
                                  {
                                      choice_field("rule", &B::height_rule, height_rules()),
                                      string_field("attribute", &B::height_attribute),
                                      number_field("storey_height", &B::storey_height, Range::positive()),
                                  });
  return section;
}

const Section<BuildingsNode>& buildings_section() {
  using B = BuildingsNode;
  static const Section<B> section(
      "in a buildings node",
      {
          file_field("file", &B::file, "any OGR vector source", Need::Required),
          string_field("layer", &B::layer),
          string_field("source_crs", &B::source_crs),
          inline_section_field("height", height_section()),
          choice_field("bad_height", &B::bad_height, bad_heights()),
          string_field("id_attribute", &B::id_attribute),
          section_field("filter", &B::filter, filter_section()),
      });
  return section;
}

const Section<MeshNode>& mesh_section() {
  static const Section<MeshNode> section("in a mesh node",
                                         {
                                             file_field("file", &MeshNode::file, "OBJ, PLY, STL or OFF",
                                                        Need::Required),
                                             number_field("scale", &MeshNode::scale, Range::positive()),
                                             bool_field("repair", &MeshNode::repair),
                                         });
  return section;
}

std::vector<Field<SeaNode>> sea_fields() {
  return {
      number_field("level", &SeaNode::level, Range::any(), Need::Required),
      written_when(section_field("region", &SeaNode::region, region_section()),
                   std::function<bool(const SeaNode&)>([](const SeaNode& sea) { return !sea.region.empty(); })),
      vector_field("velocity", &SeaNode::velocity, zeros),
  };
}

const Section<SeaNode>& sea_section() {
  static const Section<SeaNode> section("in a sea node", sea_fields());
  return section;
}

// A bore: a water body released at t = 0 (dam-break style), with the keys of a sea. Seeded before the seas,
// so that where its region overlaps a sea the bore's level holds.
const Section<SeaNode>& bore_section() {
  static const Section<SeaNode> section("in a bore node", sea_fields());
  return section;
}

Choices<DebrisShape> debris_shapes() {
  return {{"box", DebrisShape::Box}, {"mesh", DebrisShape::Mesh}, {"cylinder", DebrisShape::Cylinder}};
}

Choices<DebrisCoupling> debris_couplings() {
  return {{"auto", DebrisCoupling::Auto}, {"resolved", DebrisCoupling::Resolved}, {"drag", DebrisCoupling::Drag}};
}

Field<DebrisNode> angular_velocity_field() {
  Field<DebrisNode> field;
  field.shape = {"angular_velocity", Shape::ScalarOrVector, false,
                 "rad/s about x, y, z (a list of 3), or in 2D one number about z", nullptr, three_zeros};
  field.read = [](const Value& value, DebrisNode& debris) {
    debris.angular_velocity = read_about_axes(value, {"rad/s", "spin", "rate"});
  };
  field.write = [](YAML::Emitter& out, const DebrisNode& debris, int dimension) {
    write_about_axes(out, debris.angular_velocity, dimension);
  };
  return field;
}

void check_debris(const MapView& map, const DebrisNode& debris) {
  const char* shape = debris.shape == DebrisShape::Box ? "box" : debris.shape == DebrisShape::Mesh ? "mesh" : "cylinder";
  // Keys of the other shapes are errors, so that a typo in `shape` does not silently drop them.
  const std::vector<std::pair<const char*, DebrisShape>> owned{{"min", DebrisShape::Box},        {"max", DebrisShape::Box},
                                                               {"file", DebrisShape::Mesh},      {"centre", DebrisShape::Cylinder},
                                                               {"radius", DebrisShape::Cylinder}, {"height", DebrisShape::Cylinder}};
  for (const auto& [key, owner] : owned) {
    if (owner == debris.shape) continue;
    if (const auto value = map.find(key)) {
      const char* owner_name = owner == DebrisShape::Box ? "box" : owner == DebrisShape::Mesh ? "mesh" : "cylinder";
      const std::string hint = debris.shape == DebrisShape::Mesh  ? " (the mesh gives the body)"
                               : debris.shape == DebrisShape::Box ? std::string(" (or shape: ") + owner_name + ")"
                                                                  : "";
      value->fail(std::string(key) + " applies only to shape: " + owner_name + "; expected no " + key + " with shape: " +
                  shape + hint);
    }
  }
  if (debris.shape == DebrisShape::Box) {
    map.require("min", "a list of one number per dimension (required with shape: box)");
    map.require("max", "a list of one number per dimension (required with shape: box)");
    check_min_below_max(map, debris.min, debris.max);
  } else if (debris.shape == DebrisShape::Mesh) {
    map.require("file", "a file path (OBJ, PLY, STL or OFF), required with shape: mesh");
  } else {
    map.require("centre", "a list of one number per dimension (required with shape: cylinder)");
    map.require("radius", "a number > 0 (m), required with shape: cylinder");
    if (map.value().dimension() == 3) {
      map.require("height", "a number > 0 (m, along the node's z axis), required with shape: cylinder in 3D");
    } else if (const auto h = map.find("height")) {
      h->fail("height applies only in 3D; expected no height with shape: cylinder in 2D (a disc of the radius)");
    }
  }
  const auto density = map.find("density");
  const auto mass = map.find("mass");
  if (density && mass) {
    mass->fail("both density and mass are given; expected one of them (the other follows from the body's volume)");
  }
  if (!density && !mass) {
    map.value().context().source.fail(map.value().where(), map.value().child_path("density"),
                                      "missing density or mass " + map.title() +
                                          "; expected density: a number > 0 (kg/m³), or mass: a number > 0 (kg)");
  }
}

const Section<DebrisNode>& debris_section() {
  using D = DebrisNode;
  const auto is_box = std::function<bool(const D&)>([](const D& d) { return d.shape == DebrisShape::Box; });
  static const Section<D> section(
      "in a debris node",
      {
          choice_field("shape", &D::shape, debris_shapes()),
          written_when(vector_field("min", &D::min, zeros), is_box),
          written_when(vector_field("max", &D::max, zeros), is_box),
          written_when(vector_field("centre", &D::centre, zeros),
                       std::function<bool(const D&)>([](const D& d) { return d.shape == DebrisShape::Cylinder; })),
          written_when(number_field("radius", &D::radius, Range::positive()),
                       std::function<bool(const D&)>([](const D& d) { return d.shape == DebrisShape::Cylinder; })),
          written_when(number_field("height", &D::height, Range::positive()),
                       std::function<bool(const D&)>([](const D& d) { return d.height > 0.0; })),
          written_when(file_field("file", &D::file, "OBJ, PLY, STL or OFF"),
                       std::function<bool(const D&)>([](const D& d) { return d.shape == DebrisShape::Mesh; })),
          written_when(number_field("density", &D::density, Range::positive()),
                       std::function<bool(const D&)>([](const D& d) { return d.density > 0.0; })),
          written_when(number_field("mass", &D::mass, Range::positive()),
                       std::function<bool(const D&)>([](const D& d) { return d.mass > 0.0; })),
          vector_field("velocity", &D::velocity, zeros),
          angular_velocity_field(),
          string_field("material", &D::material),
          choice_field("coupling", &D::coupling, debris_couplings()),
          number_field("drag_coefficient", &D::drag_coefficient, Range::positive()),
          number_field("buoyant_fraction", &D::buoyant_fraction, Range::open_closed(0, 1)),
      },
      check_debris);
  return section;
}

void check_clip(const MapView& map, const ClipNode& clip) {
  if (!clip.region.empty()) return;
  map.find("region")->fail("the region is empty, so the clip would keep everything; expected min and max, or "
                           "polygon");
}

const Section<ClipNode>& clip_section() {
  static const Section<ClipNode> section(
      "in a clip node", {section_field("region", &ClipNode::region, region_section(), Need::Required)}, check_clip);
  return section;
}

// An entry whose type-specific keys live in one member of SceneNode (`node.box`, `node.water`, ...).
template <class Part>
NodeTypeEntry part_entry(std::string name, NodeType type, Part SceneNode::*part, const Section<Part>& section) {
  NodeTypeEntry entry;
  entry.name = std::move(name);
  entry.type = type;
  entry.schema = section.schema();
  entry.read = [part, &section](const MapView& map, SceneNode& node) { section.read(map, node.*part); };
  entry.write = [part, &section](YAML::Emitter& out, const SceneNode& node, int dimension) {
    section.write(out, node.*part, dimension);
  };
  entry.extent_points = no_extent;
  return entry;
}

NodeTypeEntry group_entry() {
  NodeTypeEntry entry;
  entry.name = "group";
  entry.type = NodeType::Group;
  entry.schema.title = "in a group node";
  entry.read = [](const MapView&, SceneNode&) {};
  entry.write = [](YAML::Emitter&, const SceneNode&, int) {};
  entry.extent_points = [](const SceneNode&, int) { return std::vector<Vec>{}; };
  return entry;
}

NodeTypeEntry box_entry() {
  NodeTypeEntry entry = part_entry("box", NodeType::Box, &SceneNode::box, box_section());
  entry.extent_points = [](const SceneNode& node, int dimension) {
    return box_corners(node.box.min, node.box.max, dimension);
  };
  return entry;
}

NodeTypeEntry polygon_entry() {
  NodeTypeEntry entry = part_entry("polygon", NodeType::Polygon, &SceneNode::polygon, polygon_section());
  entry.only_in_dimension = 2;
  entry.extent_points = [](const SceneNode& node, int) {
    std::vector<Vec> points;
    for (const auto& vertex : node.polygon.vertices) points.push_back(Vec{vertex[0], vertex[1], 0.0});
    return points;
  };
  return entry;
}

NodeTypeEntry water_entry() {
  NodeTypeEntry entry = part_entry("water", NodeType::Water, &SceneNode::water, water_section());
  entry.extent_points = [](const SceneNode& node, int dimension) {
    return box_corners(node.water.min, node.water.max, dimension);
  };
  return entry;
}

NodeTypeEntry terrain_entry() {
  NodeTypeEntry entry = part_entry("terrain", NodeType::Terrain, &SceneNode::terrain, terrain_section());
  entry.read = [](const MapView& map, SceneNode& node) {
    check_no_rotation(map, node);
    terrain_section().read(map, node.terrain);
  };
  return entry;
}

NodeTypeEntry domain_entry() {
  NodeTypeEntry entry = part_entry("domain", NodeType::Domain, &SceneNode::domain, domain_section());
  entry.extent_points = [](const SceneNode& node, int dimension) {
    return box_corners(node.domain.min, node.domain.max, dimension);
  };
  return entry;
}

NodeTypeEntry debris_entry() {
  NodeTypeEntry entry = part_entry("debris", NodeType::Debris, &SceneNode::debris, debris_section());
  entry.extent_points = [](const SceneNode& node, int dimension) {
    const DebrisNode& d = node.debris;
    if (d.shape == DebrisShape::Cylinder) {
      const double hh = dimension == 3 ? 0.5 * d.height : 0.0;
      return box_corners({d.centre[0] - d.radius, d.centre[1] - d.radius, d.centre[2] - hh},
                         {d.centre[0] + d.radius, d.centre[1] + d.radius, d.centre[2] + hh}, dimension);
    }
    if (d.shape != DebrisShape::Box) return std::vector<Vec>{};
    return box_corners(d.min, d.max, dimension);
  };
  return entry;
}

// The node's name is the gauge's name (required).
NodeTypeEntry gauge_entry() {
  NodeTypeEntry entry = part_entry("gauge", NodeType::Gauge, &SceneNode::gauge, gauge_node_section());
  entry.read = [](const MapView& map, SceneNode& node) {
    map.require("name", "a name without '.' that is not a number (the gauge's name, unique among gauges)");
    gauge_node_section().read(map, node.gauge);
    node.gauge.gauge.name = node.name;
    node.gauge.gauge.source_line = node.source_line;
  };
  return entry;
}

}  // namespace

const std::vector<NodeTypeEntry>& node_types() {
  static const std::vector<NodeTypeEntry> table{
      group_entry(),
      box_entry(),
      polygon_entry(),
      water_entry(),
      domain_entry(),
      terrain_entry(),
      part_entry("buildings", NodeType::Buildings, &SceneNode::buildings, buildings_section()),
      part_entry("mesh", NodeType::Mesh, &SceneNode::mesh, mesh_section()),
      part_entry("sea", NodeType::Sea, &SceneNode::sea, sea_section()),
      part_entry("bore", NodeType::Bore, &SceneNode::sea, bore_section()),
      debris_entry(),
      gauge_entry(),
      part_entry("clip", NodeType::Clip, &SceneNode::clip, clip_section()),
      wave_maker_entry(),
      inflow_entry(),
      outflow_entry(),
  };
  return table;
}

const NodeTypeEntry* find_node_type(std::string_view name) {
  for (const NodeTypeEntry& entry : node_types()) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

const NodeTypeEntry& node_type_entry(NodeType type) {
  for (const NodeTypeEntry& entry : node_types()) {
    if (entry.type == type) return entry;
  }
  throw std::logic_error("inundate::scenarios: node type missing from the node type table");
}

std::vector<std::string> node_type_names() {
  std::vector<std::string> names;
  for (const NodeTypeEntry& entry : node_types()) names.push_back(entry.name);
  return names;
}

double debris_smallest_extent(const DebrisNode& d, int dimension) {
  switch (d.shape) {
    case DebrisShape::Box: {
      double e = std::numeric_limits<double>::infinity();
      for (int a = 0; a < dimension; ++a) e = std::min(e, d.max[a] - d.min[a]);
      return e;
    }
    case DebrisShape::Cylinder: return dimension == 3 ? std::min(2.0 * d.radius, d.height) : 2.0 * d.radius;
    case DebrisShape::Mesh: break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

bool debris_resolved(const DebrisNode& d, double smallest_extent, double dx) {
  if (d.coupling != DebrisCoupling::Auto) return d.coupling == DebrisCoupling::Resolved;
  return smallest_extent >= kResolvedDebrisSpacings * dx * (1.0 - 1e-9);
}

}  // namespace inundate::scenarios
