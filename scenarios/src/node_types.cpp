#include "node_types.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fields.hpp"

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

void check_min_below_max(const MapView& map, const Vec& min, const Vec& max) {
  for (int axis = 0; axis < map.value().dimension(); ++axis) {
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

std::vector<std::string> read_open_faces(const Value& list) {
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

Field<BoxNode> open_faces_field() {
  Field<BoxNode> field;
  field.shape = {"open_faces", Shape::List, false, "a list of faces: xmin xmax ymin ymax (zmin zmax in 3D)"};
  field.read = [](const Value& value, BoxNode& box) { box.open_faces = read_open_faces(value); };
  field.write = [](YAML::Emitter& out, const BoxNode& box, int) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const std::string& face : box.open_faces) out << face;
    out << YAML::EndSeq;
  };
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

}  // namespace

const std::vector<NodeTypeEntry>& node_types() {
  static const std::vector<NodeTypeEntry> table{group_entry(), box_entry(), polygon_entry(), water_entry()};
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

}  // namespace inundate::scenarios
